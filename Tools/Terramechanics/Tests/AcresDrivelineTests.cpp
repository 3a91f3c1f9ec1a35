// Tests of AcresDriveline: the solver's shear force and its slope, and the driveline laws (efficiency, brakes).
#include "AcresSimModel.h"
#include "AcresVehicleModel.h"
#include "TestSupport.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <random>

using namespace Acres;

namespace
{
bool SameBits(double A, double B) { return std::memcmp(&A, &B, sizeof A) == 0; }

// A random prepared wheel in contact for the shear-force checks (soil or hard, a fifth legacy steady-slip), its
// shear state and a wheel speed of 0.7 to 1.3 times rolling; the limit is LimitLo + LimitSpan u of the grip.
struct FRandomShearCase
{
    FPreparedWheel W;
    FWheelState S;
    double SpeedRadS = 0.0;
};
FRandomShearCase RandomShearCase(std::mt19937_64& Rng, double LimitLo, double LimitSpan)
{
    std::uniform_real_distribution<double> U(0.0, 1.0);
    FRandomShearCase C;
    FPreparedWheel& W = C.W;
    W.bContact = true;
    W.Law = U(Rng) < 0.5 ? EContactLaw::Soil : EContactLaw::Hard;
    W.bSteadySlip = U(Rng) < 0.2;
    W.GripForceN = 2e4 * U(Rng);
    W.LimitN = W.GripForceN * (LimitLo + LimitSpan * U(Rng));
    W.ContactLengthM = 0.1 + 0.6 * U(Rng);
    W.RelaxationLengthM = std::max(0.05, W.ContactLengthM / 2.0);
    W.ShearModulusM = 0.01 + 0.03 * U(Rng);
    W.RadiusM = 0.5 + 0.5 * U(Rng);
    W.VxMS = (U(Rng) - 0.3) * 6.0;
    C.S.ShearDisplacementM = (U(Rng) - 0.5) * 0.1;
    C.SpeedRadS = W.VxMS / W.RadiusM * (0.7 + 0.6 * U(Rng));
    return C;
}
} // namespace

// Issue 25: ShearForceAndSlope's slope dF_s/dw against the central difference of ShearForceAtSpeed, away from the
// kinks (w r = max(|v_x|, 0.2), j+ at +-h_r, s_t = 0, F_s at +-F_lim: where the slopes a step to either side differ).
TEST(VehicleModel, ShearForceAndSlopeHasTheFiniteDifferenceSlope)
{
    std::mt19937_64 Rng(19);
    int Smooth = 0;
    for (int I = 0; I < 4000; ++I)
    {
        const auto [W, S, Speed] = RandomShearCase(Rng, 0.3, 1.0);
        const double Dt = DefaultStepS;
        const double H = 1e-6 * std::max(1.0, std::abs(Speed));
        const FValueSlope F = ShearForceAndSlope(W, S, Speed, Dt);
        const double Left = ShearForceAndSlope(W, S, Speed - 100.0 * H, Dt).Slope;
        const double Right = ShearForceAndSlope(W, S, Speed + 100.0 * H, Dt).Slope;
        if (std::abs(Left - Right) > 1e-3 * std::max({1.0, std::abs(Left), std::abs(Right)}))
            continue; // a kink nearby
        ++Smooth;
        const double Fp = ShearForceAtSpeed(W, S, Speed + H, Dt), Fm = ShearForceAtSpeed(W, S, Speed - H, Dt);
        const double Fd = (Fp - Fm) / (2.0 * H);
        const double Rounding = 4.0 * 2.2e-16 * std::max(std::abs(Fp), std::abs(Fm)) / H;
        EXPECT_NEAR(Fd, F.Slope, 1e-5 * std::max({1.0, std::abs(F.Slope), std::abs(Fd)}) + Rounding) << I;
    }
    EXPECT_GT(Smooth, 1000);
}

TEST(VehicleModel, ShearForceAndSlopeIsTheShearForceAtSpeed)
{
    // ShearForceAndSlope (the driveline solve's evaluation) against ShearForceAtSpeed: the same F_s and j+, bit for
    // bit, on soil, hard and legacy (steady-slip) contacts; and its slope against the central difference.
    std::mt19937_64 Rng(13);
    for (int I = 0; I < 5000; ++I)
    {
        const auto [W, S, Speed] = RandomShearCase(Rng, 0.0, 1.2);
        const double Dt = DefaultStepS;
        double Ja = 0.0, Jb = 0.0;
        const FValueSlope F = ShearForceAndSlope(W, S, Speed, Dt, &Ja);
        ASSERT_TRUE(SameBits(F.Value, ShearForceAtSpeed(W, S, Speed, Dt, &Jb))) << I;
        ASSERT_TRUE(SameBits(Ja, Jb)) << I;
        ASSERT_TRUE(SameBits(F.Value, TyreForce({W.Law, W.GripForceN,
                                                 W.bSteadySlip ? Slip(Speed * W.RadiusM, W.VxMS)
                                                               : ShearDisplacement(S.ShearDisplacementM, Speed * W.RadiusM,
                                                                                   W.VxMS, W.RelaxationLengthM, Dt) /
                                                                     W.RelaxationLengthM,
                                                 W.ContactLengthM, W.ShearModulusM, W.SlipStiffness, W.LimitN})))
            << I;
    }
}

// Issue 25: the driveline law, not only the goldens. Clutch locked, the axle torque is eta G T_e(w_e): with the
// wheels off the ground (no tyre force) and heavy (their speed hardly changes in a step), the torque at the
// driveline's efficiency eta is eta times the torque at eta = 1, at the same engine speed.
TEST(Driveline, LockedClutchDeliversTheEfficiencyShareOfTheEngineTorque)
{
    const FDrivelineParameters& Shipped = Acres::Tests::ShippedTractor().Vehicle.Driveline;
    ASSERT_GT(Shipped.GearRatios.size(), 3u);
    const int Gear = 3;
    const double G = Shipped.GearRatios[Gear];
    auto Run = [&](double Eta) {
        FDrivelineParameters P = Shipped;
        P.Efficiency = Eta;
        std::array<FPreparedWheel, WheelCount> W{};
        std::array<FWheelState, WheelCount> S{};
        for (int I = 0; I < WheelCount; ++I)
        {
            W[I].RadiusM = 0.9;
            W[I].InertiaKgM2 = 1e7;
            S[I].SpeedRadS = 0.9 * Shipped.RatedSpeedRadS / G; // the engine at 0.9 of its rated speed
        }
        FDriveControls Controls;
        Controls.Throttle = 1.0;
        Controls.Gear = Gear;
        FDrivelineState D;
        SolveDriveline(P, Controls, W, S, D, 0.01);
        return D;
    };
    const FDrivelineState Real = Run(Shipped.Efficiency), Ideal = Run(1.0);
    ASSERT_TRUE(Real.bClutchLocked && Ideal.bClutchLocked);
    ASSERT_LT(Shipped.Efficiency, 0.99);
    EXPECT_NEAR(Real.EngineSpeedRadS, Ideal.EngineSpeedRadS, 1e-3 * Ideal.EngineSpeedRadS);
    EXPECT_GT(Ideal.AxleTorqueNm, 1000.0);
    EXPECT_NEAR(Real.AxleTorqueNm / Ideal.AxleTorqueNm, Shipped.Efficiency, 1e-4);
}

// Brakes 1.5 b_k N r on every wheel (the Maxxum): a wheel off the ground but loaded for the brake law, 10 kN,
// r = 0.9 m, I = 100 kg m^2, full brake in neutral, front drive off: in 0.01 s each wheel loses
// 1.5 x 10 kN x 0.9 m x 0.01 s / 100 kg m^2 = 1.35 rad/s.
TEST(Driveline, BrakesTakeOneAndAHalfTimesTheLoadTimesTheRadius)
{
    FDrivelineParameters P = Acres::Tests::ShippedTractor().Vehicle.Driveline;
    P.bFrontDriveEngaged = false;
    std::array<FPreparedWheel, WheelCount> W{};
    std::array<FWheelState, WheelCount> S{};
    for (int I = 0; I < WheelCount; ++I)
    {
        W[I].RadiusM = 0.9, W[I].InertiaKgM2 = 100.0, W[I].LoadN = 10000.0;
        S[I].SpeedRadS = 10.0;
    }
    FDriveControls Controls;
    Controls.Brake = 1.0;
    FDrivelineState D;
    SolveDriveline(P, Controls, W, S, D, 0.01);
    for (int I = 0; I < WheelCount; ++I)
        EXPECT_NEAR(S[I].SpeedRadS, 10.0 - 1.35, 1e-3) << I;
}

// Issue 25: the implicit wheel-speed law. Backward Euler of I dw/dt = T - B - r F_s(w) - T_h tanh(w r / 0.1): off the
// ground (no tyre force), I 10 kg m^2, dt 0.01 s, w 5 rad/s, T 200 N m, brake 50 N m: w+ = 5 + 0.01 x 150 / 10
// = 5.15 rad/s. A brake that can hold the wheel at zero gives exactly zero. On asphalt the solved speed satisfies the
// step's torque balance.
TEST(Driveline, WheelSpeedForTorqueIsTheBackwardEulerStepAndTheBrakeHolds)
{
    FPreparedWheel Free;
    Free.RadiusM = 0.9, Free.InertiaKgM2 = 10.0;
    FWheelState S;
    S.SpeedRadS = 5.0;
    EXPECT_NEAR(WheelSpeedForTorque(Free, S, 200.0, 50.0, 0.01), 5.15, 1e-9);
    EXPECT_NEAR(WheelSpeedForTorque(Free, S, -200.0, 0.0, 0.01), 4.8, 1e-9);
    S.SpeedRadS = 0.01; // the torque at zero speed, 10 x 0.01 / 0.01 = 10 N m, is within a brake of 500 N m
    EXPECT_EQ(WheelSpeedForTorque(Free, S, 0.0, 500.0, 0.01), 0.0);
    // On asphalt: I (w+ - w) / dt + r F_s(w+) + T_h tanh(w+ r / 0.1) = T at the solved w+.
    FPreparedWheel W;
    W.bContact = true, W.Law = EContactLaw::Hard, W.LoadN = 10000.0, W.GripForceN = 9000.0, W.LimitN = 9000.0;
    W.ContactLengthM = 0.3, W.RelaxationLengthM = 0.15, W.RadiusM = 0.9, W.InertiaKgM2 = 100.0, W.VxMS = 2.0;
    W.RollingCoefficient = 0.015;
    FWheelState Rolling;
    Rolling.SpeedRadS = 2.0 / 0.9;
    const double Dt = DefaultStepS, T = 3000.0;
    const double Wp = WheelSpeedForTorque(W, Rolling, T, 0.0, Dt);
    const double Balance = W.InertiaKgM2 * (Wp - Rolling.SpeedRadS) / Dt + W.RadiusM * ShearForceAtSpeed(W, Rolling, Wp, Dt) +
                           W.RollingTorqueNm() * std::tanh(Wp * W.RadiusM / 0.1);
    EXPECT_NEAR(Balance, T, 1e-6 * T);
    EXPECT_GT(Wp, Rolling.SpeedRadS);
}

// The Polaris's CVT (this project's design, AcresVehicleModel.h, the page Polaris Ranger Dynamics being unavailable):
// hydraulic brakes, line pressure x a torque gain per wheel. Half pedal: 0.5 x 7 MPa = 3.5 MPa; front 1.1e-4,
// rear 0.9e-4 N m/Pa: 385 and 315 N m. Wheels off the ground, I 10 kg m^2, 0.01 s: the front loses 0.385 rad/s, the
// rear 0.315 rad/s.
TEST(Driveline, CvtBrakesAreLinePressureTimesTheGainPerWheel)
{
    FDrivelineParameters P;
    P.Kind = EDrivelineKind::Cvt;
    P.bFrontDriveEngaged = false;
    std::array<FPreparedWheel, WheelCount> W{};
    std::array<FWheelState, WheelCount> S{};
    for (int I = 0; I < WheelCount; ++I)
    {
        W[I].RadiusM = 0.33, W[I].InertiaKgM2 = 10.0;
        S[I].SpeedRadS = 10.0;
    }
    FDriveControls Controls;
    Controls.Brake = 0.5;
    FDrivelineState D;
    SolveUtvDriveline(P, Controls, W, S, D, 0.01);
    EXPECT_NEAR(S[FL].SpeedRadS, 10.0 - 0.385, 1e-6);
    EXPECT_NEAR(S[FR].SpeedRadS, 10.0 - 0.385, 1e-6);
    EXPECT_NEAR(S[RL].SpeedRadS, 10.0 - 0.315, 1e-6);
    EXPECT_NEAR(S[RR].SpeedRadS, 10.0 - 0.315, 1e-6);
}

// The CVT's drive: constant power eta P / w at the rear carrier, limited by the lowest ratio's torque and faded
// linearly to zero over the last 10 % below the top speed. eta 0.88, P 61 kW, limit 1800 N m, top 26.8 m/s, r 0.33 m;
// heavy wheels off the ground (their speed stays): at 40 rad/s, 0.88 x 61000 / 40 = 1342 N m; at 5 rad/s the limit,
// 1800 N m; at a tread speed of 0.95 x 26.8 m/s, half the power torque; at the top speed, none.
TEST(Driveline, CvtDeliversConstantPowerUnderItsTorqueLimitAndFadesAtTheTopSpeed)
{
    FDrivelineParameters P;
    P.Kind = EDrivelineKind::Cvt;
    P.bFrontDriveEngaged = false;
    auto AxleTorque = [&](double Speed) {
        std::array<FPreparedWheel, WheelCount> W{};
        std::array<FWheelState, WheelCount> S{};
        for (int I = 0; I < WheelCount; ++I)
        {
            W[I].RadiusM = 0.33, W[I].InertiaKgM2 = 1e9;
            S[I].SpeedRadS = Speed;
        }
        FDriveControls Controls;
        Controls.Throttle = 1.0;
        FDrivelineState D;
        SolveUtvDriveline(P, Controls, W, S, D, 0.01);
        return D.AxleTorqueNm;
    };
    EXPECT_NEAR(AxleTorque(40.0), 0.88 * 61000.0 / 40.0, 1e-3);
    EXPECT_NEAR(AxleTorque(5.0), 1800.0, 1e-3);
    const double Fading = 0.95 * 26.8 / 0.33;
    EXPECT_NEAR(AxleTorque(Fading), 0.5 * 0.88 * 61000.0 / Fading, 1e-3);
    EXPECT_NEAR(AxleTorque(26.8 / 0.33), 0.0, 1e-3);
}

// Issue 25: the powershift's engine law (this project's design, AcresVehicleModel.h: the page Maxxum 150 Dynamics is
// not available): the full-load curve, linear between its points, up to the set speed minus the droop band
// (high idle - rated), then linear to zero at the set speed (high idle at full throttle). Clutch locked, heavy wheels
// off the ground: the axle torque is eta G T(w_e). The curve is interpolated here by hand from the shipped points.
TEST(Driveline, PowershiftTorqueIsTheInterpolatedCurveUnderTheDroopGovernor)
{
    FDrivelineParameters Shipped = Acres::Tests::ShippedTractor().Vehicle.Driveline;
    Shipped.bFrontDriveEngaged = false; // the rear carrier alone: w_e = G w exactly (the front's 2 % lead aside)
    ASSERT_GE(Shipped.TorqueCurve.size(), 2u);
    const int Gear = 3;
    const double G = Shipped.GearRatios[Gear];
    auto Curve = [&](double W) { // linear between the points, flat outside them
        const auto& C = Shipped.TorqueCurve;
        if (W <= C.front().SpeedRadS)
            return C.front().TorqueNm;
        for (size_t I = 1; I < C.size(); ++I)
            if (W <= C[I].SpeedRadS)
                return C[I - 1].TorqueNm + (C[I].TorqueNm - C[I - 1].TorqueNm) * (W - C[I - 1].SpeedRadS) /
                                               (C[I].SpeedRadS - C[I - 1].SpeedRadS);
        return C.back().TorqueNm;
    };
    auto Run = [&](double EngineSpeed, double Throttle) {
        std::array<FPreparedWheel, WheelCount> W{};
        std::array<FWheelState, WheelCount> S{};
        for (int I = 0; I < WheelCount; ++I)
        {
            W[I].RadiusM = 0.9;
            W[I].InertiaKgM2 = 1e9;
            S[I].SpeedRadS = EngineSpeed / G;
        }
        FDriveControls Controls;
        Controls.Throttle = Throttle;
        Controls.Gear = Gear;
        FDrivelineState D;
        D.EngineSpeedRadS = EngineSpeed;
        D.bClutchLocked = true;
        SolveDriveline(Shipped, Controls, W, S, D, 0.01);
        EXPECT_TRUE(D.bClutchLocked) << EngineSpeed;
        return D.AxleTorqueNm;
    };
    const double Eta = Shipped.Efficiency, Rated = Shipped.RatedSpeedRadS, High = Shipped.HighIdleSpeedRadS;
    // Full load, between two curve points (the point speeds are not hit): eta G T(w).
    for (double W : {0.75 * Rated, 0.9 * Rated})
        EXPECT_NEAR(Run(W, 1.0), Eta * G * Curve(W), 1e-4 * Eta * G * Curve(W)) << W;
    // Half way through the droop band at full throttle: half the curve.
    const double Mid = 0.5 * (Rated + High);
    EXPECT_NEAR(Run(Mid, 1.0), 0.5 * Eta * G * Curve(Mid), 1e-3 * Eta * G * Curve(Mid));
    // Half throttle: the set speed is idle + 0.5 (high idle - idle); a quarter of the band below it, a quarter of the
    // curve.
    const double Set = Shipped.IdleSpeedRadS + 0.5 * (High - Shipped.IdleSpeedRadS);
    const double Quarter = Set - 0.25 * (High - Rated);
    EXPECT_NEAR(Run(Quarter, 0.5), 0.25 * Eta * G * Curve(Quarter), 1e-3 * Eta * G * Curve(Quarter));
}

// Issue 25: the front drive's lead (this project's design, FDrivelineParameters::FrontDriveLead): engaged, the front
// carrier turns with w_f r_f = (1 + lead) w_r r_r; the Maxxum's 540/65R28 and 650/65R38 (0.7066 and 0.9051 m, spec
// "Tyre Keys") with the shipped lead 0.02, wheels off the ground started without the lead, neutral: after the step
// the front tread runs 2 % ahead of the rear. Disengaged, a free front wheel keeps its speed.
TEST(Driveline, EngagedFrontDriveRunsItsLeadAheadOfTheRear)
{
    FDrivelineParameters P = Acres::Tests::ShippedTractor().Vehicle.Driveline;
    ASSERT_DOUBLE_EQ(P.FrontDriveLead, 0.02);
    auto Run = [&](bool bEngaged) {
        P.bFrontDriveEngaged = bEngaged;
        std::array<FPreparedWheel, WheelCount> W{};
        std::array<FWheelState, WheelCount> S{};
        for (int I = 0; I < WheelCount; ++I)
        {
            W[I].RadiusM = IsFrontWheel(I) ? 0.7066 : 0.9051;
            W[I].InertiaKgM2 = 100.0;
            S[I].SpeedRadS = 10.0 * 0.9051 / W[I].RadiusM; // the same tread speed, 9.051 m/s
        }
        FDriveControls Controls; // neutral, no throttle, no brake
        FDrivelineState D;
        SolveDriveline(P, Controls, W, S, D, 0.01);
        return S;
    };
    const std::array<FWheelState, WheelCount> On = Run(true);
    EXPECT_NEAR(On[FL].SpeedRadS * 0.7066, 1.02 * On[RL].SpeedRadS * 0.9051, 1e-9);
    EXPECT_NEAR(On[FR].SpeedRadS * 0.7066, 1.02 * On[RR].SpeedRadS * 0.9051, 1e-9);
    const std::array<FWheelState, WheelCount> Off = Run(false);
    EXPECT_NEAR(Off[FL].SpeedRadS * 0.7066, 9.051, 1e-9);
    EXPECT_NEAR(Off[RL].SpeedRadS * 0.9051, 9.051, 1e-9);
}
