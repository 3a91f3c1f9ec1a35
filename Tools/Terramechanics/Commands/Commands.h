// Commands.h: the subcommands of the terramechanics tool. Each file adds its subcommands to the app and
// returns what runs them; main() parses, runs the chosen one and maps errors to exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace Acres::Cli
{
/// Bad input from the user: printed as "terramechanics: MESSAGE", exit status 2.
struct FUsageError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

/// Options in the spec's Unreal spelling (-VehicleConfig=PATH ...), shared by the subcommands.
struct FEngineOptions
{
    std::string VehicleConfig;      ///< -VehicleConfig=
    std::string VehicleSoilClass;   ///< -VehicleSoilClass=
    std::string VehicleSurface;     ///< -VehicleSurface=
    std::string VehicleSoilTexture; ///< -VehicleSoilTexture=
};

struct FCommand
{
    CLI::App* App;
    std::function<int()> Run;
};

void AddSoilCommands(CLI::App& App, std::vector<FCommand>& Commands);
void AddDrawbarCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
void AddDriveCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
void AddCalibrateCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
/// sweep and sweep-merge; Argv (the arguments after the program) is recorded in the sweep CSV.
void AddSweepCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine,
                      const std::vector<std::string>& Argv);
void AddTyreCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
} // namespace Acres::Cli
