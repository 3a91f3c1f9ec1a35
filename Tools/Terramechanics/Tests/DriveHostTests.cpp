// Tests of the headless game host (DriveHost.h) on the ACRE map: the F21 scenario's figures, the multipass effect,
// the vehicle's own ruts without a farm, the limitation of keys 1 to 6, the batch and the fleet, and each cache and
// shortcut of the step against the straightforward computation.
#include "AcreMap.h"
#include "DriveHost.h"
#include "VehicleBench.h"
#include "TestSupport.h"
#include "AcresRutMapFast.h"     // the rut hints and memos, checked against the plain map
#include "AcresWheelGroundFast.h" // the ground update with its scratch, checked against GroundUnderWheel
#include "AcresVehicleStepFast.h" // the fast kernels, checked against the laws

#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <numeric>
#include <random>
#include <utility>

using namespace Acres;
using namespace Acres::Host;

namespace
{
const FVehicleConfig& Tractor() { return Acres::Tests::ShippedTractor(); }

const FMapFiles& Acre() { return Acres::Tests::ShippedAcre(); }

FSoilSelectionContext SoilContext()
{
    FSoilSelectionContext S;
    S.Soil = &Tractor().Soil;
    S.Map = &Acre().Polygons;
    S.Units = &Acre().SoilUnits;
    return S;
}

struct FRunResult
{
    double FrontSinkage = 0, RearSinkage = 0, FrontCi = 0, RearCi = 0, RearRut = 0, FrontRut = 0, RearDensity = 0;
    std::string Class;
    uint64_t Hash = 0;
};

// Drives the f21 route (or a part of it) and averages the steady part.
FRunResult Drive(FAcresFarmRuntime* Farm, const FHostOptions& O, double Seconds = 40.0, FDriveHost** Keep = nullptr)
{
    const FScenario S = *FindScenario("f21");
    static std::unique_ptr<FDriveHost> Kept;
    auto H = std::make_unique<FDriveHost>(Tractor(), Acre(), Farm, O, S.StartX, S.StartY, 0.0);
    FRunResult R;
    const FDriveSetup Driver = MakeDriveSetup(Tractor(), S.Route);
    FRouteFollowerState Follow;
    int N = 0;
    while (H->TimeS < Seconds)
    {
        const FRouteFollowerOutput D = UpdateDriver(Driver, *H, Follow);
        H->Step(D.Controls, D.SteerRad);
        if (H->TimeS < 15.0)
            continue;
        ++N;
        R.FrontSinkage += H->Runtime().StepOutput().Prepared[FL].WheelDepthM;
        R.RearSinkage += H->Runtime().StepOutput().Prepared[RL].WheelDepthM;
        R.FrontCi += H->Runtime().Ground(FL).Sample.Soil.ConeIndexPa;
        R.RearCi += H->Runtime().Ground(RL).Sample.Soil.ConeIndexPa;
        R.FrontRut += H->Runtime().Ground(FL).Sample.RutDepthM;
        R.RearRut += H->Runtime().Ground(RL).Sample.RutDepthM;
        R.RearDensity += H->Runtime().Ground(RL).Sample.Soil.DensityKgM3;
    }
    for (double* V : {&R.FrontSinkage, &R.RearSinkage, &R.FrontCi, &R.RearCi, &R.FrontRut, &R.RearRut, &R.RearDensity})
        *V /= N;
    R.Class = H->Runtime().Ground(RL).Class ? H->Runtime().Ground(RL).Class->Id : "";
    R.Hash = H->StateHash();
    if (Keep)
    {
        Kept = std::move(H);
        *Keep = Kept.get();
    }
    return R;
}

// A random ground for the solver tests: one of the seven classes at a random water content and density, on soil
// or (one in five) on a hard surface.
FGroundSample RandomGround(std::mt19937_64& Rng)
{
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const FSoilClass& C = SoilClassAt(static_cast<int>(U(Rng) * 7));
    FGroundSample G;
    G.Model = U(Rng) < 0.2 ? EGroundModel::Hard : EGroundModel::SoilLibrary;
    G.Soil = SoilStateAt(C, C.ThetaResidual + U(Rng) * 0.4, C.LooseDensityKgM3 + U(Rng) * 500.0);
    G.MaxSinkageM = 0.35;
    return G;
}

FAcresFarmRuntime F21Farm()
{
    FAcresFarmRuntime Farm;
    std::string Error;
    EXPECT_TRUE(MakeFarm(Tractor(), Acre(), SoilContext(), Farm, Error)) << Error;
    const FScenario S = *FindScenario("f21");
    Farm.SetTheta(S.FieldMinX, S.FieldMinY, S.FieldMaxX, S.FieldMaxY, S.Theta);
    return Farm;
}
} // namespace

TEST(DriveF21, GameValuesOfTheWorkedExampleField)
{
    // Spec: in the game the rear tyre showed a sinkage of 1.1 cm and a cone index of 2.42 MPa on F21; the
    // clarifications: one earlier pass in the same track gives 1.467 Mg/m^3, 2.42 MPa and 1.05 cm.
    FAcresFarmRuntime Farm = F21Farm();
    const FRunResult R = Drive(&Farm, FHostOptions{});
    EXPECT_EQ(R.Class, "silt_loam");
    EXPECT_NEAR(R.RearSinkage * 100.0, 1.1, 0.05);
    EXPECT_NEAR(R.RearCi / 1e6, 2.42, 0.005);
    EXPECT_NEAR(R.RearDensity / 1000.0, 1.467, 0.0015);
    EXPECT_NEAR(R.FrontCi / 1e6, 2.26, 0.005);      // the fronts run on undisturbed soil
    EXPECT_DOUBLE_EQ(R.FrontRut, 0.0);
    // Multipass: the rears run in the ruts of the fronts, 0.65 of the front wheel depth.
    EXPECT_NEAR(R.RearRut, 0.65 * R.FrontSinkage, 2e-5);
}

TEST(DriveF21, WithoutAFarmTheVehicleKeepsItsOwnRutsAndAResetClearsThem)
{
    FDriveHost* H = nullptr;
    const FRunResult R = Drive(nullptr, FHostOptions{}, 30.0, &H);
    EXPECT_NEAR(R.RearRut, 0.65 * R.FrontSinkage, 2e-5);
    EXPECT_GT(H->Runtime().OwnRuts().ChunkCount(), 0u);
    H->Runtime().ResetOwnRuts();
    EXPECT_EQ(H->Runtime().OwnRuts().ChunkCount(), 0u);
}

TEST(DriveF21, KeysOneToSixDoNotReadTheRuts)
{
    // The spec's limitation: with a soil surface selected by keys 1 to 6 the wheels do not read the ruts.
    FAcresFarmRuntime Farm = F21Farm();
    Farm.Wheel(120.0, 610.915, 0.0, 100.0, 100.0, 2.0, 0.05); // an old rut in both tracks
    Farm.Wheel(120.0, 609.085, 0.0, 100.0, 100.0, 2.0, 0.05);
    FHostOptions Mapped;
    EXPECT_GT(Drive(&Farm, Mapped, 25.0).FrontRut, 0.03);
    FHostOptions Key4;
    Key4.Choice = *SurfaceChoiceForKey(4); // dry_soil
    const FRunResult R = Drive(&Farm, Key4, 25.0);
    EXPECT_DOUBLE_EQ(R.FrontRut, 0.0);
    EXPECT_DOUBLE_EQ(R.RearRut, 0.0);
}

TEST(DriveF21, SameDriveTwiceIsBitIdentical)
{
    FAcresFarmRuntime A = F21Farm(), B = F21Farm();
    EXPECT_EQ(Drive(&A, FHostOptions{}, 20.0).Hash, Drive(&B, FHostOptions{}, 20.0).Hash);
    EXPECT_EQ(A.Hash(), B.Hash());
}

TEST(DriveF21, TillageLoosensTheTrack)
{
    // Tilled cells: the loose density of the class, no root cohesion, no traffic compaction, no ruts.
    FAcresFarmRuntime Farm = F21Farm();
    Farm.Till(120.0, 610.0, 0.0, 6.0, 200.0);
    FDriveHost* H = nullptr;
    Drive(&Farm, FHostOptions{}, 20.0, &H);
    EXPECT_TRUE(H->Runtime().Ground(FL).bTilled);
    EXPECT_DOUBLE_EQ(H->Runtime().Ground(FL).UndisturbedDensityKgM3, FindSoilClass("silt_loam")->LooseDensityKgM3);
    EXPECT_GT(H->Runtime().StepOutput().Prepared[FL].WheelDepthM, 0.02); // loose soil sinks more than firm F21 (1.1 cm)
}

TEST(Calibration, GameAndStandRearSlipAgreeWithinPointThreePercent)
{
    // Spec, "Verification": the rear slip of the game and of the test stand agree to 0.3 percentage points. Here at
    // 12 kN on F21 at field capacity and saturated (the full study: Calibration/Tractor/soil_weather_results.md).
    const FSoilClass& Silt = *FindSoilClass("silt_loam");
    for (double Theta : {FieldCapacityTheta(Silt), ThetaAtSaturation(Silt, 1.0, Silt.FirmDensityKgM3)})
    {
        FAcresFarmRuntime Farm = F21Farm();
        const AcreMap::FBox F21 = AcreMap::FieldBox(2, 1);
        Farm.SetTheta(F21.MinX, F21.MinY, F21.MaxX, F21.MaxY, Theta);
        FRoute Route;
        Route.Points = {{F21.MinX + 20.0, 500.0}, {F21.MaxX - 20.0, 500.0}};
        Route.SpeedMS = 10.0;
        FDriveHost H(Tractor(), Acre(), &Farm, FHostOptions{}, Route.Points[0].X, 500.0, 0.0);
        const FDriveSetup Driver = MakeDriveSetup(Tractor(), Route);
        FRouteFollowerState Follow;
        double Game = 0.0;
        int N = 0;
        while (H.TimeS < 25.0)
        {
            const FRouteFollowerOutput D = UpdateDriver(Driver, H, Follow);
            H.Step(D.Controls, D.SteerRad, 12000.0 * std::min(1.0, H.TimeS / 2.0));
            if (H.TimeS >= 12.0)
            {
                const FWheelStepOutput& Out = H.Runtime().StepOutput();
                Game += 0.5 * (Out.Forces[RL].SlipValue + Out.Forces[RR].SlipValue), ++N;
            }
        }
        Game /= N;
        Bench::FBenchOptions O;
        O.bRuts = true;
        const Bench::FSetPullResult S =
            Bench::RunSetPull(Tractor(), *Bench::NamedCondition(Silt, "firm", Theta), 12000.0, 3, O, 25.0);
        EXPECT_NEAR(Game * 100.0, S.RearSlip * 100.0, 0.3) << Theta;
        EXPECT_GT(Game, 0.02);
    }
}

TEST(Batch, StepWheelsBatchIsBitIdenticalToStepWheels)
{
    // Twelve Maxxums on different fields, stepped one by one, in one batch, and as an FDriveFleet (one by one, batched,
    // and batched in blocks of 5, the next host prefetched): the same bits after 300 steps. The farm's water step belongs to its owner
    // here (stepping it inside each vehicle would order it between them).
    auto Add = [](FAcresFarmRuntime& Farm, auto&& Push) {
        FHostOptions O;
        O.bAdvanceFarm = false;
        for (int I = 0; I < 12; ++I)
        {
            const AcreMap::FBox B = AcreMap::FieldBox(1 + I % 6, 1 + I / 6);
            auto H = std::make_unique<FDriveHost>(Tractor(), Acre(), &Farm, O, B.MinX + 30.0, B.MinY + 50.0, 0.1 * I);
            H->U = 1.0 + 0.1 * I;
            Push(std::move(H));
        }
    };
    FAcresFarmRuntime FarmA = F21Farm(), FarmB = F21Farm(), FarmC = F21Farm(), FarmD = F21Farm(), FarmE = F21Farm();
    std::vector<std::unique_ptr<FDriveHost>> A, B;
    Add(FarmA, [&](std::unique_ptr<FDriveHost> H) { A.push_back(std::move(H)); });
    Add(FarmB, [&](std::unique_ptr<FDriveHost> H) { B.push_back(std::move(H)); });
    FDriveFleet C, D, E;
    Add(FarmC, [&](std::unique_ptr<FDriveHost> H) { C.Add(std::move(H)); });
    Add(FarmD, [&](std::unique_ptr<FDriveHost> H) { D.Add(std::move(H)); });
    Add(FarmE, [&](std::unique_ptr<FDriveHost> H) { E.Add(std::move(H)); });
    FDriveControls Controls;
    Controls.Gear = 3;
    Controls.Throttle = 0.8;
    std::vector<FAcresVehicleRuntime*> Batch;
    for (int Step = 0; Step < 300; ++Step)
    {
        for (auto& H : A)
            H->Step(Controls, 0.05, 3000.0);
        Batch.clear();
        for (auto& H : B)
        {
            H->BeginStep(Controls, 0.05, 3000.0);
            Batch.push_back(&H->Runtime());
        }
        FAcresVehicleRuntime::StepWheelsBatch(Batch);
        for (auto& H : B)
            H->EndStep();
        C.Step(Controls, 0.05, 3000.0);
        D.StepBatched(Controls, 0.05, 3000.0);
        E.StepBatched(Controls, 0.05, 3000.0, 5);
    }
    ASSERT_EQ(C.Size(), A.size());
    for (size_t I = 0; I < A.size(); ++I)
    {
        EXPECT_EQ(A[I]->StateHash(), B[I]->StateHash()) << I;
        EXPECT_EQ(A[I]->StateHash(), C[I].StateHash()) << I;
        EXPECT_EQ(A[I]->StateHash(), D[I].StateHash()) << I;
        EXPECT_EQ(A[I]->StateHash(), E[I].StateHash()) << I;
    }
    EXPECT_EQ(FarmA.Hash(), FarmB.Hash());
    EXPECT_EQ(FarmA.Hash(), FarmC.Hash());
    EXPECT_EQ(FarmA.Hash(), FarmD.Hash());
    EXPECT_EQ(FarmA.Hash(), FarmE.Hash());
    EXPECT_NE(A[0]->StateHash(), A[1]->StateHash()); // the vehicles differ: the comparison is not of twelve copies
}

TEST(Batch, FastBisectionIsTheReferenceBisection)
{
    // The flexible-mode shortcut of PrepareWheel's bisection against the plain bisection: the same load, bit for
    // bit, over random soils, loads, compressions, slips and ruts.
    std::mt19937_64 Rng(7);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const FWheelParams W = MakeVehicleWheels(Tractor().Vehicle).Params[RL];
    int Flexible = 0;
    for (int I = 0; I < 20000; ++I)
    {
        const FSoilClass& C = SoilClassAt(static_cast<int>(U(Rng) * 7));
        FGroundSample G;
        G.Model = EGroundModel::SoilLibrary;
        G.Soil = SoilStateAt(C, C.ThetaResidual + U(Rng) * 0.4, C.LooseDensityKgM3 + U(Rng) * 500.0);
        G.RutDepthM = U(Rng) < 0.5 ? 0.0 : 0.05 * U(Rng);
        G.MaxSinkageM = 0.35;
        FWheelKinematics K;
        K.CompressionM = U(Rng) * 0.2;
        K.CompressionRateMS = (U(Rng) - 0.5) * 0.2;
        const double Lag = U(Rng) * 0.9;
        FSinkageCache Cache;
        const double Fast = WheelLoadBisectionFast(W, G, K, Lag, Cache), Plain = WheelLoadBisection(W, G, K, Lag);
        ASSERT_EQ(Fast, Plain) << I;
        Flexible += TyreOnSoil(G.Soil, W.Tyre, Fast, Lag).Mode == ETyreMode::Flexible;
    }
    EXPECT_GT(Flexible, 1000); // the shortcut was exercised
}

TEST(Batch, BatchBisectionIsTheReferenceBisection)
{
    // WheelLoadBisectionBatch (rounds of full steps, then the steps above N* two wheels at a time) against the plain
    // bisection of each wheel: the same load, bit for bit, for batches of 1 to 200 wheels (pairs, odd counts, more
    // than one block of 64) of both tyres on random soils, ruts, compressions (off the ground too), hard and legacy
    // ground, with the sinkage caches cold and warm.
    std::mt19937_64 Rng(37);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const FVehicleWheels Params = MakeVehicleWheels(Tractor().Vehicle);
    static const FLegacySoilParams Legacy;
    int Flat = 0, Off = 0;
    for (size_t Size : {1, 2, 3, 7, 63, 64, 65, 200})
    {
        std::vector<const FWheelParams*> Wheels;
        std::vector<FGroundSample> Grounds(Size);
        std::vector<FWheelKinematics> Motions(Size);
        std::vector<FWheelState> States(Size);
        for (size_t I = 0; I < Size; ++I)
        {
            Wheels.push_back(&Params.Params[I % 2 ? RL : FL]);
            const FSoilClass& C = SoilClassAt(static_cast<int>(U(Rng) * 7));
            FGroundSample& G = Grounds[I];
            G.Model = U(Rng) < 0.8 ? EGroundModel::SoilLibrary : (U(Rng) < 0.5 ? EGroundModel::Hard : EGroundModel::LegacySoil);
            G.Soil = SoilStateAt(C, C.ThetaResidual + U(Rng) * 0.4, C.LooseDensityKgM3 + U(Rng) * 500.0);
            G.Legacy = &Legacy;
            G.Theta = 0.1 + 0.3 * U(Rng);
            G.RutDepthM = U(Rng) < 0.5 ? 0.0 : 0.05 * U(Rng);
            G.MaxSinkageM = U(Rng) < 0.2 ? 0.02 : 0.35;
            Motions[I].CompressionM = StaticCompressionM(*Wheels[I]) * (U(Rng) < 0.1 ? -0.5 : 0.3 + 1.4 * U(Rng));
            Motions[I].CompressionRateMS = (U(Rng) - 0.5) * 0.2;
            States[I].SlipLag = U(Rng) * 0.9;
        }
        std::vector<const FGroundSample*> GroundPtrs;
        std::vector<const FWheelKinematics*> MotionPtrs;
        std::vector<double> SlipLags;
        std::vector<FSinkageCache> Caches(Size);
        std::vector<FSinkageCache*> CachePtrs;
        for (size_t I = 0; I < Size; ++I)
            GroundPtrs.push_back(&Grounds[I]), MotionPtrs.push_back(&Motions[I]), SlipLags.push_back(States[I].SlipLag),
                CachePtrs.push_back(&Caches[I]);
        for (int Pass = 0; Pass < 2; ++Pass) // cold caches, then warm ones
        {
            std::vector<double> Loads(Size, -1.0);
            WheelLoadBisectionBatch(Wheels, GroundPtrs, MotionPtrs, SlipLags, CachePtrs, Loads);
            for (size_t I = 0; I < Size; ++I)
            {
                const double Plain = WheelLoadBisection(*Wheels[I], Grounds[I], Motions[I], States[I].SlipLag);
                ASSERT_EQ(std::memcmp(&Loads[I], &Plain, sizeof(double)), 0) << Size << " " << I << " " << Pass;
                Off += Plain == 0.0;
                Flat += Grounds[I].Model == EGroundModel::SoilLibrary && Plain > Caches[I].ThresholdN &&
                        Caches[I].Matches(Grounds[I].Soil, Wheels[I]->Tyre);
            }
        }
    }
    EXPECT_GT(Flat, 200); // the steps above N* were taken
    EXPECT_GT(Off, 10);   // and wheels off the ground
}

// ---- Each cache and shortcut of the step against the straightforward computation (Docs/Performance.md) -----------

TEST(Optimisations, GroundUpdateIsAFreshLookUp)
{
    // UpdateGroundUnderWheel keeps the soil state while its inputs keep their bits, and remembers the wheel's rut
    // chunks; it must give what a fresh GroundUnderWheel gives, bit for bit, while the wheel crosses F21 and the
    // ground beside it, while ruts are pressed ahead of it, stripes are tilled and the water changes. The cells the
    // update hands back for the next step's prefetch (PrefetchGroundUnderWheel) are those of the point.
    FAcresFarmRuntime Farm = F21Farm();
    const FGroundContext Ctx = MakeGroundContext(Tractor(), Acre(), &Farm, nullptr, FGroundOptions{});
    const AcreMap::FBox F21 = AcreMap::FieldBox(2, 1);
    std::mt19937_64 Rng(11);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    FSoilInputs Inputs;
    FWheelGround Kept;
    int Soil = 0, Hard = 0, Tilled = 0, Rutted = 0;
    double X = F21.MinX - 40.0, Y = 0.5 * (F21.MinY + F21.MaxY);
    for (int Step = 0; X < F21.MaxX + 40.0; ++Step)
    {
        X += 0.02;
        Y += 0.004 * (U(Rng) - 0.5);
        if (Step % 400 == 0)
            Farm.Wheel(X + 2.0, Y, 0.0, 0.2, 0.3, 0.65, 0.01 + 0.03 * U(Rng));
        if (Step % 3000 == 0)
            Farm.Till(X + 5.0, Y, 0.0, 3.0, 1.0);
        if (Step % 5000 == 0)
            Farm.SetTheta(X, Y - 10.0, X + 20.0, Y + 10.0, 0.15 + 0.2 * U(Rng));
        if (Step % 7000 == 0)
            Farm.AddPondM(X + 1.0, Y, 0.002);
        const double ReadX = X + 0.6;
        UpdateGroundUnderWheel(Ctx, X, Y, ReadX, Y, 0.35, Inputs, Kept);
        const FWheelGround Fresh = GroundUnderWheel(Ctx, X, Y, ReadX, Y, 0.35);
        const FGroundSample &A = Kept.Sample, &B = Fresh.Sample;
        ASSERT_EQ(A.Model, B.Model) << Step;
        ASSERT_EQ(A.SurfaceIndex, B.SurfaceIndex) << Step;
        ASSERT_EQ(A.Theta, B.Theta) << Step;
        ASSERT_EQ(A.Friction, B.Friction) << Step;
        ASSERT_EQ(A.Rolling, B.Rolling) << Step;
        ASSERT_EQ(A.RutDepthM, B.RutDepthM) << Step;
        ASSERT_EQ(A.WaterDepthM, B.WaterDepthM) << Step;
        ASSERT_EQ(Kept.Class, Fresh.Class) << Step;
        ASSERT_EQ(Kept.bTilled, Fresh.bTilled) << Step;
        ASSERT_EQ(Kept.UndisturbedDensityKgM3, Fresh.UndisturbedDensityKgM3) << Step;
        const auto Column = static_cast<int64_t>(std::floor((X - Farm.OriginXM()) / WaterCellM));
        const auto Row = static_cast<int64_t>(std::floor((Y - Farm.OriginYM()) / WaterCellM));
        const bool bOnFarm = Column >= 0 && Column < Farm.Width() && Row >= 0 && Row < Farm.Height();
        ASSERT_EQ(Inputs.FarmCell, bOnFarm ? Row * Farm.Width() + Column : -1) << Step;
        ASSERT_TRUE(Kept.Surface.MapPolygon < 0 || Inputs.SurfaceBucket >= 0) << Step;
        ASSERT_TRUE(Kept.Rule == ESoilRule::SoilUnit ? Inputs.UnitCell >= 0
                                                     : A.Model == EGroundModel::SoilLibrary || Inputs.UnitCell < 0)
            << Step;
        const FRutMapFastAccess::FHint& Hint = Inputs.ContactRuts;
        if (A.Model == EGroundModel::SoilLibrary)
        {
            ASSERT_EQ(Hint.Read ? Hint.Read->IsTilled(Hint.ReadIndex) : false, Kept.bTilled) << Step;
            ASSERT_EQ(std::memcmp(&A.Soil, &B.Soil, sizeof(FSoilState)), 0) << Step; // every field, every bit
            ++Soil;
            Tilled += Kept.bTilled;
            Rutted += A.RutDepthM > 0.0;
        }
        else
            ++Hard;
    }
    // The walk saw soil and hard ground, tilled and rutted cells.
    EXPECT_GT(Soil, 10000);
    EXPECT_GT(Hard, 100);
    EXPECT_GT(Tilled, 100);
    EXPECT_GT(Rutted, 100);
}

TEST(Optimisations, RutHintsChangeNothing)
{
    // A wheel's hints (the chunk of its last press and read) against plain hash look-ups: the same depths read and
    // the same map, byte for byte, over a random drive that crosses negative coordinates, with tillage and a Clear.
    FRutMap Hinted, Plain;
    FRutPresser Presser;
    FRutMapFastAccess::FHint ReadHint;
    std::mt19937_64 Rng(5);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    double X = -6.0, Y = 3.0, Heading = 0.3;
    for (int Step = 0; Step < 20000; ++Step)
    {
        Heading += 0.02 * (U(Rng) - 0.5);
        X += 0.05 * std::cos(Heading), Y += 0.05 * std::sin(Heading);
        const double Depth = 0.005 + 0.06 * U(Rng);
        const double Back = 0.15 + 0.05 * U(Rng);
        Presser.Press(Hinted, X, Y, FSinCos::Of(Heading), Back, 0.2, 0.65, Depth);
        Plain.PressFootprint(X, Y, Heading, Back, 0.2, 0.65, Depth);
        if (Step % 997 == 0)
            Hinted.Till(X - 1.0, Y), Plain.Till(X - 1.0, Y);
        if (Step == 12000)
            Hinted.Clear(), Plain.Clear();
        const double Rx = X + 2.0 * (U(Rng) - 0.5), Ry = Y + 2.0 * (U(Rng) - 0.5);
        ASSERT_EQ(FRutMapFastAccess::DepthAt(Hinted, Rx, Ry, ReadHint), Plain.DepthAt(Rx, Ry)) << Step;
        const FRutMap::FCellView A = FRutMapFastAccess::CellAt(Hinted, Rx, Ry, ReadHint), B = Plain.CellAt(Rx, Ry);
        ASSERT_EQ(A.DepthM, B.DepthM) << Step;
        ASSERT_EQ(A.bTilled, B.bTilled) << Step;
        ASSERT_EQ(A.ChunkVolumeM3, B.ChunkVolumeM3) << Step;
    }
    ASSERT_EQ(Hinted.ChunkCount(), Plain.ChunkCount());
    EXPECT_GT(Plain.ChunkCount(), 50u);
    for (const auto& [Key, Chunk] : Plain.AllChunks())
    {
        const auto It = Hinted.AllChunks().find(Key);
        ASSERT_NE(It, Hinted.AllChunks().end());
        EXPECT_EQ(std::memcmp(&It->second, &Chunk, sizeof(FRutMap::FChunk)), 0);
    }
}

TEST(Optimisations, PressMemoSkipsOnlyPressesThatChangeNothing)
{
    // A wheel's press memo (FRutMapFastAccess::FPressMemo) against the plain walk: the same map, byte for byte, after every
    // step of drives along the axes, at 45 degrees, turning, creeping, reversing, on a cell edge, with the depth
    // and the contact's back and front varying, tillage under the wheel and a Clear. The memo must also skip: two in
    // three presses driving along an axis here, a few at 45 degrees (more distinct cell edges), none while turning
    // (the heading changes every step).
    struct FCase
    {
        const char* Name;
        double HeadingRad, TurnRadPerStep, SpeedMS, X, Y;
        double MinSkipShare, MaxSkipShare;
    };
    const FCase Cases[] = {
        {"east", 0.0, 0.0, 2.0, 3.1, 7.3, 0.5, 1.0},
        {"north on a cell edge", Pi / 2, 0.0, 2.0, 10.0, -3.0, 0.5, 1.0},
        {"north-east", Pi / 4, 0.0, 2.0, -4.2, 1.9, 0.02, 1.0},
        {"reversing", Pi, 0.0, -1.5, 0.7, 0.2, 0.5, 1.0},
        {"creeping", 0.1, 0.0, 1e-4, 5.0, 5.0, 0.3, 1.0},
        {"turning", 0.0, 0.004, 2.0, 0.0, 0.0, 0.0, 0.0},
    };
    for (const FCase& C : Cases)
    {
        SCOPED_TRACE(C.Name);
        FRutMap Memoed, Plain;
        FRutPresser Presser;
        std::mt19937_64 Rng(11);
        std::uniform_real_distribution<double> U(0.0, 1.0);
        constexpr double Dt = 1.0 / 120.0;
        double X = C.X, Y = C.Y, Heading = C.HeadingRad;
        int Skipped = 0, Pressed = 0;
        for (int Step = 0; Step < 6000; ++Step)
        {
            Heading += C.TurnRadPerStep;
            const FSinCos H = FSinCos::Of(Heading);
            const double Travel = C.SpeedMS * Dt * (1.0 + 0.2 * (U(Rng) - 0.5));
            X += Travel * H.Cos, Y += Travel * H.Sin;
            const double Back = 0.15 + 0.004 * (U(Rng) - 0.5), Ahead = 0.2 + 0.002 * U(Rng) + std::abs(Travel);
            // Mostly a steady depth with noise; now and then deeper, shallower or none.
            const double R = U(Rng);
            const double Depth = R < 0.02 ? 0.0 : (R < 0.05 ? 0.09 : (R < 0.08 ? 0.005 : 0.03 + 0.004 * U(Rng)));
            Presser.Press(Memoed, X, Y, H, Back, Ahead, 0.65, Depth);
            Plain.PressFootprint(X, Y, H, Back, Ahead, 0.65, Depth);
            if (Depth > 0.0)
            {
                const FRutMapFastAccess::FPressMemo& Last = Presser.Memo;
                (Last.XM == X && Last.YM == Y ? Pressed : Skipped) += 1;
            }
            if (Step % 301 == 300) // tillage under the wheel: the cells the memo vouches for become shallower
                Memoed.Till(X, Y), Plain.Till(X, Y), Memoed.Till(X - 0.2 * H.Cos, Y - 0.2 * H.Sin),
                    Plain.Till(X - 0.2 * H.Cos, Y - 0.2 * H.Sin);
            if (Step == 4000)
                Memoed.Clear(), Plain.Clear();
            if (Step % 10 != 0 && Step != 5999)
                continue;
            const FRutMap& M = Memoed; // read-only access, which keeps the memo
            ASSERT_EQ(M.ChunkCount(), Plain.ChunkCount()) << Step;
            for (const auto& [Key, Chunk] : std::as_const(Plain).AllChunks())
            {
                const auto It = M.AllChunks().find(Key);
                ASSERT_NE(It, M.AllChunks().end()) << Step;
                ASSERT_EQ(std::memcmp(&It->second, &Chunk, sizeof(FRutMap::FChunk)), 0) << Step;
            }
        }
        EXPECT_GT(std::as_const(Plain).AllChunks().size(), 0u);
        const double Share = static_cast<double>(Skipped) / (Skipped + Pressed);
        EXPECT_GE(Share, C.MinSkipShare) << Skipped << " of " << Skipped + Pressed;
        EXPECT_LE(Share, C.MaxSkipShare) << Skipped << " of " << Skipped + Pressed;
    }
}

TEST(Optimisations, WheelSpeedSolveIsTheBisectionRoot)
{
    // The wheel-speed solve (Newton kept inside a bracket, the solver of every driveline) against a plain
    // bisection of the same implicit wheel equation,
    //   I (w - w0) / dt + r F_s(w) + T_r tanh(w r / 0.1) + B sign(w) = T,
    // over random soils, loads, wheel states, torques and brakes: the same root within 1e-12 relative.
    std::mt19937_64 Rng(13);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const FWheelParams W = MakeVehicleWheels(Tractor().Vehicle).Params[RL];
    const double Dt = DefaultStepS;
    int Held = 0, Clamped = 0;
    for (int I = 0; I < 5000; ++I)
    {
        const FGroundSample G = RandomGround(Rng);
        FWheelKinematics K;
        K.CompressionM = StaticCompressionM(W) * (0.5 + U(Rng));
        K.VxMS = (U(Rng) - 0.3) * 6.0;
        K.VyMS = (U(Rng) - 0.5) * 4.0;
        FWheelState S;
        S.SpeedRadS = K.VxMS / W.Tyre.RadiusM * (0.8 + 0.5 * U(Rng));
        S.ShearDisplacementM = (U(Rng) - 0.3) * 0.05;
        S.SlipLag = U(Rng) * 0.4;
        S.LateralForceN = (U(Rng) - 0.5) * 40000.0; // a large side force leaves a small F_lim: the kink
        const FPreparedWheel P = PrepareWheel(W, G, K, S, Dt);
        const double Torque = (U(Rng) - 0.4) * 40000.0;
        const double Brake = U(Rng) < 0.3 ? U(Rng) * 30000.0 : 0.0;
        auto Residual = [&](double Speed) {
            double Q = P.InertiaKgM2 / Dt * (Speed - S.SpeedRadS);
            if (P.bContact)
                Q += P.RadiusM * ShearForceAtSpeed(P, S, Speed, Dt) + P.RollingTorqueNm() * std::tanh(Speed * P.RadiusM / 0.1);
            return Q + Brake * (Speed > 0.0 ? 1.0 : (Speed < 0.0 ? -1.0 : 0.0)) - Torque;
        };
        double Lo = -2000.0, Hi = 2000.0;
        ASSERT_LT(Residual(Lo), 0.0);
        ASSERT_GT(Residual(Hi), 0.0);
        for (int K2 = 0; K2 < 200 && Hi - Lo > 1e-16 * std::max(1.0, std::abs(Lo)); ++K2)
        {
            const double Mid = 0.5 * (Lo + Hi);
            (Residual(Mid) < 0.0 ? Lo : Hi) = Mid;
        }
        const double Reference = 0.5 * (Lo + Hi);
        const double Solved = WheelSpeedForTorque(P, S, Torque, Brake, Dt);
        ASSERT_NEAR(Solved, Reference, 1e-12 * std::max(1.0, std::abs(Reference))) << I;
        Held += Solved == 0.0;
        Clamped += P.bContact && std::abs(ShearForceAtSpeed(P, S, Solved, Dt)) >= P.LimitN;
        // The force's j+ is ShearDisplacement's, bit for bit (the solve computes it inline).
        double J = NAN;
        ShearForceAtSpeed(P, S, Solved, Dt, &J);
        if (P.bContact && !P.bSteadySlip)
        {
            ASSERT_EQ(std::bit_cast<uint64_t>(J), std::bit_cast<uint64_t>(ShearDisplacement(
                          S.ShearDisplacementM, Solved * P.RadiusM, P.VxMS, P.RelaxationLengthM, Dt))) << I;
        }
    }
    EXPECT_GT(Held, 100);    // brakes that hold the wheel (the root at the jump)
    EXPECT_GT(Clamped, 10);  // roots on the friction-circle limit (a kink)
}

TEST(Optimisations, SaturatingTanhIsTanh)
{
    // SaturatingTanh answers |x| >= 19.5 with +-1 instead of calling std::tanh: the same bits as std::tanh at every
    // double of [19.5 - 2^-28, 19.5 + 2^-28] (2 million), on a sweep of 2 million from 0 to 40, at both
    // signs, at the infinities and NaN.
    const auto Same = [](double X) {
        const double A = SaturatingTanh(X), B = std::tanh(X);
        return std::memcmp(&A, &B, sizeof A) == 0;
    };
    int Saturated = 0;
    for (double X = 19.5 - 0x1p-28; X <= 19.5 + 0x1p-28; X = std::nextafter(X, 40.0))
    {
        ASSERT_TRUE(Same(X) && Same(-X)) << X;
        Saturated += std::abs(X) >= 19.5;
    }
    for (int I = 0; I <= 2000000; ++I)
        ASSERT_TRUE(Same(I * 2e-5) && Same(-I * 2e-5)) << I * 2e-5;
    ASSERT_TRUE(Same(INFINITY) && Same(-INFINITY) && std::isnan(SaturatingTanh(NAN)));
    EXPECT_GT(Saturated, 1000000); // the shortcut's side was covered
}

TEST(Optimisations, FootprintCellsAreFloorToInt)
{
    // PressFootprint takes both cells of a point in one SSE2 truncation (int32 lanes) where the footprint lies within
    // 10^8 m of the origin, and FloorToInt(4 B + 4 A) for FloorToInt((B + A) * 4): the same cells, in the same
    // order, as the plain walk below, over random footprints at random and axis-aligned headings, on cell edges and
    // an ulp beside them, at negative coordinates, and beyond 10^8 m (where the walk is the scalar one), also for
    // points far from (x, y).
    const auto Plain = [](double X, double Y, const FSinCos& H, double Back, double Ahead, double Width) {
        std::vector<std::pair<int64_t, int64_t>> Out;
        if (!(std::abs(Back) <= 1e4 && std::abs(Ahead) <= 1e4)) // beyond 10 km: no walk (Docs/Ruts.md)
            return Out;
        const int Along = std::max(0, static_cast<int>(std::ceil((Back + Ahead) / FootprintStepM)));
        const int Across = std::max(0, static_cast<int>(std::ceil(Width / FootprintStepM)));
        for (int I = 0; I <= Along; ++I)
        {
            const double S = -Back + std::min(Back + Ahead, I * FootprintStepM);
            for (int K = 0; K <= Across; ++K)
            {
                const double T = -0.5 * Width + std::min(Width, K * FootprintStepM);
                const std::pair<int64_t, int64_t> Cell{FloorToInt((X + S * H.Cos + -T * H.Sin) * (1.0 / RutCellM)),
                                                       FloorToInt((Y + S * H.Sin + T * H.Cos) * (1.0 / RutCellM))};
                if (Out.empty() || Out.back() != Cell)
                    Out.push_back(Cell);
            }
        }
        return Out;
    };
    std::mt19937_64 Rng(23);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<std::pair<int64_t, int64_t>> Vector, Scalar;
    size_t Cells = 0;
    for (int I = 0; I < 100000; ++I)
    {
        double X = (U(Rng) - 0.5) * 1e4, Y = (U(Rng) - 0.5) * 1e4;
        if (I % 4 == 1) // on a cell edge, or an ulp beside it
            X = std::nextafter(std::floor(X * 4.0) * 0.25, U(Rng) < 0.5 ? -INFINITY : INFINITY),
            Y = std::floor(Y * 4.0) * 0.25;
        if (I % 50 == 7)
            X *= 3e5; // beyond 10^8 m
        const double Heading = I % 3 == 0 ? std::round(U(Rng) * 4.0) * (Pi / 2.0) : U(Rng) * 2.0 * Pi;
        double Back = U(Rng) * 0.6, Ahead = U(Rng) * 0.6;
        const double Width = 0.1 + U(Rng) * 0.9;
        if (I % 50 == 9) // a start 10 km behind the point (the farthest allowed): Back + Ahead small
            Back = -1e4, Ahead = 1e4 + 0.5;
        const FSinCos Trig = FSinCos::Of(Heading);
        FRutMap::FootprintCells(X, Y, Trig, Back, Ahead, Width, true, Vector);
        FRutMap::FootprintCells(X, Y, Trig, Back, Ahead, Width, false, Scalar);
        ASSERT_EQ(Vector, Scalar) << I << " at " << X << ", " << Y;
        ASSERT_EQ(Vector, Plain(X, Y, Trig, Back, Ahead, Width)) << I << " at " << X << ", " << Y;
        Cells += Vector.size();
    }
    EXPECT_GT(Cells, 500000u); // about 10 cells per footprint
    // Beyond 10 km from the point, no walk (the cells would leave int32 and FloorToInt's range).
    FRutMap::FootprintCells(10.0, 10.0, FSinCos::Of(0.3), -6e8, 6e8 + 0.5, 0.6, true, Vector);
    EXPECT_TRUE(Vector.empty());
}

TEST(Optimisations, SettleReusesTheSolvesShear)
{
    // SettleWheels takes F_s and j from the driveline solve's last trial when it was at the solved speed
    // (FSolvedShear, an output of the solve) instead of computing them again: the same speeds as the plain solve, and
    // the same forces and states, bit for bit, as the plain SettleWheels, over random soils, loads, speeds, gears,
    // throttles, brakes and differential locks.
    std::mt19937_64 Rng(29);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    FVehicleParameters Vp = Tractor().Vehicle;
    const double Dt = DefaultStepS;
    int Reused = 0;
    for (int I = 0; I < 4000; ++I)
    {
        Vp.Driveline.bFrontDriveEngaged = U(Rng) < 0.8;
        Vp.Driveline.bRearDiffLocked = U(Rng) < 0.3;
        Vp.Driveline.bFrontDiffLocked = U(Rng) < 0.3;
        FVehicleWheels Wheels = MakeVehicleWheels(Vp);
        std::array<FPreparedWheel, WheelCount> P;
        const double Vx = (U(Rng) - 0.2) * 5.0;
        for (int W = 0; W < WheelCount; ++W)
        {
            const FGroundSample G = RandomGround(Rng);
            FWheelKinematics K;
            K.CompressionM = StaticCompressionM(Wheels.Params[W]) * (0.3 + U(Rng));
            K.VxMS = Vx;
            K.VyMS = (U(Rng) - 0.5) * 1.0;
            FWheelState& S = Wheels.States[W];
            S.SpeedRadS = Vx / Wheels.Params[W].Tyre.RadiusM * (0.8 + 0.5 * U(Rng));
            S.ShearDisplacementM = (U(Rng) - 0.3) * 0.05;
            S.SlipLag = U(Rng) * 0.4;
            P[W] = PrepareWheel(Wheels.Params[W], G, K, S, Dt);
        }
        FDriveControls Controls;
        Controls.Gear = static_cast<int>(U(Rng) * 6.0) - 1;
        Controls.Throttle = U(Rng);
        Controls.Brake = U(Rng) < 0.3 ? U(Rng) : 0.0;
        std::array<FWheelState, WheelCount> Plain = Wheels.States;
        FDrivelineState PlainDriveline = Wheels.Driveline;
        FSolvedShear Solved;
        SolveDriveline(Vp.Driveline, Controls, P, Wheels.States, Wheels.Driveline, Dt, Solved);
        SolveDriveline(Vp.Driveline, Controls, P, Plain, PlainDriveline, Dt);
        ASSERT_EQ(std::memcmp(&PlainDriveline.EngineSpeedRadS, &Wheels.Driveline.EngineSpeedRadS, sizeof(double)), 0) << I;
        ASSERT_EQ(std::memcmp(&PlainDriveline.AxleTorqueNm, &Wheels.Driveline.AxleTorqueNm, sizeof(double)), 0) << I;
        ASSERT_EQ(PlainDriveline.bClutchLocked, Wheels.Driveline.bClutchLocked) << I;
        std::array<FWheelForces, WheelCount> A, B;
        for (int W = 0; W < WheelCount; ++W)
            Reused += Solved.Wheels[W].bKnown && Solved.Wheels[W].SpeedRadS == Wheels.States[W].SpeedRadS;
        SettleWheels(P, Wheels.States, Solved, A, Dt);
        SettleWheels(P, Plain, B, Dt);
        ASSERT_EQ(std::memcmp(A.data(), B.data(), sizeof A), 0) << I;
        for (int W = 0; W < WheelCount; ++W)
            for (auto Field : {&FWheelState::SpeedRadS, &FWheelState::ShearDisplacementM, &FWheelState::SlipLag,
                               &FWheelState::LateralForceN})
                ASSERT_EQ(std::memcmp(&(Wheels.States[W].*Field), &(Plain[W].*Field), sizeof(double)), 0) << I;
    }
    EXPECT_GT(Reused, 8000); // most wheels took the memo
}

TEST(Optimisations, FourEqualCellsAreTheBlend)
{
    // BlendTheta answers four soil cells of one water content with that value before the weighted sum: the farm's
    // water content at random points of the ACRE map (fields, roads, the map's edges) against the sum itself, with
    // random water contents over random rectangles (equal and unequal neighbours), bit for bit.
    FAcresFarmRuntime Farm = F21Farm();
    std::mt19937_64 Rng(31);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    const double W = Farm.Width() * WaterCellM, H = Farm.Height() * WaterCellM;
    for (int K = 0; K < 300; ++K)
    {
        const double X = Farm.OriginXM() + U(Rng) * W, Y = Farm.OriginYM() + U(Rng) * H;
        Farm.SetTheta(X, Y, X + U(Rng) * 200.0, Y + U(Rng) * 200.0, 0.1 + 0.3 * U(Rng));
    }
    auto Reference = [&](double X, double Y) {
        const double Uc = (X - Farm.OriginXM()) / WaterCellM - 0.5, Vc = (Y - Farm.OriginYM()) / WaterCellM - 0.5;
        const double U0 = std::floor(Uc), V0 = std::floor(Vc), Fu = Uc - U0, Fv = Vc - V0;
        double Sum = 0.0, Weight = 0.0;
        float First = NAN;
        bool bAllEqual = true;
        for (int Dv = 0; Dv <= 1; ++Dv)
            for (int Du = 0; Du <= 1; ++Du)
            {
                const int64_t Ci = std::clamp<int64_t>(static_cast<int64_t>(U0) + Du, 0, Farm.Width() - 1);
                const int64_t Ri = std::clamp<int64_t>(static_cast<int64_t>(V0) + Dv, 0, Farm.Height() - 1);
                const auto C = static_cast<uint32_t>(Ci), R = static_cast<uint32_t>(Ri);
                if (!Farm.CellClass(C, R))
                    continue;
                const float T = static_cast<float>(Farm.CellTheta(C, R));
                const double Wt = (Du ? Fu : 1.0 - Fu) * (Dv ? Fv : 1.0 - Fv);
                Sum += Wt * T;
                Weight += Wt;
                if (std::isnan(First))
                    First = T;
                bAllEqual = bAllEqual && T == First;
            }
        if (bAllEqual && !std::isnan(First))
            return static_cast<double>(First);
        return Weight > 0.0 ? Sum / Weight : 0.2;
    };
    const FSoilClass& Loam = *FindSoilClass("silt_loam");
    int Equal = 0, Blended = 0;
    for (int I = 0; I < 200000; ++I)
    {
        const double X = Farm.OriginXM() + (U(Rng) * 1.02 - 0.01) * W;
        const double Y = Farm.OriginYM() + (U(Rng) * 1.02 - 0.01) * H;
        const FFarmSample S = Farm.Sample(X, Y, &Loam, 1400.0);
        if (!S.bOnFarm)
            continue;
        const auto C = static_cast<uint32_t>((X - Farm.OriginXM()) / WaterCellM);
        const auto R = static_cast<uint32_t>((Y - Farm.OriginYM()) / WaterCellM);
        if (!Farm.CellClass(std::min(C, Farm.Width() - 1), std::min(R, Farm.Height() - 1)))
            continue; // a hard cell: no soil water
        const double Expected = Reference(X, Y);
        ASSERT_EQ(std::memcmp(&S.Theta, &Expected, sizeof Expected), 0) << I << " at " << X << ", " << Y;
        (Expected == static_cast<float>(Expected) ? Equal : Blended) += 1; // a blend is rarely a float
    }
    EXPECT_GT(Equal, 10000);
    EXPECT_GT(Blended, 1000);
}

// ---- Large pages (LargePages.h): where the hosts lie ------------------------------------------------------------

namespace
{
// [kB] AnonHugePages of the mapping of /proc/self/smaps that holds Address; -1 where there is no smaps.
long HugePagesKbAt(const void* Address)
{
    std::ifstream In("/proc/self/smaps");
    if (!In)
        return -1;
    const auto A = reinterpret_cast<uintptr_t>(Address);
    bool bInside = false;
    std::string Line;
    while (std::getline(In, Line))
    {
        unsigned long Lo = 0, Hi = 0;
        if (std::sscanf(Line.c_str(), "%lx-%lx ", &Lo, &Hi) == 2 && Line.find(':') > Line.find('-'))
            bInside = Lo <= A && A < Hi;
        else if (bInside && Line.rfind("AnonHugePages:", 0) == 0)
            return std::stol(Line.substr(14));
    }
    return 0;
}
// The kernel's THP setting: "always", "madvise", "never", or "" where there is none.
std::string TransparentHugePages()
{
    std::ifstream In("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string Line;
    std::getline(In, Line);
    const size_t Open = Line.find('['), Close = Line.find(']');
    return Open == std::string::npos || Close == std::string::npos ? "" : Line.substr(Open + 1, Close - Open - 1);
}
} // namespace

TEST(LargePages, BlocksAreAlignedUsableAndChecked)
{
    // Whole aligned pages for every size, zero included; sizes that cannot be met throw instead of wrapping around.
    for (size_t Bytes : {size_t{0}, size_t{1}, LargePageBytes, LargePageBytes + 1})
    {
        void* P = AllocateLargePages(Bytes);
        EXPECT_EQ(reinterpret_cast<uintptr_t>(P) % LargePageBytes, 0u) << Bytes;
        std::memset(P, 0xab, std::max<size_t>(Bytes, 1));
        FreeLargePages(P, Bytes);
    }
    EXPECT_THROW(AllocateLargePages(static_cast<size_t>(-1)), std::bad_alloc);
    // The pool: a large request lies in pages of its own, a host-sized one in a pool block; both keep what was put in.
    std::pmr::memory_resource& M = LargePageMemory();
    auto* Big = static_cast<unsigned char*>(M.allocate(LargePageMinBytes, 64));
    auto* Small = static_cast<unsigned char*>(M.allocate(sizeof(FDriveHost), alignof(FDriveHost)));
    EXPECT_EQ(reinterpret_cast<uintptr_t>(Big) % LargePageBytes, 0u);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(Small) % alignof(FDriveHost), 0u);
    std::memset(Big, 1, LargePageMinBytes);
    std::memset(Small, 2, sizeof(FDriveHost));
    EXPECT_EQ(std::accumulate(Big, Big + LargePageMinBytes, size_t{0}), LargePageMinBytes);
    EXPECT_EQ(std::accumulate(Small, Small + sizeof(FDriveHost), size_t{0}), 2 * sizeof(FDriveHost));
    M.deallocate(Small, sizeof(FDriveHost), alignof(FDriveHost));
    M.deallocate(Big, LargePageMinBytes, 64);
}

TEST(LargePages, TheKernelGivesLargePagesWhereItOffersThem)
{
    // The point of the large pages: where the kernel offers them on request (madvise) or always, a block of the
    // pool's chunk size is backed by 2 MiB pages once touched. 6 MiB: at least two whole pages whatever touched the
    // first.
    const std::string Mode = TransparentHugePages();
    const size_t Bytes = 3 * LargePageBytes;
    auto* P = static_cast<char*>(LargePageMemory().allocate(Bytes, 64));
    for (size_t I = 0; I < Bytes; I += 4096)
        P[I] = 1;
    const long Kb = HugePagesKbAt(P + LargePageBytes);
    LargePageMemory().deallocate(P, Bytes, 64);
    if (!((Mode == "always" || Mode == "madvise") && !bAddressSanitizer))
        GTEST_SKIP() << "THP is '" << Mode << "' (or a sanitizer build): no large pages to check, the blocks are aligned only";
    EXPECT_GE(Kb, 2048) << "THP is " << Mode;
}
