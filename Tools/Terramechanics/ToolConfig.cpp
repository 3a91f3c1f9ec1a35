#include "ToolConfig.h"

#include <filesystem>

namespace Acres::Tools
{
std::string ContentPath(const std::string& Relative)
{
    if (Relative.empty() || std::filesystem::exists(Relative) || std::filesystem::path(Relative).is_absolute())
        return Relative;
    const std::string InCheckout = std::string(ACRES_SOURCE_DIR) + "/" + Relative;
    return std::filesystem::exists(InCheckout) ? InCheckout : Relative;
}

FVehicleConfig LoadToolVehicle(const std::string& Vehicle, const std::string& TractorPath)
{
    const std::string Tractor = ContentPath(TractorPath.empty() ? "Content/Simulation/tractor.json" : TractorPath);
    FConfigResult Base = LoadVehicleConfig(Tractor);
    if (!Base.Config)
        throw FConfigError(Base.ErrorText());
    if (Vehicle == "maxxum")
        return *Base.Config;
    if (Vehicle != "polaris")
        throw FConfigError("unknown vehicle '" + Vehicle + "': valid vehicles: maxxum, polaris");
    const std::filesystem::path Polaris = std::filesystem::path(Tractor).parent_path() / "polaris.json";
    FConfigResult P = LoadVehicleConfig(Polaris.string(), &*Base.Config);
    if (!P.Config)
        throw FConfigError(P.ErrorText());
    return *P.Config;
}
} // namespace Acres::Tools
