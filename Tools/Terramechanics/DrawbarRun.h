// DrawbarRun.h: one drawbar test condition, from the words a user types to the stand's inputs, and its points.
// Shared by `terramechanics drawbar`, `terramechanics sweep` and the Python module `acres` (one computation, not
// three): FDrawbarRequest is what the options say, ResolveDrawbar checks it and builds the vehicle, the ground and
// the stand options, RunDrawbarPoint runs one slip (set-slip) or one pull (set-pull), and the CSV writers format a
// row the same way everywhere, so a Python result equals the CLI's CSV bit for bit.
#pragma once

#include "VehicleBench.h"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace Acres::Tools
{
/// Bad input of a drawbar request: the message names the option and the allowed range (CLI: exit 2; Python:
/// ValueError with the same text).
struct FDrawbarInputError : std::invalid_argument
{
    using std::invalid_argument::invalid_argument;
};

enum class EDrawbarMode
{
    SetSlip,    ///< the wheel speeds are set, the pull is measured (the spec's test)
    SetPull,    ///< the drawbar pull is set, the driveline drives at full throttle, the slip is measured (Nebraska)
};

/// What the options say. Empty / nullopt: the default of the vehicle, the class or the condition.
struct FDrawbarRequest
{
    std::string Vehicle = "maxxum";         ///< maxxum or polaris
    std::string ConfigPath;                 ///< -VehicleConfig= ("" = Content/Simulation/tractor.json)
    std::string Surface;                    ///< a template name (asphalt, concrete, gravel, mud, ...) instead of a class
    std::string ClassId;                    ///< soil class ("" = loam, or soil.class under a deformable template)
    std::string Condition;                  ///< a named condition of the class (NamedCondition; "" = firm)
    std::optional<double> Theta;            ///< [m^3/m^3] instead of the condition's
    std::optional<double> DensityMgM3;      ///< [Mg/m^3] undisturbed dry density instead of the condition's
    std::optional<double> Wetness;          ///< [-] surface wetness xi (hard surfaces and soil)
    std::optional<double> FrontInflationKpa, RearInflationKpa; ///< [kPa] p_i per axle
    double BallastKg = 0.0;                 ///< [kg] added at the CG (moves no axle share)
    std::optional<double> FrontAxleLoadN, RearAxleLoadN; ///< [N] static axle loads (set the mass and the CG)
    double SpeedMS = 2.0;                   ///< [m/s] travel speed (set-slip)
    double SlopePct = 0.0;                  ///< [%] uphill grade
    double DtS = 1.0 / 120.0;               ///< [s]
    bool bRuts = false;
    EDrawbarMode Mode = EDrawbarMode::SetSlip;
    int Gear = -1;                          ///< set-pull: the gear index; -1 the configuration's driveline.gear
    std::optional<double> StallSlip;        ///< [-] set-pull: the stall limit (0.3 on soil, 0.15 on a hard surface)
};

/// The request checked and built.
struct FResolvedDrawbar
{
    FDrawbarRequest Request;
    FVehicleConfig Config;
    Bench::FSoilCondition Soil;
    Bench::FBenchOptions Options;
    std::string ConfigFile;                 ///< the vehicle's file read, as given (ToolVehicleFile)
    bool bSeClamped = false;                ///< --theta lay outside the S_e clamp [0.001, 1] (the spec clamps it)
    bool bDensityClamped = false;           ///< the density lay outside 0.7 rho_l .. rho_m (clamped)
    std::string Ground;                     ///< "loam firm", "asphalt", "mud (loam)" ...
    std::string ClassId;                    ///< "" on a hard surface
    double Theta = 0.0, DensityKgM3 = 0.0, ConeIndexPa = 0.0, EffectiveSaturation = 0.0; ///< 0 on hard ground
    double FrontInflationKpa = 0.0, RearInflationKpa = 0.0;
    int Gear = 0;
    /// Why Brixius (ASABE D497.7) does not apply, or "" where it does: a hard surface, or tyres outside its
    /// range (the equations were fitted to agricultural tyres of 1.0 .. 2.1 m diameter, bias and radial).
    std::string BrixiusOutsideRange;
    /// A file-name-safe stem naming the condition: out/drawbar_<stem>.csv differs per run condition.
    std::string Stem;
};

/// Checks the request; throws FDrawbarInputError naming the option and its range (config errors: FConfigError).
/// Loaded, when given, is the configuration of Request.Vehicle and Request.ConfigPath already read (a sweep reads
/// each file once).
FResolvedDrawbar ResolveDrawbar(const FDrawbarRequest& Request, const FVehicleConfig* Loaded = nullptr);

/// One point: at a set slip (set-slip) or a set pull [N] (set-pull).
Bench::FDrawbarPoint RunDrawbarPoint(const FResolvedDrawbar& Run, double SlipOrPullN);

/// The points of one drawbar run, in the order of Inputs (slips, or pulls / weight in set-pull). Set-pull goes up to
/// the maximum pull: the first pull that is not held (FDrawbarPoint::bHeld) is the last point, and *StoppedAt gets
/// its index. Progress(i, n) after each point.
std::vector<Bench::FDrawbarPoint> RunDrawbarSeries(const FResolvedDrawbar& Run, const std::vector<double>& Inputs,
                                                   const std::function<void(size_t, size_t)>& Progress = {},
                                                   std::optional<size_t>* StoppedAt = nullptr);
/// Checks the slips (0 .. 0.95) or pulls / weight (0 .. 2) of a mode.
void CheckDrawbarInputs(EDrawbarMode Mode, const std::vector<double>& Inputs);
/// The text of the drawbar CSV (`terramechanics drawbar --csv`): the header, then one row per point.
std::string DrawbarCsv(const FResolvedDrawbar& Run, const std::vector<Bench::FDrawbarPoint>& Points);

/// The part of a default output name that names the inputs (--slips or --pulls): "" for the mode's default list,
/// else "_slips0.1-0.2" (a list of up to 8 values) or "_slips" and a 16-digit hash of the text.
std::string InputsStem(EDrawbarMode Mode, const std::vector<double>& Inputs);
/// The default list of each mode: slips 0.05:0.30:0.05, pulls / weight 0.1:0.8:0.05.
const char* DefaultInputs(EDrawbarMode Mode);

/// Parses a list option: "A,B,C" or "FROM:TO:STEP" (or a mix "0.05,0.1:0.3:0.1"); Name is the option in messages.
std::vector<double> ParseNumberList(const std::string& Text, const std::string& Name);

/// The metadata columns (vehicle, config file, ground, class, theta, rho, CI, inflation, speed, mode) and their
/// values for one condition, and the output columns and values of one point: the drawbar CSV is Meta + Point.
std::string DrawbarMetaHeader();
std::string DrawbarMetaRow(const FResolvedDrawbar& Run);
std::string DrawbarPointHeader();
std::string DrawbarPointRow(const Bench::FDrawbarPoint& P);
/// A number as the CSVs write it: the shortest text that reads back to the same double ("{}"), no inf/nan.
std::string CsvNumber(double V);
/// A text field of a CSV: quoted when it holds a comma, a quote or a newline.
std::string CsvText(const std::string& V);
} // namespace Acres::Tools
