// Regression goldens: the state hashes of the F21 scenario (the game host with the farm) and of the drawbar sweep
// (the test stand), captured from the program. They show that the bits did not change, not that the model is right.
// The same code on the same toolchain and flags must give the same bits. A hash is kept per toolchain (compiler,
// version, build type, sanitizers) in Tests/GoldenHashes.h; on a toolchain without an entry the test is skipped
// with the values to add (Docs/Testing.md).
#include "DriveHost.h"
#include "GoldenHashes.h"
#include "TestSupport.h"
#include "VehicleBench.h"

#include <cstring>
#include <gtest/gtest.h>

using namespace Acres;

namespace
{
uint64_t F21Hash()
{
    const FVehicleConfig Config = *LoadVehicleConfig(Tests::RepoPath("Content/Simulation/tractor.json")).Config;
    FMapFiles Map;
    std::vector<std::string> Errors;
    LoadMapFiles(Tests::RepoPath("Content/Simulation/ACRE"), Map, Errors);
    FSoilSelectionContext Soil;
    Soil.Soil = &Config.Soil;
    Soil.Map = &Map.Polygons;
    Soil.Units = &Map.SoilUnits;
    FAcresFarmRuntime Farm;
    std::string Error;
    Host::MakeFarm(Config, Map, Soil, Farm, Error);
    const Host::FScenario S = *Host::FindScenario("f21");
    Farm.SetTheta(S.FieldMinX, S.FieldMinY, S.FieldMaxX, S.FieldMaxY, S.Theta);
    Host::FDriveHost H(Config, Map, &Farm, Host::FHostOptions{}, S.StartX, S.StartY, 0.0);
    const Host::FDriveSetup Driver = Host::MakeDriveSetup(Config, S.Route);
    FRouteFollowerState Follow;
    uint64_t Hash = FnvOffsetBasis;
    for (int K = 0; K < 120 * 20; ++K)
    {
        const FRouteFollowerOutput D = Host::UpdateDriver(Driver, H, Follow);
        H.Step(D.Controls, D.SteerRad);
        Hash = HashDouble(Hash, static_cast<double>(H.StateHash()));
    }
    return HashDouble(Hash, static_cast<double>(Farm.Hash()));
}

uint64_t DrawbarHash()
{
    const FVehicleConfig Config = *LoadVehicleConfig(Tests::RepoPath("Content/Simulation/tractor.json")).Config;
    const auto Points = Bench::DrawbarSweep(Config, *Bench::NamedCondition(*FindSoilClass("loam"), "firm"),
                                            {0.05, 0.10, 0.15, 0.20, 0.25, 0.30}, Bench::FBenchOptions{});
    uint64_t Hash = FnvOffsetBasis;
    for (const Bench::FDrawbarPoint& P : Points)
        for (double V : {P.PullN, P.TractiveEfficiency, P.FrontLoadN, P.RearLoadN, P.FrontSinkageM, P.RearSinkageM})
            Hash = HashDouble(Hash, V);
    return Hash;
}
} // namespace

TEST(Determinism, GoldenStateHashes)
{
    const uint64_t F21 = F21Hash(), Drawbar = DrawbarHash();
    EXPECT_EQ(F21, F21Hash());         // run twice: the same bits
    EXPECT_EQ(Drawbar, DrawbarHash());
    const Tests::FGoldenHashes* Golden = Tests::GoldenHashesFor(ACRES_TOOLCHAIN);
    if (!Golden)
        GTEST_SKIP() << "no golden hashes for toolchain " << ACRES_TOOLCHAIN << ": add {\"" << ACRES_TOOLCHAIN
                     << "\", 0x" << std::hex << F21 << "ull, 0x" << Drawbar << "ull} to Tests/GoldenHashes.h";
    EXPECT_EQ(F21, Golden->F21) << std::hex << "f21 scenario: 0x" << F21 << " (toolchain " << ACRES_TOOLCHAIN << ")";
    EXPECT_EQ(Drawbar, Golden->Drawbar) << std::hex << "drawbar sweep: 0x" << Drawbar;
}
