// The converged settling of the drawbar stand (issue 16, point 4): a point stops settling when its pull and front
// slip have converged, instead of after a fixed 8 s. The figures the project ships must not move.
#include "AcresConfig.h"
#include "DrawbarRun.h"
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
    // Issue 16's target: at least 4 times fewer steps than the fixed 960, at most 240 per point. With the static
    // start (the chassis at its static sinkage, held at the balance of its forces for 0.5 s) the 57 points take
    // 168.6 on average (regression golden, 5.7 times fewer); before it, 348.8.
    EXPECT_LE(double(Steps) / Points, 240.0);
    EXPECT_NEAR(double(Steps) / Points, 168.6, 0.1);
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
    O.StaticStartS = 0.0; // the fixed run's start: the chassis drops from the surface
    const FDrawbarPoint P = RunSetSlip(Maxxum(), Condition("loam", "firm"), 0.15, O, 3.0);
    const FDrawbarPoint Q = RunSetSlip(Maxxum(), Condition("loam", "firm"), 0.15, [] {
        FBenchOptions F;
        F.bConverge = false;
        return F;
    }(), 3.0);
    EXPECT_FALSE(P.bConverged);
    EXPECT_EQ(P.Steps, 360);
    EXPECT_EQ(P.NetTractionRatio, Q.NetTractionRatio);
    // The row says so: steady 0, held 0, not_held "not steady" (the table marks it NO), loads_sum_to_weight -1
    // (the stand alone does not judge the loads; the drawbar run, RunDrawbarPoint, does).
    EXPECT_FALSE(P.bHeld);
    EXPECT_EQ(P.NotHeld, "not steady");
    const std::string Row = Acres::Tools::DrawbarPointRow(P);
    const std::string Tail = ",0,0,360,not steady,-1";
    EXPECT_EQ(Row.substr(Row.size() - Tail.size()), Tail) << Row;
    const FDrawbarPoint Converged = RunSetSlip(Maxxum(), Condition("loam", "firm"), 0.15, FBenchOptions{});
    EXPECT_TRUE(Converged.bConverged && Converged.bHeld);
    EXPECT_EQ(Converged.NotHeld, "");
}
