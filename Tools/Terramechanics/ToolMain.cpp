// ToolMain.cpp: the terramechanics tool's entry point (ToolMain.h), shared by its main() and the in-process CLI tests.
#include "ToolMain.h"
#include "Commands/Commands.h"
#include "OutputTargets.h"
#include "ToolConfig.h"
#include "Version.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
// "-VehicleConfig=PATH" (Unreal's spelling, as the spec prints it) -> "--VehicleConfig=PATH" for CLI11.
std::vector<std::string> NormaliseArguments(const std::vector<std::string>& Argv)
{
    std::vector<std::string> Args;
    for (size_t I = 1; I < Argv.size(); ++I)
    {
        std::string A = Argv[I];
        if (A.rfind("-Vehicle", 0) == 0)
            A = "-" + A;
        if (A.rfind("--Vehicle", 0) == 0 && A.back() == '=') // "-VehicleConfig=" and nothing: an unset variable?
            throw Acres::Cli::FUsageError(A.substr(1) + ": an empty value (an unset variable?): give one, or leave "
                                                        "the option out");
        Args.push_back(A);
    }
    return Args;
}
} // namespace

namespace Acres::Cli
{
int ToolMain(const std::vector<std::string>& Argv)
{
    CLI::App App{"Acres terramechanics: the tyre and soil model of the Acres vehicles, engine-free"};
    App.require_subcommand(1);
    App.fallthrough();
    App.set_version_flag("--version", Acres::Tools::VersionLine(), "print the version and the git commit, then exit");
    static FEngineOptions Engine;
    Engine = FEngineOptions{}; // a fresh run each call (the in-process tests call it many times)
    App.add_option("--VehicleConfig", Engine.VehicleConfig, "vehicle configuration (-VehicleConfig=PATH)");
    App.add_option("--VehicleSoilClass", Engine.VehicleSoilClass, "soil class id or auto (-VehicleSoilClass=)");
    App.add_option("--VehicleSurface", Engine.VehicleSurface, "surface template or mapped (-VehicleSurface=)");
    App.add_option("--VehicleSoilTexture", Engine.VehicleSoilTexture, "fine, medium or coarse (-VehicleSoilTexture=)");
    std::vector<std::string> Args;
    try
    {
        Args = NormaliseArguments(Argv);
    }
    catch (const FUsageError& E)
    {
        std::fprintf(stderr, "terramechanics: %s\n", E.what());
        return 2;
    }
    std::vector<FCommand> Commands;
    AddSoilCommands(App, Commands, Engine);
    AddTyreCommands(App, Commands, Engine);
    AddDrawbarCommand(App, Commands, Engine);
    AddDriveCommand(App, Commands, Engine);
    AddCalibrateCommand(App, Commands, Engine);
    AddSweepCommands(App, Commands, Engine, Args);

    for (const FCommand& C : Commands)
        DescribeEngineOptions(C);

    {
        std::vector<std::string> Typed = Argv;
        Typed[0] = "terramechanics";
        Acres::Tools::SetCommandLine(Typed);
    }
    std::reverse(Args.begin(), Args.end()); // CLI11 takes the vector in reverse order
    try
    {
        App.parse(Args);
    }
    catch (const CLI::CallForHelp& E)
    {
        return App.exit(E);
    }
    catch (const CLI::CallForAllHelp& E)
    {
        return App.exit(E);
    }
    catch (const CLI::CallForVersion& E)
    {
        return App.exit(E);
    }
    catch (const CLI::ParseError& E)
    {
        App.exit(E);
        return 2;
    }
    try
    {
        for (const FCommand& C : Commands)
            if (C.App->parsed())
            {
                CheckEngineOptions(C, Engine);
                RefuseBadRunPaths(*C.App, App); // empty paths, outputs onto inputs, unwritable targets
                return C.Run();
            }
    }
    catch (const Acres::Tools::FConfigError& E)
    {
        std::fprintf(stderr, "terramechanics: configuration error:\n%s", E.what());
        return 2;
    }
    catch (const FUsageError& E)
    {
        std::fprintf(stderr, "terramechanics: %s\n", E.what());
        return 2;
    }
    catch (const std::exception& E)
    {
        std::fprintf(stderr, "terramechanics: %s\n", E.what());
        return 1;
    }
    return 2;
}
} // namespace Acres::Cli
