#include "AcresFileIO.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <new>
#include <sstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace Acres
{
namespace
{
std::string FolderOf(const std::string& Path)
{
    const std::string::size_type Slash = Path.find_last_of('/');
    return Slash == std::string::npos ? "." : (Slash == 0 ? "/" : Path.substr(0, Slash));
}

std::string BaseOf(const std::string& Path)
{
    const std::string::size_type Slash = Path.find_last_of('/');
    return Slash == std::string::npos ? Path : Path.substr(Slash + 1);
}

// A temporary file is "stale" when no save holds it: older than a minute (a save writes its temporary file and
// renames it within that time; the lock keeps two saves of one target apart).
void RemoveStaleTemps(const std::string& Path)
{
    const std::string Folder = FolderOf(Path);
    const std::string Prefix = "." + BaseOf(Path) + ".acres-tmp-";
    std::vector<std::string> Stale;
    const auto Now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::error_code Ec;
    for (const auto& E : std::filesystem::directory_iterator(Folder, Ec))
    {
        const std::string Name = E.path().filename().string();
        if (Name.size() != Prefix.size() + 6 || Name.compare(0, Prefix.size(), Prefix) != 0)
            continue;
        const std::string Full = Folder + "/" + Name;
        struct stat St{};
        if (::lstat(Full.c_str(), &St) == 0 && S_ISREG(St.st_mode) && Now - St.st_mtime > 60)
            Stale.push_back(Full);
    }
    for (const std::string& S : Stale)
        ::unlink(S.c_str());
}

// flock on the target's folder, waiting up to WaitS: saves into one folder take turns (a lock on the target itself
// would not do: the rename replaces its inode; a lock file would litter the folder). -1 with a message when the lock
// is not taken.
int TakeLock(const std::string& Path, double WaitS, std::string& Error)
{
    const std::string Lock = FolderOf(Path);
    const int Fd = ::open(Lock.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (Fd < 0)
    {
        Error = Path + ": cannot open its folder " + Lock + ": " + std::strerror(errno);
        return -1;
    }
    const auto Until = std::chrono::steady_clock::now() + std::chrono::duration<double>(WaitS);
    while (::flock(Fd, LOCK_EX | LOCK_NB) != 0)
    {
        if (errno != EWOULDBLOCK && errno != EINTR)
        {
            Error = Lock + ": cannot lock: " + std::strerror(errno);
            ::close(Fd);
            return -1;
        }
        if (std::chrono::steady_clock::now() >= Until)
        {
            Error = Path + ": another save of this file held its lock for " + std::to_string(static_cast<int>(WaitS)) +
                    " s; this save lost and wrote nothing";
            ::close(Fd);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return Fd;
}
} // namespace

std::optional<std::string> ReadWholeFile(const std::string& Path, std::string& Error, size_t MaxBytes)
{
    std::error_code Ec;
    const auto Status = std::filesystem::status(Path, Ec);
    if (std::filesystem::is_directory(Status))
    {
        Error = Path + ": is a folder, not a file";
        return std::nullopt;
    }
    std::ifstream In(Path, std::ios::binary);
    if (!In)
    {
        Error = Path + ": cannot open: " + std::strerror(errno);
        return std::nullopt;
    }
    const bool bRegular = std::filesystem::is_regular_file(Status);
    const uintmax_t Size = bRegular ? std::filesystem::file_size(Path, Ec) : 0;
    auto TooLarge = [&](const std::string& What) {
        Error = Path + ": " + What + ", more than the limit of " + std::to_string(MaxBytes) +
                " bytes for this file (refused; Docs/Config.md, \"Limits\")";
        return std::nullopt;
    };
    if (bRegular && !Ec && Size > MaxBytes)
        return TooLarge(std::to_string(Size) + " bytes");
    std::string Out;
    try
    {
        if (bRegular && !Ec)
            Out.reserve(static_cast<size_t>(Size));
        std::vector<char> Buffer(size_t(1) << 16);
        while (In.read(Buffer.data(), static_cast<std::streamsize>(Buffer.size())) || In.gcount() > 0)
        {
            const size_t Got = static_cast<size_t>(In.gcount());
            if (Out.size() + Got > MaxBytes)
                return TooLarge(bRegular ? "it grew while read" : "not a regular file and still not at its end (a "
                                                                  "device such as /dev/zero, or a FIFO)");
            Out.append(Buffer.data(), Got);
        }
    }
    catch (const std::bad_alloc&)
    {
        Error = Path + ": out of memory while reading it (" +
                (bRegular ? std::to_string(Size) + " bytes" : std::string("a device or a FIFO")) +
                "): the process may use too little memory for it; the file itself was not judged";
        return std::nullopt;
    }
    if (In.bad())
    {
        Error = Path + ": read error: " + std::strerror(errno);
        return std::nullopt;
    }
    if (bRegular && !Ec && Out.size() != Size)
    {
        Error = Path + ": short read: " + std::to_string(Out.size()) + " of its " + std::to_string(Size) +
                " bytes (did it change while it was read?)";
        return std::nullopt;
    }
    return Out;
}

std::string AtomicTempPattern(const std::string& Path)
{
    return FolderOf(Path) + "/." + BaseOf(Path) + ".acres-tmp-XXXXXX";
}

bool WriteFileAtomic(const std::string& Path, const std::string& Contents, std::string& Error, double LockWaitS)
{
    if (Path.empty() || Path.back() == '/')
    {
        Error = (Path.empty() ? std::string("(empty path)") : Path) + ": not a file name";
        return false;
    }
    // Only onto a regular file or a new name: never replace a device, a FIFO or a folder, never follow a link.
    struct stat St{};
    if (::lstat(Path.c_str(), &St) == 0)
    {
        if (S_ISLNK(St.st_mode))
        {
            Error = Path + ": is a symbolic link: refused (a save replaces only a regular file)";
            return false;
        }
        if (!S_ISREG(St.st_mode))
        {
            Error = Path + ": is not a regular file (" +
                    std::string(S_ISDIR(St.st_mode) ? "a folder" : S_ISFIFO(St.st_mode) ? "a FIFO"
                                : S_ISCHR(St.st_mode)   ? "a character device"
                                : S_ISBLK(St.st_mode)   ? "a block device"
                                                        : "a special file") +
                    "): refused";
            return false;
        }
    }
    else if (errno != ENOENT)
    {
        Error = Path + ": cannot check the target: " + std::strerror(errno);
        return false;
    }
    const int LockFd = TakeLock(Path, LockWaitS, Error);
    if (LockFd < 0)
        return false;
    struct FUnlock
    {
        int Fd;
        ~FUnlock() { ::close(Fd); } // closing releases the flock
    } Unlock{LockFd};
    RemoveStaleTemps(Path);
    std::string Temp = AtomicTempPattern(Path);
    const int Fd = ::mkostemp(Temp.data(), O_CLOEXEC); // O_CREAT | O_EXCL, mode 0600, a fresh random name
    if (Fd < 0)
    {
        Error = Path + ": cannot create a temporary file in " + FolderOf(Path) + ": " + std::strerror(errno);
        return false;
    }
    ::fchmod(Fd, 0644); // mkstemp makes 0600; a save is readable like any file the tools write
    const char* Data = Contents.data();
    size_t Left = Contents.size();
    while (Left > 0)
    {
        const ssize_t Written = ::write(Fd, Data, Left);
        if (Written < 0)
        {
            if (errno == EINTR)
                continue;
            Error = Path + ": write failed: " + std::strerror(errno) + " (the old file is kept)";
            ::close(Fd);
            ::unlink(Temp.c_str());
            return false;
        }
        Data += Written;
        Left -= static_cast<size_t>(Written);
    }
    if (::fsync(Fd) != 0)
    {
        Error = Path + ": flush failed: " + std::strerror(errno) + " (the old file is kept)";
        ::close(Fd);
        ::unlink(Temp.c_str());
        return false;
    }
    if (::close(Fd) != 0)
    {
        Error = Path + ": flush failed: " + std::strerror(errno) + " (the old file is kept)";
        ::unlink(Temp.c_str());
        return false;
    }
    // The target may have changed since the check: check again just before the rename (the lock keeps our own
    // writers apart; this catches a link or a FIFO planted meanwhile).
    if (::lstat(Path.c_str(), &St) == 0 && !S_ISREG(St.st_mode))
    {
        Error = Path + ": became a link or a special file during the save: refused";
        ::unlink(Temp.c_str());
        return false;
    }
    if (::rename(Temp.c_str(), Path.c_str()) != 0)
    {
        Error = Path + ": rename failed: " + std::strerror(errno);
        ::unlink(Temp.c_str());
        return false;
    }
    // Make the rename itself durable.
    const int DirFd = ::open(FolderOf(Path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (DirFd >= 0)
    {
        ::fsync(DirFd);
        ::close(DirFd);
    }
    return true;
}
} // namespace Acres
