// The layout rules: the core includes no engine header (only its own, the standard library's, POSIX's and the
// compiler's SSE2 intrinsics), only the loaders include nlohmann-json, and the tests mirror the sources (each core
// source X.cpp has its test file Tests/XTests.cpp in physics_tests; Docs/Testing.md).
#include "TestSupport.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <utility>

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
            // The Windows file layer (AcresPlatformFile.h) is the one file that includes the Windows API.
            const bool bWindows = H == "windows.h" && Entry.path().filename() == "AcresPlatformFileWindows.cpp";
            const bool bPlatformInterface = H == "../AcresPlatformFile.h";
            const bool bJson = H == "nlohmann/json.hpp";
            const bool bIntrinsics = H == "emmintrin.h"; // the compiler's SSE2 intrinsics (the rut footprint)
            EXPECT_TRUE(bProject || bStandard || bPosix || bWindows || bPlatformInterface || bJson || bIntrinsics) << Entry.path() << " includes " << H;
            if (bJson)
            {
                EXPECT_NE(Entry.path().filename().string().find("Config"), std::string::npos)
                    << Entry.path() << ": only the loaders include nlohmann-json";
            }
        }
    }
    EXPECT_GT(Files, 10);
}

TEST(Layout, EveryCoreSourceHasItsTestFile)
{
    // Docs/Testing.md, "Tests mirror the sources": Acres/Source/AcresCore/Private/X.cpp has Tests/XTests.cpp, built
    // into physics_tests and holding tests; and every Tests/Acres*Tests.cpp is the file of a core source.
    namespace fs = std::filesystem;
    const fs::path Private = Acres::Tests::RepoPath("Acres/Source/AcresCore/Private");
    const fs::path TestDir = Acres::Tests::RepoPath("Tools/Terramechanics/Tests");
    std::ifstream CMake(Acres::Tests::RepoPath("Tools/Terramechanics/CMakeLists.txt"));
    const std::string Lists((std::istreambuf_iterator<char>(CMake)), std::istreambuf_iterator<char>());
    std::set<std::string> Sources;
    for (const auto& Entry : fs::directory_iterator(Private))
        if (Entry.path().extension() == ".cpp")
            Sources.insert(Entry.path().stem().string());
    EXPECT_GE(Sources.size(), 14u);
    for (const std::string& S : Sources)
    {
        const fs::path File = TestDir / (S + "Tests.cpp");
        if (!fs::is_regular_file(File))
        {
            ADD_FAILURE() << S << ".cpp has no test file " << File;
            continue;
        }
        EXPECT_NE(Lists.find("Tests/" + S + "Tests.cpp"), std::string::npos) << File << " is not in physics_tests";
        std::ifstream In(File);
        const std::string Text((std::istreambuf_iterator<char>(In)), std::istreambuf_iterator<char>());
        EXPECT_NE(Text.find("\nTEST("), std::string::npos) << File << " holds no test";
    }
    for (const auto& Entry : fs::directory_iterator(TestDir))
    {
        const std::string Name = Entry.path().filename().string();
        const std::string Suffix = "Tests.cpp";
        if (Name.rfind("Acres", 0) == 0 && Name.size() > Suffix.size() &&
            Name.compare(Name.size() - Suffix.size(), Suffix.size(), Suffix) == 0)
        {
            EXPECT_EQ(Sources.count(Name.substr(0, Name.size() - Suffix.size())), 1u)
                << Name << " is named after no core source";
        }
    }
}

// The project's shape: the folders Acres, Tools, Content, Calibration and Docs at the top, and no other (build
// trees, build*/, and the tools' default out/ are made by builds and runs, and ignored by git).
TEST(Layout, TopLevelHoldsOnlyTheProjectFolders)
{
    const std::set<std::string> Allowed = {"Acres", "Tools", "Content", "Calibration", "Docs"};
    for (const auto& E : std::filesystem::directory_iterator(Acres::Tests::RepoPath("")))
    {
        if (!E.is_directory())
            continue;
        const std::string Name = E.path().filename().string();
        if (Name.empty() || Name[0] == '.' || Name.rfind("build", 0) == 0 || Name == "out")
            continue;
        EXPECT_TRUE(Allowed.count(Name) == 1) << Name << "/: a top-level folder outside the project's shape";
    }
}

// Issue 25 ("Walls"): the public headers are the laws, not the caches. The fast path's caches, hints and memos, the
// scratch that holds them (FSoilInputs) and the kernels that take them live in the core's private headers
// (Private/*Fast.h); no public type holds them, not even as opaque bytes (FRutCursor is gone, and no
// "alignas(8) unsigned char Bytes[N]" holder may come back). The rut presser and the cos/sin memo are private types.
TEST(Layout, PublicHeadersCarryNoFastPathCache)
{
    namespace fs = std::filesystem;
    const auto TextOf = [](const fs::path& File) {
        std::ifstream In(File);
        return std::string((std::istreambuf_iterator<char>(In)), std::istreambuf_iterator<char>());
    };
    const auto HeadersIn = [&](const char* Folder) {
        std::string All;
        int Count = 0;
        for (const auto& Entry : fs::directory_iterator(Acres::Tests::RepoPath(Folder)))
            if (Entry.path().extension() == ".h")
            {
                All += TextOf(Entry.path());
                ++Count;
            }
        EXPECT_GT(Count, 2) << Folder;
        return All;
    };
    // Each name a public header must not carry, and whether a private header defines it now (else it is gone).
    const std::pair<const char*, bool> Names[] = {
        {"FSinkageCache", true},      {"PrepareWheelAtSinkage", true}, {"FSolvedShear", true},
        {"FlexibleTyreSinkage", true}, {"bRigidComputed", false},      {"FHint", true},
        {"FPressMemo", true},         {"PressFootprintWith", true},    {"FindHinted", true},
        {"HintedChunk", true},        {"PrefetchRead", true},          {"ReadHint", false},
        {"ContactHint", false},       {"FRutPresser", true},           {"FPresser", false},
        {"LastWalk", false},          {"FSinCosMemo", true},           {"FRutCursor", false},
        {"FSoilInputs", true},        {"UpdateGroundUnderWheel", true}, {"PrefetchGroundUnderWheel", true},
        {"StoredAs", false},          {"MakeStored", false},           {"FVehicleStepScratch", false},
        {"FVehicleStepCaches", true}, {"FWheelBatchItem", true},
    };
    // A holder of opaque bytes: a char or std::byte array member, alignas, or aligned storage.
    const std::regex Holder(R"(\bchar\s+\w+\s*\[|std::byte\s+\w+\s*\[|\balignas\s*\(|aligned_storage|aligned_union)");
    const std::string Private = HeadersIn("Acres/Source/AcresCore/Private");
    for (const auto& Entry : fs::directory_iterator(Acres::Tests::RepoPath("Acres/Source/AcresCore/Public")))
    {
        if (Entry.path().extension() != ".h")
            continue;
        const std::string Text = TextOf(Entry.path());
        for (const auto& Name : Names)
            EXPECT_EQ(Text.find(Name.first), std::string::npos) << Entry.path() << " names " << Name.first;
        std::smatch Match;
        EXPECT_FALSE(std::regex_search(Text, Match, Holder)) << Entry.path() << " holds opaque bytes: " << Match.str();
    }
    for (const auto& [Name, bPrivate] : Names)
        EXPECT_EQ(Private.find(Name) != std::string::npos, bPrivate) << Name;
}
