#include "Plot.h"

#include "AcresFileIO.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <sstream>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace Acres::Tools
{
namespace
{
bool HasControlCharacter(const std::string& S)
{
    for (unsigned char C : S)
        if (C < 0x20 || C == 0x7f)
            return true;
    return false;
}

std::string SingleQuoted(const std::string& S)
{
    std::string Out = "'";
    for (char C : S)
    {
        Out += C;
        if (C == '\'')
            Out += '\''; // '' is a ' inside a single-quoted gnuplot string
    }
    return Out + "'";
}

// A whole PNG: the 8-byte signature at the start and the IEND chunk (length 0, "IEND", CRC AE 42 60 82) at the end.
bool IsWholePng(const std::string& Path, std::string& Why)
{
    struct stat St{};
    if (::stat(Path.c_str(), &St) != 0)
    {
        Why = "not written";
        return false;
    }
    if (!S_ISREG(St.st_mode))
    {
        Why = "not a regular file (a device or a FIFO cannot hold a plot)";
        return false;
    }
    std::ifstream In(Path, std::ios::binary);
    char Head[8] = {}, Tail[12] = {};
    static const unsigned char Signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    static const unsigned char End[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
    if (St.st_size < 20 || !In.read(Head, 8) || !In.seekg(-12, std::ios::end) || !In.read(Tail, 12) ||
        std::memcmp(Head, Signature, 8) != 0 || std::memcmp(Tail, End, 12) != 0)
    {
        Why = "cut short or not a PNG (" + std::to_string(St.st_size) + " bytes; is the disk full?)";
        return false;
    }
    return true;
}

// The gnuplot executable on the PATH, or empty.
std::string FindGnuplot()
{
    const char* Path = std::getenv("PATH");
    std::string Dirs = Path ? Path : "/usr/local/bin:/usr/bin:/bin";
    size_t Start = 0;
    while (Start <= Dirs.size())
    {
        const size_t Colon = std::min(Dirs.find(':', Start), Dirs.size());
        std::string Dir = Dirs.substr(Start, Colon - Start);
        if (Dir.empty())
            Dir = ".";
        const std::string Candidate = Dir + "/gnuplot";
        struct stat St{};
        if (::stat(Candidate.c_str(), &St) == 0 && S_ISREG(St.st_mode) && ::access(Candidate.c_str(), X_OK) == 0)
            return Candidate;
        Start = Colon + 1;
    }
    return {};
}

// Runs gnuplot on a script file with an argument vector (no shell); stdout and stderr into Output. The exit status,
// or -1 when gnuplot could not be started.
int RunGnuplot(const std::string& Program, const std::string& Script, std::string& Output)
{
    int Pipe[2];
    if (::pipe2(Pipe, O_CLOEXEC) != 0)
        return -1;
    posix_spawn_file_actions_t Actions;
    posix_spawn_file_actions_init(&Actions);
    posix_spawn_file_actions_addopen(&Actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&Actions, Pipe[1], 1);
    posix_spawn_file_actions_adddup2(&Actions, Pipe[1], 2);
    std::string Arg0 = "gnuplot", Arg1 = Script;
    char* Argv[] = {Arg0.data(), Arg1.data(), nullptr};
    pid_t Child = -1;
    const int Spawned = ::posix_spawn(&Child, Program.c_str(), &Actions, nullptr, Argv, environ);
    posix_spawn_file_actions_destroy(&Actions);
    ::close(Pipe[1]);
    if (Spawned != 0)
    {
        ::close(Pipe[0]);
        Output = std::string("cannot start gnuplot: ") + std::strerror(Spawned);
        return -1;
    }
    char Buffer[512];
    for (;;)
    {
        const ssize_t N = ::read(Pipe[0], Buffer, sizeof Buffer);
        if (N > 0)
            Output.append(Buffer, static_cast<size_t>(N));
        else if (N == 0 || errno != EINTR)
            break;
    }
    ::close(Pipe[0]);
    int Status = 0;
    while (::waitpid(Child, &Status, 0) < 0)
        if (errno != EINTR)
            return -1;
    return WIFEXITED(Status) ? WEXITSTATUS(Status) : -1;
}
} // namespace

std::optional<std::string> GnuplotQuote(const std::string& Path)
{
    if (Path.empty() || HasControlCharacter(Path))
        return std::nullopt;
    return SingleQuoted(Path);
}

std::string GnuplotQuoteText(const std::string& Text)
{
    std::string Clean = Text;
    for (char& C : Clean)
        if (static_cast<unsigned char>(C) < 0x20 || C == 0x7f)
            C = ' ';
    return SingleQuoted(Clean);
}

std::optional<std::string> CheckPlotPath(const std::string& Path)
{
    if (Path.empty())
        return "an empty path";
    if (HasControlCharacter(Path))
        return "a control character (a newline, a tab, ...) in the path: gnuplot cannot be given it safely";
    return std::nullopt;
}

bool HaveGnuplot() { return !FindGnuplot().empty(); }

namespace
{
// A private temporary folder (mkdtemp: mode 0700, a fresh name), removed with its files at the end.
struct FPrivateFolder
{
    std::string Path;
    FPrivateFolder(const FPrivateFolder&) = delete;
    FPrivateFolder& operator=(const FPrivateFolder&) = delete;
    FPrivateFolder() = default;
    ~FPrivateFolder()
    {
        std::error_code Ec;
        if (!Path.empty())
            std::filesystem::remove_all(Path, Ec); // does not follow links; the folder is ours alone
    }
};

bool MakePrivateFolder(FPrivateFolder& Out, std::string& Error)
{
    std::error_code Ec;
    std::filesystem::path Base = std::filesystem::temp_directory_path(Ec); // $TMPDIR, else /tmp
    if (Ec)
        Base = "/tmp";
    Base = std::filesystem::absolute(Base, Ec);
    std::string Pattern = (Base / "acres-plot-XXXXXX").string();
    if (HasControlCharacter(Pattern))
    {
        Error = "the temporary folder (TMPDIR) has a control character in its name";
        return false;
    }
    if (!::mkdtemp(Pattern.data()))
    {
        Error = Pattern + ": cannot make a private temporary folder: " + std::strerror(errno);
        return false;
    }
    Out.Path = Pattern;
    return true;
}

// A new file in Folder by mkstemp (O_EXCL, mode 0600) holding Text; its path, or nullopt with a message.
std::optional<std::string> WriteTemp(const std::string& Folder, const char* Stem, const std::string& Text,
                                     std::string& Error)
{
    std::string Name = Folder + "/" + Stem + "-XXXXXX";
    const int Fd = ::mkostemp(Name.data(), O_CLOEXEC);
    if (Fd < 0)
    {
        Error = Name + ": cannot make a temporary file: " + std::strerror(errno);
        return std::nullopt;
    }
    size_t Done = 0;
    while (Done < Text.size())
    {
        const ssize_t N = ::write(Fd, Text.data() + Done, Text.size() - Done);
        if (N < 0 && errno == EINTR)
            continue;
        if (N <= 0)
        {
            Error = Name + ": write failed: " + std::strerror(errno) + " (is the disk full?)";
            ::close(Fd);
            return std::nullopt;
        }
        Done += static_cast<size_t>(N);
    }
    if (::close(Fd) != 0)
    {
        Error = Name + ": close failed: " + std::strerror(errno);
        return std::nullopt;
    }
    return Name;
}

// A path as written into a kept script: a relative one that gnuplot could read as something else ('$' datablock,
// '<' command, '|' pipe, '-' inline data, ...) gets "./" in front.
std::string ScriptPath(const std::string& Path)
{
    const unsigned char C = Path.empty() ? 0 : static_cast<unsigned char>(Path[0]);
    const bool bPlain = std::isalnum(C) || C == '/' || C == '.' || C == '_';
    return *GnuplotQuote(bPlain ? Path : "./" + Path);
}

// The gnuplot script of a plot with the PNG at Png and the data at Data (both already quoted).
std::string ScriptText(const FPlot& Plot, const std::string& Png, const std::string& Data)
{
    std::ostringstream S;
    S << "set terminal pngcairo size " << Plot.WidthPx << "," << Plot.HeightPx << " noenhanced font 'DejaVu Sans,11'\n";
    S << "set output " << Png << "\n";
    // A title wider than the chart is cut at both ends: at 11 pt a character takes about 8 px of the plot
    // area's width, so a longer title gets a smaller font (not below 7 pt) instead.
    const size_t Fits = static_cast<size_t>(std::max(20, (Plot.WidthPx - 60) / 8));
    S << "set title " << GnuplotQuoteText(Plot.Title);
    if (Plot.Title.size() > Fits)
        S << " font '," << std::max<size_t>(7, 11 * Fits / Plot.Title.size()) << "'";
    S << "\n";
    S << "set xlabel " << GnuplotQuoteText(Plot.XLabel) << "\nset ylabel " << GnuplotQuoteText(Plot.YLabel) << "\n";
    if (!Plot.Y2Label.empty())
        S << "set y2label " << GnuplotQuoteText(Plot.Y2Label) << "\nset y2tics\nset ytics nomirror\n";
    S << "set grid\nset key left top\n" << Plot.Extra << "\n";
    if (!Plot.Series.empty())
        S << "plot ";
    for (size_t I = 0; I < Plot.Series.size(); ++I)
    {
        const FPlotSeries& P = Plot.Series[I];
        S << (I ? ", " : "") << Data;
        if (P.Index >= 0)
            S << " index " << P.Index;
        S << " using ";
        if (P.Using.empty())
            S << P.XColumn << ":" << P.YColumn;
        else
            S << P.Using;
        S << " with " << P.Style << " axes " << P.Axis << " title " << GnuplotQuoteText(P.Title);
    }
    S << "\n";
    return S.str();
}
} // namespace

bool RenderPlot(const FPlot& Plot, const std::string& PngPath, std::string& Error)
{
    for (const std::string* P : {&PngPath, &Plot.DataPath})
        if (P == &PngPath || !P->empty())
            if (const auto Why = CheckPlotPath(*P))
            {
                Error = "plot path refused: " + *Why;
                return false;
            }
    const std::string Gnuplot = FindGnuplot();
    if (Gnuplot.empty())
    {
        Error = "gnuplot not found on the PATH (install the Debian package gnuplot-nox)";
        return false;
    }
    FPrivateFolder Folder;
    if (!MakePrivateFolder(Folder, Error))
        return false;
    const auto Data = WriteTemp(Folder.Path, "data", Plot.DataText, Error);
    const auto TempPng = Data ? WriteTemp(Folder.Path, "png", "", Error) : std::nullopt;
    if (!TempPng)
        return false;
    const auto Script = WriteTemp(Folder.Path, "gp", ScriptText(Plot, *GnuplotQuote(*TempPng), *GnuplotQuote(*Data)),
                                  Error);
    if (!Script)
        return false;
    std::string Output;
    const int Status = RunGnuplot(Gnuplot, *Script, Output);
    std::string Why;
    if (Status != 0)
    {
        Error = "gnuplot failed on the script of " + PngPath + " (status " + std::to_string(Status) + "): " + Output;
        return false;
    }
    if (!IsWholePng(*TempPng, Why))
    {
        Error = PngPath + ": " + Why + (Output.empty() ? "" : "; gnuplot said: " + Output);
        return false;
    }
    std::ifstream In(*TempPng, std::ios::binary);
    const std::string Png((std::istreambuf_iterator<char>(In)), std::istreambuf_iterator<char>());
    if (!In.good() && !In.eof())
    {
        Error = PngPath + ": cannot read gnuplot's image back";
        return false;
    }
    // The kept files first, the PNG last: a PNG beside a stale script would claim to be reproduced by it.
    if (!Plot.DataPath.empty() && !WriteFileAtomic(Plot.DataPath, Plot.DataText, Error))
        return false;
    if (Plot.bKeepScript &&
        !WriteFileAtomic(PngPath + ".gp",
                         ScriptText(Plot, ScriptPath(PngPath), ScriptPath(Plot.DataPath.empty() ? "-" : Plot.DataPath)),
                         Error))
        return false;
    return WriteFileAtomic(PngPath, Png, Error);
}
} // namespace Acres::Tools
