// TyreRun.h: one tyre on a soil state (`terramechanics tyre`), shared by the tool and the Python module acres.
#pragma once

#include "AcresSoilModel.h"

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace Acres::Tools
{
/// Bad input of a tyre request: the message names the option and its range.
struct FTyreInputError : std::invalid_argument
{
    using std::invalid_argument::invalid_argument;
};

/// The options of `tyre` (nullopt: the vehicle's or the built-in default).
struct FTyreRequest
{
    std::string ClassId, Vehicle, Axle = "rear", ConfigPath;
    std::optional<double> Theta, DensityMgM3, LoadN, RadiusM, WidthM, InflationKpa, CarcassKpa, AspectRatio,
        LugHeightM, LugAreaRatio, TreadKM, Hysteresis, MaxSinkageM;
    double RutM = 0.0, SlipLag = 0.0, Wetness = 0.0, RootCohesionPa = 0.0;
};

/// Sets the numeric option of that name (Python keyword spelling: "load_n", "radius_m", "density_mg_m3", ...).
/// False for an unknown name.
bool SetTyreOption(FTyreRequest& Request, const std::string& Name, double Value);

struct FTyreResult
{
    FTyreParams Tyre;
    FSoilState Soil;
    FTyreContact Contact;
    FTyreDeflection Hard;
    double LoadN = 0.0;
    std::array<double, 4> Slips{}, Ratios{}, Brixius{}; ///< steady F_s / N and Brixius NT / W at the slips
    double MobilityNumber = 0.0;                        ///< Brixius B_n at 10 % slip
    std::string ConfigFile;                             ///< the vehicle's file read (ToolVehicleFile), "" with none
    bool bSeClamped = false;      ///< the spec's S_e clamp [0.001, 1] acted on --theta (a note on stderr)
    bool bDensityClamped = false; ///< the density clamp 0.7 rho_l .. rho_m acted on --density
};

/// Checks the request (FTyreInputError, or FConfigError for the vehicle's file) and computes the tyre.
FTyreResult ComputeTyre(const FTyreRequest& Request);
/// The JSON object of `tyre --json`, in SI.
nlohmann::json TyreJson(const FTyreResult& Result);
inline nlohmann::json TyreJson(const FTyreRequest& Request) { return TyreJson(ComputeTyre(Request)); }
} // namespace Acres::Tools
