// Hostile input and faults (issue 18, and points 7 and 8 of issue 15): no command runs from a path, a title or a
// file name; no input crashes a tool; no save is lost or replaced by one that cannot be loaded; no output prints
// NaN or infinity. The tool is run here without a shell (fork and exec with an argument vector), so that the
// hostile strings reach it exactly as written.
#include "AcresConfig.h"
#include "AcresFarmRuntime.h"
#include "AcresFileIO.h"
#include "AcresJson.h"
#include "AcresSurfaceMap.h"
#include "AcresWheelGround.h"
#include "DriveHost.h"
#include "Plot.h"
#include "TestSupport.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <utime.h>
#include <vector>

using namespace Acres;
namespace fs = std::filesystem;

namespace
{
struct FRun
{
    int Status = -1;
    std::string Out; // stdout and stderr
};

// Runs terramechanics with Args in the folder Cwd, without a shell; PathEnv replaces PATH when given.
FRun RunArgv(const std::vector<std::string>& Args, const std::string& Cwd, const char* PathEnv = nullptr)
{
    int Pipe[2];
    FRun R;
    if (::pipe(Pipe) != 0)
        return R;
    const pid_t Child = ::fork();
    if (Child == 0)
    {
        ::dup2(Pipe[1], 1);
        ::dup2(Pipe[1], 2);
        ::close(Pipe[0]);
        ::close(Pipe[1]);
        if (::chdir(Cwd.c_str()) != 0)
            ::_exit(126);
        if (PathEnv)
            ::setenv("PATH", PathEnv, 1);
        std::vector<std::string> Storage = {TERRAMECHANICS_BIN};
        Storage.insert(Storage.end(), Args.begin(), Args.end());
        std::vector<char*> Argv;
        for (std::string& S : Storage)
            Argv.push_back(S.data());
        Argv.push_back(nullptr);
        ::execv(Argv[0], Argv.data());
        ::_exit(127);
    }
    ::close(Pipe[1]);
    char Buffer[4096];
    ssize_t N = 0;
    while ((N = ::read(Pipe[0], Buffer, sizeof Buffer)) > 0)
        R.Out.append(Buffer, static_cast<size_t>(N));
    ::close(Pipe[0]);
    int Raw = 0;
    ::waitpid(Child, &Raw, 0);
    R.Status = WIFEXITED(Raw) ? WEXITSTATUS(Raw) : 128 + WTERMSIG(Raw);
    return R;
}

std::string TempDir(const std::string& Name)
{
    const fs::path Dir = fs::temp_directory_path() / ("acres_hostile_" + Name + "_" + std::to_string(::getpid()));
    fs::remove_all(Dir);
    fs::create_directories(Dir);
    return Dir.string();
}

std::string ReadAll(const std::string& Path)
{
    std::ifstream In(Path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(In), {});
}

bool IsWholePng(const std::string& Path)
{
    const std::string B = ReadAll(Path);
    static const char End[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', char(0xae), 0x42, 0x60, char(0x82)};
    return B.size() > 100 && B.compare(0, 4, "\x89PNG") == 0 && B.compare(B.size() - 12, 12, std::string(End, 12)) == 0;
}

bool NoNanOrInf(const std::string& Out)
{
    std::string L = Out;
    for (char& C : L)
        C = static_cast<char>(std::tolower(static_cast<unsigned char>(C)));
    for (const char* Bad : {"nan", "inf"})
        for (size_t At = L.find(Bad); At != std::string::npos; At = L.find(Bad, At + 1))
        {
            // whole words only ("infinite" and "information" are words of the messages)
            const bool bStart = At == 0 || !std::isalpha(static_cast<unsigned char>(L[At - 1]));
            const bool bEnd = At + 3 >= L.size() || !std::isalpha(static_cast<unsigned char>(L[At + 3])) ||
                              L.compare(At, 8, "infinity") == 0;
            if (bStart && bEnd)
                return false;
        }
    return true;
}

// The shipped tractor.json as JSON, to be altered.
nlohmann::ordered_json Tractor()
{
    return nlohmann::ordered_json::parse(ReadAll(Tests::RepoPath("Content/Simulation/tractor.json")));
}

std::string ConfigErrors(const std::string& Text)
{
    const FConfigResult R = ParseVehicleConfig(Text, "tractor.json");
    EXPECT_FALSE(R.Config) << "accepted: " << Text.substr(0, 200);
    return R.ErrorText();
}

// A small farm of silt loam: 8 x 8 cells of 4 m from the origin.
FAcresFarmRuntime SmallFarm(double MaxRutDepthM = MaxRutDepthM)
{
    FFarmLayout L;
    L.Width = 8;
    L.Height = 8;
    L.MaxRutDepthM = MaxRutDepthM;
    const FSoilClass* Silt = FindSoilClass("silt_loam");
    L.ClassAt = [Silt](double, double) { return Silt; };
    FAcresFarmRuntime Farm;
    std::string Error;
    EXPECT_TRUE(Farm.Init(L, Error)) << Error;
    return Farm;
}

std::string Deep(int Levels, const std::string& Inner)
{
    return std::string(static_cast<size_t>(Levels), '[') + Inner + std::string(static_cast<size_t>(Levels), ']');
}
} // namespace

// ---- No shell, no gnuplot injection (issue 18 items 1 and 2; issue 15 point 8) ---------------------------------

TEST(HostilePlot, QuotesForGnuplotAndRefusesControlCharacters)
{
    EXPECT_EQ(*Tools::GnuplotQuote("a'b"), "'a''b'");
    EXPECT_EQ(*Tools::GnuplotQuote("x`y`$(z)\"\\;"), "'x`y`$(z)\"\\;'"); // single quotes: no substitution at all
    EXPECT_FALSE(Tools::GnuplotQuote("n.png\nsystem(\"touch X\")\n#"));
    EXPECT_FALSE(Tools::GnuplotQuote(std::string("a\0b", 3)));
    EXPECT_FALSE(Tools::GnuplotQuote("a\rb"));
    EXPECT_EQ(Tools::GnuplotQuoteText("t\nu'"), "'t u'''");
}

TEST(HostilePlot, HostilePathAndTitleGiveAPngAndRunNothing)
{
    if (!Tools::HaveGnuplot())
        GTEST_SKIP() << "gnuplot-nox is not installed";
    const std::string Dir = TempDir("plot");
    // No '/' in it (it names a file): the commands would run in the working directory, which is Dir here.
    const std::string Evil = "p'\"`touch B`$(touch D);touch S; '";
    const std::string Cwd = fs::current_path().string();
    fs::current_path(Dir);
    std::ofstream(Dir + "/data.dat") << "# x y\n0 0\n1 1\n2 4\n";
    Tools::FPlot P;
    P.Title = Evil + " system(\"touch " + Dir + "/T\")";
    P.XLabel = Evil;
    P.YLabel = "`touch " + Dir + "/Y`";
    P.DataPath = Dir + "/data.dat";
    P.Series = {{Evil, 1, 2, "linespoints", "x1y1", ""}};
    const std::string Png = Dir + "/" + Evil + ".png";
    std::string Error;
    ASSERT_TRUE(Tools::RenderPlot(P, Png, Error)) << Error;
    EXPECT_TRUE(IsWholePng(Png));
    for (const char* F : {"B", "D", "S", "T", "Y"})
        EXPECT_FALSE(fs::exists(Dir + "/" + F)) << F << " was created: a command ran";
    // A path that starts with '-' is not taken for a gnuplot option (-e COMMANDS).
    const bool bDash = Tools::RenderPlot(P, "-e system('touch E').png", Error);
    fs::current_path(Cwd);
    EXPECT_TRUE(bDash) << Error;
    EXPECT_FALSE(fs::exists(Dir + "/E"));
    fs::remove_all(Dir);
}

TEST(HostilePlot, NewlineInAPlotPathIsRefused)
{
    const std::string Dir = TempDir("newline");
    Tools::FPlot P;
    P.DataPath = Dir + "/d.dat";
    P.Series = {{"x", 1, 2, "lines", "x1y1", ""}};
    std::string Error;
    EXPECT_FALSE(Tools::RenderPlot(P, Dir + "/n.png\nsystem(\"touch " + Dir + "/X\")\n#", Error));
    EXPECT_NE(Error.find("control character"), std::string::npos) << Error;
    EXPECT_FALSE(fs::exists(Dir + "/X"));
    fs::remove_all(Dir);
}

TEST(HostileCli, DrawbarPlotPathWithShellAndGnuplotInjectionRunsNothing)
{
    const std::string Dir = TempDir("drawbar");
    // issue 18, item 1: the quote broke out of popen's shell string.
    const FRun R = RunArgv({"drawbar", "--slips", "0.1,0.2", "--csv", "d.csv", "--plot", "x'; touch P; '.png"}, Dir);
    EXPECT_EQ(R.Status, 0) << R.Out;
    EXPECT_FALSE(fs::exists(Dir + "/P")) << R.Out;
    if (Tools::HaveGnuplot())
    {
        EXPECT_TRUE(IsWholePng(Dir + "/x'; touch P; '.png")) << R.Out;
    }
    // item 2: a newline starts a new gnuplot command without any quote.
    const FRun N = RunArgv({"drawbar", "--slips", "0.1", "--csv", "d.csv", "--plot", "n.png\nsystem(\"touch X\")\n#"}, Dir);
    EXPECT_EQ(N.Status, 2) << N.Out;
    EXPECT_NE(N.Out.find("control character"), std::string::npos) << N.Out;
    EXPECT_FALSE(fs::exists(Dir + "/X"));
    fs::remove_all(Dir);
}

TEST(HostileCli, RouteFileNameInTheTitleAndRutMapPathRunNothing)
{
    const std::string Dir = TempDir("route");
    const std::string Route = "r'.system(\"touch X\").'";
    std::ofstream(Dir + "/" + Route) << "x,y\n1008,1210\n1060,1210\n";
    const FRun R = RunArgv({"drive", "--route", Route, "--max-time", "1", "--log", "log.csv", "--rut-map",
                            "z'; touch P; '.png"},
                           Dir);
    EXPECT_EQ(R.Status, 0) << R.Out;
    EXPECT_FALSE(fs::exists(Dir + "/X")) << R.Out;
    EXPECT_FALSE(fs::exists(Dir + "/P")) << R.Out;
    if (Tools::HaveGnuplot())
    {
        EXPECT_TRUE(IsWholePng(Dir + "/z'; touch P; '.png")) << R.Out;
    }
    fs::remove_all(Dir);
}

TEST(HostileCli, CalibrateOutFolderThatGnuplotCannotTakeIsRefusedBeforeTheRun)
{
    const std::string Dir = TempDir("calibrate");
    const FRun R = RunArgv({"calibrate", "--out", "c\nsystem(\"touch X\")\n#"}, Dir);
    EXPECT_EQ(R.Status, 2) << R.Out;
    EXPECT_NE(R.Out.find("control character"), std::string::npos) << R.Out;
    EXPECT_FALSE(fs::exists(Dir + "/X"));
    // The quote of "c'; touch P; '" goes into the plot command of calibrate through GnuplotQuote (checked above).
    fs::remove_all(Dir);
}

TEST(HostileCli, WithoutGnuplotTheCsvIsWrittenWithAWarning)
{
    const std::string Dir = TempDir("nognuplot");
    const FRun R = RunArgv({"drawbar", "--slips", "0.1", "--csv", "d.csv"}, Dir, "/nonexistent");
    EXPECT_EQ(R.Status, 0) << R.Out;
    EXPECT_NE(R.Out.find("warning: gnuplot not found"), std::string::npos) << R.Out;
    EXPECT_TRUE(fs::exists(Dir + "/d.csv"));
    // A plot asked for by name is an error.
    const FRun Named = RunArgv({"drawbar", "--slips", "0.1", "--csv", "d.csv", "--plot", "p.png"}, Dir, "/nonexistent");
    EXPECT_EQ(Named.Status, 1) << Named.Out;
    EXPECT_NE(Named.Out.find("gnuplot not found"), std::string::npos) << Named.Out;
    fs::remove_all(Dir);
}

// ---- Saves (items 3, 4, 8, 9, 10) ------------------------------------------------------------------------------

TEST(HostileSave, PlantedSymlinksAtTheOldTemporaryNameAreNotFollowed)
{
    const std::string Dir = TempDir("symlink");
    const std::string Victim = Dir + "/victim.txt", Save = Dir + "/state.frm";
    std::ofstream(Victim) << "precious";
    // The old name was PATH.tmp.PID, opened without O_EXCL or O_NOFOLLOW.
    fs::create_symlink(Victim, Save + ".tmp." + std::to_string(::getpid()));
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Save, "new state", Error)) << Error;
    EXPECT_EQ(ReadAll(Victim), "precious");
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(Save)));
    EXPECT_EQ(ReadAll(Save), "new state");
    // A save onto a symlink is refused, and the link's target is untouched.
    fs::create_symlink(Victim, Dir + "/link.frm");
    EXPECT_FALSE(WriteFileAtomic(Dir + "/link.frm", "x", Error));
    EXPECT_NE(Error.find("symbolic link"), std::string::npos) << Error;
    EXPECT_EQ(ReadAll(Victim), "precious");
    fs::remove_all(Dir);
}

TEST(HostileSave, StaleTemporaryFilesOfOurPatternAreRemoved)
{
    const std::string Dir = TempDir("stale");
    const std::string Save = Dir + "/state.frm";
    const std::string Stale = Dir + "/.state.frm.acres-tmp-AbC123", Fresh = Dir + "/.state.frm.acres-tmp-XyZ789";
    const std::string Other = Dir + "/.other.frm.acres-tmp-AbC123";
    for (const std::string& P : {Stale, Fresh, Other})
        std::ofstream(P) << "left by a killed save";
    const utimbuf Old{std::time(nullptr) - 3600, std::time(nullptr) - 3600};
    ::utime(Stale.c_str(), &Old);
    ::utime(Other.c_str(), &Old);
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Save, "state", Error)) << Error;
    EXPECT_FALSE(fs::exists(Stale));
    EXPECT_TRUE(fs::exists(Fresh)) << "a temporary file under a minute old may belong to a save under way";
    EXPECT_TRUE(fs::exists(Other)) << "another target's temporary files are not ours to remove";
    size_t Files = 0;
    for (const auto& E : fs::directory_iterator(Dir))
        Files += E.path().filename().string().find("acres-tmp") != std::string::npos;
    EXPECT_EQ(Files, 2u); // the fresh one and the other target's: the save left none of its own
    fs::remove_all(Dir);
}

TEST(HostileSave, SpecialFilesAreNeverReplaced)
{
    const std::string Dir = TempDir("special");
    const std::string Fifo = Dir + "/fifo.frm";
    ASSERT_EQ(::mkfifo(Fifo.c_str(), 0644), 0);
    std::string Error;
    EXPECT_FALSE(WriteFileAtomic(Fifo, "state", Error));
    EXPECT_NE(Error.find("FIFO"), std::string::npos) << Error;
    struct stat St{};
    ASSERT_EQ(::lstat(Fifo.c_str(), &St), 0);
    EXPECT_TRUE(S_ISFIFO(St.st_mode));
    fs::create_directories(Dir + "/folder.frm");
    EXPECT_FALSE(WriteFileAtomic(Dir + "/folder.frm", "state", Error));
    // A character device (checked by the same test of the target's type; /dev/null is not written to here).
    struct stat Null{};
    ASSERT_EQ(::stat("/dev/null", &Null), 0);
    ASSERT_TRUE(S_ISCHR(Null.st_mode));
    fs::remove_all(Dir);
}

TEST(HostileSave, ASecondWriterWaitsForTheLockOrSaysItLost)
{
    const std::string Dir = TempDir("lock");
    const std::string Save = Dir + "/state.frm";
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Save, "first", Error)) << Error;
    const int Held = ::open(Dir.c_str(), O_RDONLY | O_DIRECTORY);
    ASSERT_GE(Held, 0);
    ASSERT_EQ(::flock(Held, LOCK_EX), 0); // another writer holds the lock
    EXPECT_FALSE(WriteFileAtomic(Save, "second", Error, 0.2));
    EXPECT_NE(Error.find("lost"), std::string::npos) << Error;
    EXPECT_EQ(ReadAll(Save), "first");
    // The lock released within the wait: the second writer waits and then writes.
    std::thread Release([Held] {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        ::close(Held);
    });
    const auto Start = std::chrono::steady_clock::now();
    EXPECT_TRUE(WriteFileAtomic(Save, "third", Error, 10.0)) << Error;
    EXPECT_GE(std::chrono::steady_clock::now() - Start, std::chrono::milliseconds(250));
    Release.join();
    EXPECT_EQ(ReadAll(Save), "third");
    fs::remove_all(Dir);
}

TEST(HostileSave, AStateThatItsLoaderRefusesIsNotSavedAndTheOldSaveStays)
{
    const std::string Dir = TempDir("unloadable");
    const std::string Save = Dir + "/good.frm";
    FAcresFarmRuntime Farm = SmallFarm();
    std::string Error;
    ASSERT_TRUE(Farm.Save(Save, Error)) << Error;
    const std::string Good = ReadAll(Save);
    // issue 18, item 8: rain of 1e308 mm/h made the standing water infinite.
    Farm.Advance(1.0, FFarmWeather{1e308, 3.0});
    EXPECT_FALSE(Farm.Save(Save, Error));
    EXPECT_NE(Error.find("loader's checks"), std::string::npos) << Error;
    EXPECT_EQ(ReadAll(Save), Good);
    FAcresFarmRuntime Reload = SmallFarm();
    EXPECT_TRUE(Reload.Load(Save, Error)) << Error;
    fs::remove_all(Dir);
}

TEST(HostileSave, TheLoaderChecksTheContentsNotOnlyTheChecksum)
{
    // Serialize writes a valid checksum over whatever the state holds: these are the crafted saves of item 9.
    std::string Error;
    {
        FAcresFarmRuntime Farm = SmallFarm();
        Farm.SetTheta(0.9); // silt loam saturates at about 0.43
        FAcresFarmRuntime Load = SmallFarm();
        EXPECT_FALSE(Load.Deserialize(Farm.Serialize(), "theta.frm", Error));
        EXPECT_NE(Error.find("residual .. saturated"), std::string::npos) << Error;
    }
    {
        FAcresFarmRuntime Farm = SmallFarm();
        Farm.Ruts().Press(10.0, 10.0, 1.0); // a 0.35 m rut
        FAcresFarmRuntime Load = SmallFarm(RutAfterPass(0.0, 0.35)); // the shipped tractor: 0.2275 m at most
        EXPECT_FALSE(Load.Deserialize(Farm.Serialize(), "rut.frm", Error));
        EXPECT_NE(Error.find("sinkage limit"), std::string::npos) << Error;
        FAcresFarmRuntime Deep = SmallFarm(); // a farm whose vehicles can make 0.35 m ruts reads it
        EXPECT_TRUE(Deep.Deserialize(Farm.Serialize(), "rut.frm", Error)) << Error;
    }
    {
        FAcresFarmRuntime Farm = SmallFarm();
        Farm.Ruts().Press(8.5e9, -8.5e9, 0.1); // a chunk near the int32 limits
        FAcresFarmRuntime Load = SmallFarm();
        EXPECT_FALSE(Load.Deserialize(Farm.Serialize(), "far.frm", Error));
        EXPECT_NE(Error.find("outside the map"), std::string::npos) << Error;
    }
}

TEST(HostileSave, MessagesOfRefusedSavesSayWhatIsWrong)
{
    FAcresFarmRuntime Farm = SmallFarm();
    const std::string Bytes = Farm.Serialize();
    std::string Error;
    FAcresFarmRuntime Load = SmallFarm();
    // issue 18, item 15: "header promises 31"
    EXPECT_FALSE(Load.Deserialize(Bytes.substr(0, 31), "cut.frm", Error));
    EXPECT_EQ(Error.find("promises 31"), std::string::npos) << Error;
    EXPECT_NE(Error.find("31 bytes"), std::string::npos) << Error;
    // "version 1: this build reads version 1"
    std::string V2 = Bytes;
    V2[8] = 2;
    EXPECT_FALSE(Load.Deserialize(V2, "v2.frm", Error));
    EXPECT_NE(Error.find("version 2"), std::string::npos) << Error;
    EXPECT_FALSE(Load.Deserialize(Bytes.substr(0, 10), "short.frm", Error));
    EXPECT_EQ(Error.find("version 1: this build reads version 1"), std::string::npos) << Error;
    // "grid 605 x 605, this map 605 x 605": a map of the same size with other classes
    FFarmLayout L;
    L.Width = 8;
    L.Height = 8;
    const FSoilClass* Clay = FindSoilClass("clay");
    L.ClassAt = [Clay](double, double) { return Clay; };
    FAcresFarmRuntime Other;
    ASSERT_TRUE(Other.Init(L, Error));
    EXPECT_FALSE(Other.Deserialize(Bytes, "other.frm", Error));
    EXPECT_NE(Error.find("same size"), std::string::npos) << Error;
}

// ---- JSON (items 5, 6, 13, 14) ----------------------------------------------------------------------------------

TEST(HostileJson, DeepNestingIsRefusedWhileParsingWithoutACrash)
{
    // issue 18, item 5: 50,000 levels under vehicle.mass_kg crashed the type check or the message's dump().
    nlohmann::ordered_json J = Tractor();
    std::string Text = J.dump();
    const std::string Key = "\"mass_kg\":";
    const size_t At = Text.find(Key) + Key.size();
    const size_t End = Text.find_first_of(",}", At);
    Text = Text.substr(0, At) + Deep(50000, "1") + Text.substr(End);
    const std::string Errors = ConfigErrors(Text);
    EXPECT_NE(Errors.find("nested deeper than"), std::string::npos) << Errors.substr(0, 300);
    EXPECT_LT(Errors.size(), 400u);
    // surface_polygons.json: the crash was in the recursive dump() of the message.
    FSurfaceMap Map;
    std::vector<std::string> E;
    EXPECT_FALSE(Map.Parse("{\"polygons\": [{\"class\": \"field\", \"points\": " + Deep(100000, "0") + "}]}", "p.json", E));
    ASSERT_FALSE(E.empty());
    EXPECT_NE(E[0].find("nested deeper than"), std::string::npos) << E[0].substr(0, 300);
    // Within the limit, a value of the wrong type is quoted short.
    J = Tractor();
    J["vehicle"]["mass_kg"] = nlohmann::ordered_json::parse(Deep(20, "\"" + std::string(5000, 'x') + "\""));
    const std::string Short = ConfigErrors(J.dump());
    EXPECT_LT(Short.size(), 300u) << Short;
    EXPECT_NE(Short.find("vehicle.mass_kg"), std::string::npos) << Short;
}

TEST(HostileJson, DuplicateKeysNulAndTrailingGarbageAreRefused)
{
    std::string Text = Tractor().dump(2);
    const size_t At = Text.find("\"mass_kg\"");
    std::string Dup = Text.substr(0, At) + "\"mass_kg\": 99000, " + Text.substr(At);
    std::string Errors = ConfigErrors(Dup);
    EXPECT_NE(Errors.find("\"mass_kg\" appears twice"), std::string::npos) << Errors;
    Errors = ConfigErrors(Text + std::string("\0garbage", 8));
    EXPECT_NE(Errors.find("NUL"), std::string::npos) << Errors;
    Errors = ConfigErrors(Text + "garbage");
    EXPECT_NE(Errors.find("not valid JSON"), std::string::npos) << Errors;
    // The same reader for the map files.
    FSurfaceMap Map;
    std::vector<std::string> E;
    EXPECT_FALSE(Map.Parse(R"({"polygons": [], "polygons": []})", "p.json", E));
    FSoilUnits Units;
    E.clear();
    EXPECT_FALSE(Units.Parse(std::string(R"({"format": "acres-soils", "version": 1, "units": []})") + '\0' + "x", "s.json", E));
    ASSERT_FALSE(E.empty());
    EXPECT_NE(E[0].find("NUL"), std::string::npos);
}

TEST(HostileJson, ConfigurationWithoutTheTemplatesOfTheMapIsRefused)
{
    // issue 18, item 6: "surfaces": {} loaded, and drive crashed (a reference bound to null).
    nlohmann::ordered_json J = Tractor();
    J["surfaces"] = nlohmann::ordered_json::object();
    std::string Errors = ConfigErrors(J.dump());
    EXPECT_NE(Errors.find("surfaces.asphalt: missing"), std::string::npos) << Errors;
    EXPECT_NE(Errors.find("surfaces.dry_soil: missing"), std::string::npos) << Errors;
    // item 13: without asphalt, roads became silt loam.
    J = Tractor();
    J["surfaces"].erase("asphalt");
    Errors = ConfigErrors(J.dump());
    EXPECT_NE(Errors.find("surfaces.asphalt: missing (the template of the map class asphalt"), std::string::npos) << Errors;
    // item 14: 100,000 templates took 15 s to load. 65 are refused by the template limit, 100,000 while parsing,
    // by the limit on the keys of one object (a std::map-backed json builds them here in a fraction of a second).
    nlohmann::json Many = nlohmann::json::parse(Tractor().dump());
    for (int I = 0; I < 65; ++I)
        Many["surfaces"]["t" + std::to_string(I)] = Many["surfaces"]["dry_soil"];
    Errors = ConfigErrors(Many.dump());
    EXPECT_NE(Errors.find("at most 64"), std::string::npos) << Errors.substr(0, 300);
    for (int I = 65; I < 100000; ++I)
        Many["surfaces"]["t" + std::to_string(I)] = Many["surfaces"]["dry_soil"];
    Errors = ConfigErrors(Many.dump());
    EXPECT_NE(Errors.find("an object with more than 1024 keys (refused)"), std::string::npos) << Errors.substr(0, 300);
}

TEST(HostileJson, SoilUnitsWithUnknownKeysDuplicateIdsOrAnotherFormatAreRefused)
{
    const std::string Good = R"({"format": "acres-soils", "version": 1, "units": [{"id": 0, "name": "a", "wilting_theta": 0.2}]})";
    FSoilUnits U;
    std::vector<std::string> E;
    ASSERT_TRUE(U.Parse(Good, "soils.json", E)) << (E.empty() ? "" : E[0]);
    auto Refused = [&](const std::string& Text, const std::string& Want) {
        FSoilUnits V;
        std::vector<std::string> Errors;
        EXPECT_FALSE(V.Parse(Text, "soils.json", Errors)) << Text;
        std::string All;
        for (const std::string& S : Errors)
            All += S + "\n";
        EXPECT_NE(All.find(Want), std::string::npos) << All;
    };
    Refused(R"({"format": "acres-soils", "version": 1, "colour": 3, "units": []})", "colour: unknown key");
    Refused(R"({"format": "acres-soils", "version": 1, "units": [{"id": 0, "wilting_theta": 0.2, "sand": 1}]})",
            "units[0].sand: unknown key");
    Refused(R"({"format": "acres-soils", "version": 1, "units": [{"id": 0, "wilting_theta": 0.2}, {"id": 0, "wilting_theta": 0.1}]})",
            "units[1].id = 0: a second unit");
    Refused(R"({"format": "acres-soil-library", "version": 1, "units": []})", "format = \"acres-soil-library\"");
    Refused(R"({"format": "acres-soils", "version": 2, "units": []})", "version = 2");
    Refused(R"({"units": []})", "format: missing");
}

TEST(HostileJson, DoubledLoopsBowTiesAndHugePolygonsAreRefused)
{
    auto Errors = [](const std::string& Points) {
        FSurfaceMap M;
        std::vector<std::string> E;
        EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "gravel", "points": )" + Points + "}]}", "map.json", E)) << Points.substr(0, 100);
        return E.empty() ? std::string() : E[0];
    };
    EXPECT_NE(Errors("[[0,0],[10,0],[10,10],[0,10],[0,0],[10,0],[10,10],[0,10]]").find("repeats"), std::string::npos);
    EXPECT_NE(Errors("[[0,0],[10,10],[10,0],[0,10]]").find("bow-tie"), std::string::npos);
    std::string Many = "[";
    for (int I = 0; I < 1000000; ++I)
        Many += (I ? ",[" : "[") + std::to_string(std::cos(I * 1e-6 * 2 * Pi) * 100) + "," +
                std::to_string(std::sin(I * 1e-6 * 2 * Pi) * 100) + "]";
    Many += "]";
    EXPECT_NE(Errors(Many).find("at most"), std::string::npos);
    // A simple concave polygon is still fine.
    FSurfaceMap M;
    std::vector<std::string> E;
    EXPECT_TRUE(M.Parse(R"({"polygons": [{"class": "gravel", "points": [[0,0],[10,0],[10,10],[5,3],[0,10]]}]})", "m.json", E))
        << (E.empty() ? "" : E[0]);
}

TEST(HostileMap, UnknownGridCodesAndHugeCellsAreRefused)
{
    const std::string Dir = TempDir("grid");
    FU8Grid G;
    G.Reset(4, 4, 4.0, 0.0, 0.0, 0);
    G.At(2, 3) = 9; // not a surface class
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Dir + "/surfaces.u8", G.Serialize(), Error));
    FMapFiles Map;
    std::vector<std::string> Errors;
    EXPECT_FALSE(LoadMapFiles(Dir, Map, Errors));
    ASSERT_FALSE(Errors.empty());
    EXPECT_NE(Errors[0].find("cell (2, 3) has code 9"), std::string::npos) << Errors[0];
    // item 14: a 65-byte grid of one 28 km cell.
    FU8Grid Huge;
    Huge.Reset(1, 1, 28000.0, 0.0, 0.0, 0);
    FU8Grid Read;
    EXPECT_FALSE(Read.Parse(Huge.Serialize(), "surfaces.u8", Error));
    EXPECT_NE(Error.find("at most 8192"), std::string::npos) << Error;
    fs::remove_all(Dir);
}

TEST(HostileMap, ASurveyGridWithANegativeOriginGivesNoFarmAndNoOverflow)
{
    // issue 18, item 11: the float-to-int cast of MakeFarm overflowed (UBSan) for a grid left and below the origin.
    FMapFiles Map;
    Map.bHasSurvey = true;
    Map.SurveyGrid.Reset(10, 10, 4.0, -5000.0, -5000.0, 0);
    FVehicleConfig Config = DefaultMaxxumConfig();
    FSoilSelectionContext Soil;
    Soil.Soil = &Config.Soil;
    FAcresFarmRuntime Farm;
    std::string Error;
    EXPECT_FALSE(Host::MakeFarm(Config, Map, Soil, Farm, Error));
    EXPECT_NE(Error.find("1 .. 50 million cells"), std::string::npos) << Error;
}

// ---- Disk full (item 7) -----------------------------------------------------------------------------------------

TEST(HostileCli, AFullDiskUnderTheLogStillSavesTheFarmState)
{
    if (!fs::exists("/dev/full"))
        GTEST_SKIP() << "no /dev/full";
    const std::string Dir = TempDir("full");
    const FRun R = RunArgv({"drive", "--max-time", "2", "--log", "/dev/full", "--save-farm-state", "f.frm", "--rut-map",
                            "r.png"},
                           Dir);
    EXPECT_EQ(R.Status, 1) << R.Out;
    EXPECT_NE(R.Out.find("/dev/full"), std::string::npos) << R.Out;
    EXPECT_NE(R.Out.find("No space left"), std::string::npos) << R.Out;
    EXPECT_TRUE(fs::exists(Dir + "/f.frm")) << R.Out;
    const FRun D = RunArgv({"drawbar", "--slips", "0.1", "--csv", "/dev/full", "--no-plot"}, Dir);
    EXPECT_EQ(D.Status, 1) << D.Out;
    EXPECT_NE(D.Out.find("/dev/full: write failed"), std::string::npos) << D.Out;
    if (Tools::HaveGnuplot())
    {
        const FRun P = RunArgv({"drawbar", "--slips", "0.1", "--csv", "d.csv", "--plot", "/dev/full"}, Dir);
        EXPECT_EQ(P.Status, 1) << P.Out;
        EXPECT_EQ(P.Out.find("wrote /dev/full"), std::string::npos) << P.Out;
    }
    fs::remove_all(Dir);
}

// ---- Numbers at the door (item 11; issue 15 point 7) -------------------------------------------------------------

TEST(HostileCli, NonFiniteAndAbsurdOptionsAreRefusedWithoutPrintingThem)
{
    const std::string Dir = TempDir("numbers");
    const std::vector<std::vector<std::string>> Cases = {
        {"drawbar", "--speed", "nan", "--no-plot", "--csv", "d.csv"},
        {"drawbar", "--speed", "inf", "--no-plot", "--csv", "d.csv"},
        {"drawbar", "--speed", "1e308", "--no-plot", "--csv", "d.csv"},
        {"drive", "--speed", "nan", "--max-time", "1"},
        {"drive", "--rain-mm-h", "1e308", "--max-time", "1"},
        {"drive", "--rain-mm-h", "-1", "--max-time", "1"},
        {"drive", "--max-time", "nan"},
        {"tyre", "--class", "loam", "--theta", "0.2", "--load-n", "1e308", "--vehicle", "maxxum", "--axle", "rear"},
        {"tyre", "--class", "loam", "--theta", "0.2", "--load-n", "1e308", "--radius-m", "0.8", "--width-m", "0.6",
         "--inflation-kpa", "160"},
        {"soil-state", "--class", "silt_loam", "--theta", "1.5"},
        {"soil-state", "--class", "silt_loam", "--theta", "-0.01"},
    };
    for (const auto& Args : Cases)
    {
        const FRun R = RunArgv(Args, Dir);
        std::string Line;
        for (const std::string& A : Args)
            Line += A + " ";
        EXPECT_EQ(R.Status, 2) << Line << "\n" << R.Out;
        EXPECT_TRUE(NoNanOrInf(R.Out)) << Line << "\n" << R.Out;
        EXPECT_NE(R.Out.find(" .. "), std::string::npos) << "no range in the message: " << Line << "\n" << R.Out;
        EXPECT_LT(R.Out.size(), 600u) << Line << "\n" << R.Out;
    }
    // Issue 23: above the class's saturated water content the spec clamps S_e: answered, with a note naming
    // theta_s(rho) (0.4302 at the firm density); just below it, no note.
    const FRun Theta = RunArgv({"soil-state", "--class", "silt_loam", "--theta", "0.9"}, Dir);
    EXPECT_EQ(Theta.Status, 0) << Theta.Out;
    EXPECT_NE(Theta.Out.find("note: --theta = 0.9 is above the saturated water content theta_s(rho) = 0.4302"),
              std::string::npos) << Theta.Out;
    const FRun Edge = RunArgv({"soil-state", "--class", "silt_loam", "--theta", "0.43"}, Dir);
    EXPECT_EQ(Edge.Status, 0) << Edge.Out;
    EXPECT_EQ(Edge.Out.find("note:"), std::string::npos) << Edge.Out;
    fs::remove_all(Dir);
}

TEST(HostileConfig, InflationBelow20KpaIsRefusedAndZeroSelectsTheFixedRateTyre)
{
    nlohmann::ordered_json J = Tractor();
    J["vehicle"]["rear_inflation_kpa"] = 10;
    const std::string Errors = ConfigErrors(J.dump());
    EXPECT_NE(Errors.find("vehicle.rear_inflation_kpa = 10: must be 0 (the fixed-rate tyre) or in 20 .. 1000 kPa"),
              std::string::npos)
        << Errors;
    J["vehicle"]["rear_inflation_kpa"] = 0;
    EXPECT_TRUE(ParseVehicleConfig(J.dump(), "tractor.json").Config);
    J["vehicle"]["rear_inflation_kpa"] = 20;
    EXPECT_TRUE(ParseVehicleConfig(J.dump(), "tractor.json").Config);
}

TEST(HostileConfig, PitchInertiaBelowTheStableBoundIsRefused)
{
    nlohmann::ordered_json J = Tractor();
    J["vehicle"]["pitch_inertia_kg_m2"] = 1;
    const std::string Errors = ConfigErrors(J.dump());
    EXPECT_NE(Errors.find("vehicle.pitch_inertia_kg_m2 = 1: must be at least"), std::string::npos) << Errors;
    // The shipped vehicles are well inside.
    const FVehicleConfig Maxxum = *ParseVehicleConfig(Tractor().dump(), "tractor.json").Config;
    EXPECT_GT(Maxxum.Vehicle.PitchInertiaKgM2, 2.0 * MinStablePitchInertiaKgM2(Maxxum.Vehicle, DefaultStepS));
    const auto Polaris = LoadVehicleConfig(Tests::RepoPath("Content/Simulation/polaris.json"), &Maxxum);
    ASSERT_TRUE(Polaris.Config) << Polaris.ErrorText();
    EXPECT_GT(Polaris.Config->Vehicle.PitchInertiaKgM2, MinStablePitchInertiaKgM2(Polaris.Config->Vehicle, DefaultStepS));
}

TEST(HostileConfig, AtTheSmallestAcceptedPitchInertiaTheLoadsStayPositiveAndSumToTheWeight)
{
    FMapFiles Map;
    std::vector<std::string> Errors;
    ASSERT_TRUE(LoadMapFiles(Tests::RepoPath("Content/Simulation/ACRE"), Map, Errors));
    nlohmann::ordered_json J = Tractor();
    FVehicleConfig Config = *ParseVehicleConfig(J.dump(), "tractor.json").Config;
    const double Smallest = std::ceil(MinStablePitchInertiaKgM2(Config.Vehicle, DefaultStepS));
    J["vehicle"]["pitch_inertia_kg_m2"] = Smallest;
    const auto Accepted = ParseVehicleConfig(J.dump(), "tractor.json");
    ASSERT_TRUE(Accepted.Config) << Accepted.ErrorText();
    Config = *Accepted.Config;
    J["vehicle"]["pitch_inertia_kg_m2"] = Smallest - 1.0;
    EXPECT_FALSE(ParseVehicleConfig(J.dump(), "tractor.json").Config);
    const auto F21 = Host::FindScenario("f21");
    ASSERT_TRUE(F21);
    Host::FDriveHost H(Config, Map, nullptr, Host::FHostOptions{}, F21->StartX, F21->StartY, 0.0);
    const double Weight = Config.Vehicle.WeightN();
    double MinLoad = INFINITY, WorstSum = 0.0, SumOfSums = 0.0;
    int Steps = 0;
    size_t Next = 1;
    while (H.TimeS < 20.0)
    {
        const Host::FDriverOutput D = Host::FollowRoute(H, F21->Route, Next);
        H.Step(D.Controls, D.SteerRad);
        if (H.TimeS < 3.0)
            continue; // settling from the drop onto the ground
        double Sum = 0.0;
        for (int I = 0; I < WheelCount; ++I)
        {
            MinLoad = std::min(MinLoad, H.Last.Prepared[I].LoadN);
            Sum += H.Last.Prepared[I].LoadN;
        }
        WorstSum = std::max(WorstSum, std::abs(Sum - Weight) / Weight);
        SumOfSums += Sum;
        ++Steps;
    }
    EXPECT_GT(MinLoad, 0.0);
    // The mean of the four loads is the weight (vertical equilibrium); each step within 5 % (heave and pitch).
    EXPECT_NEAR(SumOfSums / Steps / Weight, 1.0, 0.005);
    EXPECT_LT(WorstSum, 0.05);
    EXPECT_GT(H.X - F21->StartX, 10.0); // and it drove
}
