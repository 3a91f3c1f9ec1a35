#include "DriveHost.h"

#include "AcreMap.h"

#include <cmath>
#include <cstring>

namespace Acres::Host
{
FDriveHost::FDriveHost(const FVehicleConfig& Config, const FMapFiles& InMap, FAcresFarmRuntime* InFarm,
                       const FHostOptions& InOptions, double InX, double InY, double InYaw)
    : X(InX), Y(InY), Yaw(InYaw), Wheels(MakeVehicleWheels(Config.Vehicle)), VehicleConfig(Config), Map(InMap),
      Farm(InFarm), Options(InOptions)
{
    Context = MakeGroundContext(VehicleConfig, Map, Farm, &OwnRuts,
                                FGroundOptions{Options.Choice, Options.OptionClass, Options.OptionTexture});
    for (int I = 0; I < WheelCount; ++I)
    {
        StaticCompression[I] = StaticCompressionM(Wheels.Params[I]);
        Last.Prepared[I].ContactLengthM = 0.3;
    }
    const FVehicleParameters& Vp = VehicleConfig.Vehicle;
    YawInertiaKgM2 = Vp.MassKg * (Vp.WheelbaseM * Vp.WheelbaseM + Vp.Rear.TrackM * Vp.Rear.TrackM) / 12.0 * 1.6;
}

double FDriveHost::WheelX(int I) const { return VehicleConfig.Vehicle.WheelForwardOfCgM(I); }

double FDriveHost::WheelY(int I) const { return VehicleConfig.Vehicle.WheelLeftOfCgM(I); }

void FDriveHost::Step(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    BeginStep(Controls, SteerRad, DrawbarN);
    StepWheels(Options.Step, VehicleConfig.Vehicle, Wheels, In, Last);
    EndStep();
}

void FDriveHost::PrefetchGround() const
{
    for (int I = 0; I < WheelCount; ++I)
        PrefetchGroundUnderWheel(Context, SoilInputs[I]);
}

FWheelBatchItem FDriveHost::BatchItem() { return {&VehicleConfig.Vehicle, &Wheels, &In, &Last}; }

void FDriveHost::BeginStep(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    const FVehicleParameters& Vp = VehicleConfig.Vehicle;
    const double Dt = Options.DtS;
    const FSinCos YawTrig = YawMemo.Of(Yaw);
    const double Cy = YawTrig.Cos, Sy = YawTrig.Sin;
    Drawbar = DrawbarN;
    In.Controls = Controls;
    In.DtS = Dt;
    const double SinPitch = std::sin(Pitch), CosPitch = std::cos(Pitch); // once for the four wheels
    for (int I = 0; I < WheelCount; ++I)
    {
        const double Xi = WheelX(I), Yi = WheelY(I);
        Steer[I] = IsFrontWheel(I) ? SteerRad : 0.0;
        const double Heading = Yaw + Steer[I];
        ContactPoints[I] = {X + Xi * Cy - Yi * Sy, Y + Xi * Sy + Yi * Cy};
        // Contact-point velocity in the body frame, then in the wheel frame (v_y to the wheel's right).
        const double Vcx = U - R * Yi + Q * (Vp.CgHeightM + Z), Vcy = V + R * Xi;
        const FSinCos& SteerTrig = SteerMemo[I].Of(Steer[I]);
        const double Cs = SteerTrig.Cos, Ss = SteerTrig.Sin;
        FWheelKinematics& K = In.Motion[I];
        K.VxMS = Vcx * Cs + Vcy * Ss;
        K.VyMS = -(-Vcx * Ss + Vcy * Cs);
        K.CompressionM = StaticCompression[I] - Z - Xi * SinPitch;
        K.CompressionRateMS = -(W + Xi * Q * CosPitch);
        const FPoint2 Read = RutReadPoint(ContactPoints[I].X, ContactPoints[I].Y, ReadMemo[I].Of(Heading),
                                          WheelFootprint(Last.Prepared[I], 0.0));
        if (Options.Step == EStepPath::Reference)
            LastGround[I] = GroundUnderWheel(Context, ContactPoints[I].X, ContactPoints[I].Y, Read.X, Read.Y,
                                             VehicleConfig.MaxSinkageM());
        else
            UpdateGroundUnderWheel(Context, ContactPoints[I].X, ContactPoints[I].Y, Read.X, Read.Y,
                                   VehicleConfig.MaxSinkageM(), SoilInputs[I], LastGround[I]);
        In.Ground[I] = &LastGround[I].Sample;
    }
    for (int I = 0; I < WheelCount; ++I)
        BeforeShear[I] = Wheels.States[I].ShearDisplacementM;
}

void FDriveHost::EndStep()
{
    const FVehicleParameters& Vp = VehicleConfig.Vehicle;
    const double Dt = Options.DtS, M = Vp.MassKg, DrawbarN = Drawbar;
    const FDriveControls& Controls = In.Controls;

    // Wheel forces into the body frame: F_x along the wheel, F_y to its right.
    double Fx[WheelCount], Fy[WheelCount];
    double Drag = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FSinCos& SteerTrig = SteerMemo[I].Of(Steer[I]);
        const double Cs = SteerTrig.Cos, Ss = SteerTrig.Sin;
        const double Long = Last.Forces[I].LongitudinalForceN, Left = -Last.Forces[I].LateralForceN;
        Fx[I] = Long * Cs - Left * Ss;
        Fy[I] = Long * Ss + Left * Cs;
        Drag += Last.Prepared[I].WaterDragN.X;
    }
    if (Controls.Brake > 0.0)
    {
        const FStandstillHold Hold = StandstillHold(Last.Prepared, Wheels.States, U, Drag - DrawbarN, M, Dt);
        if (Hold.bHeld)
            for (int I = 0; I < WheelCount; ++I)
            {
                Fx[I] = Hold.LongitudinalForceN[I];
                Wheels.States[I].ShearDisplacementM = BeforeShear[I];
            }
    }
    double SumX = Drag - DrawbarN, SumY = 0.0, SumZ = 0.0, Mz = 0.0, My = -(Vp.CgHeightM + Z - Vp.HitchHeightM) * DrawbarN;
    for (int I = 0; I < WheelCount; ++I)
    {
        const double Xi = WheelX(I), Yi = WheelY(I);
        SumX += Fx[I];
        SumY += Fy[I];
        SumZ += Last.Prepared[I].LoadN;
        Mz += Xi * Fy[I] - Yi * Fx[I];
        My += Xi * Last.Prepared[I].LoadN + (Vp.CgHeightM + Z + Last.Prepared[I].WheelDepthM) * Fx[I];
    }
    // Semi-implicit Euler in the body frame.
    U += Dt * (SumX / M + R * V);
    V += Dt * (SumY / M - R * U);
    R += Dt * Mz / YawInertiaKgM2;
    W += Dt * (SumZ / M - GravityMS2);
    Q += Dt * My / Vp.PitchInertiaKgM2;
    if (Controls.Brake > 0.0 && std::abs(U) < StandstillHoldSpeedMS && std::abs(V) < StandstillHoldSpeedMS)
    {
        bool bAllHeld = true;
        for (int I = 0; I < WheelCount; ++I)
            bAllHeld = bAllHeld && (!Last.Prepared[I].bContact || Wheels.States[I].SpeedRadS == 0.0);
        if (bAllHeld)
            U = V = R = 0.0;
    }
    const FSinCos YawTrig = YawMemo.Of(Yaw);
    const double C2 = YawTrig.Cos, S2 = YawTrig.Sin;
    X += Dt * (U * C2 - V * S2);
    Y += Dt * (U * S2 + V * C2);
    Yaw += Dt * R;
    Z += Dt * W;
    Pitch += Dt * Q;
    TimeS += Dt;

    // The ruts: into the farm on the mapped surface, else into the vehicle's own map.
    for (int I = 0; I < WheelCount; ++I)
    {
        const FPreparedWheel& P = Last.Prepared[I];
        if (!P.bContact || P.Model == EGroundModel::Hard || !LastGround[I].bReadsRuts)
            continue;
        const FFootprint F = WheelFootprint(P, Dt * In.Motion[I].VxMS);
        const FSinCos& Heading = PressMemo[I].Of(Yaw + Steer[I]);
        const double Width = Wheels.Params[I].Tyre.WidthM;
        const bool bPlain = Options.Step == EStepPath::Reference; // every press walked, no hint
        FRutMap::FHint* Hint = bPlain ? nullptr : &PressHints[I];
        FRutMap::FPressMemo* Memo = bPlain ? nullptr : &PressMemos[I];
        if (Farm)
            Farm->Wheel(ContactPoints[I].X, ContactPoints[I].Y, Heading, F.BackM, F.AheadM, Width, P.WheelDepthM, Hint,
                        Memo);
        else
            OwnRuts.PressFootprint(ContactPoints[I].X, ContactPoints[I].Y, Heading, F.BackM, F.AheadM, Width,
                                   P.WheelDepthM, Hint, Memo);
    }
    FarmClock += Dt;
    if (Farm && Options.bAdvanceFarm && FarmClock >= Options.FarmStepS)
    {
        Farm->Advance(FarmClock, Options.Weather);
        FarmClock = 0.0;
    }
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
    H = HashDouble(H, static_cast<double>((Farm ? Farm->Ruts() : OwnRuts).Hash()));
    if (Farm && bWithFarm)
        H = HashDouble(H, static_cast<double>(Farm->Hash()));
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
    double MaxX = 0, MaxY = 0;
    if (Map.bHasPolygons)
        for (const FSurfacePolygon& P : Map.Polygons.Polygons())
            MaxX = std::max(MaxX, P.MaxX), MaxY = std::max(MaxY, P.MaxY);
    else if (Map.bHasSurvey)
        MaxX = Map.SurveyGrid.OriginXM + Map.SurveyGrid.Width * Map.SurveyGrid.CellM,
        MaxY = Map.SurveyGrid.OriginYM + Map.SurveyGrid.Height * Map.SurveyGrid.CellM;
    else
    {
        Error = "the map has no surface polygons and no survey grid: no farm";
        return false;
    }
    if (!(MaxX / WaterCellM < 1e6 && MaxY / WaterCellM < 1e6))
    {
        // Beyond what a uint32 cell count holds; FAcresFarmRuntime::Init limits the grid to 50 million cells anyway.
        Error = "the map spans " + std::to_string(MaxX) + " m x " + std::to_string(MaxY) +
                " m: the farm's water grid needs 1 .. 50 million cells of 4 m";
        return false;
    }
    const FSurfaceSource Source = Map.Source();
    FFarmLayout L;
    L.Width = static_cast<uint32_t>(std::ceil(MaxX / WaterCellM));
    L.Height = static_cast<uint32_t>(std::ceil(MaxY / WaterCellM));
    L.ClassAt = [&](double X, double Y) -> const FSoilClass* {
        const FSurfaceSelection S = SampleSurface(Config, FSurfaceChoice{}, Source, X, Y);
        if (!S.Template || !S.Template->bDeformable)
            return nullptr;
        return SoilLibraryClassAt(Soil, X, Y).Class;
    };
    L.TrafficCompactionAt = [&](double X, double Y) {
        const FSurfaceSelection S = SampleSurface(Config, FSurfaceChoice{}, Source, X, Y);
        return S.Template ? S.Template->TrafficCompaction : 0.0;
    };
    return Farm.Init(L, Error);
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
