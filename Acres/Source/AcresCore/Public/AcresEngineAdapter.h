// AcresEngineAdapter.h: the one physics step of a vehicle on an engine's rigid body, shared by the Unreal pawn
// (Chaos, AcresVehicle.cpp) and the Bullet host (Tools/Terramechanics/BulletHost.h). The engine implements only its
// calls (IAcresEngineBody: read the body, add a force at the centre of mass and a torque, zero the velocity;
// IAcresEngineGround: a trace down); every decision (the body state, the runtime's step, the moment of each wheel's
// force, gravity along the chassis for the standstill hold, the at-rest rule) is made here. All in core units and
// the core's world frame (x forward/east, y left/north, z up, SI; AcresEngineBoundary.h converts Unreal's).
#pragma once

#include "AcresEngineBoundary.h"
#include "AcresVehicleRuntime.h"

#include <array>
#include <optional>

namespace Acres
{
/// The chassis's mass properties from the configuration. Chassis frame (the frame of the chassis mesh's origin):
/// the front axle's centre at ground level at static load, x forward, y left, z up [m]. The principal axes are the
/// chassis axes.
struct FVehicleMassProperties
{
    double MassKg = 0.0;
    FCoreVector CentreOfMassM;          ///< [m] chassis frame: (-cg_behind_front_axle, 0, cg_height)
    double RollInertiaKgM2 = 0.0;       ///< [kg m^2] about x: a box of the mean track wide, 2 h_cg high
    double PitchInertiaKgM2 = 0.0;      ///< [kg m^2] about y: pitch_inertia_kg_m2 of the config
    double YawInertiaKgM2 = 0.0;        ///< [kg m^2] about z: the headless host's m (L^2 + T_r^2) / 12 x 1.6
};
FVehicleMassProperties VehicleMassProperties(const FVehicleParameters& Vehicle);

/// An engine's rigid body, in core units and the core frame (the engine converts in its implementation).
struct FEngineBodyPose
{
    FCoreVector CentreOfMassM;          ///< [m] world
    double YawRad = 0.0, PitchRad = 0.0, RollRad = 0.0; ///< R = R_z(yaw) R_y(pitch) R_x(roll); pitch + nose down
    FCoreVector VelocityMS;             ///< [m/s] world, of the centre of mass
    FCoreVector AngularVelocityRadS;    ///< [rad/s] world, right-handed
};

class IAcresEngineBody
{
public:
    virtual ~IAcresEngineBody() = default;
    virtual FEngineBodyPose ReadPose() const = 0;
    virtual void AddForceAtCentreOfMass(const FCoreVector& ForceN) = 0; ///< [N] world
    virtual void AddTorque(const FCoreVector& TorqueNm) = 0;            ///< [N m] world
    virtual void ZeroVelocity() = 0;                                    ///< linear and angular
};

class IAcresEngineGround
{
public:
    virtual ~IAcresEngineGround() = default;
    /// The ground's height [m] where a ray straight down from (X, Y, TopZM) to BottomZM first hits it, or nullopt.
    virtual std::optional<double> TraceDownZM(double XM, double YM, double TopZM, double BottomZM) const = 0;
};

/// The yaw, pitch and roll (R = R_z R_y R_x, core frame) of a rotation matrix M (world = M body, rows first).
void EulerFromRotation(const double M[3][3], double& YawRad, double& PitchRad, double& RollRad);

/// The ground under each wheel: a trace from AboveM above the centre of mass's height down to BelowM below it at each
/// wheel's contact point in plan (the wheel's offset turned by the yaw, as the runtime's Begin); the ray's end when
/// nothing is hit. The pawn traces on the game thread, the Bullet host in the physics step.
std::array<double, WheelCount> TraceWheelGround(const FVehicleParameters& Vehicle, const FEngineBodyPose& Pose,
                                                const IAcresEngineGround& Ground, double AboveM = 2.0,
                                                double BelowM = 5.0);

struct FEngineStepResult
{
    FVehicleBodyState State;            ///< what the runtime was given
    FCoreVector ForceN;                 ///< [N] world: the sum of the wheels' forces applied
    FCoreVector TorqueNm;               ///< [N m] world: the sum of (P - C) x F
    bool bAtRest = false;               ///< the velocity was zeroed
};

/// One physics step on the engine's body: the pose into BodyStateFromWorld with the wheels' ground, gravity along
/// the chassis x axis (m g . x_body) added to the command's external force for the standstill hold, the runtime's
/// StepVehicle, each wheel's WorldForce as a force at the centre of mass plus the moment (P - C) x F, and the
/// runtime's at-rest rule (AtRest of the body-frame velocity, with a wheel on the ground: a body in the air is never
/// held by its brakes) zeroing the velocity. The engine integrates afterwards
/// (with its own gravity).
FEngineStepResult StepEngineVehicle(FAcresVehicleRuntime& Runtime, IAcresEngineBody& Body,
                                    const std::array<double, WheelCount>& GroundZM, FVehicleStepCommand Command);
} // namespace Acres
