// Tests of AcresWheelLoad: the load and sinkage solved together (WheelDepthAtLoad, WheelLoadBisection) and
// PrepareWheel at the bisected load.
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"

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
