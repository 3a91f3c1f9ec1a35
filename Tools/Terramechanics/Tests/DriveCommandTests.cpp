// Tests of `terramechanics drive` (issue 15): every option changes the output as Docs/Outputs.md says, or is refused
// with a message. Each test runs the tool in its own temporary folder and writes nothing elsewhere.
#include "TestSupport.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;

struct FRun
{
    int Status = -1;
    std::string Out, Err;
};

// A temporary folder of the test, removed at the end.
struct FTempDir
{
    fs::path Path;
    FTempDir()
    {
        const auto* Info = ::testing::UnitTest::GetInstance()->current_test_info();
        Path = fs::temp_directory_path() /
               ("acres_drive_" + std::to_string(::getpid()) + "_" + std::string(Info ? Info->name() : "test"));
        fs::remove_all(Path);
        fs::create_directories(Path);
    }
    ~FTempDir() { fs::remove_all(Path); }
    std::string operator/(const std::string& Name) const { return (Path / Name).string(); }
};

std::string ReadAll(const std::string& Path)
{
    std::ifstream In(Path, std::ios::binary);
    std::ostringstream S;
    S << In.rdbuf();
    return S.str();
}

// Runs terramechanics ARGS in Dir (so that default outputs land there); stdout and stderr apart.
FRun Drive(const FTempDir& Dir, const std::string& Args)
{
    const std::string Err = Dir / "stderr.txt";
    const Acres::Tests::FToolRun Run =
        Acres::Tests::RunToolInProcess(Args, Dir.Path.string(), Acres::Tests::EStderr::File, Err);
    FRun R;
    R.Status = Run.Status;
    R.Out = Run.Out;
    R.Err = ReadAll(Err);
    return R;
}

nlohmann::json Json(const FRun& R)
{
    EXPECT_EQ(R.Status, 0) << R.Out << R.Err;
    try
    {
        return nlohmann::json::parse(R.Out);
    }
    catch (const std::exception& E)
    {
        ADD_FAILURE() << E.what() << "\n" << R.Out << R.Err;
        return {};
    }
}

// One column of the session log, by name.
std::vector<std::string> Column(const std::string& Csv, const std::string& Name)
{
    std::istringstream In(ReadAll(Csv));
    std::string Line;
    Acres::Tests::ReadCsvHeader(In, Line);
    std::vector<std::string> Header;
    {
        std::istringstream H(Line);
        std::string Cell;
        while (std::getline(H, Cell, ','))
            Header.push_back(Cell);
    }
    const size_t Index = static_cast<size_t>(std::find(Header.begin(), Header.end(), Name) - Header.begin());
    std::vector<std::string> Values;
    while (std::getline(In, Line))
    {
        std::istringstream L(Line);
        std::string Cell;
        for (size_t I = 0; std::getline(L, Cell, ','); ++I)
            if (I == Index)
                Values.push_back(Cell);
    }
    return Values;
}

double MeanOf(const std::vector<std::string>& Values)
{
    double Sum = 0;
    for (const std::string& V : Values)
        Sum += std::stod(V);
    return Values.empty() ? NAN : Sum / static_cast<double>(Values.size());
}

// A straight route across F21 (20 .. 400 m east, 420 .. 800 m north).
std::string StraightRoute(const FTempDir& Dir, double LengthM = 200.0)
{
    const std::string Path = Dir / "straight.csv";
    std::ofstream(Path) << "x,y\n60,610\n" << 60 + LengthM << ",610\n";
    return Path;
}

const std::string Fast = " --no-rut-map --no-log ";
} // namespace

TEST(DriveCommand, SpeedAndGearChangeTheDrive)
{
    FTempDir Dir;
    // The default: the config's driveline.gear (4) holds 2 m/s.
    const nlohmann::json Base = Json(Drive(Dir, "drive --max-time 30 --json --csv a.csv --no-rut-map"));
    EXPECT_EQ(Base["gear"], 4);
    EXPECT_NEAR(Base["mean_speed_m_s"].get<double>(), 2.0, 0.05);
    // --speed 4: gear 8 chosen (gear 4 holds 2.08 m/s), the drive at 4.0 m/s.
    const FRun Four = Drive(Dir, "drive --max-time 30 --json --csv b.csv --no-rut-map --speed 4");
    const nlohmann::json J4 = Json(Four);
    EXPECT_EQ(J4["gear"], 8);
    EXPECT_NEAR(J4["mean_speed_m_s"].get<double>(), 4.0, 0.05);
    EXPECT_NE(Four.Err.find("driveline.gear = 4"), std::string::npos) << Four.Err; // the note on stderr
    // --gear 6 at 2 m/s: another gear, another log.
    const nlohmann::json J6 = Json(Drive(Dir, "drive --max-time 30 --json --csv c.csv --no-rut-map --gear 6"));
    EXPECT_EQ(J6["gear"], 6);
    EXPECT_NEAR(J6["mean_speed_m_s"].get<double>(), 2.0, 0.05);
    EXPECT_NE(ReadAll(Dir / "a.csv"), ReadAll(Dir / "c.csv"));
    EXPECT_NE(ReadAll(Dir / "a.csv"), ReadAll(Dir / "b.csv"));
    // --gear auto, and a gear that cannot reach the speed is refused with the gear that can.
    EXPECT_EQ(Json(Drive(Dir, "drive --max-time 3 --json" + Fast + "--gear auto --speed 6"))["gear"], 10);
    const FRun Slow = Drive(Dir, "drive --max-time 3" + Fast + "--gear 3 --speed 6");
    EXPECT_EQ(Slow.Status, 2);
    EXPECT_NE(Slow.Err.find("--gear 3 holds up to"), std::string::npos) << Slow.Err;
    EXPECT_NE(Slow.Err.find("gear 10"), std::string::npos) << Slow.Err;
    EXPECT_EQ(Drive(Dir, "drive --max-time 3" + Fast + "--gear 12").Status, 2);
    EXPECT_EQ(Drive(Dir, "drive --max-time 3" + Fast + "--gear fast").Status, 2);
    EXPECT_EQ(Drive(Dir, "drive --max-time 3" + Fast + "--speed 40").Status, 2);
    const FRun Cvt = Drive(Dir, "drive --vehicle polaris --max-time 3" + Fast + "--gear 3");
    EXPECT_EQ(Cvt.Status, 2);
    EXPECT_NE(Cvt.Err.find("CVT"), std::string::npos) << Cvt.Err;
}

TEST(DriveCommand, RouteAtSixMetresPerSecondDrivesAtSix)
{
    // The issue: `--route R --speed 6` drove at 2.3 m/s while the header said 6.0.
    FTempDir Dir;
    const FRun R = Drive(Dir, "drive --route " + StraightRoute(Dir, 250) + " --speed 6 --json" + Fast);
    const nlohmann::json J = Json(R);
    EXPECT_NEAR(J["mean_speed_m_s"].get<double>(), 6.0, 0.05);
    EXPECT_EQ(J["status"], "done");
    EXPECT_LT(J["end_error_m"].get<double>(), 2.0);
    EXPECT_NE(R.Err.find("at 6.0 m/s in gear 10"), std::string::npos) << R.Err;
}

TEST(DriveCommand, DrivelineGearOfTheConfigTakesEffect)
{
    FTempDir Dir;
    nlohmann::json C = nlohmann::json::parse(ReadAll(Acres::Tests::RepoPath("Content/Simulation/tractor.json")));
    C["driveline"]["gear"] = 6;
    std::ofstream(Dir / "tractor.json") << C.dump(2);
    const FRun R = Drive(Dir, "-VehicleConfig=tractor.json drive --max-time 20 --json --csv g6.csv --no-rut-map");
    const nlohmann::json J = Json(R);
    EXPECT_EQ(J["gear"], 6);
    EXPECT_NE(R.Err.find("gear 6 (driveline.gear of tractor.json)"), std::string::npos) << R.Err;
    const nlohmann::json Base = Json(Drive(Dir, "drive --max-time 20 --json --csv g4.csv --no-rut-map"));
    EXPECT_EQ(Base["gear"], 4);
    EXPECT_NE(ReadAll(Dir / "g6.csv"), ReadAll(Dir / "g4.csv"));
}

TEST(DriveCommand, ConflictingOptionsAreRefused)
{
    FTempDir Dir;
    const std::string Route = StraightRoute(Dir);
    const FRun Both = Drive(Dir, "drive --route " + Route + " --scenario f21" + Fast);
    EXPECT_EQ(Both.Status, 2);
    EXPECT_NE(Both.Err.find("--route and --scenario"), std::string::npos) << Both.Err;
    std::ofstream(Dir / "farm.sav") << "anything";
    const FRun NoFarm = Drive(Dir, "drive --no-farm --farm-state farm.sav" + Fast);
    EXPECT_EQ(NoFarm.Status, 2);
    EXPECT_NE(NoFarm.Err.find("--no-farm with --farm-state"), std::string::npos) << NoFarm.Err;
    for (const char* Other : {"--theta 0.3", "--till", "--condition wet", "--rain-before-h 1", "--farm-map water"})
        EXPECT_EQ(Drive(Dir, std::string("drive --no-farm ") + Other + Fast).Status, 2) << Other;
    EXPECT_EQ(Drive(Dir, "drive --no-log --csv x.csv --no-rut-map").Status, 2);
    EXPECT_EQ(Drive(Dir, "drive --no-rut-map --plot x.png --no-log").Status, 2);
    EXPECT_FALSE(fs::exists(Dir / "out"));
}

TEST(DriveCommand, EngineOptionsActOnTheDrive)
{
    FTempDir Dir;
    // -VehicleSurface=mud: every wheel on the mud template (index 5 of tractor.json), selection 5.
    ASSERT_EQ(Drive(Dir, "-VehicleSurface=mud drive --max-time 2 --no-rut-map --csv mud.csv").Status, 0);
    for (const std::string& S : Column(Dir / "mud.csv", "selection"))
        EXPECT_EQ(S, "5");
    ASSERT_EQ(Drive(Dir, "-VehicleSurface=concrete drive --max-time 2 --no-rut-map --csv concrete.csv").Status, 0);
    for (const std::string& S : Column(Dir / "concrete.csv", "soil_class"))
        EXPECT_EQ(S, "hard");
    // -VehicleSoilClass=clay: the class under the wheels; the default F21 is silt loam.
    ASSERT_EQ(Drive(Dir, "drive --max-time 2 --no-rut-map --csv base.csv").Status, 0);
    EXPECT_EQ(Column(Dir / "base.csv", "soil_class").front(), "silt_loam");
    ASSERT_EQ(Drive(Dir, "-VehicleSoilClass=clay drive --max-time 2 --no-rut-map --csv clay.csv").Status, 0);
    for (const std::string& S : Column(Dir / "clay.csv", "soil_class"))
        EXPECT_EQ(S, "clay");
    // -VehicleSoilTexture=coarse: the class follows the texture (spec, SoilClassFromTexture): not silt loam.
    ASSERT_EQ(Drive(Dir, "-VehicleSoilTexture=coarse drive --max-time 2 --no-rut-map --csv coarse.csv").Status, 0);
    EXPECT_NE(Column(Dir / "coarse.csv", "soil_class").front(), "silt_loam");
    EXPECT_EQ(Drive(Dir, "-VehicleSoilTexture=gritty drive" + Fast).Status, 2);
    EXPECT_EQ(Drive(Dir, "-VehicleSoilClass=granite drive" + Fast).Status, 2);
}

TEST(DriveCommand, FieldStateOptions)
{
    FTempDir Dir;
    const std::string Args = " --max-time 12 --no-rut-map --json --csv ";
    Json(Drive(Dir, "drive" + Args + "base.csv"));
    const double Base = MeanOf(Column(Dir / "base.csv", "theta"));
    EXPECT_NEAR(Base, 0.2242, 0.002); // the scenario's state of F21
    // --theta 0.30 sets the field's water content.
    Json(Drive(Dir, "drive --theta 0.30" + Args + "theta.csv"));
    EXPECT_NEAR(MeanOf(Column(Dir / "theta.csv", "theta")), 0.30, 0.002);
    const FRun High = Drive(Dir, "drive --theta 0.9" + Fast);
    EXPECT_EQ(High.Status, 2);
    EXPECT_NE(High.Err.find("silt_loam"), std::string::npos) << High.Err;
    // --condition wet: S_e 0.85 at the firm density, wetter than the scenario's 0.2242.
    const FRun Wet = Drive(Dir, "drive --condition wet" + Args + "wet.csv");
    Json(Wet);
    EXPECT_GT(MeanOf(Column(Dir / "wet.csv", "theta")), 0.33);
    EXPECT_NE(Wet.Err.find(", wet"), std::string::npos) << Wet.Err;
    EXPECT_EQ(Drive(Dir, "drive --condition compacted" + Fast).Status, 2);
    EXPECT_EQ(Drive(Dir, "drive --condition soggy" + Fast).Status, 2);
    // --rain-before-h 3: wetter ground at the start.
    Json(Drive(Dir, "drive --rain-before-h 3 --rain-before-mm-h 10" + Args + "rain.csv"));
    EXPECT_GT(MeanOf(Column(Dir / "rain.csv", "theta")), Base + 0.01);
    // --drawbar-n 25000: the pull of an implement raises the slip of the rear wheels.
    const nlohmann::json Free = Json(Drive(Dir, "drive --max-time 20 --json" + Fast));
    const nlohmann::json Pull = Json(Drive(Dir, "drive --max-time 20 --json --drawbar-n 25000" + Fast));
    EXPECT_GT(Pull["wheels"][2]["slip"].get<double>(), Free["wheels"][2]["slip"].get<double>() + 0.03);
}

TEST(DriveCommand, TillRemovesTheRutsOfTheTrack)
{
    // The implement works 1 m behind the hitch: the ruts it passed over are gone, those between the rear wheels
    // and the implement at the end remain (about 3 m of the 40 m driven).
    FTempDir Dir;
    auto RutSumCm = [&](const std::string& Dat) {
        std::istringstream In(ReadAll(Dat));
        std::string Line;
        double Sum = 0;
        while (std::getline(In, Line))
        {
            double X = 0, Y = 0, Rut = 0;
            if (!Line.empty() && Line[0] != '#' && std::istringstream(Line) >> X >> Y >> Rut)
                Sum += Rut;
        }
        return Sum;
    };
    ASSERT_EQ(Drive(Dir, "drive --max-time 20 --no-log --plot ruts.png").Status, 0);
    ASSERT_EQ(Drive(Dir, "drive --max-time 20 --no-log --plot tilled.png --till").Status, 0);
    EXPECT_GT(RutSumCm(Dir / "ruts.png.dat"), 100.0);
    EXPECT_LT(RutSumCm(Dir / "tilled.png.dat"), 0.2 * RutSumCm(Dir / "ruts.png.dat"));
    EXPECT_EQ(Drive(Dir, "drive --till-width-m 3" + Fast).Status, 2); // a width without --till
}

TEST(DriveCommand, LogAndMapOutputs)
{
    FTempDir Dir;
    // --log-hz 2: 2 rows per second per wheel; the default is 10.
    ASSERT_EQ(Drive(Dir, "drive --max-time 10 --log-hz 2 --csv two.csv --no-rut-map").Status, 0);
    EXPECT_NEAR(static_cast<double>(Column(Dir / "two.csv", "wheel").size()), 4 * 2 * 10, 4);
    ASSERT_EQ(Drive(Dir, "drive --max-time 10 --csv ten.csv --no-rut-map").Status, 0);
    EXPECT_NEAR(static_cast<double>(Column(Dir / "ten.csv", "wheel").size()), 4 * 10 * 10, 4);
    EXPECT_EQ(Drive(Dir, "drive --log-hz 500" + Fast).Status, 2);
    // --no-log and --no-rut-map: nothing written (the defaults go to out/).
    ASSERT_EQ(Drive(Dir, "drive --max-time 2 --no-log --no-rut-map").Status, 0);
    EXPECT_FALSE(fs::exists(Dir / "out"));
    ASSERT_EQ(Drive(Dir, "drive --max-time 2").Status, 0);
    EXPECT_TRUE(fs::exists(Dir / "out/drive_f21_maxxum_session.csv"));
    EXPECT_TRUE(fs::exists(Dir / "out/drive_f21_maxxum_ruts.png"));
    // The default names carry what identifies the run (issue 23): the README's drives never overwrite each other.
    ASSERT_EQ(Drive(Dir, "drive --max-time 1 --no-rut-map --step reference --drawbar-n 5000").Status, 0);
    EXPECT_TRUE(fs::exists(Dir / "out/drive_f21_maxxum_reference_5kN_session.csv"));
    // The rut map: fixed colour scale, equal aspect, a title with the vehicle and the conditions.
    ASSERT_EQ(Drive(Dir, "drive --max-time 20 --no-log --plot r.png --rut-scale-cm 6 --theta 0.28").Status, 0);
    const std::string Script = ReadAll(Dir / "r.png.gp");
    EXPECT_NE(Script.find("set cbrange [0:6]"), std::string::npos) << Script;
    EXPECT_NE(Script.find("set size ratio -1"), std::string::npos) << Script;
    EXPECT_NE(Script.find("maxxum on f21, 2.0 m/s, silt_loam theta 0.280"), std::string::npos) << Script;
    EXPECT_GT(fs::file_size(Dir / "r.png"), 5000u);
    EXPECT_EQ(Drive(Dir, "drive --rut-scale-cm 0" + Fast).Status, 2);
}

TEST(DriveCommand, FarmMapsOfEachKind)
{
    FTempDir Dir;
    struct FKind
    {
        const char* Name;
        double Lo, Hi;
    };
    for (const FKind K : {FKind{"water", 0.15, 0.45}, FKind{"density", 1.0, 1.8}, FKind{"cone-index", 0.0, 5.0},
                          FKind{"ruts", 0.0, 30.0}})
    {
        const std::string Png = Dir / (std::string(K.Name) + ".png");
        const FRun R = Drive(Dir, "drive --max-time 15 --no-log --no-rut-map --farm-map " + std::string(K.Name) +
                                      " --farm-map-plot " + Png);
        ASSERT_EQ(R.Status, 0) << R.Out << R.Err;
        EXPECT_GT(fs::file_size(Png), 5000u) << K.Name;
        // Every value on soil lies in the kind's physical range (hard ground is written below the colour scale).
        std::istringstream In(ReadAll(Png + ".dat"));
        std::string Line;
        int Soil = 0;
        while (std::getline(In, Line))
        {
            double X = 0, Y = 0, V = 0;
            if (Line.empty() || Line[0] == '#' || !(std::istringstream(Line) >> X >> Y >> V))
                continue;
            if (V >= K.Lo - 1e-9)
            {
                ++Soil;
                EXPECT_LE(V, K.Hi) << K.Name << " " << Line;
            }
        }
        EXPECT_GT(Soil, 100) << K.Name;
    }
    EXPECT_EQ(Drive(Dir, "drive --farm-map moisture" + Fast).Status, 2);
}

TEST(DriveCommand, ShortDrivePrintsNoTableOfZeros)
{
    FTempDir Dir;
    const FRun R = Drive(Dir, "drive --max-time 4" + Fast);
    ASSERT_EQ(R.Status, 0) << R.Err;
    EXPECT_NE(R.Out.find("no means"), std::string::npos) << R.Out;
    EXPECT_EQ(R.Out.find("0.0000"), std::string::npos) << R.Out;
    EXPECT_NE(R.Out.find("stopped by --max-time 4 s"), std::string::npos) << R.Out;
}

TEST(DriveCommand, StepAsAFractionAndTheHelp)
{
    FTempDir Dir;
    const FRun R = Drive(Dir, "drive --max-time 2 --dt 1/240 --csv s.csv --log-hz 240 --no-rut-map");
    ASSERT_EQ(R.Status, 0) << R.Err;
    EXPECT_NE(R.Out.find("dt 0.00417 s"), std::string::npos) << R.Out;
    EXPECT_NEAR(static_cast<double>(Column(Dir / "s.csv", "wheel").size()), 4 * 240 * 2, 8);
    EXPECT_EQ(Drive(Dir, "drive --dt 1/0" + Fast).Status, 2);
    EXPECT_EQ(Drive(Dir, "drive --dt 1/10" + Fast).Status, 2);
    const FRun Help = Drive(Dir, "drive --help");
    EXPECT_EQ(Help.Status, 0);
    EXPECT_NE(Help.Out.find("-VehicleConfig="), std::string::npos) << Help.Out;
    EXPECT_NE(Help.Out.find("tractor.json"), std::string::npos) << Help.Out;
    EXPECT_NE(Help.Out.find("Docs/Outputs.md"), std::string::npos) << Help.Out;
}

TEST(DriveCommand, RoutesThatCannotBeDrivenEndWithAnError)
{
    FTempDir Dir;
    std::ofstream(Dir / "outside.csv") << "60,610\n2500,610\n";
    const FRun Outside = Drive(Dir, "drive --route outside.csv" + Fast);
    EXPECT_EQ(Outside.Status, 2);
    EXPECT_NE(Outside.Err.find("outside.csv: point 2 (2500, 610) is outside the map"), std::string::npos)
        << Outside.Err;
    // A pull the Maxxum cannot move: stuck, exit status 1, with where and when.
    const FRun Stuck = Drive(Dir, "drive --route " + StraightRoute(Dir) + " --drawbar-n 150000" + Fast);
    EXPECT_EQ(Stuck.Status, 1);
    EXPECT_NE(Stuck.Err.find("stuck"), std::string::npos) << Stuck.Err;
    // Passes 1 m apart, far tighter than the turning circle: bulb turns are planned in the headland.
    std::ofstream(Dir / "hairpin.csv") << "60,610\n70,610\n70,611\n60,611\n";
    const FRun Hairpin = Drive(Dir, "drive --route hairpin.csv --json" + Fast);
    EXPECT_EQ(Hairpin.Status, 0) << Hairpin.Out << Hairpin.Err;
    EXPECT_NE(Hairpin.Err.find("1 headland turn planned"), std::string::npos) << Hairpin.Err;
    EXPECT_EQ(Json(Hairpin).value("status", ""), "done") << Hairpin.Out;
    // A turn that needs the ground beyond the map's edge is refused before the drive, with the reason.
    std::ofstream(Dir / "edge.csv") << "40,610\n2,610\n40,610\n";
    const FRun Edge = Drive(Dir, "drive --route edge.csv" + Fast);
    EXPECT_EQ(Edge.Status, 2) << Edge.Out << Edge.Err;
    EXPECT_NE(Edge.Err.find("headland turn"), std::string::npos) << Edge.Err;
}

TEST(DriveCommand, RainBeforeTheDrivePrintsItsProgress)
{
    // Issue 23: --rain-before-h 240 ran for about 49 s without a word; each tenth of the rain is reported.
    FTempDir Dir;
    const FRun R = Drive(Dir, "drive --rain-before-h 1 --max-time 0.1" + Fast);
    EXPECT_EQ(R.Status, 0) << R.Err;
    EXPECT_NE(R.Err.find("rain before the drive: 0.5 of 1 h (50 %)"), std::string::npos) << R.Err;
    EXPECT_NE(R.Err.find("rain before the drive: 1 of 1 h (100 %)"), std::string::npos) << R.Err;
}
