#include "AcresFileIO.h"

#include "AcresPlatformFile.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <random>
#include <sstream>
#include <string_view>
#include <thread>
#include <vector>

namespace Acres
{
namespace
{
namespace PF = PlatformFile;

#if defined(_WIN32)
constexpr const char* Separators = "/\\";
#else
constexpr const char* Separators = "/";
#endif

std::string FolderOf(const std::string& Path)
{
    const std::string::size_type Slash = Path.find_last_of(Separators);
    return Slash == std::string::npos ? "." : (Slash == 0 ? "/" : Path.substr(0, Slash));
}

std::string BaseOf(const std::string& Path)
{
    const std::string::size_type Slash = Path.find_last_of(Separators);
    return Slash == std::string::npos ? Path : Path.substr(Slash + 1);
}

// ".acres-HHHHHHHH-": the start of every temporary name of one target. HHHHHHHH is a hash of the target's name, so a
// temporary name is 22 characters whatever the target's length (a name at the system's limit still saves) and a save
// removes only its own target's stale temporary files.
std::string TempPrefix(const std::string& Path)
{
    const std::string Base = BaseOf(Path);
    char Hex[9];
    std::snprintf(Hex, sizeof(Hex), "%08x",
                  static_cast<unsigned>(std::hash<std::string_view>{}(Base) & 0xFFFFFFFFu));
    return ".acres-" + std::string(Hex) + "-";
}
constexpr std::size_t RandomChars = 6;

std::string KindName(PF::EKind Kind)
{
    switch (Kind)
    {
    case PF::EKind::Folder:
        return "a folder";
    case PF::EKind::Fifo:
        return "a FIFO";
    case PF::EKind::CharDevice:
        return "a character device";
    case PF::EKind::BlockDevice:
        return "a block device";
    default:
        return "a special file";
    }
}

// A temporary file is "stale" when no save holds it: older than a minute (a save writes its temporary file and
// renames it within that time). A folder that cannot be listed is not cleaned, and the save goes on.
void RemoveStaleTemps(const std::string& Path)
{
    const std::string Folder = FolderOf(Path);
    const std::string Prefix = TempPrefix(Path);
    std::vector<std::string> Stale;
    std::error_code Ec;
    for (std::filesystem::directory_iterator It(Folder, Ec), End; !Ec && It != End; It.increment(Ec))
    {
        const std::string Name = It->path().filename().string();
        if (Name.size() != Prefix.size() + RandomChars || Name.compare(0, Prefix.size(), Prefix) != 0)
            continue;
        const std::string Full = Folder + "/" + Name;
        if (PF::AgeS(Full) > 60.0)
            Stale.push_back(Full);
    }
    for (const std::string& S : Stale)
        PF::Remove(S);
}

// The target's lock, waiting up to WaitS: two saves of one file take turns. The lock is on the target itself, open
// for writing (PlatformFile::TryLockTarget), so that only a user who can write the target can hold it; a new target
// has no old file to protect and needs none (the rename is still atomic). False with a message when not taken.
bool TakeLock(const std::string& Path, double WaitS, PF::FFile& Lock, std::string& Error)
{
    const auto Until = std::chrono::steady_clock::now() + std::chrono::duration<double>(WaitS);
    for (;;)
    {
        std::string Why;
        switch (PF::TryLockTarget(Path, Lock, Why))
        {
        case PF::ELock::NoTarget:
            return true;
        case PF::ELock::Failed:
            Error = Path + ": " + Why + " (the old file is kept)";
            return false;
        case PF::ELock::Taken:
            if (PF::LockIsOnTarget(Lock, Path))
                return true;
            PF::Close(Lock, Why); // another save replaced the file meanwhile: lock the new one
            continue;
        case PF::ELock::Busy:
            break;
        }
        if (std::chrono::steady_clock::now() >= Until)
        {
            Error = Path + ": another save of this file held its lock for " + std::to_string(static_cast<int>(WaitS)) +
                    " s; this save lost and wrote nothing";
            return false;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

// A fresh temporary file beside the target: exclusive creation (never an existing file or a link) under a random name.
bool CreateTemp(const std::string& Path, PF::FFile& File, std::string& Temp, std::string& Error)
{
    static constexpr char Alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
    std::random_device Seed;
    std::mt19937 Random(Seed());
    std::uniform_int_distribution<std::size_t> Pick(0, sizeof(Alphabet) - 2);
    const std::string Start = FolderOf(Path) + "/" + TempPrefix(Path);
    std::string Why;
    for (int Try = 0; Try < 100; ++Try)
    {
        Temp = Start;
        for (std::size_t I = 0; I < RandomChars; ++I)
            Temp.push_back(Alphabet[Pick(Random)]);
        bool bExists = false;
        if (PF::CreateNew(Temp, File, bExists, Why))
            return true;
        if (!bExists)
            break;
    }
    Error = Path + ": cannot create a temporary file in " + FolderOf(Path) + ": " + Why + " (the old file is kept)";
    return false;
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
    return FolderOf(Path) + "/" + TempPrefix(Path) + std::string(RandomChars, 'X');
}

bool WriteFileAtomic(const std::string& Path, const std::string& Contents, std::string& Error, double LockWaitS)
{
    if (Path.empty() || std::strchr(Separators, Path.back()) != nullptr)
    {
        Error = (Path.empty() ? std::string("(empty path)") : Path) + ": not a file name";
        return false;
    }
    // Only onto a regular file or a new name: never replace a device, a FIFO or a folder, never follow a link.
    PF::EKind Kind = PF::EKind::Missing;
    std::string Why;
    if (!PF::KindOf(Path, Kind, Why))
    {
        Error = Path + ": cannot check the target: " + Why;
        return false;
    }
    if (Kind == PF::EKind::Link)
    {
        Error = Path + ": is a symbolic link: refused (a save replaces only a regular file)";
        return false;
    }
    if (Kind != PF::EKind::Regular && Kind != PF::EKind::Missing)
    {
        Error = Path + ": is not a regular file (" + KindName(Kind) + "): refused";
        return false;
    }
    PF::FFile Lock;
    if (!TakeLock(Path, LockWaitS, Lock, Error))
        return false;
    struct FUnlock
    {
        PF::FFile& File;
        ~FUnlock()
        {
            std::string Ignored;
            PF::Close(File, Ignored); // closing releases the lock
        }
    } Unlock{Lock};
    RemoveStaleTemps(Path);
    PF::FFile File;
    std::string Temp;
    if (!CreateTemp(Path, File, Temp, Error))
        return false;
    const auto Fail = [&](const std::string& What) {
        std::string Ignored;
        PF::Close(File, Ignored);
        PF::Remove(Temp);
        Error = Path + ": " + What + ": " + Why + " (the old file is kept)";
        return false;
    };
    if (!PF::WriteAll(File, Contents.data(), Contents.size(), Why))
        return Fail("write failed");
    if (!PF::FlushToDisk(File, Why) || !PF::Close(File, Why))
        return Fail("flush failed");
    // The target may have changed since the check: check again just before the rename (the lock keeps our own
    // writers apart; this catches a link or a FIFO planted meanwhile).
    if (PF::KindOf(Path, Kind, Why) && Kind != PF::EKind::Regular && Kind != PF::EKind::Missing)
    {
        Why = "refused";
        return Fail("became a link or a special file during the save");
    }
    if (!PF::ReplaceWith(Temp, Path, Lock, Why))
        return Fail("rename failed");
    PF::SyncFolder(FolderOf(Path)); // make the rename itself durable
    return true;
}
} // namespace Acres
