#include "OptionChecks.h"

#include "AcresConfig.h"
#include "AcresJson.h"
#include "Commands/Commands.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/core.h>

namespace Acres::Cli
{
namespace
{
// Numbers in messages: never inf or nan (the value as the user wrote it is out of range anyway).
std::string Shown(double V)
{
    if (std::isnan(V))
        return "not a number";
    if (std::isinf(V))
        return V > 0 ? "infinite" : "minus infinite";
    return fmt::format("{}", V); // the shortest text that reads back as V
}

// A bound beside a value: with 4 significant digits, or as many more as it takes to tell the two apart (a bound of
// 0.430188679 beside 0.430189 prints 0.4301887, not 0.4302).
std::string ShownApart(double Bound, double Value, int FromDigits = 4)
{
    if (!std::isfinite(Value))
        return fmt::format("{:.{}g}", Bound, FromDigits);
    for (int Digits = FromDigits; Digits < 17; ++Digits)
    {
        const std::string B = fmt::format("{:.{}g}", Bound, Digits);
        if (B != fmt::format("{:.{}g}", Value, Digits) || Bound == Value)
            return B;
    }
    return Shown(Bound);
}
} // namespace

std::optional<double> ParseNumber(std::string_view S, std::string* Why)
{
    auto No = [Why](const char* Reason) {
        if (Why)
            *Why = Reason;
        return std::nullopt;
    };
    std::string_view T = S;
    if (!T.empty() && T[0] == '+')
        T.remove_prefix(1);
    if (T.empty() || T[0] == '+')
        return No("not a number");
    double V = 0.0;
    const auto [End, Ec] = std::from_chars(T.data(), T.data() + T.size(), V);
    if (End != T.data() + T.size() || (Ec != std::errc() && Ec != std::errc::result_out_of_range))
        return No("not a number");
    if (ReadsAsZeroButIsNot(T))
        return No("not zero, but it reads as 0 (below the smallest double, 4.9e-324)");
    if (Ec != std::errc() || !std::isfinite(V))
        return No("not a finite number");
    return V;
}

std::string ShortText(std::string_view S)
{
    return S.size() <= 60 ? std::string(S) : std::string(S.substr(0, 57)) + "...";
}

double CheckOption(const std::string& Name, double Value, double Min, double Max, const std::string& Unit,
                   const std::string& Why, double EdgeShare)
{
    if (!std::isfinite(Value) || Value < Min || Value > Max)
        throw FUsageError(fmt::format("{} = {}: must be a finite number in {} .. {}{}{}", Name, Shown(Value),
                                      ShownApart(Min, Value, 6), ShownApart(Max, Value, 6),
                                      Unit.empty() ? "" : " " + Unit, Why.empty() ? "" : " (" + Why + ")"));
    const double Edge = EdgeShare * (Max - Min);
    // A lower bound of 0 (a load, a rate) is no edge of plausibility: nothing warns near it.
    if (EdgeShare > 0.0 && ((Min != 0.0 && Value < Min + Edge) || Value > Max - Edge))
        fmt::print(stderr, "terramechanics: warning: {} = {} is at the edge of its range {} .. {}{}\n", Name,
                   Shown(Value), Shown(Min), Shown(Max), Unit.empty() ? "" : " " + Unit);
    return Value;
}

FSoilClamps CheckTheta(const std::string& Name, double Theta, const FSoilClass& Class, double DensityKgM3)
{
    if (!std::isfinite(Theta) || Theta < 0.0 || Theta > 1.0)
        throw FUsageError(fmt::format("{} = {}: must be a finite water content in 0 .. 1 m^3/m^3", Name, Shown(Theta)));
    FSoilClamps Clamps;
    Clamps.bDensity = CheckDensity("--density", DensityKgM3, Class);
    // The spec's S_e = clamp((theta - theta_r) / (theta_s(rho) - theta_r), 0.001, 1) at the clamped density.
    const double Rho = std::clamp(DensityKgM3, 0.7 * Class.LooseDensityKgM3, Class.MaxDensityKgM3);
    const double Residual = Class.ThetaResidual, Saturated = SaturatedThetaAtDensity(Class, Rho);
    const double Low = Residual + 0.001 * (Saturated - Residual);
    const double RawSe = (Theta - Residual) / (Saturated - Residual);
    if (RawSe > 1.0 || RawSe < 0.001)
    {
        Clamps.bSe = true;
        const double Bound = RawSe > 1.0 ? Saturated : Low;
        fmt::print(stderr,
                   "terramechanics: note: {} = {} is {} {} = {} m^3/m^3 of {} at {} Mg/m^3: the spec clamps S_e to "
                   "{} (Soil State), so the state is that of theta = {}\n",
                   Name, Shown(Theta), RawSe > 1.0 ? "above" : "below",
                   RawSe > 1.0 ? "the saturated water content theta_s(rho)" : "theta_r + 0.001 (theta_s - theta_r)",
                   ShownApart(Bound, Theta), Class.Id, Shown(Rho / 1000.0), RawSe > 1.0 ? "1" : "0.001",
                   ShownApart(Bound, Theta));
    }
    return Clamps;
}

bool CheckDensity(const std::string& Name, double DensityKgM3, const FSoilClass& Class)
{
    if (!std::isfinite(DensityKgM3) || DensityKgM3 <= 0.0)
        throw FUsageError(fmt::format("{} = {}: must be a finite dry density above 0 Mg/m^3", Name,
                                      Shown(DensityKgM3 / 1000.0)));
    const double Low = 0.7 * Class.LooseDensityKgM3, High = Class.MaxDensityKgM3;
    if (DensityKgM3 >= Low && DensityKgM3 <= High)
        return false;
    const double Bound = DensityKgM3 < Low ? Low : High;
    fmt::print(stderr,
               "terramechanics: note: {} = {} Mg/m^3 is {} the density range of {}, {} .. {} Mg/m^3 (0.7 rho_l .. "
               "rho_m): the spec clamps the density to {} Mg/m^3 (Soil State)\n",
               Name, Shown(DensityKgM3 / 1000.0), DensityKgM3 < Low ? "below" : "above", Class.Id,
               ShownApart(Low / 1000.0, DensityKgM3 / 1000.0), ShownApart(High / 1000.0, DensityKgM3 / 1000.0),
               ShownApart(Bound / 1000.0, DensityKgM3 / 1000.0));
    return true;
}

double CheckWheelLoad(const std::string& Name, double LoadN, double WeightN, const std::string& Vehicle)
{
    return CheckOption(Name, LoadN, 0.0, 10.0 * WeightN, "N",
                       fmt::format("at most 10 times the weight of the {}, {:.0f} N", Vehicle, WeightN), 0.05);
}

double CheckInflationKpa(const std::string& Name, double Kpa)
{
    if (Kpa == 0.0)
        return Kpa; // the fixed-rate tyre
    return CheckOption(Name, Kpa, MinInflationPa / 1e3, 1000.0, "kPa", "or 0 for the fixed-rate tyre", 0.02);
}

// "1/240" or "0.004" [s], in 0.0005 .. 0.05.
double ParseStepS(const std::string& Option, const std::string& Text)
{
    double Value = NAN;
    const size_t Slash = Text.find('/');
    if (Slash == std::string::npos)
        Value = ParseNumber(Text).value_or(NAN);
    else
    {
        const auto Num = ParseNumber(std::string_view(Text).substr(0, Slash));
        const auto Den = ParseNumber(std::string_view(Text).substr(Slash + 1));
        Value = Num && Den && *Den != 0.0 ? *Num / *Den : NAN;
    }
    if (!(Value >= 1.0 / 2000.0 && Value <= 0.05))
        throw FUsageError(Option + " " + ShortText(Text) + ": must be a step in 0.0005 .. 0.05 s, as a number or a fraction (1/240)");
    return Value;
}
std::optional<std::string> PitchStepProblem(const FVehicleParameters& V, double DtS)
{
    const double MinPitch = MinStablePitchInertiaKgM2(V, DtS);
    if (V.PitchInertiaKgM2 >= MinPitch)
        return std::nullopt;
    return fmt::format("--dt = {}: the chassis' pitch step is unstable at this step: vehicle.pitch_inertia_kg_m2 = {} "
                       "must be at least {:.0f} kg m^2 at {} s (the bound grows with the step; Docs/Config.md, "
                       "\"Limits\"): a smaller --dt or a larger inertia",
                       Shown(DtS), Shown(V.PitchInertiaKgM2), std::ceil(MinPitch), Shown(DtS));
}

FSoilState CheckedSoilState(const FSoilClass& Class, std::optional<double> Theta, std::optional<double> Se,
                            std::optional<double> DensityMgM3, double Wetness, double RootCohesionPa,
                            FSoilClamps* Clamps)
{
    if (!Theta && !Se)
        throw FUsageError("soil-state needs --theta X or --se X");
    if (Theta && Se)
        throw FUsageError("--theta excludes --se");
    const double Rho = DensityMgM3 ? *DensityMgM3 * 1000.0 : Class.FirmDensityKgM3;
    if (Se && !(std::isfinite(*Se) && *Se >= 0.0 && *Se <= 1.0))
        throw FUsageError(fmt::format("--se = {}: must be a finite effective saturation in 0 .. 1", Shown(*Se)));
    CheckOption("--wetness", Wetness, 0.0, 1.0, "");
    CheckOption("--root-cohesion-pa", RootCohesionPa, 0.0, 50000.0, "Pa");
    FSoilClamps Done;
    if (Theta)
        Done = CheckTheta("--theta", *Theta, Class, Rho); // the spec's clamps, with a note
    else
    {
        Done.bDensity = CheckDensity("--density", Rho, Class);
        Done.bSe = *Se < 0.001;
        if (Done.bSe)
            fmt::print(stderr, "terramechanics: note: --se = {} is below 0.001: the spec clamps S_e to 0.001 (Soil "
                               "State)\n", Shown(*Se));
    }
    const double T = Theta ? *Theta : ThetaAtSaturation(Class, *Se, Rho);
    if (auto Error = CheckSoilInputs(T, Rho, Wetness, RootCohesionPa))
        throw FUsageError(*Error);
    if (Clamps)
        *Clamps = Done;
    return SoilStateAt(Class, T, Rho, Wetness, RootCohesionPa);
}
} // namespace Acres::Cli
