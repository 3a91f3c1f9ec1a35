#include "Version.h"

namespace Acres::Tools
{
namespace
{
std::string& StoredCommandLine()
{
    static std::string Line;
    return Line;
}

// A word as a reader would retype it: plain when it has only safe characters, else in single quotes.
std::string Displayed(const std::string& Word)
{
    const bool bPlain = !Word.empty() && Word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                                "0123456789-_=./,:+@%") == std::string::npos;
    if (bPlain)
        return Word;
    std::string Out = "'";
    for (char C : Word)
    {
        if (C == '\'')
            Out += "'\\''";
        else if (C == '\n')
            Out += "\\n";
        else
            Out += C;
    }
    return Out + "'";
}
} // namespace

const char* ToolVersion() { return ACRES_VERSION; }

std::string VersionLine() { return std::string("terramechanics ") + ToolVersion() + " (commit " + GitCommit + ")"; }

void SetCommandLine(const std::vector<std::string>& Arguments)
{
    std::string Line;
    for (const std::string& A : Arguments)
        Line += (Line.empty() ? "" : " ") + Displayed(A);
    StoredCommandLine() = Line;
}

const std::string& CommandLine() { return StoredCommandLine(); }
} // namespace Acres::Tools
