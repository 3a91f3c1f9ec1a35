// sweep and sweep-merge: one tidy CSV from a grid of drawbar points, sharded over processes or machines
// (GNU parallel, Slurm: Docs/Sweeps.md). The grid and its run are SweepGrid.h (shared with the Python module).
#include "AcresFileIO.h"
#include "Commands.h"
#include "OutputFile.h"
#include "DrawbarRun.h"
#include "SweepGrid.h"
#include "ToolConfig.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <deque>
#include <filesystem>
#include <fmt/core.h>
#include <fmt/os.h>
#include <ext/stdio_filebuf.h>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

namespace Acres::Cli
{
namespace
{
struct FSweepArgs
{
    std::map<std::string, std::string> Options;
    std::string Spec, Csv = "out/sweep.csv", Shard;
    int Jobs = 1;
    bool bQuiet = false;
    std::vector<std::string> Argv;
};

/// A word of the recorded command, quoted for a POSIX shell when it needs it (it is only printed, never run).
std::string ShellWord(const std::string& W)
{
    if (!W.empty() && W.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_=./:,+@%") ==
                          std::string::npos)
        return W;
    std::string Q = "'";
    for (char C : W)
        Q += C == '\'' ? std::string("'\\''") : std::string(1, C);
    return Q + "'";
}

/// The command as typed, without the options that do not change the rows (--csv, --shard, --jobs, --quiet), so
/// that the shards and the unsharded run record the same command.
std::string RecordedCommand(const std::vector<std::string>& Argv)
{
    std::string Command = "terramechanics";
    for (size_t I = 0; I < Argv.size(); ++I)
    {
        const std::string& A = Argv[I];
        bool bSkip = false;
        for (const char* Name : {"--csv", "--shard", "--jobs"})
        {
            if (A == Name)
            {
                bSkip = true;
                ++I; // and its value
            }
            else if (A.rfind(std::string(Name) + "=", 0) == 0)
                bSkip = true;
        }
        if (A == "--quiet")
            bSkip = true;
        if (!bSkip)
            Command += " " + ShellWord(A);
    }
    return Command;
}

void CreateParent(const std::string& Path)
{
    if (const auto Dir = std::filesystem::path(Path).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
}

/// A CSV written whole or not at all: to a fresh temporary file beside PATH (mkstemp, AtomicTempPattern), renamed
/// over PATH when complete. A target that exists and is not a regular file (/dev/null, /dev/stdout, a FIFO) is
/// written directly and never replaced (a rename onto /dev/null replaced the device); a folder is refused.
struct FAtomicFile
{
    std::string Path, Temp;
    std::ofstream Device;                                 ///< a device or a FIFO target, written in place
    std::unique_ptr<__gnu_cxx::stdio_filebuf<char>> Buf; ///< the temporary: one descriptor, flock'ed and written
    std::ostream Out{nullptr};
    explicit FAtomicFile(const std::string& InPath) : Path(InPath)
    {
        CreateParent(Path);
        std::error_code Ec;
        const auto Status = std::filesystem::status(Path, Ec);
        if (std::filesystem::is_directory(Status))
            throw FUsageError(fmt::format("--csv {}: is a folder", Path));
        if (std::filesystem::exists(Status) && !std::filesystem::is_regular_file(Status))
        {
            Device.open(Path, std::ios::binary); // a device or a FIFO: written, never renamed over
            if (!Device)
                throw FUsageError(fmt::format("--csv: cannot write {}", Path));
            Out.rdbuf(Device.rdbuf());
            return;
        }
        Tools::FOutputFile::RemoveStaleTemps(Path); // a killed sweep's: unlocked and over a minute old
        std::string Pattern = AtomicTempPattern(Path);
        const int Fd = ::mkostemp(Pattern.data(), O_CLOEXEC); // O_EXCL: never an existing file or a planted link
        if (Fd < 0)
            throw FUsageError(fmt::format("--csv: cannot create a temporary file beside {}: {}", Path,
                                          std::strerror(errno)));
        (void)::flock(Fd, LOCK_EX | LOCK_NB); // held until the rename: this temporary is alive
        (void)::fchmod(Fd, 0666 & ~Tools::FOutputFile::CurrentUmask());
        Temp = Pattern;
        Buf = std::make_unique<__gnu_cxx::stdio_filebuf<char>>(Fd, std::ios::out | std::ios::binary); // owns Fd
        Out.rdbuf(Buf.get());
    }
    FAtomicFile(const FAtomicFile&) = delete;
    FAtomicFile& operator=(const FAtomicFile&) = delete;
    ~FAtomicFile()
    {
        Out.rdbuf(nullptr);
        Buf.reset(); // closes the descriptor
        if (!Temp.empty())
            std::remove(Temp.c_str()); // not committed: the old file stays, the partial one goes
    }
    void Commit()
    {
        Out.flush();
        bool bWritten = Out.good();
        if (Buf)
            bWritten = Buf->close() != nullptr && bWritten; // flushes and closes the temporary
        if (Device.is_open())
        {
            Device.close();
            bWritten = bWritten && !Device.fail();
        }
        if (!bWritten)
            throw std::runtime_error(fmt::format("writing {} failed: {}", Temp.empty() ? Path : Temp,
                                                 std::strerror(errno)));
        if (Temp.empty())
            return;
        std::filesystem::rename(Temp, Path);
        Temp.clear();
    }
};

int RunSweepCommand(FSweepArgs A, const FEngineOptions& Engine)
{
    std::map<std::string, std::string> Options = A.Options;
    try
    {
        std::string SpecText;
        if (!A.Spec.empty())
        {
            std::string Error;
            const auto Read = ReadWholeFile(A.Spec, Error, MaxJsonFileBytes);
            if (!Read)
                throw FUsageError("--spec " + Error);
            const std::string& Text = *Read;
            SpecText = Text;
            for (const auto& [Key, Value] : Tools::SweepOptionsFromJson(Text, A.Spec))
            {
                if (Options.count(Key))
                    throw FUsageError(fmt::format("--{} is in {} and on the command line: give it once", Key, A.Spec));
                Options[Key] = Value;
            }
        }
        // The engine options: -VehicleConfig= (config), -VehicleSurface= (surface), -VehicleSoilClass= and
        // -VehicleSoilTexture= (class).
        auto Engine1 = [&Options](const std::string& Key, const std::string& Value, const std::string& Spelling) {
            if (Value.empty())
                return;
            if (Options.count(Key))
                throw FUsageError(fmt::format("{}{} and --{}: give one", Spelling, Value, Key));
            Options[Key] = Value;
        };
        if (Engine.VehicleSurface == "mapped")
            throw FUsageError("-VehicleSurface=mapped: the stand has no map; give a template (asphalt, mud, ...)");
        Engine1("config", Engine.VehicleConfig, "-VehicleConfig=");
        Engine1("surface", Engine.VehicleSurface, "-VehicleSurface=");
        if (Engine.VehicleSoilClass == "auto")
            throw FUsageError("-VehicleSoilClass=auto reads the class of the mapped soil unit below a wheel; the stand "
                              "has no map position: give a class id");
        Engine1("class", Engine.VehicleSoilClass, "-VehicleSoilClass=");
        if (!Engine.VehicleSoilTexture.empty())
        {
            const auto Texture = ParseSoilTexture(Engine.VehicleSoilTexture);
            if (!Texture)
                throw FUsageError("-VehicleSoilTexture=" + Engine.VehicleSoilTexture + ": valid: fine, medium, coarse");
            Engine1("class", SoilClassFromTexture(*Texture).Id, "-VehicleSoilTexture=");
        }
        if (A.Jobs < 1 || A.Jobs > 256)
            throw FUsageError(fmt::format("--jobs = {}: must be 1 .. 256", A.Jobs));
        const auto [Shard, ShardCount] = A.Shard.empty() ? std::pair<uint64_t, uint64_t>{0, 1}
                                                         : Tools::ParseShard(A.Shard);
        const Tools::FSweepGrid Grid = Tools::BuildSweepGrid(Options);
        const uint64_t Total = Grid.PointCount();
        FAtomicFile File(A.Csv);
        File.Out << Tools::SweepMetadata(RecordedCommand(A.Argv), Total);
        if (!A.Shard.empty()) // the shard's own lines: sweep-merge checks and drops them
            File.Out << "# shard: " << Shard << "/" << ShardCount << "\n"
                     << fmt::format("# grid: {:016x}\n", Tools::HashText(SpecText, Grid.Hash));
        File.Out << Tools::SweepHeader() << "\n";
        const auto Start = std::chrono::steady_clock::now();
        Tools::RunSweep(
            Grid, Shard, ShardCount, A.Jobs, [&](uint64_t, const std::string& Row) { File.Out << Row << "\n"; },
            [&](const Tools::FSweepProgress& P) {
                if (A.bQuiet)
                    return;
                const double Rate = P.ElapsedS > 0.0 ? static_cast<double>(P.Done) / P.ElapsedS : 0.0;
                const double Eta = Rate > 0.0 ? static_cast<double>(P.Total - P.Done) / Rate : 0.0;
                fmt::print(stderr, "sweep: {}/{} points, {:.1f} points/s, ETA {:.0f} s\n", P.Done, P.Total, Rate, Eta);
            });
        File.Commit();
        const double Seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - Start).count();
        const uint64_t Mine = Total > Shard ? (Total - Shard + ShardCount - 1) / ShardCount : 0;
        fmt::print("wrote {} ({} of {} points{}, {:.1f} s, {:.1f} points/s with {} job{})\n", A.Csv, Mine, Total,
                   A.Shard.empty() ? "" : ", shard " + A.Shard, Seconds, Seconds > 0 ? static_cast<double>(Mine) / Seconds : 0.0, A.Jobs,
                   A.Jobs == 1 ? "" : "s");
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        throw FUsageError(E.what());
    }
    return 0;
}

/// The fields of a CSV row (commas outside double quotes, "" inside them a quote).
size_t CsvFieldCount(const std::string& Line)
{
    size_t Fields = 1;
    bool bQuoted = false;
    for (const char C : Line)
        if (C == '"')
            bQuoted = !bQuoted;
        else if (C == ',' && !bQuoted)
            ++Fields;
    return Fields;
}

/// A shard file, read a block of rows at a time and closed in between: one file open at a time, whatever N.
struct FShardReader
{
    std::string Path;
    std::streamoff Offset = 0;   ///< where its next row starts
    std::deque<std::string> Rows;
    bool bEnded = false;
};

std::string Shown(const std::string& S) { return S.size() <= 60 ? S : S.substr(0, 57) + "..."; }

std::ifstream OpenShard(const std::string& Path)
{
    std::ifstream In(Path, std::ios::binary);
    if (!In)
    {
        const int Errno = errno;
        if (Errno == EMFILE || Errno == ENFILE)
            throw std::runtime_error(fmt::format("sweep-merge: {}: out of file descriptors ({}): the process or the "
                                                 "system holds too many open files; raise `ulimit -n`",
                                                 Path, std::strerror(Errno)));
        throw FUsageError(fmt::format("sweep-merge: cannot open {}: {}", Path, std::strerror(Errno)));
    }
    return In;
}

/// The longest line of a shard [bytes] (a row is about 600 bytes).
constexpr std::streamsize MaxShardLineBytes = 1 << 20;

/// The next line of In; false at the end. A last line without its newline is a row cut short (a killed shard); a
/// line longer than MaxShardLineBytes is refused before it is held (/dev/zero has no newline).
bool NextLine(std::istream& In, const std::string& Path, std::string& Line)
{
    Line.resize(static_cast<size_t>(MaxShardLineBytes) + 1);
    In.getline(Line.data(), MaxShardLineBytes + 1);
    const std::streamsize Got = In.gcount();
    if (In.eof() && Got == 0)
        return false;
    if (In.fail() && !In.eof())
        throw FUsageError(fmt::format("sweep-merge: {}: a line longer than {} bytes (not a shard of a sweep)", Path,
                                      MaxShardLineBytes));
    if (In.eof())
        throw FUsageError(fmt::format("sweep-merge: {}: the last row is cut short (no end of line: an unfinished or "
                                      "truncated shard)",
                                      Path));
    Line.resize(static_cast<size_t>(Got - 1)); // without the newline
    return true;
}

/// Joins the shards of one sweep into the file the unsharded run writes, byte for byte: the shards' '#' lines
/// (all equal but their own "# shard: I/N" and "# grid: HASH") and header once, then the rows in point order (point
/// p is the next row of shard p % N). Every shard of the N must be there, each once, of one grid (the hash of its
/// options and files), and every point; every row has the header's fields.
int RunSweepMerge(const std::string& Csv, const std::vector<std::string>& Shards)
{
    if (Shards.empty())
        throw FUsageError("sweep-merge: give the shard CSVs (sweep --shard I/N --csv FILE)");
    std::vector<FShardReader> Files(Shards.size());
    std::string Meta, Header, Grid, GridFrom;
    uint64_t N = 0, Points = 0;
    size_t Fields = 0;
    for (const std::string& Path : Shards)
    {
        std::ifstream In = OpenShard(Path);
        std::string Line, Lines;
        while (NextLine(In, Path, Line))
        {
            Lines += Line + "\n";
            if (Line.empty() || Line[0] != '#')
                break; // the column header
            if (Lines.size() > 64 * 1024)
                throw FUsageError(fmt::format("sweep-merge: {}: more than 64 KiB of '#' lines (not a shard)", Path));
        }
        Tools::FShardHeader H;
        try
        {
            H = Tools::ParseShardHeader(Lines, Path);
        }
        catch (const Tools::FDrawbarInputError& E)
        {
            throw FUsageError(E.what());
        }
        const uint64_t I = H.Shard, Count = H.Count, MyPoints = H.Points;
        const std::string &Own = H.Meta, &MyGrid = H.Grid;
        Line = H.Header;
        if (N == 0)
        {
            N = Count, Meta = Own, Header = Line, Points = MyPoints, Grid = MyGrid, GridFrom = Path;
            Fields = CsvFieldCount(Header);
            if (N != Shards.size())
                throw FUsageError(fmt::format("sweep-merge: {} is shard {}/{}, but {} shard files were given", Path, I,
                                              N, Shards.size()));
        }
        else if (MyGrid != Grid)
            throw FUsageError(fmt::format("sweep-merge: {} and {} are shards of different grids (grid {} and {}): a "
                                          "--spec or config file changed between them; run the shards again",
                                          GridFrom, Path, Shown(Grid), Shown(MyGrid)));
        else if (Count != N || Own != Meta || Line != Header)
            throw FUsageError(fmt::format("sweep-merge: {} is not a shard of the same sweep as {} (its '#' lines or "
                                          "header differ)",
                                          Path, GridFrom));
        if (!Files[I].Path.empty())
            throw FUsageError(fmt::format("sweep-merge: {} and {} are both shard {}/{}", Files[I].Path, Path, I, N));
        Files[I].Path = Path;
        Files[I].Offset = In.tellg();
    }
    // Blocks of rows per shard: about 200,000 rows in memory in all, one file open at a time.
    const uint64_t BlockRows = std::max<uint64_t>(16, 200000 / N);
    auto Refill = [&](FShardReader& S) {
        std::ifstream In = OpenShard(S.Path);
        In.seekg(S.Offset);
        std::string Line;
        for (uint64_t K = 0; K < BlockRows; ++K)
        {
            if (!NextLine(In, S.Path, Line))
            {
                S.bEnded = true;
                break;
            }
            S.Rows.push_back(std::move(Line));
        }
        if (!S.bEnded)
            S.Offset = In.tellg();
    };
    FAtomicFile Out(Csv);
    Out.Out << Meta << Header << "\n";
    for (uint64_t P = 0; P < Points; ++P)
    {
        FShardReader& S = Files[P % N];
        if (S.Rows.empty() && !S.bEnded)
            Refill(S);
        if (S.Rows.empty())
            throw FUsageError(fmt::format("sweep-merge: {} ends before point {} (an unfinished shard?)", S.Path, P));
        const std::string Line = std::move(S.Rows.front());
        S.Rows.pop_front();
        if (Line.rfind(fmt::format("{},", P), 0) != 0)
            throw FUsageError(fmt::format("sweep-merge: {}: the row of point {} is missing", S.Path, P));
        if (CsvFieldCount(Line) != Fields)
            throw FUsageError(fmt::format("sweep-merge: {}: the row of point {} has {} fields, the header {} (a row "
                                          "cut short or mixed)",
                                          S.Path, P, CsvFieldCount(Line), Fields));
        Out.Out << Line << "\n";
    }
    for (FShardReader& S : Files)
    {
        if (S.Rows.empty() && !S.bEnded)
            Refill(S);
        if (!S.Rows.empty())
            throw FUsageError(fmt::format("sweep-merge: {} has rows after its last point", S.Path));
    }
    Out.Commit();
    fmt::print("wrote {} ({} points from {} shards)\n", Csv, Points, N);
    return 0;
}
} // namespace

void AddSweepCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine,
                      const std::vector<std::string>& Argv)
{
    static FSweepArgs A;
    A = FSweepArgs{}; // afresh at each parse (the tests run the tool in-process)
    A.Argv = Argv;
    CLI::App* S = App.add_subcommand("sweep", "a grid of drawbar points into one tidy CSV (Docs/Sweeps.md); reads "
                                              "-VehicleConfig= (Content/Simulation/tractor.json)");
    static std::map<std::string, std::string> Help = {
        {"vehicle", "maxxum,polaris (maxxum)"},
        {"config", "vehicle configuration files, as -VehicleConfig= (the shipped tractor.json)"},
        {"surface", "templates instead of a class: asphalt,concrete,gravel,mud,..."},
        {"class", "soil classes (loam)"},
        {"condition", "named conditions of the classes: firm,wet,... (firm)"},
        {"theta", "water contents instead of the conditions' [m^3/m^3]"},
        {"density", "undisturbed dry densities [Mg/m^3]"},
        {"wetness", "surface wetness [0 .. 1]"},
        {"inflation-kpa", "inflations of both axles [kPa] (the config's)"},
        {"front-inflation-kpa", "front inflations [kPa] (with --rear-inflation-kpa: their product)"},
        {"rear-inflation-kpa", "rear inflations [kPa]"},
        {"ballast-kg", "ballast at the CG [kg] (0)"},
        {"speed", "travel speeds [m/s] (2)"},
        {"slope-pct", "uphill grades [%] (0)"},
        {"mode", "set-slip or set-pull (set-slip)"},
        {"gear", "set-pull: gear index (the config's driveline.gear)"},
        {"dt", "physics step [s] (1/120)"},
        {"slips", "set-slip: slips (0.05:0.30:0.05)"},
        {"pulls", "set-pull: pulls / weight (0.1:0.8:0.05)"},
    };
    static std::map<std::string, std::string> Values;
    Values.clear();
    for (const std::string& Name : Tools::SweepOptionNames())
        S->add_option("--" + Name, Values[Name], Help[Name] + "; a comma list or FROM:TO:STEP");
    S->add_option("--spec", A.Spec, "a JSON file of the same options: {\"class\": [\"loam\", \"clay\"], ...}");
    S->add_option("--csv", A.Csv, "output CSV (out/sweep.csv)");
    S->add_option("--shard", A.Shard, "I/N: every N-th point from point I (merge with sweep-merge)");
    S->add_option("--jobs", A.Jobs, "threads (1)");
    S->add_flag("--quiet", A.bQuiet, "no progress on stderr");
    Commands.push_back({S, [S, &Engine] {
                            for (const std::string& Name : Tools::SweepOptionNames())
                                if (S->count("--" + Name) > 0)
                                    A.Options[Name] = Values[Name];
                            return RunSweepCommand(A, Engine);
                        },
                        {"the vehicle configuration of every point (as --config)",
                         "the soil class of every point (as --class; auto has no meaning here)",
                         "the surface template of every point (as --surface; mapped has no meaning here)",
                         "the class of the texture group fine, medium or coarse (as --class)"}});

    static std::string MergeCsv;
    static std::vector<std::string> Shards;
    MergeCsv.clear();
    Shards.clear();
    CLI::App* M = App.add_subcommand("sweep-merge", "join the shards of a sweep into the unsharded file, byte for byte");
    M->add_option("--csv", MergeCsv, "output CSV")->required();
    M->add_option("shards", Shards, "the shard CSVs (sweep --shard I/N)")->required();
    Commands.push_back({M, [] { return RunSweepMerge(MergeCsv, Shards); }});
}
} // namespace Acres::Cli
