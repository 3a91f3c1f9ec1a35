// Version.h: what a tool's output records about the run that made it: the tool's version, the git commit it was
// built from (written at build time, Tools/Terramechanics/cmake/GitCommit.cmake) and the exact command.
#pragma once

#include <string>
#include <vector>

namespace Acres::Tools
{
extern const char* const GitCommit; ///< "0123abcd4567", with "-dirty" for uncommitted changes, or "unknown"
const char* ToolVersion();          ///< the project version of CMakeLists.txt
/// "terramechanics 0.13.0 (commit 0123abcd4567)"
std::string VersionLine();

/// The command line as typed, kept by main() for the metadata of the outputs. Display only: arguments that need it
/// are shown in single quotes, and nothing ever hands this string to a shell.
void SetCommandLine(const std::vector<std::string>& Arguments);
const std::string& CommandLine();
} // namespace Acres::Tools
