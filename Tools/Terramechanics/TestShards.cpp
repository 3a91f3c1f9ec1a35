// TestShards.cpp: physics_tests as parallel GoogleTest shards (TestShards.h).
#include "TestShards.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace Acres::Tests
{
namespace
{
constexpr int MaxJobs = 8;

int JobCount()
{
    if (const char* Jobs = std::getenv("ACRES_TEST_JOBS"))
    {
        char* End = nullptr;
        const long N = std::strtol(Jobs, &End, 10);
        if (End != Jobs && *End == '\0' && N >= 1)
            return static_cast<int>(std::min<long>(N, MaxJobs));
        std::fprintf(stderr, "physics_tests: ACRES_TEST_JOBS=%.40s is not a count from 1 to %d: running in-process\n", Jobs,
                     MaxJobs);
        return 1;
    }
    const unsigned Cores = std::thread::hardware_concurrency();
    return static_cast<int>(std::clamp(Cores == 0 ? 1u : Cores, 1u, static_cast<unsigned>(MaxJobs)));
}

struct FShard
{
    pid_t Pid = -1;
    std::string LogPath;    ///< the shard's stdout and stderr (shard 0 writes to ours, live)
    std::string ResultPath; ///< "PASSED FAILED" written by the child (physics_tests.cpp)
};
} // namespace

bool ShouldRunAsShards(int Argc)
{
    return Argc == 1 && std::getenv("GTEST_TOTAL_SHARDS") == nullptr && JobCount() > 1;
}

int RunAsShards(const char* Self)
{
    std::error_code Ec;
    std::string Exe = std::filesystem::read_symlink("/proc/self/exe", Ec).string();
    if (Ec)
        Exe = Self;
    const int Jobs = JobCount();
    const std::filesystem::path Base = std::filesystem::temp_directory_path(Ec);
    std::string Dir = (Base / "acres-test-shards-XXXXXX").string();
    if (Ec || !::mkdtemp(Dir.data()))
    {
        std::perror("physics_tests: a folder for the shards' logs");
        return 1;
    }
    std::printf("physics_tests: %d shards in parallel (ACRES_TEST_JOBS=1 runs in-process)\n", Jobs);
    std::fflush(stdout);

    std::vector<FShard> Shards(static_cast<size_t>(Jobs));
    for (int I = 0; I < Jobs; ++I)
    {
        FShard& S = Shards[static_cast<size_t>(I)];
        S.LogPath = Dir + "/shard-" + std::to_string(I) + ".log";
        S.ResultPath = Dir + "/shard-" + std::to_string(I) + ".result";
        std::vector<std::string> Env;
        for (char** E = environ; *E; ++E)
            if (std::strncmp(*E, "GTEST_TOTAL_SHARDS=", 19) != 0 && std::strncmp(*E, "GTEST_SHARD_INDEX=", 18) != 0 &&
                std::strncmp(*E, "ACRES_TEST_SHARD_RESULT=", 24) != 0)
                Env.emplace_back(*E);
        Env.push_back("GTEST_TOTAL_SHARDS=" + std::to_string(Jobs));
        Env.push_back("GTEST_SHARD_INDEX=" + std::to_string(I));
        Env.push_back("ACRES_TEST_SHARD_RESULT=" + S.ResultPath);
        std::vector<char*> EnvP;
        for (std::string& E : Env)
            EnvP.push_back(E.data());
        EnvP.push_back(nullptr);
        std::string Arg0 = Exe;
        char* ArgV[] = {Arg0.data(), nullptr};

        posix_spawn_file_actions_t Actions;
        posix_spawn_file_actions_init(&Actions);
        posix_spawn_file_actions_addopen(&Actions, 0, "/dev/null", O_RDONLY, 0);
        if (I > 0)
        {
            posix_spawn_file_actions_addopen(&Actions, 1, S.LogPath.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
            posix_spawn_file_actions_adddup2(&Actions, 1, 2);
        }
        const int Error = posix_spawn(&S.Pid, Exe.c_str(), &Actions, nullptr, ArgV, EnvP.data());
        posix_spawn_file_actions_destroy(&Actions);
        if (Error != 0)
        {
            std::fprintf(stderr, "physics_tests: could not start shard %d: %s\n", I, std::strerror(Error));
            S.Pid = -1;
        }
    }

    long Passed = 0, Failed = 0;
    bool bBroken = false;
    for (int I = 0; I < Jobs; ++I)
    {
        FShard& S = Shards[static_cast<size_t>(I)];
        int Status = 0;
        if (S.Pid < 0 || ::waitpid(S.Pid, &Status, 0) < 0)
        {
            bBroken = true;
            continue;
        }
        if (I > 0)
        {
            std::ifstream Log(S.LogPath);
            std::cout << Log.rdbuf();
            std::cout.flush();
        }
        long P = -1, F = -1;
        std::ifstream Result(S.ResultPath);
        if (!(Result >> P >> F) || P < 0 || F < 0)
        {
            std::printf("physics_tests: shard %d of %d ended without its result (%s %d)\n", I, Jobs,
                        WIFSIGNALED(Status) ? "killed by signal" : "exit status",
                        WIFSIGNALED(Status) ? WTERMSIG(Status) : WEXITSTATUS(Status));
            bBroken = true;
            continue;
        }
        Passed += P;
        Failed += F;
        if (F == 0 && !(WIFEXITED(Status) && WEXITSTATUS(Status) == 0))
            bBroken = true;
    }
    std::filesystem::remove_all(Dir, Ec);
    std::fflush(stdout);
    if (bBroken && Failed == 0)
        Failed = 1; // a shard that crashed or could not start is a failure, never a pass
    std::printf("%ld passed, %ld failed\n", Passed, Failed);
    return Failed > 0 ? 1 : 0;
}
} // namespace Acres::Tests
