// The layout rules: the core includes no engine header, and only the loaders include nlohmann-json.
#include "TestSupport.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <regex>
#include <set>
#include <string>

namespace
{
std::set<std::string> IncludesOf(const std::filesystem::path& File)
{
    std::ifstream In(File);
    std::set<std::string> Out;
    std::string Line;
    const std::regex Include(R"(^\s*#\s*include\s*[<"]([^>"]+)[>"])");
    std::smatch M;
    while (std::getline(In, Line))
        if (std::regex_search(Line, M, Include))
            Out.insert(M[1]);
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
        ++Files;
        for (const std::string& H : IncludesOf(Entry.path()))
        {
            const bool bProject = H.rfind("Acres", 0) == 0;
            const bool bStandard = H.find('.') == std::string::npos && H.find('/') == std::string::npos;
            const bool bPosix = H == "fcntl.h" || H == "unistd.h" || H == "sys/stat.h";
            const bool bJson = H == "nlohmann/json.hpp";
            EXPECT_TRUE(bProject || bStandard || bPosix || bJson) << Entry.path() << " includes " << H;
            if (bJson)
            {
                EXPECT_NE(Entry.path().filename().string().find("Config"), std::string::npos)
                    << Entry.path() << ": only the loaders include nlohmann-json";
            }
        }
    }
    EXPECT_GT(Files, 10);
}
