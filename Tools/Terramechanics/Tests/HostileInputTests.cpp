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
#include "DrawbarRun.h"
#include "DriveHost.h"
#include "OptionChecks.h"
#include "AcresVehicleStep.h"
#include "OutputFile.h"
#include "OutputTargets.h"
#include "Plot.h"
#include "SweepGrid.h"
#include "TestSupport.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <map>
#include <sstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/file.h>
#include <sys/resource.h>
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

// Runs terramechanics with Args in the folder Cwd, without a shell; PathEnv replaces PATH when given; a resource
// limit (setrlimit) in the child when Resource >= 0.
FRun RunArgv(const std::vector<std::string>& Args, const std::string& Cwd, const char* PathEnv = nullptr,
             int Resource = -1, rlim_t Limit = 0)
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
        if (Resource >= 0)
        {
            const rlimit L{Limit, Limit};
            ::setrlimit(static_cast<__rlimit_resource_t>(Resource), &L);
        }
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
FAcresFarmRuntime SmallFarm(double RutLimitM = MaxRutDepthM)
{
    FFarmLayout L;
    L.Width = 8;
    L.Height = 8;
    L.MaxRutDepthM = RutLimitM;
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
    Tools::FPlot P;
    P.DataText = "# x y\n0 0\n1 1\n2 4\n";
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

// ---- Issue 24, class 3: the side files of the plots --------------------------------------------------------------

namespace
{
Tools::FPlot SmallPlot(const std::string& DataPath)
{
    Tools::FPlot P;
    P.DataText = "# x y\n0 0\n1 1\n2 4\n";
    P.DataPath = DataPath;
    P.Series = {{"y", 1, 2, "linespoints", "x1y1", ""}};
    return P;
}
} // namespace

TEST(HostilePlot24, PlantedLinksBesideThePngAreRefusedNotFollowed)
{
    if (!Tools::HaveGnuplot())
        GTEST_SKIP() << "gnuplot-nox is not installed";
    const std::string Dir = TempDir("plot24link");
    std::ofstream(Dir + "/precious") << "keep me\n";
    for (const char* Side : {".gp", ".dat"})
    {
        fs::remove(Dir + "/p.png.gp"), fs::remove(Dir + "/p.png.dat");
        fs::create_symlink(Dir + "/precious", Dir + "/p.png" + std::string(Side));
        std::string Error;
        EXPECT_FALSE(Tools::RenderPlot(SmallPlot(Dir + "/p.png.dat"), Dir + "/p.png", Error)) << Side;
        EXPECT_NE(Error.find("p.png" + std::string(Side)), std::string::npos) << Error;
        EXPECT_EQ(ReadAll(Dir + "/precious"), "keep me\n") << Side << ": the link's target was overwritten";
    }
    fs::remove_all(Dir);
}

TEST(HostilePlot24, APlantedFifoIsNeverOpenedAndNothingRuns)
{
    if (!Tools::HaveGnuplot())
        GTEST_SKIP() << "gnuplot-nox is not installed";
    const std::string Dir = TempDir("plot24fifo");
    for (const char* Side : {".gp", ".dat"})
    {
        const std::string Fifo = Dir + "/f.png" + Side;
        fs::remove(Dir + "/f.png.dat"); // kept by the round before (the data are written before the script)
        ASSERT_EQ(::mkfifo(Fifo.c_str(), 0666), 0);
        // A reader that would feed gnuplot a command, were the FIFO opened for reading (it never is).
        std::string Error;
        const auto Start = std::chrono::steady_clock::now();
        EXPECT_FALSE(Tools::RenderPlot(SmallPlot(Dir + "/f.png.dat"), Dir + "/f.png", Error)) << Side;
        EXPECT_LT(std::chrono::steady_clock::now() - Start, std::chrono::seconds(5)) << "hung on the FIFO";
        EXPECT_NE(Error.find("f.png" + std::string(Side)), std::string::npos) << Error;
        EXPECT_FALSE(fs::exists(Dir + "/f.png")) << "a plot is written after its side file was refused";
        fs::remove(Fifo);
    }
    fs::remove_all(Dir);
}

TEST(HostilePlot24, NamesGnuplotReadsAsDatablockPipeOrCommandAreJustFiles)
{
    if (!Tools::HaveGnuplot())
        GTEST_SKIP() << "gnuplot-nox is not installed";
    const std::string Dir = TempDir("plot24names");
    const std::string Private = Dir + "/tmp";
    fs::create_directories(Private);
    const std::string Cwd = fs::current_path().string();
    const char* OldTmp = std::getenv("TMPDIR");
    const std::string SavedTmp = OldTmp ? OldTmp : "";
    ::setenv("TMPDIR", Private.c_str(), 1);
    fs::current_path(Dir);
    // '$' a datablock, '<' a shell command as data, '|' a pipe as output, '-' inline data / an option.
    for (const std::string Name : {"$data.png", "<touch L.png", "|touch K.png", "-", "-e system('touch E')"})
    {
        std::string Error;
        EXPECT_TRUE(Tools::RenderPlot(SmallPlot(Name + ".dat"), Name, Error)) << Name << ": " << Error;
        EXPECT_TRUE(IsWholePng(Dir + "/" + Name)) << Name;
        EXPECT_EQ(ReadAll(Dir + "/" + Name + ".dat"), "# x y\n0 0\n1 1\n2 4\n") << Name;
        // The kept script names its files so that gnuplot reads them as files ("./$data.png").
        EXPECT_NE(ReadAll(Dir + "/" + Name + ".gp").find(*Tools::GnuplotQuote("./" + Name)), std::string::npos) << Name;
    }
    fs::current_path(Cwd);
    if (OldTmp)
        ::setenv("TMPDIR", SavedTmp.c_str(), 1);
    else
        ::unsetenv("TMPDIR");
    for (const char* F : {"L", "K", "E", "touch"})
        EXPECT_FALSE(fs::exists(Dir + "/" + F)) << F << " was created: a command ran";
    // Every temporary was in a private folder that is gone.
    EXPECT_TRUE(fs::is_empty(Private));
    fs::remove_all(Dir);
}

// ---- Issue 24, class 4: saves that are lost, inputs destroyed by outputs --------------------------------------------

TEST(HostileRunPaths24, AnEmptyPathIsRefusedForEveryPathOption)
{
    const std::string Dir = TempDir("paths24empty");
    std::ofstream(Dir + "/hist.frm") << "a long farm history\n";
    const std::vector<std::vector<std::string>> Probes = {
        {"drive", "--farm-state", "", "--save-farm-state", "hist.frm"},
        {"drive", "--save-farm-state", ""},
        {"drive", "--route", ""},
        {"drive", "--log", ""},
        {"drive", "--rut-map", ""},
        {"drawbar", "-VehicleConfig=", "--slips", "0.1"}, // "an empty value"
        {"drawbar", "--slips", "0.1", "--csv", ""},
        {"sweep", "--spec", ""},
        {"sweep-merge", "--csv", "m.csv", ""},
        {"soil-state", "--class", "loam", "--theta", "0.2", "--csv", ""},
    };
    for (const auto& Args : Probes)
    {
        const FRun R = RunArgv(Args, Dir);
        EXPECT_EQ(R.Status, 2) << Args[1] << ": " << R.Out;
        EXPECT_TRUE(R.Out.find("an empty path") != std::string::npos || R.Out.find("an empty value") != std::string::npos)
            << R.Out;
    }
    EXPECT_EQ(ReadAll(Dir + "/hist.frm"), "a long farm history\n");
    fs::remove_all(Dir);
}

TEST(HostileRunPaths24, NoOutputMayBeAnInputOfTheSameRun)
{
    const std::string Dir = TempDir("paths24same");
    for (const char* F : {"X", "cfg.json", "r.txt"})
        std::ofstream(Dir + "/" + F) << "input " << F << "\n";
    fs::create_hard_link(Dir + "/X", Dir + "/Xlink");
    const std::vector<std::vector<std::string>> Probes = {
        {"drive", "--farm-state", "X", "--log", "X"},
        {"drive", "--farm-state", "X", "--log", "Xlink"}, // another name of the same inode
        {"drive", "--farm-state", "X", "--rut-map", "./X"},
        {"drawbar", "-VehicleConfig=cfg.json", "--slips", "0.1", "--csv", "cfg.json"},
        {"drive", "--route", "r.txt", "--log", "r.txt"},
        {"drive", "--log", "X", "--save-farm-state", "X"},
        {"drive", "--log", "new.csv", "--save-farm-state", "new.csv"}, // two outputs, neither exists yet
        {"drawbar", "--overlay", "cfg.json,X", "--plot", "X"},
        {"sweep", "--spec", "cfg.json", "--csv", "cfg.json"},
        {"sweep-merge", "--csv", "r.txt", "r.txt"},
    };
    for (const auto& Args : Probes)
    {
        const FRun R = RunArgv(Args, Dir);
        EXPECT_EQ(R.Status, 2) << Args[1] << " " << Args[2] << ": " << R.Out;
        EXPECT_TRUE(R.Out.find("one file") != std::string::npos || R.Out.find("is also the input") != std::string::npos)
            << R.Out;
    }
    for (const char* F : {"X", "cfg.json", "r.txt"})
        EXPECT_EQ(ReadAll(Dir + "/" + F), std::string("input ") + F + "\n") << F << " was destroyed";
    // The farm a drive loads may be saved again (the ordinary use): not refused by this rule.
    EXPECT_FALSE(Cli::CheckRunPaths({{"--farm-state", Dir + "/X", false, false},
                                     {"--save-farm-state", Dir + "/X", true, false}}));
    fs::remove_all(Dir);
}

TEST(HostileRunPaths24, EveryOutputIsCheckedForWritabilityBeforeTheRun)
{
    const std::string Dir = TempDir("paths24write");
    std::ofstream(Dir + "/notes.txt") << "x\n";
    const auto Start = std::chrono::steady_clock::now();
    const FRun Missing = RunArgv({"drive", "--max-time", "600", "--save-farm-state", "gone/s.frm"}, Dir);
    EXPECT_EQ(Missing.Status, 2) << Missing.Out;
    EXPECT_NE(Missing.Out.find("--save-farm-state gone/s.frm: its folder gone does not exist"), std::string::npos)
        << Missing.Out;
    const FRun NotFolder = RunArgv({"drive", "--max-time", "600", "--log", "notes.txt/x.csv"}, Dir);
    EXPECT_EQ(NotFolder.Status, 2) << NotFolder.Out;
    EXPECT_NE(NotFolder.Out.find("notes.txt is not a folder"), std::string::npos) << NotFolder.Out;
    EXPECT_LT(std::chrono::steady_clock::now() - Start, std::chrono::seconds(10)) << "the drive ran first";
    // A read-only file (the check is access(2): root passes it, so the rule is shown on the function).
    if (::geteuid() != 0)
    {
        fs::permissions(Dir + "/notes.txt", fs::perms::owner_read);
        EXPECT_TRUE(Cli::WhyNotWritable(Dir + "/notes.txt", true));
    }
    EXPECT_FALSE(Cli::WhyNotWritable(Dir + "/new/deeper/x.csv", true)) << "created by the command";
    EXPECT_TRUE(Cli::WhyNotWritable(Dir + "/new/deeper/x.csv", false));
    fs::remove_all(Dir);
}

TEST(HostileRunPaths24, AnOutputIsWrittenToATemporaryAndRenamedFollowingTheUmask)
{
    const std::string Dir = TempDir("paths24log");
    const std::string Log = Dir + "/session.csv";
    std::ofstream(Log) << "the old log, whole\n";
    {
        Tools::FOutputFile Out(Log);
        Out.print("a,b\n1,");
        // Killed here (destroyed unclosed): the old log is whole and no temporary is left.
    }
    EXPECT_EQ(ReadAll(Log), "the old log, whole\n");
    const mode_t Old = ::umask(027);
    {
        Tools::FOutputFile Out(Log);
        Out.print("a,b\n1,2\n");
        std::string Error;
        EXPECT_TRUE(Out.Close(Error)) << Error;
    }
    ::umask(Old);
    EXPECT_EQ(ReadAll(Log), "a,b\n1,2\n");
    EXPECT_EQ(fs::status(Log).permissions() & fs::perms::all, fs::perms(0640)) << "0666 & ~umask 027";
    // A stale temporary (a killed run's: unlocked, two minutes old) is removed; a live one (locked) is kept.
    std::string Stale = AtomicTempPattern(Log), Live = AtomicTempPattern(Log);
    const int StaleFd = ::mkstemp(Stale.data()), LiveFd = ::mkstemp(Live.data());
    ASSERT_GE(StaleFd, 0);
    ASSERT_GE(LiveFd, 0);
    ::close(StaleFd);
    ASSERT_EQ(::flock(LiveFd, LOCK_EX), 0);
    for (const std::string& T : {Stale, Live})
        fs::last_write_time(T, fs::file_time_type::clock::now() - std::chrono::minutes(2));
    {
        Tools::FOutputFile Out(Log);
        std::string Error;
        EXPECT_TRUE(Out.Close(Error)) << Error;
    }
    EXPECT_FALSE(fs::exists(Stale));
    EXPECT_TRUE(fs::exists(Live));
    ::close(LiveFd);
    size_t Files = 0;
    for ([[maybe_unused]] const auto& E : fs::directory_iterator(Dir))
        ++Files;
    EXPECT_EQ(Files, 2u) << "the log and the live temporary";
    fs::remove_all(Dir);
}

// ---- Issue 24, class 5: corrupt or mixed data accepted --------------------------------------------------------

namespace
{
void WriteText(const std::string& Path, const std::string& Text) { std::ofstream(Path, std::ios::binary) << Text; }

// Two shards of a two-point sweep in Dir: s0.csv and s1.csv, with Extra options (a --spec, a -VehicleConfig=).
bool TwoShards(const std::string& Dir, const std::vector<std::string>& Extra0, const std::vector<std::string>& Extra1)
{
    for (int I = 0; I < 2; ++I)
    {
        std::vector<std::string> Args = {"sweep", "--shard", fmt::format("{}/2", I), "--csv", fmt::format("s{}.csv", I),
                                         "--quiet"};
        for (const std::string& E : I == 0 ? Extra0 : Extra1)
            Args.push_back(E);
        const FRun R = RunArgv(Args, Dir);
        EXPECT_EQ(R.Status, 0) << R.Out;
        if (R.Status != 0)
            return false;
    }
    return true;
}
} // namespace

TEST(HostileSweep24, ShardsOfGridsWithEditedSpecOrConfigAreNotMerged)
{
    const std::string Dir = TempDir("sweep24grid");
    WriteText(Dir + "/spec.json", R"({"class": "loam", "slips": [0.1, 0.2]})");
    ASSERT_TRUE(TwoShards(Dir, {"--spec", "spec.json"}, {"--spec", "spec.json"}));
    const FRun Good = RunArgv({"sweep-merge", "--csv", "m.csv", "s0.csv", "s1.csv"}, Dir);
    ASSERT_EQ(Good.Status, 0) << Good.Out;
    EXPECT_EQ(ReadAll(Dir + "/m.csv").find("# grid:"), std::string::npos) << "the shard's own line is dropped";
    // The spec edited between the shards: the command text is the same, the grid is not.
    fs::remove(Dir + "/s1.csv");
    WriteText(Dir + "/spec.json", R"({"class": "clay", "slips": [0.1, 0.2]})");
    ASSERT_EQ(RunArgv({"sweep", "--shard", "1/2", "--csv", "s1.csv", "--quiet", "--spec", "spec.json"}, Dir).Status, 0);
    const FRun Spec = RunArgv({"sweep-merge", "--csv", "m2.csv", "s0.csv", "s1.csv"}, Dir);
    EXPECT_EQ(Spec.Status, 2) << Spec.Out;
    EXPECT_NE(Spec.Out.find("different grids"), std::string::npos) << Spec.Out;
    EXPECT_FALSE(fs::exists(Dir + "/m2.csv"));
    // A config edited between the shards (its mass).
    nlohmann::ordered_json J = Tractor();
    WriteText(Dir + "/cfg.json", J.dump(2));
    ASSERT_EQ(RunArgv({"sweep", "--shard", "0/2", "--csv", "c0.csv", "--quiet", "--slips", "0.1,0.2",
                       "-VehicleConfig=cfg.json"}, Dir).Status, 0);
    J["vehicle"]["mass_kg"] = J["vehicle"]["mass_kg"].get<double>() + 500.0;
    WriteText(Dir + "/cfg.json", J.dump(2));
    ASSERT_EQ(RunArgv({"sweep", "--shard", "1/2", "--csv", "c1.csv", "--quiet", "--slips", "0.1,0.2",
                       "-VehicleConfig=cfg.json"}, Dir).Status, 0);
    const FRun Config = RunArgv({"sweep-merge", "--csv", "m3.csv", "c0.csv", "c1.csv"}, Dir);
    EXPECT_EQ(Config.Status, 2) << Config.Out;
    EXPECT_NE(Config.Out.find("different grids"), std::string::npos) << Config.Out;
    fs::remove_all(Dir);
}

TEST(HostileSweep24, ARowCutShortOrWithTheWrongFieldCountIsRefused)
{
    const std::string Dir = TempDir("sweep24cut");
    ASSERT_TRUE(TwoShards(Dir, {"--slips", "0.1,0.2,0.3,0.4"}, {"--slips", "0.1,0.2,0.3,0.4"}));
    const std::string Whole = ReadAll(Dir + "/s1.csv");
    WriteText(Dir + "/s1.csv", Whole.substr(0, Whole.size() - 20)); // killed mid-row
    const FRun Cut = RunArgv({"sweep-merge", "--csv", "m.csv", "s0.csv", "s1.csv"}, Dir);
    EXPECT_EQ(Cut.Status, 2) << Cut.Out;
    EXPECT_NE(Cut.Out.find("s1.csv: the last row is cut short"), std::string::npos) << Cut.Out;
    // A row that ends in a newline but lost fields.
    const size_t LastComma = Whole.rfind(',');
    WriteText(Dir + "/s1.csv", Whole.substr(0, LastComma) + "\n");
    const FRun Short = RunArgv({"sweep-merge", "--csv", "m.csv", "s0.csv", "s1.csv"}, Dir);
    EXPECT_EQ(Short.Status, 2) << Short.Out;
    EXPECT_NE(Short.Out.find("fields, the header"), std::string::npos) << Short.Out;
    // "# points: abc" names the line (not "stoull").
    std::string Bad = Whole;
    const size_t At = Bad.find("# points: ");
    Bad.replace(At, Bad.find('\n', At) - At, "# points: abc");
    WriteText(Dir + "/s1.csv", Bad);
    const FRun Points = RunArgv({"sweep-merge", "--csv", "m.csv", "s0.csv", "s1.csv"}, Dir);
    EXPECT_EQ(Points.Status, 2) << Points.Out;
    EXPECT_NE(Points.Out.find("'# points: abc': must be a whole number"), std::string::npos) << Points.Out;
    EXPECT_FALSE(fs::exists(Dir + "/m.csv"));
    fs::remove_all(Dir);
}

TEST(HostileSweep24, TheSpecGoesThroughTheStrictReader)
{
    EXPECT_THROW(Tools::SweepOptionsFromJson(R"({"class": "loam", "class": "clay"})", "spec.json"),
                 Tools::FDrawbarInputError);
    EXPECT_THROW(Tools::SweepOptionsFromJson(R"({"class": "loam"} trailing)", "spec.json"), Tools::FDrawbarInputError);
    EXPECT_THROW(Tools::SweepOptionsFromJson(std::string(R"({"class": "loam"})") + '\0' + "x", "spec.json"),
                 Tools::FDrawbarInputError);
    EXPECT_THROW(Tools::SweepOptionsFromJson(Deep(100, "1"), "spec.json"), Tools::FDrawbarInputError);
    try
    {
        Tools::SweepOptionsFromJson(R"({"slips": [0.1], "slips": [0.2]})", "spec.json");
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        EXPECT_NE(std::string(E.what()).find("spec.json: not valid JSON: the key \"slips\" appears twice"),
                  std::string::npos)
            << E.what();
    }
    // An unknown key of a megabyte is shown shortened.
    const auto Options = Tools::SweepOptionsFromJson("{\"" + std::string(1 << 20, 'k') + "\": 1}", "spec.json");
    try
    {
        Tools::BuildSweepGrid(Options);
        ADD_FAILURE() << "an unknown key was accepted";
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        EXPECT_LT(std::string(E.what()).size(), 600u);
    }
}

// ---- Issue 24, class 6: values that run non-physical --------------------------------------------------------------

TEST(HostileValues24, AGearIsAWholeIndexInRange)
{
    const std::string Dir = TempDir("values24gear");
    for (const char* Gear : {"-5", "-1", "2.7", "1e300", "99"})
    {
        const FRun R = RunArgv({"drawbar", "--mode", "set-pull", "--pulls", "0.3", "--gear", Gear}, Dir);
        EXPECT_EQ(R.Status, 2) << Gear << ": " << R.Out;
        EXPECT_NE(R.Out.find("--gear"), std::string::npos) << R.Out;
    }
    Tools::FDrawbarRequest Q;
    Q.Mode = Tools::EDrawbarMode::SetPull;
    Q.Gear = -5; // as a library caller (the Python module, a sweep) could pass it
    EXPECT_THROW(Tools::ResolveDrawbar(Q), Tools::FDrawbarInputError);
    fs::remove_all(Dir);
}

TEST(HostileValues24, ThePitchStabilityBoundFollowsTheStepInUse)
{
    nlohmann::ordered_json J = Tractor();
    FVehicleConfig Config = *ParseVehicleConfig(J.dump(), "tractor.json").Config;
    // (dt^2 K + 2 dt C) / 2 grows with dt: the loader's minimum at 1/120 s is below the bound at 0.02 s.
    const double At120 = std::ceil(MinStablePitchInertiaKgM2(Config.Vehicle, DefaultStepS));
    const double At50 = MinStablePitchInertiaKgM2(Config.Vehicle, 0.02);
    ASSERT_GT(At50, At120);
    Config.Vehicle.PitchInertiaKgM2 = At120;
    EXPECT_FALSE(Cli::PitchStepProblem(Config.Vehicle, DefaultStepS));
    const auto Problem = Cli::PitchStepProblem(Config.Vehicle, 0.02);
    ASSERT_TRUE(Problem);
    EXPECT_NE(Problem->find(fmt::format("at least {:.0f} kg m^2 at 0.02 s", std::ceil(At50))), std::string::npos)
        << *Problem;
    // Through the tools: the drawbar stand and the drive refuse the config at --dt 0.02, and run it at 1/120.
    const std::string Dir = TempDir("values24pitch");
    J["vehicle"]["pitch_inertia_kg_m2"] = At120;
    WriteText(Dir + "/cfg.json", J.dump(2));
    const FRun Drawbar = RunArgv({"drawbar", "-VehicleConfig=cfg.json", "--slips", "0.1", "--dt", "0.02", "--csv",
                                  "d.csv"}, Dir);
    EXPECT_EQ(Drawbar.Status, 2) << Drawbar.Out;
    EXPECT_NE(Drawbar.Out.find("pitch_inertia_kg_m2"), std::string::npos) << Drawbar.Out;
    const FRun Drive = RunArgv({"drive", "-VehicleConfig=cfg.json", "--dt", "0.02", "--max-time", "1", "--no-log",
                                "--no-rut-map"}, Dir);
    EXPECT_EQ(Drive.Status, 2) << Drive.Out;
    EXPECT_NE(Drive.Out.find("--dt = 0.02"), std::string::npos) << Drive.Out;
    EXPECT_EQ(RunArgv({"drawbar", "-VehicleConfig=cfg.json", "--slips", "0.1", "--csv", "d.csv"}, Dir).Status, 0);
    fs::remove_all(Dir);
}

TEST(HostileValues24, SuspensionRatesThatCannotCarryTheVehicleAreRefusedWithTheBound)
{
    nlohmann::ordered_json J = Tractor();
    J["vehicle"]["front_suspension_rate_n_m"] = 1000.0;
    const std::string Soft = ConfigErrors(J.dump());
    EXPECT_NE(Soft.find("vehicle.front_suspension_rate_n_m = 1000: too soft to carry the vehicle"), std::string::npos)
        << Soft;
    // The bound in the message is the bound: at it the file loads, below it it does not.
    const size_t At = Soft.find("must be at least ");
    ASSERT_NE(At, std::string::npos) << Soft;
    const double Bound = std::stod(Soft.substr(At + 17));
    J["vehicle"]["front_suspension_rate_n_m"] = Bound;
    const auto Loaded = ParseVehicleConfig(J.dump(), "tractor.json");
    EXPECT_TRUE(Loaded.Config) << Loaded.ErrorText();
    if (Loaded.Config)
    {
        const FVehicleWheels W = MakeVehicleWheels(Loaded.Config->Vehicle);
        EXPECT_LE(StaticCompressionM(W.Params[0]), MaxStaticCompressionM);
        EXPECT_GT(StaticCompressionM(W.Params[0]), 0.99 * MaxStaticCompressionM); // a tight bound
    }
    J["vehicle"]["front_suspension_rate_n_m"] = 0.98 * Bound;
    ConfigErrors(J.dump());
    // A heavy vehicle on the shipped springs.
    J = Tractor();
    J["vehicle"]["mass_kg"] = 100000.0;
    EXPECT_NE(ConfigErrors(J.dump()).find("carry the vehicle"), std::string::npos);
}

TEST(HostileValues24, ANonZeroNumberThatReadsAsZeroIsRefused)
{
    std::string Text = Tractor().dump();
    const std::string Key = "\"rear_suspension_rate_n_m\":";
    const size_t At = Text.find(Key);
    ASSERT_NE(At, std::string::npos);
    const size_t End = Text.find_first_of(",}", At);
    for (const char* Tiny : {"1e-400", "-2.5e-330", "0.0000001e-320"})
    {
        const std::string Bad = Text.substr(0, At + Key.size()) + Tiny + Text.substr(End);
        const std::string Errors = ConfigErrors(Bad);
        EXPECT_NE(Errors.find(std::string("the number ") + Tiny), std::string::npos) << Errors;
        EXPECT_NE(Errors.find("reads as 0"), std::string::npos) << Errors;
    }
    // Zero written as zero, and a number inside a string, are not underflows.
    EXPECT_FALSE(FirstUnderflowingNumber(R"({"a": 0.0e-999, "b": "1e-400", "c": 0, "d": -0.0})"));
    EXPECT_TRUE(FirstUnderflowingNumber(R"({"a": [1, 2e-400]})"));
}

TEST(HostileValues24, EveryDrawbarRowStatesWhetherTheLoadsCarryTheWeight)
{
    for (const double SlopePct : {0.0, 10.0})
    {
        Tools::FDrawbarRequest Q;
        Q.SlopePct = SlopePct;
        const Tools::FResolvedDrawbar Run = Tools::ResolveDrawbar(Q);
        const Bench::FDrawbarPoint P = Tools::RunDrawbarPoint(Run, 0.1);
        const double OnGrade = Run.Config.Vehicle.WeightN() * std::cos(std::atan(SlopePct / 100.0));
        EXPECT_NEAR(P.FrontLoadN + P.RearLoadN, OnGrade, 0.01 * OnGrade) << SlopePct; // vertical equilibrium
        EXPECT_EQ(P.LoadsSumToWeight, 1);
        const std::string Header = Tools::DrawbarPointHeader(), Row = Tools::DrawbarPointRow(P);
        EXPECT_EQ(Header.substr(Header.rfind(',') + 1), "loads_sum_to_weight");
        EXPECT_EQ(Row.substr(Row.rfind(',') + 1), "1");
    }
    Bench::FDrawbarPoint Off;
    Off.LoadsSumToWeight = 0;
    const std::string Row = Tools::DrawbarPointRow(Off);
    EXPECT_EQ(Row.substr(Row.rfind(',') + 1), "0");
}

// ---- Issue 24, class 7: unbounded or misdiagnosed reads -------------------------------------------------------

TEST(HostileReads24, EveryLoaderRefusesADeviceWithoutEndQuickly)
{
    const std::string Dir = TempDir("reads24zero");
    const std::vector<std::vector<std::string>> Probes = {
        {"drawbar", "-VehicleConfig=/dev/zero", "--slips", "0.1"},
        {"drive", "--farm-state", "/dev/zero", "--max-time", "1", "--no-log", "--no-rut-map"},
        {"sweep", "--spec", "/dev/zero"},
        {"sweep-merge", "--csv", "m.csv", "/dev/zero"},
        {"drive", "--map", "/dev/zero", "--max-time", "1", "--no-log", "--no-rut-map"},
    };
    // Refused by the stated limit before memory runs out (no wall-clock bound: a timed test fails on a busy
    // machine; an unbounded read would end in bad_alloc or the OOM killer instead of these messages).
    for (const auto& Args : Probes)
    {
        const FRun R = RunArgv(Args, Dir);
        EXPECT_TRUE(R.Status == 1 || R.Status == 2) << Args[1] << ": " << R.Out;
        EXPECT_NE(R.Out.find("/dev/zero"), std::string::npos) << R.Out;
        EXPECT_EQ(R.Out.find("bad_alloc"), std::string::npos) << R.Out;
        const bool bLimit = R.Out.find("more than the limit of") != std::string::npos ||
                            R.Out.find("a line longer than") != std::string::npos ||
                            R.Out.find("no such map folder") != std::string::npos;
        EXPECT_TRUE(bLimit) << Args[1] << ": refused by its limit: " << R.Out;
    }
    fs::remove_all(Dir);
}

TEST(HostileReads24, ReadWholeFileStatesItsLimitAndWhatWentWrong)
{
    const std::string Dir = TempDir("reads24limit");
    WriteText(Dir + "/big", std::string(5000, 'x'));
    std::string Error;
    EXPECT_FALSE(ReadWholeFile(Dir + "/big", Error, 4096));
    EXPECT_NE(Error.find("5000 bytes, more than the limit of 4096 bytes"), std::string::npos) << Error;
    EXPECT_TRUE(ReadWholeFile(Dir + "/big", Error, 5000));
    EXPECT_FALSE(ReadWholeFile("/dev/zero", Error, 4096));
    EXPECT_NE(Error.find("/dev/zero: not a regular file and still not at its end"), std::string::npos) << Error;
    EXPECT_FALSE(ReadWholeFile(Dir, Error));
    EXPECT_NE(Error.find("is a folder"), std::string::npos) << Error;
    // The stated limits are the ones applied: a config over MaxJsonFileBytes is refused by its size.
    {
        std::ofstream Big(Dir + "/huge.json", std::ios::binary);
        Big.seekp(static_cast<std::streamoff>(MaxJsonFileBytes));
        Big << ' ';
    }
    const FConfigResult R = LoadVehicleConfig(Dir + "/huge.json");
    EXPECT_FALSE(R.Config);
    EXPECT_NE(R.ErrorText().find(fmt::format("more than the limit of {} bytes", MaxJsonFileBytes)), std::string::npos)
        << R.ErrorText();
    fs::remove_all(Dir);
}

TEST(HostileReads24, AKilledSweepsTemporaryIsRemovedByTheNextSweep)
{
    const std::string Dir = TempDir("reads24stale");
    std::string Stale = AtomicTempPattern(Dir + "/s.csv");
    const int Fd = ::mkstemp(Stale.data());
    ASSERT_GE(Fd, 0);
    ::close(Fd);
    fs::last_write_time(Stale, fs::file_time_type::clock::now() - std::chrono::minutes(5));
    ASSERT_EQ(RunArgv({"sweep", "--slips", "0.1", "--csv", "s.csv", "--quiet"}, Dir).Status, 0);
    EXPECT_FALSE(fs::exists(Stale));
    EXPECT_TRUE(fs::exists(Dir + "/s.csv"));
    fs::remove_all(Dir);
}

TEST(HostileReads24, ASaveMadeUnderAnotherConfigSaysSoNotCorrupt)
{
    FAcresFarmRuntime Farm = SmallFarm();
    Farm.Ruts().Press(10.0, 10.0, 1.0); // a 0.35 m rut
    FAcresFarmRuntime Shallow = SmallFarm(RutAfterPass(0.0, 0.35));
    std::string Error;
    EXPECT_FALSE(Shallow.Deserialize(Farm.Serialize(), "rut.frm", Error));
    EXPECT_NE(Error.find("made under another configuration"), std::string::npos) << Error;
    EXPECT_EQ(Error.find("corrupt"), std::string::npos) << Error;
}

TEST(HostileReads24, ALongUnknownKeyIsShownShortened)
{
    nlohmann::ordered_json J = Tractor();
    J["vehicle"][std::string(1 << 20, 'k')] = 1;
    const std::string Errors = ConfigErrors(J.dump());
    EXPECT_LT(Errors.size(), 2000u) << Errors.substr(0, 300);
}

// ---- Issue 24, class 2: counts that overflow, resources that run out ---------------------------------------------

TEST(HostileCounts24, GridCountsAreCheckedNotWrapped)
{
    // 90,001 x 14,901 x 60,001 x 100,001 x 10,001 points pass 2^64: refused, not "0 of 0 points".
    const std::map<std::string, std::string> Wrap = {{"slips", "0:0.9:0.00001"},     {"speed", "0.1:15:0.001"},
                                                     {"slope-pct", "-30:30:0.001"},  {"ballast-kg", "0:10000:0.1"},
                                                     {"wetness", "0:1:0.0001"}};
    try
    {
        Tools::BuildSweepGrid(Wrap);
        ADD_FAILURE() << "a grid past 2^64 points was accepted";
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        EXPECT_NE(std::string(E.what()).find("more than 100000000 points"), std::string::npos) << E.what();
    }
    // Grounds are counted before they are built (30,001 thetas x 301 densities: never allocated).
    const auto Start = std::chrono::steady_clock::now();
    try
    {
        Tools::BuildSweepGrid({{"class", "loam"}, {"theta", "0.1:0.4:0.00001"}, {"density", "1.2:1.5:0.001"}});
        ADD_FAILURE() << "9 million grounds were accepted";
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        EXPECT_NE(std::string(E.what()).find("more than 1000000 grounds"), std::string::npos) << E.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - Start, std::chrono::seconds(3));
}

// Built with a sanitizer (GCC's macros, or clang's __has_feature): its runtime reserves shadow memory and opens
// files of its own (the symbolizer), so the tests that set an address-space or a file-descriptor limit run only in
// the plain build.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ACRES_TESTS_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ACRES_TESTS_UNDER_SANITIZER 1
#endif
#endif

TEST(HostileCounts24, JobsThatCannotStartFallBackToTheThreadsThatDid)
{
#ifdef ACRES_TESTS_UNDER_SANITIZER
    GTEST_SKIP() << "an address-space limit and the sanitizers' shadow memory do not mix";
#else
    const std::string Dir = TempDir("counts24jobs");
    // 256 threads of 8 MiB stacks do not fit in 1 GiB of address space; the sweep runs on those that started.
    // 171 points: 171 threads are asked for (no more threads than points), about 1.4 GiB of stacks.
    const FRun R = RunArgv({"sweep", "--slips", "0.05:0.9:0.005", "--jobs", "256", "--csv", "s.csv", "--quiet"}, Dir,
                           nullptr, RLIMIT_AS, rlim_t(1) << 30);
    EXPECT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(R.Out.find("terminate"), std::string::npos) << R.Out;
    const FRun One = RunArgv({"sweep", "--slips", "0.05:0.9:0.005", "--csv", "one.csv", "--quiet"}, Dir);
    ASSERT_EQ(One.Status, 0) << One.Out;
    EXPECT_EQ(ReadAll(Dir + "/s.csv"), ReadAll(Dir + "/one.csv")) << "the same rows whatever the threads";
    fs::remove_all(Dir);
#endif
}

TEST(HostileCounts24, AFileSizeLimitIsAFullDiskNotASignal)
{
    const std::string Dir = TempDir("counts24fsize");
    const FRun R = RunArgv({"drive", "--max-time", "10", "--log", "log.csv", "--no-rut-map", "--save-farm-state",
                            "farm.frm"},
                           Dir, nullptr, RLIMIT_FSIZE, 16 * 1024);
    EXPECT_EQ(R.Status, 1) << R.Out; // not 128 + SIGXFSZ
    EXPECT_NE(R.Out.find("File too large"), std::string::npos) << R.Out;
    // The farm is saved first (a farm state fits in the limit) or not at all, never cut short.
    if (fs::exists(Dir + "/farm.frm"))
    {
        FAcresFarmRuntime Farm;
        std::string Error;
        EXPECT_TRUE(Farm.Load(Dir + "/farm.frm", Error) || Error.find("truncated") == std::string::npos) << Error;
    }
    fs::remove_all(Dir);
}

TEST(HostileCounts24, SweepMergeHoldsOneShardOpenAtATime)
{
#ifdef ACRES_TESTS_UNDER_SANITIZER
    GTEST_SKIP() << "a limit of 8 file descriptors leaves the sanitizers' runtime none for its symbolizer";
#endif
    const std::string Dir = TempDir("counts24merge");
    ASSERT_EQ(RunArgv({"sweep", "--slips", "0.05:0.6:0.05", "--csv", "all.csv", "--quiet"}, Dir).Status, 0);
    // The 12 shards of the 12 points, cut from the unsharded file as the sweep writes them.
    const std::vector<std::string> L = [&] {
        std::vector<std::string> Out;
        std::istringstream In(ReadAll(Dir + "/all.csv"));
        for (std::string Line; std::getline(In, Line);)
            Out.push_back(Line);
        return Out;
    }();
    ASSERT_EQ(L.size(), 5u + 12u);
    std::vector<std::string> Args = {"sweep-merge", "--csv", "m.csv"};
    for (int I = 0; I < 12; ++I)
    {
        const std::string Name = fmt::format("s{}.csv", I);
        WriteText(Dir + "/" + Name, L[0] + "\n" + L[1] + "\n" + L[2] + "\n" + L[3] + "\n" +
                                        fmt::format("# shard: {}/12\n# grid: 0123456789abcdef\n", I) + L[4] + "\n" +
                                        L[5 + static_cast<size_t>(I)] + "\n");
        Args.push_back(Name);
    }
    // 8 descriptors: stdin, stdout, stderr and the output leave room for a few shards, not for 12.
    const FRun R = RunArgv(Args, Dir, nullptr, RLIMIT_NOFILE, 8);
    EXPECT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(ReadAll(Dir + "/m.csv"), ReadAll(Dir + "/all.csv"));
    // 4: the output takes the last one, and a shard cannot be opened: said as such (exit 1), not blamed on the file.
    const FRun None = RunArgv(Args, Dir, nullptr, RLIMIT_NOFILE, 4);
    EXPECT_EQ(None.Status, 1) << None.Out;
    EXPECT_NE(None.Out.find("out of file descriptors"), std::string::npos) << None.Out;
    fs::remove_all(Dir);
}

// ---- Issue 24, class 1 (the CLI's side): numbers parsed locale-free, whole, finite and not underflowing ---------

TEST(HostileNumbers24, NumbersAreParsedLocaleFreeWholeAndFinite)
{
    EXPECT_EQ(Cli::ParseNumber("0.5"), 0.5);
    EXPECT_EQ(Cli::ParseNumber("+2"), 2.0);
    EXPECT_EQ(Cli::ParseNumber("-1.25e-3"), -1.25e-3);
    EXPECT_EQ(Cli::ParseNumber("0"), 0.0);
    EXPECT_EQ(Cli::ParseNumber("0.0e-999"), 0.0); // zero written as zero
    std::string Why;
    for (const char* Bad : {"0,5", "", "+", "++1", "1.5x", " 1", "nan", "inf", "-inf", "1e400", "0x10"})
        EXPECT_FALSE(Cli::ParseNumber(Bad, &Why)) << Bad;
    EXPECT_FALSE(Cli::ParseNumber("1e-400", &Why));
    EXPECT_NE(Why.find("reads as 0"), std::string::npos) << Why;
    try
    {
        Tools::ParseNumberList("0.1,1e-400", "--slips");
        ADD_FAILURE() << "an underflow was taken for 0";
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        EXPECT_NE(std::string(E.what()).find("--slips = 0.1,1e-400: '1e-400' is not zero, but it reads as 0"),
                  std::string::npos)
            << E.what();
    }
    EXPECT_EQ(Tools::ParseShard("3/7"), (std::pair<uint64_t, uint64_t>{3, 7}));
    EXPECT_THROW(Tools::ParseShard("18446744073709551617/2"), Tools::FDrawbarInputError);
    EXPECT_THROW(Tools::ParseShard("+1/2"), Tools::FDrawbarInputError);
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
    const auto TempOf = [](const std::string& Target, const std::string& Random) {
        const std::string Pattern = AtomicTempPattern(Target);
        return Pattern.substr(0, Pattern.size() - 6) + Random;
    };
    const std::string Stale = TempOf(Save, "AbC123"), Fresh = TempOf(Save, "XyZ789");
    const std::string Other = TempOf(Dir + "/other.frm", "AbC123");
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
        Files += E.path().filename().string().rfind(".acres-", 0) == 0;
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
    const int Held = ::open(Save.c_str(), O_WRONLY);
    ASSERT_GE(Held, 0);
    struct flock WriteLock{};
    WriteLock.l_type = F_WRLCK; // the whole file
    ASSERT_EQ(::fcntl(Held, F_OFD_SETLK, &WriteLock), 0); // another writer holds the lock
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
    const Host::FDriveSetup Driver = Host::MakeDriveSetup(Config, F21->Route);
    FRouteFollowerState Follow;
    while (H.TimeS < 20.0)
    {
        const FRouteFollowerOutput D = Host::UpdateDriver(Driver, H, Follow);
        H.Step(D.Controls, D.SteerRad);
        if (H.TimeS < 3.0)
            continue; // settling from the drop onto the ground
        double Sum = 0.0;
        for (int I = 0; I < WheelCount; ++I)
        {
            MinLoad = std::min(MinLoad, H.Runtime().StepOutput().Prepared[I].LoadN);
            Sum += H.Runtime().StepOutput().Prepared[I].LoadN;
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

// ---- Issue 24, class 5: route files are parsed strictly, with the line number (AcresRouteFollower.h) ------------

TEST(HostileRoute, MisreadRouteLinesAreRefusedWithTheFileAndTheLineNumber)
{
    const std::string Dir = TempDir("routelines");
    const std::pair<std::string, std::string> Cases[] = {
        {"x,y\n1008,1210\n120.5.3,1210\n", "line 3:"}, // was read as (120.5, 0.3)
        {"1008,1210;1060,1210\n1070,1210\n", "line 1:"}, // was one point
        {"1008,1210\n1060,1210abc\n", "line 2:"},      // trailing letters were ignored
        {"1008,1210\n1060,1210,7\n", "line 2:"},       // a third column was ignored
        {"1008,1210\nxyz,1\n1060,1210\n", "line 2:"},  // any line starting with x was a header
        {"x,y\n1008,1210\n", "at least two points"},
    };
    int I = 0;
    for (const auto& [Text, Expected] : Cases)
    {
        const std::string Name = "r" + std::to_string(I++) + ".csv";
        std::ofstream(Dir + "/" + Name) << Text;
        const FRun R = RunArgv({"drive", "--route", Name, "--max-time", "1", "--no-log", "--no-rut-map"}, Dir);
        EXPECT_EQ(R.Status, 2) << Text << R.Out;
        EXPECT_NE(R.Out.find(Name), std::string::npos) << Text << R.Out;
        EXPECT_NE(R.Out.find(Expected), std::string::npos) << Text << R.Out;
        EXPECT_LT(R.Out.size(), 600u) << R.Out;
    }
    // A device is refused before it is read (/dev/zero was read until memory ran out).
    const FRun Zero = RunArgv({"drive", "--route", "/dev/zero", "--max-time", "1", "--no-log", "--no-rut-map"}, Dir);
    EXPECT_EQ(Zero.Status, 2) << Zero.Out;
    EXPECT_NE(Zero.Out.find("not a regular file"), std::string::npos) << Zero.Out;
    fs::remove_all(Dir);
}
