// ToolMain.h: the terramechanics tool as a function, for its main() and for the CLI tests that run it in-process.
#pragma once

#include <string>
#include <vector>

namespace Acres::Cli
{
/// Parses Argv (Argv[0] the program's name, as main's) and runs the chosen subcommand; the tool's exit status
/// (0 success, 1 failure while running, 2 bad input). Output goes to stdout and stderr. Each call starts afresh.
int ToolMain(const std::vector<std::string>& Argv);
} // namespace Acres::Cli
