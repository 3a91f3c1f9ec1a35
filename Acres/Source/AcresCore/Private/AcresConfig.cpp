// AcresConfig.cpp: the loader and writer of tractor.json / polaris.json. One table of keys per block drives both,
// so a key is named, ranged and converted in exactly one place.
#include "AcresConfig.h"

#include "AcresFileIO.h"
#include "AcresJson.h"
#include "AcresSimModel.h"
#include "AcresUnits.h"
#include "AcresSurfaceMap.h"
#include "AcresVehicleStep.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

namespace Acres
{
namespace
{
using Json = nlohmann::ordered_json;

constexpr double Rpm = 2.0 * Pi / 60.0;

// One numeric key: name, factor from the JSON unit to SI, range in JSON units, unit text, accessors.
template <typename T>
struct FNumberKey
{
    const char* Key;
    double Scale;
    double Min, Max;
    const char* Unit;
    double (*Get)(const T&);
    void (*Set)(T&, double);
    const char* Meaning;    ///< for Docs/Config.md (ConfigKeyReference)
};

template <typename T>
struct FBoolKey
{
    const char* Key;
    bool (*Get)(const T&);
    void (*Set)(T&, bool);
};

std::string FormatNumber(double V)
{
    char Buffer[64];
    std::snprintf(Buffer, sizeof Buffer, "%.10g", V);
    return Buffer;
}

std::string Range(double Min, double Max, const char* Unit)
{
    std::string R = "in " + FormatNumber(Min) + " .. " + FormatNumber(Max);
    if (Unit && *Unit)
        R += std::string(" ") + Unit;
    return R;
}

// Reads one JSON object against its key tables and records every problem.
class FBlockReader
{
public:
    FBlockReader(const Json& InBlock, std::string InFile, std::string InPath, std::vector<std::string>& OutErrors)
        : Block(InBlock), File(std::move(InFile)), Path(std::move(InPath)), Errors(OutErrors)
    {
    }

    std::string Where(const std::string& Key) const // a key from the file is shown shortened
    {
        return File + ": " + Path + "." + (Key.size() > ShortJsonChars ? Key.substr(0, ShortJsonChars - 3) + "..." : Key);
    }
    void Error(const std::string& Key, const std::string& Message) { Errors.push_back(Where(Key) + Message); }

    const Json* Find(const char* Key)
    {
        Seen.insert(Key);
        auto It = Block.find(Key);
        return It == Block.end() ? nullptr : &*It;
    }

    template <typename T>
    void Numbers(const std::vector<FNumberKey<T>>& Keys, T& Out, bool bRequired)
    {
        for (const FNumberKey<T>& K : Keys)
        {
            const Json* V = Find(K.Key);
            if (!V)
            {
                if (bRequired)
                    Error(K.Key, ": missing (a number " + Range(K.Min, K.Max, K.Unit) + ")");
                continue;
            }
            if (!V->is_number())
            {
                Error(K.Key, " = " + ShortJson(*V) + ": must be a number " + Range(K.Min, K.Max, K.Unit));
                continue;
            }
            const double X = V->get<double>();
            if (!std::isfinite(X) || X < K.Min || X > K.Max)
            {
                Error(K.Key, " = " + FormatNumber(X) + ": must be " + Range(K.Min, K.Max, K.Unit));
                continue;
            }
            K.Set(Out, X * K.Scale);
        }
    }

    template <typename T>
    void Bools(const std::vector<FBoolKey<T>>& Keys, T& Out, bool bRequired)
    {
        for (const FBoolKey<T>& K : Keys)
        {
            const Json* V = Find(K.Key);
            if (!V)
            {
                if (bRequired)
                    Error(K.Key, ": missing (true or false)");
                continue;
            }
            if (!V->is_boolean())
            {
                Error(K.Key, " = " + ShortJson(*V) + ": must be true or false");
                continue;
            }
            K.Set(Out, V->get<bool>());
        }
    }

    void Unknown()
    {
        for (auto It = Block.begin(); It != Block.end(); ++It)
            if (!Seen.count(It.key()))
                Errors.push_back(Where(It.key()) + ": unknown key");
    }

private:
    const Json& Block;
    std::string File, Path;
    std::vector<std::string>& Errors;
    std::set<std::string> Seen;
};

// ---- Key tables ------------------------------------------------------------------------------------------

using VehicleT = FVehicleParameters;
#define ACRES_KEY(T, Key, Scale, Min, Max, Unit, Field, Meaning)                                                 \
    FNumberKey<T> { Key, Scale, Min, Max, Unit, [](const T& X) { return X.Field; }, [](T& X, double Value) { X.Field = Value; }, Meaning }
#define ACRES_SHARED_TYRE_KEY(Key, Scale, Min, Max, Unit, Field, Meaning)                                        \
    FNumberKey<VehicleT>                                                                                                \
    {                                                                                                            \
        Key, Scale, Min, Max, Unit, [](const VehicleT& X) { return X.Front.Tyre.Field; },                               \
            [](VehicleT& X, double Value) { X.Front.Tyre.Field = Value; X.Rear.Tyre.Field = Value; }, Meaning           \
    }

const std::vector<FNumberKey<VehicleT>>& VehicleKeys()
{
    static const std::vector<FNumberKey<VehicleT>> Keys = {
        // The spec's tyre keys (spec, "Tyre Keys in tractor.json").
        ACRES_KEY(VehicleT, "front_radius_m", 1, 0.05, 3, "m", Front.Tyre.RadiusM, "unloaded radius r of the front tyres (spec, Tyre Keys)"),
        ACRES_KEY(VehicleT, "rear_radius_m", 1, 0.05, 3, "m", Rear.Tyre.RadiusM, "unloaded radius r of the rear tyres"),
        ACRES_KEY(VehicleT, "front_width_m", 1, 0.05, 2, "m", Front.Tyre.WidthM, "section width b of the front tyres"),
        ACRES_KEY(VehicleT, "rear_width_m", 1, 0.05, 2, "m", Rear.Tyre.WidthM, "section width b of the rear tyres"),
        ACRES_KEY(VehicleT, "front_inflation_kpa", KPa, 0, 1000, "kPa", Front.Tyre.InflationPa, "inflation p_i of the front tyres; 0 selects the fixed-rate tyre (front_tire_stiffness_n_m)"),
        ACRES_KEY(VehicleT, "rear_inflation_kpa", KPa, 0, 1000, "kPa", Rear.Tyre.InflationPa, "inflation p_i of the rear tyres; 0 selects the fixed-rate tyre"),
        ACRES_SHARED_TYRE_KEY("tyre_carcass_kpa", KPa, 0, 500, "kPa", CarcassPa, "carcass stiffness p_c added to the inflation in the ground pressure p_g = p_i + p_c (both axles)"),
        ACRES_KEY(VehicleT, "front_aspect_ratio", 1, 0.1, 2, "", Front.Tyre.AspectRatio, "section height over width of the front tyres (the section height h = ratio b)"),
        ACRES_KEY(VehicleT, "rear_aspect_ratio", 1, 0.1, 2, "", Rear.Tyre.AspectRatio, "section height over width of the rear tyres"),
        ACRES_SHARED_TYRE_KEY("tyre_hysteresis", 1, 0, 2, "", Hysteresis, "hysteresis share of the carcass's deflection work in the rolling resistance (both axles)"),
        ACRES_SHARED_TYRE_KEY("tyre_lug_height_m", 1, 0, 0.2, "m", LugHeightM, "lug height h_l of the tread (both axles)"),
        ACRES_SHARED_TYRE_KEY("tyre_lug_area_ratio", 1, 0.01, 1, "", LugAreaRatio, "share of the tread area that the lugs cover (both axles)"),
        ACRES_SHARED_TYRE_KEY("tyre_tread_k_m", 1, 0, 0.5, "m", TreadKM, "shear deformation modulus K of the tread on a hard surface (both axles)"),
        ACRES_KEY(VehicleT, "cornering_stiffness_per_load", 1, 0, 50, "1/rad", CorneringStiffnessPerLoad, "cornering stiffness over the wheel load, C_alpha / N"),
        ACRES_KEY(VehicleT, "lateral_relaxation_m", 1, 0.01, 10, "m", LateralRelaxationM, "relaxation length of the lateral force"),
        ACRES_KEY(VehicleT, "water_drag_cd", 1, 0, 5, "", WaterDragCd, "drag coefficient of a wheel in standing water (spec, Standing Water)"),
        ACRES_KEY(VehicleT, "front_tire_stiffness_n_m", 1, 1000, 1e8, "N/m", Front.Tyre.FixedRateNM, "vertical rate of the front tyres when inflation is 0 (the fixed-rate tyre)"),
        ACRES_KEY(VehicleT, "rear_tire_stiffness_n_m", 1, 1000, 1e8, "N/m", Rear.Tyre.FixedRateNM, "vertical rate of the rear tyres when inflation is 0"),
        // This project's chassis keys (Docs/Vehicles.md).
        ACRES_KEY(VehicleT, "mass_kg", 1, 50, 100000, "kg", MassKg, "vehicle mass with ballast"),
        ACRES_KEY(VehicleT, "wheelbase_m", 1, 0.5, 10, "m", WheelbaseM, "distance from the front to the rear axle"),
        ACRES_KEY(VehicleT, "cg_behind_front_axle_m", 1, 0, 10, "m", CgBehindFrontAxleM, "centre of gravity behind the front axle (0 .. wheelbase_m)"),
        ACRES_KEY(VehicleT, "cg_height_m", 1, 0.1, 5, "m", CgHeightM, "height of the centre of gravity above the ground"),
        ACRES_KEY(VehicleT, "pitch_inertia_kg_m2", 1, 1, 1e6, "kg m^2", PitchInertiaKgM2, "pitch moment of inertia about the centre of gravity (at least the stability bound below)"),
        ACRES_KEY(VehicleT, "hitch_height_m", 1, 0, 3, "m", HitchHeightM, "height of the drawbar hitch"),
        ACRES_KEY(VehicleT, "hitch_behind_rear_axle_m", 1, 0, 5, "m", HitchBehindRearAxleM, "hitch behind the rear axle"),
        ACRES_KEY(VehicleT, "front_track_m", 1, 0.3, 5, "m", Front.TrackM, "front track width"),
        ACRES_KEY(VehicleT, "rear_track_m", 1, 0.3, 5, "m", Rear.TrackM, "rear track width"),
        ACRES_KEY(VehicleT, "front_suspension_rate_n_m", 1, 0, 1e8, "N/m", Front.SuspensionRateNM, "front axle spring rate in series with the tyre; 0: no suspension"),
        ACRES_KEY(VehicleT, "rear_suspension_rate_n_m", 1, 0, 1e8, "N/m", Rear.SuspensionRateNM, "rear axle spring rate; 0: no suspension"),
        ACRES_KEY(VehicleT, "front_damping_ratio", 1, 0, 2, "", Front.DampingRatio, "damping ratio of the front wheel's vertical mode"),
        ACRES_KEY(VehicleT, "rear_damping_ratio", 1, 0, 2, "", Rear.DampingRatio, "damping ratio of the rear wheel's vertical mode"),
        ACRES_KEY(VehicleT, "front_wheel_inertia_kg_m2", 1, 0.01, 1e4, "kg m^2", Front.WheelInertiaKgM2, "spin inertia of a front wheel"),
        ACRES_KEY(VehicleT, "rear_wheel_inertia_kg_m2", 1, 0.01, 1e4, "kg m^2", Rear.WheelInertiaKgM2, "spin inertia of a rear wheel"),
        ACRES_KEY(VehicleT, "max_sinkage_m", 1, 0, 2, "m", MaxSinkageM, "sinkage limit z_max; in vehicle: this vehicle's (0: the soil block's); in soil: both soil models'"),
    };
    return Keys;
}

using DL = FDrivelineParameters;
const std::vector<FNumberKey<DL>>& PowershiftKeys()
{
    static const std::vector<FNumberKey<DL>> Keys = {
        ACRES_KEY(DL, "engine_idle_rpm", Rpm, 300, 3000, "rpm", IdleSpeedRadS, "engine idle speed"),
        ACRES_KEY(DL, "engine_rated_rpm", Rpm, 500, 5000, "rpm", RatedSpeedRadS, "engine rated speed (idle < rated < high idle)"),
        ACRES_KEY(DL, "engine_high_idle_rpm", Rpm, 500, 6000, "rpm", HighIdleSpeedRadS, "governor's high idle: full throttle without load"),
        ACRES_KEY(DL, "engine_inertia_kg_m2", 1, 0.01, 100, "kg m^2", EngineInertiaKgM2, "engine and flywheel inertia"),
        ACRES_KEY(DL, "driveline_efficiency", 1, 0.1, 1, "", Efficiency, "mechanical efficiency from the engine to the wheels"),
        ACRES_KEY(DL, "front_drive_lead", 1, -0.1, 0.2, "", FrontDriveLead, "front axle overspeed of the mechanical front drive (lead)"),
    };
    return Keys;
}

const std::vector<FNumberKey<DL>>& CvtKeys()
{
    static const std::vector<FNumberKey<DL>> Keys = {
        ACRES_KEY(DL, "engine_power_kw", KPa, 1, 2000, "kW", EnginePowerW, "engine power of the CVT vehicle"),
        ACRES_KEY(DL, "max_axle_torque_nm", 1, 1, 1e6, "N m", MaxAxleTorqueNm, "largest axle torque of the CVT"),
        ACRES_KEY(DL, "top_speed_m_s", 1, 1, 100, "m/s", TopSpeedMS, "top speed of the CVT vehicle"),
        ACRES_KEY(DL, "driveline_efficiency", 1, 0.1, 1, "", Efficiency, "mechanical efficiency from the engine to the wheels"),
        ACRES_KEY(DL, "brake_max_pressure_mpa", 1e6, 0.1, 50, "MPa", BrakeMaxPressurePa, "brake line pressure at full brake"),
        ACRES_KEY(DL, "front_brake_gain_nm_per_mpa", 1e-6, 0, 1e5, "N m/MPa", FrontBrakeGainNmPerPa, "front brake torque per line pressure"),
        ACRES_KEY(DL, "rear_brake_gain_nm_per_mpa", 1e-6, 0, 1e5, "N m/MPa", RearBrakeGainNmPerPa, "rear brake torque per line pressure"),
    };
    return Keys;
}

const std::vector<FBoolKey<DL>>& DrivelineBools()
{
    static const std::vector<FBoolKey<DL>> Keys = {
        {"front_drive_engaged", [](const DL& X) { return X.bFrontDriveEngaged; }, [](DL& X, bool B) { X.bFrontDriveEngaged = B; }},
        {"rear_diff_locked", [](const DL& X) { return X.bRearDiffLocked; }, [](DL& X, bool B) { X.bRearDiffLocked = B; }},
        {"front_diff_locked", [](const DL& X) { return X.bFrontDiffLocked; }, [](DL& X, bool B) { X.bFrontDiffLocked = B; }},
    };
    return Keys;
}

using SoilT = FSoilConfig;
const std::vector<FNumberKey<SoilT>>& SoilKeys()
{
    static const std::vector<FNumberKey<SoilT>> Keys = {
        ACRES_KEY(SoilT, "density_mg_m3", MgM3, 0, 2.65, "Mg/m^3", DensityKgM3, "dry density of the soil, step 3 of the spec's density list; 0: the class's firm density"),
        ACRES_KEY(SoilT, "compaction_layer_m", 1, 0.01, 2, "m", CompactionLayerM, "layer H_c below a rut that the rut compacts (spec, Ruts and Compaction)"),
        ACRES_KEY(SoilT, "max_sinkage_m", 1, 0, 2, "m", MaxSinkageM, "sinkage limit z_max; in vehicle: this vehicle's (0: the soil block's); in soil: both soil models'"),
        ACRES_KEY(SoilT, "bekker_kc", 1, 0, 1e8, "N/m^(n+1)", Legacy.BekkerKc, "legacy model: cohesive modulus k_c (with a class it has no effect, and the tools warn)"),
        ACRES_KEY(SoilT, "bekker_kphi", 1, 1, 1e10, "N/m^(n+2)", Legacy.BekkerKphi, "legacy model: frictional modulus k_phi"),
        ACRES_KEY(SoilT, "bekker_n", 1, 0.1, 2, "", Legacy.BekkerN, "legacy model: sinkage exponent n"),
        ACRES_KEY(SoilT, "saturated_bekker_ratio", 1, 0.01, 2, "", Legacy.SaturatedBekkerRatio, "legacy model: k at saturation over k when dry"),
        ACRES_KEY(SoilT, "cohesion_pa", 1, 0, 1e6, "Pa", Legacy.CohesionPa, "legacy model: cohesion c"),
        ACRES_KEY(SoilT, "friction_degrees", 1, 0, 60, "deg", Legacy.FrictionDeg, "legacy model: internal friction angle phi"),
        ACRES_KEY(SoilT, "janosi_k_m", 1, 0.001, 1, "m", Legacy.JanosiKM, "legacy model: shear deformation modulus K"),
        ACRES_KEY(SoilT, "theta_residual", 1, 0, 0.5, "m^3/m^3", Legacy.ThetaResidual, "legacy model: residual water content"),
        ACRES_KEY(SoilT, "theta_saturated", 1, 0.05, 0.9, "m^3/m^3", Legacy.ThetaSaturated, "legacy model: saturated water content"),
        ACRES_KEY(SoilT, "vg_alpha_m_inv", 1, 0.01, 100, "1/m", Legacy.VgAlphaPerM, "legacy model: van Genuchten alpha"),
        ACRES_KEY(SoilT, "vg_n", 1, 1.01, 10, "", Legacy.VgN, "legacy model: van Genuchten n"),
        ACRES_KEY(SoilT, "suction_cap_pa", 1, 0, 1e7, "Pa", Legacy.SuctionCapPa, "legacy model: largest matric suction that adds strength"),
        ACRES_KEY(SoilT, "tire_deflection_ratio", 1, 0, 1, "", Legacy.TireDeflectionRatio, "legacy model: tyre deflection over section height"),
    };
    return Keys;
}

using SurfaceT = FSurfaceTemplate;
const std::vector<FNumberKey<SurfaceT>>& SurfaceKeys()
{
    static const std::vector<FNumberKey<SurfaceT>> Keys = {
        ACRES_KEY(SurfaceT, "friction", 1, 0, 3, "", Friction, "dry friction coefficient mu of a hard template (spec, Hard Surfaces)"),
        ACRES_KEY(SurfaceT, "rolling", 1, 0, 0.45, "", Rolling, "rolling resistance coefficient of a hard template"),
        ACRES_KEY(SurfaceT, "theta", 1, 0, 1, "m^3/m^3", Theta, "water content of a deformable template's soil"),
        ACRES_KEY(SurfaceT, "wetness", 1, 0, 1, "", Wetness, "surface wetness xi (0 dry .. 1 wet): lowers a hard surface's friction"),
        ACRES_KEY(SurfaceT, "water_depth_m", 1, 0, 5, "m", WaterDepthM, "standing water over the template"),
        ACRES_KEY(SurfaceT, "traffic_compaction", 1, 0, 1, "", TrafficCompaction, "traffic compaction t_c (step 2 of the density list when > 0)"),
        ACRES_KEY(SurfaceT, "root_cohesion_pa", 1, 0, 50000, "Pa", RootCohesionPa, "root cohesion of sod added to the soil's cohesion"),
        ACRES_KEY(SurfaceT, "wet_to_dry_ratio", 1, 0, 1, "", WetToDryRatio, "this project's q_w: wet over dry friction of a hard template"),
    };
    return Keys;
}
#undef ACRES_KEY
#undef ACRES_SHARED_TYRE_KEY

// The index of the shipped templates in the session log (spec, "Block surfaces in tractor.json").
struct FShippedTemplate
{
    const char* Name;
    int Index;
};
constexpr FShippedTemplate ShippedTemplates[] = {{"asphalt", 0}, {"concrete", 1}, {"gravel", 2}, {"dry_soil", 3},
                                                 {"wet_soil", 4}, {"mud", 5}, {"sod_lane", 7}, {"sod", 8},
                                                 {"dirt_track", 9}};

int ShippedIndex(std::string_view Name)
{
    for (const FShippedTemplate& S : ShippedTemplates)
        if (Name == S.Name)
            return S.Index;
    return -1;
}

std::string KindName(EDrivelineKind K) { return K == EDrivelineKind::Cvt ? "cvt" : "powershift"; }

void ReadVehicle(const Json& J, const std::string& File, FVehicleParameters& Out, std::vector<std::string>& Errors)
{
    FBlockReader R(J, File, "vehicle", Errors);
    if (const Json* Name = R.Find("name"))
    {
        if (Name->is_string())
            Out.Name = Name->get<std::string>();
        else
            R.Error("name", " = " + ShortJson(*Name) + ": must be a string");
    }
    R.Numbers(VehicleKeys(), Out, true);
    R.Unknown();
    if (Errors.empty())
    {
        if (Out.CgBehindFrontAxleM > Out.WheelbaseM)
            Errors.push_back(File + ": vehicle.cg_behind_front_axle_m = " + FormatNumber(Out.CgBehindFrontAxleM) +
                             ": must be in 0 .. wheelbase_m (" + FormatNumber(Out.WheelbaseM) + " m)");
        for (const FTyreParams* Tyre : {&Out.Front.Tyre, &Out.Rear.Tyre})
            if (auto E = CheckTyre(*Tyre))
                Errors.push_back(File + ": vehicle: " + *E);
        // Plausibility: an inflation of 0 selects the fixed-rate tyre; a pressure below 20 kPa is no tyre's.
        for (const char* Key : {"front_inflation_kpa", "rear_inflation_kpa"})
        {
            const double Pa = Key[0] == 'f' ? Out.Front.Tyre.InflationPa : Out.Rear.Tyre.InflationPa;
            if (Pa > 0.0 && Pa < MinInflationPa)
                Errors.push_back(File + ": vehicle." + Key + " = " + FormatNumber(Pa / KPa) +
                                 ": must be 0 (the fixed-rate tyre) or in " + FormatNumber(MinInflationPa / KPa) +
                                 " .. 1000 kPa");
        }
        if (Errors.empty())
            if (const auto Carry = SuspensionCarryProblem(Out))
                Errors.push_back(File + ": " + *Carry);
        if (Errors.empty())
        {
            const double MinPitch = MinStablePitchInertiaKgM2(Out, DefaultStepS);
            if (Out.PitchInertiaKgM2 < MinPitch)
                Errors.push_back(File + ": vehicle.pitch_inertia_kg_m2 = " + FormatNumber(Out.PitchInertiaKgM2) +
                                 ": must be at least " + FormatNumber(std::ceil(MinPitch)) +
                                 " kg m^2 for this vehicle's wheel rates and dampers at the step of 1/120 s "
                                 "(the chassis' pitch step is unstable below; Docs/Config.md)");
        }
    }
}

void ReadDriveline(const Json& J, const std::string& File, FDrivelineParameters& Out, std::vector<std::string>& Errors)
{
    FBlockReader R(J, File, "driveline", Errors);
    const Json* Kind = R.Find("kind");
    if (!Kind || !Kind->is_string() || (*Kind != "powershift" && *Kind != "cvt"))
    {
        R.Error("kind", (Kind ? " = " + ShortJson(*Kind) : std::string()) + ": must be \"powershift\" or \"cvt\"");
        return;
    }
    Out.Kind = *Kind == "cvt" ? EDrivelineKind::Cvt : EDrivelineKind::Powershift;
    R.Bools(DrivelineBools(), Out, true);
    if (Out.Kind == EDrivelineKind::Cvt)
    {
        R.Numbers(CvtKeys(), Out, true);
        R.Unknown();
        return;
    }
    R.Numbers(PowershiftKeys(), Out, true);
    // engine_torque_curve: [[rpm, N m], ...] with ascending speeds.
    Out.TorqueCurve.clear();
    const Json* Curve = R.Find("engine_torque_curve");
    if (!Curve || !Curve->is_array() || Curve->size() < 2)
        R.Error("engine_torque_curve", ": must be a list of at least two [rpm, N m] pairs");
    else
        for (size_t I = 0; I < Curve->size(); ++I)
        {
            const Json& P = (*Curve)[I];
            const std::string Key = "engine_torque_curve[" + std::to_string(I) + "]";
            if (!P.is_array() || P.size() != 2 || !P[0].is_number() || !P[1].is_number())
            {
                R.Error(Key, " = " + ShortJson(P) + ": must be [rpm, N m]");
                continue;
            }
            const double Speed = P[0].get<double>(), Torque = P[1].get<double>();
            if (!(Speed >= 0 && Speed <= 6000) || !(Torque >= 0 && Torque <= 1e5) ||
                (!Out.TorqueCurve.empty() && Speed * Rpm <= Out.TorqueCurve.back().SpeedRadS))
            {
                R.Error(Key, " = " + ShortJson(P) + ": must be [rpm in 0 .. 6000 ascending, N m in 0 .. 100000]");
                continue;
            }
            Out.TorqueCurve.push_back({Speed * Rpm, Torque});
        }
    Out.GearRatios.clear();
    const Json* Gears = R.Find("gear_ratios");
    if (!Gears || !Gears->is_array() || Gears->empty())
        R.Error("gear_ratios", ": must be a list of overall engine-to-rear-axle ratios in 1 .. 2000");
    else
        for (size_t I = 0; I < Gears->size(); ++I)
        {
            const Json& G = (*Gears)[I];
            if (!G.is_number() || !(G.get<double>() >= 1.0 && G.get<double>() <= 2000.0))
                R.Error("gear_ratios[" + std::to_string(I) + "]", " = " + ShortJson(G) + ": must be a ratio in 1 .. 2000");
            else
                Out.GearRatios.push_back(G.get<double>());
        }
    const Json* Gear = R.Find("gear");
    if (!Gear || !Gear->is_number_integer() || Gear->get<int64_t>() < 0 ||
        Gear->get<int64_t>() >= static_cast<int64_t>(std::max<size_t>(1, Out.GearRatios.size())))
        R.Error("gear", (Gear ? " = " + ShortJson(*Gear) : std::string()) + ": must be an index in 0 .. " +
                            std::to_string(static_cast<int>(Out.GearRatios.size()) - 1) + " of gear_ratios");
    else
        Out.Gear = Gear->get<int>();
    R.Unknown();
    if (!(Out.IdleSpeedRadS < Out.RatedSpeedRadS && Out.RatedSpeedRadS < Out.HighIdleSpeedRadS))
        Errors.push_back(File + ": driveline: engine_idle_rpm < engine_rated_rpm < engine_high_idle_rpm is required");
}

void ReadSoil(const Json& J, const std::string& File, FSoilConfig& Out, std::vector<std::string>& Errors)
{
    FBlockReader R(J, File, "soil", Errors);
    const Json* Class = R.Find("class");
    Out.bHasClass = Class != nullptr;
    if (Class)
    {
        if (!Class->is_string() || (*Class != "auto" && !FindSoilClass(Class->get<std::string>())))
            R.Error("class", " = " + ShortJson(*Class) + ": must be \"auto\" or one of " + SoilClassIdList());
        else
            Out.ClassId = Class->get<std::string>();
    }
    R.Numbers(SoilKeys(), Out, false);
    R.Unknown();
}

void ReadSurfaces(const Json& J, const std::string& File, std::vector<FSurfaceTemplate>& Out,
                  std::vector<std::string>& Errors)
{
    Out.clear();
    if (J.size() > MaxSurfaceTemplates)
    {
        Errors.push_back(File + ": surfaces: " + std::to_string(J.size()) + " templates: at most " +
                         std::to_string(MaxSurfaceTemplates));
        return;
    }
    int NextIndex = 10;
    for (auto It = J.begin(); It != J.end(); ++It)
    {
        const std::string Path = "surfaces." + It.key();
        if (!It.value().is_object())
        {
            Errors.push_back(File + ": " + Path + ": must be an object of template keys");
            continue;
        }
        if (It.key() == "mapped")
        {
            Errors.push_back(File + ": " + Path + ": \"mapped\" is the selection of the map, not a template name");
            continue;
        }
        FSurfaceTemplate T;
        T.Name = It.key();
        T.Index = ShippedIndex(T.Name);
        if (T.Index < 0)
            T.Index = NextIndex++;
        T.WetToDryRatio = ShippedWetToDryRatio(T.Name);
        FBlockReader R(It.value(), File, Path, Errors);
        const Json* Deformable = R.Find("deformable");
        if (!Deformable || !Deformable->is_boolean())
            R.Error("deformable", (Deformable ? " = " + ShortJson(*Deformable) : std::string()) + ": must be true or false");
        else
            T.bDeformable = Deformable->get<bool>();
        const size_t Before = Errors.size();
        R.Numbers(SurfaceKeys(), T, false);
        for (const char* Key : {"theta", "wetness", "water_depth_m"})
            if (!It.value().contains(Key))
                R.Error(Key, ": missing");
        if (!T.bDeformable)
            for (const char* Key : {"friction", "rolling"})
                if (!It.value().contains(Key))
                    R.Error(Key, ": missing (required on a hard surface)");
        R.Unknown();
        if (Errors.size() == Before)
            Out.push_back(T);
    }
    // The mapped surface needs the template of every map class (spec, the table of map classes): without one, a road
    // would silently become another ground.
    for (int K = 0; K < SurfaceClassCount; ++K)
    {
        const ESurfaceClass Class = static_cast<ESurfaceClass>(K);
        const std::string Name = TemplateForSurfaceClass(Class);
        if (!J.contains(Name))
            Errors.push_back(File + ": surfaces." + Name + ": missing (the template of the map class " +
                             SurfaceClassName(Class) + "; required)");
    }
}

// The block fields (this project's form of the menu's per-field soil): {"F21": {"texture_preset": "clay"},
// "F12": {"custom_soil_wilting_theta": 0.21}}. Kept apart from the spec's blocks: the menu writes it, not the designer
// of the vehicle.
void ReadFieldMenu(const Json& J, const std::string& File, FFieldSoilSettings& Out, std::vector<std::string>& Errors)
{
    Out.clear();
    for (auto It = J.begin(); It != J.end(); ++It)
    {
        const std::string Path = "fields." + It.key();
        if (It.key().empty())
        {
            Errors.push_back(File + ": fields: a field id must not be empty");
            continue;
        }
        if (!It.value().is_object())
        {
            Errors.push_back(File + ": " + Path + ": must be an object with texture_preset or custom_soil_wilting_theta");
            continue;
        }
        FBlockReader R(It.value(), File, Path, Errors);
        const size_t Before = Errors.size();
        FFieldSoilSetting S;
        if (const Json* Preset = R.Find("texture_preset"))
        {
            if (!Preset->is_string() || !IsTexturePresetName(Preset->get<std::string>()))
                R.Error("texture_preset", " = " + Preset->dump() + ": must be a soil class (" + SoilClassIdList() +
                                              ") or a texture group (fine, medium, coarse)");
            else
                S.PresetClassId = Preset->get<std::string>();
        }
        if (const Json* Wp = R.Find("custom_soil_wilting_theta"))
        {
            const double V = Wp->is_number() ? Wp->get<double>() : NAN;
            if (!(V >= 0.0 && V <= MaxCustomWiltingTheta))
                R.Error("custom_soil_wilting_theta", " = " + Wp->dump() + ": must be a number " +
                                                         Range(0.0, MaxCustomWiltingTheta, "m^3/m^3"));
            else
                S.CustomWiltingTheta = V;
        }
        R.Unknown();
        if (Errors.size() != Before)
            continue;
        if (const std::string Problem = CheckFieldSoilSetting(S); !Problem.empty())
        {
            Errors.push_back(File + ": " + Path + ": " + Problem);
            continue;
        }
        Out[It.key()] = S;
    }
}

Json Number(double V)
{
    // 12 significant digits: values come back as written (0.9051, not 0.90510000000000002).
    char Buffer[64];
    std::snprintf(Buffer, sizeof Buffer, "%.12g", V);
    return Json(std::strtod(Buffer, nullptr));
}

template <typename X>
void WriteNumbers(Json& Out, const std::vector<FNumberKey<X>>& Keys, const X& From)
{
    for (const FNumberKey<X>& K : Keys)
        Out[K.Key] = Number(K.Get(From) / K.Scale);
}
} // namespace

double MinStablePitchInertiaKgM2(const FVehicleParameters& V, double DtS)
{
    // The chassis' pitch is stepped by semi-implicit Euler (DriveHost): Q += dt M_y / I, pitch += dt Q, with the
    // moment M_y = -K pitch - C Q of the wheel rates k_i and dampers d_i at their distances x_i from the CG:
    // K = sum k_i x_i^2, C = sum d_i x_i^2. The step's amplification matrix has its eigenvalues inside the unit
    // circle iff dt^2 K / I + 2 dt C / I < 4 (the standard stability bound of the damped symplectic Euler step), so
    // I > (dt^2 K + 2 dt C) / 4. The tyre stiffens with load and the heave couples in: twice the bound is required.
    const FVehicleWheels W = MakeVehicleWheels(V);
    double K = 0.0, C = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        const double X = V.WheelForwardOfCgM(I);
        K += W.Params[I].Suspension.RateNM * X * X;
        C += W.Params[I].Suspension.DampingNsM * X * X;
    }
    const double Bound = (DtS * DtS * K + 2.0 * DtS * C) / 4.0;
    return std::isfinite(Bound) ? 2.0 * Bound : INFINITY;
}

std::optional<std::string> SuspensionCarryProblem(const FVehicleParameters& V)
{
    const FVehicleWheels W = MakeVehicleWheels(V);
    for (const int I : {0, 2}) // a front and a rear wheel
    {
        const FWheelParams& P = W.Params[I];
        const double C = StaticCompressionM(P); // N_0 / k, k the series rate of suspension and tyre
        if (C <= MaxStaticCompressionM)
            continue;
        const bool bFront = IsFrontWheel(I);
        const FAxleParameters& Axle = bFront ? V.Front : V.Rear;
        const std::string Where = bFront ? "front" : "rear";
        // 1/k_s + 1/k_t <= c_max / N_0: the slack left to the suspension [m/N].
        const double Kt = TyreDeflection(Axle.Tyre, P.StaticLoadN).VerticalRateNM;
        const double Slack = MaxStaticCompressionM / P.StaticLoadN - 1.0 / Kt;
        const std::string Load = "a " + Where + " wheel's static load of " + FormatNumber(std::round(P.StaticLoadN)) +
                                 " N compresses its spring by " + FormatNumber(C) + " m, more than " +
                                 FormatNumber(MaxStaticCompressionM) + " m";
        if (Axle.SuspensionRateNM == 0.0 || !(Slack > 0.0))
            return "vehicle: the " + Where + " tyres cannot carry the vehicle: " + Load +
                   " (the tyre alone; a higher inflation, a stiffer tyre or a lighter vehicle)";
        return "vehicle." + Where + "_suspension_rate_n_m = " + FormatNumber(Axle.SuspensionRateNM) +
               ": too soft to carry the vehicle: " + Load + "; must be at least " + FormatNumber(std::ceil(1.0 / Slack)) +
               " N/m (or 0: no suspension, the tyre alone)";
    }
    return std::nullopt;
}

double FVehicleParameters::StaticWheelLoadN(bool bFront) const
{
    const double Share = bFront ? (WheelbaseM - CgBehindFrontAxleM) / WheelbaseM : CgBehindFrontAxleM / WheelbaseM;
    return 0.5 * WeightN() * Share;
}

double FVehicleParameters::WheelForwardOfCgM(int WheelIndex) const
{
    return IsFrontWheel(WheelIndex) ? CgBehindFrontAxleM : -(WheelbaseM - CgBehindFrontAxleM);
}

double FVehicleParameters::WheelLeftOfCgM(int WheelIndex) const
{
    const double TrackM = IsFrontWheel(WheelIndex) ? Front.TrackM : Rear.TrackM;
    return (WheelIndex == FL || WheelIndex == RL) ? 0.5 * TrackM : -0.5 * TrackM;
}

const FSurfaceTemplate* FVehicleConfig::FindSurface(std::string_view Name) const
{
    for (const FSurfaceTemplate& T : Surfaces)
        if (T.Name == Name)
            return &T;
    return nullptr;
}

const FSurfaceTemplate* FVehicleConfig::SurfaceByIndex(int Index) const
{
    for (const FSurfaceTemplate& T : Surfaces)
        if (T.Index == Index)
            return &T;
    return nullptr;
}

std::string FConfigResult::ErrorText() const
{
    std::string Text;
    for (const std::string& E : Errors)
        Text += E + "\n";
    return Text;
}

double ShippedWetToDryRatio(std::string_view Name)
{
    if (Name == "asphalt")
        return 0.6 / 0.85;
    if (Name == "concrete")
        return 0.8 / 0.85;
    return 0.85; // gravel, and the default of a new hard template
}

bool IsTexturePresetName(std::string_view Name)
{
    return FindSoilClass(Name) != nullptr || ParseSoilTexture(Name).has_value();
}

std::string CheckFieldSoilSetting(const FFieldSoilSetting& S)
{
    if (!S.PresetClassId.empty() && !IsTexturePresetName(S.PresetClassId))
        return "texture_preset \"" + S.PresetClassId + "\": must be a soil class (" + SoilClassIdList() +
               ") or a texture group (fine, medium, coarse)";
    if (S.CustomWiltingTheta && !(*S.CustomWiltingTheta >= 0.0 && *S.CustomWiltingTheta <= MaxCustomWiltingTheta))
        return "custom_soil_wilting_theta = " + FormatNumber(*S.CustomWiltingTheta) + ": must be " +
               Range(0.0, MaxCustomWiltingTheta, "m^3/m^3");
    if (!S.PresetClassId.empty() && S.CustomWiltingTheta)
        return "texture_preset and custom_soil_wilting_theta both set: choose one (the preset is the first rule of "
               "SoilLibraryClassAt, so the custom soil would never take effect)";
    if (S.PresetClassId.empty() && !S.CustomWiltingTheta)
        return "needs texture_preset or custom_soil_wilting_theta";
    return {};
}

FConfigResult ParseVehicleConfig(std::string_view Text, const std::string& FileName, const FVehicleConfig* Shared)
{
    FConfigResult Result;
    Json J;
    std::string ParseError;
    if (!ParseJsonStrict(Text, FileName, J, ParseError))
    {
        Result.Errors.push_back(ParseError);
        return Result;
    }
    if (!J.is_object())
    {
        Result.Errors.push_back(FileName + ": must be a JSON object with the blocks vehicle, driveline" +
                                std::string(Shared ? "" : ", soil, surfaces"));
        return Result;
    }
    FVehicleConfig C = DefaultMaxxumConfig();
    C.SourcePath = FileName;
    std::vector<std::string>& Errors = Result.Errors;
    std::set<std::string> Blocks = {"vehicle", "driveline"};
    if (!Shared)
        Blocks.insert({"soil", "surfaces"});
    for (auto It = J.begin(); It != J.end(); ++It)
        if (!Blocks.count(It.key()) && (Shared || It.key() != "fields"))
            Errors.push_back(FileName + ": " + It.key() + ": unknown block" +
                             (Shared && (It.key() == "soil" || It.key() == "surfaces" || It.key() == "fields")
                                  ? " (the Polaris shares the soil block, the surfaces and the fields of tractor.json)"
                                  : ""));
    for (const std::string& B : Blocks)
        if (!J.contains(B) || !J[B].is_object())
            Errors.push_back(FileName + ": " + B + ": missing block (an object)");
    if (!Errors.empty())
        return Result;
    ReadVehicle(J["vehicle"], FileName, C.Vehicle, Errors);
    ReadDriveline(J["driveline"], FileName, C.Vehicle.Driveline, Errors);
    if (Shared)
    {
        C.Soil = Shared->Soil;
        C.Surfaces = Shared->Surfaces;
        C.FieldSoils = Shared->FieldSoils;
    }
    else
    {
        ReadSoil(J["soil"], FileName, C.Soil, Errors);
        ReadSurfaces(J["surfaces"], FileName, C.Surfaces, Errors);
        // The legacy keys act only without soil.class (spec, "Block soil in tractor.json"): one that differs from
        // its default beside a class is accepted and has no effect, which the tools say.
        if (C.Soil.bHasClass && J["soil"].is_object())
        {
            const FSoilConfig Default = DefaultMaxxumConfig().Soil;
            for (const FNumberKey<SoilT>& K : SoilKeys())
                if (std::string_view(K.Meaning).rfind("legacy model", 0) == 0 && J["soil"].contains(K.Key) &&
                    K.Get(C.Soil) != K.Get(Default))
                    Result.Warnings.push_back(FileName + ": soil." + K.Key + " = " + FormatNumber(K.Get(C.Soil) / K.Scale) +
                                              " has no effect: with soil.class = \"" + C.Soil.ClassId +
                                              "\" the soil library's class gives the soil; the legacy keys act only "
                                              "without a class");
        }
        if (J.contains("fields"))
        {
            if (!J["fields"].is_object())
                Errors.push_back(FileName + ": fields: must be an object of field ids");
            else
                ReadFieldMenu(J["fields"], FileName, C.FieldSoils, Errors);
        }
    }
    if (Errors.empty())
        Result.Config = std::move(C);
    return Result;
}

bool IsVehicleOnlyConfig(std::string_view Text)
{
    // Only the top-level keys are kept (the loader checks the rest, nesting included).
    const Json J = Json::parse(Text, [](int Depth, Json::parse_event_t, Json&) { return Depth <= 1; }, false);
    return J.is_object() && !J.contains("soil") && !J.contains("surfaces") && !J.contains("fields");
}

std::string SharedConfigPathFor(const std::string& Path)
{
    const size_t Slash = Path.find_last_of("/\\");
    return (Slash == std::string::npos ? std::string() : Path.substr(0, Slash + 1)) + "tractor.json";
}

FConfigResult LoadVehicleConfig(const std::string& Path, const FVehicleConfig* Shared)
{
    std::string Error;
    const auto Text = ReadWholeFile(Path, Error, MaxJsonFileBytes);
    if (!Text)
    {
        FConfigResult R;
        R.Errors.push_back(Error);
        return R;
    }
    // A vehicle file (polaris.json: vehicle and driveline only) takes the soil, the surfaces and the fields of the
    // tractor.json beside it (spec, "Shared Use by the Polaris"). Without one (or when it is this file), the plain
    // parse reports the missing blocks as before.
    if (!Shared && IsVehicleOnlyConfig(*Text))
    {
        const std::string SharedPath = SharedConfigPathFor(Path);
        std::string SharedError;
        const auto SharedText = SharedPath == Path ? std::nullopt : ReadWholeFile(SharedPath, SharedError, MaxJsonFileBytes);
        if (SharedText && !IsVehicleOnlyConfig(*SharedText))
        {
            FConfigResult Base = ParseVehicleConfig(*SharedText, SharedPath);
            if (!Base.Config)
            {
                Base.Errors.push_back(Path + ": a vehicle file (no soil or surfaces block): its soil, surfaces and "
                                      "fields come from " + SharedPath + ", which did not load");
                return Base;
            }
            FConfigResult R = ParseVehicleConfig(*Text, Path, &*Base.Config);
            R.Warnings.insert(R.Warnings.begin(), Base.Warnings.begin(), Base.Warnings.end());
            return R;
        }
    }
    return ParseVehicleConfig(*Text, Path, Shared);
}

std::vector<FSurfaceTemplate> DefaultSurfaceTemplates()
{
    auto Hard = [](const char* Name, int Index, double Friction, double Rolling) {
        FSurfaceTemplate T;
        T.Name = Name;
        T.Index = Index;
        T.bDeformable = false;
        T.Friction = Friction;
        T.Rolling = Rolling;
        T.WetToDryRatio = ShippedWetToDryRatio(Name);
        T.Theta = 0.2;
        return T;
    };
    auto Soft = [](const char* Name, int Index, double Theta, double Wetness, double Depth, double Tc, double Root) {
        FSurfaceTemplate T;
        T.Name = Name;
        T.Index = Index;
        T.Friction = 0.7;
        T.Rolling = 0.05;
        T.Theta = Theta;
        T.Wetness = Wetness;
        T.WaterDepthM = Depth;
        T.TrafficCompaction = Tc;
        T.RootCohesionPa = Root;
        return T;
    };
    return {Hard("asphalt", 0, 0.9, 0.015),
            Hard("concrete", 1, 0.85, 0.012),
            Hard("gravel", 2, 0.65, 0.035),
            Soft("dry_soil", 3, 0.12, 0, 0, 0, 0),
            Soft("wet_soil", 4, 0.38, 0.85, 0, 0, 0),
            Soft("mud", 5, 0.43, 1, 0.12, 0, 0),
            Soft("sod_lane", 7, 0.2, 0, 0, 0.6, 3000),
            Soft("sod", 8, 0.2, 0, 0, 0.2, 6000),
            Soft("dirt_track", 9, 0.2, 0, 0, 0.7, 0)};
}

FVehicleConfig DefaultMaxxumConfig()
{
    FVehicleConfig C;
    FVehicleParameters& V = C.Vehicle;
    V.Name = "maxxum";
    V.Front.Tyre = FTyreParams::MaxxumFront();
    V.Rear.Tyre = FTyreParams::MaxxumRear();
    V.Front.SuspensionRateNM = 300e3;
    V.Rear.SuspensionRateNM = 0.0;
    V.Front.DampingRatio = 0.3;
    V.Rear.DampingRatio = 0.25;
    V.Front.WheelInertiaKgM2 = 60.0;
    V.Rear.WheelInertiaKgM2 = 190.0;
    V.Front.TrackM = 1.83;
    V.Rear.TrackM = 1.83;
    FDrivelineParameters& D = V.Driveline;
    D.Kind = EDrivelineKind::Powershift;
    D.IdleSpeedRadS = 850 * Rpm;
    D.RatedSpeedRadS = 2200 * Rpm;
    D.HighIdleSpeedRadS = 2350 * Rpm;
    D.TorqueCurve = {{850 * Rpm, 420}, {1000 * Rpm, 520}, {1300 * Rpm, 640}, {1500 * Rpm, 660},
                     {1800 * Rpm, 610}, {2000 * Rpm, 560}, {2200 * Rpm, 480}, {2350 * Rpm, 430}};
    D.EngineInertiaKgM2 = 1.8;
    // Overall ratios for 3 ... 40 km/h at 2200 rpm on the rear rolling radius of about 0.87 m.
    D.GearRatios = {240.5, 160.3, 120.3, 96.2, 80.2, 68.7, 60.1, 48.1, 36.1, 28.9, 22.5, 18.0};
    D.Gear = 4;
    D.Efficiency = 0.88;
    D.FrontDriveLead = 0.02;
    D.bFrontDriveEngaged = true;
    C.Soil = FSoilConfig{};
    C.Surfaces = DefaultSurfaceTemplates();
    return C;
}

FVehicleParameters DefaultPolarisParameters()
{
    FVehicleParameters V;
    V.Name = "polaris";
    V.MassKg = 862.0;              // Ranger XP 1000: about 790 kg curb plus a driver (estimate)
    V.WheelbaseM = 2.06;           // 81 in
    V.CgBehindFrontAxleM = 1.133;  // 55 % on the rear axle
    V.CgHeightM = 0.6;
    V.PitchInertiaKgM2 = 550.0;
    V.HitchHeightM = 0.45;
    V.HitchBehindRearAxleM = 0.75;
    auto Tyre = [](double Width, double Aspect, double InflationPa) {
        FTyreParams T;
        T.RadiusM = 0.3429; // 27 in diameter
        T.WidthM = Width;
        T.InflationPa = InflationPa;
        T.CarcassPa = 15e3;
        T.AspectRatio = Aspect;
        T.Hysteresis = 0.2;
        T.LugHeightM = 0.02;
        T.LugAreaRatio = 0.3;
        T.TreadKM = 0.01;
        T.FixedRateNM = 60e3;
        return T;
    };
    V.Front.Tyre = Tyre(0.2286, 0.83, 83e3); // 27x9-12 at 12 psi
    V.Rear.Tyre = Tyre(0.2794, 0.68, 97e3);  // 27x11-12 at 14 psi
    V.Front.SuspensionRateNM = 18e3;
    V.Rear.SuspensionRateNM = 25e3;
    V.Front.DampingRatio = 0.35;
    V.Rear.DampingRatio = 0.35;
    V.Front.WheelInertiaKgM2 = 1.5;
    V.Rear.WheelInertiaKgM2 = 1.6;
    V.Front.TrackM = 1.32;
    V.Rear.TrackM = 1.32;
    V.LateralRelaxationM = 0.4;
    V.MaxSinkageM = 0.2; // spec, "Shared Use by the Polaris"
    FDrivelineParameters& D = V.Driveline;
    D.Kind = EDrivelineKind::Cvt;
    D.EnginePowerW = 61e3;         // 82 hp
    D.MaxAxleTorqueNm = 1800.0;
    D.TopSpeedMS = 26.8;           // about 60 mph
    D.Efficiency = 0.85;
    D.bFrontDriveEngaged = true;
    D.bRearDiffLocked = true;
    D.bFrontDiffLocked = false;
    D.FrontDriveLead = 0.0;
    D.BrakeMaxPressurePa = 7e6;
    D.FrontBrakeGainNmPerPa = 1.1e-4;
    D.RearBrakeGainNmPerPa = 0.9e-4;
    D.GearRatios.clear();
    D.TorqueCurve.clear();
    return V;
}

std::string VehicleConfigJson(const FVehicleConfig& C, bool bVehicleOnly)
{
    Json J;
    Json& Vehicle = J["vehicle"];
    Vehicle["name"] = C.Vehicle.Name;
    WriteNumbers(Vehicle, VehicleKeys(), C.Vehicle);
    const FDrivelineParameters& D = C.Vehicle.Driveline;
    Json& Drive = J["driveline"];
    Drive["kind"] = KindName(D.Kind);
    for (const FBoolKey<FDrivelineParameters>& K : DrivelineBools())
        Drive[K.Key] = K.Get(D);
    if (D.Kind == EDrivelineKind::Cvt)
        WriteNumbers(Drive, CvtKeys(), D);
    else
    {
        WriteNumbers(Drive, PowershiftKeys(), D);
        Json Curve = Json::array();
        for (const FEngineCurvePoint& P : D.TorqueCurve)
            Curve.push_back(Json::array({Number(P.SpeedRadS / Rpm), Number(P.TorqueNm)}));
        Drive["engine_torque_curve"] = Curve;
        Json Gears = Json::array();
        for (double G : D.GearRatios)
            Gears.push_back(Number(G));
        Drive["gear_ratios"] = Gears;
        Drive["gear"] = D.Gear;
    }
    if (!bVehicleOnly)
    {
        Json& Soil = J["soil"];
        if (C.Soil.bHasClass)
            Soil["class"] = C.Soil.ClassId;
        WriteNumbers(Soil, SoilKeys(), C.Soil);
        Json& Surfaces = J["surfaces"];
        for (const FSurfaceTemplate& T : C.Surfaces)
        {
            Json& E = Surfaces[T.Name];
            E["deformable"] = T.bDeformable;
            for (const FNumberKey<FSurfaceTemplate>& K : SurfaceKeys())
                if (K.Key != std::string_view("wet_to_dry_ratio") || !T.bDeformable)
                    E[K.Key] = Number(K.Get(T) / K.Scale);
        }
        // The menu's block only when a field has a setting (the shipped tractor.json has none).
        for (const auto& [Field, S] : C.FieldSoils)
        {
            Json& E = J["fields"][Field];
            if (!S.PresetClassId.empty())
                E["texture_preset"] = S.PresetClassId;
            if (S.CustomWiltingTheta)
                E["custom_soil_wilting_theta"] = Number(*S.CustomWiltingTheta);
        }
    }
    return J.dump(2) + "\n";
}
namespace
{
std::string RangeText(double Min, double Max)
{
    return FormatNumber(Min) + " .. " + FormatNumber(Max);
}

template <typename T>
void KeyTable(std::string& Out, const char* Title, const std::vector<FNumberKey<T>>& Keys, const T* Maxxum,
              const T* Polaris)
{
    Out += std::string("### ") + Title + "\n\n| Key | Meaning | Unit | Maxxum | Polaris | Range |\n|---|---|---|---|---|---|\n";
    for (const FNumberKey<T>& K : Keys)
        Out += std::string("| `") + K.Key + "` | " + K.Meaning + " | " + K.Unit + " | " +
               (Maxxum ? FormatNumber(K.Get(*Maxxum) / K.Scale) : std::string("-")) + " | " +
               (Polaris ? FormatNumber(K.Get(*Polaris) / K.Scale) : std::string("-")) + " | " +
               RangeText(K.Min, K.Max) + " |\n";
    Out += "\n";
}
} // namespace

std::string ConfigKeyReference()
{
    const FVehicleConfig Maxxum = DefaultMaxxumConfig();
    const FVehicleParameters Polaris = DefaultPolarisParameters();
    std::string Out;
    KeyTable(Out, "vehicle", VehicleKeys(), &Maxxum.Vehicle, &Polaris);
    KeyTable(Out, "driveline (kind powershift: the Maxxum)", PowershiftKeys(), &Maxxum.Vehicle.Driveline,
             static_cast<const DL*>(nullptr));
    KeyTable(Out, "driveline (kind cvt: the Polaris)", CvtKeys(), static_cast<const DL*>(nullptr), &Polaris.Driveline);
    Out += "Booleans of the driveline (true or false): ";
    for (const FBoolKey<DL>& K : DrivelineBools())
        Out += std::string("`") + K.Key + "` (Maxxum " + (K.Get(Maxxum.Vehicle.Driveline) ? "true" : "false") +
               ", Polaris " + (K.Get(Polaris.Driveline) ? "true" : "false") + ") ";
    Out += "\n\n";
    KeyTable(Out, "soil (tractor.json; the Polaris shares it)", SoilKeys(), &Maxxum.Soil,
             static_cast<const SoilT*>(nullptr));
    Out += "### surfaces (each template; the defaults are the shipped templates' in tractor.json)\n\n"
           "| Key | Meaning | Unit | Range |\n|---|---|---|---|\n";
    for (const FNumberKey<SurfaceT>& K : SurfaceKeys())
        Out += std::string("| `") + K.Key + "` | " + K.Meaning + " | " + K.Unit + " | " + RangeText(K.Min, K.Max) +
               " |\n";
    return Out;
}
} // namespace Acres
