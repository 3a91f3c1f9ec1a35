// AcresFileIO.h: reading whole files and writing them atomically (temporary file, flush, fsync, rename).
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

/// Writes Contents to Path so that a crash at any point leaves either the old file or the new one:
///   - the target must be a regular file or not exist yet (a FIFO, a device, a folder or a symlink to one of those
///     is refused; a symlink target is refused too, so that a planted link cannot redirect the save);
///   - an advisory lock (flock) on the target's folder serialises writers: a second writer waits up to LockWaitS
///     seconds for the first, then gives up with a message that it lost;
///   - temporary files of this pattern (.NAME.acres-tmp-XXXXXX) that a killed save left behind are removed;
///   - the new contents go to a fresh temporary file made by mkstemp (O_EXCL: never an existing file or a link) in
///     the target's folder, are flushed and fsync'ed, renamed over PATH, and the folder is fsync'ed.
/// False with a message on failure; the old file is then untouched.
bool WriteFileAtomic(const std::string& Path, const std::string& Contents, std::string& Error,
                     double LockWaitS = 10.0);

/// The name pattern of the temporary files of WriteFileAtomic for a target (the XXXXXX of mkstemp at the end).
std::string AtomicTempPattern(const std::string& Path);
} // namespace Acres
