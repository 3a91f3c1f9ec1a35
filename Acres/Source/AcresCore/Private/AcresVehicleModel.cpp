// AcresVehicleModel.cpp: tyre force laws and the wheels of a vehicle. See AcresVehicleModel.h.
#include "AcresVehicleModel.h"

#include "AcresSimModel.h"
#include "AcresSoilModel.h"

#include <algorithm>
#include <cmath>

namespace Acres
{
double ShearDisplacement(double ShearDisplacementM, double TreadSpeedMS, double VxMS, double RelaxationLengthM,
                         double DtS)
{
    const double Hr = std::max(0.05, RelaxationLengthM);
    const double Rate = std::max({std::abs(TreadSpeedMS), std::abs(VxMS), SlipSpeedFloorMS});
    const double J = (ShearDisplacementM + DtS * (TreadSpeedMS - VxMS)) / (1.0 + DtS * Rate / Hr);
    return std::clamp(J, -Hr, Hr);
}

double JanosiForce(double ShearCapacityN, double SlipT, double ContactLengthM, double ShearModulusM)
{
    const double Magnitude = ShearCapacityN * (1.0 - std::exp(-std::abs(SlipT) * ContactLengthM / (2.0 * ShearModulusM)));
    return SlipT >= 0.0 ? Magnitude : -Magnitude;
}

double TyreForce(const FTyreForceInput& In)
{
    const double Fs = In.Law == EContactLaw::Soil
                          ? JanosiForce(In.GripForceN, In.SlipT, In.ContactLengthM, In.ShearModulusM)
                          : In.GripForceN * std::tanh(In.SlipStiffness * In.SlipT);
    const double Limit = std::max(0.0, In.LimitN);
    return std::clamp(Fs, -Limit, Limit);
}

double EffectiveResistance(double ResistanceN, double VxMS, double StaticLoadN, double DtS)
{
    const double Limit = StaticLoadN * std::abs(VxMS) / (GravityMS2 * DtS);
    return std::clamp(ResistanceN * std::tanh(VxMS / 0.1), -Limit, Limit);
}

double LagSlip(double SlipLag, double SlipValue, double ContactLengthM, double VxMS, double DtS)
{
    const double Abs = std::abs(SlipValue);
    const double Ts = std::max(0.1, ContactLengthM) / std::max(0.3, std::abs(VxMS));
    return std::clamp(Abs + (SlipLag - Abs) * std::exp(-DtS / Ts), 0.0, 0.9);
}

double LateralForceTarget(double CorneringStiffnessPerLoad, double LoadN, double SlipAngleRad, double GripForceN)
{
    const double Limit = std::max(0.0, GripForceN);
    return std::clamp(-CorneringStiffnessPerLoad * LoadN * SlipAngleRad, -Limit, Limit);
}

double RelaxLateralForce(double LateralForceN, double TargetN, double VxMS, double RelaxationLengthM, double DtS)
{
    return TargetN + (LateralForceN - TargetN) *
                         std::exp(-DtS * std::max(SlipSpeedFloorMS, std::abs(VxMS)) / RelaxationLengthM);
}

double FrictionCircleLimit(double GripForceN, double LateralForceN)
{
    return std::sqrt(std::max(0.0, GripForceN * GripForceN - LateralForceN * LateralForceN));
}

FVec2 WaterDrag(FVec2 V, double WidthM, double RadiusM, double WaterDepthM, double DragCd)
{
    const double Aw = WidthM * std::clamp(WaterDepthM, 0.0, 2.0 * RadiusM);
    const double Speed = std::hypot(V.X, V.Y);
    const double Scale = -0.5 * WaterDensityKgM3 * DragCd * Aw * Speed;
    return {Scale * V.X, Scale * V.Y};
}

FLegacyContact SoilContact(const FLegacySoilParams& S, double Theta, double LoadN, double RadiusM, double WidthM,
                           double RutDepthM)
{
    FLegacyContact C;
    const double R = RadiusM, B = WidthM, N = std::max(0.0, LoadN);
    C.DeflectionM = std::clamp(0.5 * S.TireDeflectionRatio * R, 0.005, 0.4 * R);
    C.ContactLengthM = 2.0 * std::sqrt(2.0 * R * C.DeflectionM - C.DeflectionM * C.DeflectionM);
    C.ContactAreaM2 = B * C.ContactLengthM;
    C.PressurePa = N / C.ContactAreaM2;
    C.EffectiveSaturation = std::clamp((Theta - S.ThetaResidual) / (S.ThetaSaturated - S.ThetaResidual), 0.001, 1.0);
    const double Se = C.EffectiveSaturation;
    C.BekkerKPaM = (S.BekkerKc / B + S.BekkerKphi) * (1.0 + (S.SaturatedBekkerRatio - 1.0) * Se);
    C.SinkageM = std::min(std::pow(C.PressurePa / C.BekkerKPaM, 1.0 / S.BekkerN), S.MaxSinkageM);
    C.SuctionPa = std::min(S.SuctionCapPa, VanGenuchtenSuctionPa(Se, S.VgAlphaPerM, S.VgN));
    C.ShearCapacityN =
        C.ContactAreaM2 * (S.CohesionPa + (C.PressurePa + Se * C.SuctionPa) * std::tan(DegToRad(S.FrictionDeg)));
    // The soil resistance is part of the rolling coefficient in this model.
    const double Z = C.SinkageM, Np1 = S.BekkerN + 1.0;
    const double RutShare = Z > 0.0 ? std::clamp(RutDepthM / Z, 0.0, 1.0) : 1.0;
    const double SoilPart = N > 0.0 ? B * C.BekkerKPaM * std::pow(Z, Np1) / (Np1 * N) * (1.0 - std::pow(RutShare, Np1))
                                    : 0.0;
    C.RollingCoefficient = 0.01 + SoilPart;
    return C;
}

double Longitudinal(const FLegacyContact& Contact, double SlipValue, double JanosiKM)
{
    return JanosiForce(Contact.ShearCapacityN, SlipValue, Contact.ContactLengthM, JanosiKM);
}
} // namespace Acres

// ======================================================================================================================
// The wheels of a vehicle: PrepareWheel, the implicit wheel-speed solve, the drivelines, SettleWheels.
// ======================================================================================================================
namespace Acres
{
namespace
{
// Root of a non-decreasing function on [Lo, Hi] with F(Lo) <= 0 <= F(Hi): Illinois false position, with bisection
// where it stalls. Tolerance in x relative to the bracket scale.
template <typename TFunction>
double SolveIncreasing(const TFunction& F, double Lo, double Hi, double FLo, double FHi)
{
    int Side = 0;
    double X = Lo;
    for (int I = 0; I < 100; ++I)
    {
        if (FHi - FLo <= 0.0)
            return 0.5 * (Lo + Hi);
        X = (I % 4 == 3) ? 0.5 * (Lo + Hi) : Lo - FLo * (Hi - Lo) / (FHi - FLo);
        X = std::clamp(X, Lo, Hi);
        const double FX = F(X);
        if (FX == 0.0)
            return X;
        if (FX < 0.0)
        {
            Lo = X;
            FLo = FX;
            if (Side == -1)
                FHi *= 0.5;
            Side = -1;
        }
        else
        {
            Hi = X;
            FHi = FX;
            if (Side == 1)
                FLo *= 0.5;
            Side = 1;
        }
        if (Hi - Lo <= 1e-12 * std::max(1.0, std::abs(X)))
            break;
    }
    return 0.5 * (Lo + Hi);
}

// Finds x with F(x) = 0 for a non-decreasing F that may jump at x = 0 (Coulomb brakes): exactly 0 when
// F(0-) <= 0 <= F(0+). Scale is a typical |x| to start the bracket.
template <typename TFunction>
double SolveIncreasingWithStick(const TFunction& F, double Scale)
{
    constexpr double Eps = 1e-9;
    const double FMinus = F(-Eps), FPlus = F(Eps);
    if (FMinus <= 0.0 && FPlus >= 0.0)
        return 0.0;
    const bool bUp = FPlus < 0.0; // the root is above zero
    double Near = bUp ? Eps : -Eps, FNear = bUp ? FPlus : FMinus;
    double Far = bUp ? std::max(1.0, 2.0 * Scale) : -std::max(1.0, 2.0 * Scale);
    double FFar = F(Far);
    for (int I = 0; I < 60 && (bUp ? FFar < 0.0 : FFar > 0.0); ++I)
    {
        Near = Far;
        FNear = FFar;
        Far *= 2.0;
        FFar = F(Far);
    }
    return bUp ? SolveIncreasing(F, Near, Far, FNear, FFar) : SolveIncreasing(F, Far, Near, FFar, FNear);
}

double SignOf(double X) { return X > 0.0 ? 1.0 : (X < 0.0 ? -1.0 : 0.0); }
} // namespace

double SuspensionLoad(const FSuspensionParams& S, double CompressionM, double CompressionRateMS)
{
    if (!(CompressionM > 0.0))
        return 0.0;
    const double Bump = std::max(0.0, CompressionM - S.BumpStopM);
    return std::max(0.0, S.RateNM * CompressionM + S.DampingNsM * CompressionRateMS + S.BumpStopRateNM * Bump);
}

double WheelDepthAtLoad(const FGroundSample& Ground, const FTyreParams& Tyre, double LoadN, double SlipLag)
{
    switch (Ground.Model)
    {
    case EGroundModel::SoilLibrary:
        return std::max(Ground.RutDepthM,
                        TyreSinkage(Ground.Soil, Tyre, LoadN, SlipLag, Ground.MaxSinkageM).SlipSinkageM);
    case EGroundModel::LegacySoil:
        if (!Ground.Legacy || !(LoadN > 0.0))
            return Ground.RutDepthM;
        return std::max(Ground.RutDepthM,
                        SoilContact(*Ground.Legacy, Ground.Theta, LoadN, Tyre.RadiusM, Tyre.WidthM, Ground.RutDepthM)
                            .SinkageM);
    case EGroundModel::Hard: break;
    }
    return 0.0;
}

FPreparedWheel PrepareWheel(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                            FWheelState& State, double DtS)
{
    FPreparedWheel P;
    P.Model = Ground.Model;
    P.RadiusM = Wheel.Tyre.RadiusM;
    P.StaticLoadN = Wheel.StaticLoadN;
    P.InertiaKgM2 = Wheel.InertiaKgM2;
    P.VxMS = Motion.VxMS;
    P.SlipStiffness = Wheel.HardSlipStiffness;
    P.Law = Ground.Model == EGroundModel::Hard ? EContactLaw::Hard : EContactLaw::Soil;
    P.bSteadySlip = Ground.bSteadySlip || Ground.Model == EGroundModel::LegacySoil;

    // Load and sinkage together: bisection of 0 .. 6 N_0 in 18 steps for SuspensionLoad(c - z_w(N)) = N.
    auto Residual = [&](double N) {
        return SuspensionLoad(Wheel.Suspension, Motion.CompressionM - WheelDepthAtLoad(Ground, Wheel.Tyre, N, State.SlipLag),
                              Motion.CompressionRateMS) - N;
    };
    if (!(Residual(0.0) > 0.0))
    {
        State.LateralForceN = 0.0;
        return P; // off the ground
    }
    double Lo = 0.0, Hi = PrepareLoadRange * Wheel.StaticLoadN;
    for (int I = 0; I < PrepareBisectionSteps; ++I)
    {
        const double Mid = 0.5 * (Lo + Hi);
        (Residual(Mid) > 0.0 ? Lo : Hi) = Mid;
    }
    const double N = 0.5 * (Lo + Hi);
    P.bContact = true;
    P.LoadN = N;
    const FTyreDeflection Hard = TyreDeflection(Wheel.Tyre, N);
    P.HardDeflectionM = Hard.DeflectionM;

    switch (Ground.Model)
    {
    case EGroundModel::SoilLibrary:
        P.Contact = TyreOnSoil(Ground.Soil, Wheel.Tyre, N, State.SlipLag, Ground.RutDepthM, Ground.MaxSinkageM);
        P.WheelDepthM = P.Contact.WheelDepthM;
        P.GripForceN = P.Contact.ShearCapacityN;
        P.ResistanceN = P.Contact.ResistanceN();
        P.RollingCoefficient = Hard.RollingCoefficient; // k_h delta_h / max(0.05, b a_r), or 0.01 at p_i = 0
        P.ContactLengthM = P.Contact.ContactLengthM;
        P.RelaxationLengthM = P.Contact.RelaxationLengthM;
        P.ShearModulusM = P.Contact.ShearModulusM;
        break;
    case EGroundModel::LegacySoil:
        if (Ground.Legacy)
        {
            P.Legacy = SoilContact(*Ground.Legacy, Ground.Theta, N, Wheel.Tyre.RadiusM, Wheel.Tyre.WidthM, Ground.RutDepthM);
            P.WheelDepthM = std::max(Ground.RutDepthM, P.Legacy.SinkageM);
            P.GripForceN = P.Legacy.ShearCapacityN;
            P.RollingCoefficient = P.Legacy.RollingCoefficient; // the soil resistance is in f (legacy)
            P.ContactLengthM = P.Legacy.ContactLengthM;
            P.RelaxationLengthM = std::max(0.05, P.Legacy.ContactLengthM / 2.0);
            P.ShearModulusM = Ground.Legacy->JanosiKM;
        }
        break;
    case EGroundModel::Hard:
        P.GripForceN = Ground.Friction * N;
        P.RollingCoefficient = Ground.Rolling;
        P.ContactLengthM = std::max(0.05, Hard.ContactLengthM);
        P.RelaxationLengthM = std::max(0.05, P.ContactLengthM / 2.0);
        break;
    }

    // Lateral force: target, relaxation over L_r, then the friction circle with lateral priority.
    const double Alpha = SlipAngle(Motion.VyMS, Motion.VxMS);
    const double Target = LateralForceTarget(Wheel.CorneringStiffnessPerLoad, N, Alpha, P.GripForceN);
    State.LateralForceN = std::clamp(
        RelaxLateralForce(State.LateralForceN, Target, Motion.VxMS, Wheel.LateralRelaxationM, DtS), -P.GripForceN,
        P.GripForceN);
    P.LateralForceN = State.LateralForceN;
    P.LimitN = FrictionCircleLimit(P.GripForceN, P.LateralForceN);
    P.WaterDragN = WaterDrag({Motion.VxMS, Motion.VyMS}, Wheel.Tyre.WidthM, Wheel.Tyre.RadiusM, Ground.WaterDepthM,
                             Wheel.WaterDragCd);
    return P;
}

FPreparedWheel PrepareUtvWheel(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                               FWheelState& State, double DtS)
{
    return PrepareWheel(Wheel, Ground, Motion, State, DtS);
}

// ---- Implicit wheel-speed solve -------------------------------------------------------------------------------

double ShearForceAtSpeed(const FPreparedWheel& W, const FWheelState& State, double SpeedRadS, double DtS,
                         double* ShearDisplacementOut)
{
    if (!W.bContact)
    {
        if (ShearDisplacementOut)
            *ShearDisplacementOut = 0.0;
        return 0.0;
    }
    const double Tread = SpeedRadS * W.RadiusM;
    FTyreForceInput In;
    In.Law = W.Law;
    In.GripForceN = W.GripForceN;
    In.ContactLengthM = W.ContactLengthM;
    In.ShearModulusM = W.ShearModulusM;
    In.SlipStiffness = W.SlipStiffness;
    In.LimitN = W.LimitN;
    if (W.bSteadySlip)
    {
        In.SlipT = Slip(Tread, W.VxMS); // the legacy model uses the steady slip, on soil and on hard ground
        if (ShearDisplacementOut)
            *ShearDisplacementOut = 0.0;
    }
    else
    {
        const double J = ShearDisplacement(State.ShearDisplacementM, Tread, W.VxMS, W.RelaxationLengthM, DtS);
        In.SlipT = J / W.RelaxationLengthM;
        if (ShearDisplacementOut)
            *ShearDisplacementOut = J;
    }
    return TyreForce(In);
}

double WheelResistingTorque(const FPreparedWheel& W, const FWheelState& State, double SpeedRadS, double DtS)
{
    const double Inertial = W.InertiaKgM2 * (SpeedRadS - State.SpeedRadS) / DtS;
    if (!W.bContact)
        return Inertial;
    return Inertial + W.RadiusM * ShearForceAtSpeed(W, State, SpeedRadS, DtS) +
           W.RollingTorqueNm() * std::tanh(SpeedRadS * W.RadiusM / 0.1);
}

double WheelSpeedForTorque(const FPreparedWheel& W, const FWheelState& State, double AxleTorqueNm, double BrakeTorqueNm,
                           double DtS)
{
    const double B = std::max(0.0, BrakeTorqueNm);
    auto F = [&](double Speed) {
        return WheelResistingTorque(W, State, Speed, DtS) + B * SignOf(Speed) - AxleTorqueNm;
    };
    return SolveIncreasingWithStick(F, std::abs(State.SpeedRadS) + 1.0);
}

namespace
{
// One axle of the solve: two wheels, locked or open, with brake capacities per wheel.
struct FAxle
{
    int Left, Right;
    bool bLocked;
    double Kappa;       // carrier speed over the rear carrier speed x
    double Brake[2];    // [N m]
};

struct FSystem
{
    std::span<const FPreparedWheel, WheelCount> Wheels;
    std::span<FWheelState, WheelCount> States;
    double DtS;

    // Torque at the carrier for a carrier speed Speed (not zero) and the wheel speeds it gives.
    double AxleTorque(const FAxle& A, double Speed, double* SpeedL, double* SpeedR) const
    {
        const FPreparedWheel& L = Wheels[A.Left];
        const FPreparedWheel& R = Wheels[A.Right];
        if (A.bLocked)
        {
            if (SpeedL)
                *SpeedL = *SpeedR = Speed;
            return WheelResistingTorque(L, States[A.Left], Speed, DtS) +
                   WheelResistingTorque(R, States[A.Right], Speed, DtS) + (A.Brake[0] + A.Brake[1]) * SignOf(Speed);
        }
        // Open: equal torque T on both sides, w_L(T) + w_R(T) = 2 w_carrier.
        auto Sum = [&](double T) {
            return WheelSpeedForTorque(L, States[A.Left], T, A.Brake[0], DtS) +
                   WheelSpeedForTorque(R, States[A.Right], T, A.Brake[1], DtS) - 2.0 * Speed;
        };
        const double Scale = std::abs(WheelResistingTorque(L, States[A.Left], Speed, DtS)) + A.Brake[0] + 100.0;
        const double T = SolveIncreasingWithStick(Sum, Scale);
        if (SpeedL)
        {
            *SpeedL = WheelSpeedForTorque(L, States[A.Left], T, A.Brake[0], DtS);
            *SpeedR = 2.0 * Speed - *SpeedL;
        }
        return 2.0 * T;
    }
};

// Solves the coupled wheels for the rear carrier speed x: sum over the driven axles of kappa * carrier torque
// + I_refl (x - x_0)/dt = DriveTorque(x). Undriven axles roll free. Writes the wheel speeds.
template <typename TDrive>
double SolveCoupled(const FSystem& Sys, std::span<const FAxle> Driven, std::span<const FAxle> Free, double X0,
                    double ReflectedInertia, const TDrive& DriveTorque)
{
    auto H = [&](double X) {
        double Sum = ReflectedInertia * (X - X0) / Sys.DtS - DriveTorque(X);
        for (const FAxle& A : Driven)
            Sum += A.Kappa * Sys.AxleTorque(A, A.Kappa * X, nullptr, nullptr);
        return Sum;
    };
    const double X = SolveIncreasingWithStick(H, std::abs(X0) + 1.0);
    for (const FAxle& A : Driven)
    {
        double L = 0.0, R = 0.0;
        if (X != 0.0)
            Sys.AxleTorque(A, A.Kappa * X, &L, &R);
        Sys.States[A.Left].SpeedRadS = L;
        Sys.States[A.Right].SpeedRadS = R;
    }
    for (const FAxle& A : Free)
    {
        const double L = WheelSpeedForTorque(Sys.Wheels[A.Left], Sys.States[A.Left], 0.0, A.Brake[0], Sys.DtS);
        const double R = WheelSpeedForTorque(Sys.Wheels[A.Right], Sys.States[A.Right], 0.0, A.Brake[1], Sys.DtS);
        Sys.States[A.Left].SpeedRadS = L;
        Sys.States[A.Right].SpeedRadS = R;
    }
    return X;
}

double InterpolateTorque(const std::vector<FEngineCurvePoint>& Curve, double Speed)
{
    if (Curve.empty() || Speed <= 0.0)
        return 0.0;
    if (Speed <= Curve.front().SpeedRadS)
        return Curve.front().TorqueNm;
    for (size_t I = 1; I < Curve.size(); ++I)
        if (Speed <= Curve[I].SpeedRadS)
        {
            const FEngineCurvePoint& A = Curve[I - 1];
            const FEngineCurvePoint& B = Curve[I];
            return A.TorqueNm + (B.TorqueNm - A.TorqueNm) * (Speed - A.SpeedRadS) / (B.SpeedRadS - A.SpeedRadS);
        }
    return Curve.back().TorqueNm;
}

double FrontKappa(std::span<const FPreparedWheel, WheelCount> Wheels, double Lead)
{
    // w_f r_f = (1 + lead) w_r r_r.
    return (1.0 + Lead) * Wheels[RL].RadiusM / Wheels[FL].RadiusM;
}
} // namespace

double GovernedEngineTorqueNm(const FDrivelineParameters& P, double EngineSpeedRadS, double Throttle)
{
    const double Set = P.IdleSpeedRadS + std::clamp(Throttle, 0.0, 1.0) * (P.HighIdleSpeedRadS - P.IdleSpeedRadS);
    const double Droop = std::max(1.0, P.HighIdleSpeedRadS - P.RatedSpeedRadS);
    return InterpolateTorque(P.TorqueCurve, EngineSpeedRadS) * std::clamp((Set - EngineSpeedRadS) / Droop, 0.0, 1.0);
}

void SolveDriveline(const FDrivelineParameters& P, const FDriveControls& Controls,
                    std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                    FDrivelineState& Driveline, double DtS)
{
    // Brakes 1.5 b_k N r on every wheel.
    const double Bk = std::clamp(Controls.Brake, 0.0, 1.0);
    double Brake[WheelCount];
    for (int I = 0; I < WheelCount; ++I)
        Brake[I] = 1.5 * Bk * Wheels[I].LoadN * Wheels[I].RadiusM;
    const FAxle Rear{RL, RR, P.bRearDiffLocked, 1.0, {Brake[RL], Brake[RR]}};
    const FAxle Front{FL, FR, P.bFrontDiffLocked, FrontKappa(Wheels, P.FrontDriveLead), {Brake[FL], Brake[FR]}};
    FAxle Driven[2] = {Rear, Front};
    const std::span<const FAxle> DrivenSpan(Driven, P.bFrontDriveEngaged ? 2 : 1);
    const std::span<const FAxle> FreeSpan(&Front, P.bFrontDriveEngaged ? 0 : 1);
    const FSystem Sys{Wheels, States, DtS};
    const double X0 = 0.5 * (States[RL].SpeedRadS + States[RR].SpeedRadS);

    const bool bInGear = Controls.Gear >= 0 && Controls.Gear < static_cast<int>(P.GearRatios.size());
    if (!bInGear)
    {
        SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, 0.0, [](double) { return 0.0; });
        Driveline.bClutchLocked = false;
        Driveline.AxleTorqueNm = 0.0;
        Driveline.EngineSpeedRadS = P.IdleSpeedRadS + std::clamp(Controls.Throttle, 0.0, 1.0) *
                                                          (P.HighIdleSpeedRadS - P.IdleSpeedRadS);
        return;
    }
    const double Dir = Controls.bReverse ? -1.0 : 1.0;
    const double G = P.GearRatios[Controls.Gear];
    // The clutch locks once the engine turns at the launch speed or faster; below it, it slips at that speed.
    const double Launch = P.IdleSpeedRadS + 0.3 * std::clamp(Controls.Throttle, 0.0, 1.0) *
                                                (P.RatedSpeedRadS - P.IdleSpeedRadS);
    auto Locked = [&](double X) {
        return Dir * P.Efficiency * G * GovernedEngineTorqueNm(P, Dir * G * X, Controls.Throttle);
    };
    const double XLocked = SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, P.EngineInertiaKgM2 * G * G, Locked);
    if (Dir * G * XLocked >= Launch)
    {
        Driveline.bClutchLocked = true;
        Driveline.EngineSpeedRadS = Dir * G * XLocked;
        Driveline.AxleTorqueNm = Locked(XLocked);
        return;
    }
    const double Slipping = Dir * P.Efficiency * G * GovernedEngineTorqueNm(P, Launch, Controls.Throttle);
    SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, 0.0, [&](double) { return Slipping; });
    Driveline.bClutchLocked = false;
    Driveline.EngineSpeedRadS = Launch;
    Driveline.AxleTorqueNm = Slipping;
}

void SolveUtvDriveline(const FDrivelineParameters& P, const FDriveControls& Controls,
                       std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                       FDrivelineState& Driveline, double DtS)
{
    // Hydraulic brakes: line pressure times a torque gain per wheel.
    const double Pressure = std::clamp(Controls.Brake, 0.0, 1.0) * P.BrakeMaxPressurePa;
    const double BF = Pressure * P.FrontBrakeGainNmPerPa, BR = Pressure * P.RearBrakeGainNmPerPa;
    const FAxle Rear{RL, RR, P.bRearDiffLocked, 1.0, {BR, BR}};
    const FAxle Front{FL, FR, P.bFrontDiffLocked, FrontKappa(Wheels, P.FrontDriveLead), {BF, BF}};
    FAxle Driven[2] = {Rear, Front};
    const std::span<const FAxle> DrivenSpan(Driven, P.bFrontDriveEngaged ? 2 : 1);
    const std::span<const FAxle> FreeSpan(&Front, P.bFrontDriveEngaged ? 0 : 1);
    const FSystem Sys{Wheels, States, DtS};
    const double X0 = 0.5 * (States[RL].SpeedRadS + States[RR].SpeedRadS);
    const double Dir = Controls.bReverse ? -1.0 : 1.0;
    const double Throttle = std::clamp(Controls.Throttle, 0.0, 1.0);
    const double Radius = Wheels[RL].RadiusM;
    const double TopSpeed = Controls.bReverse ? 0.3 * P.TopSpeedMS : P.TopSpeedMS;
    // Constant power P / w at the rear carrier, limited by the lowest ratio, faded to zero at the top speed.
    auto Drive = [&](double X) {
        const double Speed = std::abs(X);
        const double Torque = std::min(P.MaxAxleTorqueNm, P.Efficiency * P.EnginePowerW / std::max(Speed, 1e-6));
        const double Fade = std::clamp((TopSpeed - Speed * Radius) / (0.1 * TopSpeed), 0.0, 1.0);
        return Dir * Throttle * Torque * Fade;
    };
    const double X = SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, 0.0, Drive);
    Driveline.bClutchLocked = Throttle > 0.0;
    Driveline.AxleTorqueNm = Drive(X);
    Driveline.EngineSpeedRadS = 0.0;
}

void SettleWheels(std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                  std::span<FWheelForces, WheelCount> Forces, double DtS)
{
    for (int I = 0; I < WheelCount; ++I)
    {
        const FPreparedWheel& W = Wheels[I];
        FWheelState& S = States[I];
        FWheelForces& F = Forces[I];
        F = FWheelForces{};
        const double Tread = S.SpeedRadS * W.RadiusM;
        F.SlipValue = Slip(Tread, W.VxMS);
        if (!W.bContact)
        {
            S.ShearDisplacementM = 0.0; // no contact, no shear
            continue;
        }
        double J = 0.0;
        F.ShearForceN = ShearForceAtSpeed(W, S, S.SpeedRadS, DtS, &J);
        F.SlipT = W.bSteadySlip ? F.SlipValue : J / W.RelaxationLengthM;
        F.EffectiveResistanceN = EffectiveResistance(W.ResistanceN, W.VxMS, W.StaticLoadN, DtS);
        F.LongitudinalForceN = F.ShearForceN - F.EffectiveResistanceN;
        F.LateralForceN = W.LateralForceN;
        F.RollingTorqueNm = W.RollingTorqueNm() * std::tanh(Tread / 0.1);
        F.DriveTorqueNm = W.RadiusM * F.ShearForceN + F.RollingTorqueNm;
        S.ShearDisplacementM = J;
        S.SlipLag = LagSlip(S.SlipLag, F.SlipValue, W.ContactLengthM, W.VxMS, DtS);
    }
}

FStandstillHold StandstillHold(std::span<const FPreparedWheel, WheelCount> Wheels,
                               std::span<const FWheelState, WheelCount> States, double ChassisSpeedMS,
                               double ExternalForceN, double MassKg, double DtS)
{
    FStandstillHold H;
    if (!(std::abs(ChassisSpeedMS) < StandstillHoldSpeedMS))
        return H;
    double LoadSum = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        if (!Wheels[I].bContact)
            continue;
        if (States[I].SpeedRadS != 0.0)
            return H; // a wheel turns: not held by the brakes
        LoadSum += Wheels[I].LoadN;
    }
    if (!(LoadSum > 0.0))
        return H;
    const double Required = -(ExternalForceN + MassKg * ChassisSpeedMS / DtS);
    for (int I = 0; I < WheelCount; ++I)
    {
        if (!Wheels[I].bContact)
            continue;
        const double Share = Required * Wheels[I].LoadN / LoadSum;
        if (std::abs(Share) > Wheels[I].LimitN)
            return FStandstillHold{}; // the brakes hold the wheels but the tyres slide
        H.LongitudinalForceN[I] = Share;
    }
    H.bHeld = true;
    return H;
}
} // namespace Acres
