// physics_tests: every test of the project (GoogleTest underneath; --gtest_filter works).
// The last line is exactly "N passed, M failed"; the exit status is non-zero when M > 0.
//   physics_tests --export-soils PATH   writes the soil library copy and exits.
//   physics_tests --export-config-reference Docs/Config.md   rewrites its generated key tables and exits.
#include "AcresConfig.h"
#include "AcresFileIO.h"
#include "SoilLibraryFile.h"
#include "TestShards.h"
#include "TestSupport.h"

#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

int main(int Argc, char** Argv)
{
    for (int I = 1; I < Argc; ++I)
    {
        if (std::strcmp(Argv[I], "--export-configs") == 0 && I + 1 < Argc)
        {
            // Writes DIR/tractor.json and DIR/polaris.json from the built-in defaults.
            const std::string Dir = Argv[I + 1];
            Acres::FVehicleConfig Polaris = Acres::DefaultMaxxumConfig();
            Polaris.Vehicle = Acres::DefaultPolarisParameters();
            std::string Error;
            if (!Acres::WriteFileAtomic(Dir + "/tractor.json", Acres::VehicleConfigJson(Acres::DefaultMaxxumConfig(), false), Error) ||
                !Acres::WriteFileAtomic(Dir + "/polaris.json", Acres::VehicleConfigJson(Polaris, true), Error))
            {
                std::fprintf(stderr, "physics_tests: %s\n", Error.c_str());
                return 1;
            }
            std::printf("wrote %s/tractor.json and %s/polaris.json\n", Dir.c_str(), Dir.c_str());
            return 0;
        }
        if (std::strcmp(Argv[I], "--export-config-reference") == 0 && I + 1 < Argc)
        {
            // Rewrites the generated key tables of Docs/Config.md (between its markers) from the loader's tables.
            std::string Error;
            const std::optional<std::string> Doc = Acres::ReadWholeFile(Argv[I + 1], Error);
            std::string Out;
            if (!Doc || !Acres::Tests::ReplaceGeneratedSection(*Doc, Acres::ConfigKeyReference(), Out, Error) ||
                !Acres::WriteFileAtomic(Argv[I + 1], Out, Error))
            {
                std::fprintf(stderr, "physics_tests: %s\n", Error.c_str());
                return 1;
            }
            std::printf("wrote %s\n", Argv[I + 1]);
            return 0;
        }
        if (std::strcmp(Argv[I], "--export-soils") == 0)
        {
            if (I + 1 >= Argc)
            {
                std::fprintf(stderr, "physics_tests: --export-soils needs a PATH\n");
                return 2;
            }
            std::string Error;
            // The spec's path (the staged plugin's Acres/Content/Simulation/) may not exist yet: create its folder.
            const std::filesystem::path Parent = std::filesystem::path(Argv[I + 1]).parent_path();
            std::error_code Made;
            if (!Parent.empty())
                std::filesystem::create_directories(Parent, Made);
            if (Made)
                Error = Parent.string() + ": cannot create the folder (" + Made.message() + ")";
            if (Made || !Acres::WriteFileAtomic(Argv[I + 1], Acres::Tools::SoilLibraryText(), Error))
            {
                std::fprintf(stderr, "physics_tests: %s\n", Error.c_str());
                return 1;
            }
            std::printf("wrote %s\n", Argv[I + 1]);
            return 0;
        }
    }
    if (Acres::Tests::ShouldRunAsShards(Argc))
        return Acres::Tests::RunAsShards(Argv[0]); // one GoogleTest shard per core (TestShards.h)
    testing::InitGoogleTest(&Argc, Argv);
    const int Result = RUN_ALL_TESTS();
    std::error_code Ec; // the tests' outputs (TestOutDir): nothing of a run stays behind
    std::filesystem::remove_all(std::filesystem::temp_directory_path() / ("acres-tests-" + std::to_string(::getpid())), Ec);
#ifdef GTEST_FLAG_GET
    const bool bListOnly = GTEST_FLAG_GET(list_tests);
#else
    const bool bListOnly = testing::GTEST_FLAG(list_tests);
#endif
    if (bListOnly)
        return Result; // the listing alone (CTest's gtest_discover_tests reads it)
    const testing::UnitTest& Unit = *testing::UnitTest::GetInstance();
    const int Failed = Unit.failed_test_count();
    std::fflush(stdout);
    if (const char* ResultPath = std::getenv("ACRES_TEST_SHARD_RESULT"))
    {
        // A shard of RunAsShards: the counts go to the parent, which prints the one summary line.
        std::ofstream(ResultPath) << Unit.successful_test_count() << ' ' << Failed << '\n';
        return (Failed > 0 || Result != 0) ? 1 : 0;
    }
    std::printf("%d passed, %d failed\n", Unit.successful_test_count(), Failed);
    return (Failed > 0 || Result != 0) ? 1 : 0;
}
