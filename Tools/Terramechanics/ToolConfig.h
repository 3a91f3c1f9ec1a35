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

/// tractor.json (or ConfigPath) for "maxxum". For "polaris": ConfigPath is a polaris.json (with the soil and surfaces
/// of the tractor.json beside it, else of the shipped one), or a tractor.json with a polaris.json beside it.
/// Throws FConfigError with every message of the loader.
FVehicleConfig LoadToolVehicle(const std::string& Vehicle, const std::string& ConfigPath = "");
/// The vehicle's file that LoadToolVehicle reads, spelt as given (relative stays relative, so that runs in other
/// checkouts record the same text): the tractor.json for "maxxum", the polaris.json for "polaris".
std::string ToolVehicleFile(const std::string& Vehicle, const std::string& ConfigPath = "");
} // namespace Acres::Tools
