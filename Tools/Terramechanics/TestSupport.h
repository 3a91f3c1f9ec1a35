// TestSupport.h: helpers shared by the test files.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <cstdint>
#include <sys/wait.h>
#include <unistd.h>

namespace Acres::Tests
{
/// The repository root (compile-time path of the checkout that built the tests).
inline std::string RepoPath(const std::string& Relative) { return std::string(ACRES_SOURCE_DIR) + "/" + Relative; }

/// What a run of the terramechanics tool gave: the exit status and stdout with stderr.
struct FToolRun
{
    int Status = -1;
    std::string Out;
};

#ifdef TERRAMECHANICS_BIN
/// Runs the terramechanics of this build with Args (a test's own fixed words, quoted by the test where needed).
inline FToolRun RunTerramechanics(const std::string& Args)
{
    const std::string Command = std::string(TERRAMECHANICS_BIN) + " " + Args + " 2>&1";
    FToolRun R;
    FILE* Pipe = ::popen(Command.c_str(), "r");
    if (!Pipe)
        return R;
    std::array<char, 4096> Buffer{};
    size_t N = 0;
    while ((N = std::fread(Buffer.data(), 1, Buffer.size(), Pipe)) > 0)
        R.Out.append(Buffer.data(), N);
    const int Raw = ::pclose(Pipe);
    R.Status = WIFEXITED(Raw) ? WEXITSTATUS(Raw) : -1;
    return R;
}
#endif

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
