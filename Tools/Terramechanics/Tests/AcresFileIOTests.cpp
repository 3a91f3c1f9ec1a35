// Tests of AcresFileIO: ReadWholeFile and WriteFileAtomic round trips, replacement, the temporary name and the
// messages. The hostile cases (planted links, special files, a second writer, stale temporary files) are in
// HostileInputTests.cpp.
#include "AcresFileIO.h"

#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <unistd.h>

using namespace Acres;

namespace
{
std::string FreshDir(const std::string& Name)
{
    const std::filesystem::path P =
        std::filesystem::temp_directory_path() / ("acres-fileio-" + Name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(P);
    std::filesystem::create_directories(P);
    return P.string();
}

size_t EntriesIn(const std::string& Dir)
{
    size_t N = 0;
    for ([[maybe_unused]] const auto& E : std::filesystem::directory_iterator(Dir))
        ++N;
    return N;
}
} // namespace

TEST(FileIO, EveryByteRoundTrips)
{
    const std::string Dir = FreshDir("bytes");
    std::string All;
    for (int Repeat = 0; Repeat < 3; ++Repeat)
        for (int B = 0; B < 256; ++B)
            All.push_back(static_cast<char>(B)); // NUL, CR, LF, 0xFF: binary, no text translation
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Dir + "/all.bin", All, Error)) << Error;
    const auto Back = ReadWholeFile(Dir + "/all.bin", Error);
    ASSERT_TRUE(Back.has_value()) << Error;
    EXPECT_EQ(Back->size(), 768u);
    EXPECT_TRUE(*Back == All);
    // An empty file is a file of no bytes, not a failure.
    ASSERT_TRUE(WriteFileAtomic(Dir + "/empty.bin", "", Error)) << Error;
    const auto Empty = ReadWholeFile(Dir + "/empty.bin", Error);
    ASSERT_TRUE(Empty.has_value()) << Error;
    EXPECT_TRUE(Empty->empty());
    std::filesystem::remove_all(Dir);
}

TEST(FileIO, ASecondWriteReplacesTheFileAndLeavesNoTemporaryFile)
{
    const std::string Dir = FreshDir("replace");
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Dir + "/state.bin", std::string(10000, 'a'), Error)) << Error;
    ASSERT_TRUE(WriteFileAtomic(Dir + "/state.bin", "short", Error)) << Error;
    const auto Back = ReadWholeFile(Dir + "/state.bin", Error);
    ASSERT_TRUE(Back.has_value()) << Error;
    EXPECT_EQ(*Back, "short"); // replaced, not overwritten in place (no tail of the longer file)
    EXPECT_EQ(EntriesIn(Dir), 1u); // no temporary file and no lock file beside it
    std::filesystem::remove_all(Dir);
}

TEST(FileIO, TemporaryNameIsAHiddenFileBesideTheTarget)
{
    EXPECT_EQ(AtomicTempPattern("/saves/farm.acres"), "/saves/.farm.acres.acres-tmp-XXXXXX");
    EXPECT_EQ(AtomicTempPattern("farm.acres"), "./.farm.acres.acres-tmp-XXXXXX");
    EXPECT_EQ(AtomicTempPattern("/farm.acres"), "//.farm.acres.acres-tmp-XXXXXX");
}

TEST(FileIO, FailuresNameThePathAndWriteNothing)
{
    std::string Error;
    EXPECT_FALSE(ReadWholeFile("/nonexistent/acres/state.bin", Error).has_value());
    EXPECT_EQ(Error.rfind("/nonexistent/acres/state.bin: cannot open", 0), 0u) << Error;
    Error.clear();
    EXPECT_FALSE(WriteFileAtomic("/nonexistent/acres/state.bin", "x", Error));
    EXPECT_NE(Error.find("/nonexistent/acres/state.bin"), std::string::npos) << Error;
    EXPECT_FALSE(std::filesystem::exists("/nonexistent/acres"));
    Error.clear();
    EXPECT_FALSE(WriteFileAtomic("", "x", Error));
    EXPECT_EQ(Error, "(empty path): not a file name");
    const std::string Dir = FreshDir("folder");
    EXPECT_FALSE(WriteFileAtomic(Dir + "/", "x", Error));
    EXPECT_EQ(Error, Dir + "/: not a file name");
    EXPECT_EQ(EntriesIn(Dir), 0u);
    std::filesystem::remove_all(Dir);
}
