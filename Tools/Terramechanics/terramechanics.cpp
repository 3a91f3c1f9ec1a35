// terramechanics: the command-line face of the engine-free model (soil states, tyres, the drawbar test stand,
// the headless game host). Every subcommand prints a readable table by default; --json where offered.
// Exit status: 0 success, 1 failure while running, 2 bad input (with a message that names it).
#include "ToolMain.h"

#include <csignal>
#include <string>
#include <vector>

int main(int Argc, char** Argv)
{
    // A file-size limit (ulimit -f) makes a write fail with EFBIG instead of killing the tool by SIGXFSZ: it is
    // then handled like a full disk (the farm is saved first or the old save kept; exit 1 with the reason).
    std::signal(SIGXFSZ, SIG_IGN);
    return Acres::Cli::ToolMain(std::vector<std::string>(Argv, Argv + Argc));
}
