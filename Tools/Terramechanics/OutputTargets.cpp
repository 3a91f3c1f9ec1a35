#include "OutputTargets.h"

#include "Commands/Commands.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/core.h>
#include <sys/stat.h>
#include <unistd.h>

namespace Acres::Cli
{
namespace
{
struct FPathOption
{
    const char* Name; ///< CLI11's long name (no dashes) or a positional's name
    bool bOutput;
    bool bCreatesFolder;
    bool bPlot;  ///< a PNG with its kept side files PNG.gp and PNG.dat
    bool bList;  ///< a comma list of paths
};
constexpr FPathOption PathOptions[] = {
    {"VehicleConfig", false, false, false, false}, {"route", false, false, false, false},
    {"farm-state", false, false, false, false},    {"map", false, false, false, false},
    {"spec", false, false, false, false},          {"overlay", false, false, false, true},
    {"shards", false, false, false, false},        {"csv", true, true, false, false},
    {"log", true, true, false, false},             {"plot", true, true, true, false},
    {"rut-map", true, true, true, false},          {"farm-map-plot", true, true, true, false},
    {"out", true, true, false, false},             {"save-farm-state", true, false, false, false},
};

// Pairs of (input, output) that may be one file: the farm a drive loads and saves again.
bool MayBeTheSame(const FRunPath& In, const FRunPath& Out)
{
    return In.Option == "--farm-state" && Out.Option == "--save-farm-state";
}

std::string Spelling(const std::string& Name, bool bPositional)
{
    if (bPositional)
        return Name;
    return Name == "VehicleConfig" ? "-VehicleConfig=" : "--" + Name;
}

void Collect(const CLI::App& App, bool bTopOnly, std::vector<FRunPath>& Out)
{
    for (const CLI::Option* O : App.get_options())
    {
        if (O->count() == 0)
            continue;
        const bool bPositional = O->get_lnames().empty();
        const std::vector<std::string> Names = bPositional ? std::vector<std::string>{O->get_name()} : O->get_lnames();
        for (const FPathOption& P : PathOptions)
        {
            if (bTopOnly != (std::string(P.Name) == "VehicleConfig"))
                continue;
            bool bMatch = false;
            std::string Used;
            for (const std::string& N : Names)
                if (N == P.Name)
                    bMatch = true, Used = N;
            if (!bMatch)
                continue;
            // An option with aliases (--csv,--log) is named by all of them: "--csv/--log".
            if (!bPositional && Names.size() > 1)
            {
                Used.clear();
                for (const std::string& N : Names)
                    Used += (Used.empty() ? "" : "/--") + N;
            }
            for (const std::string& Value : O->as<std::vector<std::string>>())
            {
                std::vector<std::string> Items{Value};
                if (P.bList)
                {
                    Items.clear();
                    size_t Start = 0;
                    for (size_t Comma; (Comma = Value.find(',', Start)) != std::string::npos; Start = Comma + 1)
                        Items.push_back(Value.substr(Start, Comma - Start));
                    Items.push_back(Value.substr(Start));
                }
                for (const std::string& Item : Items)
                {
                    const std::string Option = Spelling(Used, bPositional);
                    Out.push_back({Option, Item, P.bOutput, P.bCreatesFolder});
                    if (P.bPlot && !Item.empty())
                        for (const char* Side : {".gp", ".dat"})
                            Out.push_back({Option + " (its kept " + Side + ")", Item + Side, true, true});
                }
            }
            break;
        }
    }
}

bool SameFile(const std::string& A, const std::string& B)
{
    struct stat Sa{}, Sb{};
    if (::stat(A.c_str(), &Sa) == 0 && ::stat(B.c_str(), &Sb) == 0)
        return Sa.st_dev == Sb.st_dev && Sa.st_ino == Sb.st_ino;
    std::error_code Ea, Eb;
    const auto Ca = std::filesystem::weakly_canonical(A, Ea), Cb = std::filesystem::weakly_canonical(B, Eb);
    return !Ea && !Eb && Ca == Cb; // neither exists yet: one spelling of one new file
}

std::string Shorten(const std::string& S)
{
    return S.size() <= 200 ? S : S.substr(0, 120) + "..." + S.substr(S.size() - 40);
}
} // namespace

std::vector<FRunPath> RunPathsOf(const CLI::App& Command, const CLI::App& Top)
{
    std::vector<FRunPath> Out;
    Collect(Top, true, Out);
    Collect(Command, false, Out);
    return Out;
}

std::optional<std::string> WhyNotWritable(const std::string& Path, bool bCreatesFolder)
{
    namespace fs = std::filesystem;
    struct stat St{};
    if (::stat(Path.c_str(), &St) == 0)
    {
        if (S_ISDIR(St.st_mode))
            return std::nullopt; // a folder output (calibrate --out); a file output onto a folder is refused by its writer
        if (::access(Path.c_str(), W_OK) != 0)
            return std::string("cannot be written: ") + std::strerror(errno);
        if (!S_ISREG(St.st_mode))
            return std::nullopt; // a device or a FIFO is written in place
    }
    fs::path Dir = fs::path(Path).parent_path();
    if (Dir.empty())
        Dir = ".";
    std::error_code Ec;
    if (!fs::exists(Dir, Ec))
    {
        if (!bCreatesFolder)
            return "its folder " + Dir.string() + " does not exist";
        while (!Dir.empty() && !fs::exists(Dir, Ec) && Dir != Dir.parent_path())
            Dir = Dir.parent_path();
        if (Dir.empty())
            Dir = ".";
    }
    if (!fs::is_directory(Dir, Ec))
        return Dir.string() + " is not a folder";
    if (::access(Dir.c_str(), W_OK | X_OK) != 0)
        return "its folder " + Dir.string() + " cannot be written: " + std::strerror(errno);
    return std::nullopt;
}

std::optional<std::string> CheckRunPaths(const std::vector<FRunPath>& Paths)
{
    for (const FRunPath& P : Paths)
        if (P.Path.empty())
            return fmt::format("{}: an empty path (an unset variable?): give a file name, or leave the option out",
                               P.Option);
    for (size_t I = 0; I < Paths.size(); ++I)
        for (size_t J = 0; J < Paths.size(); ++J)
        {
            const FRunPath &A = Paths[I], &B = Paths[J];
            if (I == J || !B.bOutput || (!A.bOutput && MayBeTheSame(A, B)) || (A.bOutput && J < I))
                continue;
            if (SameFile(A.Path, B.Path))
                return A.bOutput ? fmt::format("{} {} and {} {} are one file: two outputs of one run cannot share it",
                                               A.Option, Shorten(A.Path), B.Option, Shorten(B.Path))
                                 : fmt::format("{} {} is also the input {} {}: an output may not replace an input of "
                                               "the same run",
                                               B.Option, Shorten(B.Path), A.Option, Shorten(A.Path));
        }
    for (const FRunPath& P : Paths)
        if (P.bOutput)
            if (const auto Why = WhyNotWritable(P.Path, P.bCreatesFolder))
                return fmt::format("{} {}: {} (checked before the run, so that nothing is computed in vain)", P.Option,
                                   Shorten(P.Path), *Why);
    return std::nullopt;
}

void RefuseBadRunPaths(const CLI::App& Command, const CLI::App& Top)
{
    if (const auto Why = CheckRunPaths(RunPathsOf(Command, Top)))
        throw FUsageError(*Why);
}
} // namespace Acres::Cli
