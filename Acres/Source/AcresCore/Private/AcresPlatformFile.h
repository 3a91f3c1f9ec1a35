// AcresPlatformFile.h: the operating-system calls behind AcresFileIO.cpp, one small internal interface with a POSIX
// implementation (Platform/AcresPlatformFilePosix.cpp) and a Windows one (Platform/AcresPlatformFileWindows.cpp).
// Each implementation compiles to nothing on the other platform, so a build (CMake or UnrealBuildTool, unity or not)
// may compile both files. Paths are UTF-8; messages are the system's reason only (the caller names the path).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace Acres::PlatformFile
{
/// What a name is, the link itself when it is a link (never followed).
enum class EKind
{
    Missing,
    Regular,
    Link, ///< a symbolic link or (Windows) any reparse point
    Folder,
    Fifo,
    CharDevice,
    BlockDevice,
    Special
};

/// An open file: a POSIX descriptor or a Windows HANDLE; Native == -1 when closed.
struct FFile
{
    std::intptr_t Native = -1;
};

enum class ELock
{
    Taken,    ///< Lock holds the target open for writing and locked
    Busy,     ///< another writer holds the lock (Lock is closed): wait and try again
    NoTarget, ///< nothing exists at the path yet: there is no old file to protect
    Failed    ///< the target cannot be opened for writing (Reason says why)
};

/// The kind of Path without following a link. False with Reason when it cannot be checked.
bool KindOf(const std::string& Path, EKind& Kind, std::string& Reason);

/// Opens the existing target for writing (never creating it, never following a link, a regular file only) and tries
/// once, without waiting, to take an exclusive lock that only a handle open for writing can hold: a user who cannot
/// write the target cannot hold it (POSIX: an open-file-description write lock; a reader's read lock or flock does
/// not count). Windows: LockFileEx on a byte range past any file's end.
ELock TryLockTarget(const std::string& Path, FFile& Lock, std::string& Reason);

/// True while Lock is on the file now at Path (a save that replaced Path gave the name a new file).
bool LockIsOnTarget(const FFile& Lock, const std::string& Path);

/// Creates a new file at Path for writing: fails when any name exists there, a link included (O_EXCL, CREATE_NEW).
/// POSIX mode 0666 & ~umask, as every file the tools write. bExists: the failure was an existing name.
bool CreateNew(const std::string& Path, FFile& File, bool& bExists, std::string& Reason);

bool WriteAll(FFile& File, const char* Data, std::size_t Size, std::string& Reason);

/// Flushes the file's data to the disk (fsync, FlushFileBuffers).
bool FlushToDisk(FFile& File, std::string& Reason);

/// Closes File (no-op when closed); false with Reason when closing reported a write error.
bool Close(FFile& File, std::string& Reason);

/// Renames From over To in one step (rename, MoveFileExW with MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH):
/// a reader sees the old file or the new one. Lock is the target's lock: Windows cannot replace a file that is open,
/// so it is released just before the move there; POSIX keeps it until the caller closes it.
bool ReplaceWith(const std::string& From, const std::string& To, FFile& Lock, std::string& Reason);

/// Removes a file (best effort, no message).
void Remove(const std::string& Path);

/// Makes a rename in Folder durable (fsync of the folder where it can be opened; Windows: MOVEFILE_WRITE_THROUGH did).
void SyncFolder(const std::string& Folder);

/// Seconds since Path, a regular file and not a link, was last written; negative when it is not one.
double AgeS(const std::string& Path);
} // namespace Acres::PlatformFile
