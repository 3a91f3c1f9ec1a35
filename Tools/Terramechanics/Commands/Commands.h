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

/// What a subcommand does with each engine option: the text its --help shows. An option a subcommand gives no use
/// (an empty text) is refused with a message, never ignored.
struct FEngineUse
{
    std::string VehicleConfig;      ///< e.g. "reads the Maxxum's tractor.json (default Content/Simulation/tractor.json)"
    std::string VehicleSoilClass;
    std::string VehicleSurface;
    std::string VehicleSoilTexture;
};

struct FCommand
{
    CLI::App* App;
    std::function<int()> Run;
    FEngineUse Uses{};
};

/// The help text of -VehicleConfig= for the subcommands that load a vehicle (with --vehicle maxxum|polaris).
std::string VehicleConfigUse();

/// The soil class of a subcommand from --class, -VehicleSoilClass= or -VehicleSoilTexture= (the spec's engine
/// options, which name the class for every wheel). Refuses none, "auto", an unknown id, or two that disagree.
std::string ResolveClassId(const std::string& ClassOption, const FEngineOptions& Engine, const char* Subcommand);

/// Refuses an engine option that the parsed subcommand does not use; adds each subcommand's uses to its --help.
void CheckEngineOptions(const FCommand& Command, const FEngineOptions& Engine);
void DescribeEngineOptions(const FCommand& Command);

void AddSoilCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
void AddDrawbarCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
void AddDriveCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
void AddCalibrateCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
/// sweep and sweep-merge; Argv (the arguments after the program) is recorded in the sweep CSV.
void AddSweepCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine,
                      const std::vector<std::string>& Argv);
void AddTyreCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine);
} // namespace Acres::Cli
