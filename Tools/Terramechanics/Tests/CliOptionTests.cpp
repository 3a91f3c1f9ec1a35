// Tests of the command line's shared vocabulary: --version, the spec's engine options on every subcommand (each
// takes effect or is refused), a Polaris configuration on its own, and the parametric calibration study.
#include "TestSupport.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

namespace
{
using Acres::Tests::FTempDir;
using Acres::Tests::FToolRun;
using Acres::Tests::RepoPath;
using Acres::Tests::RunTerramechanics;

std::string ReadFile(const std::string& Path)
{
    std::ifstream In(Path);
    std::stringstream S;
    S << In.rdbuf();
    return S.str();
}

nlohmann::json JsonOf(const FToolRun& R)
{
    EXPECT_EQ(R.Status, 0) << R.Out;
    return nlohmann::json::parse(R.Out, nullptr, false);
}
} // namespace

TEST(CliVocabulary, VersionNamesTheProjectVersionAndTheCommit)
{
    const FToolRun R = RunTerramechanics("--version");
    EXPECT_EQ(R.Status, 0) << R.Out;
    // "terramechanics 0.13.0 (commit 0123abcd4567)", "-dirty" for a changed tree, "unknown" outside git.
    // (checked by hand: GCC 12 warns inside <regex> under the sanitizers, and the warnings are errors)
    const std::string Prefix = std::string("terramechanics ") + ACRES_PROJECT_VERSION + " (commit ";
    ASSERT_EQ(R.Out.rfind(Prefix, 0), 0u) << R.Out;
    const std::string Commit = R.Out.substr(Prefix.size(), R.Out.find(')') - Prefix.size());
    const std::string Hex = Commit.substr(0, Commit.find('-'));
    const bool bHex = Hex.size() == 12 && Hex.find_first_not_of("0123456789abcdef") == std::string::npos;
    EXPECT_TRUE((bHex && (Commit.size() == 12 || Commit.substr(12) == "-dirty")) || Commit == "unknown") << R.Out;
}

TEST(CliVocabulary, EverySubcommandHelpListsTheEngineOptions)
{
    for (const char* Sub : {"soil-state", "soil-table", "tyre", "hard", "drawbar", "drive", "calibrate"})
    {
        const FToolRun R = RunTerramechanics(std::string(Sub) + " --help");
        EXPECT_EQ(R.Status, 0) << Sub;
        for (const char* Option : {"-VehicleConfig=PATH", "-VehicleSoilClass=NAME", "-VehicleSurface=NAME",
                                   "-VehicleSoilTexture=NAME"})
            EXPECT_NE(R.Out.find(Option), std::string::npos) << Sub << " " << Option;
    }
}

TEST(CliVocabulary, SoilClassEngineOptionNamesTheClassOfSoilState)
{
    const nlohmann::json ByOption = JsonOf(RunTerramechanics("soil-state -VehicleSoilClass=clay --theta 0.3 --json"));
    const nlohmann::json ByClass = JsonOf(RunTerramechanics("soil-state --class clay --theta 0.3 --json"));
    const nlohmann::json Silt = JsonOf(RunTerramechanics("soil-state --class silt_loam --theta 0.3 --json"));
    EXPECT_EQ(ByOption.dump(), ByClass.dump());
    EXPECT_NE(ByOption.dump(), Silt.dump());
    // The texture group fine is silty clay loam (spec, SoilLibraryClassAt).
    EXPECT_EQ(JsonOf(RunTerramechanics("soil-state -VehicleSoilTexture=fine --theta 0.3 --json")).dump(),
              JsonOf(RunTerramechanics("soil-state --class silty_clay_loam --theta 0.3 --json")).dump());
}

TEST(CliVocabulary, EngineOptionsWithoutMeaningAreRefused)
{
    struct FCase
    {
        const char* Args;
        const char* Message;
    };
    for (const FCase& C : {
             FCase{"soil-state --class clay --theta 0.3 -VehicleConfig=x.json", "does not use"},
             FCase{"soil-state --class clay --theta 0.3 -VehicleSurface=mud", "does not use"},
             FCase{"soil-table --class clay -VehicleSurface=asphalt", "does not use"},
             FCase{"soil-state -VehicleSoilClass=auto --theta 0.3", "no map position"},
             FCase{"soil-state --class clay -VehicleSoilClass=sand --theta 0.3", "give one"},
             FCase{"hard --surface asphalt -VehicleSoilClass=clay", "does not use"},
             FCase{"hard --surface asphalt -VehicleSurface=concrete", "disagree"},
             FCase{"tyre --class clay --theta 0.3 --load-n 10000 --radius-m 0.9 --width-m 0.6 --inflation-kpa 80 "
                   "-VehicleConfig=x.json", "only with --vehicle"},
             FCase{"calibrate -VehicleSurface=mud", "does not use"},
         })
    {
        const FToolRun R = RunTerramechanics(C.Args);
        EXPECT_EQ(R.Status, 2) << C.Args << "\n" << R.Out;
        EXPECT_NE(R.Out.find(C.Message), std::string::npos) << C.Args << "\n" << R.Out;
    }
}

TEST(CliVocabulary, SurfaceEngineOptionNamesTheSurfaceOfHard)
{
    EXPECT_EQ(JsonOf(RunTerramechanics("hard -VehicleSurface=concrete --json")).dump(),
              JsonOf(RunTerramechanics("hard --surface concrete --json")).dump());
    EXPECT_NE(JsonOf(RunTerramechanics("hard -VehicleSurface=concrete --json")).dump(),
              JsonOf(RunTerramechanics("hard --surface asphalt --json")).dump());
}

TEST(CliVocabulary, APolarisConfigurationCanBeGivenOnItsOwn)
{
    FTempDir Dir("acres-polaris-alone");
    // The shipped polaris.json with another rear radius, alone in a folder: the soil and the surfaces come from
    // the shipped tractor.json.
    nlohmann::json P = nlohmann::json::parse(ReadFile(RepoPath("Content/Simulation/polaris.json")));
    P["vehicle"]["rear_radius_m"] = 0.36;
    std::ofstream(Dir / "my_utv.json") << P.dump(2);
    const nlohmann::json J = JsonOf(RunTerramechanics("tyre --vehicle polaris --axle rear --class silt_loam "
                                                      "--theta 0.2242 --load-n 3000 --json -VehicleConfig=" +
                                                      (Dir / "my_utv.json")));
    const nlohmann::json Shipped = JsonOf(RunTerramechanics("tyre --vehicle polaris --axle rear --class silt_loam "
                                                            "--theta 0.2242 --load-n 3000 --json"));
    EXPECT_NE(J.dump(), Shipped.dump()); // the given file took effect
    // A tractor.json without a polaris.json beside it: the message names the full path it looked for.
    std::filesystem::copy_file(RepoPath("Content/Simulation/tractor.json"), Dir / "tractor.json");
    const FToolRun R = RunTerramechanics("tyre --vehicle polaris --axle rear --class silt_loam --theta 0.2242 "
                                         "--load-n 3000 -VehicleConfig=" + (Dir / "tractor.json"));
    EXPECT_EQ(R.Status, 2) << R.Out;
    EXPECT_NE(R.Out.find((Dir.Path / "polaris.json").string() + ": cannot open"), std::string::npos) << R.Out;
}

// One state and one pull keep the study short (about a second); the criterion decides the exit status.
TEST(CliCalibrate, ReportFollowsItsNumbersAndTheCriterionSetsTheExit)
{
    FTempDir Dir("acres-calibrate");
    const std::string Common = "calibrate --states field_capacity --pulls-kn 8 --table-pull-kn 8 --run-s 10 "
                               "--average-s 5 --loads-kn 17.12,33 --json --out " + Dir.Path.string();
    const FToolRun Pass = RunTerramechanics(Common + " --criterion-pp 50");
    ASSERT_EQ(Pass.Status, 0) << Pass.Out;
    const std::string Json = Pass.Out.substr(Pass.Out.find('{'));
    const nlohmann::json J = nlohmann::json::parse(Json);
    const double DiffPp = J["max_rear_slip_difference_pp"].get<double>();
    EXPECT_TRUE(std::isfinite(DiffPp));
    EXPECT_EQ(J["class"], "silt_loam"); // F21's soil unit
    const std::string Md = ReadFile(Dir / "soil_weather_results.md");
    EXPECT_NE(Md.find("so the study **passes**"), std::string::npos) << Md;
    EXPECT_NE(Md.find("--criterion-pp 50"), std::string::npos) << "the report records the command";
    EXPECT_NE(Md.find("80 kPa"), std::string::npos) << "the shipped rear inflation";
    const std::string Csv = ReadFile(Dir / "soil_weather_results.csv");
    EXPECT_EQ(Csv.rfind("# version: terramechanics ", 0), 0u) << Csv; // the '#' lines of every CSV (CsvPreamble)
    EXPECT_NE(Csv.find("# git commit: "), std::string::npos) << Csv;
    EXPECT_NE(Csv.find("config: Content/Simulation/tractor.json"), std::string::npos) << "the file read";
    EXPECT_NE(Csv.find("# command: terramechanics calibrate"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(Dir / "slip_vs_pull_game_stand.png"));

    // A criterion below the measured difference fails the study: exit 1, and the report says so.
    const FToolRun Fail = RunTerramechanics(Common + " --criterion-pp " + std::to_string(0.5 * DiffPp + 1e-9));
    EXPECT_EQ(Fail.Status, 1) << Fail.Out;
    EXPECT_NE(ReadFile(Dir / "soil_weather_results.md").find("so the study **fails**"), std::string::npos);
}

TEST(CliCalibrate, TheReportNamesTheConfiguredTyre)
{
    FTempDir Dir("acres-calibrate-160");
    nlohmann::json T = nlohmann::json::parse(ReadFile(RepoPath("Content/Simulation/tractor.json")));
    T["vehicle"]["rear_inflation_kpa"] = 160.0;
    std::ofstream(Dir / "tractor160.json") << T.dump(2);
    const FToolRun R = RunTerramechanics("calibrate --states field_capacity --pulls-kn 8 --table-pull-kn 8 --run-s 10 "
                                         "--average-s 5 --loads-kn 17.12 --criterion-pp 50 --out " +
                                         (Dir / "out") + " -VehicleConfig=" + (Dir / "tractor160.json"));
    ASSERT_EQ(R.Status, 0) << R.Out;
    const std::string Md = ReadFile(Dir / "out/soil_weather_results.md");
    EXPECT_NE(Md.find("160 kPa"), std::string::npos) << Md;
    EXPECT_EQ(Md.find("80 kPa"), std::string::npos) << Md;
    EXPECT_NE(Md.find("tractor160.json"), std::string::npos);
}

TEST(CliCalibrate, WithoutTableTheReportTakesThePullNearestTwelve)
{
    // --pulls-kn 8,17 without --table-pull-kn: the table is at 8 kN (|8 - 12| < |17 - 12|), not an error.
    FTempDir Dir("acres-calibrate-table");
    const FToolRun R = RunTerramechanics("calibrate --states field_capacity --pulls-kn 8,17 --run-s 10 --average-s 5 "
                                         "--loads-kn 17.12 --criterion-pp 50 --out " + (Dir / "out"));
    ASSERT_EQ(R.Status, 0) << R.Out;
    const std::string Md = ReadFile(Dir / "out/soil_weather_results.md");
    EXPECT_NE(Md.find("## Results at a pull of 8 kN"), std::string::npos) << Md;
}

TEST(CliCalibrate, BadStudiesAreRefusedWithTheRange)
{
    for (const char* Args : {"calibrate --states muddy", "calibrate --pulls-kn 4,8 --table-pull-kn 12",
                             "calibrate --field F77", "calibrate --run-s nan", "calibrate --criterion-pp -1",
                             "calibrate --average-s 30"})
    {
        const FToolRun R = RunTerramechanics(Args);
        EXPECT_EQ(R.Status, 2) << Args << "\n" << R.Out;
    }
}
