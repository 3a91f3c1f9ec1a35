// SoilLibraryFile.h: the JSON copy of the soil library (Content/Simulation/soil_library.json) and the JSON
// form of a soil state, shared by physics_tests --export-soils, the terramechanics tool and the tests.
// The game does not read the copy; the source table in AcresSoilModel.cpp is the truth.
#pragma once

#include "AcresSoilModel.h"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace Acres::Tools
{
/// The saturations of the derived "states" list of each class.
inline constexpr double ExportedSaturations[] = {0.2, 0.5, 0.8, 1.0};

/// One soil state in SI with the keys of `terramechanics soil-state --json`.
nlohmann::json SoilStateJson(const FSoilState& State);
/// One class with every key of the spec's "Keys of a Soil Class" (spec units: Mg/m^3, mm/h, Pa, deg).
nlohmann::json SoilClassJson(const FSoilClass& Class);
/// {"format": ..., "classes": [...]} for the seven classes.
nlohmann::json SoilLibraryJson();
/// The text written by --export-soils (pretty-printed, ends with a newline).
std::string SoilLibraryText();

/// Every difference between a copy and the source table, as "FILE: classes[i].key = x: source has y".
/// Empty when they agree (relative tolerance 1e-9). Malformed JSON gives one message with the parse error.
std::vector<std::string> CompareSoilLibrary(const std::string& Text, const std::string& FileName);
} // namespace Acres::Tools
