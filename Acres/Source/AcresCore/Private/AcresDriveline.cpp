// AcresDriveline.cpp: the implicit wheel-speed solve (ShearForceAndSlope, WheelSpeedForTorque) and the drivelines
// that couple the wheels to the engine (SolveDriveline, powershift; SolveUtvDriveline, CVT). See AcresVehicleModel.h.
#include "AcresVehicleModel.h"
#include "AcresVehicleModelFast.h"
#include "AcresVehicleModelInternal.h"

#include "AcresSimModel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

namespace Acres
{
namespace
{
double SignOf(double X) { return X > 0.0 ? 1.0 : (X < 0.0 ? -1.0 : 0.0); }

// Root of a non-decreasing F: Newton from a guess, kept inside a bracket once the sign has changed, bisection where
// a Newton step leaves the bracket or the slope vanishes. Converges to the last bits in a few steps for the smooth
// wheel torques; the bracket makes jumps (brakes) safe.
template <typename TFunction>
double SolveMonotone(const TFunction& F, double Guess, double StepScale)
{
    double Lo = -INFINITY, Hi = INFINITY;
    double X = Guess;
    double Step = std::max(1e-6, StepScale);
    for (int I = 0; I < 200; ++I)
    {
        const FValueSlope V = F(X);
        // Converged when the Newton estimate of the error is below 1e-13 of the value (or of 1).
        if (V.Value == 0.0 || (V.Slope > 0.0 && std::abs(V.Value) <= 1e-13 * V.Slope * std::max(1.0, std::abs(X))))
            return X;
        if (V.Value < 0.0)
            Lo = X;
        else
            Hi = X;
        double Next;
        if (std::isfinite(Lo) && std::isfinite(Hi))
        {
            Next = V.Slope > 0.0 ? X - V.Value / V.Slope : 0.5 * (Lo + Hi);
            if (!(Next > Lo && Next < Hi))
                Next = 0.5 * (Lo + Hi);
            if (Hi - Lo <= 4e-16 * std::max(1.0, std::abs(X)))
                return 0.5 * (Lo + Hi);
        }
        else
        {
            // No bracket yet: a Newton step, limited to a growing step towards the root.
            const double Dir = V.Value < 0.0 ? 1.0 : -1.0;
            double Newton = V.Slope > 0.0 ? -V.Value / V.Slope : Dir * Step;
            if (!(Newton * Dir > 0.0) || std::abs(Newton) > Step)
                Newton = Dir * Step;
            Next = X + Newton;
            Step *= 4.0;
        }
        if (std::abs(Next - X) <= 1e-15 * std::max(1.0, std::abs(X)))
            return Next;
        X = Next;
    }
    return X;
}
} // namespace

FValueSlope ShearForceAndSlope(const FPreparedWheel& W, const FWheelState& State, double Speed, double Dt,
                               double* JOut)
{
    if (JOut)
        *JOut = 0.0;
    if (!W.bContact)
        return {0.0, 0.0};
    const double R = W.RadiusM, Tread = Speed * R;
    // The slip of the force law and its slope in w: the steady slip (legacy), or j+ / h_r by backward Euler.
    FValueSlope St;
    if (W.bSteadySlip)
        St = SlipAndSlope(Tread, W.VxMS, R);
    else
    {
        const double Hr = std::max(0.05, W.RelaxationLengthM);
        const FValueSlope J =
            ContactLaws::ShearDisplacementAndSlope(State.ShearDisplacementM, Tread, W.VxMS, Hr, Dt, R);
        St = {J.Value / Hr, J.Slope / Hr};
        if (JOut)
            *JOut = J.Value;
    }
    const FValueSlope F = ContactLaws::TyreForceAndSlope(
        {W.Law, W.GripForceN, St.Value, W.ContactLengthM, W.ShearModulusM, W.SlipStiffness, W.LimitN});
    return {F.Value, F.Slope * St.Slope};
}

namespace
{
// The resisting torque of a wheel at an end-of-step speed, brakes aside, and its slope; with Solved, the shear force
// of this trial is kept for SettleWheels.
ACRES_INLINE inline FValueSlope WheelTorque(const FPreparedWheel& W, const FWheelState& State, double Speed, double Dt,
                                            FSolvedShear::FWheel* Solved = nullptr)
{
    const double Inertial = W.InertiaKgM2 / Dt;
    FValueSlope Q{Inertial * (Speed - State.SpeedRadS), Inertial};
    if (!W.bContact)
        return Q;
    double J = 0.0;
    const FValueSlope F = ShearForceAndSlope(W, State, Speed, Dt, &J);
    if (Solved)
        *Solved = {true, Speed, F.Value, J};
    const double Th = W.RollingTorqueNm(), Smooth = SaturatingTanh(Speed * W.RadiusM / 0.1);
    Q.Value += W.RadiusM * F.Value + Th * Smooth;
    Q.Slope += W.RadiusM * F.Slope + Th * (1.0 - Smooth * Smooth) * W.RadiusM / 0.1;
    return Q;
}
} // namespace

double ShearForceAtSpeed(const FPreparedWheel& W, const FWheelState& State, double SpeedRadS, double DtS,
                         double* ShearDisplacementOut)
{
    return ShearForceAndSlope(W, State, SpeedRadS, DtS, ShearDisplacementOut).Value;
}

double WheelSpeedForTorque(const FPreparedWheel& W, const FWheelState& State, double AxleTorqueNm, double BrakeTorqueNm,
                           double DtS)
{
    // The brake holds the wheel when the torque left at zero speed is within its capacity: exactly zero.
    const double B = std::max(0.0, BrakeTorqueNm);
    const double Q0 = WheelTorque(W, State, 0.0, DtS).Value;
    if (B > 0.0 && std::abs(AxleTorqueNm - Q0) <= B)
        return 0.0;
    const double Side = AxleTorqueNm > Q0 ? 1.0 : -1.0;
    const double Target = AxleTorqueNm - Side * B;
    auto F = [&](double Speed) {
        FValueSlope Q = WheelTorque(W, State, Speed, DtS);
        Q.Value -= Target;
        return Q;
    };
    const double Guess = B > 0.0 && State.SpeedRadS * Side <= 0.0 ? 0.0 : State.SpeedRadS;
    const double Speed = SolveMonotone(F, Guess, std::abs(State.SpeedRadS) + 1.0);
    return B > 0.0 && Speed * Side < 0.0 ? 0.0 : Speed;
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
    FSolvedShear* Solved; // nullptr: the reference solve keeps nothing
    /// Per open axle (by its left wheel), its last trial of this solve: the difference D [rad/s] it found at the
    /// carrier speed [rad/s], and dD/dc there, -(L' - R') / (L' + R') [-]. The next trial starts from D moved to
    /// first order with the carrier. Part of the solve (both steps run it), not a cache; D is NaN before the first.
    struct FAxleTrial
    {
        double DifferenceRadS = NAN, CarrierRadS = 0.0, Slope = 0.0;
    };
    mutable std::array<FAxleTrial, WheelCount> LastTrial{};

    FValueSlope Side(int I, double Speed, double Brake) const
    {
        FValueSlope Q = WheelTorque(Wheels[I], States[I], Speed, DtS, Solved ? &Solved->Wheels[I] : nullptr);
        Q.Value += Brake * SignOf(Speed);
        return Q;
    }

    // Torque at the carrier for a carrier speed (not zero) and its slope; the wheel speeds it gives.
    FValueSlope AxleTorque(const FAxle& A, double Carrier, double* SpeedL, double* SpeedR) const
    {
        if (A.bLocked)
        {
            if (SpeedL)
                *SpeedL = *SpeedR = Carrier;
            const FValueSlope L = Side(A.Left, Carrier, A.Brake[0]), R = Side(A.Right, Carrier, A.Brake[1]);
            return {L.Value + R.Value, L.Slope + R.Slope};
        }
        // Open: equal torque on both sides at w_L = c + d, w_R = c - d; G(d) = T_L - T_R rises with d. The sides of
        // the last trial are kept: the solver returns the point it evaluated last.
        double LastD = NAN;
        FValueSlope L{}, R{};
        auto G = [&](double D) {
            L = Side(A.Left, Carrier + D, A.Brake[0]);
            R = Side(A.Right, Carrier - D, A.Brake[1]);
            LastD = D;
            return FValueSlope{L.Value - R.Value, L.Slope + R.Slope};
        };
        // The first trial of the solve starts from the step's own difference, every later one from its previous
        // trial's (the carrier moves little between trials: two evaluations, not three).
        FAxleTrial& Trial = LastTrial[A.Left];
        const double Guess = std::isnan(Trial.DifferenceRadS)
                                 ? 0.5 * (States[A.Left].SpeedRadS - States[A.Right].SpeedRadS)
                                 : Trial.DifferenceRadS + Trial.Slope * (Carrier - Trial.CarrierRadS);
        const double D = SolveMonotone(G, Guess, 0.01 * (std::abs(Carrier) + 1.0));
        if (D != LastD)
            G(D);
        Trial = {D, Carrier, L.Slope + R.Slope > 0.0 ? -(L.Slope - R.Slope) / (L.Slope + R.Slope) : 0.0};
        if (SpeedL)
            *SpeedL = Carrier + D, *SpeedR = Carrier - D;
        // dA/dc with the difference following: the harmonic combination 4 L' R' / (L' + R').
        const double Slope = L.Slope + R.Slope > 0.0 ? 4.0 * L.Slope * R.Slope / (L.Slope + R.Slope) : 0.0;
        return {L.Value + R.Value, Slope};
    }

    // The carrier torque at zero carrier speed, brakes at the end of their band (Sign -1 or +1).
    double AxleTorqueAtRest(const FAxle& A, double Sign) const
    {
        return WheelTorque(Wheels[A.Left], States[A.Left], 0.0, DtS).Value +
               WheelTorque(Wheels[A.Right], States[A.Right], 0.0, DtS).Value + Sign * (A.Brake[0] + A.Brake[1]);
    }
};

// Solves the coupled wheels for the rear carrier speed x:
//   sum over the driven axles of kappa A(kappa x) + I_refl (x - x_0)/dt - T_in(x) = 0,
// exactly x = 0 when the brakes hold; the undriven axles roll free. Writes the wheel speeds.
template <typename TDrive>
double SolveCoupled(const FSystem& Sys, std::span<const FAxle> Driven, std::span<const FAxle> Free, double X0,
                    double ReflectedInertia, const TDrive& DriveTorque)
{
    double BrakeSum = 0.0;
    for (const FAxle& A : Driven)
        BrakeSum += A.Brake[0] + A.Brake[1];
    double X = 0.0;
    bool bHeld = false;
    if (BrakeSum > 0.0)
    {
        const FValueSlope T0 = DriveTorque(0.0);
        double AtRestLo = -ReflectedInertia * X0 / Sys.DtS - T0.Value, AtRestHi = AtRestLo;
        for (const FAxle& A : Driven)
        {
            AtRestLo += A.Kappa * Sys.AxleTorqueAtRest(A, -1.0);
            AtRestHi += A.Kappa * Sys.AxleTorqueAtRest(A, 1.0);
        }
        bHeld = AtRestLo <= 0.0 && AtRestHi >= 0.0;
    }
    // The wheel speeds of the last trial are kept: the solver returns the point it evaluated last.
    double LastX = NAN;
    double Speeds[2][2] = {};
    if (!bHeld)
    {
        auto H = [&](double Speed) {
            const FValueSlope T = DriveTorque(Speed);
            FValueSlope Sum{ReflectedInertia * (Speed - X0) / Sys.DtS - T.Value, ReflectedInertia / Sys.DtS - T.Slope};
            for (size_t K = 0; K < Driven.size(); ++K)
            {
                const FAxle& A = Driven[K];
                const FValueSlope Axle = Sys.AxleTorque(A, A.Kappa * Speed, &Speeds[K][0], &Speeds[K][1]);
                Sum.Value += A.Kappa * Axle.Value;
                Sum.Slope += A.Kappa * A.Kappa * Axle.Slope;
            }
            LastX = Speed;
            return Sum;
        };
        X = SolveMonotone(H, X0, std::abs(X0) + 1.0);
        if (X != LastX)
            H(X);
    }
    for (size_t K = 0; K < Driven.size(); ++K)
    {
        const FAxle& A = Driven[K];
        Sys.States[A.Left].SpeedRadS = bHeld ? 0.0 : Speeds[K][0];
        Sys.States[A.Right].SpeedRadS = bHeld ? 0.0 : Speeds[K][1];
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

// The full-load curve and its slope.
FValueSlope InterpolateTorque(const std::vector<FEngineCurvePoint>& Curve, double Speed)
{
    if (Curve.empty() || Speed <= 0.0)
        return {0.0, 0.0};
    if (Speed <= Curve.front().SpeedRadS)
        return {Curve.front().TorqueNm, 0.0};
    for (size_t I = 1; I < Curve.size(); ++I)
        if (Speed <= Curve[I].SpeedRadS)
        {
            const FEngineCurvePoint& A = Curve[I - 1];
            const FEngineCurvePoint& B = Curve[I];
            const double Slope = (B.TorqueNm - A.TorqueNm) / (B.SpeedRadS - A.SpeedRadS);
            return {A.TorqueNm + Slope * (Speed - A.SpeedRadS), Slope};
        }
    return {Curve.back().TorqueNm, 0.0};
}

// Engine torque with a droop governor and its slope: the full-load curve up to the set speed minus the droop band
// (high idle - rated), then linear to zero at the set speed, which runs from idle (throttle 0) to high idle [N m].
FValueSlope GovernedTorque(const FDrivelineParameters& P, double Speed, double Throttle)
{
    const double Set = P.IdleSpeedRadS + std::clamp(Throttle, 0.0, 1.0) * (P.HighIdleSpeedRadS - P.IdleSpeedRadS);
    const double Droop = std::max(1.0, P.HighIdleSpeedRadS - P.RatedSpeedRadS);
    const double Share = (Set - Speed) / Droop;
    const FValueSlope Full = InterpolateTorque(P.TorqueCurve, Speed);
    if (Share >= 1.0)
        return Full;
    if (Share <= 0.0)
        return {0.0, 0.0};
    return {Full.Value * Share, Full.Slope * Share - Full.Value / Droop};
}

double FrontKappa(std::span<const FPreparedWheel, WheelCount> Wheels, double Lead)
{
    // w_f r_f = (1 + lead) w_r r_r.
    return (1.0 + Lead) * Wheels[RL].RadiusM / Wheels[FL].RadiusM;
}
} // namespace

namespace
{
void SolvePowershift(const FDrivelineParameters& P, const FDriveControls& Controls,
                     std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                     FDrivelineState& Driveline, double DtS, FSolvedShear* Solved)
{
    // Brakes 1.5 b_k N r on every wheel.
    const double Bk = std::clamp(Controls.Brake, 0.0, 1.0);
    double Brake[WheelCount];
    for (int I = 0; I < WheelCount; ++I)
        Brake[I] = 1.5 * Bk * Wheels[I].LoadN * Wheels[I].RadiusM;
    const FAxle Rear{RL, RR, P.bRearDiffLocked, 1.0, {Brake[RL], Brake[RR]}};
    const FAxle Front{FL, FR, P.bFrontDiffLocked, FrontKappa(Wheels, P.FrontDriveLead), {Brake[FL], Brake[FR]}};
    const FAxle Driven[2] = {Rear, Front};
    const std::span<const FAxle> DrivenSpan(Driven, P.bFrontDriveEngaged ? 2 : 1);
    const std::span<const FAxle> FreeSpan(&Front, P.bFrontDriveEngaged ? 0 : 1);
    const FSystem Sys{Wheels, States, DtS, Solved};
    const double X0 = 0.5 * (States[RL].SpeedRadS + States[RR].SpeedRadS);

    const bool bInGear = Controls.Gear >= 0 && Controls.Gear < static_cast<int>(P.GearRatios.size());
    if (!bInGear)
    {
        SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, 0.0, [](double) { return FValueSlope{0.0, 0.0}; });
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
        const FValueSlope E = GovernedTorque(P, Dir * G * X, Controls.Throttle);
        return FValueSlope{Dir * P.Efficiency * G * E.Value, P.Efficiency * G * G * E.Slope};
    };
    // The solve writes only the wheel speeds (and Solved, whose trials are at speeds it records).
    const std::array<double, WheelCount> StartSpeeds{States[0].SpeedRadS, States[1].SpeedRadS, States[2].SpeedRadS,
                                                     States[3].SpeedRadS};
    const double XLocked = SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, P.EngineInertiaKgM2 * G * G, Locked);
    if (Dir * G * XLocked >= Launch)
    {
        Driveline.bClutchLocked = true;
        Driveline.EngineSpeedRadS = Dir * G * XLocked;
        Driveline.AxleTorqueNm = Locked(XLocked).Value;
        return;
    }
    for (int I = 0; I < WheelCount; ++I)
        States[I].SpeedRadS = StartSpeeds[I]; // the locked trial wrote its speeds: back to the step's own
    const double Slipping = Dir * P.Efficiency * G * GovernedTorque(P, Launch, Controls.Throttle).Value;
    SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, 0.0, [&](double) { return FValueSlope{Slipping, 0.0}; });
    Driveline.bClutchLocked = false;
    Driveline.EngineSpeedRadS = Launch;
    Driveline.AxleTorqueNm = Slipping;
}

void SolveCvt(const FDrivelineParameters& P, const FDriveControls& Controls,
              std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
              FDrivelineState& Driveline, double DtS, FSolvedShear* Solved)
{
    // Hydraulic brakes: line pressure times a torque gain per wheel.
    const double Pressure = std::clamp(Controls.Brake, 0.0, 1.0) * P.BrakeMaxPressurePa;
    const double BF = Pressure * P.FrontBrakeGainNmPerPa, BR = Pressure * P.RearBrakeGainNmPerPa;
    const FAxle Rear{RL, RR, P.bRearDiffLocked, 1.0, {BR, BR}};
    const FAxle Front{FL, FR, P.bFrontDiffLocked, FrontKappa(Wheels, P.FrontDriveLead), {BF, BF}};
    const FAxle Driven[2] = {Rear, Front};
    const std::span<const FAxle> DrivenSpan(Driven, P.bFrontDriveEngaged ? 2 : 1);
    const std::span<const FAxle> FreeSpan(&Front, P.bFrontDriveEngaged ? 0 : 1);
    const FSystem Sys{Wheels, States, DtS, Solved};
    const double X0 = 0.5 * (States[RL].SpeedRadS + States[RR].SpeedRadS);
    const double Dir = Controls.bReverse ? -1.0 : 1.0;
    const double Throttle = std::clamp(Controls.Throttle, 0.0, 1.0);
    const double Radius = Wheels[RL].RadiusM;
    const double TopSpeed = Controls.bReverse ? 0.3 * P.TopSpeedMS : P.TopSpeedMS;
    // Constant power P / w at the rear carrier, limited by the lowest ratio, faded to zero at the top speed.
    auto Drive = [&](double X) {
        const double Speed = std::abs(X);
        const double PowerTorque = P.Efficiency * P.EnginePowerW / std::max(Speed, 1e-6);
        const bool bPowerLimited = PowerTorque < P.MaxAxleTorqueNm;
        const double Torque = bPowerLimited ? PowerTorque : P.MaxAxleTorqueNm;
        const double DTorque = bPowerLimited ? -PowerTorque / std::max(Speed, 1e-6) * SignOf(X) : 0.0;
        const double FadeArg = (TopSpeed - Speed * Radius) / (0.1 * TopSpeed);
        const double Fade = std::clamp(FadeArg, 0.0, 1.0);
        const double DFade = FadeArg > 0.0 && FadeArg < 1.0 ? -Radius * SignOf(X) / (0.1 * TopSpeed) : 0.0;
        return FValueSlope{Dir * Throttle * Torque * Fade, Dir * Throttle * (DTorque * Fade + Torque * DFade)};
    };
    const double X = SolveCoupled(Sys, DrivenSpan, FreeSpan, X0, 0.0, Drive);
    Driveline.bClutchLocked = Throttle > 0.0;
    Driveline.AxleTorqueNm = Drive(X).Value;
    Driveline.EngineSpeedRadS = 0.0;
}
} // namespace

void SolveDriveline(const FDrivelineParameters& P, const FDriveControls& Controls,
                    std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                    FDrivelineState& Driveline, double DtS)
{
    SolvePowershift(P, Controls, Wheels, States, Driveline, DtS, nullptr);
}

void SolveDriveline(const FDrivelineParameters& P, const FDriveControls& Controls,
                    std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                    FDrivelineState& Driveline, double DtS, FSolvedShear& Solved)
{
    Solved = FSolvedShear{};
    SolvePowershift(P, Controls, Wheels, States, Driveline, DtS, &Solved);
}

void SolveUtvDriveline(const FDrivelineParameters& P, const FDriveControls& Controls,
                       std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                       FDrivelineState& Driveline, double DtS)
{
    SolveCvt(P, Controls, Wheels, States, Driveline, DtS, nullptr);
}

void SolveUtvDriveline(const FDrivelineParameters& P, const FDriveControls& Controls,
                       std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                       FDrivelineState& Driveline, double DtS, FSolvedShear& Solved)
{
    Solved = FSolvedShear{};
    SolveCvt(P, Controls, Wheels, States, Driveline, DtS, &Solved);
}
} // namespace Acres
