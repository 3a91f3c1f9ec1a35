// ToolConfig.h: where the tools find Content/ and how they load the vehicle configurations.
#pragma once

#include "AcresConfig.h"

#include <stdexcept>
#include <string>

namespace Acres::Tools
{
/// A path under the repository: as given when it exists from the working folder, else under the checkout.
std::string ContentPath(const std::string& Relative);

/// A configuration that did not load: the message names the file, the key and the range.
struct FConfigError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

/// tractor.json (or TractorPath) for "maxxum"; polaris.json beside it, sharing its soil and surfaces, for "polaris".
/// Throws FConfigError with every message of the loader.
FVehicleConfig LoadToolVehicle(const std::string& Vehicle, const std::string& TractorPath = "");
} // namespace Acres::Tools
