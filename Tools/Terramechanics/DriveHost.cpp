#include "DriveHost.h"

#include "AcreMap.h"

#include <cmath>
#include <cstring>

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
    : FAcresVehicleRuntime(Config, InMap, InFarm, RuntimeOptionsOf(InOptions)), X(InX), Y(InY), Yaw(InYaw),
      Options(InOptions)
{
    StepPath = InOptions.Step;
    const FVehicleParameters& Vp = Config.Vehicle;
    YawInertiaKgM2 = Vp.MassKg * (Vp.WheelbaseM * Vp.WheelbaseM + Vp.Rear.TrackM * Vp.Rear.TrackM) / 12.0 * 1.6;
}

void FDriveHost::Step(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    BeginStep(Controls, SteerRad, DrawbarN);
    StepWheelsAlone();
    EndStep();
}

void FDriveHost::BeginStep(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    Drawbar = DrawbarN;
    // The body in the runtime's frame: the host's pitch and pitch rate are nose up, the runtime's right-handed.
    FVehicleBodyState Body;
    Body.XM = X, Body.YM = Y, Body.ZM = VehicleConfig().Vehicle.CgHeightM + Z;
    Body.HeaveM = Z, Body.YawRad = Yaw, Body.PitchRad = -Pitch;
    Body.VelocityMS = {U, V, W};
    Body.AngularVelocityRadS = {0.0, -Q, R};
    FVehicleStepCommand Command;
    Command.Controls = Controls;
    Command.SteerRad = SteerRad;
    Command.DtS = Options.DtS;
    Command.ExternalForwardN = -DrawbarN;
    Begin(Body, Command);
}

void FDriveHost::EndStep()
{
    Finish();
    const FVehicleParameters& Vp = VehicleConfig().Vehicle;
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
    if (AtRest(U, V))
        U = V = R = 0.0;
    const FSinCos YawTrig = YawMemo.Of(Yaw);
    const double C2 = YawTrig.Cos, S2 = YawTrig.Sin;
    X += Dt * (U * C2 - V * S2);
    Y += Dt * (U * S2 + V * C2);
    Yaw += Dt * R;
    Z += Dt * W;
    Pitch += Dt * Q;
    TimeS += Dt;
}

uint64_t FDriveHost::StateHash() const
{
    uint64_t H = FnvOffsetBasis;
    for (double Value : {X, Y, Yaw, U, V, R, Z, W, Pitch, Q, TimeS})
        H = HashDouble(H, Value);
    for (const FWheelState& S : Wheels.States)
        for (double Value : {S.SpeedRadS, S.ShearDisplacementM, S.SlipLag, S.LateralForceN})
            H = HashDouble(H, Value);
    return H;
}

uint64_t FDriveHost::WholeStateHash(bool bWithFarm) const
{
    uint64_t H = StateHash();
    H = HashDouble(H, Wheels.Driveline.EngineSpeedRadS);
    H = HashDouble(H, Wheels.Driveline.AxleTorqueNm);
    H = HashDouble(H, Wheels.Driveline.bClutchLocked ? 1.0 : 0.0);
    const FAcresFarmRuntime* TheFarm = FarmRuntime();
    H = HashDouble(H, static_cast<double>((TheFarm ? TheFarm->Ruts() : OwnRuts).Hash()));
    if (TheFarm && bWithFarm)
        H = HashDouble(H, static_cast<double>(TheFarm->Hash()));
    return H;
}

FDriveHost& FDriveFleet::Add(std::unique_ptr<FDriveHost> Host)
{
    Hosts.push_back(std::move(Host));
    Items.reserve(Hosts.size());
    return *Hosts.back();
}

void FDriveFleet::Prefetch(size_t I) const
{
    // Two deep: the state of the vehicle after next, and the ground of the next one (its state is in the cache).
    if (I + 2 < Hosts.size())
        PrefetchBytes(Hosts[I + 2].get(), sizeof(FDriveHost));
    if (I + 1 < Hosts.size())
        Hosts[I + 1]->PrefetchGround();
}

void FDriveFleet::Step(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    for (size_t I = 0; I < Hosts.size(); ++I)
    {
        Prefetch(I);
        Hosts[I]->Step(Controls, SteerRad, DrawbarN);
    }
}

void FDriveFleet::StepBatched(const FDriveControls& Controls, double SteerRad, double DrawbarN, size_t BlockVehicles)
{
    const size_t Block = std::max<size_t>(1, BlockVehicles);
    for (size_t First = 0; First < Hosts.size(); First += Block)
    {
        const size_t End = std::min(Hosts.size(), First + Block);
        Items.clear();
        for (size_t I = First; I < End; ++I)
        {
            Prefetch(I);
            Hosts[I]->BeginStep(Controls, SteerRad, DrawbarN);
            Items.push_back(Hosts[I]->BatchItem());
        }
        StepWheelsBatch(Items);
        for (size_t I = First; I < End; ++I)
            Hosts[I]->EndStep(); // the block's hosts and rut chunks are in the cache since BeginStep
    }
}

bool MakeFarm(const FVehicleConfig& Config, const FMapFiles& Map, const FSoilSelectionContext& Soil,
              FAcresFarmRuntime& Farm, std::string& Error)
{
    return MakeFarmOfMap(Config, Map, Soil, Farm, Error);
}

FDriverOutput FollowRoute(const FDriveHost& Host, const FRoute& Route, size_t& Next)
{
    FDriverOutput Out;
    const FVehicleParameters& V = Host.Config().Vehicle;
    // Advance along the route: the next point at least 6 m ahead (pure pursuit look-ahead).
    const double LookAhead = 6.0;
    while (Next < Route.Points.size() &&
           std::hypot(Route.Points[Next].X - Host.X, Route.Points[Next].Y - Host.Y) < LookAhead &&
           Next + 1 < Route.Points.size())
        ++Next;
    const bool bLast = Next + 1 >= Route.Points.size();
    const FPoint2& Target = Route.Points[std::min(Next, Route.Points.size() - 1)];
    const double Dx = Target.X - Host.X, Dy = Target.Y - Host.Y;
    const double Distance = std::hypot(Dx, Dy);
    // Past the last point (it lies behind the vehicle) or close to it: stop.
    const double Ahead = Dx * std::cos(Host.Yaw) + Dy * std::sin(Host.Yaw);
    if (bLast && (Distance < 1.0 || Ahead < 0.0))
    {
        Out.Controls.Brake = 1.0;
        Out.Controls.Gear = -1;
        Out.bDone = std::abs(Host.U) < 0.01;
        return Out;
    }
    const double Alpha = std::atan2(Dy, Dx) - Host.Yaw;
    Out.SteerRad = std::clamp(std::atan2(2.0 * V.WheelbaseM * std::sin(Alpha), std::max(LookAhead, Distance)), -0.6, 0.6);
    Out.Controls.Gear = Route.Gear;
    Out.Controls.Throttle = std::clamp(0.9 + 2.0 * (Route.SpeedMS - Host.U), 0.0, 1.0);
    return Out;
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
