// AcresConfig.h: the vehicle configuration (Content/Simulation/tractor.json, polaris.json) in SI, and its loader.
//
// tractor.json has the blocks vehicle, driveline, soil and surfaces. polaris.json has vehicle and driveline; the
// Polaris shares the soil block and the surface templates of tractor.json (spec, "Shared Use by the Polaris").
// JSON keys carry the spec's units (kPa, deg, Mg/m^3); the structs are SI. Every key is checked for its type and
// range, and an unknown key is an error, reported as "FILE: block.key = VALUE: must be RANGE".
// The vehicle, driveline and brake keys beyond the spec's tyre keys are this project's design (Docs/Vehicles.md).
#pragma once

#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace Acres
{
/// One entry of the block surfaces (spec, "Block surfaces in tractor.json").
struct FSurfaceTemplate
{
    std::string Name;
    int Index = -1;                     ///< value of the surface column of the session log (6 is "mapped")
    bool bDeformable = true;            ///< true: a soil model; false: the hard-surface model
    double Friction = 0.7;              ///< [-] mu_0, dry friction of a hard surface
    double Rolling = 0.05;              ///< [-] rolling coefficient of a hard surface
    double WetToDryRatio = 0.85;        ///< [-] q_w of a hard surface (key wet_to_dry_ratio; shipped values by name)
    double Theta = 0.2;                 ///< [m^3/m^3] water content when the farm gives none
    double Wetness = 0.0;               ///< [-] xi when the farm gives none
    double WaterDepthM = 0.0;           ///< [m] standing water when the farm gives none
    double TrafficCompaction = 0.0;     ///< [-] t_c, density between firm (0) and maximum (1)
    double RootCohesionPa = 0.0;        ///< [Pa] c_R, 0 .. 50000
};

/// The index of the selection "mapped" in the session log.
inline constexpr int MappedSurfaceIndex = 6;

/// The block soil (spec, "Block soil in tractor.json").
struct FSoilConfig
{
    bool bHasClass = true;              ///< false when soil.class is absent: the legacy model
    std::string ClassId = "auto";       ///< a class id or "auto"
    double DensityKgM3 = 0.0;           ///< [kg/m^3] undisturbed density; 0 selects the firm density of the class
    double CompactionLayerM = 0.3;      ///< [m] H_c
    double MaxSinkageM = 0.35;          ///< [m] z_max
    FLegacySoilParams Legacy;           ///< the legacy keys
};

/// What the menu sets for a field (block fields of tractor.json, this project's form of the spec's menu): a texture
/// preset (a class id, or a texture group fine / medium / coarse), or a custom soil by its wilting point. The rows
/// "the field has a texture preset" and "the field has a custom soil" of SoilLibraryClassAt read it.
struct FFieldSoilSetting
{
    std::string PresetClassId;                  ///< key texture_preset; empty: no preset
    std::optional<double> CustomWiltingTheta;   ///< [m^3/m^3] key custom_soil_wilting_theta
};
/// The settings by field id (the id of the field polygon of the surface map, e.g. "F21").
using FFieldSoilSettings = std::map<std::string, FFieldSoilSetting>;
/// The range of custom_soil_wilting_theta [m^3/m^3]: up to the largest saturated water content of the library.
inline constexpr double MaxCustomWiltingTheta = 0.45;
/// A texture preset names a soil class id or a texture group (fine, medium, coarse).
bool IsTexturePresetName(std::string_view Name);
/// The message of a bad setting (empty when it is good), for the loader and the command line alike.
std::string CheckFieldSoilSetting(const FFieldSoilSetting& Setting);

/// One axle: the tyre and the wheel's vertical and rotational parameters.
struct FAxleParameters
{
    FTyreParams Tyre;
    double SuspensionRateNM = 0.0;      ///< [N/m] per wheel, in series with the tyre; 0: no suspension (tyre only)
    double DampingRatio = 0.25;         ///< [-] of the wheel's vertical mode on the sprung mass share
    double WheelInertiaKgM2 = 100.0;    ///< [kg m^2] wheel and tyre about the axle
    double TrackM = 1.83;               ///< [m]
};

struct FVehicleParameters
{
    std::string Name = "maxxum";
    double MassKg = 5820.0;                 ///< [kg]
    double WheelbaseM = 2.642;              ///< [m]
    double CgBehindFrontAxleM = 1.5852;     ///< [m]
    double CgHeightM = 1.05;                ///< [m] above the ground at static load
    double PitchInertiaKgM2 = 7700.0;       ///< [kg m^2]
    double HitchHeightM = 0.5;              ///< [m] drawbar pin above the ground
    double HitchBehindRearAxleM = 0.9;      ///< [m]
    FAxleParameters Front, Rear;
    double CorneringStiffnessPerLoad = 5.0; ///< [1/rad] C_alpha
    double LateralRelaxationM = 0.6;        ///< [m] L_r
    double WaterDragCd = 1.1;               ///< [-]
    double HardSlipStiffness = DefaultHardSlipStiffness; ///< [-] k_s
    double MaxSinkageM = 0.0;               ///< [m] the vehicle's own sinkage limit; 0 uses soil.max_sinkage_m
    FDrivelineParameters Driveline;

    double WeightN() const { return MassKg * GravityMS2; }
    /// Static load of one wheel of an axle on level ground [N].
    double StaticWheelLoadN(bool bFront) const;
    /// Wheel contact offset from the CG in the body frame [m]: + forward, and + left (FL, FR, RL, RR order).
    double WheelForwardOfCgM(int WheelIndex) const;
    double WheelLeftOfCgM(int WheelIndex) const;
};

struct FVehicleConfig
{
    std::string SourcePath;
    FVehicleParameters Vehicle;
    FSoilConfig Soil;
    std::vector<FSurfaceTemplate> Surfaces;
    FFieldSoilSettings FieldSoils;      ///< block fields (optional): the menu's soil of each field

    const FSurfaceTemplate* FindSurface(std::string_view Name) const;
    const FSurfaceTemplate* SurfaceByIndex(int Index) const;
    /// The sinkage limit of this vehicle: its own, or soil.max_sinkage_m.
    double MaxSinkageM() const { return Vehicle.MaxSinkageM > 0.0 ? Vehicle.MaxSinkageM : Soil.MaxSinkageM; }
};

/// Limits of a configuration file (Docs/Config.md, "Limits"): templates in the surfaces block, and the lowest
/// inflation of an inflated tyre (0 selects the fixed-rate tyre).
inline constexpr size_t MaxSurfaceTemplates = 64;
inline constexpr double MinInflationPa = 20e3;
/// The smallest pitch inertia [kg m^2] whose chassis step at DtS is stable for the vehicle's wheel rates and
/// dampers, with a margin of 2 (derivation at the definition). The loader refuses a smaller one at 1/120 s.
double MinStablePitchInertiaKgM2(const FVehicleParameters& Vehicle, double DtS);
/// The most a wheel's spring (the suspension in series with the tyre) may be compressed by the wheel's static load
/// [m]: a softer one cannot carry the vehicle (its loads no longer sum to the weight; Docs/Config.md, "Limits").
inline constexpr double MaxStaticCompressionM = 0.5;
/// Why the vehicle's suspension rates cannot carry it (a wheel's static compression beyond MaxStaticCompressionM),
/// with the smallest rate that can; nullopt when they can.
std::optional<std::string> SuspensionCarryProblem(const FVehicleParameters& Vehicle);

/// The result of a load: a config, or the list of every error found.
struct FConfigResult
{
    std::optional<FVehicleConfig> Config;
    std::vector<std::string> Errors;
    /// Accepted keys that have no effect, and why (the legacy soil keys beside soil.class): the tools print them.
    std::vector<std::string> Warnings;
    std::string ErrorText() const; ///< the errors, one per line
};

/// The reference of every numeric and boolean key of tractor.json and polaris.json as Markdown tables: the key, its
/// meaning, unit, the shipped defaults (Maxxum, Polaris) and the range the loader accepts, from the loader's own key
/// tables, so that Docs/Config.md cannot drift (physics_tests --export-config-reference, test
/// Config.ReferenceInDocsIsTheLoadersTable).
std::string ConfigKeyReference();

/// Parses a configuration text. FileName prefixes every message. With Shared (polaris.json), the blocks soil and
/// surfaces are taken from Shared and must not be in the text; without it they are required.
FConfigResult ParseVehicleConfig(std::string_view Text, const std::string& FileName,
                                 const FVehicleConfig* Shared = nullptr);
/// Reads and parses a file. A missing file is an error that names it. Without Shared, the vehicle is recognised from
/// the file: one with the blocks soil or surfaces (or fields) is a tractor.json; one with neither (polaris.json,
/// vehicle and driveline only) takes them from the tractor.json beside it (SharedConfigPathFor); without that file
/// it is refused as before ("soil: missing block").
FConfigResult LoadVehicleConfig(const std::string& Path, const FVehicleConfig* Shared = nullptr);
/// True when the text's top-level object has none of the shared blocks soil, surfaces and fields (a vehicle file).
bool IsVehicleOnlyConfig(std::string_view Text);
/// The tractor.json beside a vehicle file, whose soil, surfaces and fields it shares.
std::string SharedConfigPathFor(const std::string& Path);

/// The built-in defaults (the shipped tractor.json and polaris.json are written from the same values).
FVehicleConfig DefaultMaxxumConfig();
FVehicleParameters DefaultPolarisParameters();
std::vector<FSurfaceTemplate> DefaultSurfaceTemplates();
/// The shipped wet-to-dry ratio of a hard template by name (asphalt 0.6/0.85, concrete 0.8/0.85, gravel 0.85).
double ShippedWetToDryRatio(std::string_view Name);

/// Text of a configuration in the file format (the shipped files are written with it).
std::string VehicleConfigJson(const FVehicleConfig& Config, bool bVehicleOnly);
} // namespace Acres
