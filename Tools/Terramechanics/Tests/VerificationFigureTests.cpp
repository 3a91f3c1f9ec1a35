// Issue 17: the figures of the spec's "Verification" that the earlier tests missed or checked with a bound the spec's
// own figure would fail. For each: the inputs within the spec's words that reproduce the figure to its printed digits
// (tolerance by the printed digits), or a KnownDifference test with the spec's figure, the model's figure and the
// reason, and the scan that shows that no such inputs exist (Docs/TestStand.md, "The Verification figures").
// The full scans are the DISABLED_ tests of the suite VerificationScan; they print their tables:
//   physics_tests --gtest_also_run_disabled_tests --gtest_filter='VerificationScan.*'
#include "AcresConfig.h"
#include "AcresSurfaceMap.h"
#include "AcresVehicleStep.h"
#include "TestSupport.h"
#include "VehicleBench.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <vector>

using namespace Acres;
using namespace Acres::Bench;

namespace
{
const FVehicleConfig& Maxxum()
{
    static const FVehicleConfig C = [] {
        const FConfigResult R = LoadVehicleConfig(Tests::RepoPath("Content/Simulation/tractor.json"));
        EXPECT_TRUE(R.Config) << R.ErrorText();
        return R.Config.value_or(DefaultMaxxumConfig());
    }();
    return C;
}

const FSoilClass& Class(const char* Id) { return *FindSoilClass(Id); }

FTyreParams RearAt(double InflationKpa)
{
    FTyreParams T = Maxxum().Vehicle.Rear.Tyre;
    T.InflationPa = InflationKpa * 1e3;
    return T;
}

// ---- Inflation --------------------------------------------------------------------------------------------------
struct FInflationPair
{
    double Low = 0, High = 0; ///< [cm] sinkage at 60 and 160 kPa
};
FInflationPair InflationSinkageCm(const FSoilState& S, double LoadN)
{
    return {TyreOnSoil(S, RearAt(60.0), LoadN).SinkageM * 100.0, TyreOnSoil(S, RearAt(160.0), LoadN).SinkageM * 100.0};
}
// The distance of a pair from the spec's 2.8 / 5.7 cm.
double InflationError(const FInflationPair& P) { return std::max(std::abs(P.Low - 2.8), std::abs(P.High - 5.7)); }

// The best state of every class over the whole domain (densities 0.7 rho_l .. rho_m in 10 kg/m^3, S_e 0.01 .. 1 in
// 0.01) at one load: the smallest distance from the spec's pair.
struct FBestState
{
    const FSoilClass* Class = nullptr;
    double DensityKgM3 = 0, Se = 0, Error = INFINITY;
    FInflationPair Pair;
};
std::vector<FBestState> InflationScan(double LoadN)
{
    std::vector<FBestState> Out;
    for (const FSoilClass& C : SoilLibrary())
    {
        FBestState B;
        B.Class = &C;
        for (double Rho = 0.7 * C.LooseDensityKgM3; Rho <= C.MaxDensityKgM3 + 1e-9; Rho += 10.0)
            for (int K = 1; K <= 100; ++K)
            {
                const double Se = 0.01 * K;
                const FInflationPair P = InflationSinkageCm(SoilStateAt(C, ThetaAtSaturation(C, Se, Rho), Rho), LoadN);
                if (InflationError(P) < B.Error)
                    B.DensityKgM3 = Rho, B.Se = Se, B.Error = InflationError(P), B.Pair = P;
            }
        Out.push_back(B);
    }
    return Out;
}

// ---- Sod ----------------------------------------------------------------------------------------------------------
struct FSodTriple
{
    double Field = 0, Lane = 0, Verge = 0; ///< [cm] sinkage without slip
};
// Field soil at the firm density (template dry_soil, t_c = 0); lane and verge with the traffic compaction and the root
// cohesion of the templates sod_lane and sod (spec, "Surface under a Wheel").
FSodTriple SodSinkageCm(const FSoilClass& C, double Theta, const FTyreParams& Tyre, double LoadN)
{
    auto Z = [&](const FSurfaceTemplate* T) {
        const double Rho = T ? UndisturbedDensityKgM3(C, false, T->TrafficCompaction, 0.0) : C.FirmDensityKgM3;
        return TyreOnSoil(SoilStateAt(C, Theta, Rho, 0.0, T ? T->RootCohesionPa : 0.0), Tyre, LoadN).SinkageNoSlipM * 100.0;
    };
    return {Z(nullptr), Z(Maxxum().FindSurface("sod_lane")), Z(Maxxum().FindSurface("sod"))};
}
double SodError(const FSodTriple& S)
{
    return std::max({std::abs(S.Field - 1.8), std::abs(S.Lane - 1.0), std::abs(S.Verge - 1.2)});
}

// ---- Drawbar ------------------------------------------------------------------------------------------------------
const std::vector<double> SpecSlips = {0.05, 0.10, 0.15, 0.20, 0.25, 0.30};
double MaxDistance(const std::vector<FDrawbarPoint>& Points)
{
    double D = 0.0;
    for (const FDrawbarPoint& P : Points)
        D = std::max(D, P.Distance);
    return D;
}
FSoilCondition At(const char* ClassId, double Se, double DensityKgM3)
{
    FSoilCondition S = *NamedCondition(Class(ClassId), "firm");
    S.Name = "scan";
    S.DensityKgM3 = DensityKgM3;
    S.Theta = ThetaAtSaturation(Class(ClassId), Se, DensityKgM3);
    return S;
}

// ---- The open question: the slip of one tyre against Brixius -------------------------------------------------------
template <typename TF>
double SlipFor(const TF& F, double Target)
{
    double Lo = 0.0, Hi = 0.9;
    if (F(Hi) < Target)
        return NAN;
    for (int I = 0; I < 60; ++I)
    {
        const double Mid = 0.5 * (Lo + Hi);
        (F(Mid) < Target ? Lo : Hi) = Mid;
    }
    return 0.5 * (Lo + Hi);
}
// Steady state of one rear tyre at 80 kPa: the model's slip for a net traction ratio (F_s - R - T_h / r) / N, the
// slip sinkage at that slip, and Brixius's slip for the same ratio at the same cone index (as the calibration study).
double ModelOverBrixiusSlip(const FSoilState& S, double LoadN, double NetTraction)
{
    const FTyreParams& T = Maxxum().Vehicle.Rear.Tyre;
    const double Model = SlipFor(
        [&](double Sl) {
            const FTyreContact C = TyreOnSoil(S, T, LoadN, Sl, 0.0, 0.35);
            return (JanosiForce(C.ShearCapacityN, Sl, C.ContactLengthM, C.ShearModulusM) - C.ResistanceN() -
                    RollingResistanceTorqueNm(TyreDeflection(T, LoadN).RollingCoefficient, LoadN, T.RadiusM) / T.RadiusM) /
                   LoadN;
        },
        NetTraction);
    const double Brixius =
        SlipFor([&](double Sl) { return BrixiusTraction(S.ConeIndexPa, T, LoadN, Sl).NetTractionRatio; }, NetTraction);
    return Model / Brixius;
}
FSoilState F21FieldCapacity()
{
    const FSoilClass& C = Class("silt_loam");
    return SoilStateAt(C, FieldCapacityTheta(C), C.FirmDensityKgM3);
}
} // namespace

// ==== Inflation: 60 kPa 2.8 cm, 160 kPa 5.7 cm =====================================================================

TEST(Inflation, SpecFiguresOnWetLooseClayAtTheDynamicRearLoad)
{
    // The spec names neither the soil nor the load. At 160 kPa (p_g = 180 kPa) the tyre is rigid and z_0 grows with
    // the load; at 60 kPa it is flexible and z = (p_g / k)^(1/n) does not depend on it. At the static rear load
    // (17.12 kN) no state of any class gives both figures (KnownDifferenceInflation). At about 20 kN, the dynamic rear
    // load of the drawbar test (clarifications, "Moisture"), wet clay on the loose side of its range does: clay at
    // 1.07 Mg/m^3 and S_e 0.92 gives 2.77 cm (flexible) and 5.71 cm (rigid).
    const FSoilClass& C = Class("clay");
    const FSoilState S = SoilStateAt(C, ThetaAtSaturation(C, 0.92, 1070.0), 1070.0);
    const FTyreContact Low = TyreOnSoil(S, RearAt(60.0), 20000.0), High = TyreOnSoil(S, RearAt(160.0), 20000.0);
    EXPECT_EQ(Low.Mode, ETyreMode::Flexible);
    EXPECT_EQ(High.Mode, ETyreMode::Rigid);
    EXPECT_NEAR(Low.SinkageM * 100.0, 2.8, 0.05);
    EXPECT_NEAR(High.SinkageM * 100.0, 5.7, 0.05);
}

TEST(KnownDifferenceInflation, NoSoilGivesBothFiguresAtTheStaticRearLoadNorAtTwentyThreeKilonewtonsOnTheStand)
{
    // Spec: 2.8 cm at 60 kPa and 5.7 cm at 160 kPa. Model at the rear tyre's static load of 17.12 kN: for every state
    // whose sinkage at 60 kPa is 2.8 cm, the sinkage at 160 kPa is 4.7 to 4.9 cm (the ratio z_0 / z_flexible is set by
    // the tyre and the load far more than by the soil). The scan over every class, density and S_e finds no state
    // within the printed digits of both. The project's earlier soil (tilled loam, S_e 0.5) gives 2.76 / 4.68 cm there,
    // and 5.70 cm only at 23.1 kN, which is not a rear tyre load the Maxxum reaches on the stand: at 30 % slip, its
    // largest pull, the rear tyre carries below 20.5 kN.
    double Best = INFINITY;
    for (const FBestState& B : InflationScan(17120.0))
        Best = std::min(Best, B.Error);
    EXPECT_GT(Best, 0.05); // no state within the printed digits at 17.12 kN
    const FSoilClass& Loam = Class("loam");
    const FSoilState Tilled = SoilStateAt(Loam, ThetaAtSaturation(Loam, 0.5, Loam.LooseDensityKgM3), Loam.LooseDensityKgM3);
    const FInflationPair AtStatic = InflationSinkageCm(Tilled, 17120.0), At23 = InflationSinkageCm(Tilled, 23100.0);
    EXPECT_NEAR(AtStatic.Low, 2.76, 0.005);   // regression golden
    EXPECT_NEAR(AtStatic.High, 4.68, 0.005);  // regression golden: the spec's 5.7 is not reproduced at 17.12 kN
    EXPECT_NEAR(At23.High, 5.705, 0.0005);    // regression golden: 5.7 needs 23.1 kN
    const FDrawbarPoint P = RunSetSlip(Maxxum(), At("loam", 0.5, Loam.LooseDensityKgM3), 0.30, FBenchOptions{});
    EXPECT_LT(0.5 * P.RearLoadN, 20500.0);
}

TEST(VerificationScan, DISABLED_InflationOverEveryClassDensityAndSaturation)
{
    for (const double Load : {17120.0, 20000.0})
    {
        std::printf("Inflation: the state of each class nearest to 2.8 / 5.7 cm, rear tyre at %.2f kN\n", Load / 1e3);
        std::printf("%-16s %9s %5s %8s %8s %7s\n", "class", "rho Mg/m3", "S_e", "60 kPa", "160 kPa", "error");
        for (const FBestState& B : InflationScan(Load))
            std::printf("%-16s %9.2f %5.2f %8.2f %8.2f %7.3f\n", B.Class->Id, B.DensityKgM3 / 1e3, B.Se, B.Pair.Low,
                        B.Pair.High, B.Error);
    }
}

// ==== Sod: field soil 1.8, grass lane 1.0, grass verge 1.2 cm ======================================================

TEST(Sod, SpecFiguresOnWetSiltLoamUnderASixtyKilopascalTyre)
{
    // The spec gives neither the soil nor the tyre. Field soil has the firm density; the lane and the verge have the
    // traffic compaction and the root cohesion of sod_lane (0.6, 3 kPa) and sod (0.2, 6 kPa). In the flexible mode
    // the sinkage (p_g / k)^(1/n) depends on the soil and the ground pressure only, so the three ratios fix the soil
    // state and the inflation the level. Silt loam (the class of F21) at theta 0.397 (S_e 0.91, a wet field) under a
    // tyre at 60 kPa (the inflation test's low pressure) gives 1.81 / 1.00 / 1.18 cm, on the rear tyre at its static
    // load and at 20 kN and on the front tyre alike. At the shipped 80 kPa no state of any class gives all three
    // (VerificationScan.DISABLED_SodOverEveryClassAndWaterContent).
    const FSoilClass& C = Class("silt_loam");
    for (const auto& [Tyre, Load] : {std::pair{RearAt(60.0), 17120.0}, std::pair{RearAt(60.0), 20000.0},
                                     std::pair{Maxxum().Vehicle.Front.Tyre, Maxxum().Vehicle.StaticWheelLoadN(true)}})
    {
        FTyreParams T = Tyre;
        T.InflationPa = 60e3;
        const FSodTriple S = SodSinkageCm(C, 0.397, T, Load);
        EXPECT_NEAR(S.Field, 1.8, 0.05) << Load;
        EXPECT_NEAR(S.Lane, 1.0, 0.05) << Load;
        EXPECT_NEAR(S.Verge, 1.2, 0.05) << Load;
        EXPECT_EQ(TyreOnSoil(SoilStateAt(C, 0.397, C.FirmDensityKgM3), T, Load).Mode, ETyreMode::Flexible);
    }
    EXPECT_NEAR(SoilStateAt(C, 0.397, C.FirmDensityKgM3).EffectiveSaturation, 0.909, 0.0005); // regression golden
}

TEST(VerificationScan, DISABLED_SodOverEveryClassAndWaterContent)
{
    std::printf("Sod: the water content of each class nearest to 1.8 / 1.0 / 1.2 cm (rear tyre, 17.12 kN)\n");
    std::printf("%-16s %4s %6s %6s %6s %6s %6s\n", "class", "kPa", "theta", "field", "lane", "verge", "error");
    for (const double Kpa : {60.0, 80.0, 120.0, 160.0})
        for (const FSoilClass& C : SoilLibrary())
        {
            double BestTheta = 0, BestError = INFINITY;
            FSodTriple Best;
            for (double Theta = C.ThetaResidual + 0.002; Theta < C.ThetaSaturated; Theta += 0.001)
            {
                const FSodTriple S = SodSinkageCm(C, Theta, RearAt(Kpa), 17120.0);
                if (SodError(S) < BestError)
                    BestError = SodError(S), BestTheta = Theta, Best = S;
            }
            std::printf("%-16s %4.0f %6.3f %6.2f %6.2f %6.2f %6.3f\n", C.Id, Kpa, BestTheta, Best.Field, Best.Lane,
                        Best.Verge, BestError);
        }
}

// ==== Drawbar against Brixius: tilled loam 0.034, wet silty clay loam 0.002 ========================================

TEST(KnownDifferenceDrawbar, WetSiltyClayLoamComesWithinSixTenThousandthsOfTheSpecsDistanceButNotToIt)
{
    // Spec: the maximum distance to Brixius (5 to 30 % slip) on wet silty clay loam is 0.002 (printed to one digit:
    // 0.0015 .. 0.0025). The coarse scan (VerificationScan.DISABLED_WetSiltyClayLoam, 1.225 .. 1.425 Mg/m^3 by 25,
    // S_e 0.82 .. 0.98 by 0.02) and the fine scans around its best cell (DISABLED_WetSiltyClayLoamFine, down to
    // 1 kg/m^3 and 0.001 of S_e) find the nearest state at 1.325 Mg/m^3 and S_e 0.880 (theta 0.38908, CI 0.43 MPa):
    // 0.0026, the 0.30 slip point the farthest; the neighbours of that state are farther (0.00265 .. 0.0028), so
    // no finer state reaches 0.0025. `terramechanics drawbar --class silty_clay_loam --density 1.325 --theta
    // 0.38908` prints it. The model's curve has another shape than Brixius's on a wet plastic soil (it pulls more at
    // low slip and less at high slip), which no single state removes. The project's test soil (the class's reference
    // state, 1.40 Mg/m^3, S_e 0.85) gives 0.028. The radial-ply form of the Brixius equations is not tried: the spec
    // and its clarifications fix the bias-ply equations, and this project has no source for the radial constants.
    const FSoilClass& C = Class("silty_clay_loam");
    const double Reference = MaxDistance(DrawbarSweep(Maxxum(), At("silty_clay_loam", C.ReferenceSaturation,
                                                                   C.ReferenceDensityKgM3), SpecSlips, FBenchOptions{}));
    const double Nearest = MaxDistance(DrawbarSweep(Maxxum(), At("silty_clay_loam", 0.88, 1325.0), SpecSlips, FBenchOptions{}));
    EXPECT_NEAR(Reference, 0.028, 0.0005);  // regression golden of the project's test soil
    EXPECT_NEAR(Nearest, 0.0026, 0.00005);  // regression golden of the nearest state of the scans
    EXPECT_GT(Nearest, 0.002 + 0.0005);     // the spec's figure is not reached at its printed digit
    for (const auto& [Se, Rho] : std::vector<std::pair<double, double>>{{0.879, 1325.0}, {0.881, 1325.0},
                                                                        {0.880, 1324.0}, {0.880, 1326.0}})
        EXPECT_GT(MaxDistance(DrawbarSweep(Maxxum(), At("silty_clay_loam", Se, Rho), SpecSlips, FBenchOptions{})),
                  Nearest) << Se << " " << Rho; // a minimum of the scan
}

TEST(VerificationScan, DISABLED_WetSiltyClayLoam)
{
    const FSoilClass& C = Class("silty_clay_loam");
    const FVehicleParameters& V = Maxxum().Vehicle;
    std::printf("Wet silty clay loam: maximum distance to Brixius, 5 to 30 %% slip, by the cone index Brixius sees\n");
    std::printf("%9s %5s %9s %10s %10s %10s\n", "rho Mg/m3", "S_e", "CI MPa", "state CI", "drained CI", "CI_ref");
    for (double Rho = 1225.0; Rho <= 1425.0 + 1e-9; Rho += 25.0)
        for (double Se = 0.82; Se <= 0.98 + 1e-9; Se += 0.02)
        {
            const FSoilCondition S = At("silty_clay_loam", Se, Rho);
            const FSoilState U = S.Undisturbed();
            const double Drained = std::clamp(AyersPerumpralConeIndexPa(C, U.DensityKgM3, U.GravimetricWater), 20e3, 6e6);
            double D[3] = {0, 0, 0};
            for (const FDrawbarPoint& Q : DrawbarSweep(Maxxum(), S, SpecSlips, FBenchOptions{}))
            {
                int K = 0;
                for (const double Ci : {U.ConeIndexPa, Drained, C.ConeIndexPa})
                {
                    const double Nf = BrixiusTraction(Ci, V.Front.Tyre, 0.5 * Q.FrontLoadN, Q.FrontSlip).NetTractionRatio;
                    const double Nr = BrixiusTraction(Ci, V.Rear.Tyre, 0.5 * Q.RearLoadN, Q.Slip).NetTractionRatio;
                    D[K] = std::max(D[K], std::abs(Q.NetTractionRatio - (Nf * Q.FrontLoadN + Nr * Q.RearLoadN) / V.WeightN()));
                    ++K;
                }
            }
            std::printf("%9.3f %5.2f %9.3f %10.4f %10.4f %10.4f\n", Rho / 1e3, Se, U.ConeIndexPa / 1e6, D[0], D[1], D[2]);
            std::fflush(stdout);
        }
}

TEST(VerificationScan, DISABLED_WetSiltyClayLoamFine)
{
    // The fine scans around the coarse scan's best cell (Docs/TestStand.md): 1.300 .. 1.350 Mg/m^3 by 5 kg/m^3 and
    // S_e 0.86 .. 0.90 by 0.005; then 1.315 .. 1.340 by 1 kg/m^3 and S_e 0.870 .. 0.890 by 0.001.
    std::printf("Wet silty clay loam, fine: maximum distance to Brixius, 5 to 30 %% slip (the state's cone index)\n");
    std::printf("%9s %6s %9s %8s %9s\n", "rho Mg/m3", "S_e", "theta", "CI MPa", "distance");
    auto Row = [](double Rho, double Se) {
        const FSoilCondition S = At("silty_clay_loam", Se, Rho);
        std::printf("%9.3f %6.3f %9.5f %8.3f %9.5f\n", Rho / 1e3, Se, S.Theta, S.Undisturbed().ConeIndexPa / 1e6,
                    MaxDistance(DrawbarSweep(Maxxum(), S, SpecSlips, FBenchOptions{})));
        std::fflush(stdout);
    };
    for (int R = 0; R <= 10; ++R)
        for (int K = 0; K <= 8; ++K)
            Row(1300.0 + 5.0 * R, 0.86 + 0.005 * K);
    for (int R = 0; R <= 25; ++R)
        for (int K = 0; K <= 20; ++K)
            Row(1315.0 + R, 0.870 + 0.001 * K);
}

TEST(VerificationScan, DISABLED_HalfTheBrixiusSlipPerSoil)
{
    // Model slip over Brixius slip, one rear tyre at 80 kPa, at 32 and 35 kN and net traction 0.25 and 0.35: F21 at
    // field capacity and every class in its firm condition (rho_f, S_e 0.6).
    std::printf("%-16s %8s %8s %8s %8s\n", "soil", "32/0.25", "32/0.35", "35/0.25", "35/0.35");
    auto Row = [](const char* Name, const FSoilState& S) {
        std::printf("%-16s %8.3f %8.3f %8.3f %8.3f\n", Name, ModelOverBrixiusSlip(S, 32000.0, 0.25),
                    ModelOverBrixiusSlip(S, 32000.0, 0.35), ModelOverBrixiusSlip(S, 35000.0, 0.25),
                    ModelOverBrixiusSlip(S, 35000.0, 0.35));
    };
    Row("F21 fc", F21FieldCapacity());
    for (const FSoilClass& C : SoilLibrary())
        Row(C.Id, NamedCondition(C, "firm")->Undisturbed());
}

TEST(VerificationScan, DISABLED_TilledLoamWaterContent)
{
    std::printf("Tilled loam (1.25 Mg/m^3): maximum distance to Brixius by S_e\n%5s %8s %9s\n", "S_e", "CI MPa", "distance");
    const FSoilClass& L = Class("loam");
    for (int K = 60; K <= 90; ++K)
    {
        const FSoilCondition S = At("loam", 0.01 * K, L.LooseDensityKgM3);
        std::printf("%5.2f %8.3f %9.4f\n", 0.01 * K, S.Undisturbed().ConeIndexPa / 1e6,
                    MaxDistance(DrawbarSweep(Maxxum(), S, SpecSlips, FBenchOptions{})));
        std::fflush(stdout);
    }
}

// ==== The open question: about half the Brixius slip at rear tyre loads of 32 to 35 kN =============================

TEST(KnownDifferenceBrixiusSlip, HalfTheSlipNeedsAboutFiftyFiveKilonewtonsPerTyre)
{
    // Spec ("Note" of Verification): the model gives approximately half the slip of Brixius at rear tyre loads of
    // 32 kN to 35 kN. One rear tyre at 80 kPa, steady state, net traction 0.25 and 0.35, on F21 at field capacity
    // (the calibration study's soil):
    //   - read as tyre loads (32 to 35 kN per tyre, static, as a ballasted tractor would carry them): 0.64 to 0.71;
    //   - read as rear axle loads (16 to 17.5 kN per tyre, the Maxxum's static 34.2 kN axle): 1.0 to 1.06;
    //   - under pull the Maxxum's rear tyre stays below 20.5 kN (KnownDifferenceInflation), where the two agree.
    // About half (0.45 to 0.55) needs 45 to 60 kN per tyre. On firm loam the ratios are within 0.035 of these; it is
    // so on F21, loam, silt loam and the coarser loams only: on firm sand and firm silty clay loam the model does give
    // about half at 32 to 35 kN, on firm clay less (AboutHalfTheSlipHoldsOnFirmSandAndSiltyClayLoamOnly). The
    // model's slip falls with the load (its contact grows, l_f = N / (b p_g)), Brixius's hardly does (B_n stays
    // high); which one is right needs field data, as the spec says.
    const FSoilState S = F21FieldCapacity();
    for (const double Target : {0.25, 0.35})
    {
        for (const double Load : {32000.0, 35000.0})
        {
            const double R = ModelOverBrixiusSlip(S, Load, Target);
            EXPECT_GT(R, 0.6) << Load << " " << Target;   // not "about half"
            EXPECT_LT(R, 0.75) << Load << " " << Target;
        }
        for (const double Load : {16000.0, 17500.0})
        {
            const double R = ModelOverBrixiusSlip(S, Load, Target);
            EXPECT_GT(R, 0.95) << Load << " " << Target;
            EXPECT_LT(R, 1.15) << Load << " " << Target;
        }
        const double Half = ModelOverBrixiusSlip(S, 55000.0, Target);
        EXPECT_NEAR(Half, 0.5, 0.05) << Target;
    }
    // Regression goldens of the calibration study's table (Calibration/Tractor/soil_weather_results.md).
    EXPECT_NEAR(ModelOverBrixiusSlip(S, 32000.0, 0.25), 0.709, 0.0005);
    EXPECT_NEAR(ModelOverBrixiusSlip(S, 35000.0, 0.35), 0.637, 0.0005);
}


TEST(KnownDifferenceBrixiusSlip, AboutHalfTheSlipHoldsOnFirmSandAndSiltyClayLoamOnly)
{
    // The spec's note (about half the Brixius slip at rear tyre loads of 32 to 35 kN), per soil: one rear tyre at
    // 80 kPa, 32 and 35 kN, net traction 0.25 and 0.35, each class in its firm condition (rho_f, S_e 0.6) and F21 at
    // field capacity (VerificationScan.DISABLED_HalfTheBrixiusSlipPerSoil prints the table). "About half" is every
    // ratio within 0.45 .. 0.55: firm sand (0.458 .. 0.531) and firm silty clay loam (0.488 .. 0.550). Firm clay is
    // below it (0.400 .. 0.455); loamy sand (0.547 .. 0.618), F21 (0.637 .. 0.709), silt loam, loam and sandy loam
    // (up to 0.855) above. The ranges are regression goldens of the scan; the verdict per soil is the claim.
    struct FSoilCase
    {
        const char* Name;
        FSoilState State;
        double Min, Max; ///< [-] model slip / Brixius slip over the four points
        bool bAboutHalf;
    };
    auto Firm = [](const char* Id) { return NamedCondition(Class(Id), "firm")->Undisturbed(); };
    const std::vector<FSoilCase> Cases = {
        {"F21 field capacity", F21FieldCapacity(), 0.637, 0.709, false},
        {"sand", Firm("sand"), 0.458, 0.531, true},
        {"loamy_sand", Firm("loamy_sand"), 0.547, 0.618, false},
        {"sandy_loam", Firm("sandy_loam"), 0.785, 0.855, false},
        {"loam", Firm("loam"), 0.668, 0.733, false},
        {"silt_loam", Firm("silt_loam"), 0.642, 0.709, false},
        {"silty_clay_loam", Firm("silty_clay_loam"), 0.488, 0.550, true},
        {"clay", Firm("clay"), 0.400, 0.455, false},
    };
    for (const FSoilCase& K : Cases)
    {
        double Lo = INFINITY, Hi = -INFINITY;
        for (const double Load : {32000.0, 35000.0})
            for (const double Target : {0.25, 0.35})
            {
                const double R = ModelOverBrixiusSlip(K.State, Load, Target);
                Lo = std::min(Lo, R), Hi = std::max(Hi, R);
            }
        EXPECT_NEAR(Lo, K.Min, 0.0005) << K.Name;
        EXPECT_NEAR(Hi, K.Max, 0.0005) << K.Name;
        EXPECT_EQ(Lo >= 0.45 && Hi <= 0.55 + 0.0005, K.bAboutHalf) << K.Name << ": " << Lo << " .. " << Hi;
    }
}

// ==== Step size with the driveline ==================================================================================

TEST(StepSize, SetPullWithTheDrivelineSameSteadyStateAt60And120And240Hz)
{
    // Spec: steps of 1/60, 1/120 and 1/240 s give the same steady state. In the set-pull mode the driveline solve
    // runs (engine, gear, implicit wheel speeds): at 0.3 of the weight on firm loam in gear 3 the speed agrees within
    // 0.002 m/s, the slips within 0.0005, the axle loads within 0.2 % and the rear sinkage within 0.01 mm.
    const FSoilCondition S = *NamedCondition(Class("loam"), "firm");
    const double Pull = 0.3 * Maxxum().Vehicle.WeightN();
    FSetPullResult R[3];
    const double Steps[3] = {1.0 / 60.0, 1.0 / 120.0, 1.0 / 240.0};
    for (int I = 0; I < 3; ++I)
    {
        FBenchOptions O;
        O.DtS = Steps[I];
        R[I] = RunSetPull(Maxxum(), S, Pull, 3, O);
        ASSERT_TRUE(R[I].bSteady) << Steps[I];
    }
    for (int I : {0, 2})
    {
        EXPECT_NEAR(R[I].SpeedMS, R[1].SpeedMS, 0.002) << Steps[I];
        EXPECT_NEAR(R[I].RearSlip, R[1].RearSlip, 0.0005) << Steps[I];
        EXPECT_NEAR(R[I].FrontSlip, R[1].FrontSlip, 0.0005) << Steps[I];
        EXPECT_NEAR(R[I].RearLoadN, R[1].RearLoadN, 0.002 * R[1].RearLoadN) << Steps[I];
        EXPECT_NEAR(R[I].FrontLoadN, R[1].FrontLoadN, 0.002 * R[1].FrontLoadN) << Steps[I];
        EXPECT_NEAR(R[I].RearSinkageM, R[1].RearSinkageM, 1e-5) << Steps[I];
        EXPECT_NEAR(R[I].EngineSpeedRadS, R[1].EngineSpeedRadS, 0.001 * R[1].EngineSpeedRadS) << Steps[I];
    }
    EXPECT_GT(R[1].RearSlip, 0.03); // a pull that the tyres feel
}

// ==== Tractive efficiency: the peak is 0.78 at a pull of 0.40 of the weight ========================================

TEST(KnownDifferenceTractiveEfficiency, PeakIsTheSpecsButAtAPullOfFortyTwoHundredths)
{
    // Spec: the peak is 0.78 on firm loam at a pull of 0.40 of the weight. Model: the peak is 0.778 (0.78 to the
    // printed digits) at a pull of 0.418 (0.42): the curve is flat at its top (within 0.001 of the peak from a pull of
    // 0.38 to 0.45), and its vertex lies at 8.6 % slip. With the rut map on (the rears in the front ruts) the peak is
    // 0.813 at 0.42; at 0.40 the model's efficiency is 0.7778, 0.0004 below its peak. No input that the spec names
    // (firm loam, the drawbar test) moves the vertex to 0.40.
    std::vector<double> Slips;
    for (int I = 0; I <= 16; ++I)
        Slips.push_back(0.05 + 0.005 * I);
    const auto P = DrawbarSweep(Maxxum(), *NamedCondition(Class("loam"), "firm"), Slips, FBenchOptions{});
    size_t Best = 1;
    for (size_t I = 1; I + 1 < P.size(); ++I)
        if (P[I].TractiveEfficiency > P[Best].TractiveEfficiency)
            Best = I;
    ASSERT_GT(Best, 0u);
    ASSERT_LT(Best + 1, P.size());
    // The vertex of the parabola through the best point and its neighbours.
    const double X0 = P[Best - 1].NetTractionRatio, X1 = P[Best].NetTractionRatio, X2 = P[Best + 1].NetTractionRatio;
    const double Y0 = P[Best - 1].TractiveEfficiency, Y1 = P[Best].TractiveEfficiency, Y2 = P[Best + 1].TractiveEfficiency;
    const double D = (X0 - X1) * (X0 - X2) * (X1 - X2);
    const double A = (X2 * (Y1 - Y0) + X1 * (Y0 - Y2) + X0 * (Y2 - Y1)) / D;
    const double B = (X2 * X2 * (Y0 - Y1) + X1 * X1 * (Y2 - Y0) + X0 * X0 * (Y1 - Y2)) / D;
    const double PeakPull = -B / (2.0 * A);
    EXPECT_NEAR(P[Best].TractiveEfficiency, 0.78, 0.005); // the spec's peak, to its printed digits
    EXPECT_NEAR(PeakPull, 0.418, 0.005);                  // regression golden: the model's pull at the peak
    EXPECT_GT(std::abs(PeakPull - 0.40), 0.005);          // the spec's 0.40 is not reproduced
}
