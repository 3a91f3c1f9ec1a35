// Tests of AcresWheelLoad: the load and sinkage solved together (WheelDepthAtLoad, WheelLoadBisection) and
// PrepareWheel at the bisected load.
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace Acres;

TEST(WheelLoad, BisectionFindsTheLoadTheSpringCarriesOverTheSinkage)
{
    FWheelParams W;
    W.Tyre = FTyreParams::MaxxumRear();
    FWheelKinematics K;
    K.CompressionM = 0.05;
    // The bisection's resolution: 6 N_0 / 2^18 = 0.39 N.
    const double Step = PrepareLoadRange * W.StaticLoadN / static_cast<double>(1 << PrepareBisectionSteps);
    // Hard ground: no sinkage, N = k c = 300 kN/m x 0.05 m = 15 kN; off the ground, none.
    const FGroundSample Hard;
    EXPECT_EQ(WheelDepthAtLoad(Hard, W.Tyre, 15000.0, 0.0), 0.0);
    EXPECT_NEAR(WheelLoadBisection(W, Hard, K, 0.0), 15000.0, Step);
    K.CompressionM = -0.01;
    EXPECT_EQ(WheelLoadBisection(W, Hard, K, 0.0), 0.0);
    // F21 soil: the wheel sinks, and the load is where the spring, compressed by c - z_w(N), carries N.
    FGroundSample Soil;
    Soil.Model = EGroundModel::SoilLibrary;
    const FSoilClass& C = *FindSoilClass("silt_loam");
    Soil.Soil = SoilStateAt(C, 0.2242, C.FirmDensityKgM3);
    K.CompressionM = 0.08;
    const double N = WheelLoadBisection(W, Soil, K, 0.0);
    auto Residual = [&](double X) {
        return SuspensionLoad(W.Suspension, K.CompressionM - WheelDepthAtLoad(Soil, W.Tyre, X, 0.0), 0.0) - X;
    };
    EXPECT_GT(Residual(N - Step), 0.0);
    EXPECT_LT(Residual(N + Step), 0.0);
    EXPECT_GT(WheelDepthAtLoad(Soil, W.Tyre, N, 0.0), 0.0);
    EXPECT_LT(N, W.Suspension.RateNM * K.CompressionM);
    // PrepareWheel is PrepareWheelWithLoad at the bisected load.
    FWheelState S1, S2;
    const FPreparedWheel A = PrepareWheel(W, Soil, K, S1, DefaultStepS);
    const FPreparedWheel B = PrepareWheelWithLoad(W, Soil, K, S2, DefaultStepS, N);
    EXPECT_TRUE(A.bContact);
    EXPECT_EQ(A.LoadN, N);
    EXPECT_EQ(A.WheelDepthM, B.WheelDepthM);
    EXPECT_EQ(A.LimitN, B.LimitN);
    // A rut deeper than the sinkage: the wheel bottom is the rut's.
    Soil.RutDepthM = 0.3;
    EXPECT_EQ(WheelDepthAtLoad(Soil, W.Tyre, N, 0.0), 0.3);
}

// Issue 25: the suspension law and PrepareWheel's own laws at hand values, and the Polaris's PrepareUtvWheel.
TEST(WheelLoad, SuspensionLoadAndPrepareWheelsLateralForceAtHandValues)
{
    // N = max(0, k c + d c' + k_b max(0, c - c_b)) for c > 0 (spec, "Load and sinkage together"): k 300 kN/m,
    // d 5 kN s/m, bump stop at 0.2 m with 3 MN/m: c 0.25 m, c' 0.1 m/s: 75000 + 500 + 150000 = 225500 N.
    const FSuspensionParams Spring;
    EXPECT_NEAR(SuspensionLoad(Spring, 0.25, 0.1), 225500.0, 1e-9);
    EXPECT_NEAR(SuspensionLoad(Spring, 0.05, 0.0), 15000.0, 1e-9); // below the bump stop: k c
    EXPECT_EQ(SuspensionLoad(Spring, -0.01, 0.0), 0.0);            // off the ground
    EXPECT_EQ(SuspensionLoad(Spring, 0.01, -1.0), 0.0);            // the floor acting: 3000 - 5000 < 0
    // PrepareWheel on asphalt (mu 0.9, rolling 0.015) at c 0.05 m: N 15 kN (within the bisection's 0.39 N).
    // alpha = atan2(0.1, 2); F_y* = -C_alpha N alpha = -5 x 15 kN x alpha (below mu N = 13.5 kN);
    // F_y = F_y* (1 - exp(-dt 2 / 0.6)) from F_y = 0; F_lim = sqrt((mu N)^2 - F_y^2) (spec, "Lateral Force").
    FWheelParams W;
    W.Tyre = FTyreParams::MaxxumRear();
    FGroundSample Hard;
    Hard.Friction = 0.9, Hard.Rolling = 0.015;
    FWheelKinematics K;
    K.CompressionM = 0.05, K.VxMS = 2.0, K.VyMS = 0.1;
    FWheelState S;
    const FPreparedWheel P = PrepareWheel(W, Hard, K, S, DefaultStepS);
    const double Step = PrepareLoadRange * W.StaticLoadN / static_cast<double>(1 << PrepareBisectionSteps);
    ASSERT_NEAR(P.LoadN, 15000.0, Step);
    EXPECT_DOUBLE_EQ(P.GripForceN, 0.9 * P.LoadN);
    EXPECT_DOUBLE_EQ(P.RollingCoefficient, 0.015);
    const double Target = -5.0 * P.LoadN * std::atan2(0.1, 2.0);
    const double Fy = Target * (1.0 - std::exp(-DefaultStepS * 2.0 / 0.6));
    EXPECT_NEAR(P.LateralForceN, Fy, 1e-9);
    EXPECT_NEAR(S.LateralForceN, Fy, 1e-9);
    EXPECT_NEAR(P.LimitN, std::sqrt(0.9 * P.LoadN * 0.9 * P.LoadN - Fy * Fy), 1e-6);
    // The Polaris (spec, "Shared Use by the Polaris"): PrepareUtvWheel is PrepareWheel with its own parameters, here
    // a smaller wheel on F21 soil with a 0.2 m sinkage limit: the same load, contact and forces, and the same state.
    FWheelParams U;
    U.Tyre.RadiusM = 0.33, U.Tyre.WidthM = 0.25, U.StaticLoadN = 3500.0;
    U.Suspension.RateNM = 60e3;
    FGroundSample Soil;
    Soil.Model = EGroundModel::SoilLibrary;
    const FSoilClass& C = *FindSoilClass("silt_loam");
    Soil.Soil = SoilStateAt(C, 0.2242, C.FirmDensityKgM3);
    Soil.MaxSinkageM = 0.2;
    FWheelKinematics KU;
    KU.CompressionM = 0.06, KU.VxMS = 5.0, KU.VyMS = -0.3;
    FWheelState SA, SB;
    SA.SlipLag = SB.SlipLag = 0.1;
    SA.LateralForceN = SB.LateralForceN = 200.0;
    const FPreparedWheel A = PrepareUtvWheel(U, Soil, KU, SA, DefaultStepS);
    const FPreparedWheel B = PrepareWheel(U, Soil, KU, SB, DefaultStepS);
    ASSERT_TRUE(A.bContact);
    EXPECT_EQ(A.LoadN, B.LoadN);
    EXPECT_EQ(A.WheelDepthM, B.WheelDepthM);
    EXPECT_EQ(A.GripForceN, B.GripForceN);
    EXPECT_EQ(A.ResistanceN, B.ResistanceN);
    EXPECT_EQ(A.LateralForceN, B.LateralForceN);
    EXPECT_EQ(A.LimitN, B.LimitN);
    EXPECT_EQ(SA.LateralForceN, SB.LateralForceN);
    EXPECT_LE(A.WheelDepthM, 0.2);
}
