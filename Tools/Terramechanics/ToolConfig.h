// ToolConfig.h: where the tools find Content/ and how they load the vehicle configurations.
#pragma once

#include "AcresConfig.h"
#include "AcresWheelGround.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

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

/// LoadMapFiles of Folder, kept for the rest of the process while the folder's files keep their names, sizes and
/// write times (a changed file loads again): the CLI tests run many commands in one process on the shipped map,
/// whose load and polygon bucket table are a fifth of a short drive. nullptr with LoadMapFiles' Errors.
std::shared_ptr<const FMapFiles> LoadMapFilesOnce(const std::string& Folder, std::vector<std::string>& Errors);
} // namespace Acres::Tools
