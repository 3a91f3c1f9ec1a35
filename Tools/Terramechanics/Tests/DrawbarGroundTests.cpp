// The drawbar test on every ground (issue 15, point 2): hard surfaces and templates, the options that change the
// vehicle (inflation, ballast, axle loads), the set-pull mode, the slope, the engine options, the labels and file
// names that say what was run, the overlay, and Brixius only where it applies.
#include "DrawbarRun.h"
#include "TestSupport.h"

#include <fmt/core.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace
{
using FRun = Acres::Tests::FToolRun;

// Runs terramechanics in the folder Dir() with ARGS (fixed text of the test); stdout and stderr together.
FRun Tool(const std::string& Args);

std::string Dir()
{
    return Acres::Tests::TestOutDir("ground");
}

FRun Tool(const std::string& Args) { return Acres::Tests::RunTerramechanicsIn(Dir(), Args); }

std::vector<std::string> Fields(const std::string& Line)
{
    std::vector<std::string> F;
    std::stringstream S(Line);
    for (std::string Item; std::getline(S, Item, ',');)
        F.push_back(Item);
    if (!Line.empty() && Line.back() == ',')
        F.emplace_back();
    return F;
}

/// The rows of a drawbar CSV as column -> text.
std::vector<std::map<std::string, std::string>> ReadCsv(const std::string& Path)
{
    std::ifstream In(Path);
    std::string Line;
    while (std::getline(In, Line) && !Line.empty() && Line[0] == '#')
        ; // the '#' lines: version, commit, command
    const std::vector<std::string> Header = Fields(Line);
    std::vector<std::map<std::string, std::string>> Rows;
    while (std::getline(In, Line))
    {
        const std::vector<std::string> F = Fields(Line);
        EXPECT_EQ(F.size(), Header.size()) << Path << ": " << Line;
        std::map<std::string, std::string> Row;
        for (size_t I = 0; I < Header.size() && I < F.size(); ++I)
            Row[Header[I]] = F[I];
        Rows.push_back(Row);
    }
    return Rows;
}

double Num(const std::map<std::string, std::string>& Row, const std::string& Key) { return std::stod(Row.at(Key)); }

/// One drawbar run at one slip into its own CSV; the row.
std::map<std::string, std::string> Point(const std::string& Args, const std::string& Name, double Slip = 0.15)
{
    const std::string Csv = Dir() + "/" + Name + ".csv";
    const FRun R = Tool("drawbar --no-plot --slips " + std::to_string(Slip) + " --csv " + Csv + " " + Args);
    EXPECT_EQ(R.Status, 0) << Args << "\n" << R.Out;
    const auto Rows = ReadCsv(Csv);
    EXPECT_EQ(Rows.size(), 1u) << Args;
    return Rows.empty() ? std::map<std::string, std::string>{} : Rows[0];
}
} // namespace

TEST(DrawbarGround, HardSurfacesRunWithoutBrixius)
{
    // On concrete the pull at 15 % slip is the tyre friction's: mu(0.15) N minus the rolling resistance, far above
    // what the firm loam gives; there is no cone index and no Brixius figure.
    const FRun R = Tool("drawbar --surface concrete --slips 0.05,0.15 --no-plot --csv concrete.csv");
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_NE(R.Out.find("on concrete (hard surface"), std::string::npos) << R.Out;
    EXPECT_NE(R.Out.find("no Brixius figure: hard surface"), std::string::npos) << R.Out;
    const auto Rows = ReadCsv(Dir() + "/concrete.csv");
    ASSERT_EQ(Rows.size(), 2u);
    EXPECT_EQ(Rows[1].at("ground"), "concrete");
    EXPECT_EQ(Num(Rows[1], "cone_index_pa"), 0.0);
    EXPECT_EQ(Num(Rows[1], "brixius_net_traction_ratio"), 0.0);
    EXPECT_NE(Rows[1].at("brixius_outside_range"), "");
    const auto Loam = Point("", "loam_firm");
    EXPECT_GT(Num(Rows[1], "net_traction_ratio"), Num(Loam, "net_traction_ratio"));
    for (const char* S : {"asphalt", "gravel"})
        EXPECT_EQ(Point(std::string("--surface ") + S, S).at("ground"), S);
    // A hard surface with a soil option is refused: the option would have no effect.
    EXPECT_EQ(Tool("drawbar --surface asphalt --theta 0.3 --no-plot").Status, 2);
    EXPECT_EQ(Tool("drawbar --surface asphalt --condition wet --no-plot").Status, 2);
    EXPECT_EQ(Tool("drawbar --surface lava --no-plot").Status, 2);
}

TEST(DrawbarGround, EngineOptionsActOnTheStand)
{
    // -VehicleSurface=concrete is --surface concrete; -VehicleSurface=mud is the mud template on loam;
    // -VehicleSoilClass=clay and -VehicleSoilTexture=coarse choose the class.
    const auto Concrete = Point("", "engine_concrete_ref");
    const auto Engine = Point("-VehicleSurface=concrete", "engine_concrete_a");
    (void)Concrete;
    EXPECT_EQ(Engine.at("ground"), "concrete");
    EXPECT_EQ(Engine.at("net_traction_ratio"), Point("--surface concrete", "engine_concrete_b").at("net_traction_ratio"));
    const auto Mud = Point("-VehicleSurface=mud", "engine_mud");
    EXPECT_EQ(Mud.at("ground"), "mud (loam)");
    EXPECT_LT(Num(Mud, "net_traction_ratio"), Num(Concrete, "net_traction_ratio"));
    EXPECT_EQ(Point("-VehicleSoilClass=clay", "engine_clay").at("class"), "clay");
    EXPECT_EQ(Point("-VehicleSoilTexture=coarse", "engine_coarse").at("class"), "sandy_loam"); // spec: coarse is sandy loam
    EXPECT_EQ(Tool("-VehicleSurface=mapped drawbar --no-plot").Status, 2);
    EXPECT_EQ(Tool("-VehicleSoilClass=clay drawbar --class loam --no-plot").Status, 2);
    EXPECT_EQ(Tool("-VehicleSurface=mud drawbar --surface concrete --no-plot").Status, 2);
}

TEST(DrawbarGround, InflationBallastAndAxleLoadsChangeThePoint)
{
    const auto Base = Point("", "base");
    EXPECT_EQ(Num(Base, "rear_inflation_kpa"), 80.0);
    // 160 kPa: a smaller footprint sinks deeper and pulls less on firm loam.
    const auto High = Point("--inflation-kpa 160", "p160");
    EXPECT_EQ(Num(High, "front_inflation_kpa"), 160.0);
    EXPECT_EQ(Num(High, "rear_inflation_kpa"), 160.0);
    EXPECT_GT(Num(High, "rear_sinkage_m"), Num(Base, "rear_sinkage_m"));
    EXPECT_LT(Num(High, "net_traction_ratio"), Num(Base, "net_traction_ratio"));
    const auto Split = Point("--inflation-kpa 60,120", "p60_120");
    EXPECT_EQ(Num(Split, "front_inflation_kpa"), 60.0);
    EXPECT_EQ(Num(Split, "rear_inflation_kpa"), 120.0);
    EXPECT_EQ(Tool("drawbar --inflation-kpa 10 --no-plot").Status, 2);
    // 1000 kg of ballast: the axle loads sum to the new weight, the pull in newtons rises.
    const auto Ballast = Point("--ballast-kg 1000", "ballast");
    EXPECT_NEAR(Num(Ballast, "mass_kg"), Num(Base, "mass_kg") + 1000.0, 1e-9);
    EXPECT_NEAR(Num(Ballast, "front_load_n") + Num(Ballast, "rear_load_n"), Num(Ballast, "mass_kg") * 9.80665,
                0.002 * Num(Ballast, "mass_kg") * 9.80665);
    EXPECT_GT(Num(Ballast, "pull_n"), Num(Base, "pull_n"));
    // Static axle loads of 25 and 40 kN: the mass is 65 kN / g; at slip 0 (a small pull, the rolling resistance)
    // the loads sum to it and stay within the load transfer of that pull (2 kN) of the static ones.
    const auto Axles = Point("--axle-loads-n 25000,40000", "axles", 0.0);
    EXPECT_NEAR(Num(Axles, "mass_kg"), 65000.0 / 9.80665, 1e-6);
    EXPECT_NEAR((Num(Axles, "front_load_n") + Num(Axles, "rear_load_n")) / 1e3, 65.0, 0.065);
    EXPECT_NEAR(Num(Axles, "front_load_n") / 1e3, 25.0, 2.0);
    EXPECT_NEAR(Num(Axles, "rear_load_n") / 1e3, 40.0, 2.0);
    EXPECT_EQ(Tool("drawbar --axle-loads-n 25000 --no-plot").Status, 2);
    EXPECT_EQ(Tool("drawbar --axle-loads-n 25000,40000 --ballast-kg 100 --no-plot").Status, 2);
}

TEST(DrawbarGround, SlopeTakesTheGradeFromThePull)
{
    // Uphill at 5 % the drawbar gets what the tyres give less the grade: NTR falls by sin(atan 0.05) = 0.0499,
    // within the small change of the tyres' loads (cos 2.9 deg = 0.9988).
    const auto Level = Point("", "level");
    const auto Uphill = Point("--slope-pct 5", "uphill");
    EXPECT_NEAR(Num(Level, "net_traction_ratio") - Num(Uphill, "net_traction_ratio"), std::sin(std::atan(0.05)), 0.005);
    EXPECT_EQ(Num(Uphill, "slope_pct"), 5.0);
}

TEST(DrawbarGround, SetPullMeasuresTheSlipUpToTheMaximumPull)
{
    // Nebraska practice: the pull is set, the slip measured. At 0.3 of the weight the slip is the one the set-slip
    // test needs for that pull (Driveline.SetPullGivesTheSlipOfTheSetSlipTest: 4 .. 8 %); the run goes up to the
    // first pull the tractor cannot hold.
    const std::string Csv = Dir() + "/setpull.csv";
    const FRun R = Tool("drawbar --mode set-pull --gear 3 --pulls 0.3,0.5,0.9,1.5 --no-plot --csv " + Csv);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_NE(R.Out.find("maximum pull"), std::string::npos) << R.Out;
    const auto Rows = ReadCsv(Csv);
    ASSERT_GE(Rows.size(), 2u);
    ASSERT_LT(Rows.size(), 4u) << "1.5 of the weight is beyond any tyre on firm loam";
    EXPECT_EQ(Rows[0].at("mode"), "set-pull");
    EXPECT_NEAR(Num(Rows[0], "net_traction_ratio"), 0.3, 1e-12);
    EXPECT_GT(Num(Rows[0], "rear_slip"), 0.04);
    EXPECT_LT(Num(Rows[0], "rear_slip"), 0.08);
    EXPECT_GT(Num(Rows[1], "rear_slip"), Num(Rows[0], "rear_slip"));
    EXPECT_EQ(Rows[0].at("steady"), "1");
    // Every row says whether it is held; the first pull not held is the last row, with its reason, and "maximum
    // pull held" names the last held one (Docs/TestStand.md, "Held").
    for (size_t I = 0; I + 1 < Rows.size(); ++I)
    {
        EXPECT_EQ(Rows[I].at("held"), "1") << I;
        EXPECT_EQ(Rows[I].at("not_held"), "") << I;
        EXPECT_LE(Num(Rows[I], "rear_slip"), 0.3) << I;
        EXPECT_GE(Num(Rows[I], "speed_result_m_s"), 0.5 * Num(Rows[I], "asked_speed_m_s")) << I;
    }
    EXPECT_EQ(Rows.back().at("held"), "0");
    EXPECT_NE(Rows.back().at("not_held"), "");
    EXPECT_EQ(Rows.back().at("stall_slip"), "0.3");
    const auto& Held = Rows[Rows.size() - 2];
    EXPECT_NE(R.Out.find(fmt::format("maximum pull held: {:.2f} kN", Num(Held, "pull_n") / 1e3)), std::string::npos)
        << R.Out;
    EXPECT_NE(R.Out.find("not held: " + Rows.back().at("not_held")), std::string::npos) << R.Out;
    EXPECT_EQ(Tool("drawbar --mode sideways --no-plot").Status, 2);
    // --stall-slip: set-pull only, 0.01 .. 0.95; 0.15 by default on a hard surface (OECD Code 2).
    EXPECT_EQ(Tool("drawbar --stall-slip 0.2 --no-plot").Status, 2);
    EXPECT_EQ(Tool("drawbar --mode set-pull --stall-slip 0 --no-plot").Status, 2);
    const std::string Hard = Dir() + "/setpull_concrete.csv";
    ASSERT_EQ(Tool("drawbar --mode set-pull --surface concrete --pulls 0.3 --no-plot --csv " + Hard).Status, 0);
    EXPECT_EQ(ReadCsv(Hard).at(0).at("stall_slip"), "0.15");
}

TEST(DrawbarGround, UphillNeverHoldsMorePullThanLevelGround)
{
    // The README's Nebraska example said 3 % uphill held 0.80 of the weight (a stall at 0.970 slip, 0.05 m/s) where
    // level ground held less. A held point has a rear slip of at most 0.3 and half the asked speed, so the grade,
    // which takes sin(atan 0.03) W from the pull, can only lower the maximum.
    double MaxHeld[2] = {0.0, 0.0};
    for (int K = 0; K < 2; ++K)
    {
        const std::string Csv = Dir() + (K ? "/uphill.csv" : "/level.csv");
        const FRun R = Tool(std::string("drawbar --mode set-pull --pulls 0.5:0.8:0.1 --no-plot --csv ") + Csv +
                            (K ? " --slope-pct 3" : ""));
        ASSERT_EQ(R.Status, 0) << R.Out;
        for (const auto& Row : ReadCsv(Csv))
            if (Row.at("held") == "1")
                MaxHeld[K] = std::max(MaxHeld[K], Num(Row, "net_traction_ratio"));
            else
                EXPECT_TRUE(Num(Row, "rear_slip") > 0.3 || Row.at("steady") == "0" ||
                            Num(Row, "speed_result_m_s") < 0.5 * Num(Row, "asked_speed_m_s"))
                    << Row.at("not_held");
    }
    EXPECT_GT(MaxHeld[0], 0.0);
    EXPECT_LE(MaxHeld[1], MaxHeld[0]);
}

TEST(DrawbarGround, RecordsNameTheConfigReadTheRunAndTheCommand)
{
    // The Polaris from another folder's file: the header, the CSV and the JSON name that file, not a polaris.json
    // beside it (the issue: -VehicleConfig=cfg2/pol2.json was recorded as cfg2/polaris.json).
    std::filesystem::create_directories(Dir() + "/cfg2");
    std::filesystem::copy_file(Acres::Tests::RepoPath("Content/Simulation/polaris.json"), Dir() + "/cfg2/pol2.json",
                               std::filesystem::copy_options::overwrite_existing);
    const std::string Csv = Dir() + "/pol2.csv";
    const FRun R = Tool("-VehicleConfig=cfg2/pol2.json drawbar --vehicle polaris --slips 0.1 --no-plot --csv " + Csv);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_NE(R.Out.find("polaris (cfg2/pol2.json)"), std::string::npos) << R.Out;
    EXPECT_EQ(ReadCsv(Csv).at(0).at("config_file"), "cfg2/pol2.json");
    const FRun J = Tool("-VehicleConfig=cfg2/pol2.json drawbar --vehicle polaris --slips 0.1 --no-plot --json --csv " +
                        Csv);
    ASSERT_EQ(J.Status, 0) << J.Out;
    EXPECT_NE(J.Out.find("\"config_file\": \"cfg2/pol2.json\""), std::string::npos) << J.Out;
    EXPECT_NE(J.Out.find("\"held\": 1.0"), std::string::npos) << J.Out; // every point: held, steady, not_held
    EXPECT_NE(J.Out.find("\"steady\": 1.0"), std::string::npos) << J.Out;
    EXPECT_NE(J.Out.find("\"not_held\": \"\""), std::string::npos) << J.Out;
    // The '#' lines: the version, the commit, the command as typed; then a header with no column twice.
    std::ifstream In(Csv);
    std::string Line[4];
    for (std::string& L : Line)
        std::getline(In, L);
    EXPECT_EQ(Line[0].rfind("# version: terramechanics ", 0), 0u) << Line[0];
    EXPECT_EQ(Line[1].rfind("# git commit: ", 0), 0u) << Line[1];
    EXPECT_EQ(Line[2], "# command: terramechanics -VehicleConfig=cfg2/pol2.json drawbar --vehicle polaris --slips 0.1 "
                       "--no-plot --json --csv " + Csv);
    const std::vector<std::string> Header = Fields(Line[3]);
    for (size_t I = 0; I < Header.size(); ++I)
        for (size_t K = I + 1; K < Header.size(); ++K)
            EXPECT_NE(Header[I], Header[K]) << "a column appears twice";
    // The README's short run does not replace the main job's six-point CSV: the default name carries the slips.
    const std::string Short = Dir() + "/out/drawbar_maxxum_loam_firm_slips0.1-0.2.csv";
    std::filesystem::remove(Short);
    const FRun S = Tool("drawbar --slips 0.1,0.2 --json --no-plot");
    ASSERT_EQ(S.Status, 0) << S.Out;
    EXPECT_TRUE(std::filesystem::exists(Short)) << S.Out;
    EXPECT_NE(S.Out.find("out/drawbar_maxxum_loam_firm_slips0.1-0.2.csv"), std::string::npos) << S.Out;
    EXPECT_EQ(Acres::Tools::InputsStem(Acres::Tools::EDrawbarMode::SetSlip,
                                       Acres::Tools::ParseNumberList("0.05:0.30:0.05", "--slips")), "");
    // The other tables' CSVs start with the same lines.
    for (const char* Args : {"soil-state --class loam --theta 0.2 --csv t1.csv", "soil-table --class loam --steps 3 --csv t2.csv",
                             "tyre --class loam --theta 0.25 --load-n 9000 --radius-m 0.8 --width-m 0.5 --inflation-kpa 120 --csv t3.csv",
                             "hard --surface asphalt --csv t4.csv"})
    {
        const FRun T = Tool(Args);
        ASSERT_EQ(T.Status, 0) << Args << "\n" << T.Out;
        const std::string Name = std::string(Args).substr(std::string(Args).size() - 6);
        std::ifstream F(Dir() + "/" + Name);
        std::string First, Second, Third;
        std::getline(F, First), std::getline(F, Second), std::getline(F, Third);
        EXPECT_EQ(First.rfind("# version: terramechanics ", 0), 0u) << Args;
        EXPECT_EQ(Second.rfind("# git commit: ", 0), 0u) << Args;
        EXPECT_EQ(Third, std::string("# command: terramechanics ") + Args);
    }
}

TEST(DrawbarGround, LabelsAndDefaultNamesSayWhatWasRun)
{
    // The default names differ per run condition: --theta and --density no longer overwrite firm loam.
    for (const char* F : {"out/drawbar_maxxum_loam_firm_slips0.1.csv", "out/drawbar_maxxum_loam_firm_theta0.35_slips0.1.csv",
                          "out/drawbar_maxxum_loam_firm_rho1.2_slips0.1.csv", "out/drawbar_maxxum_concrete_slips0.1.csv"})
        std::filesystem::remove(Dir() + "/" + F);
    ASSERT_EQ(Tool("drawbar --slips 0.1 --no-plot").Status, 0);
    ASSERT_EQ(Tool("drawbar --slips 0.1 --no-plot --theta 0.35").Status, 0);
    ASSERT_EQ(Tool("drawbar --slips 0.1 --no-plot --density 1.2").Status, 0);
    ASSERT_EQ(Tool("drawbar --slips 0.1 --no-plot --surface concrete").Status, 0);
    const auto Firm = ReadCsv(Dir() + "/out/drawbar_maxxum_loam_firm_slips0.1.csv");
    const auto Wet = ReadCsv(Dir() + "/out/drawbar_maxxum_loam_firm_theta0.35_slips0.1.csv");
    const auto Loose = ReadCsv(Dir() + "/out/drawbar_maxxum_loam_firm_rho1.2_slips0.1.csv");
    ASSERT_EQ(Firm.size(), 1u);
    ASSERT_EQ(Wet.size(), 1u);
    ASSERT_EQ(Loose.size(), 1u);
    EXPECT_TRUE(std::filesystem::exists(Dir() + "/out/drawbar_maxxum_concrete_slips0.1.csv"));
    EXPECT_EQ(Num(Wet[0], "theta"), 0.35);
    EXPECT_EQ(Num(Loose[0], "density_kg_m3"), 1200.0);
    EXPECT_EQ(Firm[0].at("vehicle"), "maxxum");
    EXPECT_EQ(Firm[0].at("config_file"), "Content/Simulation/tractor.json");
    EXPECT_EQ(Firm[0].at("ground"), "loam firm");
    EXPECT_NEAR(Num(Firm[0], "cone_index_pa") / 1e6, 1.20, 0.005); // firm loam: CI_ref, the D497 reference value
    EXPECT_EQ(Num(Firm[0], "speed_m_s"), 2.0);
    // The header names the config, the pressure, theta and the density.
    const FRun R = Tool("drawbar --slips 0.1 --no-plot --theta 0.35 --inflation-kpa 120 --csv /dev/null");
    EXPECT_NE(R.Out.find("tractor.json"), std::string::npos) << R.Out;
    EXPECT_NE(R.Out.find("theta 0.3500"), std::string::npos) << R.Out;
    EXPECT_NE(R.Out.find("120/120 kPa"), std::string::npos) << R.Out;
}

TEST(DrawbarGround, BrixiusIsMarkedOutsideItsRangeForTheUtv)
{
    const FRun R = Tool("drawbar --vehicle polaris --slips 0.1,0.2 --no-plot --csv polaris.csv");
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_NE(R.Out.find("Brixius: outside its range"), std::string::npos) << R.Out;
    EXPECT_NE(R.Out.find("not a check of the model"), std::string::npos) << R.Out;
    const auto Rows = ReadCsv(Dir() + "/polaris.csv");
    ASSERT_EQ(Rows.size(), 2u);
    EXPECT_NE(Rows[0].at("brixius_outside_range").find("diameter"), std::string::npos);
    // The Maxxum on soil is in range.
    EXPECT_EQ(Point("", "maxxum_in_range").at("brixius_outside_range"), "");
}

TEST(DrawbarGround, OverlayPlotsSeveralRunsOnOneChart)
{
    ASSERT_EQ(Tool("drawbar --slips 0.05,0.15,0.25 --no-plot --csv o80.csv").Status, 0);
    ASSERT_EQ(Tool("drawbar --slips 0.05,0.15 --inflation-kpa 160 --no-plot --csv o160.csv").Status, 0);
    std::filesystem::remove(Dir() + "/overlay.png");
    const FRun R = Tool("drawbar --overlay o80.csv,o160.csv --plot overlay.png");
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_GT(std::filesystem::file_size(Dir() + "/overlay.png"), 5000u);
    std::ifstream Data(Dir() + "/overlay.png.dat");
    std::string Line;
    int Rows = 0;
    while (std::getline(Data, Line))
        Rows += Line[0] != '#';
    EXPECT_EQ(Rows, 3); // the longer run's points; the shorter run's third is missing ('?')
    EXPECT_EQ(Tool("drawbar --overlay nothere.csv --plot x.png").Status, 2);
    EXPECT_EQ(Tool("drawbar --overlay o80.csv").Status, 2);
}
