// AcresWheelGround.h: the ground under one wheel in one step, as the pawn assembles it (spec, "Surface under a
// Wheel"): SampleSurface, then the live state of the farm on the mapped surface (FAcresFarmRuntime::Sample), the
// soil class (SoilLibraryClassAt), the density chain, the rut below the wheel and the compacted density, the soil
// state. The pawn shim, the headless host and the tests call GroundUnderWheel.
#pragma once

#include "AcresConfig.h"
#include "AcresFarmRuntime.h"
#include "AcresSurfaceMap.h"
#include "AcresVehicleModel.h"

#include <cmath>
#include <string>
#include <vector>

namespace Acres
{
/// The map files of ACRE (or of another map) as loaded.
struct FMapFiles
{
    FSurfaceMap Polygons;           ///< surface_polygons.json (empty when the file is absent)
    FU8Grid SurveyGrid;             ///< surfaces.u8 (used when the polygon file is absent)
    FU8Grid RoadMask;               ///< other maps
    FSoilUnits SoilUnits;           ///< soil_units.u8 and soils.json
    bool bHasPolygons = false, bHasSurvey = false, bHasRoadMask = false;
    FSurfaceSource Source() const;
};
/// Loads a map folder: surface_polygons.json, else surfaces.u8; soil_units.u8 with soils.json; road_mask.u8 on other
/// maps. A present but malformed file is an error (every message); a missing polygon file falls back to the grid.
bool LoadMapFiles(const std::string& Folder, FMapFiles& Out, std::vector<std::string>& Errors);

/// Everything the selection needs besides the point.
struct FGroundContext
{
    const FVehicleConfig* Config = nullptr;
    FSurfaceChoice Choice;                  ///< keys 0 .. 6, -VehicleSurface=
    FSurfaceSource Source;
    FSoilSelectionContext Soil;             ///< soil.class, -VehicleSoilClass=, -VehicleSoilTexture=, menu, units
    const FAcresFarmRuntime* Farm = nullptr;///< the farm state; nullptr without a farm
    const FRutMap* VehicleRuts = nullptr;   ///< without a farm, the vehicle's own rut map
    bool bLegacy = false;                   ///< soil.class absent and no option: the legacy soil model
    FClassTemplates Templates{};            ///< MappedTemplates(*Config); empty: looked up by name per sample
};
/// The legacy model runs when soil.class is absent and no option selects a class (spec, "Legacy Soil Model").
bool UsesLegacySoil(const FSoilConfig& Soil, const std::string& OptionClass);

/// The options of the command line and the keys that select the ground (spec, "Command-Line Options").
struct FGroundOptions
{
    FSurfaceChoice Choice;                      ///< keys 0 .. 6, -VehicleSurface=
    std::string OptionClass;                    ///< -VehicleSoilClass=
    std::optional<ESoilTexture> OptionTexture;  ///< -VehicleSoilTexture=
};
/// The spec's engine options as given on the command line (spec, "Command-Line Options"); nullopt: not given.
struct FEngineGroundOptions
{
    std::optional<std::string> SoilClass;       ///< -VehicleSoilClass=: auto or a class id of soils.json
    std::optional<std::string> Surface;         ///< -VehicleSurface=: mapped or a template of the config's surfaces
    std::optional<std::string> SoilTexture;     ///< -VehicleSoilTexture=: fine, medium or coarse
};
/// The engine options into Out (the pawn's and the drive's one decision). An unknown value is refused: false, and
/// Error names the option and lists the accepted names; Out is then unchanged.
bool ResolveEngineGroundOptions(const FVehicleConfig& Config, const FEngineGroundOptions& Given, FGroundOptions& Out,
                                std::string& Error);
/// The soil selection of a vehicle on a map (SoilLibraryClassAt's context): soil.class, the options, the menu's
/// field settings of the configuration (FVehicleConfig::FieldSoils), the field polygons and the soil units. The farm
/// (MakeFarm) and MakeGroundContext use it, so a cell of the farm and a wheel on it get the same class.
FSoilSelectionContext MakeSoilSelection(const FVehicleConfig& Config, const FMapFiles& Map,
                                        const FGroundOptions& Options);
/// The field ids of the menu's settings that are no field polygon of the map, as "FILE: fields.ID: ..." messages
/// (a setting for a field that does not exist would be accepted and never take effect).
std::vector<std::string> CheckFieldSoilsOnMap(const FVehicleConfig& Config, const FMapFiles& Map);
/// The ground context of a vehicle on a map, for the pawn and the host alike: the map's surface source and soil
/// layers, the legacy choice, the farm or (without one) the vehicle's own rut map, the template table. Config, Map,
/// Farm and OwnRuts must outlive the context.
FGroundContext MakeGroundContext(const FVehicleConfig& Config, const FMapFiles& Map, const FAcresFarmRuntime* Farm,
                                 const FRutMap* OwnRuts, const FGroundOptions& Options);

/// The ground of one wheel and how it was found.
struct FWheelGround
{
    FGroundSample Sample;
    FSurfaceSelection Surface;
    const FSoilClass* Class = nullptr;      ///< soil library: the class at the point
    ESoilRule Rule = ESoilRule::OutsideGrid;
    double UndisturbedDensityKgM3 = 0.0;
    bool bTilled = false;
    bool bReadsRuts = false;                ///< the mapped surface (the spec: keys 1 to 6 do not read the ruts)
};
/// The footprint a wheel presses in a step and where it reads the rut (this project's reading, Docs/Ruts.md): from
/// the rear of the flat part plus this step's travel to the front of the contact (the contact length plus the travel,
/// as the spec says), and the rut ahead of the leading edge by RutLookAheadM, so a wheel never reads its own rut.
struct FFootprint
{
    double BackM = 0.0;         ///< [m] behind the contact point, along the wheel heading
    double AheadM = 0.0;        ///< [m] ahead of it
    double RutReadM = 0.0;      ///< [m] where the rut is read, along the heading (negative when reversing)
};
FFootprint WheelFootprint(const FPreparedWheel& Wheel, double TravelM);
/// The point where a wheel at (X, Y) heading HeadingRad reads the rut.
FPoint2 RutReadPoint(double X, double Y, double HeadingRad, const FFootprint& Footprint);
FPoint2 RutReadPoint(double X, double Y, const FSinCos& Heading, const FFootprint& Footprint);

/// The ground at the contact point (X, Y); the rut is read at (RutX, RutY), ahead of the contact.
/// Every look-up afresh; the vehicle runtime's per-step path gives the same ground with its wheels' hints (the core's
/// private AcresWheelGroundFast.h).
FWheelGround GroundUnderWheel(const FGroundContext& Context, double X, double Y, double RutX, double RutY,
                              double MaxSinkageM);
} // namespace Acres
