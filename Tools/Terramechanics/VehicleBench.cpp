#include "VehicleBench.h"

#include "AcresSimModel.h"
#include "AcresWheelGround.h"

#include <cmath>
#include <cstring>

namespace Acres::Bench
{
FSoilState FSoilCondition::Undisturbed() const
{
    return SoilStateAt(*Class, Theta, DensityKgM3, Wetness, RootCohesionPa);
}

std::vector<std::string> ConditionNames()
{
    return {"firm", "tilled", "wet", "saturated", "fc", "dry", "loose", "compacted", "reference"};
}

std::optional<FSoilCondition> NamedCondition(const FSoilClass& Class, const std::string& Name, double Theta)
{
    FSoilCondition C;
    C.Name = Name;
    C.Class = &Class;
    C.Model = EGroundModel::SoilLibrary;
    const double Firm = Class.FirmDensityKgM3, Loose = Class.LooseDensityKgM3;
    if (Name == "firm")
        C.DensityKgM3 = Firm, C.Theta = ThetaAtSaturation(Class, 0.6, Firm);
    else if (Name == "tilled")
        C.DensityKgM3 = Loose, C.Theta = ThetaAtSaturation(Class, 0.8, Loose);
    else if (Name == "wet")
        C.DensityKgM3 = Firm, C.Theta = ThetaAtSaturation(Class, 0.85, Firm);
    else if (Name == "saturated")
        C.DensityKgM3 = Firm, C.Theta = ThetaAtSaturation(Class, 1.0, Firm);
    else if (Name == "fc")
        C.DensityKgM3 = Firm, C.Theta = FieldCapacityTheta(Class);
    else if (Name == "dry")
        C.DensityKgM3 = Firm, C.Theta = WiltingTheta(Class);
    else if (Name == "loose")
        C.DensityKgM3 = Loose, C.Theta = ThetaAtSaturation(Class, 0.02, Loose);
    else if (Name == "reference")
        C.DensityKgM3 = Class.ReferenceDensityKgM3,
        C.Theta = ThetaAtSaturation(Class, Class.ReferenceSaturation, Class.ReferenceDensityKgM3);
    else if (Name == "compacted")
    {
        C.DensityKgM3 = DensityFromCompaction(Class, 0.7);
        C.Theta = ThetaAtSaturation(Class, 0.6, C.DensityKgM3);
    }
    else
        return std::nullopt;
    if (Theta >= 0.0)
        C.Theta = Theta;
    return C;
}

FVehicleBench::FVehicleBench(const FVehicleConfig& InConfig, const FSoilCondition& InSoil,
                             const FBenchOptions& InOptions)
    : Wheels(MakeVehicleWheels(InConfig.Vehicle)), Config(InConfig), Soil(InSoil), Options(InOptions)
{
    for (int I = 0; I < WheelCount; ++I)
        StaticCompression[I] = StaticCompressionM(Wheels.Params[I]);
    for (int I = 0; I < WheelCount; ++I)
        Last.Prepared[I].ContactLengthM = 0.3;
    // Ruts of earlier passes: bands of the tyre width along both tracks, from 10 m behind to 400 m ahead.
    if (Options.bRuts && Options.InitialRutM > 0.0)
        for (int I : {RL, RR})
            for (double X0 = -10.0; X0 < 400.0; X0 += 0.1)
                Ruts.PressFootprint(X0, WheelY(I), 0.0, 0.0, 0.0, Wheels.Params[I].Tyre.WidthM,
                                    Options.InitialRutM / RutShare);
}

double FVehicleBench::WheelX(int I) const { return Config.Vehicle.WheelForwardOfCgM(I); }

double FVehicleBench::WheelY(int I) const { return Config.Vehicle.WheelLeftOfCgM(I); }

double FVehicleBench::LoadSumN() const
{
    double Sum = 0.0;
    for (const FPreparedWheel& P : Last.Prepared)
        Sum += P.LoadN;
    return Sum;
}

FGroundSample FVehicleBench::SampleGround(int I, double ContactX) const
{
    FGroundSample G;
    G.Model = Soil.Model;
    G.MaxSinkageM = Config.MaxSinkageM();
    G.Theta = Soil.Theta;
    if (Soil.Model == EGroundModel::Hard)
    {
        G.SurfaceIndex = Soil.Hard.Index;
        G.Friction = HardSurfaceFriction(Soil.Hard.Friction, Soil.Hard.WetToDryRatio, Soil.Wetness);
        G.Rolling = Soil.Hard.Rolling;
        return G;
    }
    G.SurfaceIndex = 3; // a deformable template
    // The rut ahead of the contact, where the tyre meets the ground it has not yet pressed.
    const FFootprint F = WheelFootprint(Last.Prepared[I], 0.0);
    G.RutDepthM = Options.bRuts ? Ruts.DepthAt(ContactX + F.RutReadM, WheelY(I)) : 0.0;
    if (Soil.Model == EGroundModel::LegacySoil)
    {
        G.Legacy = &Soil.Legacy;
        G.bSteadySlip = true;
        return G;
    }
    const double Rho = CompactedDensity(*Soil.Class, Soil.DensityKgM3, G.RutDepthM, Options.CompactionLayerM);
    G.Soil = SoilStateAt(*Soil.Class, Soil.Theta, Rho, Soil.Wetness, Soil.RootCohesionPa);
    return G;
}

void FVehicleBench::Step(const FDriveControls& Controls, double DrawbarN, double SetSlip)
{
    const FVehicleParameters& V = Config.Vehicle;
    const double Dt = Options.DtS, M = V.MassKg;
    const double SinB = std::sin(Options.SlopeRad), CosB = std::cos(Options.SlopeRad);
    FWheelStepInput& In = LastInput;
    In.Controls = Controls;
    In.DtS = Dt;
    In.bPrescribedSpeeds = SetSlip >= 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        const double Xi = WheelX(I);
        FWheelKinematics& K = In.Motion[I];
        K.CompressionM = StaticCompression[I] - Z - Xi * std::sin(Pitch);
        K.CompressionRateMS = -(W + Xi * Q * std::cos(Pitch));
        K.VxMS = U + Q * (V.CgHeightM + Z);
        K.VyMS = 0.0;
        Grounds[I] = SampleGround(I, X + Xi);
        In.Ground[I] = &Grounds[I];
    }
    if (In.bPrescribedSpeeds)
    {
        const double Rr = V.Rear.Tyre.RadiusM, Rf = V.Front.Tyre.RadiusM;
        const double Rear = U / (Rr * (1.0 - SetSlip));
        const double Front = (1.0 + V.Driveline.FrontDriveLead) * Rear * Rr / Rf;
        In.PrescribedSpeedRadS = {Front, Front, Rear, Rear};
    }
    const std::array<FWheelState, WheelCount> Before = Wheels.States;
    StepWheels(Options.Step, V, Wheels, In, Last);

    // Forces on the chassis, in the plane's frame; tyre forces act at the bottom of the rut.
    double Fx = 0.0, Fz = 0.0, My = 0.0, Drag = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FPreparedWheel& P = Last.Prepared[I];
        Drag += P.WaterDragN.X;
        Fz += P.LoadN;
        My += WheelX(I) * P.LoadN;
    }
    const double Gravity = -M * GravityMS2 * SinB;
    double Pull = DrawbarN;
    std::array<double, WheelCount> FxWheel{};
    for (int I = 0; I < WheelCount; ++I)
        FxWheel[I] = Last.Forces[I].LongitudinalForceN;
    bLastHeld = false;
    if (!In.bPrescribedSpeeds && Controls.Brake > 0.0)
    {
        const FStandstillHold Hold = StandstillHold(Last.Prepared, Wheels.States, U, Gravity + Drag - Pull, M, Dt);
        if (Hold.bHeld)
        {
            bLastHeld = true;
            FxWheel = Hold.LongitudinalForceN;
            for (int I = 0; I < WheelCount; ++I)
            {
                Wheels.States[I].ShearDisplacementM = Before[I].ShearDisplacementM; // the contact does not slide
                Last.Forces[I].LongitudinalForceN = FxWheel[I];
                Last.Forces[I].ShearForceN = FxWheel[I];
                Last.Forces[I].EffectiveResistanceN = 0.0;
            }
        }
    }
    for (int I = 0; I < WheelCount; ++I)
    {
        Fx += FxWheel[I];
        My += (V.CgHeightM + Z + Last.Prepared[I].WheelDepthM) * FxWheel[I];
    }
    if (In.bPrescribedSpeeds)
        Pull = Fx + Gravity + Drag; // the drawbar holds the travel speed
    LastPullN = Pull;
    My -= (V.CgHeightM + Z - V.HitchHeightM) * Pull;

    // Semi-implicit Euler.
    if (!In.bPrescribedSpeeds)
        U += Dt * (Fx + Gravity + Drag - Pull) / M;
    if (bLastHeld)
        U = 0.0;
    W += Dt * (Fz - M * GravityMS2 * CosB) / M;
    Q += Dt * My / V.PitchInertiaKgM2;
    const double Travel = Dt * U;
    X += Travel;
    Z += Dt * W;
    Pitch += Dt * Q;
    TimeS += Dt;

    if (Options.bRuts && Soil.Model != EGroundModel::Hard)
        for (int I = 0; I < WheelCount; ++I)
        {
            const FPreparedWheel& P = Last.Prepared[I];
            if (!P.bContact)
                continue;
            const FFootprint F = WheelFootprint(P, Travel);
            Ruts.PressFootprint(X + WheelX(I), WheelY(I), 0.0, F.BackM, F.AheadM, Wheels.Params[I].Tyre.WidthM,
                                P.WheelDepthM);
        }
}

uint64_t FVehicleBench::StateHash() const
{
    uint64_t H = FnvOffsetBasis;
    for (double V : {X, Z, Pitch, U, W, Q, TimeS, LastPullN})
        H = HashDouble(H, V);
    for (const FWheelState& S : Wheels.States)
        for (double V : {S.SpeedRadS, S.ShearDisplacementM, S.SlipLag, S.LateralForceN})
            H = HashDouble(H, V);
    return HashDouble(H, Wheels.Driveline.EngineSpeedRadS);
}

FDrawbarPoint RunSetSlip(const FVehicleConfig& Config, const FSoilCondition& Soil, double SetSlip,
                         const FBenchOptions& Options, double DurationS)
{
    FVehicleBench B(Config, Soil, Options);
    B.U = Options.SpeedMS;
    const FDriveControls Controls;
    const int Steps = static_cast<int>(std::lround(DurationS / Options.DtS));
    const int Average = static_cast<int>(std::lround(1.0 / Options.DtS));
    FDrawbarPoint P;
    P.Slip = SetSlip;
    double Power = 0.0;
    int N = 0;
    for (int S = 0; S < Steps; ++S)
    {
        B.Step(Controls, 0.0, SetSlip);
        if (S < Steps - Average)
            continue;
        ++N;
        P.PullN += B.LastPullN;
        P.FrontSlip += B.Last.Forces[FL].SlipValue;
        for (int I = 0; I < WheelCount; ++I)
        {
            const FPreparedWheel& W = B.Last.Prepared[I];
            const FWheelForces& F = B.Last.Forces[I];
            (IsFrontWheel(I) ? P.FrontLoadN : P.RearLoadN) += W.LoadN;
            (IsFrontWheel(I) ? P.FrontSinkageM : P.RearSinkageM) += 0.5 * W.WheelDepthM;
            (IsFrontWheel(I) ? P.FrontRutM : P.RearRutM) += 0.5 * B.Grounds[I].RutDepthM;
            P.RollingResistanceN += F.EffectiveResistanceN + F.RollingTorqueNm / W.RadiusM;
            Power += F.DriveTorqueNm * B.Wheels.States[I].SpeedRadS;
        }
    }
    for (double* V : {&P.PullN, &P.FrontSlip, &P.FrontLoadN, &P.RearLoadN, &P.FrontSinkageM, &P.RearSinkageM,
                      &P.FrontRutM, &P.RearRutM, &P.RollingResistanceN, &Power})
        *V /= N;
    const double Weight = Config.Vehicle.WeightN();
    P.NetTractionRatio = P.PullN / Weight;
    P.TractiveEfficiency = Power > 0.0 ? P.PullN * Options.SpeedMS / Power : 0.0;
    P.DistanceM = B.X;
    P.SpeedMS = Options.SpeedMS;
    if (Soil.Model == EGroundModel::SoilLibrary)
    {
        P.ConeIndexPa = Soil.Undisturbed().ConeIndexPa;
        const FVehicleParameters& V = Config.Vehicle;
        const double NtFront = BrixiusTraction(P.ConeIndexPa, V.Front.Tyre, 0.5 * P.FrontLoadN, P.FrontSlip).NetTractionRatio;
        const double NtRear = BrixiusTraction(P.ConeIndexPa, V.Rear.Tyre, 0.5 * P.RearLoadN, SetSlip).NetTractionRatio;
        P.BrixiusNetTractionRatio = (NtFront * P.FrontLoadN + NtRear * P.RearLoadN) / Weight;
        P.Distance = std::abs(P.NetTractionRatio - P.BrixiusNetTractionRatio);
    }
    return P;
}

std::vector<FDrawbarPoint> DrawbarSweep(const FVehicleConfig& Config, const FSoilCondition& Soil,
                                        const std::vector<double>& Slips, const FBenchOptions& Options,
                                        const std::function<void(size_t, size_t)>& Progress)
{
    std::vector<FDrawbarPoint> Points;
    for (size_t I = 0; I < Slips.size(); ++I)
    {
        Points.push_back(RunSetSlip(Config, Soil, Slips[I], Options));
        if (Progress)
            Progress(I + 1, Slips.size());
    }
    return Points;
}

void FWheelSums::Add(const FWheelStepOutput& Step)
{
    RearSlip += 0.5 * (Step.Forces[RL].SlipValue + Step.Forces[RR].SlipValue);
    FrontSlip += 0.5 * (Step.Forces[FL].SlipValue + Step.Forces[FR].SlipValue);
    for (int I = 0; I < WheelCount; ++I)
    {
        const FPreparedWheel& W = Step.Prepared[I];
        (IsFrontWheel(I) ? FrontSinkageM : RearSinkageM) += 0.5 * W.WheelDepthM;
        (IsFrontWheel(I) ? FrontLoadN : RearLoadN) += W.LoadN;
        RollingResistanceN += Step.Forces[I].EffectiveResistanceN + Step.Forces[I].RollingTorqueNm / W.RadiusM;
    }
}

void FWheelSums::Divide(int Steps)
{
    for (double* V : {&RearSlip, &FrontSlip, &RearSinkageM, &FrontSinkageM, &FrontLoadN, &RearLoadN, &RollingResistanceN})
        *V /= Steps;
}

FSetPullResult RunSetPull(const FVehicleConfig& Config, const FSoilCondition& Soil, double DrawbarN, int Gear,
                          const FBenchOptions& Options, double DurationS)
{
    FVehicleBench B(Config, Soil, Options);
    FDriveControls Controls;
    Controls.Throttle = 1.0;
    Controls.Gear = Gear;
    const int Steps = static_cast<int>(std::lround(DurationS / Options.DtS));
    const int Average = static_cast<int>(std::lround(2.0 / Options.DtS));
    FSetPullResult R;
    double SpeedStart = 0.0;
    int N = 0;
    for (int S = 0; S < Steps; ++S)
    {
        // Ramp the pull over the first 2 s so the launch does not stall on the drawbar.
        B.Step(Controls, DrawbarN * std::min(1.0, B.TimeS / 2.0));
        if (S == Steps - Average)
            SpeedStart = B.U;
        if (S < Steps - Average)
            continue;
        ++N;
        R.SpeedMS += B.U;
        R.EngineSpeedRadS += B.Wheels.Driveline.EngineSpeedRadS;
        R.Add(B.Last);
    }
    R.Divide(N);
    R.SpeedMS /= N;
    R.EngineSpeedRadS /= N;
    R.NetTractionRatio = DrawbarN / Config.Vehicle.WeightN();
    R.bSteady = std::abs(B.U - SpeedStart) < 0.01 && B.U > 0.05;
    return R;
}

FParkedResult RunParked(const FVehicleConfig& Config, const FSoilCondition& Soil, const FBenchOptions& Options,
                        double DurationS)
{
    FVehicleBench B(Config, Soil, Options);
    FDriveControls Controls;
    Controls.Brake = 1.0;
    Controls.Gear = -1;
    const int Steps = static_cast<int>(std::lround(DurationS / Options.DtS));
    FParkedResult R;
    double XStart = 0.0;
    for (int S = 0; S < Steps; ++S)
    {
        B.Step(Controls, 0.0);
        if (B.TimeS < 1.0)
        {
            XStart = B.X;
            continue;
        }
        R.MaxSpeedMS = std::max(R.MaxSpeedMS, std::abs(B.U));
        R.MaxPitchRateRadS = std::max(R.MaxPitchRateRadS, std::abs(B.Q));
    }
    R.DriftM = std::abs(B.X - XStart);
    R.bHeld = B.bLastHeld;
    R.LoadSumN = B.LoadSumN();
    R.WeightNormalN = Config.Vehicle.WeightN() * std::cos(Options.SlopeRad);
    return R;
}

FCoastResult RunCoastDown(const FVehicleConfig& Config, const FSoilCondition& Soil, double SpeedMS,
                          const FBenchOptions& Options, double MaxTimeS)
{
    FVehicleBench B(Config, Soil, Options);
    // Settle on the ground first, held by the brakes, then release at speed.
    FDriveControls Hold;
    Hold.Brake = 1.0;
    for (int S = 0; S < 120; ++S)
        B.Step(Hold, 0.0);
    B.U = SpeedMS;
    for (int I = 0; I < WheelCount; ++I)
        B.Wheels.States[I].SpeedRadS = SpeedMS / B.Wheels.Params[I].Tyre.RadiusM;
    const double X0 = B.X, T0 = B.TimeS;
    const FDriveControls Neutral;
    while (B.U > 0.05 && B.TimeS - T0 < MaxTimeS)
        B.Step(Neutral, 0.0);
    FCoastResult R;
    R.TimeS = B.TimeS - T0;
    R.DistanceM = B.X - X0;
    R.MeanDecelerationMS2 = R.TimeS > 0.0 ? (SpeedMS - B.U) / R.TimeS : 0.0;
    return R;
}
} // namespace Acres::Bench
