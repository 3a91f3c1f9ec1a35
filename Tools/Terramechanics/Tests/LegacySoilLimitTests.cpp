// Issue 17, defects 1 and 4: the legacy soil model takes the sinkage limit z_max of soil.max_sinkage_m (and the
// Polaris's own 0.2 m) as the soil library does, and the session log names the legacy soil "legacy", not "hard".
#include "AcresWheelGround.h"
#include "TestSupport.h"
#include "VehicleBench.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <string>
#include <sys/wait.h>

using namespace Acres;
using namespace Acres::Bench;

namespace
{
const FVehicleConfig& Maxxum() { return Acres::Tests::ShippedTractor(); }

// The wheel depth of the left rear wheel after 4 s at 10 % slip on the stand, with the ground the selection gives:
// the ground sample is built by GroundUnderWheel (the path of the game), then the stand runs on that soil.
double StandSinkageM(const FVehicleConfig& Config, bool bLegacy)
{
    FSoilCondition S;
    if (bLegacy)
    {
        S.Model = EGroundModel::LegacySoil;
        S.Legacy = Config.Soil.Legacy;
        S.Theta = 0.245;
    }
    else
        S = *NamedCondition(*FindSoilClass("silt_loam"), "fc");
    const FDrawbarPoint P = RunSetSlip(Config, S, 0.10, FBenchOptions{}, 4.0);
    return P.RearSinkageM;
}
} // namespace

TEST(LegacySinkageLimit, BothModelsTakeSoilMaxSinkage)
{
    // Issue 17: with soil.max_sinkage_m = 0.002 the soil library sank 0.20 cm and the legacy model 3.2 cm.
    FVehicleConfig Limited = Maxxum();
    Limited.Soil.MaxSinkageM = 0.002;
    FVehicleConfig Legacy = Limited;
    Legacy.Soil.bHasClass = false;
    EXPECT_NEAR(StandSinkageM(Limited, false) * 100.0, 0.20, 1e-9);
    EXPECT_NEAR(StandSinkageM(Legacy, true) * 100.0, 0.20, 1e-9);
    // Without the limit the legacy soil sinks more than 2 mm (so the limit is what holds it).
    FVehicleConfig Free = Maxxum();
    Free.Soil.bHasClass = false;
    EXPECT_GT(StandSinkageM(Free, true), 0.01);
    // The law itself: z = min((p / k)^(1/n), z_max).
    const FLegacySoilParams P;
    EXPECT_DOUBLE_EQ(SoilContact(P, 0.245, 17120.0, 0.9051, 0.65, 0.0, 0.002).SinkageM, 0.002);
    EXPECT_GT(SoilContact(P, 0.245, 17120.0, 0.9051, 0.65, 0.0, 0.35).SinkageM, 0.002);
    EXPECT_DOUBLE_EQ(SoilContact(P, 0.245, 17120.0, 0.9051, 0.65, 0.0, NAN).SinkageM, 0.0);
}

TEST(LegacySinkageLimit, PolarisLimitOfTwentyCentimetresAppliesToTheLegacySoil)
{
    // Spec, "Shared Use by the Polaris": its sinkage limit is 0.2 m, for both soil models. The ground of a Polaris
    // wheel on legacy soil carries its limit, and SoilContact holds the sinkage to it on a soil soft enough to sink
    // deeper.
    FVehicleConfig Polaris = *LoadVehicleConfig(Tests::RepoPath("Content/Simulation/polaris.json"), &Maxxum()).Config;
    Polaris.Soil.bHasClass = false;
    ASSERT_DOUBLE_EQ(Polaris.MaxSinkageM(), 0.2);
    const FMapFiles NoMap;
    const FGroundContext Ctx = MakeGroundContext(Polaris, NoMap, nullptr, nullptr, FGroundOptions{});
    const FWheelGround G = GroundUnderWheel(Ctx, 10.0, 10.0, 10.0, 10.0, Polaris.MaxSinkageM());
    ASSERT_EQ(G.Sample.Model, EGroundModel::LegacySoil);
    EXPECT_DOUBLE_EQ(G.Sample.MaxSinkageM, 0.2);
    FLegacySoilParams Soft = Polaris.Soil.Legacy;
    Soft.BekkerKphi = 2e4;
    Soft.BekkerKc = 0.0;
    const FLegacyContact C = SoilContact(Soft, 0.43, 20000.0, 0.33, 0.25, 0.0, G.Sample.MaxSinkageM);
    EXPECT_DOUBLE_EQ(C.SinkageM, 0.2);
    EXPECT_GT(SoilContact(Soft, 0.43, 20000.0, 0.33, 0.25, 0.0, 0.35).SinkageM, 0.2);
}

namespace
{
using FRun = Acres::Tests::FToolRun;
FRun RunTool(const std::string& Args) { return Acres::Tests::RunTerramechanics(Args); }

// The soil_class column (the 7th) of every row of a session log.
std::set<std::string> SoilColumn(const std::string& Csv)
{
    std::ifstream In(Csv);
    std::string Line;
    Acres::Tests::ReadCsvHeader(In, Line);
    std::set<std::string> Out;
    while (std::getline(In, Line))
    {
        size_t At = 0;
        for (int K = 0; K < 6 && At != std::string::npos; ++K)
            At = Line.find(',', At + 1);
        if (At == std::string::npos)
            continue;
        Out.insert(Line.substr(At + 1, Line.find(',', At + 1) - At - 1));
    }
    return Out;
}
} // namespace

TEST(SessionLog, LegacySoilIsLabelledLegacyAndHardGroundHard)
{
    const std::string Dir = Acres::Tests::TestOutDir("LegacySoilLimitTests");
    std::filesystem::create_directories(Dir);
    FVehicleConfig Legacy = Maxxum();
    Legacy.Soil.bHasClass = false;
    std::ofstream(Dir + "/legacy.json") << VehicleConfigJson(Legacy, false);
    const std::string Quiet = " --max-time 2 --log " + Dir + "/legacy.csv --rut-map " + Dir + "/legacy.png";
    FRun R = RunTool("-VehicleConfig=" + Dir + "/legacy.json drive" + Quiet);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(SoilColumn(Dir + "/legacy.csv"), std::set<std::string>{"legacy"});
    // A hard surface is "hard", the soil library its class.
    R = RunTool("-VehicleConfig=" + Dir + "/legacy.json -VehicleSurface=asphalt drive" + Quiet);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(SoilColumn(Dir + "/legacy.csv"), std::set<std::string>{"hard"});
    R = RunTool("drive" + Quiet);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(SoilColumn(Dir + "/legacy.csv"), std::set<std::string>{"silt_loam"});
}
