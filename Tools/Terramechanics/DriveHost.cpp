#include "DriveHost.h"

#include "AcreMap.h"
#include "AcresEngineAdapter.h"

#include <cmath>
#include <cstring>
#include <fmt/core.h>
#include <stdexcept>

namespace Acres::Host
{
namespace
{
FRuntimeOptions RuntimeOptionsOf(const FHostOptions& O)
{
    return {FGroundOptions{O.Choice, O.OptionClass, O.OptionTexture}, O.FarmStepS, O.bAdvanceFarm, O.Weather};
}
} // namespace

FDriveHost::FDriveHost(const FVehicleConfig& Config, const FMapFiles& InMap, FAcresFarmRuntime* InFarm,
                       const FHostOptions& InOptions, double InX, double InY, double InYaw)
    : X(InX), Y(InY), Yaw(InYaw), Vehicle(Config, InMap, InFarm, RuntimeOptionsOf(InOptions)), Options(InOptions)
{
    Vehicle.SetStepPath(InOptions.Step);
    YawInertiaKgM2 = VehicleMassProperties(Config.Vehicle).YawInertiaKgM2; // the engines' too (AcresEngineAdapter.h)
}

void FDriveHost::Step(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    BeginStep(Controls, SteerRad, DrawbarN);
    Vehicle.StepWheelsAlone();
    EndStep();
}

void FDriveHost::BeginStep(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    Drawbar = DrawbarN;
    // The body in the runtime's frame: the host's pitch and pitch rate are nose up, the runtime's right-handed.
    FVehicleBodyState Body;
    Body.XM = X, Body.YM = Y, Body.ZM = Vehicle.VehicleConfig().Vehicle.CgHeightM + Z;
    Body.HeaveM = Z, Body.YawRad = Yaw, Body.PitchRad = -Pitch;
    Body.VelocityMS = {U, V, W};
    Body.AngularVelocityRadS = {0.0, -Q, R};
    FVehicleStepCommand Command;
    Command.Controls = Controls;
    Command.SteerRad = SteerRad;
    Command.DtS = Options.DtS;
    Command.ExternalForwardN = -DrawbarN;
    Vehicle.Begin(Body, Command);
}

void FDriveHost::EndStep()
{
    Vehicle.Finish();
    const FVehicleParameters& Vp = Vehicle.VehicleConfig().Vehicle;
    const FBodyResultant& Resultant = Vehicle.Resultant();
    const double Dt = Options.DtS, M = Vp.MassKg;
    // The wheels' resultant and the drawbar at the hitch (backwards along x, at the hitch height).
    const double SumX = Resultant.ForceN.X - Drawbar, SumY = Resultant.ForceN.Y, SumZ = Resultant.ForceN.Z;
    const double Mz = Resultant.MomentNm.Z;
    const double My = -Resultant.MomentNm.Y - (Vp.CgHeightM + Z - Vp.HitchHeightM) * Drawbar; // nose up
    // Semi-implicit Euler in the body frame.
    U += Dt * (SumX / M + R * V);
    V += Dt * (SumY / M - R * U);
    R += Dt * Mz / YawInertiaKgM2;
    W += Dt * (SumZ / M - GravityMS2);
    Q += Dt * My / Vp.PitchInertiaKgM2;
    if (Vehicle.AtRest(U, V))
        U = V = R = 0.0;
    const FSinCos YawTrig = FSinCos::Of(Yaw);
    const double C2 = YawTrig.Cos, S2 = YawTrig.Sin;
    X += Dt * (U * C2 - V * S2);
    Y += Dt * (U * S2 + V * C2);
    Yaw += Dt * R;
    Z += Dt * W;
    Pitch += Dt * Q;
    TimeS += Dt;
}

uint64_t FDriveHost::BodyHash() const
{
    uint64_t H = FnvOffsetBasis;
    for (double Value : {X, Y, Yaw, U, V, R, Z, W, Pitch, Q, TimeS})
        H = HashDouble(H, Value);
    return H;
}

uint64_t FDriveHost::StateHash() const
{
    return Vehicle.WheelStatesHash(BodyHash());
}

uint64_t FDriveHost::WholeStateHash(bool bWithFarm) const
{
    return Vehicle.StateHash(BodyHash(), bWithFarm);
}

FDriveHost& FDriveFleet::Add(std::unique_ptr<FDriveHost> Host)
{
    Hosts.push_back(std::move(Host));
    FDriveHost& Added = *Hosts.back();
    Fleet.Add(Added.Runtime(), &Added, sizeof(FDriveHost));
    return Added;
}

void FDriveFleet::Step(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    Fleet.Step([&](size_t I) { Hosts[I]->BeginStep(Controls, SteerRad, DrawbarN); },
               [&](size_t I) { Hosts[I]->EndStep(); });
}

void FDriveFleet::StepBatched(const FDriveControls& Controls, double SteerRad, double DrawbarN, size_t BlockVehicles)
{
    Fleet.StepBatched([&](size_t I) { Hosts[I]->BeginStep(Controls, SteerRad, DrawbarN); },
                      [&](size_t I) { Hosts[I]->EndStep(); }, BlockVehicles);
}

bool MakeFarm(const FVehicleConfig& Config, const FMapFiles& Map, const FSoilSelectionContext& Soil,
              FAcresFarmRuntime& Farm, std::string& Error)
{
    return MakeFarmOfMap(Config, Map, Soil, Farm, Error);
}

bool MakeDriveSetup(const FVehicleConfig& Config, const std::vector<FRoutePoint>& Points, double SpeedMS, int Gear,
                    double DrawbarN, double ConeIndexPa, FDriveSetup& Out, std::string& Error)
{
    Out = FDriveSetup{};
    const FVehicleParameters& V = Config.Vehicle;
    Out.DrawbarN = DrawbarN;
    Out.Load = RouteLoad(V, DrawbarN, ConeIndexPa);
    double Speed = SpeedMS;
    if (V.Driveline.Kind == EDrivelineKind::Powershift && Gear < 0)
    {
        const double R = MakeRouteFollowerParams(V, SpeedMS, 0).RearRadiusM;
        Out.GearChoice = ChooseGearForLoad(V.Driveline, R, SpeedMS, Out.Load.TotalN());
        if (Out.GearChoice.Gear < 0)
        {
            Error = "no gear reaches the speed asked";
            return false;
        }
        Gear = Out.GearChoice.Gear;
        Speed = Out.GearChoice.SpeedMS;
    }
    Out.Follower = MakeRouteFollowerParams(V, Speed, Gear);
    FAcresRoute Given;
    return MakeRoute(Points, Given, Error) &&
           PlanRouteTurns(Given, Out.Follower.TurnRadiusM, Out.Follower.TurnRadiusM, Out.Route, Error,
                          Out.Follower.CornerAngleRad);
}

FDriveSetup MakeDriveSetup(const FVehicleConfig& Config, const FRoute& Route, double DrawbarN)
{
    std::vector<FRoutePoint> Points;
    for (const FPoint2& P : Route.Points)
        Points.push_back({P.X, P.Y});
    FDriveSetup S;
    std::string Error;
    if (!MakeDriveSetup(Config, Points, Route.SpeedMS, Route.Gear, DrawbarN, 0.0, S, Error))
        throw std::invalid_argument("route: " + Error);
    return S;
}

double ImplementDraftN(double DrawbarN, double U)
{
    return DrawbarN * std::clamp(U / 0.1, -1.0, 1.0);
}

FRouteFollowerOutput UpdateDriver(const FDriveSetup& Setup, const FDriveHost& H, FRouteFollowerState& State)
{
    return UpdateRouteFollower(Setup.Follower, Setup.Route, {H.X, H.Y, H.Yaw, H.U, H.StepS()}, State);
}

FRouteFollowerOutput UpdateDriver(const FDriveSetup& Setup, const IDrivenVehicle& V, FRouteFollowerState& State)
{
    const FDrivenPose P = V.Pose();
    return UpdateRouteFollower(Setup.Follower, Setup.Route, {P.X, P.Y, P.Yaw, P.U, V.StepS()}, State);
}

namespace
{
// Why a drive makes no progress: the wheels' slip (the ground does not hold the pull), or the driveline's pull.
std::string StuckReason(const IDrivenVehicle& V, const FDriveSetup& S, const FRouteFollowerState& F)
{
    const FAcresVehicleRuntime& H = V.Runtime();
    const FDrivenPose P = V.Pose();
    const double Slip = 0.5 * (H.StepOutput().Forces[RL].SlipValue + H.StepOutput().Forces[RR].SlipValue);
    const double LoadKn = S.Load.TotalN() / 1e3;
    std::string Why;
    if (Slip > S.StallSlip)
        Why = fmt::format("the rear wheels slip {:.2f} (above {:.2f}): the ground does not hold the pull of {:.1f} kN "
                          "(draft {:.1f} + rolling {:.1f} + grade {:.1f})",
                          Slip, S.StallSlip, LoadKn, S.Load.DraftN / 1e3, S.Load.RollingN / 1e3, S.Load.GradeN / 1e3);
    else if (S.GearChoice.Gear >= 0 && !S.GearChoice.bHolds)
        Why = fmt::format("no gear holds the pull of {:.1f} kN: gear {} pulls at most {:.1f} kN", LoadKn,
                          S.GearChoice.Gear, S.GearChoice.PullN / 1e3);
    else
        Why = fmt::format("the vehicle makes no headway at slip {:.2f} under {:.1f} kN of load", Slip, LoadKn);
    return fmt::format("stuck at ({:.1f}, {:.1f}) after {:.1f} s, {:.0f} m along the route's {:.0f} m: less than "
                       "{:g} m of progress in {:g} s; {}",
                       P.X, P.Y, P.TimeS, F.ProgressM, S.Route.LengthM(), S.Follower.StuckProgressM,
                       S.Follower.StuckTimeS, Why);
}
} // namespace

FDriveResult DriveRoute(IDrivenVehicle& V, const FDriveSetup& S, const FDriveObserver& Observe)
{
    FDriveResult R;
    FRouteFollowerState& F = R.Follower;
    while (V.Pose().TimeS < S.MaxTimeS - 1e-9)
    {
        const FRouteFollowerOutput D = UpdateDriver(S, V, F);
        const FDrivenPose P = V.Pose();
        if (F.Status == ERouteStatus::OffRoute)
        {
            R.Reason = fmt::format("the route cannot be followed: the vehicle is {:.1f} m from it at ({:.1f}, {:.1f}) "
                                   "after {:.1f} s, {:.0f} m along its {:.0f} m",
                                   std::abs(F.CrossTrackM), P.X, P.Y, P.TimeS, F.ProgressM, S.Route.LengthM());
            break;
        }
        if (F.Status == ERouteStatus::Stuck)
        {
            R.Reason = StuckReason(V, S, F);
            break;
        }
        if (F.Status == ERouteStatus::Done)
            break;
        V.DriveStep(D.Controls, D.SteerRad, ImplementDraftN(S.DrawbarN, P.U));
        const FDrivenPose After = V.Pose();
        R.DistanceM += std::hypot(After.X - P.X, After.Y - P.Y);
        if (Observe)
            if (std::string Why = Observe(D, F); !Why.empty())
            {
                R.Reason = std::move(Why);
                F.Status = ERouteStatus::OffRoute;
                break;
            }
    }
    R.Status = F.Status;
    return R;
}

FDriveResult DriveRoute(FDriveHost& H, const FDriveSetup& S, const FDriveObserver& Observe)
{
    FHeadlessDriven V(H);
    return DriveRoute(V, S, Observe);
}

std::optional<FScenario> FindScenario(const std::string& Name)
{
    if (Name != "f21")
        return std::nullopt;
    const AcreMap::FBox F21 = AcreMap::FieldBox(2, 1);
    FScenario S;
    S.Name = "f21";
    const double Y = 0.5 * (F21.MinY + F21.MaxY);
    S.StartX = F21.MinX + 40.0;
    S.StartY = Y;
    S.Route.Points = {{S.StartX, Y}, {S.StartX + 140.0, Y}};
    S.Route.SpeedMS = 2.0;
    S.Route.Gear = 3;
    S.Theta = 0.2242; // the tutorial's state of F21 (spec, "Worked Example"; clarification 7)
    S.FieldMinX = F21.MinX, S.FieldMinY = F21.MinY, S.FieldMaxX = F21.MaxX, S.FieldMaxY = F21.MaxY;
    return S;
}
} // namespace Acres::Host
