// TestSupport.h: helpers shared by the test files.
#pragma once

#include "AcresConfig.h"
#include "AcresWheelGround.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <istream>
#include <string>
#include <cstdint>
#if defined(_WIN32) // the windows preset builds the core's tests, which start no command (RunProcess is POSIX only)
#include <process.h>
#else
#include <cerrno>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
extern char** environ;
#endif
#if defined(ACRES_TOOL_IN_PROCESS)
#include "ToolMain.h"
#include <iostream>
#endif
#include <vector>

namespace Acres::Tests
{
/// A configuration's result holds an error containing Text.
inline bool HasError(const FConfigResult& R, const std::string& Text)
{
    for (const std::string& E : R.Errors)
        if (E.find(Text) != std::string::npos)
            return true;
    return false;
}

/// The repository root (compile-time path of the checkout that built the tests).
/// (Appended in place: GCC 12 gives a false -Warray-bounds for std::string's operator+ when the string headers
/// come from the tests' precompiled header.)
inline std::string RepoPath(const std::string& Relative)
{
    std::string Path = ACRES_SOURCE_DIR;
    Path.append("/").append(Relative);
    return Path;
}

/// The shipped tractor.json and ACRE map, loaded once per test process (they load without error: Config tests).
inline const FVehicleConfig& ShippedTractor()
{
    static const FVehicleConfig C = *LoadVehicleConfig(RepoPath("Content/Simulation/tractor.json")).Config;
    return C;
}
inline const FMapFiles& ShippedAcre()
{
    static const FMapFiles M = [] {
        FMapFiles F;
        std::vector<std::string> E;
        LoadMapFiles(RepoPath("Content/Simulation/ACRE"), F, E);
        return F;
    }();
    return M;
}

/// What a run of the terramechanics tool gave: the exit status and stdout with stderr.
struct FToolRun
{
    int Status = -1;
    std::string Out;
};

#if !defined(_WIN32)
/// Where a started program's stderr goes.
enum class EStderr
{
    Merge,   ///< into FToolRun::Out with stdout
    Discard, ///< to /dev/null (Out is then stdout alone, e.g. one JSON object)
    File     ///< to the file StderrPath
};

/// Starts Argv[0] (looked up on PATH when it has no '/') with the arguments Argv[1..] by posix_spawn, never a
/// shell, in the folder Dir ("" the test's own), with the environment plus ExtraEnv ("NAME=VALUE"); waits for it.
inline FToolRun RunProcess(const std::vector<std::string>& Argv, const std::string& Dir = "",
                           EStderr Stderr = EStderr::Merge, const std::string& StderrPath = "",
                           const std::vector<std::string>& ExtraEnv = {})
{
    FToolRun R;
    if (Argv.empty())
        return R;
    int Pipe[2];
    if (::pipe(Pipe) != 0)
        return R;
    std::vector<std::string> Words = Argv;
    std::vector<char*> ArgP;
    for (std::string& W : Words)
        ArgP.push_back(W.data());
    ArgP.push_back(nullptr);
    std::vector<std::string> Env;
    for (char** E = environ; *E; ++E)
        Env.emplace_back(*E);
    Env.insert(Env.end(), ExtraEnv.begin(), ExtraEnv.end());
    std::vector<char*> EnvP;
    for (std::string& E : Env)
        EnvP.push_back(E.data());
    EnvP.push_back(nullptr);

    posix_spawn_file_actions_t Actions;
    posix_spawn_file_actions_init(&Actions);
    posix_spawn_file_actions_addopen(&Actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&Actions, Pipe[1], 1);
    if (Stderr == EStderr::Merge)
        posix_spawn_file_actions_adddup2(&Actions, Pipe[1], 2);
    else
        posix_spawn_file_actions_addopen(&Actions, 2, Stderr == EStderr::File ? StderrPath.c_str() : "/dev/null",
                                         O_WRONLY | O_CREAT | O_TRUNC, 0600);
    posix_spawn_file_actions_addclose(&Actions, Pipe[0]);
    posix_spawn_file_actions_addclose(&Actions, Pipe[1]);
    if (!Dir.empty())
        posix_spawn_file_actions_addchdir_np(&Actions, Dir.c_str());
    pid_t Pid = -1;
    const int Error = ::posix_spawnp(&Pid, Words[0].c_str(), &Actions, nullptr, ArgP.data(), EnvP.data());
    posix_spawn_file_actions_destroy(&Actions);
    ::close(Pipe[1]);
    if (Error == 0)
    {
        std::array<char, 4096> Buffer{};
        ssize_t N = 0;
        while ((N = ::read(Pipe[0], Buffer.data(), Buffer.size())) > 0 || (N < 0 && errno == EINTR))
            if (N > 0)
                R.Out.append(Buffer.data(), static_cast<size_t>(N));
    }
    ::close(Pipe[0]);
    int Raw = 0;
    if (Error == 0 && ::waitpid(Pid, &Raw, 0) == Pid)
        R.Status = WIFEXITED(Raw) ? WEXITSTATUS(Raw) : -1;
    return R;
}

/// A test's own fixed argument words, split at spaces; a word in single quotes keeps its spaces (no other quoting,
/// no shell: "a 'b c'" is {"a", "b c"}).
inline std::vector<std::string> Words(const std::string& Line)
{
    std::vector<std::string> Out;
    std::string Word;
    bool bInWord = false, bQuoted = false;
    for (char C : Line)
    {
        if (C == '\'')
        {
            bQuoted = !bQuoted;
            bInWord = true;
        }
        else if (C == ' ' && !bQuoted)
        {
            if (bInWord)
                Out.push_back(Word);
            Word.clear();
            bInWord = false;
        }
        else
        {
            Word += C;
            bInWord = true;
        }
    }
    if (bInWord)
        Out.push_back(Word);
    return Out;
}
#endif

/// Reads a CSV's header into Header, past the '#' lines the tools' CSVs start with (version, commit, command).
inline bool ReadCsvHeader(std::istream& In, std::string& Header)
{
    while (std::getline(In, Header))
        if (Header.empty() || Header[0] != '#')
            return true;
    return false;
}

/// A folder of this test process under the system's temporary folder (the tests write nowhere else), created.
inline std::string TestOutDir(const std::string& Name)
{
    const std::filesystem::path P =
        std::filesystem::temp_directory_path() / ("acres-tests-" + std::to_string(::getpid())) / Name;
    std::filesystem::create_directories(P);
    return P.string();
}

#ifdef TERRAMECHANICS_BIN
/// Starts the terramechanics that this build made, as a process, with the argument words Args (Words), in Dir
/// ("" the test's own folder): for the tests of a real process's exit status and files.
inline FToolRun RunTerramechanicsProcess(const std::string& Args, const std::string& Dir = "",
                                         EStderr Stderr = EStderr::Merge, const std::string& StderrPath = "")
{
    std::vector<std::string> Argv = Words(Args);
    Argv.insert(Argv.begin(), TERRAMECHANICS_BIN);
    return RunProcess(Argv, Dir, Stderr, StderrPath);
}

#if defined(ACRES_TOOL_IN_PROCESS)
/// Runs the tool's entry point (Cli::ToolMain) in this process with the argument words Args (Words), in Dir ("" the
/// test's own folder), its stdout and stderr captured as a process's would be: the CLI tests' fast path (no start-up
/// of a process per run). The test process runs one test at a time (the shards are processes), so the folder and
/// the redirected descriptors are its alone while the tool runs.
inline FToolRun RunToolInProcess(const std::string& Args, const std::string& Dir = "",
                                 EStderr Stderr = EStderr::Merge, const std::string& StderrPath = "")
{
    FToolRun R;
    std::vector<std::string> Argv = Words(Args);
    Argv.insert(Argv.begin(), "terramechanics");
    std::fflush(stdout);
    std::fflush(stderr);
    std::cout.flush();
    std::cerr.flush();
    FILE* Capture = std::tmpfile();
    if (!Capture)
        return R;
    const int SavedOut = ::dup(1), SavedErr = ::dup(2);
    const int ErrFd = Stderr == EStderr::Merge ? -1
                                                : ::open(Stderr == EStderr::File ? StderrPath.c_str() : "/dev/null",
                                                         O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(::fileno(Capture), 1);
    ::dup2(Stderr == EStderr::Merge ? ::fileno(Capture) : ErrFd, 2);
    std::error_code Ec;
    const std::filesystem::path Before = std::filesystem::current_path(Ec);
    if (!Dir.empty())
        std::filesystem::current_path(Dir, Ec);
    if (!Ec)
    {
        try
        {
            R.Status = Cli::ToolMain(Argv);
        }
        catch (...)
        {
            R.Status = -1; // ToolMain maps every error to a status: an escape is a test failure
        }
    }
    std::fflush(stdout);
    std::fflush(stderr);
    std::cout.flush();
    std::cerr.flush();
    std::filesystem::current_path(Before, Ec);
    ::dup2(SavedOut, 1);
    ::dup2(SavedErr, 2);
    ::close(SavedOut);
    ::close(SavedErr);
    if (ErrFd >= 0)
        ::close(ErrFd);
    std::rewind(Capture);
    std::array<char, 4096> Buffer{};
    size_t N = 0;
    while ((N = std::fread(Buffer.data(), 1, Buffer.size(), Capture)) > 0)
        R.Out.append(Buffer.data(), N);
    std::fclose(Capture);
    return R;
}

/// The tool with the argument words Args: in-process (RunToolInProcess).
inline FToolRun RunTerramechanics(const std::string& Args) { return RunToolInProcess(Args); }

/// The same in the folder Dir (its default outputs under out/ land there).
inline FToolRun RunTerramechanicsIn(const std::string& Dir, const std::string& Args)
{
    return RunToolInProcess(Args, Dir);
}
#else
inline FToolRun RunTerramechanics(const std::string& Args) { return RunTerramechanicsProcess(Args); }
inline FToolRun RunTerramechanicsIn(const std::string& Dir, const std::string& Args)
{
    return RunTerramechanicsProcess(Args, Dir);
}
#endif
#endif

/// The markers of a generated section of a document (Docs/Config.md: the key tables of ConfigKeyReference).
inline constexpr const char* GeneratedBegin =
    "<!-- BEGIN generated by `physics_tests --export-config-reference Docs/Config.md`: do not edit by hand -->\n";
inline constexpr const char* GeneratedEnd = "<!-- END generated -->\n";

/// Doc with the text between its markers replaced by Section; false with a message when a marker is missing.
inline bool ReplaceGeneratedSection(const std::string& Doc, const std::string& Section, std::string& Out,
                                    std::string& Error)
{
    const size_t Begin = Doc.find(GeneratedBegin), End = Doc.find(GeneratedEnd);
    if (Begin == std::string::npos || End == std::string::npos || End < Begin)
    {
        Error = "the document has no generated section (its BEGIN and END markers)";
        return false;
    }
    const size_t From = Begin + std::char_traits<char>::length(GeneratedBegin);
    Out = Doc.substr(0, From) + "\n" + Section + "\n" + Doc.substr(End);
    return true;
}

/// A fresh folder under the system's temporary folder, removed with the object.
struct FTempDir
{
    std::filesystem::path Path;
    explicit FTempDir(const std::string& Name)
        : Path(std::filesystem::temp_directory_path() /
               (Name + "-" + std::to_string(::getpid()) + "-" + std::to_string(reinterpret_cast<uintptr_t>(this))))
    {
        std::filesystem::remove_all(Path);
        std::filesystem::create_directories(Path);
    }
    ~FTempDir() { std::filesystem::remove_all(Path); }
    std::string operator/(const std::string& File) const { return (Path / File).string(); }
};
} // namespace Acres::Tests
