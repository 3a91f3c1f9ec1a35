#include "DrawbarRun.h"

#include "Commands/Commands.h"
#include "OptionChecks.h"

#include "AcresSimModel.h"
#include "AcresSurfaceMap.h"
#include "ToolConfig.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <sstream>

namespace Acres::Tools
{
namespace
{
[[noreturn]] void Fail(const std::string& Message) { throw FDrawbarInputError(Message); }

double InRange(const char* Name, double V, double Min, double Max, const char* Unit)
{
    try
    {
        return Cli::CheckOption(Name, V, Min, Max, Unit); // the message never prints nan or inf
    }
    catch (const Cli::FUsageError& E)
    {
        Fail(E.what());
    }
}

/// A number for a file name: 0.35 -> "0.35", 1.2 -> "1.2" (no characters a shell or a path would misread).
std::string StemNumber(double V)
{
    std::string S = fmt::format("{}", V);
    for (char& C : S)
        if (C == '-')
            C = 'm';
    return S;
}

/// The inflation pressure of an axle: 0 (a fixed footprint) or 20 .. 400 kPa (issue 15: below 20 kPa is refused).
double CheckInflation(const char* Name, double Kpa)
{
    if (Kpa == 0.0)
        return Kpa;
    return InRange(Name, Kpa, 20.0, 400.0, "kPa (or 0 for a fixed footprint)");
}

std::string SurfaceNames(const FVehicleConfig& Config)
{
    std::string Names;
    for (const FSurfaceTemplate& T : Config.Surfaces)
        Names += (Names.empty() ? "" : ", ") + T.Name;
    return Names;
}
} // namespace

FResolvedDrawbar ResolveDrawbar(const FDrawbarRequest& Q, const FVehicleConfig* Loaded)
{
    FResolvedDrawbar R;
    R.Request = Q;
    if (Q.Vehicle != "maxxum" && Q.Vehicle != "polaris")
        Fail(fmt::format("--vehicle = {}: must be maxxum or polaris", Q.Vehicle));
    R.Config = Loaded ? *Loaded : LoadToolVehicle(Q.Vehicle, Q.ConfigPath);
    // The file read, as given (not the absolute path of this checkout), so that runs on other machines write the
    // same rows.
    R.ConfigFile = ToolVehicleFile(Q.Vehicle, Q.ConfigPath);
    FVehicleParameters& V = R.Config.Vehicle;

    // The tyres: --inflation-kpa F[,R].
    if (Q.FrontInflationKpa)
        V.Front.Tyre.InflationPa = CheckInflation("--inflation-kpa (front)", *Q.FrontInflationKpa) * 1e3;
    if (Q.RearInflationKpa)
        V.Rear.Tyre.InflationPa = CheckInflation("--inflation-kpa (rear)", *Q.RearInflationKpa) * 1e3;
    for (const FTyreParams* T : {&V.Front.Tyre, &V.Rear.Tyre})
        if (auto E = CheckTyre(*T))
            Fail(*E);
    R.FrontInflationKpa = V.Front.Tyre.InflationPa / 1e3;
    R.RearInflationKpa = V.Rear.Tyre.InflationPa / 1e3;

    // The mass: ballast at the CG, or the static axle loads (the mass and the CG from them; the pitch inertia
    // scales with the mass, as ballast spread along the frame would).
    const double WeightN = V.WeightN();
    if (Q.BallastKg != 0.0 && (Q.FrontAxleLoadN || Q.RearAxleLoadN))
        Fail("--ballast-kg and --axle-loads-n: give one of them (the axle loads set the mass)");
    if (Q.BallastKg != 0.0)
    {
        InRange("--ballast-kg", Q.BallastKg, 0.0, 9.0 * V.MassKg, "kg (up to 10 times the vehicle's weight)");
        V.PitchInertiaKgM2 *= (V.MassKg + Q.BallastKg) / V.MassKg;
        V.MassKg += Q.BallastKg;
    }
    if (Q.FrontAxleLoadN || Q.RearAxleLoadN)
    {
        if (!Q.FrontAxleLoadN || !Q.RearAxleLoadN)
            Fail("--axle-loads-n: give the front and the rear static axle load, F,R [N]");
        const double Nf = InRange("--axle-loads-n (front)", *Q.FrontAxleLoadN, 0.1 * WeightN / 2, 10.0 * WeightN, "N");
        const double Nr = InRange("--axle-loads-n (rear)", *Q.RearAxleLoadN, 0.1 * WeightN / 2, 10.0 * WeightN, "N");
        InRange("--axle-loads-n (sum)", Nf + Nr, 0.1 * WeightN, 10.0 * WeightN, "N (up to 10 times the vehicle's weight)");
        const double Mass = (Nf + Nr) / GravityMS2;
        V.PitchInertiaKgM2 *= Mass / V.MassKg;
        V.MassKg = Mass;
        V.CgBehindFrontAxleM = V.WheelbaseM * Nr / (Nf + Nr); // moments about the front axle
    }

    // The stand.
    R.Options.DtS = InRange("--dt", Q.DtS, 0.0005, 0.05, "s");
    if (const auto Pitch = Cli::PitchStepProblem(V, R.Options.DtS))
        Fail(*Pitch);
    if (const auto Carry = SuspensionCarryProblem(V)) // the loader checked the file; ballast and axle loads change it
        Fail((Q.BallastKg != 0.0 || Q.FrontAxleLoadN ? "--ballast-kg / --axle-loads-n: " : "") + *Carry);
    R.Options.SpeedMS = InRange("--speed", Q.SpeedMS, 0.1, 15.0, "m/s");
    R.Options.SlopeRad = std::atan(InRange("--slope-pct", Q.SlopePct, -30.0, 30.0, "%") / 100.0);
    R.Options.CompactionLayerM = R.Config.Soil.CompactionLayerM;
    R.Options.bRuts = Q.bRuts;
    if (Q.Gear < -1) // -1: the configuration's gear; no other negative index
        Fail(fmt::format("--gear = {}: must be in 0 .. {} ({} has {} gears)", Q.Gear,
                         static_cast<int>(V.Driveline.GearRatios.size()) - 1, Q.Vehicle, V.Driveline.GearRatios.size()));
    R.Gear = Q.Gear >= 0 ? Q.Gear : V.Driveline.Gear;
    if (R.Gear < 0 || R.Gear >= static_cast<int>(V.Driveline.GearRatios.size()))
        Fail(fmt::format("--gear = {}: must be in 0 .. {} ({} has {} gears)", Q.Gear,
                         static_cast<int>(V.Driveline.GearRatios.size()) - 1, Q.Vehicle, V.Driveline.GearRatios.size()));
    if (Q.Wetness)
        InRange("--wetness", *Q.Wetness, 0.0, 1.0, "");

    // The ground: a template (hard, or a deformable one on a class), or a class in a condition.
    std::string Stem = Q.Vehicle;
    if (!Q.Surface.empty())
    {
        const FSurfaceTemplate* T = R.Config.FindSurface(Q.Surface);
        if (!T)
            Fail(fmt::format("--surface = {}: unknown template; valid: {}", Q.Surface, SurfaceNames(R.Config)));
        if (!Q.Condition.empty())
            Fail("--condition: not with --surface (a template sets the water content, the density and the wetness)");
        if (!T->bDeformable)
        {
            if (!Q.ClassId.empty() || Q.Theta || Q.DensityMgM3)
                Fail(fmt::format("--surface = {} is a hard surface: --class, --theta and --density have no effect "
                                 "on it",
                                 Q.Surface));
            R.Soil.Model = EGroundModel::Hard;
            R.Soil.Name = T->Name;
            R.Soil.Hard = *T;
            R.Soil.Wetness = Q.Wetness.value_or(T->Wetness);
            R.Ground = T->Name;
            R.BrixiusOutsideRange = "hard surface: Brixius (ASABE D497.7) predicts tyres on soil of a cone index";
        }
        else
        {
            // A deformable template on a class: the template's water, wetness, compaction and root cohesion
            // (spec, "Surface under a Wheel"), the class from --class, soil.class or loam.
            std::string ClassId = Q.ClassId;
            if (ClassId.empty())
                ClassId = R.Config.Soil.bHasClass && R.Config.Soil.ClassId != "auto" ? R.Config.Soil.ClassId : "loam";
            const FSoilClass* C = FindSoilClass(ClassId);
            if (!C)
                Fail(fmt::format("unknown soil class '{}'; valid classes: {}", ClassId, SoilClassIdList()));
            R.Soil.Model = EGroundModel::SoilLibrary;
            R.Soil.Class = C;
            R.Soil.Name = T->Name;
            R.Soil.Theta = Q.Theta.value_or(T->Theta);
            R.Soil.DensityKgM3 = Q.DensityMgM3 ? *Q.DensityMgM3 * 1000.0
                                                : UndisturbedDensityKgM3(*C, false, T->TrafficCompaction,
                                                                         R.Config.Soil.DensityKgM3);
            R.Soil.Wetness = Q.Wetness.value_or(T->Wetness);
            R.Soil.RootCohesionPa = T->RootCohesionPa;
            R.Ground = fmt::format("{} ({})", T->Name, C->Id);
            Stem += "_" + T->Name + "_" + C->Id;
        }
        if (R.Soil.Model == EGroundModel::Hard)
            Stem += "_" + T->Name;
    }
    else
    {
        const std::string ClassId = Q.ClassId.empty() ? "loam" : Q.ClassId;
        const std::string Condition = Q.Condition.empty() ? "firm" : Q.Condition;
        const FSoilClass* C = FindSoilClass(ClassId);
        if (!C)
            Fail(fmt::format("unknown soil class '{}'; valid classes: {}", ClassId, SoilClassIdList()));
        auto Soil = Bench::NamedCondition(*C, Condition);
        if (!Soil)
        {
            std::string Names;
            for (const std::string& N : Bench::ConditionNames())
                Names += (Names.empty() ? "" : ", ") + N;
            Fail(fmt::format("unknown condition '{}'; valid conditions: {}", Condition, Names));
        }
        R.Soil = *Soil;
        if (Q.Theta)
            R.Soil.Theta = *Q.Theta;
        if (Q.DensityMgM3)
            R.Soil.DensityKgM3 = *Q.DensityMgM3 * 1000.0;
        R.Soil.Wetness = Q.Wetness.value_or(0.0);
        R.Ground = fmt::format("{} {}", C->Id, Condition);
        Stem += std::string("_") + C->Id + "_" + Condition;
    }
    if (R.Soil.Model == EGroundModel::SoilLibrary)
    {
        if (Q.Theta)
        {
            InRange("--theta", *Q.Theta, 0.0, 1.0, "m^3/m^3");
            try
            {
                const Cli::FSoilClamps Clamps = Cli::CheckTheta("--theta", *Q.Theta, *R.Soil.Class, R.Soil.DensityKgM3);
                R.bSeClamped = Clamps.bSe; // the spec's clamps acted (a note on stderr; "se_clamped" in the JSON)
                R.bDensityClamped = Clamps.bDensity;
            }
            catch (const Cli::FUsageError& E)
            {
                Fail(E.what());
            }
        }
        if (auto E = CheckSoilInputs(R.Soil.Theta, R.Soil.DensityKgM3, R.Soil.Wetness, R.Soil.RootCohesionPa))
            Fail(*E);
        const FSoilState S = R.Soil.Undisturbed();
        R.ClassId = R.Soil.Class->Id;
        R.Theta = S.Theta;
        R.DensityKgM3 = S.DensityKgM3;
        R.ConeIndexPa = S.ConeIndexPa;
        R.EffectiveSaturation = S.EffectiveSaturation;
        // Brixius (1987) was fitted to agricultural drive tyres: diameters of about 1 to 2.1 m on soils of a cone
        // index. The UTV's 0.6 m tyres are outside the data the equations came from.
        for (const FTyreParams* T : {&V.Front.Tyre, &V.Rear.Tyre})
            if (2.0 * T->RadiusM < 1.0 && R.BrixiusOutsideRange.empty())
                R.BrixiusOutsideRange = fmt::format("tyre of {:.2f} m diameter: Brixius (ASABE D497.7) was fitted "
                                                    "to agricultural tyres of about 1 to 2.1 m",
                                                    2.0 * T->RadiusM);
    }

    // The stall limit of set-pull (Docs/TestStand.md, "Held"): OECD Code 2's 15 % on a hard surface, 30 % on soil.
    if (Q.StallSlip && Q.Mode != EDrawbarMode::SetPull)
        Fail("--stall-slip without --mode set-pull: set-slip sets the slip (the stall limit judges a measured one)");
    R.Options.StallSlip = Q.StallSlip ? InRange("--stall-slip", *Q.StallSlip, 0.01, 0.95, "")
                          : R.Soil.Model == EGroundModel::Hard ? 0.15
                                                                : 0.3;

    // The stem names every input that differs from the default, so that runs do not overwrite each other.
    if (Q.Theta)
        Stem += "_theta" + StemNumber(*Q.Theta);
    if (Q.DensityMgM3)
        Stem += "_rho" + StemNumber(*Q.DensityMgM3);
    if (Q.Wetness)
        Stem += "_wet" + StemNumber(*Q.Wetness);
    if (Q.FrontInflationKpa || Q.RearInflationKpa)
        Stem += fmt::format("_p{}-{}kpa", StemNumber(R.FrontInflationKpa), StemNumber(R.RearInflationKpa));
    if (Q.BallastKg != 0.0)
        Stem += "_ballast" + StemNumber(Q.BallastKg) + "kg";
    if (Q.FrontAxleLoadN)
        Stem += fmt::format("_axles{}-{}n", StemNumber(*Q.FrontAxleLoadN), StemNumber(*Q.RearAxleLoadN));
    if (Q.SpeedMS != 2.0)
        Stem += "_v" + StemNumber(Q.SpeedMS);
    if (Q.SlopePct != 0.0)
        Stem += "_slope" + StemNumber(Q.SlopePct) + "pct";
    if (Q.DtS != 1.0 / 120.0)
        Stem += "_dt" + StemNumber(Q.DtS);
    if (Q.bRuts)
        Stem += "_ruts";
    if (Q.StallSlip)
        Stem += "_stall" + StemNumber(*Q.StallSlip);
    if (Q.Mode == EDrawbarMode::SetPull)
        Stem += V.Driveline.Kind == EDrivelineKind::Powershift ? fmt::format("_setpull_gear{}", R.Gear) : "_setpull";
    if (!Q.ConfigPath.empty())
    {
        std::string Name = std::filesystem::path(Q.ConfigPath).stem().string();
        for (char& C : Name)
            if (!std::isalnum(static_cast<unsigned char>(C)) && C != '-' && C != '_')
                C = '_';
        Stem += "_cfg-" + Name;
    }
    R.Stem = Stem;
    return R;
}

Bench::FDrawbarPoint RunDrawbarPoint(const FResolvedDrawbar& Run, double SlipOrPullN)
{
    Bench::FDrawbarPoint P = Run.Request.Mode == EDrawbarMode::SetSlip
                                 ? Bench::RunSetSlip(Run.Config, Run.Soil, SlipOrPullN, Run.Options)
                                 : Bench::RunSetPullPoint(Run.Config, Run.Soil, SlipOrPullN, Run.Gear, Run.Options);
    // Vertical equilibrium: the axle loads carry the weight's component normal to the grade, W cos(theta).
    const double OnGradeN = Run.Config.Vehicle.WeightN() * std::cos(Run.Options.SlopeRad);
    P.LoadsSumToWeight = std::abs(P.FrontLoadN + P.RearLoadN - OnGradeN) <= 0.01 * OnGradeN ? 1 : 0;
    return P;
}

std::vector<Bench::FDrawbarPoint> RunDrawbarSeries(const FResolvedDrawbar& Run, const std::vector<double>& Inputs,
                                                   const std::function<void(size_t, size_t)>& Progress,
                                                   std::optional<size_t>* StoppedAt)
{
    const bool bSetPull = Run.Request.Mode == EDrawbarMode::SetPull;
    const double Weight = Run.Config.Vehicle.WeightN();
    std::vector<Bench::FDrawbarPoint> Points;
    for (size_t I = 0; I < Inputs.size(); ++I)
    {
        Bench::FDrawbarPoint P = RunDrawbarPoint(Run, bSetPull ? Inputs[I] * Weight : Inputs[I]);
        if (Progress)
            Progress(I + 1, Inputs.size());
        Points.push_back(P);
        if (bSetPull && !P.bHeld)
        {
            if (StoppedAt)
                *StoppedAt = I;
            break;
        }
    }
    return Points;
}

const char* DefaultInputs(EDrawbarMode Mode) { return Mode == EDrawbarMode::SetSlip ? "0.05:0.30:0.05" : "0.1:0.8:0.05"; }

std::string InputsStem(EDrawbarMode Mode, const std::vector<double>& Inputs)
{
    const std::string Name = Mode == EDrawbarMode::SetSlip ? "slips" : "pulls";
    if (Inputs == ParseNumberList(DefaultInputs(Mode), "--" + Name))
        return "";
    std::string List;
    for (double V : Inputs)
        List += (List.empty() ? "" : "-") + StemNumber(V);
    if (Inputs.size() <= 8)
        return "_" + Name + List;
    uint64_t H = FnvOffsetBasis; // FNV-1a of the values' bits: the same list, the same name
    for (double V : Inputs)
        H = HashDouble(H, V);
    return fmt::format("_{}{:016x}", Name, H);
}

void CheckDrawbarInputs(EDrawbarMode Mode, const std::vector<double>& Inputs)
{
    for (double V : Inputs)
        if (Mode == EDrawbarMode::SetSlip ? !(V >= 0.0 && V < 0.95) : !(V > 0.0 && V <= 2.0))
            Fail(Mode == EDrawbarMode::SetSlip ? fmt::format("--slips: slip {} must be in 0 .. 0.95", V)
                                               : fmt::format("--pulls: {} must be a pull / weight in 0 .. 2", V));
}

std::string DrawbarCsv(const FResolvedDrawbar& Run, const std::vector<Bench::FDrawbarPoint>& Points)
{
    std::string Text = DrawbarPointHeader() + "," + DrawbarMetaHeader() + "\n";
    const std::string Meta = DrawbarMetaRow(Run);
    for (const Bench::FDrawbarPoint& P : Points)
        Text += DrawbarPointRow(P) + "," + Meta + "\n";
    return Text;
}

std::vector<double> ParseNumberList(const std::string& Text, const std::string& Name)
{
    std::vector<double> Values;
    std::stringstream Items(Text);
    std::string Item;
    auto Number = [&](const std::string& S) {
        std::string Why;
        const std::optional<double> V = Cli::ParseNumber(S, &Why); // locale-free
        if (!V)
            Fail(fmt::format("{} = {}: '{}' is {}; give A,B,C or FROM:TO:STEP", Name, Cli::ShortText(Text),
                             Cli::ShortText(S), Why));
        return *V;
    };
    while (std::getline(Items, Item, ','))
    {
        if (Item.find(':') == std::string::npos)
        {
            Values.push_back(Number(Item));
            continue;
        }
        std::stringstream Parts(Item);
        std::string A, B, C;
        std::getline(Parts, A, ':');
        std::getline(Parts, B, ':');
        std::getline(Parts, C, ':');
        const double From = Number(A), To = Number(B), Step = Number(C);
        if (!(Step > 0.0) || To < From || (To - From) / Step > 100000)
            Fail(fmt::format("{} = {}: a range FROM:TO:STEP needs FROM <= TO, STEP > 0 and at most 100000 steps",
                             Name, Cli::ShortText(Text)));
        // The I-th value is From + I Step (no accumulated rounding); the end is included within 1e-9 of a step.
        for (int I = 0; From + I * Step <= To + 1e-9 * Step; ++I)
            Values.push_back(From + I * Step);
    }
    if (Values.empty())
        Fail(fmt::format("{}: no value given", Name));
    return Values;
}

std::string CsvNumber(double V)
{
    if (!std::isfinite(V))
        throw std::logic_error("a CSV number is not finite"); // the model never gives one (tests check it)
    return fmt::format("{}", V);
}

std::string CsvText(const std::string& V)
{
    if (V.find_first_of(",\"\n\r") == std::string::npos)
        return V;
    std::string Q = "\"";
    for (char C : V)
        Q += C == '"' ? std::string("\"\"") : std::string(1, C);
    return Q + "\"";
}

std::string DrawbarMetaHeader()
{
    // (the cone index is a column of the point: cone_index_pa)
    return "vehicle,config_file,ground,class,theta,density_kg_m3,front_inflation_kpa,"
           "rear_inflation_kpa,speed_m_s,mode,slope_pct,mass_kg,brixius_outside_range,stall_slip";
}

std::string DrawbarMetaRow(const FResolvedDrawbar& R)
{
    return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}", CsvText(R.Request.Vehicle), CsvText(R.ConfigFile),
                       CsvText(R.Ground), CsvText(R.ClassId), CsvNumber(R.Theta), CsvNumber(R.DensityKgM3),
                       CsvNumber(R.FrontInflationKpa), CsvNumber(R.RearInflationKpa), CsvNumber(R.Options.SpeedMS),
                       R.Request.Mode == EDrawbarMode::SetSlip ? "set-slip" : "set-pull",
                       CsvNumber(R.Request.SlopePct), CsvNumber(R.Config.Vehicle.MassKg),
                       CsvText(R.BrixiusOutsideRange),
                       R.Request.Mode == EDrawbarMode::SetPull ? CsvNumber(R.Options.StallSlip) : std::string());
}

std::string DrawbarPointHeader()
{
    return "slip,pull_n,net_traction_ratio,tractive_efficiency,brixius_net_traction_ratio,front_load_n,"
           "rear_load_n,front_sinkage_m,rear_sinkage_m,front_slip,rear_slip,distance,cone_index_pa,"
           "rolling_resistance_n,front_rut_m,rear_rut_m,speed_result_m_s,asked_speed_m_s,steady,held,steps,not_held,loads_sum_to_weight";
}

std::string DrawbarPointRow(const Bench::FDrawbarPoint& P)
{
    std::string Row;
    for (double V : {P.Slip, P.PullN, P.NetTractionRatio, P.TractiveEfficiency, P.BrixiusNetTractionRatio,
                     P.FrontLoadN, P.RearLoadN, P.FrontSinkageM, P.RearSinkageM, P.FrontSlip, P.Slip, P.Distance,
                     P.ConeIndexPa, P.RollingResistanceN, P.FrontRutM, P.RearRutM, P.SpeedMS, P.AskedSpeedMS})
        Row += CsvNumber(V) + ",";
    return Row + fmt::format("{},{},{},{},{}", P.bConverged ? 1 : 0, P.bHeld ? 1 : 0, P.Steps, CsvText(P.NotHeld),
                             P.LoadsSumToWeight);
}
} // namespace Acres::Tools
