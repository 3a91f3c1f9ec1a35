// The converged settling of the drawbar stand (issue 16, point 4): a point stops settling when its pull and front
// slip have converged, instead of after a fixed 8 s. The figures the project ships must not move.
#include "AcresConfig.h"
#include "TestSupport.h"
#include "VehicleBench.h"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

using namespace Acres;
using namespace Acres::Bench;

namespace
{
const FVehicleConfig& Maxxum() { return Acres::Tests::ShippedTractor(); }

const FVehicleConfig& Polaris()
{
    static const FVehicleConfig C =
        *LoadVehicleConfig(Tests::RepoPath("Content/Simulation/polaris.json"), &Maxxum()).Config;
    return C;
}

FSoilCondition Condition(const char* ClassId, const char* Name)
{
    return *NamedCondition(*FindSoilClass(ClassId), Name);
}

FBenchOptions Fixed()
{
    FBenchOptions O;
    O.bConverge = false;
    return O;
}

struct FCase
{
    const FVehicleConfig* Config;
    const char* ClassId;
    const char* Name;
    std::vector<double> Slips;
};
} // namespace

// Steps per point of the test below, for the known difference after it.
static double KnownDifferenceSteps = 0.0;

TEST(DrawbarSettling, EveryShippedFigureMovesLessThanATenthOfAPercentOfTheWeight)
{
    // The shipped figures: the spec's four soils (README, Docs/TestStand.md), the tractive-efficiency grid on firm
    // loam, the Polaris on its five soils. Converged against the old fixed 8 s run: |dNTR| < 1e-3, and the run
    // takes at least 4 times fewer steps (960 -> <= 240 at 120 Hz).
    const std::vector<double> Spec = {0.05, 0.10, 0.15, 0.20, 0.25, 0.30};
    std::vector<double> Fine;
    for (int I = 0; I <= 16; ++I)
        Fine.push_back(0.05 + 0.005 * I);
    const std::vector<FCase> Cases = {
        {&Maxxum(), "loam", "firm", Fine},
        {&Maxxum(), "loam", "tilled", Spec},
        {&Maxxum(), "silty_clay_loam", "reference", Spec},
        {&Maxxum(), "sand", "reference", Spec},
        {&Maxxum(), "silt_loam", "firm", {0.15}},
        {&Maxxum(), "clay", "wet", Spec},
        {&Polaris(), "loam", "firm", {0.1, 0.2, 0.3}},
        {&Polaris(), "loam", "tilled", {0.1, 0.2, 0.3}},
        {&Polaris(), "silty_clay_loam", "reference", {0.1, 0.2, 0.3}},
        {&Polaris(), "sand", "reference", {0.1, 0.2, 0.3}},
        {&Polaris(), "silt_loam", "saturated", {0.1, 0.2, 0.3}},
    };
    int Points = 0, Steps = 0;
    double Worst = 0.0;
    for (const FCase& C : Cases)
        for (double S : C.Slips)
        {
            const FDrawbarPoint New = RunSetSlip(*C.Config, Condition(C.ClassId, C.Name), S, FBenchOptions{});
            const FDrawbarPoint Old = RunSetSlip(*C.Config, Condition(C.ClassId, C.Name), S, Fixed());
            EXPECT_TRUE(New.bConverged) << C.ClassId << " " << C.Name << " " << S;
            EXPECT_LT(std::abs(New.NetTractionRatio - Old.NetTractionRatio), 1e-3) << C.ClassId << " " << C.Name << " " << S;
            EXPECT_LT(std::abs(New.TractiveEfficiency - Old.TractiveEfficiency), 1e-3) << C.ClassId << " " << C.Name << " " << S;
            EXPECT_LT(std::abs(New.Distance - Old.Distance), 1e-3) << C.ClassId << " " << C.Name << " " << S;
            EXPECT_EQ(Old.Steps, 960);
            Worst = std::max(Worst, std::abs(New.NetTractionRatio - Old.NetTractionRatio));
            ++Points;
            Steps += New.Steps;
        }
    std::printf("converged settling: %d points, %.1f steps per point (fixed: 960), largest |dNTR| %.2e\n", Points,
                double(Steps) / Points, Worst);
    // Issue 16's target is 4 times fewer steps (240 per point); see KnownDifferenceSettling below.
    EXPECT_LT(Steps, 960 * Points / 2);
    KnownDifferenceSteps = double(Steps) / Points;
}

TEST(KnownDifferenceSettling, StepsPerPointAreNotYetAQuarterOfTheFixedRun)
{
    // Target (issue 16): at least 4 times fewer steps than the fixed 960, i.e. at most 240 per point. Measured over
    // the 57 shipped points above: 348.8 (2.75 times fewer). The settling runs until the pull and the front slip
    // stay within 1e-4 over 0.5 s, then averages 0.25 s; a looser test (3e-4 over 0.25 s: 265.9 steps, 1e-3: 265.3)
    // does not reach 240 either, because the soft grounds (tilled loam, wet clay, saturated silt loam) sink for
    // 2 to 3 s before the pull is steady. Reaching the target needs a better start (the static sinkage and the
    // wheel speed of the set slip from the first step), not a looser test. Regression golden: 348.8.
    if (KnownDifferenceSteps == 0.0)
        GTEST_SKIP() << "needs DrawbarSettling.EveryShippedFigureMovesLessThanATenthOfAPercentOfTheWeight first";
    EXPECT_NEAR(KnownDifferenceSteps, 348.8, 0.1);
    EXPECT_GT(KnownDifferenceSteps, 240.0); // fails when the target is met: then turn this into the target's test
}

TEST(DrawbarSettling, ConvergedPointIsTheSameAtEveryStep)
{
    // Step-size independence holds for the converged run too (the bounds of StepSize.SameSteadyStateAt60And120And240Hz).
    FDrawbarPoint P[3];
    const double Steps[3] = {1.0 / 60.0, 1.0 / 120.0, 1.0 / 240.0};
    for (int I = 0; I < 3; ++I)
    {
        FBenchOptions O;
        O.DtS = Steps[I];
        P[I] = RunSetSlip(Maxxum(), Condition("loam", "firm"), 0.15, O);
        EXPECT_TRUE(P[I].bConverged) << Steps[I];
    }
    for (int I : {0, 2})
    {
        EXPECT_NEAR(P[I].NetTractionRatio, P[1].NetTractionRatio, 0.002) << Steps[I];
        EXPECT_NEAR(P[I].RearSinkageM, P[1].RearSinkageM, 1e-5) << Steps[I];
    }
}

TEST(DrawbarSettling, AnUnconvergedRunFallsBackToTheFixedAverage)
{
    // A tolerance no run meets: the point runs its whole DurationS and averages the last second, as before.
    FBenchOptions O;
    O.ConvergeTolerance = 0.0;
    const FDrawbarPoint P = RunSetSlip(Maxxum(), Condition("loam", "firm"), 0.15, O, 3.0);
    const FDrawbarPoint Q = RunSetSlip(Maxxum(), Condition("loam", "firm"), 0.15, [] {
        FBenchOptions F;
        F.bConverge = false;
        return F;
    }(), 3.0);
    EXPECT_FALSE(P.bConverged);
    EXPECT_EQ(P.Steps, 360);
    EXPECT_EQ(P.NetTractionRatio, Q.NetTractionRatio);
}
