#include "VehicleBench.h"

#include "AcresSimModel.h"
#include "AcresWheelGround.h"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <fmt/core.h>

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
    : Detail::FBenchSetup{InConfig, InSoil, InOptions}, VehicleRuntime(Config, *this)
{
    VehicleRuntime.SetStepPath(Options.Step);
    // Ruts of earlier passes: bands of the tyre width along both tracks, from 10 m behind to 400 m ahead.
    if (Options.bRuts && Options.InitialRutM > 0.0)
        for (int I : {RL, RR})
            for (double X0 = -10.0; X0 < 400.0; X0 += 0.1)
                VehicleRuntime.PressOwnRuts(X0, WheelY(I), 0.0, 0.0, 0.0, VehicleRuntime.Wheels().Params[I].Tyre.WidthM,
                                            Options.InitialRutM / RutShare);
}

double FVehicleBench::WheelX(int I) const { return Config.Vehicle.WheelForwardOfCgM(I); }

double FVehicleBench::WheelY(int I) const { return Config.Vehicle.WheelLeftOfCgM(I); }

double FVehicleBench::LoadSumN() const
{
    double Sum = 0.0;
    for (const FPreparedWheel& P : VehicleRuntime.StepOutput().Prepared)
        Sum += P.LoadN;
    return Sum;
}

void FVehicleBench::SampleWheel(int, const FPoint2&, const FPoint2& Read, FWheelGround& Out)
{
    FGroundSample& G = Out.Sample;
    G = FGroundSample{};
    G.Model = Soil.Model;
    G.MaxSinkageM = Config.MaxSinkageM();
    G.Theta = Soil.Theta;
    Out.bReadsRuts = Options.bRuts && Soil.Model != EGroundModel::Hard;
    if (Soil.Model == EGroundModel::Hard)
    {
        G.SurfaceIndex = Soil.Hard.Index;
        G.Friction = HardSurfaceFriction(Soil.Hard.Friction, Soil.Hard.WetToDryRatio, Soil.Wetness);
        G.Rolling = Soil.Hard.Rolling;
        return;
    }
    G.SurfaceIndex = 3; // a deformable template
    // The rut ahead of the contact, where the tyre meets the ground it has not yet pressed.
    G.RutDepthM = Options.bRuts ? VehicleRuntime.OwnRuts().DepthAt(Read.X, Read.Y) : 0.0;
    if (Soil.Model == EGroundModel::LegacySoil)
    {
        G.Legacy = &Soil.Legacy;
        G.bSteadySlip = true;
        return;
    }
    const double Rho = CompactedDensity(*Soil.Class, Soil.DensityKgM3, G.RutDepthM, Options.CompactionLayerM);
    G.Soil = SoilStateAt(*Soil.Class, Soil.Theta, Rho, Soil.Wetness, Soil.RootCohesionPa);
}

void FVehicleBench::SetSlipSpeeds(double SetSlip, double& FrontRadS, double& RearRadS) const
{
    const FVehicleParameters& V = Config.Vehicle;
    const double Rr = V.Rear.Tyre.RadiusM, Rf = V.Front.Tyre.RadiusM;
    RearRadS = U / (Rr * (1.0 - SetSlip));
    FrontRadS = (1.0 + V.Driveline.FrontDriveLead) * RearRadS * Rr / Rf;
}

FVehicleBench::FStandForces FVehicleBench::StepForces(const FDriveControls& Controls, double DrawbarN, double SetSlip)
{
    const FVehicleParameters& V = Config.Vehicle;
    const double M = V.MassKg;
    const double SinB = std::sin(Options.SlopeRad), CosB = std::cos(Options.SlopeRad);
    const double Gravity = -M * GravityMS2 * SinB;
    // The body in the runtime's frame (pitch and its rate right-handed: the stand's are nose up); no yaw, no roll.
    FVehicleBodyState Body;
    Body.XM = X, Body.ZM = V.CgHeightM + Z, Body.HeaveM = Z, Body.PitchRad = -Pitch;
    Body.VelocityMS = {U, 0.0, W};
    Body.AngularVelocityRadS = {0.0, -Q, 0.0};
    FVehicleStepCommand Command;
    Command.Controls = Controls;
    Command.DtS = Options.DtS;
    Command.ExternalForwardN = Gravity - DrawbarN;
    Command.bPrescribedSpeeds = SetSlip >= 0.0;
    if (Command.bPrescribedSpeeds)
    {
        double Front = 0.0, Rear = 0.0;
        SetSlipSpeeds(SetSlip, Front, Rear);
        Command.PrescribedSpeedRadS = {Front, Front, Rear, Rear};
    }
    VehicleRuntime.StepVehicle(Body, Command);

    // The stand's constraint: motion in the pitch plane; in set-slip mode the drawbar holds the travel speed.
    const double Fx = VehicleRuntime.Resultant().ForceN.X, Fz = VehicleRuntime.Resultant().ForceN.Z;
    const double Pull = Command.bPrescribedSpeeds ? Fx + Gravity : DrawbarN;
    LastPullN = Pull;
    FStandForces F;
    F.ForwardN = Command.bPrescribedSpeeds ? 0.0 : Fx + Gravity - Pull;
    F.NormalN = Fz - M * GravityMS2 * CosB;
    F.PitchUpNm = -VehicleRuntime.Resultant().MomentNm.Y - (V.CgHeightM + Z - V.HitchHeightM) * Pull;
    return F;
}

void FVehicleBench::Step(const FDriveControls& Controls, double DrawbarN, double SetSlip)
{
    const FVehicleParameters& V = Config.Vehicle;
    const double Dt = Options.DtS, M = V.MassKg;
    const FStandForces F = StepForces(Controls, DrawbarN, SetSlip);
    // Semi-implicit Euler.
    U += Dt * F.ForwardN / M;
    if (VehicleRuntime.WasHeldLastStep())
        U = 0.0;
    W += Dt * F.NormalN / M;
    Q += Dt * F.PitchUpNm / V.PitchInertiaKgM2;
    X += Dt * U;
    Z += Dt * W;
    Pitch += Dt * Q;
    TimeS += Dt;
}

void FVehicleBench::StepStatic(const FDriveControls& Controls, double DrawbarN, double SetSlip)
{
    W = 0.0, Q = 0.0;
    const FStandForces F = StepForces(Controls, DrawbarN, SetSlip);
    double HeaveRate = 0.0, PitchRate = 0.0; // [N/m], [Nm/rad] sum k and sum k x^2 of the springs
    for (int I = 0; I < WheelCount; ++I)
    {
        const double K = VehicleRuntime.Wheels().Params[I].Suspension.RateNM, Xi = WheelX(I);
        HeaveRate += K;
        PitchRate += K * Xi * Xi;
    }
    Z += F.NormalN / HeaveRate;
    Pitch += F.PitchUpNm / PitchRate;
    X += Options.DtS * U;
    TimeS += Options.DtS;
}

void FVehicleBench::StartAtStaticSinkage(double SetSlip)
{
    double Front = 0.0, Rear = 0.0;
    SetSlipSpeeds(SetSlip, Front, Rear);
    double DepthM[WheelCount];
    for (int I = 0; I < WheelCount; ++I)
    {
        // The slip of the set wheel speed on the undisturbed surface, s = 1 - v / (omega r) (spec, "Slip").
        const double RadiusM = VehicleRuntime.Wheels().Params[I].Tyre.RadiusM;
        const bool bFree = IsFrontWheel(I) && !Config.Vehicle.Driveline.bFrontDriveEngaged; // 2WD: rolls free
        const double Slip = bFree ? 0.0 : 1.0 - U / ((IsFrontWheel(I) ? Front : Rear) * RadiusM);
        VehicleRuntime.SetWheelSlipLag(I, std::clamp(std::abs(Slip), 0.0, 0.9));
        FWheelGround Ground;
        SampleWheel(I, {WheelX(I), WheelY(I)}, {WheelX(I), WheelY(I)}, Ground);
        const FWheelParams& Wp = VehicleRuntime.Wheels().Params[I];
        DepthM[I] = WheelDepthAtLoad(Ground.Sample, Wp.Tyre, Wp.StaticLoadN, VehicleRuntime.Wheels().States[I].SlipLag);
    }
    // Each spring at its static compression on the sunk wheel: -z - a sin(theta) = z_w,front (the fronts a ahead of
    // the CG) and -z + b sin(theta) = z_w,rear (the rears b behind it).
    const double A = WheelX(FL), B = -WheelX(RL);
    const double ZFront = 0.5 * (DepthM[FL] + DepthM[FR]), ZRear = 0.5 * (DepthM[RL] + DepthM[RR]);
    const double SinPitch = (ZRear - ZFront) / (A + B);
    Pitch = std::asin(SinPitch);
    Z = -ZFront - A * SinPitch;
}

uint64_t FVehicleBench::StateHash() const
{
    uint64_t H = FnvOffsetBasis;
    for (double V : {X, Z, Pitch, U, W, Q, TimeS, LastPullN})
        H = HashDouble(H, V);
    return HashDouble(VehicleRuntime.WheelStatesHash(H), VehicleRuntime.Wheels().Driveline.EngineSpeedRadS);
}

FDrawbarPoint RunSetSlip(const FVehicleConfig& Config, const FSoilCondition& Soil, double SetSlip,
                         const FBenchOptions& Options, double DurationS)
{
    FVehicleBench B(Config, Soil, Options);
    B.U = Options.SpeedMS;
    if (!Config.Vehicle.Driveline.bFrontDriveEngaged)
        for (int I : {FL, FR})
            B.Runtime().SetWheelSpeed(I, B.U / B.Runtime().Wheels().Params[I].Tyre.RadiusM); // fronts roll
    const FDriveControls Controls;
    const double Dt = Options.DtS, Weight = Config.Vehicle.WeightN();
    const int StaticSteps = Options.bConverge ? static_cast<int>(std::lround(Options.StaticStartS / Dt)) : 0;
    if (StaticSteps > 0)
        B.StartAtStaticSinkage(SetSlip);
    const int MaxSteps = static_cast<int>(std::lround(DurationS / Dt));
    const int FixedAverage = static_cast<int>(std::lround(1.0 / Dt));
    // The settling: the pull (relative to the weight) and the front slip within ConvergeTolerance over the last
    // ConvergeWindowS. The window's values sit in a ring; its range is the test (a range, not two end points, so
    // an oscillation that happens to return to its value does not pass).
    const int Window = std::max(2, static_cast<int>(std::lround(Options.ConvergeWindowS / Dt)) + 1);
    const int MinSettle = static_cast<int>(std::lround(Options.MinSettleS / Dt));
    std::vector<double> RingPull(static_cast<size_t>(Window)), RingSlip(static_cast<size_t>(Window));
    int AverageFrom = Options.bConverge ? -1 : MaxSteps - FixedAverage, AverageEnd = MaxSteps;
    FDrawbarPoint P;
    P.Slip = SetSlip;
    double Power = 0.0;
    int N = 0, S = 0;
    for (; S < AverageEnd; ++S)
    {
        if (S < StaticSteps)
            B.StepStatic(Controls, 0.0, SetSlip);
        else
            B.Step(Controls, 0.0, SetSlip);
        if (AverageFrom < 0)
        {
            const size_t K = static_cast<size_t>(S % Window);
            RingPull[K] = B.LastPullN / Weight;
            RingSlip[K] = B.Runtime().StepOutput().Forces[FL].SlipValue;
            if (S + 1 >= std::max(MinSettle, Window))
            {
                const auto [PullLo, PullHi] = std::minmax_element(RingPull.begin(), RingPull.end());
                const auto [SlipLo, SlipHi] = std::minmax_element(RingSlip.begin(), RingSlip.end());
                if (*PullHi - *PullLo <= Options.ConvergeTolerance && *SlipHi - *SlipLo <= Options.ConvergeTolerance)
                {
                    P.bConverged = true;
                    AverageFrom = S + 1;
                    AverageEnd = std::min(MaxSteps, S + 1 + std::max(1, static_cast<int>(std::lround(Options.AverageS / Dt))));
                }
            }
            if (AverageFrom < 0 && S + 1 == MaxSteps - FixedAverage)
                AverageFrom = S + 1; // not converged: the fixed run's last second
            continue;
        }
        if (S < AverageFrom)
            continue;
        ++N;
        P.PullN += B.LastPullN;
        P.FrontSlip += B.Runtime().StepOutput().Forces[FL].SlipValue;
        for (int I = 0; I < WheelCount; ++I)
        {
            const FPreparedWheel& W = B.Runtime().StepOutput().Prepared[I];
            const FWheelForces& F = B.Runtime().StepOutput().Forces[I];
            (IsFrontWheel(I) ? P.FrontLoadN : P.RearLoadN) += W.LoadN;
            (IsFrontWheel(I) ? P.FrontSinkageM : P.RearSinkageM) += 0.5 * W.WheelDepthM;
            (IsFrontWheel(I) ? P.FrontRutM : P.RearRutM) += 0.5 * B.Runtime().Ground(I).Sample.RutDepthM;
            P.RollingResistanceN += F.EffectiveResistanceN + F.RollingTorqueNm / W.RadiusM;
            Power += F.DriveTorqueNm * B.Runtime().Wheels().States[I].SpeedRadS;
        }
    }
    P.Steps = S;
    N = std::max(N, 1);
    for (double* V : {&P.PullN, &P.FrontSlip, &P.FrontLoadN, &P.RearLoadN, &P.FrontSinkageM, &P.RearSinkageM,
                      &P.FrontRutM, &P.RearRutM, &P.RollingResistanceN, &Power})
        *V /= N;
    P.NetTractionRatio = P.PullN / Weight;
    P.TractiveEfficiency = Power > 0.0 ? P.PullN * Options.SpeedMS / Power : 0.0;
    P.DistanceM = B.X;
    P.SpeedMS = Options.SpeedMS;
    P.AskedSpeedMS = Options.SpeedMS;
    // Set slip: the speed and the slip are set, so a steady point is held.
    P.bHeld = P.bConverged;
    P.NotHeld = P.bHeld ? "" : "not steady";
    AddBrixius(P, Config, Soil);
    return P;
}

std::string NotHeldReason(bool bSteady, double SpeedMS, double AskedSpeedMS, double Slip, double StallSlip)
{
    std::string Why;
    auto Add = [&Why](const std::string& R) { Why += (Why.empty() ? "" : "; ") + R; };
    if (!bSteady)
        Add("not steady");
    if (!(SpeedMS >= 0.5 * AskedSpeedMS))
        Add(fmt::format("speed {:.2f} m/s below half the asked {:.2f} m/s", SpeedMS, AskedSpeedMS));
    if (!(Slip <= StallSlip))
        Add(fmt::format("slip {:.3f} above the stall limit {:.3f}", Slip, StallSlip));
    return Why;
}

double GearSpeedMS(const FVehicleParameters& Vehicle, int Gear)
{
    return Vehicle.Driveline.RatedSpeedRadS / Vehicle.Driveline.GearRatios.at(static_cast<size_t>(Gear)) *
           Vehicle.Rear.Tyre.RadiusM;
}

void AddBrixius(FDrawbarPoint& P, const FVehicleConfig& Config, const FSoilCondition& Soil)
{
    if (Soil.Model != EGroundModel::SoilLibrary)
        return;
    const double Weight = Config.Vehicle.WeightN();
    P.ConeIndexPa = Soil.Undisturbed().ConeIndexPa;
    const FVehicleParameters& V = Config.Vehicle;
    const double NtFront = BrixiusTraction(P.ConeIndexPa, V.Front.Tyre, 0.5 * P.FrontLoadN, P.FrontSlip).NetTractionRatio;
    const double NtRear = BrixiusTraction(P.ConeIndexPa, V.Rear.Tyre, 0.5 * P.RearLoadN, P.Slip).NetTractionRatio;
    P.BrixiusNetTractionRatio = (NtFront * P.FrontLoadN + NtRear * P.RearLoadN) / Weight;
    P.Distance = std::abs(P.NetTractionRatio - P.BrixiusNetTractionRatio);
}

FDrawbarPoint RunSetPullPoint(const FVehicleConfig& Config, const FSoilCondition& Soil, double DrawbarN, int Gear,
                              const FBenchOptions& Options, double DurationS)
{
    const FSetPullResult R = RunSetPull(Config, Soil, DrawbarN, Gear, Options, DurationS);
    FDrawbarPoint P;
    P.Slip = R.RearSlip;
    P.FrontSlip = R.FrontSlip;
    P.PullN = DrawbarN;
    P.NetTractionRatio = R.NetTractionRatio;
    P.TractiveEfficiency = R.AxlePowerW > 0.0 ? DrawbarN * R.SpeedMS / R.AxlePowerW : 0.0;
    P.FrontLoadN = R.FrontLoadN;
    P.RearLoadN = R.RearLoadN;
    P.FrontSinkageM = R.FrontSinkageM;
    P.RearSinkageM = R.RearSinkageM;
    P.RollingResistanceN = R.RollingResistanceN;
    P.SpeedMS = R.SpeedMS;
    P.bConverged = R.bSteady;
    P.Steps = R.Steps;
    // A test station's rule (Docs/TestStand.md, "Held"): steady, at half the asked speed or more, below the stall slip.
    P.AskedSpeedMS = Config.Vehicle.Driveline.Kind == EDrivelineKind::Cvt ? Options.SpeedMS
                                                                          : GearSpeedMS(Config.Vehicle, Gear);
    P.NotHeld = NotHeldReason(P.bConverged, P.SpeedMS, P.AskedSpeedMS, P.Slip, Options.StallSlip);
    P.bHeld = P.NotHeld.empty();
    AddBrixius(P, Config, Soil);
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
    // A CVT has no gear to set the speed at full throttle: its throttle holds Options.SpeedMS, as a CVT tractor is
    // tested at a set travel speed (PI on the speed error; the integral is limited to the throttle's range).
    const bool bHoldSpeed = Config.Vehicle.Driveline.Kind == EDrivelineKind::Cvt;
    constexpr double ThrottlePerMS = 0.5, ThrottlePerM = 0.5; // [1/(m/s)], [1/m]
    double SpeedErrorIntegralM = 0.0;
    FSetPullResult R;
    double SpeedStart = 0.0;
    int N = 0;
    for (int S = 0; S < Steps; ++S)
    {
        if (bHoldSpeed)
        {
            const double Error = Options.SpeedMS - B.U;
            SpeedErrorIntegralM = std::clamp(SpeedErrorIntegralM + Error * Options.DtS, 0.0, 1.0 / ThrottlePerM);
            Controls.Throttle = std::clamp(ThrottlePerMS * Error + ThrottlePerM * SpeedErrorIntegralM, 0.0, 1.0);
        }
        // Ramp the pull over the first 2 s so the launch does not stall on the drawbar.
        B.Step(Controls, DrawbarN * std::min(1.0, B.TimeS / 2.0));
        if (S == Steps - Average)
            SpeedStart = B.U;
        if (S < Steps - Average)
            continue;
        ++N;
        R.SpeedMS += B.U;
        R.EngineSpeedRadS += B.Runtime().Wheels().Driveline.EngineSpeedRadS;
        R.Add(B.Runtime().StepOutput());
        for (int I = 0; I < WheelCount; ++I)
            R.AxlePowerW += B.Runtime().StepOutput().Forces[I].DriveTorqueNm * B.Runtime().Wheels().States[I].SpeedRadS;
    }
    R.Steps = Steps;
    R.AxlePowerW /= N;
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
    R.bHeld = B.Runtime().WasHeldLastStep();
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
        B.Runtime().SetWheelSpeed(I, SpeedMS / B.Runtime().Wheels().Params[I].Tyre.RadiusM);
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
