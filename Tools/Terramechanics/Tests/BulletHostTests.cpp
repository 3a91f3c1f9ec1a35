// Tests of the Bullet host (BulletHost.h): the pawn's path (AcresEngineAdapter.h) through a real rigid-body engine.
// On flat F21 it agrees with the headless host; two runs give the same state hash; parked on a 10 % grade it holds;
// on a 15 % side slope the downhill wheels carry the static load transfer; a route over a bump finishes. The
// figures are printed (Docs/Engine.md, "The Bullet host").
#include "AcreMap.h"
#include "AcresSimModel.h"
#include "BulletHost.h"
#include "DriveHost.h"
#include "TestSupport.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace Acres;
using namespace Acres::BulletHost;

namespace
{
const FVehicleConfig& Tractor() { return Acres::Tests::ShippedTractor(); }
const FMapFiles& Acre() { return Acres::Tests::ShippedAcre(); }

FAcresFarmRuntime MakeF21Farm()
{
    FSoilSelectionContext Soil;
    Soil.Soil = &Tractor().Soil;
    Soil.Map = &Acre().Polygons;
    Soil.Units = &Acre().SoilUnits;
    FAcresFarmRuntime Farm;
    std::string Error;
    EXPECT_TRUE(Host::MakeFarm(Tractor(), Acre(), Soil, Farm, Error)) << Error;
    const Host::FScenario S = *Host::FindScenario("f21");
    Farm.SetTheta(S.FieldMinX, S.FieldMinY, S.FieldMaxX, S.FieldMaxY, S.Theta);
    return Farm;
}
// A fresh copy of the farm in the tutorial's state (built once: most of a test's start-up).
FAcresFarmRuntime F21Farm()
{
    static const FAcresFarmRuntime Built = MakeF21Farm();
    return Built;
}

FHeightGrid Terrain(const std::string& Text)
{
    FTerrainSpec Spec;
    std::string Error;
    EXPECT_TRUE(ParseTerrain(Text, Spec, Error)) << Error;
    FHeightGrid G;
    const Host::FScenario S = *Host::FindScenario("f21");
    EXPECT_TRUE(MakeTerrainGrid(Spec, S.FieldMinX - 50, S.FieldMinY - 50, S.FieldMaxX + 50, S.FieldMaxY + 50, G, Error))
        << Error;
    return G;
}

struct FMeans
{
    double Sinkage[WheelCount] = {}, Load[WheelCount] = {}, Ci[WheelCount] = {};
    int N = 0;
};

// Drives the f21 route for Seconds and averages each wheel from FromS on.
FMeans DriveF21(Host::IDrivenVehicle& V, double Seconds, double FromS)
{
    const Host::FScenario S = *Host::FindScenario("f21");
    Host::FDriveSetup Setup = Host::MakeDriveSetup(Tractor(), S.Route);
    Setup.MaxTimeS = Seconds;
    FMeans M;
    Host::DriveRoute(V, Setup, [&](const FRouteFollowerOutput&, const FRouteFollowerState&) -> std::string {
        if (V.Pose().TimeS < FromS)
            return {};
        const FAcresVehicleRuntime& R = V.Runtime();
        for (int I = 0; I < WheelCount; ++I)
        {
            M.Sinkage[I] += R.StepOutput().Prepared[I].WheelDepthM;
            M.Load[I] += R.StepOutput().Prepared[I].LoadN;
            M.Ci[I] += R.Ground(I).Sample.Soil.ConeIndexPa;
        }
        ++M.N;
        return {};
    });
    for (int I = 0; I < WheelCount; ++I)
        M.Sinkage[I] /= M.N, M.Load[I] /= M.N, M.Ci[I] /= M.N;
    return M;
}

const char* const Names[WheelCount] = {"FL", "FR", "RL", "RR"};
} // namespace

TEST(BulletHost, FlatF21AgreesWithTheHeadlessHost)
{
    // Issue 22, point 6: per-wheel means of sinkage and load within 3 %, cone index within 1 %, over 12 .. 30 s.
    const Host::FScenario S = *Host::FindScenario("f21");
    FAcresFarmRuntime FarmA = F21Farm(), FarmB = F21Farm();
    Host::FDriveHost Headless(Tractor(), Acre(), &FarmA, Host::FHostOptions{}, S.StartX, S.StartY, 0.0);
    Host::FHeadlessDriven A(Headless);
    const FHeightGrid Flat = Terrain("flat");
    FBulletHost B(Tractor(), Acre(), &FarmB, Host::FHostOptions{}, Flat, S.StartX, S.StartY, 0.0);
    const FMeans Ma = DriveF21(A, 30.0, 12.0), Mb = DriveF21(B, 30.0, 12.0);
    ASSERT_GT(Mb.N, 2000); // 18 s of steps
    for (int I = 0; I < WheelCount; ++I)
    {
        std::printf("  %s  sinkage %.3f / %.3f cm  load %.2f / %.2f kN  CI %.4f / %.4f MPa (headless / bullet)\n",
                    Names[I], 100 * Ma.Sinkage[I], 100 * Mb.Sinkage[I], Ma.Load[I] / 1e3, Mb.Load[I] / 1e3,
                    Ma.Ci[I] / 1e6, Mb.Ci[I] / 1e6);
        EXPECT_NEAR(Mb.Sinkage[I], Ma.Sinkage[I], 0.03 * Ma.Sinkage[I]) << Names[I];
        EXPECT_NEAR(Mb.Load[I], Ma.Load[I], 0.03 * Ma.Load[I]) << Names[I];
        EXPECT_NEAR(Mb.Ci[I], Ma.Ci[I], 0.01 * Ma.Ci[I]) << Names[I];
    }
}

TEST(BulletHost, TwoRunsGiveTheSameStateHash)
{
    const Host::FScenario S = *Host::FindScenario("f21");
    const FHeightGrid Flat = Terrain("tilted:3,2");
    uint64_t Hash[2] = {};
    for (uint64_t& H : Hash)
    {
        FAcresFarmRuntime Farm = F21Farm();
        FBulletHost B(Tractor(), Acre(), &Farm, Host::FHostOptions{}, Flat, S.StartX, S.StartY, 0.0);
        DriveF21(B, 3.0, 0.0);
        H = B.WholeStateHash();
    }
    std::printf("  state hash 0x%016llx\n", static_cast<unsigned long long>(Hash[0]));
    EXPECT_EQ(Hash[0], Hash[1]);
}

TEST(BulletHost, ParkedOnATenPercentGradeDriftsLessThanOneCentimetreInAMinute)
{
    // Braked, in neutral, heading up a 10 % grade on F21: from 2 s (settled) to 62 s the centre of mass moves < 1 cm.
    const Host::FScenario S = *Host::FindScenario("f21");
    FAcresFarmRuntime Farm = F21Farm();
    const FHeightGrid Grade = Terrain("tilted:10,0");
    FBulletHost B(Tractor(), Acre(), &Farm, Host::FHostOptions{}, Grade, S.StartX, S.StartY, 0.0);
    FDriveControls Park;
    Park.Brake = 1.0;
    Park.Gear = -1;
    while (B.TimeS < 2.0 - 1e-9)
        B.Step(Park, 0.0);
    const FEngineBodyPose P0 = B.ReadPose();
    int Held = 0, Steps = 0;
    while (B.TimeS < 62.0 - 1e-9)
    {
        B.Step(Park, 0.0);
        Held += B.LastStep.bAtRest, ++Steps;
    }
    const FEngineBodyPose P1 = B.ReadPose();
    const double Drift = std::hypot(P1.CentreOfMassM.X - P0.CentreOfMassM.X, P1.CentreOfMassM.Y - P0.CentreOfMassM.Y,
                                    P1.CentreOfMassM.Z - P0.CentreOfMassM.Z);
    std::printf("  drift %.3f mm in 60 s on 10 %% (pitch %.4f rad, held %d of %d steps)\n", 1e3 * Drift, P1.PitchRad,
                Held, Steps);
    EXPECT_LT(Drift, 0.01);
    EXPECT_NEAR(P1.PitchRad, -std::atan(0.1), 0.01); // nose up the grade
}

TEST(BulletHost, OnAFifteenPercentSideSlopeTheDownhillWheelsCarryTheStaticTransfer)
{
    // Driving east along the contour of tilted:0,15 (the ground rises to the left, +y): in steady state the tyres'
    // lateral forces hold the weight's component along the body's y axis at the contacts, h below the CG, so roll
    // equilibrium about the contacts' mid-line gives
    //   (N_FR + N_RR) - (N_FL + N_RL) = 2 m g h sin(phi_b) / T,
    // h = cg_height_m, T the track (1.83 m front and rear), phi_b the body's roll from the vertical. A rigid vehicle
    // rolls with the ground, phi_b = atan(0.15): 2 x 5820 x 9.80665 x 1.05 x 0.14834 / 1.83 = 9.716 kN. The tyres and
    // springs let the body roll further downhill (measured), which moves the CG downhill over the contacts; the
    // formula with the body's roll is checked within 10 %, and the rigid figure printed beside it (Docs/Engine.md).
    const Host::FScenario S = *Host::FindScenario("f21");
    FAcresFarmRuntime Farm = F21Farm();
    const FHeightGrid Slope = Terrain("tilted:0,15");
    FBulletHost B(Tractor(), Acre(), &Farm, Host::FHostOptions{}, Slope, S.StartX, S.StartY, 0.0);
    const FMeans M = DriveF21(B, 30.0, 10.0);
    const FVehicleParameters& V = Tractor().Vehicle;
    const double Rigid = 2.0 * V.WeightN() * V.CgHeightM * std::sin(std::atan(0.15)) / V.Rear.TrackM;
    const double Roll = B.ReadPose().RollRad;
    const double Want = 2.0 * V.WeightN() * V.CgHeightM * std::sin(Roll) / V.Rear.TrackM;
    const double Got = (M.Load[FR] + M.Load[RR]) - (M.Load[FL] + M.Load[RL]);
    std::printf("  downhill - uphill load %.3f kN; static %.3f kN at the body's roll %.4f rad (rigid: %.3f kN at "
                "%.4f rad); FL %.2f FR %.2f RL %.2f RR %.2f kN\n",
                Got / 1e3, Want / 1e3, Roll, Rigid / 1e3, std::atan(0.15), M.Load[FL] / 1e3, M.Load[FR] / 1e3,
                M.Load[RL] / 1e3, M.Load[RR] / 1e3);
    EXPECT_GT(Roll, std::atan(0.15));       // the body leans downhill (+ is left side up)
    EXPECT_LT(Roll, std::atan(0.15) + 0.05);
    EXPECT_NEAR(Got, Want, 0.1 * Want);
}

TEST(BulletHost, ARouteOverAHeightmapWithABumpFinishes)
{
    // A heightmap of F21 (1 m cells) with a bump across the route: 12 cm high, a cosine 3 m long, 30 m from the
    // start; the tractor drives 60 m over it and stops at the end ("done").
    const Host::FScenario S = *Host::FindScenario("f21");
    FHeightGrid G;
    G.Width = 121, G.Height = 41, G.CellM = 1.0, G.OriginXM = S.StartX - 30.0, G.OriginYM = S.StartY - 20.0;
    for (int J = 0; J < G.Height; ++J)
        for (int I = 0; I < G.Width; ++I)
        {
            const double Dx = G.OriginXM + I - (S.StartX + 30.0);
            G.Z.push_back(0.5 + (std::abs(Dx) < 1.5 ? 0.06 * (1.0 + std::cos(Pi * Dx / 1.5)) : 0.0));
        }
    const std::string Path = (std::filesystem::temp_directory_path() / "acres_bullet_bump.u16").string();
    std::string Error;
    ASSERT_TRUE(SaveU16Heightmap(Path, G, 1e-4, Error)) << Error;
    FTerrainSpec Spec;
    ASSERT_TRUE(ParseTerrain("heightmap:" + Path, Spec, Error)) << Error;
    FHeightGrid Loaded;
    ASSERT_TRUE(MakeTerrainGrid(Spec, 0, 0, 0, 0, Loaded, Error)) << Error;
    std::filesystem::remove(Path);
    EXPECT_EQ(Loaded.Width, 121);
    EXPECT_NEAR(Loaded.At(60, 20), 0.62, 1e-4); // the bump's crest

    FAcresFarmRuntime Farm = F21Farm();
    FBulletHost B(Tractor(), Acre(), &Farm, Host::FHostOptions{}, Loaded, S.StartX, S.StartY, 0.0);
    Host::FRoute Route;
    Route.Points = {{S.StartX, S.StartY}, {S.StartX + 60.0, S.StartY}};
    Host::FDriveSetup Setup = Host::MakeDriveSetup(Tractor(), Route);
    Setup.MaxTimeS = 120.0;
    double MaxPitch = 0.0;
    const Host::FDriveResult R = Host::DriveRoute(B, Setup, [&](const FRouteFollowerOutput&, const FRouteFollowerState&) {
        MaxPitch = std::max(MaxPitch, std::abs(B.ReadPose().PitchRad));
        return std::string();
    });
    std::printf("  %s after %.1f s, %.1f m, largest pitch %.4f rad over the bump\n",
                R.Status == ERouteStatus::Done ? "done" : "not done", B.TimeS, R.DistanceM, MaxPitch);
    EXPECT_EQ(R.Status, ERouteStatus::Done) << R.Reason;
    EXPECT_GT(MaxPitch, 0.01); // the bump was felt
}

TEST(BulletHost, TerrainOptionsAreCheckedAtTheDoor)
{
    FTerrainSpec Spec;
    std::string Error;
    for (const char* Bad : {"hilly", "tilted:10", "tilted:a,b", "tilted:70,0", "tilted:0,nan", "heightmap:"})
    {
        EXPECT_FALSE(ParseTerrain(Bad, Spec, Error)) << Bad;
        EXPECT_NE(Error.find("--terrain"), std::string::npos) << Error;
    }
    EXPECT_TRUE(ParseTerrain("tilted:-5,2.5", Spec, Error));
    EXPECT_DOUBLE_EQ(Spec.RollPct, 2.5);
    FHeightGrid G;
    EXPECT_FALSE(LoadU16Heightmap("/nonexistent.u16", G, Error));
    EXPECT_NE(Error.find("not a regular file"), std::string::npos);
    // A heightmap's fields out of range, or a size that is not its header's, are refused naming the field.
    const std::string Path = (std::filesystem::temp_directory_path() / "acres_bullet_bad.u16").string();
    G = FHeightGrid{3, 2, 0.01, 0.0, 0.0, std::vector<double>(6, 0.0)};
    ASSERT_TRUE(SaveU16Heightmap(Path, G, 1e-3, Error));
    EXPECT_FALSE(LoadU16Heightmap(Path, G, Error));
    EXPECT_NE(Error.find("cell 0.01"), std::string::npos) << Error;
    G = FHeightGrid{3, 2, 1.0, 0.0, 0.0, std::vector<double>(6, 0.0)};
    ASSERT_TRUE(SaveU16Heightmap(Path, G, 1e-3, Error));
    std::ofstream(Path, std::ios::app) << "xx";
    EXPECT_FALSE(LoadU16Heightmap(Path, G, Error));
    EXPECT_NE(Error.find("a 3 x 2 heightmap has 36"), std::string::npos) << Error;
    std::filesystem::remove(Path);
}
