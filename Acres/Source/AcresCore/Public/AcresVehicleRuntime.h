// AcresVehicleRuntime.h: one physics step of a vehicle, everything but the engine's rigid body. The game pawn
// (Acres/Source/Acres), the headless host (Tools/Terramechanics/DriveHost.h) and the test stand (VehicleBench.h) all
// run their wheels through FAcresVehicleRuntime:
//
//   Begin    the body's pose and velocity (core units) -> each wheel's contact point, contact velocity, suspension
//            compression and rate; the ground under each wheel (GroundUnderWheel, or the caller's ground source)
//   Wheels   StepWheels (or StepWheelsBatch over many runtimes: BatchItem)
//   Finish   the standstill hold; each wheel's force (tyre, water drag, load) and its application point; the
//            resultant on the body; the ruts into the farm or the vehicle's own rut map; the farm's water step when
//            this vehicle owns the farm
//
// The caller then moves its body: the engine (AddForceAtLocation of WorldForce), or the host's small rigid body
// (Resultant). Frames: core (x forward, y left, z up, SI). The body frame is the vehicle's; the wheel frame of the
// spec (x along the wheel heading, y to its right) stays inside this file.
#pragma once

#include "AcresConfig.h"
#include "AcresEngineBoundary.h"
#include "AcresFarmRuntime.h"
#include "AcresRutMap.h"
#include "AcresVehicleSnapshot.h"
#include "AcresVehicleStep.h"
#include "AcresWheelGround.h"

#include <array>
#include <string>

namespace Acres
{
/// The rigid body at the start of a physics step, in core units.
struct FVehicleBodyState
{
    double XM = 0.0, YM = 0.0;      ///< [m] the centre of gravity in the world (plan position)
    double ZM = 0.0;                ///< [m] its world height (only for the world-frame points)
    double HeaveM = 0.0;            ///< [m] its height above the rest height over the ground plane (0 at rest)
    double YawRad = 0.0;            ///< [rad] heading, counter-clockwise from +x
    double PitchRad = 0.0;          ///< [rad] about the body y axis, right-handed: + is nose down
    double RollRad = 0.0;           ///< [rad] about the body x axis, right-handed: + is left side up
    FCoreVector VelocityMS;         ///< [m/s] of the centre of gravity, in the body frame
    FCoreVector AngularVelocityRadS;///< [rad/s] in the body frame, right-handed (z: yaw rate)
    /// [m] the ground under each wheel above the plane the heave is measured from (the engine's traces; 0 on the
    /// host's and the stand's flat ground).
    std::array<double, WheelCount> GroundRiseM{};
};

/// The driver's input and the step's external terms.
struct FVehicleStepCommand
{
    FDriveControls Controls;
    double SteerRad = 0.0;          ///< [rad] of the front wheels, + left
    double DtS = DefaultStepS;      ///< [s]
    /// [N] the other forces on the chassis along its x axis (a drawbar pull is negative, gravity along a slope):
    /// the standstill hold cancels them with the water drag.
    double ExternalForwardN = 0.0;
    /// The stand's set-slip mode: kinematic wheel speeds, no driveline solve (FWheelStepInput).
    bool bPrescribedSpeeds = false;
    std::array<double, WheelCount> PrescribedSpeedRadS{};
};

/// What one wheel puts on the body in this step.
struct FWheelAppliedForce
{
    FCoreVector ForceN;             ///< [N] body frame: tyre force (F_x, F_y), water drag, and the load N along z
    FCoreVector WaterDragN;         ///< [N] body frame: the water drag alone (part of ForceN)
    FCoreVector PointM;             ///< [m] body frame, from the centre of gravity: the contact at the bottom of the rut
};
/// The sum of the wheels' forces and their moment about the centre of gravity, in the body frame.
struct FBodyResultant
{
    FCoreVector ForceN;             ///< [N]
    FCoreVector MomentNm;           ///< [N m] right-handed (y: + nose down, z: + counter-clockwise)
};
/// A force and its point in the world frame (for the engine's AddForceAtLocation).
struct FWorldForce
{
    FCoreVector ForceN;             ///< [N]
    FCoreVector PointM;             ///< [m]
};

/// The ground of a wheel from somewhere else than the map (the test stand's uniform soil, a test's fixed ground).
class IWheelGroundSource
{
public:
    virtual ~IWheelGroundSource() = default;
    /// The ground of wheel Wheel at its contact point; the rut is read at Read. Fills Out.Sample and Out.bReadsRuts
    /// (true: the wheel presses ruts into the vehicle's rut map or the farm).
    virtual void SampleWheel(int Wheel, const FPoint2& Contact, const FPoint2& Read, FWheelGround& Out) = 0;
};

struct FRuntimeOptions
{
    FGroundOptions Ground;          ///< keys 0 .. 6, -VehicleSurface=, -VehicleSoilClass=, -VehicleSoilTexture=
    double FarmStepS = 1.0;         ///< [s] the farm's water model advances every second
    bool bAdvanceFarm = true;       ///< false when the farm is shared and advanced by its owner
    FFarmWeather Weather;
};

class FAcresVehicleRuntime
{
public:
    /// The vehicle on a map: the ground from GroundUnderWheel; the ruts into Farm, or without a farm (nullptr) into
    /// the vehicle's own rut map. Config, Map and Farm must outlive the runtime (a fleet shares one configuration).
    FAcresVehicleRuntime(const FVehicleConfig& Config, const FMapFiles& Map, FAcresFarmRuntime* Farm,
                         const FRuntimeOptions& Options);
    /// The vehicle on a ground of the caller's (Source must outlive the runtime); the ruts into its own rut map.
    FAcresVehicleRuntime(const FVehicleConfig& Config, IWheelGroundSource& Source);
    FAcresVehicleRuntime(const FAcresVehicleRuntime&) = delete; // the ground context points into this object
    FAcresVehicleRuntime& operator=(const FAcresVehicleRuntime&) = delete;

    /// The whole step of one vehicle: Begin, StepWheels, Finish.
    void StepVehicle(const FVehicleBodyState& Body, const FVehicleStepCommand& Command);
    /// The step in three parts, so that a fleet can step the wheels of many vehicles in one StepWheelsBatch.
    void Begin(const FVehicleBodyState& Body, const FVehicleStepCommand& Command);
    FWheelBatchItem BatchItem() { return {&SharedConfig.Vehicle, &Wheels, &In, &Last}; }
    void StepWheelsAlone() { StepWheels(StepPath, SharedConfig.Vehicle, Wheels, In, Last); }
    void Finish();

    /// Asks the cache for the ground the next Begin reads (PrefetchGroundUnderWheel): a hint, no result changes.
    void PrefetchGround() const;
    /// After Finish: the force of wheel I and its point in the world frame (the pose of Begin).
    FWorldForce WorldForce(int I) const;
    /// After Finish: the brake holds every wheel in contact at zero speed. With the chassis slower than
    /// StandstillHoldSpeedMS the body is at rest (the host and the pawn then zero its velocity).
    bool WheelsHeldByBrakes() const;
    /// After Finish: the body moving at ForwardMS, LeftMS [m/s] (body frame) is at rest: both below
    /// StandstillHoldSpeedMS and the wheels held by the brakes. The host and the pawn then zero its velocity.
    bool AtRest(double ForwardMS, double LeftMS) const;
    /// After Finish: the debug line of wheel I (the pawn's on-screen line): surface, soil class, theta, cone index,
    /// sinkage, slip.
    std::string DebugLine(int I) const;
    /// The channel that Finish publishes each step's snapshot into (the engine's game thread reads it; the thread
    /// rule: AcresVehicleSnapshot.h). nullptr (the default): no snapshot, no cost. Channel must outlive the runtime.
    void AttachSnapshot(FVehicleSnapshotChannel* Channel) { SnapshotChannel = Channel; }
    /// [s] the simulated time: the sum of the steps' DtS.
    double TimeS() const { return ClockS; }
    /// Clears the vehicle's own rut map (a reset of the game without a farm).
    void ResetOwnRuts() { OwnRuts.Clear(); }
    const FVehicleConfig& VehicleConfig() const { return SharedConfig; }
    FAcresFarmRuntime* FarmRuntime() const { return Farm; }
    /// The surface choice (keys 0 .. 6) of the map's ground context.
    void SetSurfaceChoice(const FSurfaceChoice& Choice) { Context.Choice = Choice; }
    /// The ground context of the map (its surface source, soil selection, farm, rut map, surface choice).
    const FGroundContext& GroundContext() const { return Context; }

    // The step's results (read them after Finish).
    FVehicleWheels Wheels;
    FWheelStepInput In;
    FWheelStepOutput Last;
    std::array<FWheelGround, WheelCount> LastGround;
    std::array<FPoint2, WheelCount> ContactPoints;      ///< [m] world plan position of each contact
    std::array<FWheelAppliedForce, WheelCount> Applied;
    FBodyResultant Resultant;
    bool bLastHeld = false;                             ///< the standstill hold acted in the last step
    FRutMap OwnRuts;
    // Per-wheel scratch of the ground look-ups and the rut presses (hints and memos: no result depends on them).
    /// The fast step (StepWheels, UpdateGroundUnderWheel with the wheel's scratch, the rut hints and press memos),
    /// or the reference (StepWheelsReference, GroundUnderWheel afresh, plain presses): the same bits
    /// (terramechanics drive --step).
    EStepPath StepPath = EStepPath::Fast;
    std::array<FSoilInputs, WheelCount> SoilInputs;
    std::array<FRutPresser, WheelCount> Pressers; ///< each wheel's rut press cursor (the fast step)

private:
    void Init();
    const FVehicleConfig& SharedConfig;
    FAcresFarmRuntime* Farm = nullptr;
    IWheelGroundSource* Source = nullptr;
    FRuntimeOptions RuntimeOptions;
    FGroundContext Context;
    FVehicleBodyState StepBody;         ///< of the last Begin
    FVehicleStepCommand StepCommand;
    double StaticCompression[WheelCount] = {};
    double FarmClock = 0.0;
    double ClockS = 0.0;
    uint64_t StepCount = 0;
    FVehicleSnapshotChannel* SnapshotChannel = nullptr;
    void PublishSnapshot();
    std::array<double, WheelCount> Steer{};
    std::array<double, WheelCount> BeforeShear{};
    // cos and sin of the yaw, the steering and the heading where the rut is read and pressed: computed again only
    // when the angle changes (driving straight, never).
    FSinCosMemo YawMemo;
    std::array<FSinCosMemo, WheelCount> SteerMemo, ReadMemo, PressMemo;
};

/// The body state of an engine's rigid body, all in core units and the core's world frame: the centre of gravity CgM,
/// the yaw, the pitch (+ nose down) and the roll (+ left side up), the world velocity and angular velocity, and the
/// ground height under each wheel (the engine's traces). The velocities are turned into the body frame
/// (v_body = R^T v_world, R = R_z(yaw) R_y(pitch) R_x(roll)); the heave is measured from the mean of the wheels'
/// ground, and each wheel's ground rises above that mean: HeaveM = z_cg - mean(z_g) - h_cg.
FVehicleBodyState BodyStateFromWorld(const FVehicleParameters& Vehicle, const FCoreVector& CgM, double YawRad,
                                     double PitchRad, double RollRad, const FCoreVector& WorldVelocityMS,
                                     const FCoreVector& WorldAngularVelocityRadS,
                                     const std::array<double, WheelCount>& WheelGroundZM);

/// The farm runtime of a map: 4 m cells over the polygons' extent (or the survey grid's), the class of each cell by
/// SoilLibraryClassAt, hard cells where the mapped template is not deformable, the templates' compaction, the field
/// capacity of each class as the initial water content. The pawn (when no farm is given) and the host call it.
bool MakeFarmOfMap(const FVehicleConfig& Config, const FMapFiles& Map, const FSoilSelectionContext& Soil,
                   FAcresFarmRuntime& Farm, std::string& Error);
/// The farm of a vehicle on a map, as the host and the pawn build it: the soil selection of the configuration (its
/// fields menu, FVehicleConfig::FieldSoils) and the engine options (MakeSoilSelection), then MakeFarmOfMap. With
/// F21.texture_preset = clay every farm cell of F21 holds clay.
bool MakeVehicleFarm(const FVehicleConfig& Config, const FMapFiles& Map, const FGroundOptions& Options,
                     FAcresFarmRuntime& Farm, std::string& Error);
} // namespace Acres
