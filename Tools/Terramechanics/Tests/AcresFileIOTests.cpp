// Tests of AcresFileIO: ReadWholeFile and WriteFileAtomic round trips, replacement, the temporary name, the lock and
// the messages, through the platform layer (AcresPlatformFile.h): this file is also built for Windows and run under
// Wine (Tools/Terramechanics/windows_tests.sh), so it includes no POSIX header outside the POSIX-only tests. More
// hostile cases (planted links, special files, stale temporary files) are in HostileInputTests.cpp.
#include "AcresFileIO.h"
#include "AcresPlatformFile.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#if !defined(_WIN32)
#include <csignal>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

using namespace Acres;

namespace
{
std::string FreshDir(const std::string& Name)
{
    // Unique per run without a process id call: the clock's ticks at the first call.
    static const auto Run = std::chrono::steady_clock::now().time_since_epoch().count();
    const std::filesystem::path P =
        std::filesystem::temp_directory_path() / ("acres-fileio-" + Name + "-" + std::to_string(Run));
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

std::string ReadAll(const std::string& Path)
{
    std::string Error;
    return ReadWholeFile(Path, Error).value_or("(unreadable: " + Error + ")");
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

TEST(FileIO, TemporaryNameIsShortHiddenAndBesideTheTarget)
{
    // FOLDER/.acres-HHHHHHHH-XXXXXX: 22 characters whatever the target's length (Issue 24: a name near the limit).
    const std::string Short = AtomicTempPattern("/saves/farm.acres");
    EXPECT_EQ(Short.rfind("/saves/.acres-", 0), 0u) << Short;
    EXPECT_EQ(Short.size(), std::string("/saves/").size() + 22) << Short;
    EXPECT_EQ(Short.substr(Short.size() - 7), "-XXXXXX");
    const std::string Long = AtomicTempPattern("/saves/" + std::string(250, 'f') + ".frm");
    EXPECT_EQ(Long.size(), Short.size()) << Long;
    EXPECT_NE(Long, Short); // each target has its own (its stale files are its own to remove)
    EXPECT_EQ(AtomicTempPattern("farm.acres").rfind("./.acres-", 0), 0u);
    EXPECT_EQ(AtomicTempPattern("/farm.acres").rfind("//.acres-", 0), 0u);
    EXPECT_EQ(AtomicTempPattern("/a/farm.acres").substr(3), Short.substr(7)); // the folder does not change the name
}

TEST(FileIO, AFolderIsRefusedAndLeftAsItWas)
{
    const std::string Dir = FreshDir("refuse");
    std::filesystem::create_directories(Dir + "/save.frm/inside");
    std::string Error;
    EXPECT_FALSE(WriteFileAtomic(Dir + "/save.frm", "state", Error));
    EXPECT_EQ(Error, Dir + "/save.frm: is not a regular file (a folder): refused");
    EXPECT_TRUE(std::filesystem::is_directory(Dir + "/save.frm/inside"));
    EXPECT_EQ(EntriesIn(Dir), 1u); // no temporary file
    std::filesystem::remove_all(Dir);
}

TEST(FileIO, AWritersLockMakesASecondSaveWaitThenLose)
{
    const std::string Dir = FreshDir("lock"), Save = Dir + "/state.frm";
    std::string Error, Why;
    ASSERT_TRUE(WriteFileAtomic(Save, "first", Error)) << Error;
    PlatformFile::FFile Held; // another save holds the target's lock
    ASSERT_EQ(PlatformFile::TryLockTarget(Save, Held, Why), PlatformFile::ELock::Taken) << Why;
    const auto Start = std::chrono::steady_clock::now();
    EXPECT_FALSE(WriteFileAtomic(Save, "second", Error, 0.2));
    EXPECT_GE(std::chrono::steady_clock::now() - Start, std::chrono::milliseconds(200));
    EXPECT_NE(Error.find("this save lost and wrote nothing"), std::string::npos) << Error;
    ASSERT_TRUE(PlatformFile::Close(Held, Why)) << Why;
    EXPECT_EQ(ReadAll(Save), "first");
    EXPECT_TRUE(WriteFileAtomic(Save, "third", Error, 0.2)) << Error; // released: the next save goes through
    EXPECT_EQ(ReadAll(Save), "third");
    EXPECT_EQ(EntriesIn(Dir), 1u);
    std::filesystem::remove_all(Dir);
}

TEST(FileIO, TheOldFileIsKeptWhenTheNewOneCannotBeWritten)
{
    const std::string Dir = FreshDir("keep"), Save = Dir + "/state.frm";
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Save, "old state", Error)) << Error;
#if defined(_WIN32)
    // Windows: a reader that has the file open without FILE_SHARE_DELETE (any C runtime stream) blocks the replace.
    std::ifstream Reader(Save, std::ios::binary);
    ASSERT_TRUE(Reader.good());
    EXPECT_FALSE(WriteFileAtomic(Save, "new state", Error));
    EXPECT_NE(Error.find("rename failed"), std::string::npos) << Error;
    Reader.close();
#else
    // POSIX: a file-size limit of 4 bytes (SIGXFSZ ignored): the temporary file's write fails with EFBIG.
    rlimit Old{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &Old), 0);
    const auto OldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit Small = Old;
    Small.rlim_cur = 4;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &Small), 0);
    const bool bSaved = WriteFileAtomic(Save, "new state", Error);
    ::setrlimit(RLIMIT_FSIZE, &Old);
    std::signal(SIGXFSZ, OldHandler);
    EXPECT_FALSE(bSaved);
    EXPECT_NE(Error.find("write failed"), std::string::npos) << Error;
#endif
    EXPECT_NE(Error.find("(the old file is kept)"), std::string::npos) << Error;
    EXPECT_EQ(ReadAll(Save), "old state");
    EXPECT_EQ(EntriesIn(Dir), 1u); // the temporary file is gone
    std::filesystem::remove_all(Dir);
}

#if !defined(_WIN32)
TEST(FileIO, ANameAtTheSystemLimitSaves)
{
    const std::string Dir = FreshDir("namemax");
    const long NameMax = ::pathconf(Dir.c_str(), _PC_NAME_MAX);
    ASSERT_GT(NameMax, 22);
    const std::string Save = Dir + "/" + std::string(static_cast<size_t>(NameMax) - 4, 'n') + ".frm";
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Save, "first", Error)) << Error;
    ASSERT_TRUE(WriteFileAtomic(Save, "second", Error)) << Error;
    EXPECT_EQ(ReadAll(Save), "second");
    EXPECT_EQ(EntriesIn(Dir), 1u);
    std::filesystem::remove_all(Dir);
}

TEST(FileIO, SavesFollowTheUmaskEvenOverAPrivateFile)
{
    const std::string Dir = FreshDir("umask"), Save = Dir + "/state.frm";
    std::string Error;
    const mode_t Before = ::umask(022);
    const auto ModeOf = [](const std::string& P) {
        struct stat St{};
        return ::stat(P.c_str(), &St) == 0 ? (St.st_mode & 07777) : 01000u;
    };
    EXPECT_TRUE(WriteFileAtomic(Save, "a", Error)) << Error;
    EXPECT_EQ(ModeOf(Save), 0644u); // 0666 & ~022
    ::chmod(Save.c_str(), 0600);     // a private save, replaced: the new file follows the umask, not the old mode
    EXPECT_TRUE(WriteFileAtomic(Save, "b", Error)) << Error;
    EXPECT_EQ(ModeOf(Save), 0644u);
    ::umask(077);
    EXPECT_TRUE(WriteFileAtomic(Save, "c", Error)) << Error;
    EXPECT_EQ(ModeOf(Save), 0600u);
    ::umask(002);
    EXPECT_TRUE(WriteFileAtomic(Save, "d", Error)) << Error;
    EXPECT_EQ(ModeOf(Save), 0664u);
    ::umask(Before);
    std::filesystem::remove_all(Dir);
}

TEST(FileIO, AFolderThatCannotBeListedStillSaves)
{
    // Write and search permission (0300) but no read: files can be created, the folder cannot be listed or opened.
    // (Root ignores the mode, so the test shows nothing there; CI's runs as a user do.)
    const std::string Dir = FreshDir("unlisted"), Save = Dir + "/state.frm";
    ::chmod(Dir.c_str(), 0300);
    std::string Error;
    EXPECT_TRUE(WriteFileAtomic(Save, "first", Error)) << Error;
    EXPECT_TRUE(WriteFileAtomic(Save, "second", Error)) << Error;
    ::chmod(Dir.c_str(), 0700);
    EXPECT_EQ(ReadAll(Save), "second");
    EXPECT_EQ(EntriesIn(Dir), 1u);
    std::filesystem::remove_all(Dir);
}

TEST(FileIO, AReadersLockCannotHoldTheSave)
{
    // A user who can read the target but not write it can open it read-only and take a read lock, a flock on it or
    // a flock on its folder: none of them is the save's lock, and the save does not wait (Issue 24, class 4).
    const std::string Dir = FreshDir("readlock"), Save = Dir + "/state.frm";
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Save, "first", Error)) << Error;
    const int Reader = ::open(Save.c_str(), O_RDONLY);
    ASSERT_GE(Reader, 0);
    struct flock ReadLock{};
    ReadLock.l_type = F_RDLCK;
    ASSERT_EQ(::fcntl(Reader, F_OFD_SETLK, &ReadLock), 0);
    ASSERT_EQ(::flock(Reader, LOCK_EX), 0);
    const int Folder = ::open(Dir.c_str(), O_RDONLY | O_DIRECTORY);
    ASSERT_GE(Folder, 0);
    ASSERT_EQ(::flock(Folder, LOCK_EX), 0);
    const auto Start = std::chrono::steady_clock::now();
    EXPECT_TRUE(WriteFileAtomic(Save, "second", Error, 5.0)) << Error;
    EXPECT_LT(std::chrono::steady_clock::now() - Start, std::chrono::seconds(1));
    EXPECT_EQ(ReadAll(Save), "second");
    ::close(Reader);
    ::close(Folder);
    std::filesystem::remove_all(Dir);
}
#endif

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
