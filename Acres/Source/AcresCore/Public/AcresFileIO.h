// AcresFileIO.h: reading whole files and writing them atomically (temporary file, flush, fsync, rename).
#pragma once

#include <optional>
#include <string>

namespace Acres
{
/// The whole file, or nullopt with a message in Error ("PATH: cannot open: REASON").
std::optional<std::string> ReadWholeFile(const std::string& Path, std::string& Error);

/// Writes Contents to Path so that a crash at any point leaves either the old file or the new one:
/// write PATH.tmp.PID, flush and fsync it, rename it over PATH, fsync the folder. False with a message on failure;
/// the old file is then untouched.
bool WriteFileAtomic(const std::string& Path, const std::string& Contents, std::string& Error);
} // namespace Acres
