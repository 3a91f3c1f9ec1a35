#include "ToolConfig.h"

#include <cstdio>

#include "AcresFileIO.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>

namespace Acres::Tools
{
std::string ContentPath(const std::string& Relative)
{
    if (Relative.empty() || std::filesystem::exists(Relative) || std::filesystem::path(Relative).is_absolute())
        return Relative;
    const std::string InCheckout = std::string(ACRES_SOURCE_DIR) + "/" + Relative;
    return std::filesystem::exists(InCheckout) ? InCheckout : Relative;
}

namespace
{
FVehicleConfig Require(const FConfigResult& R)
{
    if (!R.Config)
        throw FConfigError(R.ErrorText());
    for (const std::string& W : R.Warnings) // accepted, without effect: said, never silent
        std::fprintf(stderr, "terramechanics: warning: %s\n", W.c_str());
    return *R.Config;
}

// A file with the shared blocks (soil, surfaces) is a tractor.json; a Polaris file has neither.
bool HasSharedBlocks(const std::string& Path)
{
    std::string Error;
    const std::optional<std::string> Text = ReadWholeFile(Path, Error);
    if (!Text)
        return false; // the loader reports the file
    // Only the top-level keys are kept (the loader checks the rest, nesting included).
    const nlohmann::json J = nlohmann::json::parse(
        *Text, [](int Depth, nlohmann::json::parse_event_t, nlohmann::json&) { return Depth <= 1; }, false);
    return J.is_object() && (J.contains("soil") || J.contains("surfaces"));
}

std::string Beside(const std::string& Path, const char* Name)
{
    return (std::filesystem::absolute(Path).parent_path() / Name).lexically_normal().string();
}
} // namespace

std::string ToolVehicleFile(const std::string& Vehicle, const std::string& ConfigPath)
{
    if (Vehicle != "polaris")
        return ConfigPath.empty() ? "Content/Simulation/tractor.json" : ConfigPath;
    if (ConfigPath.empty())
        return "Content/Simulation/polaris.json";
    if (!HasSharedBlocks(ContentPath(ConfigPath)))
        return ConfigPath; // a polaris.json itself
    return (std::filesystem::path(ConfigPath).parent_path() / "polaris.json").lexically_normal().string();
}

FVehicleConfig LoadToolVehicle(const std::string& Vehicle, const std::string& ConfigPath)
{
    const std::string ShippedTractor = ContentPath("Content/Simulation/tractor.json");
    if (Vehicle == "maxxum")
        return Require(LoadVehicleConfig(ConfigPath.empty() ? ShippedTractor : ContentPath(ConfigPath)));
    if (Vehicle != "polaris")
        throw FConfigError("--vehicle " + Vehicle + ": unknown vehicle; valid vehicles: maxxum, polaris");

    // The Polaris takes the soil and the surfaces of a tractor.json (spec, "Shared Use by the Polaris").
    std::string Tractor = ShippedTractor, Polaris = ContentPath("Content/Simulation/polaris.json");
    if (!ConfigPath.empty())
    {
        const std::string Given = ContentPath(ConfigPath);
        if (HasSharedBlocks(Given))
        {
            Tractor = Given; // a tractor.json: the Polaris file beside it
            Polaris = Beside(Given, "polaris.json");
            if (!std::filesystem::exists(Polaris))
                throw FConfigError(Polaris + ": cannot open: -VehicleConfig=" + ConfigPath +
                                   " is a tractor.json (it has soil and surfaces), and --vehicle polaris reads the "
                                   "polaris.json beside it; or give the Polaris file itself as -VehicleConfig=\n");
        }
        else
        {
            Polaris = Given; // a polaris.json: the tractor.json beside it, else the shipped one
            const std::string Near = Beside(Given, "tractor.json");
            if (std::filesystem::exists(Near))
                Tractor = Near;
        }
    }
    const FVehicleConfig Base = Require(LoadVehicleConfig(Tractor));
    return Require(LoadVehicleConfig(Polaris, &Base));
}
std::shared_ptr<const FMapFiles> LoadMapFilesOnce(const std::string& Folder, std::vector<std::string>& Errors)
{
    namespace fs = std::filesystem;
    std::error_code Ec;
    std::string Key = fs::weakly_canonical(Folder, Ec).string() + "\n";
    std::vector<std::string> Entries;
    for (fs::directory_iterator It(Folder, Ec), End; !Ec && It != End; It.increment(Ec))
    {
        std::error_code E2;
        const auto Size = It->is_regular_file(E2) ? It->file_size(E2) : 0;
        const auto When = It->last_write_time(E2).time_since_epoch().count();
        Entries.push_back(It->path().filename().string() + " " + std::to_string(Size) + " " + std::to_string(When));
    }
    std::sort(Entries.begin(), Entries.end());
    for (const std::string& E : Entries)
        Key += E + "\n";
    static std::mutex Guard;
    static std::vector<std::pair<std::string, std::shared_ptr<const FMapFiles>>> Kept; // the last few folders
    {
        const std::lock_guard<std::mutex> Lock(Guard);
        for (const auto& [K, M] : Kept)
            if (K == Key)
                return M;
    }
    auto Map = std::make_shared<FMapFiles>();
    if (!LoadMapFiles(Folder, *Map, Errors))
        return nullptr;
    const std::lock_guard<std::mutex> Lock(Guard);
    if (Kept.size() >= 4)
        Kept.erase(Kept.begin());
    Kept.emplace_back(Key, Map);
    return Map;
}
} // namespace Acres::Tools
