// OutputTargets.h: the rules of a run's paths, checked once after the command line is parsed and before anything
// runs (issue 24, class 4; Docs/Config.md, "Limits"):
//   - a path option given with an empty value is refused (an unset variable must not stand for "no file");
//   - no output may be an input of the same run (compared by device and inode, so a link or another spelling of the
//     same file is caught), except the farm state that a drive loads and saves again;
//   - two outputs of one run may not be one file;
//   - every output target is checked for writability: an existing file must be writable and not a folder; its
//     folder must exist (or, for the outputs whose folder the command creates, the nearest existing folder) and be
//     writable. So a read-only or missing save folder is found before the drive, not after it.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace CLI
{
class App;
}

namespace Acres::Cli
{
struct FRunPath
{
    std::string Option; ///< as the user spells it: --log, -VehicleConfig=, shards
    std::string Path;
    bool bOutput = false;
    bool bCreatesFolder = true; ///< an output whose folder the command creates when it is missing
};

/// The paths the parsed subcommand Command was given (and -VehicleConfig= of Top), by the table in OutputTargets.cpp.
std::vector<FRunPath> RunPathsOf(const CLI::App& Command, const CLI::App& Top);
/// The first rule above that Paths break, as a message naming the options, or nullopt.
std::optional<std::string> CheckRunPaths(const std::vector<FRunPath>& Paths);
/// RunPathsOf and CheckRunPaths; FUsageError (exit 2) with the message.
void RefuseBadRunPaths(const CLI::App& Command, const CLI::App& Top);
/// Why Path cannot be written (an existing folder, no write permission, a missing or read-only folder), or nullopt.
std::optional<std::string> WhyNotWritable(const std::string& Path, bool bCreatesFolder);
} // namespace Acres::Cli
