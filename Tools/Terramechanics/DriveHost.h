// DriveHost.h: the headless game host. Each physics step it runs the same vehicle runtime as AAcresVehiclePawn
// (FAcresVehicleRuntime: GroundUnderWheel for each wheel, StepWheels, the standstill hold, the wheel forces, the rut
// footprint into the farm or the vehicle's own rut map, the farm's water model). The engine's rigid body is replaced
// by a small one: planar motion (x, y, yaw) with heave and pitch; roll is not modelled, so the left and right wheels
// of an axle share the vertical motion.
#pragma once

#include "AcresFarmRuntime.h"
#include "AcresRouteFollower.h"
#include "AcresVehicleFleet.h"
#include "AcresVehicleRuntime.h"
#include "AcresVehicleStep.h"
#include "AcresWheelGround.h"
#include "LargePages.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace Acres::Host
{
struct FHostOptions
{
    double DtS = DefaultStepS;
    FSurfaceChoice Choice;                  ///< --surface / -VehicleSurface=
    std::string OptionClass;                ///< -VehicleSoilClass=
    std::optional<ESoilTexture> OptionTexture; ///< -VehicleSoilTexture=
    double FarmStepS = 1.0;                 ///< the water model advances every second
    bool bAdvanceFarm = true;               ///< false when the farm is shared and advanced by its owner
    FFarmWeather Weather;
    /// --step: the fast step (StepWheels, the ground updated in place with each wheel's hints, the rut press memos),
    /// or the reference (StepWheelsReference, GroundUnderWheel afresh, plain presses). The same bits.
    EStepPath Step = EStepPath::Fast;
};

/// The host: the vehicle runtime (AcresVehicleRuntime.h: kinematics, ground, wheels, standstill hold, forces, ruts,
/// the farm's water), held as a member, and the small rigid body that its resultant moves.
class FDriveHost
{
public:
    /// The configuration, the map and the farm live outside the host and outlive it (the farm may be nullptr: the
    /// vehicle keeps its own ruts); a fleet shares one configuration.
    FDriveHost(const FVehicleConfig& Config, const FMapFiles& Map, FAcresFarmRuntime* Farm, const FHostOptions& Options,
               double X, double Y, double YawRad);
    /// Hosts live in large pages (LargePages.h): a fleet of 1,000 is 8.3 MB read in every step.
    static void* operator new(size_t Bytes) { return LargePageMemory().allocate(Bytes, alignof(FDriveHost)); }
    static void operator delete(void* Data, size_t Bytes)
    {
        LargePageMemory().deallocate(Data, Bytes, alignof(FDriveHost));
    }

    /// One physics step with the driver's controls, the front wheels' steering angle [rad, + left] and the pull
    /// of an implement at the hitch [N, backwards along the heading].
    void Step(const FDriveControls& Controls, double SteerRad, double DrawbarN = 0.0);
    /// The step in three parts, so that a fleet can step the wheels of all its vehicles in one batch:
    /// BeginStep (the runtime's Begin), the runtime's StepWheelsAlone (or FAcresVehicleRuntime::StepWheelsBatch over
    /// many hosts' Runtime()), EndStep (the runtime's Finish, then the rigid body).
    void BeginStep(const FDriveControls& Controls, double SteerRad, double DrawbarN = 0.0);
    void EndStep();

    // Rigid body: world position and yaw, body-frame velocities, heave and pitch (+ nose up), pitch rate (+ nose up).
    double X = 0, Y = 0, Yaw = 0, U = 0, V = 0, R = 0, Z = 0, W = 0, Pitch = 0, Q = 0, TimeS = 0;
    const FVehicleConfig& Config() const { return Vehicle.VehicleConfig(); }
    /// The vehicle runtime the host moves (its wheels, ground, forces and ruts of the last step).
    FAcresVehicleRuntime& Runtime() { return Vehicle; }
    const FAcresVehicleRuntime& Runtime() const { return Vehicle; }
    double StepS() const { return Options.DtS; } ///< [s] the physics step
    /// The rigid body's state and the wheels' (the runtime's WheelStatesHash): the per-step hash of the F21 golden.
    uint64_t StateHash() const;
    /// The rigid body's state, then the runtime's whole state (FAcresVehicleRuntime::StateHash: wheels, driveline,
    /// ruts, farm clock) and, with bWithFarm, the farm's whole state: the bits a save or a replay needs.
    uint64_t WholeStateHash(bool bWithFarm = true) const;

private:
    uint64_t BodyHash() const;
    FAcresVehicleRuntime Vehicle;
    FHostOptions Options;
    double YawInertiaKgM2 = 0.0;
    double Drawbar = 0.0;
};

/// The hosts as a fleet: the core's FAcresVehicleFleet (AcresVehicleFleet.h: the order, the prefetching, the
/// batches) over the hosts' runtimes, each host's BeginStep and EndStep around the wheels. The results are those of
/// stepping each host in turn, bit for bit.
class FDriveFleet
{
public:
    FDriveHost& Add(std::unique_ptr<FDriveHost> Host);
    size_t Size() const { return Hosts.size(); }
    FDriveHost& operator[](size_t I) { return *Hosts[I]; }
    const FDriveHost& operator[](size_t I) const { return *Hosts[I]; }
    /// One step of every vehicle with the same controls and steering: FDriveHost::Step of each in turn.
    void Step(const FDriveControls& Controls, double SteerRad, double DrawbarN = 0.0);
    /// The same with the wheels of the vehicles in batches of StepWheelsBatch (FAcresVehicleFleet::StepBatched).
    void StepBatched(const FDriveControls& Controls, double SteerRad, double DrawbarN = 0.0,
                     size_t BlockVehicles = 16);

private:
    std::vector<std::unique_ptr<FDriveHost>> Hosts;
    FAcresVehicleFleet Fleet;
};

/// Builds the farm runtime of a map (MakeFarmOfMap of the core, AcresVehicleRuntime.h).
bool MakeFarm(const FVehicleConfig& Config, const FMapFiles& Map, const FSoilSelectionContext& Soil,
              FAcresFarmRuntime& Farm, std::string& Error);

/// A route: waypoints driven at a speed in a gear, then a stop.
struct FRoute
{
    std::vector<FPoint2> Points;
    double SpeedMS = 2.0;
    int Gear = 3;
};

/// What a drive needs: the route with its turns planned (PlanRouteTurns), the core's route follower
/// (AcresRouteFollower.h, the one driver of the host, the tools and the tests), the implement's draft, the load
/// and the gear chosen for it (for the reason of a stuck drive), and the time limit.
struct FDriveSetup
{
    FAcresRoute Route;
    FRouteFollowerParams Follower;
    double DrawbarN = 0.0;              ///< [N] the implement's draft at the hitch while the vehicle moves forward
    double MaxTimeS = 600.0;            ///< [s]
    FRouteLoad Load;                    ///< [N] draft, rolling resistance, grade (RouteLoad)
    FLoadGearChoice GearChoice;         ///< the gear for the load (Gear < 0 for the CVT or a gear given)
    double StallSlip = 0.3;             ///< [-] rear slip above this names the ground as the reason of a stuck drive
};
/// The setup of a drive along Points: turns planned for the vehicle's turning radius (false with the reason when
/// the route cannot be planned); the gear chosen for the load at SpeedMS (ChooseGearForLoad, the speed falling to
/// the gear's top speed when a slower gear is needed) unless Gear >= 0 is given; ConeIndexPa of the ground at the
/// start for the rolling resistance (<= 0 on hard ground).
bool MakeDriveSetup(const FVehicleConfig& Config, const std::vector<FRoutePoint>& Points, double SpeedMS, int Gear,
                    double DrawbarN, double ConeIndexPa, FDriveSetup& Out, std::string& Error);
FDriveSetup MakeDriveSetup(const FVehicleConfig& Config, const FRoute& Route, double DrawbarN = 0.0);

struct FDriveResult
{
    ERouteStatus Status = ERouteStatus::Driving; ///< Driving when --max-time ended it
    std::string Reason;                 ///< why a drive failed (stuck, off the route, or the observer's reason)
    double DistanceM = 0.0;             ///< [m] driven
    FRouteFollowerState Follower;
};
/// The pose a route driver needs of a vehicle, whatever moves its body (the headless host's small rigid body, or a
/// rigid-body engine: BulletHost.h).
struct FDrivenPose
{
    double X = 0, Y = 0, Yaw = 0;       ///< [m], [rad] the centre of gravity in plan and the heading
    double U = 0;                       ///< [m/s] forward speed
    double TimeS = 0;                   ///< [s] since the start
};
/// A vehicle that DriveRoute can drive: its pose, its runtime (the wheels' last step) and one physics step.
class IDrivenVehicle
{
public:
    virtual ~IDrivenVehicle() = default;
    virtual FDrivenPose Pose() const = 0;
    virtual double StepS() const = 0;
    virtual const FAcresVehicleRuntime& Runtime() const = 0;
    /// One physics step with the controls, the front wheels' steering [rad, + left] and the hitch's pull [N].
    virtual void DriveStep(const FDriveControls& Controls, double SteerRad, double DrawbarN) = 0;
    /// The whole state at the end (the drive's "state hash").
    virtual uint64_t DriveStateHash() const = 0;
};
/// The headless host as a driven vehicle.
class FHeadlessDriven final : public IDrivenVehicle
{
public:
    explicit FHeadlessDriven(FDriveHost& InHost) : H(InHost) {}
    FDrivenPose Pose() const override { return {H.X, H.Y, H.Yaw, H.U, H.TimeS}; }
    double StepS() const override { return H.StepS(); }
    const FAcresVehicleRuntime& Runtime() const override { return H.Runtime(); }
    void DriveStep(const FDriveControls& C, double SteerRad, double DrawbarN) override { H.Step(C, SteerRad, DrawbarN); }
    uint64_t DriveStateHash() const override { return H.WholeStateHash(); }

private:
    FDriveHost& H;
};

/// The draft of the implement at forward speed U [m/s]: DrawbarN x clamp(U / 0.1 m/s, -1, 1) (it resists the
/// motion and never pulls a stopped vehicle backwards).
double ImplementDraftN(double DrawbarN, double U);
/// Drives the host along the setup's route until the follower ends it (done, stuck, off the route) or MaxTimeS.
/// Observe runs after each step; a non-empty string from it ends the drive with that reason (status Stuck).
using FDriveObserver = std::function<std::string(const FRouteFollowerOutput&, const FRouteFollowerState&)>;
FDriveResult DriveRoute(IDrivenVehicle& Vehicle, const FDriveSetup& Setup, const FDriveObserver& Observe = {});
FDriveResult DriveRoute(FDriveHost& Host, const FDriveSetup& Setup, const FDriveObserver& Observe = {});

/// One step's controls for a host from a follower: the core follower's update with the host's pose and speed.
FRouteFollowerOutput UpdateDriver(const FDriveSetup& Setup, const FDriveHost& Host, FRouteFollowerState& State);
FRouteFollowerOutput UpdateDriver(const FDriveSetup& Setup, const IDrivenVehicle& Vehicle, FRouteFollowerState& State);

/// The shipped scenarios: "f21" drives the Maxxum 140 m east across field F21 at 2 m/s in the tutorial's state.
struct FScenario
{
    std::string Name;
    FRoute Route;
    double StartX = 0, StartY = 0, StartYaw = 0;
    double Theta = -1.0;                ///< the water content of the scenario's field, or < 0 for the farm's own
    double FieldMinX = 0, FieldMinY = 0, FieldMaxX = 0, FieldMaxY = 0;
};
std::optional<FScenario> FindScenario(const std::string& Name);
} // namespace Acres::Host
