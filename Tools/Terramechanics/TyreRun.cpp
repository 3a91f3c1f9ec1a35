#include "TyreRun.h"

#include "AcresSimModel.h"
#include "AcresVehicleModel.h"
#include "Commands/Commands.h"
#include "OptionChecks.h"
#include "ToolConfig.h"

#include <cmath>
#include <fmt/core.h>

namespace Acres::Tools
{
namespace
{
[[noreturn]] void Fail(const std::string& Message) { throw FTyreInputError(Message); }

double RequireFinite(const char* Name, double V, double Min, double Max, const char* Unit)
{
    return Cli::CheckOption(Name, V, Min, Max, Unit); // never prints nan or inf
}
} // namespace

FTyreResult ComputeTyreChecked(const FTyreRequest& A);

bool SetTyreOption(FTyreRequest& Q, const std::string& Name, double V)
{
    if (Name == "theta") Q.Theta = V;
    else if (Name == "density_mg_m3" || Name == "density") Q.DensityMgM3 = V;
    else if (Name == "load_n") Q.LoadN = V;
    else if (Name == "radius_m") Q.RadiusM = V;
    else if (Name == "width_m") Q.WidthM = V;
    else if (Name == "inflation_kpa") Q.InflationKpa = V;
    else if (Name == "carcass_kpa") Q.CarcassKpa = V;
    else if (Name == "aspect_ratio") Q.AspectRatio = V;
    else if (Name == "lug_height_m") Q.LugHeightM = V;
    else if (Name == "lug_area_ratio") Q.LugAreaRatio = V;
    else if (Name == "tread_k_m") Q.TreadKM = V;
    else if (Name == "hysteresis") Q.Hysteresis = V;
    else if (Name == "max_sinkage_m") Q.MaxSinkageM = V;
    else if (Name == "rut_m") Q.RutM = V;
    else if (Name == "slip_lag") Q.SlipLag = V;
    else if (Name == "wetness") Q.Wetness = V;
    else if (Name == "root_cohesion_pa") Q.RootCohesionPa = V;
    else
        return false;
    return true;
}

FTyreResult ComputeTyre(const FTyreRequest& A)
{
    try
    {
        return ComputeTyreChecked(A);
    }
    catch (const Cli::FUsageError& E) // the plausibility checks of OptionChecks.h: the same message
    {
        Fail(E.what());
    }
}

FTyreResult ComputeTyreChecked(const FTyreRequest& A)
{
    const FSoilClass* C = FindSoilClass(A.ClassId);
    if (!C)
        Fail(fmt::format("unknown soil class '{}'; valid classes: {}", A.ClassId, SoilClassIdList()));
    if (!A.Theta)
        Fail("tyre needs --theta X");
    if (!A.LoadN)
        Fail("tyre needs --load-n N");
    if (auto E = CheckLoad(*A.LoadN))
        Fail("--load-n: " + *E);
    if (A.InflationKpa)
        Cli::CheckInflationKpa("--inflation-kpa", *A.InflationKpa);

    // The tyre: from a vehicle configuration, or from the options alone.
    FTyreParams T;
    double MaxSinkage = 0.35, CompactionLayer = 0.3;
    if (!A.Vehicle.empty())
    {
        if (A.Axle != "front" && A.Axle != "rear")
            Fail(fmt::format("--axle = {}: must be front or rear", A.Axle));
        const FVehicleConfig Config = LoadToolVehicle(A.Vehicle, A.ConfigPath);
        T = A.Axle == "front" ? Config.Vehicle.Front.Tyre : Config.Vehicle.Rear.Tyre;
        MaxSinkage = Config.MaxSinkageM();
        CompactionLayer = Config.Soil.CompactionLayerM;
        Cli::CheckWheelLoad("--load-n", *A.LoadN, Config.Vehicle.WeightN(), A.Vehicle);
    }
    else if (!A.ConfigPath.empty())
        Fail("tyre: -VehicleConfig= is read only with --vehicle maxxum|polaris (the tyre of that vehicle)");
    else if (!A.RadiusM || !A.WidthM || !A.InflationKpa)
        Fail("tyre needs --radius-m, --width-m and --inflation-kpa, or --vehicle maxxum|polaris --axle front|rear");
    else // a tyre of no vehicle: the limit of the heaviest shipped vehicle
        Cli::CheckWheelLoad("--load-n", *A.LoadN, DefaultMaxxumConfig().Vehicle.WeightN(), "maxxum");
    if (A.RadiusM) T.RadiusM = *A.RadiusM;
    if (A.WidthM) T.WidthM = *A.WidthM;
    if (A.InflationKpa) T.InflationPa = *A.InflationKpa * 1e3;
    if (A.CarcassKpa) T.CarcassPa = *A.CarcassKpa * 1e3;
    if (A.AspectRatio) T.AspectRatio = *A.AspectRatio;
    if (A.LugHeightM) T.LugHeightM = *A.LugHeightM;
    if (A.LugAreaRatio) T.LugAreaRatio = *A.LugAreaRatio;
    if (A.TreadKM) T.TreadKM = *A.TreadKM;
    if (A.Hysteresis) T.Hysteresis = *A.Hysteresis;
    if (A.MaxSinkageM) MaxSinkage = *A.MaxSinkageM;
    if (auto E = CheckTyre(T))
        Fail(*E);
    RequireFinite("--max-sinkage-m", MaxSinkage, 0.0, 2.0, "m");
    RequireFinite("--rut-m", A.RutM, 0.0, 0.35, "m");
    RequireFinite("--slip-lag", A.SlipLag, 0.0, 0.9, "");

    const double Rho0 = A.DensityMgM3 ? *A.DensityMgM3 * 1000.0 : C->FirmDensityKgM3;
    if (auto E = CheckSoilInputs(*A.Theta, Rho0, A.Wetness, A.RootCohesionPa))
        Fail(*E);
    const Cli::FSoilClamps Clamps = Cli::CheckTheta("--theta", *A.Theta, *C, Rho0);
    FTyreResult R;
    R.bSeClamped = Clamps.bSe;
    R.bDensityClamped = Clamps.bDensity;
    R.ConfigFile = A.Vehicle.empty() ? "" : ToolVehicleFile(A.Vehicle, A.ConfigPath);
    R.Tyre = T;
    // The rut before the pass compacted the soil below it (spec, "Ruts and Compaction").
    const double Rho = CompactedDensity(*C, Rho0, A.RutM, CompactionLayer);
    R.Soil = SoilStateAt(*C, *A.Theta, Rho, A.Wetness, A.RootCohesionPa);
    R.LoadN = *A.LoadN;
    R.Contact = TyreOnSoil(R.Soil, T, R.LoadN, A.SlipLag, A.RutM, MaxSinkage);
    R.Hard = TyreDeflection(T, R.LoadN);
    R.Slips = {0.05, 0.10, 0.15, 0.20};
    for (size_t I = 0; I < R.Slips.size(); ++I)
    {
        // Steady state: j = s h_r, so s_t = s (spec, "Longitudinal Force").
        const double Sl = R.Slips[I], N = R.LoadN;
        R.Ratios[I] = N > 0.0 ? JanosiForce(R.Contact.ShearCapacityN, Sl, R.Contact.ContactLengthM,
                                            R.Contact.ShearModulusM) / N
                              : 0.0;
        R.Brixius[I] = BrixiusTraction(R.Soil.ConeIndexPa, T, N, Sl).NetTractionRatio;
    }
    R.MobilityNumber = BrixiusTraction(R.Soil.ConeIndexPa, T, R.LoadN, 0.1).MobilityNumber;
    return R;
}

nlohmann::json TyreJson(const FTyreResult& R)
{
    const FTyreContact& Ct = R.Contact;
    nlohmann::json J;
    J["mode"] = static_cast<int>(Ct.Mode);
    J["load_n"] = R.LoadN;
    J["rigid_sinkage_m"] = Ct.RigidSinkageM;
    J["rigid_pressure_pa"] = Ct.RigidPressurePa;
    J["sinkage_m"] = Ct.SinkageNoSlipM;
    J["slip_sinkage_m"] = Ct.SlipSinkageM;
    J["wheel_depth_m"] = Ct.WheelDepthM;
    J["flat_length_m"] = Ct.FlatLengthM;
    J["deflection_m"] = Ct.DeflectionM;
    J["contact_length_m"] = Ct.ContactLengthM;
    J["contact_area_m2"] = Ct.ContactAreaM2;
    J["pressure_pa"] = Ct.PressurePa;
    J["compaction_resistance_n"] = Ct.CompactionResistanceN;
    J["bulldozing_resistance_n"] = Ct.BulldozingResistanceN;
    J["lug_embedding"] = Ct.LugEmbedding;
    J["soil_capacity_n"] = Ct.SoilCapacityN;
    J["interface_capacity_n"] = Ct.InterfaceCapacityN;
    J["shear_capacity_n"] = Ct.ShearCapacityN;
    J["grip_ratio"] = Ct.GripRatio;
    J["shear_modulus_m"] = Ct.ShearModulusM;
    J["rolling_coefficient"] = R.Hard.RollingCoefficient;
    J["vertical_rate_n_m"] = R.Hard.VerticalRateNM;
    J["hard_deflection_m"] = R.Hard.DeflectionM;
    J["density"] = R.Soil.DensityKgM3;
    J["density_mg_m3"] = R.Soil.DensityKgM3 / 1000.0;
    J["se"] = R.Soil.EffectiveSaturation;
    J["cone_index_pa"] = R.Soil.ConeIndexPa;
    J["traction_slips"] = R.Slips;
    J["traction_ratios"] = R.Ratios;
    J["brixius_mobility_number"] = R.MobilityNumber;
    J["brixius_net_traction_ratios"] = R.Brixius;
    J["se_clamped"] = R.bSeClamped;           // the spec's clamps acted on the inputs (Docs/SoilAndTyre.md)
    J["density_clamped"] = R.bDensityClamped;
    J["config_file"] = R.ConfigFile; // the vehicle's file read; "" for a tyre of the options alone
    return J;
}
} // namespace Acres::Tools
