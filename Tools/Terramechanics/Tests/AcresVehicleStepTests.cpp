// Tests of AcresVehicleStep: the reference step and the fast step give the same bits, and the fast step's shortcuts
// are the laws they stand for.
#include "AcresVehicleStep.h"
#include "DriveHost.h"
#include "TestSupport.h"
#include "VehicleBench.h"
#include "AcresVehicleStepFast.h" // the fast kernels, checked against the laws

#include <cstring>
#include <gtest/gtest.h>
#include <memory>
#include <random>

using namespace Acres;

namespace
{
const FVehicleConfig& Maxxum() { return Acres::Tests::ShippedTractor(); }

const FVehicleConfig& Polaris()
{
    static const FVehicleConfig C =
        *LoadVehicleConfig(Tests::RepoPath("Content/Simulation/polaris.json"), &Maxxum()).Config;
    return C;
}

const FMapFiles& Acre()
{
    static const FMapFiles M = [] {
        FMapFiles Map;
        std::vector<std::string> Errors;
        LoadMapFiles(Tests::RepoPath("Content/Simulation/ACRE"), Map, Errors);
        return Map;
    }();
    return M;
}

// The farm of the F21 scenario: ACRE's farm with the tutorial's water content on F21.
void MakeF21Farm(const FVehicleConfig& Config, FAcresFarmRuntime& Farm)
{
    FSoilSelectionContext Soil;
    Soil.Soil = &Config.Soil;
    Soil.Map = &Acre().Polygons;
    Soil.Units = &Acre().SoilUnits;
    std::string Error;
    ASSERT_TRUE(Host::MakeFarm(Config, Acre(), Soil, Farm, Error)) << Error;
    const Host::FScenario S = *Host::FindScenario("f21");
    Farm.SetTheta(S.FieldMinX, S.FieldMinY, S.FieldMaxX, S.FieldMaxY, S.Theta);
}

// Drives the F21 route with the fast and the reference step side by side (each on its own farm) for Passes passes
// from the start (the later passes run in the ruts of the earlier), and compares the whole state after every step:
// the vehicle, the driveline, the ruts, and the farm's whole state once a second (its water changes only when it
// advances, once a second; its ruts are in the per-step hash). Returns the steps compared.
int CompareOnF21(const FVehicleConfig& Config, double RainMmH, int Passes, double SecondsPerPass)
{
    FAcresFarmRuntime FarmFast, FarmReference;
    MakeF21Farm(Config, FarmFast);
    MakeF21Farm(Config, FarmReference);
    const Host::FScenario S = *Host::FindScenario("f21");
    Host::FHostOptions Fast, Reference;
    Fast.Weather.RainMmH = Reference.Weather.RainMmH = RainMmH;
    Reference.Step = EStepPath::Reference;
    int Compared = 0;
    for (int Pass = 0; Pass < Passes; ++Pass)
    {
        auto A = std::make_unique<Host::FDriveHost>(Config, Acre(), &FarmFast, Fast, S.StartX, S.StartY, 0.0);
        auto B = std::make_unique<Host::FDriveHost>(Config, Acre(), &FarmReference, Reference, S.StartX, S.StartY, 0.0);
        const Host::FDriveSetup Driver = Host::MakeDriveSetup(Config, S.Route);
        FRouteFollowerState FollowA, FollowB;
        const int Steps = static_cast<int>(SecondsPerPass * 120.0);
        for (int K = 0; K < Steps; ++K)
        {
            const FRouteFollowerOutput Da = Host::UpdateDriver(Driver, *A, FollowA);
            const FRouteFollowerOutput Db = Host::UpdateDriver(Driver, *B, FollowB);
            A->Step(Da.Controls, Da.SteerRad);
            B->Step(Db.Controls, Db.SteerRad);
            const bool bFarm = K % 120 == 119 || K + 1 == Steps;
            const uint64_t Ha = A->WholeStateHash(bFarm), Hb = B->WholeStateHash(bFarm);
            if (Ha != Hb)
            {
                ADD_FAILURE() << "pass " << Pass << ", step " << K << ": fast 0x" << std::hex << Ha << ", reference 0x"
                              << Hb;
                return Compared;
            }
            ++Compared;
        }
    }
    return Compared;
}
} // namespace

TEST(VehicleStep, ReferenceAndFastStepsAgreeOnF21)
{
    // The Maxxum across F21 in the tutorial's state (the golden F21 scenario): 20 s, every step.
    EXPECT_EQ(CompareOnF21(Maxxum(), 0.0, 1, 20.0), 2400);
}

TEST(VehicleStep, ReferenceAndFastStepsAgreeWithThePolaris)
{
    // The Polaris (CVT driveline, PrepareUtvWheel, its own tyres and sinkage limit) on the same route.
    EXPECT_EQ(CompareOnF21(Polaris(), 0.0, 1, 12.0), 1440);
}

TEST(VehicleStep, ReferenceAndFastStepsAgreeInRain)
{
    // Rain of 30 mm/h during the drive: the water content, the rain film and the soil states change every second.
    EXPECT_EQ(CompareOnF21(Maxxum(), 30.0, 1, 12.0), 1440);
}

TEST(VehicleStep, ReferenceAndFastStepsAgreeOnASecondPassInTheRuts)
{
    // Two passes from the start: the second reads and deepens the ruts of the first (compacted density, rut depth,
    // the press memo's skips).
    EXPECT_EQ(CompareOnF21(Maxxum(), 0.0, 2, 10.0), 2400);
}

TEST(VehicleStep, ReferenceAndFastStepsAgreeOnTheDrawbarSweep)
{
    // The test stand's set-slip runs of the drawbar sweep (firm loam, the golden drawbar hash's soil), with the rears
    // in the front ruts, every step: the stand's state hash and every wheel state, as integers.
    const Bench::FSoilCondition Soil = *Bench::NamedCondition(*FindSoilClass("loam"), "firm");
    for (double SetSlip : {0.05, 0.15, 0.30})
        for (bool bRuts : {false, true})
        {
            Bench::FBenchOptions Fast, Reference;
            Fast.bRuts = Reference.bRuts = bRuts;
            Reference.Step = EStepPath::Reference;
            Bench::FVehicleBench A(Maxxum(), Soil, Fast), B(Maxxum(), Soil, Reference);
            A.U = B.U = Fast.SpeedMS;
            for (int K = 0; K < 480; ++K)
            {
                A.Step(FDriveControls{}, 0.0, SetSlip);
                B.Step(FDriveControls{}, 0.0, SetSlip);
                ASSERT_EQ(A.StateHash(), B.StateHash()) << SetSlip << " " << bRuts << " step " << K;
                const auto& Sa = A.Runtime().Wheels().States;
                ASSERT_EQ(std::memcmp(Sa.data(), B.Runtime().Wheels().States.data(), sizeof Sa), 0) << K;
                ASSERT_EQ(A.Runtime().OwnRuts().Hash(), B.Runtime().OwnRuts().Hash()) << K;
            }
        }
}

TEST(VehicleStep, StepPathsGiveTheSameBitsOnRandomVehicles)
{
    // StepWheels (fresh caches) and StepWheelsReference on one step of random vehicles on random soils, every output
    // the same bits.
    std::mt19937_64 Rng(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int I = 0; I < 200; ++I)
    {
        FVehicleWheels A = MakeVehicleWheels(Maxxum().Vehicle);
        std::array<FGroundSample, WheelCount> Grounds;
        FWheelStepInput In;
        for (int W = 0; W < WheelCount; ++W)
        {
            const FSoilClass& C = SoilClassAt(static_cast<int>(U(Rng) * 7));
            Grounds[W].Model = EGroundModel::SoilLibrary;
            Grounds[W].Soil = SoilStateAt(C, C.ThetaResidual + U(Rng) * 0.3, C.FirmDensityKgM3);
            Grounds[W].RutDepthM = U(Rng) < 0.5 ? 0.0 : 0.04 * U(Rng);
            In.Ground[W] = &Grounds[W];
            In.Motion[W].CompressionM = StaticCompressionM(A.Params[W]) * (0.5 + U(Rng));
            In.Motion[W].VxMS = 2.0 * U(Rng);
            A.States[W].SpeedRadS = In.Motion[W].VxMS / A.Params[W].Tyre.RadiusM * (0.9 + 0.3 * U(Rng));
        }
        In.Controls.Gear = 3;
        In.Controls.Throttle = U(Rng);
        FVehicleWheels B = A;
        FWheelStepOutput Oa, Ob;
        StepWheels(Maxxum().Vehicle, A, In, Oa);
        StepWheelsReference(Maxxum().Vehicle, B, In, Ob);
        ASSERT_EQ(std::memcmp(A.States.data(), B.States.data(), sizeof A.States), 0) << I;
        ASSERT_EQ(std::memcmp(&A.Driveline.EngineSpeedRadS, &B.Driveline.EngineSpeedRadS, sizeof(double)), 0) << I;
        ASSERT_EQ(std::memcmp(&A.Driveline.AxleTorqueNm, &B.Driveline.AxleTorqueNm, sizeof(double)), 0) << I;
        ASSERT_EQ(A.Driveline.bClutchLocked, B.Driveline.bClutchLocked) << I;
        ASSERT_EQ(std::memcmp(Oa.Forces.data(), Ob.Forces.data(), sizeof Oa.Forces), 0) << I;
    }
}

TEST(VehicleStep, KnownFlexibleModeIsTyreSinkage)
{
    // The fast step's sinkage above the cached N* (FlexibleTyreSinkage) against TyreSinkage: the flexible mode, and
    // every output the same bits but z_0 and p_gcr (left 0); the contact built on either the same in every field
    // but those two. Random soils, both Maxxum tyres, loads from 0.5 N* to 2 N*, at N* and the next double above.
    std::mt19937_64 Rng(31);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const FVehicleWheels Wheels = MakeVehicleWheels(Maxxum().Vehicle);
    const double FTyreContact::*Fields[] = {
        &FTyreContact::LoadN, &FTyreContact::BekkerKPaM, &FTyreContact::SinkageM, &FTyreContact::SinkageNoSlipM,
        &FTyreContact::SlipSinkageM, &FTyreContact::WheelDepthM, &FTyreContact::RutDepthM, &FTyreContact::FlatLengthM,
        &FTyreContact::DeflectionM, &FTyreContact::ContactLengthM, &FTyreContact::ContactAreaM2,
        &FTyreContact::PressurePa, &FTyreContact::CompactionResistanceN, &FTyreContact::BulldozingResistanceN,
        &FTyreContact::LugEmbedding, &FTyreContact::LugRatio, &FTyreContact::SoilCapacityN,
        &FTyreContact::InterfaceCapacityN, &FTyreContact::InterfaceShare, &FTyreContact::ShearCapacityN,
        &FTyreContact::GripRatio, &FTyreContact::ShearModulusM, &FTyreContact::RelaxationLengthM};
    int Skipped = 0, Computed = 0; // of the random loads
    for (int I = 0; I < 3000; ++I)
    {
        const FWheelParams& W = Wheels.Params[I % 2 ? RL : FL];
        const FSoilClass& C = SoilClassAt(static_cast<int>(U(Rng) * 7));
        FGroundSample G;
        G.Model = EGroundModel::SoilLibrary;
        G.Soil = SoilStateAt(C, C.ThetaResidual + U(Rng) * 0.4, C.LooseDensityKgM3 + U(Rng) * 500.0);
        G.RutDepthM = I % 3 == 0 ? 0.02 * U(Rng) : 0.0;
        G.MaxSinkageM = I % 5 == 0 ? 0.02 : 0.35;
        FSinkageCache Cache;
        Cache.Fill(G.Soil, W.Tyre);
        const double Star = Cache.ThresholdN, Lag = 0.9 * U(Rng);
        const double Random = Star * (0.5 + 1.5 * U(Rng));
        for (double N : {Random, Star, std::nextafter(Star, INFINITY)})
        {
            const FTyreSinkage Plain = TyreSinkage(G.Soil, W.Tyre, N, Lag, G.MaxSinkageM);
            const FTyreSinkage Known = FastTyreSinkage(G, W.Tyre, N, Lag, Cache);
            FTyreContact A, B;
            TyreContactAtSinkage(G.Soil, W.Tyre, N, G.RutDepthM, Plain, A);
            TyreContactAtSinkage(G.Soil, W.Tyre, N, G.RutDepthM, Known, B);
            ASSERT_EQ(A.Mode, B.Mode) << I;
            for (const auto Field : Fields)
                ASSERT_EQ(std::memcmp(&(A.*Field), &(B.*Field), sizeof(double)), 0) << I << " " << N;
            const bool bSkipped = N > Star;
            ASSERT_EQ(B.RigidSinkageM, bSkipped ? 0.0 : A.RigidSinkageM) << I;
            ASSERT_EQ(B.RigidPressurePa, bSkipped ? 0.0 : A.RigidPressurePa) << I;
            ASSERT_GT(A.RigidPressurePa, bSkipped ? W.Tyre.GroundPressurePa() : 0.0) << I; // flexible there, indeed
            Skipped += N == Random && bSkipped;
            Computed += N == Random && !bSkipped;
        }
    }
    // Both sides of N* were drawn (the random loads lie above it with odds 2 in 3).
    EXPECT_GT(Skipped, 1500);
    EXPECT_GT(Computed, 500);
}

TEST(VehicleStep, ThresholdLoadIsWhereTheRigidPressureReachesTheGroundPressure)
{
    // N* = FlexibleThresholdLoadN(z_f) is the inverse of BekkerRigidSinkageM at z_f (spec, "Pressure and Sinkage"):
    // z_0(N*) = z_f and p_gcr(N*) = p_g, to the rounding of two pow (1e-12 relative), for every class and both tyres.
    for (const FSoilClass& C : SoilLibrary())
        for (const FTyreParams& T : {FTyreParams::MaxxumFront(), FTyreParams::MaxxumRear()})
        {
            const FSoilState S = SoilStateAt(C, FieldCapacityTheta(C), C.FirmDensityKgM3);
            const double K = BekkerModulusPaM(S.BekkerKc, S.BekkerKphi, T.WidthM);
            const double Zf = FlexibleSinkageM(T.GroundPressurePa(), K, S.BekkerN);
            const double Star = FlexibleThresholdLoadN(Zf, S.BekkerKc, S.BekkerKphi, S.BekkerN, T.WidthM, T.RadiusM);
            const double Z0 = BekkerRigidSinkageM(Star, S.BekkerKc, S.BekkerKphi, S.BekkerN, T.WidthM, T.RadiusM);
            EXPECT_NEAR(Z0 / Zf, 1.0, 1e-12) << C.Id;
            EXPECT_NEAR(BekkerPressurePa(K, S.BekkerN, Z0) / T.GroundPressurePa(), 1.0, 1e-12) << C.Id;
            // Just below N* the tyre is rigid, just above it flexible.
            EXPECT_EQ(TyreSinkage(S, T, 0.999 * Star, 0.0, 0.35).Mode, ETyreMode::Rigid) << C.Id;
            EXPECT_EQ(TyreSinkage(S, T, 1.001 * Star, 0.0, 0.35).Mode, ETyreMode::Flexible) << C.Id;
        }
}
