// EngineOptions.cpp: the spec's engine options (-VehicleConfig=, -VehicleSoilClass=, -VehicleSurface=,
// -VehicleSoilTexture=) on the subcommands. Each subcommand states what it does with each; the rest are refused.
#include "AcresSoilModel.h"
#include "Commands.h"

#include <fmt/core.h>

namespace Acres::Cli
{
std::string VehicleConfigUse()
{
    return "the vehicle configuration: tractor.json for --vehicle maxxum (default Content/Simulation/tractor.json); "
           "for --vehicle polaris a polaris.json, alone or with a tractor.json beside it for the soil and surfaces";
}

std::string ResolveClassId(const std::string& ClassOption, const FEngineOptions& Engine, const char* Subcommand)
{
    std::string Id = ClassOption;
    auto Take = [&](const std::string& Candidate, const char* From) {
        if (!Id.empty() && Id != Candidate)
            throw FUsageError(fmt::format("{}: {} names the class '{}' and the other option '{}': give one", Subcommand,
                                          From, Candidate, Id));
        Id = Candidate;
    };
    if (!Engine.VehicleSoilClass.empty())
    {
        if (Engine.VehicleSoilClass == "auto")
            throw FUsageError(fmt::format("{}: -VehicleSoilClass=auto reads the class of the mapped soil unit below a "
                                          "wheel; {} has no map position: give a class id ({})",
                                          Subcommand, Subcommand, SoilClassIdList()));
        Take(Engine.VehicleSoilClass, "-VehicleSoilClass=");
    }
    if (!Engine.VehicleSoilTexture.empty())
    {
        const std::optional<ESoilTexture> T = ParseSoilTexture(Engine.VehicleSoilTexture);
        if (!T)
            throw FUsageError("-VehicleSoilTexture=" + Engine.VehicleSoilTexture + ": valid: fine, medium, coarse");
        Take(SoilClassFromTexture(*T).Id, "-VehicleSoilTexture=");
    }
    if (Id.empty())
        throw FUsageError(fmt::format("{} needs --class ID (or -VehicleSoilClass=ID or -VehicleSoilTexture=GROUP); "
                                      "valid classes: {}", Subcommand, SoilClassIdList()));
    if (!FindSoilClass(Id))
        throw FUsageError(fmt::format("unknown soil class '{}'; valid classes: {}", Id, SoilClassIdList()));
    return Id;
}

namespace
{
struct FEngineOption
{
    const char* Spelling;
    const std::string FEngineOptions::*Value;
    const std::string FEngineUse::*Use;
};
constexpr FEngineOption EngineOptions[] = {
    {"-VehicleConfig=", &FEngineOptions::VehicleConfig, &FEngineUse::VehicleConfig},
    {"-VehicleSoilClass=", &FEngineOptions::VehicleSoilClass, &FEngineUse::VehicleSoilClass},
    {"-VehicleSurface=", &FEngineOptions::VehicleSurface, &FEngineUse::VehicleSurface},
    {"-VehicleSoilTexture=", &FEngineOptions::VehicleSoilTexture, &FEngineUse::VehicleSoilTexture},
};
} // namespace

void CheckEngineOptions(const FCommand& Command, const FEngineOptions& Engine)
{
    for (const FEngineOption& O : EngineOptions)
        if (!(Engine.*O.Value).empty() && (Command.Uses.*O.Use).empty())
            throw FUsageError(fmt::format("{}{}: {} does not use this option (see terramechanics {} --help)",
                                          O.Spelling, Engine.*O.Value, Command.App->get_name(),
                                          Command.App->get_name()));
}

void DescribeEngineOptions(const FCommand& Command)
{
    std::string Text = "\nEngine options (the spec's spelling, before or after the subcommand):\n";
    for (const FEngineOption& O : EngineOptions)
    {
        const std::string& Use = Command.Uses.*O.Use;
        Text += fmt::format("  {:<25} {}\n", std::string(O.Spelling) + (O.Value == &FEngineOptions::VehicleConfig
                                                                              ? "PATH" : "NAME"),
                            Use.empty() ? "not used by " + Command.App->get_name() + ": refused" : Use);
    }
    Command.App->footer(Command.App->get_footer() + Text); // after the subcommand's own footer
}
} // namespace Acres::Cli
