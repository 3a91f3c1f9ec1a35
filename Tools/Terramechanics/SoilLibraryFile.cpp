#include "SoilLibraryFile.h"

#include "AcresJson.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace Acres::Tools
{
namespace
{
// 12 significant digits: the table's values come back as printed (117.8, not 117.80000000000001).
double Tidy(double V)
{
    if (V == 0.0 || !std::isfinite(V))
        return V;
    char Buffer[64];
    std::snprintf(Buffer, sizeof Buffer, "%.12g", V);
    return std::strtod(Buffer, nullptr);
}

constexpr double MgM3 = 1e3;
constexpr double MmH = 1e-3 / 3600.0;
} // namespace

nlohmann::json SoilStateJson(const FSoilState& S)
{
    const FSoilClass& C = *S.Class;
    nlohmann::json J;
    J["class"] = C.Id;
    J["theta"] = Tidy(S.Theta);
    J["se"] = Tidy(S.EffectiveSaturation);
    J["density"] = Tidy(S.DensityKgM3);
    J["density_mg_m3"] = Tidy(S.DensityKgM3 / MgM3);
    J["wetness"] = Tidy(S.Wetness);
    J["root_cohesion_pa"] = Tidy(S.RootCohesionPa);
    J["density_position"] = Tidy(S.DensityPosition);
    J["looseness"] = Tidy(S.Looseness);
    J["drained_friction_deg"] = Tidy(S.DrainedFrictionDeg);
    J["drained_cohesion_pa"] = Tidy(S.DrainedCohesionPa);
    J["k_soil_m"] = Tidy(S.JanosiKM);
    J["theta_saturated"] = Tidy(S.ThetaSaturated);
    J["gravimetric_water"] = Tidy(S.GravimetricWater);
    J["unit_weight_n_m3"] = Tidy(S.UnitWeightNM3);
    J["buoyant_unit_weight_n_m3"] = Tidy(S.BuoyantUnitWeightNM3);
    J["suction_pa"] = Tidy(S.SuctionPa);
    J["suction_stress_pa"] = Tidy(S.SuctionStressPa);
    J["c_d_pa"] = Tidy(S.CohesionWithSuctionPa);
    J["liquidity_index"] = Tidy(S.LiquidityIndex);
    J["c_u_pa"] = Tidy(S.UndrainedStrengthPa);
    J["f_u"] = Tidy(S.UndrainedShare);
    J["cohesion_pa"] = Tidy(S.CohesionPa);
    J["friction_deg"] = Tidy(S.FrictionDeg);
    J["bearing_capacity_pa"] = Tidy(S.BearingCapacityPa);
    J["bearing_ratio"] = Tidy(S.BearingRatio);
    J["kc"] = Tidy(S.BekkerKc);
    J["kphi"] = Tidy(S.BekkerKphi);
    J["bekker_n"] = Tidy(S.BekkerN);
    J["cone_index_pa"] = Tidy(S.ConeIndexPa);
    J["rubber_friction"] = Tidy(S.RubberFriction);
    J["rubber_adhesion_pa"] = Tidy(S.RubberAdhesionPa);
    J["metal_friction_deg"] = Tidy(S.MetalFrictionDeg);
    J["metal_adhesion_pa"] = Tidy(S.MetalAdhesionPa);
    J["bulldozing_share"] = Tidy(S.BulldozingShare);
    J["field_capacity_theta"] = Tidy(FieldCapacityTheta(C));
    J["wilting_theta"] = Tidy(WiltingTheta(C));
    return J;
}

nlohmann::json SoilClassJson(const FSoilClass& C)
{
    nlohmann::json J;
    J["id"] = C.Id;
    J["name"] = C.Name;
    J["sand_pct"] = Tidy(C.SandPct);
    J["clay_pct"] = Tidy(C.ClayPct);
    J["theta_residual"] = Tidy(C.ThetaResidual);
    J["theta_saturated"] = Tidy(C.ThetaSaturated);
    J["vg_alpha_per_m"] = Tidy(C.VgAlphaPerM);
    J["vg_n"] = Tidy(C.VgN);
    J["loose_density"] = Tidy(C.LooseDensityKgM3 / MgM3);
    J["firm_density"] = Tidy(C.FirmDensityKgM3 / MgM3);
    J["max_density"] = Tidy(C.MaxDensityKgM3 / MgM3);
    J["liquid_limit"] = Tidy(C.LiquidLimit);
    J["plastic_limit"] = Tidy(C.PlasticLimit);
    J["loose_cohesion_pa"] = Tidy(C.LooseCohesionPa);
    J["firm_cohesion_pa"] = Tidy(C.FirmCohesionPa);
    J["loose_friction_deg"] = Tidy(C.LooseFrictionDeg);
    J["firm_friction_deg"] = Tidy(C.FirmFrictionDeg);
    J["bekker_n"] = Tidy(C.BekkerN);
    J["bekker_kc"] = Tidy(C.BekkerKc);
    J["bekker_kphi"] = Tidy(C.BekkerKphi);
    J["reference_density"] = Tidy(C.ReferenceDensityKgM3 / MgM3);
    J["reference_saturation"] = Tidy(C.ReferenceSaturation);
    J["loose_janosi_m"] = Tidy(C.LooseJanosiM);
    J["firm_janosi_m"] = Tidy(C.FirmJanosiM);
    J["rubber_friction_dry"] = Tidy(C.RubberFrictionDry);
    J["rubber_friction_wet"] = Tidy(C.RubberFrictionWet);
    J["rubber_adhesion_pa"] = Tidy(C.RubberAdhesionPa);
    J["metal_friction_dry_deg"] = Tidy(C.MetalFrictionDryDeg);
    J["metal_friction_wet_deg"] = Tidy(C.MetalFrictionWetDeg);
    J["metal_adhesion_pa"] = Tidy(C.MetalAdhesionPa);
    J["cone_index_pa"] = Tidy(C.ConeIndexPa);
    J["cone_width"] = Tidy(C.ConeWidth);
    J["cone_peak"] = Tidy(C.ConePeak);
    J["cone_density_exponent"] = Tidy(C.ConeDensityExponent);
    J["bulldozing_share"] = Tidy(C.BulldozingShare);
    J["structure_factor"] = Tidy(C.StructureFactor);
    J["conductivity_mm_h"] = Tidy(C.ConductivityMS / MmH);
    J["field_capacity_theta"] = Tidy(FieldCapacityTheta(C));
    J["wilting_theta"] = Tidy(WiltingTheta(C));
    nlohmann::json States = nlohmann::json::array();
    for (double Se : ExportedSaturations)
    {
        const double Theta = ThetaAtSaturation(C, Se, C.FirmDensityKgM3);
        States.push_back(SoilStateJson(SoilStateAt(C, Theta, C.FirmDensityKgM3)));
    }
    J["states"] = States;
    return J;
}

nlohmann::json SoilLibraryJson()
{
    nlohmann::json J;
    J["format"] = "acres-soil-library";
    J["version"] = 1;
    J["note"] = "Copy of the table in Acres/Source/AcresCore/Private/AcresSoilModel.cpp, written by "
                "Tools/Terramechanics/physics_tests --export-soils. The game does not read this file. Units: "
                "densities Mg/m^3, conductivity mm/h, bekker_kc N/m^(n+1), bekker_kphi N/m^(n+2); the states are SI "
                "(density kg/m^3) at the firm density.";
    nlohmann::json Classes = nlohmann::json::array();
    for (const FSoilClass& C : SoilLibrary())
        Classes.push_back(SoilClassJson(C));
    J["classes"] = Classes;
    return J;
}

std::string SoilLibraryText() { return SoilLibraryJson().dump(2) + "\n"; }

std::vector<std::string> CompareSoilLibrary(const std::string& Text, const std::string& FileName)
{
    std::vector<std::string> Diffs;
    nlohmann::json File;
    std::string Error;
    if (!ParseJsonStrict(Text, FileName, File, Error)) // depth, duplicate keys, trailing bytes (AcresJson.h)
    {
        Diffs.push_back(Error);
        return Diffs;
    }
    const nlohmann::json Source = SoilLibraryJson();
    // Walk the source tree; every value must be in the file and agree.
    auto Walk = [&](auto&& Self, const nlohmann::json& Want, const nlohmann::json& Have, const std::string& Path) -> void {
        if (Want.is_object())
        {
            if (!Have.is_object())
            {
                Diffs.push_back(FileName + ": " + Path + ": must be an object");
                return;
            }
            for (auto It = Want.begin(); It != Want.end(); ++It)
            {
                const std::string Key = Path.empty() ? It.key() : Path + "." + It.key();
                if (It.key() == "note")
                    continue;
                if (!Have.contains(It.key()))
                    Diffs.push_back(FileName + ": " + Key + ": missing");
                else
                    Self(Self, It.value(), Have.at(It.key()), Key);
            }
            for (auto It = Have.begin(); It != Have.end(); ++It)
                if (!Want.contains(It.key()))
                    Diffs.push_back(FileName + ": " + (Path.empty() ? It.key() : Path + "." + It.key()) +
                                    ": not in the source table");
        }
        else if (Want.is_array())
        {
            if (!Have.is_array() || Have.size() != Want.size())
            {
                Diffs.push_back(FileName + ": " + Path + ": must be a list of " + std::to_string(Want.size()));
                return;
            }
            for (size_t I = 0; I < Want.size(); ++I)
                Self(Self, Want[I], Have[I], Path + "[" + std::to_string(I) + "]");
        }
        else if (Want.is_number())
        {
            const double W = Want.get<double>();
            if (!Have.is_number())
            {
                Diffs.push_back(FileName + ": " + Path + ": must be a number (source " + ShortJson(Want) + ")");
                return;
            }
            const double H = Have.get<double>();
            if (!(std::abs(H - W) <= 1e-9 * std::max(1.0, std::abs(W))))
                Diffs.push_back(FileName + ": " + Path + " = " + ShortJson(Have) + ": source table has " + ShortJson(Want));
        }
        else if (Want != Have)
            Diffs.push_back(FileName + ": " + Path + " = " + ShortJson(Have) + ": source table has " + ShortJson(Want));
    };
    Walk(Walk, Source, File, "");
    return Diffs;
}
} // namespace Acres::Tools
