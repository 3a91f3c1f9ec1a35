// AcresFileIO.h: reading whole files and writing them atomically (temporary file, flush, fsync, rename), portably.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace Acres
{
/// The size limits of the files read whole (Docs/Config.md, "Limits"): a JSON file (a configuration, a map's
/// JSON, a sweep spec), and any other file (a farm state, a map raster).
inline constexpr size_t MaxJsonFileBytes = size_t(16) << 20;
inline constexpr size_t MaxReadFileBytes = size_t(256) << 20;

/// The whole file, or nullopt with a message in Error ("PATH: cannot open: REASON"). A file over MaxBytes is
/// refused before it is read (a regular file by its size; a device or a FIFO, such as /dev/zero, after MaxBytes);
/// a folder is refused; an allocation failure and a short read are reported as what they are.
std::optional<std::string> ReadWholeFile(const std::string& Path, std::string& Error,
                                         size_t MaxBytes = MaxReadFileBytes);

/// Writes Contents to Path so that a crash at any point leaves either the old file or the new one, on POSIX and on
/// Windows alike (the system calls are behind Private/AcresPlatformFile.h):
///   - the target must be a regular file or not exist yet (a FIFO, a device, a folder or a symlink to one of those
///     is refused; a symlink target is refused too, so that a planted link cannot redirect the save);
///   - a lock on the target, open for writing, serialises writers of one file: a second writer waits up to
///     LockWaitS seconds for the first, then gives up with a message that it lost. Only a user who can write the
///     target can hold it (a reader's lock does not count); a new target needs none;
///   - the target's stale temporary files (over a minute old, left by a killed save) are removed;
///   - the new contents go to a fresh temporary file created exclusively (never an existing file or a link) in the
///     target's folder under a short name (AtomicTempPattern), with mode 0666 & ~umask like any new file, are
///     flushed to the disk, renamed over PATH in one step (rename; MoveFileExW with MOVEFILE_REPLACE_EXISTING |
///     MOVEFILE_WRITE_THROUGH), and the folder is flushed where it can be opened.
/// A folder that can be written but not listed or read is no obstacle. False with a message on failure; the old
/// file is then untouched.
bool WriteFileAtomic(const std::string& Path, const std::string& Contents, std::string& Error,
                     double LockWaitS = 10.0);

/// The name pattern of the temporary files of WriteFileAtomic for a target: FOLDER/.acres-HHHHHHHH-XXXXXX, 22
/// characters beside the folder whatever the name's length (HHHHHHHH: a hash of the name; XXXXXX as for mkstemp).
std::string AtomicTempPattern(const std::string& Path);
} // namespace Acres
