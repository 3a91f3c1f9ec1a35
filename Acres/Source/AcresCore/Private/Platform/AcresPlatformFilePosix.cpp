// AcresPlatformFilePosix.cpp: AcresPlatformFile.h on POSIX (Linux, macOS): lstat, open, fcntl locks, fsync, rename.
#if !defined(_WIN32)
#include "../AcresPlatformFile.h"

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace Acres::PlatformFile
{
namespace
{
int Fd(const FFile& File) { return static_cast<int>(File.Native); }

std::string Reason(int Errno) { return std::strerror(Errno); }

// A write lock on the whole file. Linux: open-file-description locks (F_OFD_*), which exclude two threads of one
// process as well as two processes; elsewhere the process-wide POSIX lock (two threads of one process do not
// exclude each other there). Either needs the descriptor open for writing (EBADF otherwise).
#if defined(F_OFD_SETLK)
constexpr int SetLock = F_OFD_SETLK, GetLock = F_OFD_GETLK;
#else
constexpr int SetLock = F_SETLK, GetLock = F_GETLK;
#endif

struct flock WholeFile(short Type)
{
    struct flock L{};
    L.l_type = Type;
    L.l_whence = SEEK_SET;
    L.l_start = 0;
    L.l_len = 0; // to the end, however long
    return L;
}
} // namespace

bool KindOf(const std::string& Path, EKind& Kind, std::string& Why)
{
    struct stat St{};
    if (::lstat(Path.c_str(), &St) != 0)
    {
        if (errno == ENOENT)
        {
            Kind = EKind::Missing;
            return true;
        }
        Why = Reason(errno);
        return false;
    }
    Kind = S_ISREG(St.st_mode)    ? EKind::Regular
           : S_ISLNK(St.st_mode)  ? EKind::Link
           : S_ISDIR(St.st_mode)  ? EKind::Folder
           : S_ISFIFO(St.st_mode) ? EKind::Fifo
           : S_ISCHR(St.st_mode)  ? EKind::CharDevice
           : S_ISBLK(St.st_mode)  ? EKind::BlockDevice
                                  : EKind::Special;
    return true;
}

ELock TryLockTarget(const std::string& Path, FFile& Lock, std::string& Why)
{
    // O_NONBLOCK: a FIFO planted meanwhile fails (ENXIO) instead of waiting for a reader; no O_CREAT, no O_TRUNC.
    const int F = ::open(Path.c_str(), O_WRONLY | O_NOFOLLOW | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
    if (F < 0)
    {
        if (errno == ENOENT)
            return ELock::NoTarget;
        Why = errno == ELOOP ? std::string("is a symbolic link") : "cannot open it for writing: " + Reason(errno);
        return ELock::Failed;
    }
    struct stat St{};
    if (::fstat(F, &St) != 0 || !S_ISREG(St.st_mode))
    {
        Why = "is not a regular file";
        ::close(F);
        return ELock::Failed;
    }
    struct flock L = WholeFile(F_WRLCK);
    if (::fcntl(F, SetLock, &L) == 0)
    {
        Lock.Native = F;
        return ELock::Taken;
    }
    const int LockErrno = errno;
    if (LockErrno != EAGAIN && LockErrno != EACCES && LockErrno != EINTR)
    {
        Why = "cannot lock: " + Reason(LockErrno);
        ::close(F);
        return ELock::Failed;
    }
    // Held. A read lock can be taken through a descriptor open for reading only, by a user who cannot write the
    // target: it is not a save's lock (saves take write locks), so it does not keep this save waiting.
    struct flock Holder = WholeFile(F_WRLCK);
    if (::fcntl(F, GetLock, &Holder) == 0 && Holder.l_type == F_RDLCK)
    {
        Lock.Native = F; // open for writing, not locked: a reader holds the file, no writer does
        return ELock::Taken;
    }
    ::close(F);
    return ELock::Busy;
}

bool LockIsOnTarget(const FFile& Lock, const std::string& Path)
{
    struct stat Held{}, Now{};
    return ::fstat(Fd(Lock), &Held) == 0 && ::lstat(Path.c_str(), &Now) == 0 && Held.st_dev == Now.st_dev &&
           Held.st_ino == Now.st_ino;
}

bool CreateNew(const std::string& Path, FFile& File, bool& bExists, std::string& Why)
{
    // Mode 0666: the kernel applies the umask (and a default ACL), as for any file the tools write.
    const int F = ::open(Path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC, 0666);
    bExists = F < 0 && errno == EEXIST;
    if (F < 0)
    {
        Why = Reason(errno);
        return false;
    }
    File.Native = F;
    return true;
}

bool WriteAll(FFile& File, const char* Data, std::size_t Size, std::string& Why)
{
    while (Size > 0)
    {
        const ssize_t Written = ::write(Fd(File), Data, Size);
        if (Written < 0)
        {
            if (errno == EINTR)
                continue;
            Why = Reason(errno);
            return false;
        }
        Data += Written;
        Size -= static_cast<std::size_t>(Written);
    }
    return true;
}

bool FlushToDisk(FFile& File, std::string& Why)
{
    if (::fsync(Fd(File)) == 0)
        return true;
    Why = Reason(errno);
    return false;
}

bool Close(FFile& File, std::string& Why)
{
    if (File.Native == -1)
        return true;
    const int Status = ::close(Fd(File));
    File.Native = -1;
    if (Status == 0)
        return true;
    Why = Reason(errno);
    return false;
}

bool ReplaceWith(const std::string& From, const std::string& To, FFile& /*Lock*/, std::string& Why)
{
    if (::rename(From.c_str(), To.c_str()) == 0)
        return true;
    Why = Reason(errno);
    return false;
}

void Remove(const std::string& Path) { ::unlink(Path.c_str()); }

void SyncFolder(const std::string& Folder)
{
    // A folder that can be written but not read cannot be opened: the rename stands, only its flush is skipped.
    const int F = ::open(Folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (F >= 0)
    {
        ::fsync(F);
        ::close(F);
    }
}

double AgeS(const std::string& Path)
{
    struct stat St{};
    if (::lstat(Path.c_str(), &St) != 0 || !S_ISREG(St.st_mode))
        return -1.0;
    return std::difftime(std::time(nullptr), St.st_mtime);
}
} // namespace Acres::PlatformFile
#endif
