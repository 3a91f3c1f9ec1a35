// OptionChecks.h: every floating-point option of the command line is checked here at the door, so that the model
// never sees NaN, infinity or an absurd value and no output prints them (Docs/Config.md, "Limits").
//   - refused (FUsageError, exit 2) outside its range, with the option, the value and the range in the message;
//   - accepted with a warning on stderr in the outer EdgeShare of its range (plausible, but at its edge).
#pragma once

#include "AcresConfig.h"
#include "AcresSoilModel.h"

#include <optional>
#include <string>
#include <string_view>

namespace Acres::Cli
{
/// A number written in S, parsed locale-free (std::from_chars: "0.5" whatever the C locale a host application set;
/// a leading '+' allowed): nullopt when S is not wholly one finite number, or when it is not zero but reads as 0
/// (1e-400: below the smallest double), with the reason in Why.
std::optional<double> ParseNumber(std::string_view S, std::string* Why = nullptr);
/// A user's string for a message: at most 60 characters (the start and "...").
std::string ShortText(std::string_view S);

/// Value when finite and in Min .. Max; else FUsageError "NAME = VALUE: must be a finite number in MIN .. MAX UNIT
/// (WHY)". In the outer EdgeShare of the range (0: never) a warning on stderr.
double CheckOption(const std::string& Name, double Value, double Min, double Max, const std::string& Unit,
                   const std::string& Why = "", double EdgeShare = 0.0);
/// What the spec's clamps did to a soil input (Soil State: S_e in 0.001 .. 1; the density in 0.7 rho_l .. rho_m).
struct FSoilClamps
{
    bool bSe = false;      ///< the water content lies outside the S_e clamp at the (clamped) density
    bool bDensity = false; ///< the density lies outside 0.7 rho_l .. rho_m
};
/// A water content of a soil class at a dry density [kg/m^3]: refused (FUsageError) only when not finite or outside
/// 0 .. 1; outside what S_e's clamp [0.001, 1] leaves unchanged (about theta_r .. theta_s(rho)) it is accepted, the
/// state is that of the clamped S_e, and a note on stderr says so. Likewise for a density outside 0.7 rho_l .. rho_m.
FSoilClamps CheckTheta(const std::string& Name, double Theta, const FSoilClass& Class, double DensityKgM3);
/// A dry density [kg/m^3] given as the option Name [Mg/m^3]: refused only when not finite or not positive; outside
/// the class's clamp 0.7 rho_l .. rho_m a note on stderr. True when clamped.
bool CheckDensity(const std::string& Name, double DensityKgM3, const FSoilClass& Class);
/// A wheel load: finite, >= 0 and at most 10 times the weight of the vehicle it belongs to (WeightN).
double CheckWheelLoad(const std::string& Name, double LoadN, double WeightN, const std::string& Vehicle);
/// An inflation pressure [kPa]: 0 (the fixed-rate tyre) or 20 .. 1000 kPa (a warning below 40 kPa).
double CheckInflationKpa(const std::string& Name, double Kpa);
/// A physics step as a number or a fraction ("0.004", "1/240") [s], in 0.0005 .. 0.05; refused with the range.
double ParseStepS(const std::string& Option, const std::string& Text);
/// Why the chassis' pitch step of Vehicle is unstable at the step DtS (its pitch inertia below
/// MinStablePitchInertiaKgM2 at DtS, which grows with the step), with the bound; nullopt when stable. The loader
/// checks at 1/120 s; every tool that takes --dt checks the step it runs at.
std::optional<std::string> PitchStepProblem(const FVehicleParameters& Vehicle, double DtS);
/// The state of soil-state's options, checked as the command checks them (the command and acres.soil_state call
/// this one function, so both give the same messages): --theta or --se, --density [Mg/m^3] (default the class's firm
/// density), --wetness 0 .. 1, --root-cohesion-pa 0 .. 50 kPa; --theta and --density as CheckTheta and CheckDensity.
/// Clamps, when given, gets what the spec's clamps did (soil-state's "se_clamped" and "density_clamped").
FSoilState CheckedSoilState(const FSoilClass& Class, std::optional<double> Theta, std::optional<double> Se,
                            std::optional<double> DensityMgM3, double Wetness, double RootCohesionPa,
                            FSoilClamps* Clamps = nullptr);
} // namespace Acres::Cli
