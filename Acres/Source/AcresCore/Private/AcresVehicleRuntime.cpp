#include "AcresVehicleRuntime.h"
#include "AcresRutMapFast.h"
#include "AcresSimModelFast.h"
#include "AcresVehicleStepFast.h"
#include "AcresWheelGroundFast.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace Acres
{
/// The fast step's caches (each wheel's flexible sinkage and threshold load), each wheel's ground look-up inputs and
/// rut hints, its rut press cursor, and the cos and sin of the yaw, the steering and the heading where the rut is read
/// and pressed (computed again only when the angle changes; driving straight, never). Caches, hints and memos: a
/// fresh scratch gives the same bits.
struct FAcresVehicleRuntime::FRuntimeScratch
{
    FVehicleStepCaches StepCaches;
    std::array<FSoilInputs, WheelCount> SoilInputs;
    std::array<FRutPresser, WheelCount> Pressers;
    FSinCosMemo YawMemo;
    std::array<FSinCosMemo, WheelCount> SteerMemo, ReadMemo, PressMemo;
};

FAcresVehicleRuntime::FAcresVehicleRuntime(const FVehicleConfig& Config, const FMapFiles& Map,
                                           FAcresFarmRuntime* InFarm, const FRuntimeOptions& InOptions)
    : SharedConfig(Config), Farm(InFarm), RuntimeOptions(InOptions), VehicleWheels(MakeVehicleWheels(Config.Vehicle))
{
    Context = MakeGroundContext(SharedConfig, Map, Farm, &VehicleRuts, RuntimeOptions.Ground);
    Init();
}

FAcresVehicleRuntime::FAcresVehicleRuntime(const FVehicleConfig& Config, IWheelGroundSource& InSource)
    : SharedConfig(Config), Source(&InSource), VehicleWheels(MakeVehicleWheels(Config.Vehicle))
{
    Context.Config = &SharedConfig;
    Context.VehicleRuts = &VehicleRuts;
    Init();
}

FAcresVehicleRuntime::~FAcresVehicleRuntime() = default;

void FAcresVehicleRuntime::Init()
{
    Scratch = std::make_unique<FRuntimeScratch>();
    for (int I = 0; I < WheelCount; ++I)
    {
        StaticCompression[I] = StaticCompressionM(VehicleWheels.Params[I]);
        Output.Prepared[I].ContactLengthM = 0.3; // the first step's rut read point (no contact yet)
    }
}

void FAcresVehicleRuntime::StepVehicle(const FVehicleBodyState& InBody, const FVehicleStepCommand& InCommand)
{
    Begin(InBody, InCommand);
    StepWheelsAlone();
    Finish();
}

void FAcresVehicleRuntime::StepWheelsAlone()
{
    if (Path == EStepPath::Reference)
        StepWheelsReference(SharedConfig.Vehicle, VehicleWheels, Input, Output);
    else
        StepWheels(SharedConfig.Vehicle, VehicleWheels, Input, Output, Scratch->StepCaches);
}

void FAcresVehicleRuntime::StepWheelsBatch(std::span<FAcresVehicleRuntime* const> Runtimes)
{
    static thread_local std::vector<FWheelBatchItem> Items; // kept: no allocation per step
    Items.clear();
    for (FAcresVehicleRuntime* R : Runtimes)
        Items.push_back({&R->SharedConfig.Vehicle, &R->VehicleWheels, &R->Input, &R->Output, &R->Scratch->StepCaches});
    Acres::StepWheelsBatch(Items);
}

uint64_t FAcresVehicleRuntime::WheelStatesHash(uint64_t H) const
{
    for (const FWheelState& S : VehicleWheels.States)
        for (double Value : {S.SpeedRadS, S.ShearDisplacementM, S.SlipLag, S.LateralForceN})
            H = HashDouble(H, Value);
    return H;
}

uint64_t FAcresVehicleRuntime::StateHash(uint64_t Seed, bool bWithFarm) const
{
    uint64_t H = WheelStatesHash(Seed);
    H = HashDouble(H, VehicleWheels.Driveline.EngineSpeedRadS);
    H = HashDouble(H, VehicleWheels.Driveline.AxleTorqueNm);
    H = HashDouble(H, VehicleWheels.Driveline.bClutchLocked ? 1.0 : 0.0);
    H = HashDouble(H, static_cast<double>((Farm ? Farm->Ruts() : VehicleRuts).Hash()));
    H = HashDouble(H, FarmClock); // the time since the farm's last water step: when the next one comes
    if (Farm && bWithFarm)
        H = HashDouble(H, static_cast<double>(Farm->Hash()));
    return H;
}

void FAcresVehicleRuntime::PrefetchGround() const
{
    PrefetchBytes(&Scratch->StepCaches, sizeof(FVehicleStepCaches)); // the step reads them after Begin
    if (!Source)
        for (int I = 0; I < WheelCount; ++I)
            PrefetchGroundUnderWheel(Context, Scratch->SoilInputs[I]);
}

void FAcresVehicleRuntime::Begin(const FVehicleBodyState& InBody, const FVehicleStepCommand& InCommand)
{
    StepBody = InBody;
    StepCommand = InCommand;
    const FVehicleParameters& Vp = SharedConfig.Vehicle;
    const FSinCos YawTrig = Scratch->YawMemo.Of(StepBody.YawRad);
    const double Cy = YawTrig.Cos, Sy = YawTrig.Sin;
    Input.Controls = StepCommand.Controls;
    Input.DtS = StepCommand.DtS;
    Input.bPrescribedSpeeds = StepCommand.bPrescribedSpeeds;
    Input.PrescribedSpeedRadS = StepCommand.PrescribedSpeedRadS;
    const double U = StepBody.VelocityMS.X, V = StepBody.VelocityMS.Y, W = StepBody.VelocityMS.Z;
    const double P = StepBody.AngularVelocityRadS.X, Q = StepBody.AngularVelocityRadS.Y, R = StepBody.AngularVelocityRadS.Z;
    const double SinPitch = std::sin(StepBody.PitchRad), CosPitch = std::cos(StepBody.PitchRad); // once for the four wheels
    const double SinRoll = std::sin(StepBody.RollRad), CosRoll = std::cos(StepBody.RollRad);
    const double ContactBelowCgM = Vp.CgHeightM + StepBody.HeaveM;
    for (int I = 0; I < WheelCount; ++I)
    {
        const double Xi = Vp.WheelForwardOfCgM(I), Yi = Vp.WheelLeftOfCgM(I);
        Steer[I] = IsFrontWheel(I) ? StepCommand.SteerRad : 0.0;
        const double Heading = StepBody.YawRad + Steer[I];
        // The contact's plan position: the wheel's offset turned by the yaw (pitch and roll move it by a few cm).
        Contacts[I] = {StepBody.XM + Xi * Cy - Yi * Sy, StepBody.YM + Xi * Sy + Yi * Cy};
        // The contact point's velocity in the body frame, v + omega x r with r = (x_i, y_i, -(h_cg + heave)), then in
        // the wheel frame of the spec (v_x along the wheel, v_y to its right).
        const double Vcx = U - R * Yi - Q * ContactBelowCgM, Vcy = V + R * Xi + P * ContactBelowCgM;
        const FSinCos& SteerTrig = Scratch->SteerMemo[I].Of(Steer[I]);
        const double Cs = SteerTrig.Cos, Ss = SteerTrig.Sin;
        FWheelKinematics& K = Input.Motion[I];
        K.VxMS = Vcx * Cs + Vcy * Ss;
        K.VyMS = -(-Vcx * Ss + Vcy * Cs);
        // The spring's compression: the static one, less the heave, plus the pitch (nose down presses the fronts) and
        // the roll (left side up relieves the left wheels), plus the ground's rise under the wheel; its rate from the
        // mount's vertical velocity w + (omega x r)_z.
        K.CompressionM = StaticCompression[I] - StepBody.HeaveM + Xi * SinPitch - Yi * SinRoll + StepBody.GroundRiseM[I];
        K.CompressionRateMS = -(W - Xi * Q * CosPitch + Yi * P * CosRoll);
        const FPoint2 Read = RutReadPoint(Contacts[I].X, Contacts[I].Y, Scratch->ReadMemo[I].Of(Heading),
                                          WheelFootprint(Output.Prepared[I], 0.0));
        if (Source)
            Source->SampleWheel(I, Contacts[I], Read, Grounds[I]);
        else if (Path == EStepPath::Reference)
            Grounds[I] = GroundUnderWheel(Context, Contacts[I].X, Contacts[I].Y, Read.X, Read.Y,
                                          SharedConfig.MaxSinkageM()); // afresh: no reuse of the soil state
        else
            UpdateGroundUnderWheel(Context, Contacts[I].X, Contacts[I].Y, Read.X, Read.Y,
                                   SharedConfig.MaxSinkageM(), Scratch->SoilInputs[I], Grounds[I]);
        Input.Ground[I] = &Grounds[I].Sample;
    }
    for (int I = 0; I < WheelCount; ++I)
        BeforeShear[I] = VehicleWheels.States[I].ShearDisplacementM;
}

void FAcresVehicleRuntime::Finish()
{
    const FVehicleParameters& Vp = SharedConfig.Vehicle;
    const double Dt = StepCommand.DtS;

    // Each wheel's tyre force and water drag into the body frame. Both are in the wheel frame (x along the wheel, y to
    // its right): turned by the steering angle, with y to the left.
    double Fx[WheelCount], Fy[WheelCount];
    double DragX = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FSinCos& SteerTrig = Scratch->SteerMemo[I].Of(Steer[I]);
        const double Cs = SteerTrig.Cos, Ss = SteerTrig.Sin;
        const double Long = Output.Forces[I].LongitudinalForceN, Left = -Output.Forces[I].LateralForceN;
        Fx[I] = Long * Cs - Left * Ss;
        Fy[I] = Long * Ss + Left * Cs;
        // Spec, "Standing Water": F_w acts on the wheel, the whole vector (issue 17: its lateral part and its moment).
        const FVec2 Drag = Output.Prepared[I].WaterDragN;
        const double DragLeft = -Drag.Y;
        Applied[I].WaterDragN = {Drag.X * Cs - DragLeft * Ss, Drag.X * Ss + DragLeft * Cs, 0.0};
        DragX += Applied[I].WaterDragN.X;
    }
    // The standstill hold (AcresVehicleModel.h): the tyre forces along the chassis that stop it in this step.
    bHeldLastStep = false;
    if (!Input.bPrescribedSpeeds && Input.Controls.Brake > 0.0)
    {
        const FStandstillHold Hold = StandstillHold(Output.Prepared, VehicleWheels.States, StepBody.VelocityMS.X,
                                                    DragX + StepCommand.ExternalForwardN, Vp.MassKg, Dt);
        if (Hold.bHeld)
        {
            bHeldLastStep = true;
            for (int I = 0; I < WheelCount; ++I)
            {
                Fx[I] = Hold.LongitudinalForceN[I];
                VehicleWheels.States[I].ShearDisplacementM = BeforeShear[I]; // the contact does not slide
                Output.Forces[I].LongitudinalForceN = Fx[I];
                Output.Forces[I].ShearForceN = Fx[I];
                Output.Forces[I].EffectiveResistanceN = 0.0;
            }
        }
    }
    // The forces at the contacts (the bottom of the rut) and their sum and moment about the centre of gravity:
    // M = sum r x F with r = (x_i, y_i, -h_i), h_i = h_cg + heave + z_w - rise.
    FBodyResultant Sum;
    double PitchUp = 0.0; // sum x_i N + h_i F_x, the nose-up moment
    for (int I = 0; I < WheelCount; ++I)
    {
        const FPreparedWheel& P = Output.Prepared[I];
        const double Xi = Vp.WheelForwardOfCgM(I), Yi = Vp.WheelLeftOfCgM(I);
        const double Hi = Vp.CgHeightM + StepBody.HeaveM + P.WheelDepthM - StepBody.GroundRiseM[I];
        FWheelAppliedForce& A = Applied[I];
        A.ForceN = {Fx[I] + A.WaterDragN.X, Fy[I] + A.WaterDragN.Y, P.LoadN};
        A.PointM = {Xi, Yi, -Hi};
        Sum.ForceN.X += A.ForceN.X;
        Sum.ForceN.Y += A.ForceN.Y;
        Sum.ForceN.Z += A.ForceN.Z;
        Sum.MomentNm.X += Yi * A.ForceN.Z + Hi * A.ForceN.Y;
        Sum.MomentNm.Z += Xi * A.ForceN.Y - Yi * A.ForceN.X;
        PitchUp += Xi * A.ForceN.Z + Hi * A.ForceN.X;
    }
    Sum.MomentNm.Y = -PitchUp;
    BodyResultant = Sum;

    // The ruts: into the farm on the mapped surface, else into the vehicle's own map.
    for (int I = 0; I < WheelCount; ++I)
    {
        const FPreparedWheel& P = Output.Prepared[I];
        if (!P.bContact || P.Model == EGroundModel::Hard || !Grounds[I].bReadsRuts)
            continue;
        const FFootprint F = WheelFootprint(P, Dt * Input.Motion[I].VxMS);
        const FSinCos& Heading = Scratch->PressMemo[I].Of(StepBody.YawRad + Steer[I]);
        const double Width = VehicleWheels.Params[I].Tyre.WidthM;
        FRutMap& Ruts = Farm ? Farm->Ruts() : VehicleRuts;
        if (Path == EStepPath::Reference) // every press walked, no cursor
            Ruts.PressFootprint(Contacts[I].X, Contacts[I].Y, Heading, F.BackM, F.AheadM, Width, P.WheelDepthM);
        else
            Scratch->Pressers[I].Press(Ruts, Contacts[I].X, Contacts[I].Y, Heading, F.BackM, F.AheadM, Width,
                                       P.WheelDepthM);
    }
    // The farm's water model, when this vehicle owns the farm.
    FarmClock += Dt;
    if (Farm && RuntimeOptions.bAdvanceFarm && FarmClock >= RuntimeOptions.FarmStepS)
    {
        Farm->Advance(FarmClock, RuntimeOptions.Weather);
        FarmClock = 0.0;
    }
    ClockS += Dt;
    ++StepCount;
    if (SnapshotChannel)
        PublishSnapshot();
}

void FAcresVehicleRuntime::PublishSnapshot()
{
    FVehicleSnapshot S;
    S.Step = StepCount;
    S.TimeS = ClockS;
    S.ContactPoints = Contacts;
    for (int I = 0; I < WheelCount; ++I)
    {
        S.DebugLines[I] = DebugLine(I);
        S.LogRows[I] = SessionLogRowOf(I, ClockS, Grounds[I], Output, Contacts[I], StepBody.VelocityMS.X);
        S.LogRows[I].RollRad = StepBody.RollRad;
        S.LogRows[I].PitchRad = StepBody.PitchRad;
    }
    SnapshotChannel->Publish(S);
}

FWorldForce FAcresVehicleRuntime::WorldForce(int I) const
{
    // World = R_z(yaw) R_y(pitch) R_x(roll) body.
    const double Cy = std::cos(StepBody.YawRad), Sy = std::sin(StepBody.YawRad);
    const double Cp = std::cos(StepBody.PitchRad), Sp = std::sin(StepBody.PitchRad);
    const double Cr = std::cos(StepBody.RollRad), Sr = std::sin(StepBody.RollRad);
    const auto Rotate = [&](const FCoreVector& B) {
        const double Y1 = B.Y * Cr - B.Z * Sr, Z1 = B.Y * Sr + B.Z * Cr; // roll about x
        const double X2 = B.X * Cp + Z1 * Sp, Z2 = -B.X * Sp + Z1 * Cp;  // pitch about y
        return FCoreVector{X2 * Cy - Y1 * Sy, X2 * Sy + Y1 * Cy, Z2};    // yaw about z
    };
    const FCoreVector Arm = Rotate(Applied[I].PointM);
    return {Rotate(Applied[I].ForceN), {StepBody.XM + Arm.X, StepBody.YM + Arm.Y, StepBody.ZM + Arm.Z}};
}

bool FAcresVehicleRuntime::WheelsHeldByBrakes() const
{
    if (!(Input.Controls.Brake > 0.0))
        return false;
    for (int I = 0; I < WheelCount; ++I)
        if (Output.Prepared[I].bContact && VehicleWheels.States[I].SpeedRadS != 0.0)
            return false;
    return true;
}

bool FAcresVehicleRuntime::AtRest(double ForwardMS, double LeftMS) const
{
    return std::abs(ForwardMS) < StandstillHoldSpeedMS && std::abs(LeftMS) < StandstillHoldSpeedMS &&
           WheelsHeldByBrakes();
}

std::string FAcresVehicleRuntime::DebugLine(int I) const
{
    static constexpr const char* Names[WheelCount] = {"FL", "FR", "RL", "RR"};
    const FWheelGround& G = Grounds[I];
    const FPreparedWheel& P = Output.Prepared[I];
    const char* Surface = G.Surface.Template ? G.Surface.Template->Name.c_str() : "stand";
    const char* Class = G.Class ? G.Class->Id
                                : (G.Sample.Model == EGroundModel::LegacySoil ? "legacy" : "-");
    const double ConeIndexMPa = G.Sample.Model == EGroundModel::SoilLibrary ? G.Sample.Soil.ConeIndexPa / 1e6 : 0.0;
    char Line[200];
    std::snprintf(Line, sizeof Line, "%s %s%s  class %s  theta %.3f  CI %.2f MPa  sinkage %.2f cm  slip %.3f",
                  Names[I], Surface, G.Surface.bMapped && G.Surface.Template ? " (mapped)" : "", Class,
                  G.Sample.Theta, ConeIndexMPa, 100.0 * P.WheelDepthM, Output.Forces[I].SlipValue);
    return Line;
}

FVehicleBodyState BodyStateFromWorld(const FVehicleParameters& Vehicle, const FCoreVector& CgM, double YawRad,
                                     double PitchRad, double RollRad, const FCoreVector& V,
                                     const FCoreVector& Omega, const std::array<double, WheelCount>& GroundZM)
{
    const double Cy = std::cos(YawRad), Sy = std::sin(YawRad), Cp = std::cos(PitchRad), Sp = std::sin(PitchRad);
    const double Cr = std::cos(RollRad), Sr = std::sin(RollRad);
    // R^T = R_x(-roll) R_y(-pitch) R_z(-yaw): the world vector into the body frame.
    const auto ToBody = [&](const FCoreVector& W) {
        const double X1 = W.X * Cy + W.Y * Sy, Y1 = -W.X * Sy + W.Y * Cy;  // yaw back
        const double X2 = X1 * Cp - W.Z * Sp, Z2 = X1 * Sp + W.Z * Cp;    // pitch back
        return FCoreVector{X2, Y1 * Cr + Z2 * Sr, -Y1 * Sr + Z2 * Cr};     // roll back
    };
    double Mean = 0.0;
    for (double Z : GroundZM)
        Mean += Z / WheelCount;
    FVehicleBodyState B;
    B.XM = CgM.X, B.YM = CgM.Y, B.ZM = CgM.Z;
    B.HeaveM = CgM.Z - Mean - Vehicle.CgHeightM;
    B.YawRad = YawRad, B.PitchRad = PitchRad, B.RollRad = RollRad;
    B.VelocityMS = ToBody(V);
    B.AngularVelocityRadS = ToBody(Omega);
    for (int I = 0; I < WheelCount; ++I)
        B.GroundRiseM[I] = GroundZM[I] - Mean;
    return B;
}

bool MakeFarmOfMap(const FVehicleConfig& Config, const FMapFiles& Map, const FSoilSelectionContext& Soil,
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
    if (!(MaxX > 0.0 && MaxY > 0.0 && MaxX / WaterCellM < 1e6 && MaxY / WaterCellM < 1e6))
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
    // The deepest rut a vehicle sharing this soil block can make: min(0.35, 0.65 z_max) (the loader's check).
    L.MaxRutDepthM = std::max(DeepestRutM(std::max(Config.Vehicle.MaxSinkageM, Config.Soil.MaxSinkageM)), 1e-3);
    // The class templates once for the whole grid, not by name per cell sample (two thirds of a drive's start-up).
    const FClassTemplates Templates = MappedTemplates(Config);
    // Init asks for a cell's class and then its compaction at the same centre: one surface sample serves both.
    struct FLastSample
    {
        double X = NAN, Y = NAN;
        FSurfaceSelection S;
    } Last;
    auto SurfaceAt = [&](double X, double Y) -> const FSurfaceSelection& {
        if (X != Last.X || Y != Last.Y)
            Last = {X, Y, SampleSurface(Config, Templates, FSurfaceChoice{}, Source, X, Y)};
        return Last.S;
    };
    L.ClassAt = [&](double X, double Y) -> const FSoilClass* {
        const FSurfaceSelection& S = SurfaceAt(X, Y);
        if (!S.Template || !S.Template->bDeformable)
            return nullptr;
        return SoilLibraryClassAt(Soil, X, Y).Class;
    };
    L.TrafficCompactionAt = [&](double X, double Y) {
        const FSurfaceSelection& S = SurfaceAt(X, Y);
        return S.Template ? S.Template->TrafficCompaction : 0.0;
    };
    return Farm.Init(L, Error);
}

bool MakeVehicleFarm(const FVehicleConfig& Config, const FMapFiles& Map, const FGroundOptions& Options,
                     FAcresFarmRuntime& Farm, std::string& Error)
{
    return MakeFarmOfMap(Config, Map, MakeSoilSelection(Config, Map, Options), Farm, Error);
}
} // namespace Acres
