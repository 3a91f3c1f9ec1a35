// AcresVehicleRuntime.h: one physics step of a vehicle, everything but the engine's rigid body. The game pawn
// (Acres/Source/Acres), the headless host (Tools/Terramechanics/DriveHost.h) and the test stand (VehicleBench.h) all
// run their wheels through FAcresVehicleRuntime:
//
//   Begin    the body's pose and velocity (core units) -> each wheel's contact point, contact velocity, suspension
//            compression and rate; the ground under each wheel (GroundUnderWheel, or the caller's ground source)
//   Wheels   StepWheelsAlone: the fast step with the runtime's caches (or StepWheelsBatch over many runtimes)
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
#include <memory>
#include <span>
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
    ~FAcresVehicleRuntime();

    // The step.
    /// The whole step of one vehicle: Begin, StepWheelsAlone, Finish.
    void StepVehicle(const FVehicleBodyState& Body, const FVehicleStepCommand& Command);
    /// The step in three parts, so that a fleet can step the wheels of many vehicles in one StepWheelsBatch.
    void Begin(const FVehicleBodyState& Body, const FVehicleStepCommand& Command);
    /// The wheels of this vehicle: the fast step with the caches of the runtime's scratch, or StepWheelsReference.
    void StepWheelsAlone();
    /// The wheels of many vehicles after their Begin, the fast step with their bisections interleaved: the bits of
    /// StepWheelsAlone of each on the fast path (the batch ignores StepPath).
    static void StepWheelsBatch(std::span<FAcresVehicleRuntime* const> Runtimes);
    void Finish();
    /// The fast step (StepWheels, the ground updated in place with each wheel's hints, the rut press memos), or the
    /// reference (StepWheelsReference, GroundUnderWheel afresh, plain presses): the same bits
    /// (terramechanics drive --step).
    EStepPath StepPath() const { return Path; }
    void SetStepPath(EStepPath InPath) { Path = InPath; }

    // The writes a host or a stand makes between steps.
    /// Wheel I spins at SpeedRadS [rad/s] (a stand or a test releasing the vehicle at speed).
    void SetWheelSpeed(int I, double SpeedRadS) { VehicleWheels.States[I].SpeedRadS = SpeedRadS; }
    /// Wheel I's slip lag (the stand starting at the static sinkage of its set slip).
    void SetWheelSlipLag(int I, double SlipLag) { VehicleWheels.States[I].SlipLag = SlipLag; }
    /// Presses a footprint into the vehicle's own rut map (FRutMap::PressFootprint: the stand's ruts of earlier
    /// passes).
    void PressOwnRuts(double XM, double YM, double HeadingRad, double BackM, double AheadM, double WidthM,
                      double WheelDepthM)
    {
        VehicleRuts.PressFootprint(XM, YM, HeadingRad, BackM, AheadM, WidthM, WheelDepthM);
    }
    /// Clears the vehicle's own rut map (a reset of the game without a farm).
    void ResetOwnRuts() { VehicleRuts.Clear(); }

    // The ground.
    /// Asks the cache for the ground the next Begin reads (the cells of each wheel's last look-ups) and for the fast
    /// step's caches: a hint, no result changes.
    void PrefetchGround() const;
    /// The surface choice (keys 0 .. 6) of the map's ground context.
    void SetSurfaceChoice(const FSurfaceChoice& Choice) { Context.Choice = Choice; }
    /// The ground context of the map (its surface source, soil selection, farm, rut map, surface choice).
    const FGroundContext& GroundContext() const { return Context; }
    /// After Begin: the ground under wheel I.
    const FWheelGround& Ground(int I) const { return Grounds[I]; }
    /// After Begin: [m] the world plan position of wheel I's contact.
    const FPoint2& ContactPoint(int I) const { return Contacts[I]; }
    /// The vehicle's own rut map (its ruts without a farm).
    const FRutMap& OwnRuts() const { return VehicleRuts; }

    // The results (read them after Finish).
    /// The wheels: parameters, states, driveline.
    const FVehicleWheels& Wheels() const { return VehicleWheels; }
    /// The wheel step's input (after Begin: controls, kinematics, ground) and output (prepared wheels, forces).
    const FWheelStepInput& StepInput() const { return Input; }
    const FWheelStepOutput& StepOutput() const { return Output; }
    /// What wheel I puts on the body, in the body frame.
    const FWheelAppliedForce& AppliedForce(int I) const { return Applied[I]; }
    /// The sum of the wheels' forces and their moment about the centre of gravity.
    const FBodyResultant& Resultant() const { return BodyResultant; }
    /// The standstill hold acted in the last step.
    bool WasHeldLastStep() const { return bHeldLastStep; }
    /// The force of wheel I and its point in the world frame (the pose of Begin).
    FWorldForce WorldForce(int I) const;
    /// The brake holds every wheel in contact at zero speed. With the chassis slower than StandstillHoldSpeedMS the
    /// body is at rest (the host and the pawn then zero its velocity).
    bool WheelsHeldByBrakes() const;
    /// The body moving at ForwardMS, LeftMS [m/s] (body frame) is at rest: both below StandstillHoldSpeedMS and the
    /// wheels held by the brakes. The host and the pawn then zero its velocity.
    bool AtRest(double ForwardMS, double LeftMS) const;
    /// The debug line of wheel I (the pawn's on-screen line): surface, soil class, theta, cone index, sinkage, slip.
    std::string DebugLine(int I) const;
    /// [s] the simulated time: the sum of the steps' DtS.
    double TimeS() const { return ClockS; }
    const FVehicleConfig& VehicleConfig() const { return SharedConfig; }
    FAcresFarmRuntime* FarmRuntime() const { return Farm; }

    // The snapshot.
    /// The channel that Finish publishes each step's snapshot into (the engine's game thread reads it; the thread
    /// rule: AcresVehicleSnapshot.h). nullptr (the default): no snapshot, no cost. Channel must outlive the runtime.
    void AttachSnapshot(FVehicleSnapshotChannel* Channel) { SnapshotChannel = Channel; }

    // The hashes.
    /// The wheels' states (speed, shear displacement, slip lag, lateral force) folded into Seed (FNV-1a of the
    /// doubles): the part of the state the hosts' per-step hashes carry (the Determinism goldens).
    uint64_t WheelStatesHash(uint64_t Seed = FnvOffsetBasis) const;
    /// The runtime's whole state folded into Seed (a host folds its body's state in first): the wheel states, the
    /// driveline, the ruts (the farm's, or the vehicle's own), the farm clock and, with bWithFarm and a farm, the
    /// farm's whole state (FAcresFarmRuntime::Hash). The bits a save or a replay needs.
    uint64_t StateHash(uint64_t Seed, bool bWithFarm) const;
    /// The same with the farm's state when this runtime advances the farm (it owns it; a shared farm's owner hashes it).
    uint64_t StateHash(uint64_t Seed = FnvOffsetBasis) const { return StateHash(Seed, RuntimeOptions.bAdvanceFarm); }

private:
    void Init();
    void PublishSnapshot();
    const FVehicleConfig& SharedConfig;
    FAcresFarmRuntime* Farm = nullptr;
    IWheelGroundSource* Source = nullptr;
    FRuntimeOptions RuntimeOptions;
    FGroundContext Context;
    EStepPath Path = EStepPath::Fast;
    FVehicleSnapshotChannel* SnapshotChannel = nullptr;
    // The state and the last step's results.
    FVehicleWheels VehicleWheels;
    FWheelStepInput Input;
    FWheelStepOutput Output;
    std::array<FWheelGround, WheelCount> Grounds;       ///< updated in place by the fast step
    std::array<FPoint2, WheelCount> Contacts;
    std::array<FWheelAppliedForce, WheelCount> Applied;
    FBodyResultant BodyResultant;
    bool bHeldLastStep = false;
    FRutMap VehicleRuts;
    FVehicleBodyState StepBody;         ///< of the last Begin
    FVehicleStepCommand StepCommand;
    std::array<double, WheelCount> Steer{};
    std::array<double, WheelCount> BeforeShear{};
    double StaticCompression[WheelCount] = {};
    double FarmClock = 0.0;
    double ClockS = 0.0;
    uint64_t StepCount = 0;
    // The fast step's caches, the ground look-ups' and rut presses' hints and the trig memos (AcresVehicleRuntime.cpp):
    // no result depends on them, so they stay out of this header.
    struct FRuntimeScratch;
    std::unique_ptr<FRuntimeScratch> Scratch;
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
