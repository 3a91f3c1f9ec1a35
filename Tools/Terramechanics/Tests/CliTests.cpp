// Tests of the terramechanics command line: the answers and the exit status of bad input. The tool runs in a
// temporary directory of this test run, and every file a test names lies there: the tests write nothing else.
#include "TestSupport.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
using FRun = Acres::Tests::FToolRun;

// The temporary directory of this run (the system's, one per process), made on first use.
const std::string& TempDir()
{
    static const std::string Dir = [] {
        const std::filesystem::path P =
            std::filesystem::temp_directory_path() / ("acres-cli-tests-" + std::to_string(::getpid()));
        std::filesystem::create_directories(P);
        return P.string();
    }();
    return Dir;
}

// Runs terramechanics with ARGS in TempDir() (its default outputs under out/ land there); stdout and stderr together.
FRun RunTool(const std::string& Args) { return Acres::Tests::RunTerramechanicsIn(TempDir(), Args); }

// The same as a real process of the built tool (posix_spawn, no shell): the exit status a shell sees, the files it
// leaves. The few tests that call it cover what the in-process runs cannot: main(), its exit, its file handles.
FRun RunToolProcess(const std::string& Args) { return Acres::Tests::RunTerramechanicsProcess(Args, TempDir()); }

nlohmann::json Json(const FRun& R)
{
    EXPECT_EQ(R.Status, 0) << R.Out;
    return nlohmann::json::parse(R.Out);
}
} // namespace

TEST(Cli, SoilStateJsonOfTheWorkedExample)
{
    const nlohmann::json J = Json(RunTool("soil-state --class silt_loam --theta 0.2242 --json"));
    for (const char* Key :
         {"theta", "se", "density", "suction_pa", "suction_stress_pa", "cohesion_pa", "friction_deg", "c_d_pa", "c_u_pa",
          "f_u", "bearing_ratio", "kc", "kphi", "bekker_n", "cone_index_pa", "rubber_friction", "rubber_adhesion_pa",
          "metal_friction_deg", "metal_adhesion_pa", "bulldozing_share", "k_soil_m", "looseness", "density_position",
          "field_capacity_theta", "wilting_theta"})
        EXPECT_TRUE(J.contains(Key)) << Key;
    EXPECT_NEAR(J["se"].get<double>(), 0.433, 0.0005);
    EXPECT_NEAR(J["kc"].get<double>(), 25.4e3, 50.0);     // N/m^(n+1)
    EXPECT_NEAR(J["kphi"].get<double>(), 5086e3, 500.0);  // N/m^(n+2)
    EXPECT_NEAR(J["density"].get<double>(), 1450.0, 1e-9); // kg/m^3 (SI)
    EXPECT_NEAR(J["cone_index_pa"].get<double>(), 2.26e6, 0.005e6);
}

TEST(Cli, SoilStateBySaturationAndDensity)
{
    const nlohmann::json J = Json(RunTool("soil-state --class silt_loam --se 0.5 --density 1.45 --json"));
    EXPECT_NEAR(J["theta"].get<double>(), 0.249, 0.0005);
    EXPECT_NEAR(J["cohesion_pa"].get<double>(), 14.1e3, 50.0);
    const FRun Table = RunTool("soil-state --class loam --theta 0.2");
    EXPECT_EQ(Table.Status, 0);
    EXPECT_NE(Table.Out.find("cone index CI"), std::string::npos);
    EXPECT_NE(Table.Out.find("MPa"), std::string::npos);
}

TEST(Cli, SoilTableRunsFromWiltingToSaturation)
{
    const FRun R = RunTool("soil-table --class silt_loam");
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_NE(R.Out.find("0.1018"), std::string::npos) << R.Out; // first row: the wilting point
    EXPECT_NE(R.Out.find("0.4302"), std::string::npos) << R.Out; // last row: theta_s at 1.45 Mg/m^3
}

TEST(Cli, BadSoilInputExitsWithStatus2)
{
    const FRun Unknown = RunToolProcess("soil-state --class peat --theta 0.2");
    EXPECT_EQ(Unknown.Status, 2);
    EXPECT_NE(Unknown.Out.find("sand, loamy_sand, sandy_loam, loam, silt_loam, silty_clay_loam, clay"), std::string::npos)
        << Unknown.Out;
    const FRun Nan = RunToolProcess("soil-state --class loam --theta nan");
    EXPECT_EQ(Nan.Status, 2);
    EXPECT_NE(Nan.Out.find("theta"), std::string::npos);
    const FRun Negative = RunTool("soil-state --class loam --theta -0.1");
    EXPECT_EQ(Negative.Status, 2) << Negative.Out;
    const FRun Density = RunTool("soil-state --class loam --theta 0.2 --density -1.2");
    EXPECT_EQ(Density.Status, 2) << Density.Out;
    EXPECT_NE(Density.Out.find("density"), std::string::npos);
    const FRun NoWater = RunTool("soil-state --class loam");
    EXPECT_EQ(NoWater.Status, 2);
    const FRun NotANumber = RunTool("soil-state --class loam --theta abc");
    EXPECT_EQ(NotANumber.Status, 2);
    const FRun Both = RunTool("soil-state --class loam --theta 0.2 --se 0.5");
    EXPECT_EQ(Both.Status, 2);
}

TEST(Cli, TyreJsonOfTheWorkedExample)
{
    const nlohmann::json J =
        Json(RunTool("tyre --class silt_loam --theta 0.2242 --load-n 17120 --vehicle maxxum --axle rear --json"));
    for (const char* Key :
         {"mode", "rigid_sinkage_m", "rigid_pressure_pa", "sinkage_m", "slip_sinkage_m", "wheel_depth_m", "flat_length_m",
          "deflection_m", "contact_length_m", "contact_area_m2", "pressure_pa", "compaction_resistance_n",
          "bulldozing_resistance_n", "lug_embedding", "shear_capacity_n", "grip_ratio", "rolling_coefficient",
          "vertical_rate_n_m", "hard_deflection_m", "density", "cone_index_pa", "traction_slips", "traction_ratios",
          "brixius_mobility_number", "brixius_net_traction_ratios"})
        EXPECT_TRUE(J.contains(Key)) << Key;
    EXPECT_EQ(J["mode"], 1);
    EXPECT_NEAR(J["rigid_pressure_pa"].get<double>(), 186e3, 500.0);
    EXPECT_NEAR(J["traction_ratios"][1].get<double>(), 0.505, 0.001);
    EXPECT_NEAR(J["brixius_net_traction_ratios"][2].get<double>(), 0.579, 0.0005);
    EXPECT_NEAR(J["vertical_rate_n_m"].get<double>(), 341e3, 500.0);
    // The same tyre given by its dimensions.
    const nlohmann::json D = Json(RunTool(
        "tyre --class silt_loam --theta 0.2242 --load-n 17120 --radius-m 0.9051 --width-m 0.65 --inflation-kpa 80 --json"));
    EXPECT_DOUBLE_EQ(D["shear_capacity_n"].get<double>(), J["shear_capacity_n"].get<double>());
}

TEST(Cli, TyreSecondPassWithRutOption)
{
    // --rut-m: the soil is at the compacted density (clarifications: 1.306 Mg/m^3, 189 N).
    const nlohmann::json J = Json(RunTool("tyre --class silt_loam --theta 0.3757 --density 1.25 --load-n 17120 "
                                          "--vehicle maxxum --axle rear --slip-lag 0.1 --rut-m 0.025714 --json"));
    EXPECT_NEAR(J["density"].get<double>(), 1306.0, 0.5);
    EXPECT_NEAR(J["compaction_resistance_n"].get<double>() + J["bulldozing_resistance_n"].get<double>(), 189.0, 0.5);
}

TEST(Cli, HardSurfaceCurve)
{
    const nlohmann::json J = Json(RunTool("hard --surface asphalt --wetness 1 --load-n 10000 --json"));
    EXPECT_NEAR(J["friction"].get<double>(), 0.635, 0.0005);
    EXPECT_NEAR(J["curve"][8]["force_n"].get<double>() / (0.635294 * 10000.0), std::tanh(1.8), 1e-5); // slip 0.2
    EXPECT_EQ(RunTool("hard --surface ice --load-n 1000").Status, 2);
}

TEST(Cli, BadTyreInputExitsWithStatus2)
{
    const std::string Base = "tyre --class silt_loam --theta 0.2 ";
    const FRun Neg = RunTool(Base + "--load-n -10 --vehicle maxxum --axle rear");
    EXPECT_EQ(Neg.Status, 2);
    EXPECT_NE(Neg.Out.find(">= 0 N"), std::string::npos) << Neg.Out;
    const FRun Radius = RunTool(Base + "--load-n 1000 --radius-m 0 --width-m 0.5 --inflation-kpa 80");
    EXPECT_EQ(Radius.Status, 2);
    EXPECT_NE(Radius.Out.find("radius_m"), std::string::npos) << Radius.Out;
    const FRun Width = RunTool(Base + "--load-n 1000 --radius-m 0.8 --width-m 0 --inflation-kpa 80");
    EXPECT_EQ(Width.Status, 2);
    EXPECT_NE(Width.Out.find("width_m"), std::string::npos) << Width.Out;
    const FRun Inflation = RunTool(Base + "--load-n 1000 --radius-m 0.8 --width-m 0.5 --inflation-kpa -20");
    EXPECT_EQ(Inflation.Status, 2);
    EXPECT_NE(Inflation.Out.find("--inflation-kpa = -20: must be a finite number in 20 .. 1000 kPa"), std::string::npos) << Inflation.Out;
    EXPECT_EQ(RunTool(Base + "--load-n 1000 --vehicle tractor9").Status, 2);
    EXPECT_EQ(RunTool("-VehicleConfig=/nonexistent.json " + Base + "--load-n 1000 --vehicle maxxum").Status, 2);
}

TEST(Cli, DrawbarMainJobWritesTableCsvAndPlot)
{
    const std::string Dir = TempDir();
    const FRun R = RunTool("drawbar --slips 0.1,0.2 --csv " + Dir + "/d.csv --plot " + Dir + "/d.png");
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_NE(R.Out.find("[2/2]"), std::string::npos) << R.Out; // progress
    EXPECT_NE(R.Out.find("maximum distance to Brixius"), std::string::npos);
    std::ifstream Csv(Dir + "/d.csv");
    std::string Header;
    while (std::getline(Csv, Header) && Header.rfind("#", 0) == 0)
        ; // the '#' lines: version, commit, command
    EXPECT_EQ(Header.rfind("slip,pull_n,net_traction_ratio,tractive_efficiency,brixius_net_traction_ratio,front_load_n,"
                           "rear_load_n,front_sinkage_m,rear_sinkage_m",
                           0),
              0u)
        << Header;
    int Rows = 0;
    for (std::string Line; std::getline(Csv, Line);)
        ++Rows;
    EXPECT_EQ(Rows, 2);
    EXPECT_TRUE(std::filesystem::exists(Dir + "/d.png"));
    EXPECT_GT(std::filesystem::file_size(Dir + "/d.png"), 5000u);
}

TEST(Cli, DrawbarPolarisAndBadInput)
{
    EXPECT_EQ(RunTool("drawbar --vehicle polaris --slips 0.2 --no-plot --csv /dev/null").Status, 0);
    EXPECT_EQ(RunTool("drawbar --condition boggy --no-plot").Status, 2);
    EXPECT_EQ(RunTool("drawbar --slips 0.3:0.1 --no-plot").Status, 2);
    EXPECT_EQ(RunTool("-VehicleSoilClass=peat drawbar --no-plot").Status, 2);
    // A malformed configuration stops with the file, the key and the range.
    const std::string Dir = TempDir();
    std::filesystem::create_directories(Dir);
    std::ifstream In(std::string(ACRES_SOURCE_DIR) + "/Content/Simulation/tractor.json");
    nlohmann::json J = nlohmann::json::parse(In);
    J["vehicle"]["rear_inflation_kpa"] = 2000;
    std::ofstream(Dir + "/bad.json") << J.dump();
    const FRun Bad = RunTool("-VehicleConfig=" + Dir + "/bad.json drawbar --no-plot");
    EXPECT_EQ(Bad.Status, 2);
    EXPECT_NE(Bad.Out.find("bad.json: vehicle.rear_inflation_kpa = 2000: must be in 0 .. 1000 kPa"), std::string::npos)
        << Bad.Out;
    std::ofstream(Dir + "/broken.json") << "{ \"vehicle\": ";
    const FRun Broken = RunTool("-VehicleConfig=" + Dir + "/broken.json drawbar --no-plot");
    EXPECT_EQ(Broken.Status, 2);
    EXPECT_NE(Broken.Out.find("broken.json: not valid JSON"), std::string::npos) << Broken.Out;
}

TEST(Cli, DriveScenarioF21WritesTheSessionLogAndTheRutMap)
{
    const std::string Dir = TempDir();
    std::filesystem::create_directories(Dir);
    const FRun R = RunToolProcess("drive --scenario f21 --max-time 25 --log " + Dir + "/s.csv --rut-map " + Dir +
                                  "/r.png --save-farm-state " + Dir + "/farm.sav");
    ASSERT_EQ(R.Status, 0) << R.Out;
    std::ifstream Csv(Dir + "/s.csv");
    std::string Header;
    ASSERT_TRUE(Acres::Tests::ReadCsvHeader(Csv, Header));
    for (const char* Column : {"time_s", "wheel", "surface_index", "soil_class", "theta", "se", "cone_index_pa",
                               "sinkage_m", "rut_m", "load_n", "slip", "fx_n", "fy_n"})
        EXPECT_NE(Header.find(Column), std::string::npos) << Column;
    std::string Line;
    std::set<std::string> Wheels;
    int Rows = 0;
    while (std::getline(Csv, Line))
    {
        ++Rows;
        Wheels.insert(Line.substr(Line.find(',') + 1, 2));
    }
    EXPECT_EQ(Wheels, (std::set<std::string>{"FL", "FR", "RL", "RR"}));
    EXPECT_NEAR(Rows, 4 * 25 * 10, 4); // the default --log-hz 10
    EXPECT_GT(std::filesystem::file_size(Dir + "/r.png"), 5000u);
    // The saved state loads back; a corrupt one is refused with exit status 2.
    const std::string Quiet = " --max-time 1 --log " + Dir + "/s2.csv --rut-map " + Dir + "/r2.png";
    EXPECT_EQ(RunToolProcess("drive --farm-state " + Dir + "/farm.sav" + Quiet).Status, 0);
    std::ofstream(Dir + "/bad.sav") << "ACRESFRM but nothing after it";
    const FRun Bad = RunToolProcess("drive --farm-state " + Dir + "/bad.sav" + Quiet);
    EXPECT_EQ(Bad.Status, 2);
    EXPECT_NE(Bad.Out.find("bad.sav"), std::string::npos) << Bad.Out;
    const FRun Ice = RunTool("drive --surface ice" + Quiet);
    EXPECT_EQ(Ice.Status, 2);
    EXPECT_NE(Ice.Out.find("valid: mapped, asphalt"), std::string::npos) << Ice.Out;
    EXPECT_EQ(RunTool("-VehicleSurface=lava drive" + Quiet).Status, 2);
    EXPECT_EQ(RunTool("drive --scenario moon" + Quiet).Status, 2);
    EXPECT_EQ(RunTool("-VehicleSurface=gravel drive" + Quiet).Status, 0);
}

TEST(Cli, DriveStepPathsPrintTheSameStateHash)
{
    // --step reference and --step fast: the last line of stdout is the whole state's hash, the same for both, on F21,
    // in rain and with the Polaris; a bad --step is refused with exit status 2.
    const std::string Quiet = " --max-time 4 --log " + TempDir() + "/h.csv --rut-map " + TempDir() + "/h.png";
    auto LastLine = [](const std::string& Out) {
        const size_t End = Out.find_last_not_of('\n');
        const size_t Start = Out.rfind('\n', End);
        return Out.substr(Start == std::string::npos ? 0 : Start + 1, End - (Start == std::string::npos ? 0 : Start + 1) + 1);
    };
    for (const std::string Case : {"", " --rain-mm-h 30", " --vehicle polaris"})
    {
        const FRun Fast = RunTool("drive --scenario f21 --step fast" + Case + Quiet);
        const FRun Reference = RunTool("drive --scenario f21 --step reference" + Case + Quiet);
        ASSERT_EQ(Fast.Status, 0) << Fast.Out;
        ASSERT_EQ(Reference.Status, 0) << Reference.Out;
        const std::string A = LastLine(Fast.Out), B = LastLine(Reference.Out);
        EXPECT_EQ(A.rfind("state hash 0x", 0), 0u) << A;
        EXPECT_EQ(A.size(), std::string("state hash 0x").size() + 16) << A;
        EXPECT_EQ(A, B) << Case;
    }
    const FRun Bad = RunTool("drive --step slow" + Quiet);
    EXPECT_EQ(Bad.Status, 2);
    EXPECT_NE(Bad.Out.find("valid: fast, reference"), std::string::npos) << Bad.Out;
}
