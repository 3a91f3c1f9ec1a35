// The layout rules: the core includes no engine header (only its own, the standard library's, POSIX's and the
// compiler's SSE2 intrinsics), and only the loaders include nlohmann-json.
#include "TestSupport.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <set>
#include <string>

namespace
{
std::set<std::string> IncludesOf(const std::filesystem::path& File)
{
    std::ifstream In(File);
    std::set<std::string> Out;
    std::string Line;
    while (std::getline(In, Line))
    {
        const size_t Hash = Line.find_first_not_of(" \t");
        if (Hash == std::string::npos || Line[Hash] != '#')
            continue;
        const size_t Word = Line.find_first_not_of(" \t", Hash + 1);
        if (Word == std::string::npos || Line.compare(Word, 7, "include") != 0)
            continue;
        const size_t Open = Line.find_first_of("<\"", Word + 7);
        const size_t Close = Open == std::string::npos ? Open : Line.find_first_of(">\"", Open + 1);
        if (Close != std::string::npos)
            Out.insert(Line.substr(Open + 1, Close - Open - 1));
    }
    return Out;
}
} // namespace

TEST(EngineFree, NoEngineHeader)
{
    const std::filesystem::path Core = Acres::Tests::RepoPath("Acres/Source/AcresCore");
    int Files = 0;
    for (const auto& Entry : std::filesystem::recursive_directory_iterator(Core))
    {
        if (!Entry.is_regular_file() || (Entry.path().extension() != ".h" && Entry.path().extension() != ".cpp"))
            continue;
        // The Unreal module's IMPLEMENT_MODULE (Module/AcresCoreModule.cpp) is the one engine file of the module: it
        // is no part of the model, CMake does not build it into the core, and it includes nothing of the core.
        if (Entry.path().parent_path().filename() == "Module")
        {
            EXPECT_EQ(Entry.path().filename(), "AcresCoreModule.cpp");
            for (const std::string& H : IncludesOf(Entry.path()))
                EXPECT_EQ(H, "Modules/ModuleManager.h") << Entry.path();
            continue;
        }
        ++Files;
        for (const std::string& H : IncludesOf(Entry.path()))
        {
            const bool bProject = H.rfind("Acres", 0) == 0;
            const bool bStandard = H.find('.') == std::string::npos && H.find('/') == std::string::npos;
            const bool bPosix = H == "fcntl.h" || H == "unistd.h" || H == "sys/stat.h" || H == "sys/file.h"; // flock
            const bool bJson = H == "nlohmann/json.hpp";
            const bool bIntrinsics = H == "emmintrin.h"; // the compiler's SSE2 intrinsics (the rut footprint)
            EXPECT_TRUE(bProject || bStandard || bPosix || bJson || bIntrinsics) << Entry.path() << " includes " << H;
            if (bJson)
            {
                EXPECT_NE(Entry.path().filename().string().find("Config"), std::string::npos)
                    << Entry.path() << ": only the loaders include nlohmann-json";
            }
        }
    }
    EXPECT_GT(Files, 10);
}
