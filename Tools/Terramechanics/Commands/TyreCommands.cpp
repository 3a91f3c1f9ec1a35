// tyre and hard: one tyre on a soil state, and the friction curve of a hard surface.
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"
#include "Commands.h"
#include "OptionChecks.h"
#include "ToolConfig.h"
#include "TableOutputs.h"
#include "TyreRun.h"

#include <cmath>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <optional>

namespace Acres::Cli
{
namespace
{
struct FTyreArgs
{
    std::string ClassId, Vehicle, Axle = "rear";
    std::optional<double> Theta, DensityMgM3, LoadN, RadiusM, WidthM, InflationKpa, CarcassKpa, AspectRatio, LugHeightM,
        LugAreaRatio, TreadKM, Hysteresis, MaxSinkageM;
    double RutM = 0.0, SlipLag = 0.0, Wetness = 0.0, RootCohesionPa = 0.0;
    bool bJson = false, bAxleGiven = false;
    std::string Csv, PlotPath;
};

struct FHardArgs
{
    std::string Surface;
    double Wetness = 0.0;
    double LoadN = 10000.0;
    bool bJson = false;
    std::string Csv, PlotPath;
};

double RequireFinite(const char* Name, double V, double Min, double Max, const char* Unit)
{
    return CheckOption(Name, V, Min, Max, Unit); // never prints nan or inf
}

int RunTyre(const FTyreArgs& A, const FEngineOptions& Engine)
{
    // The computation is TyreRun.h, shared with the Python module acres.
    if (A.bAxleGiven && A.Vehicle.empty())
        throw FUsageError("tyre: --axle " + A.Axle + " chooses the tyre of a vehicle: give --vehicle maxxum|polaris");
    Tools::FTyreRequest Q;
    Q.ClassId = ResolveClassId(A.ClassId, Engine, "tyre"), Q.Vehicle = A.Vehicle, Q.Axle = A.Axle, Q.ConfigPath = Engine.VehicleConfig;
    Q.Theta = A.Theta, Q.DensityMgM3 = A.DensityMgM3, Q.LoadN = A.LoadN, Q.RadiusM = A.RadiusM, Q.WidthM = A.WidthM;
    Q.InflationKpa = A.InflationKpa, Q.CarcassKpa = A.CarcassKpa, Q.AspectRatio = A.AspectRatio;
    Q.LugHeightM = A.LugHeightM, Q.LugAreaRatio = A.LugAreaRatio, Q.TreadKM = A.TreadKM, Q.Hysteresis = A.Hysteresis;
    Q.MaxSinkageM = A.MaxSinkageM, Q.RutM = A.RutM, Q.SlipLag = A.SlipLag, Q.Wetness = A.Wetness;
    Q.RootCohesionPa = A.RootCohesionPa;
    Tools::FTyreResult R;
    try
    {
        R = Tools::ComputeTyre(Q);
    }
    catch (const Tools::FTyreInputError& E)
    {
        throw FUsageError(E.what());
    }
    const FSoilClass* C = R.Soil.Class ? R.Soil.Class : FindSoilClass(A.ClassId);
    const FTyreParams& T = R.Tyre;
    const FSoilState& S = R.Soil;
    const FTyreContact& Ct = R.Contact;
    const FTyreDeflection& Hard = R.Hard;
    const double N = R.LoadN, Bn = R.MobilityNumber;
    std::FILE* Info = A.bJson ? stderr : stdout;
    // The slip table: the CSV's rows and the plot's points.
    const std::vector<std::string> Columns = {"slip", "traction_ratio", "brixius_net_traction_ratio"};
    std::vector<std::vector<double>> Rows;
    for (size_t I = 0; I < R.Slips.size(); ++I)
        Rows.push_back({R.Slips[I], R.Ratios[I], R.Brixius[I]});
    auto Files = [&] {
        if (!A.Csv.empty())
            WriteOutput(A.Csv, TableCsv(Columns, Rows), Info, true);
        if (!A.PlotPath.empty())
        {
            Tools::FPlot Plot;
            Plot.Title = fmt::format("Tyre r {:.3f} m, b {:.3f} m, {:.0f} kPa, {:.1f} kN on {} at theta {:.3f}",
                                     T.RadiusM, T.WidthM, T.InflationPa / 1e3, N / 1e3, C->Id, S.Theta);
            Plot.XLabel = "slip";
            Plot.YLabel = "traction / load";
            Plot.Series = {{"model F_s/N", 1, 2, "linespoints lw 2 pt 7", "x1y1", ""},
                           {"Brixius NT/W (ASABE D497.7)", 1, 3, "linespoints lw 2 pt 5 dt 2", "x1y1", ""}};
            PlotTable(A.PlotPath, Plot, Columns, Rows, Info);
        }
    };
    if (A.bJson)
    {
        fmt::print("{}\n", Tools::TyreJson(R).dump(2));
        Files();
        return 0;
    }
    fmt::print("Tyre r {:.4f} m, b {:.3f} m, p_i {:.0f} kPa on {} at theta {:.4f} (S_e {:.3f}), {:.3f} Mg/m^3\n",
               T.RadiusM, T.WidthM, T.InflationPa / 1e3, C->Id, S.Theta, S.EffectiveSaturation,
               S.DensityKgM3 / 1000.0);
    if (!R.ConfigFile.empty())
        fmt::print("  the {} tyre of {} ({})\n", A.Axle, A.Vehicle, R.ConfigFile);
    auto Row = [](const char* Name, double V, const char* Unit, int Dec) {
        fmt::print("  {:<34} {:>10.{}f} {}\n", Name, V, Dec, Unit);
    };
    Row("load N", N / 1e3, "kN", 2);
    fmt::print("  {:<34} {:>10}\n", "mode", Ct.Mode == ETyreMode::Flexible ? "flexible (1)"
                                              : Ct.Mode == ETyreMode::Rigid ? "rigid (2)" : "none (0)");
    Row("rigid-wheel sinkage z_0", Ct.RigidSinkageM * 100, "cm", 2);
    Row("rigid-wheel pressure p_gcr", Ct.RigidPressurePa / 1e3, "kPa", 0);
    Row("sinkage z_s", Ct.SinkageNoSlipM * 100, "cm", 2);
    Row("slip sinkage z_j", Ct.SlipSinkageM * 100, "cm", 2);
    Row("wheel depth z_w", Ct.WheelDepthM * 100, "cm", 2);
    Row("flat length l_f", Ct.FlatLengthM, "m", 3);
    Row("deflection on soil", Ct.DeflectionM * 100, "cm", 2);
    Row("contact length l", Ct.ContactLengthM, "m", 3);
    Row("contact area A", Ct.ContactAreaM2, "m^2", 3);
    Row("mean pressure p", Ct.PressurePa / 1e3, "kPa", 1);
    Row("compaction resistance R_c", Ct.CompactionResistanceN, "N", 0);
    Row("bulldozing resistance R_b", Ct.BulldozingResistanceN, "N", 0);
    Row("lug embedding e", Ct.LugEmbedding, "-", 3);
    Row("shear capacity H", Ct.ShearCapacityN / 1e3, "kN", 2);
    Row("grip ratio mu = H/N", Ct.GripRatio, "-", 3);
    Row("rolling coefficient f", Hard.RollingCoefficient, "-", 4);
    Row("vertical rate k_t", Hard.VerticalRateNM / 1e3, "kN/m", 0);
    Row("hard-ground deflection", Hard.DeflectionM * 100, "cm", 2);
    Row("cone index CI", S.ConeIndexPa / 1e6, "MPa", 2);
    Row("Brixius mobility number B_n", Bn, "-", 1);
    fmt::print("  {:>6} {:>10} {:>14}\n", "slip", "F_s/N", "Brixius NT/W");
    for (size_t I = 0; I < 4; ++I)
        fmt::print("  {:>6.2f} {:>10.3f} {:>14.3f}\n", R.Slips[I], R.Ratios[I], R.Brixius[I]);
    Files();
    return 0;
}

int RunHard(FHardArgs A, const FEngineOptions& Engine)
{
    if (!Engine.VehicleSurface.empty())
    {
        if (!A.Surface.empty() && A.Surface != Engine.VehicleSurface)
            throw FUsageError(fmt::format("hard: --surface {} and -VehicleSurface={} disagree: give one", A.Surface,
                                          Engine.VehicleSurface));
        A.Surface = Engine.VehicleSurface;
    }
    if (A.Surface != "asphalt" && A.Surface != "concrete" && A.Surface != "gravel")
        throw FUsageError(fmt::format("--surface = {}: must be asphalt, concrete or gravel", A.Surface));
    RequireFinite("--wetness", A.Wetness, 0.0, 1.0, "");
    if (auto E = CheckLoad(A.LoadN))
        throw FUsageError("--load-n: " + *E);
    const FVehicleConfig Config = Tools::LoadToolVehicle("maxxum", Engine.VehicleConfig);
    const FSurfaceTemplate* T = Config.FindSurface(A.Surface);
    if (!T || T->bDeformable)
        throw FUsageError(fmt::format("the configuration has no hard template '{}'", A.Surface));
    const double Mu = HardSurfaceFriction(T->Friction, T->WetToDryRatio, A.Wetness);
    const double Ks = Config.Vehicle.HardSlipStiffness;
    nlohmann::json Curve = nlohmann::json::array();
    std::vector<std::vector<double>> Rows;
    if (!A.bJson)
    {
        fmt::print("{} ({}): dry friction {:.3f}, wet-to-dry {:.3f}, wetness {:.2f}: mu = {:.3f}, rolling {:.3f}\n",
                   T->Name, Tools::ToolVehicleFile("maxxum", Engine.VehicleConfig), T->Friction, T->WetToDryRatio,
                   A.Wetness, Mu, T->Rolling);
        fmt::print("  {:>6} {:>10} {:>8}\n", "slip", "F_s [N]", "F_s/muN");
    }
    for (int I = 0; I <= 20; ++I)
    {
        const double S = I * 0.025;
        const double F = HardSurfaceForce(Mu, A.LoadN, S, Ks);
        Curve.push_back({{"slip", S}, {"force_n", F}});
        Rows.push_back({S, F, Mu * A.LoadN > 0 ? F / (Mu * A.LoadN) : 0.0});
        if (!A.bJson)
            fmt::print("  {:>6.3f} {:>10.1f} {:>8.3f}\n", S, F, Mu * A.LoadN > 0 ? F / (Mu * A.LoadN) : 0.0);
    }
    if (A.bJson)
    {
        nlohmann::json J{{"surface", T->Name}, {"config_file", Tools::ToolVehicleFile("maxxum", Engine.VehicleConfig)},
                         {"friction", Mu},       {"dry_friction", T->Friction},
                         {"wet_to_dry_ratio", T->WetToDryRatio}, {"rolling", T->Rolling}, {"load_n", A.LoadN},
                         {"slip_stiffness", Ks}, {"curve", Curve}};
        fmt::print("{}\n", J.dump(2));
    }
    std::FILE* Info = A.bJson ? stderr : stdout;
    const std::vector<std::string> Columns = {"slip", "force_n", "force_over_mu_n"};
    if (!A.Csv.empty())
        WriteOutput(A.Csv, TableCsv(Columns, Rows), Info, true);
    if (!A.PlotPath.empty())
    {
        Tools::FPlot Plot;
        Plot.Title = fmt::format("{}: wetness {:.2f}, mu {:.3f}, load {:.0f} N", T->Name, A.Wetness, Mu, A.LoadN);
        Plot.XLabel = "slip";
        Plot.YLabel = "force F_s [N]";
        Plot.Series = {{"F_s", 1, 2, "linespoints lw 2 pt 7", "x1y1", ""}};
        Plot.Extra = "set yrange [0:*]";
        PlotTable(A.PlotPath, Plot, Columns, Rows, Info);
    }
    return 0;
}
} // namespace

void AddTyreCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    static FTyreArgs TA;
    TA = FTyreArgs{}; // afresh at each parse (the tests run the tool in-process)
    CLI::App* Tyre = App.add_subcommand("tyre", "one tyre on a soil state: sinkage, resistance, capacity, traction");
    Tyre->add_option("--class", TA.ClassId, "soil class id; or -VehicleSoilClass= / -VehicleSoilTexture=");
    Tyre->add_option("--theta", TA.Theta, "water content [m^3/m^3]");
    Tyre->add_option("--density", TA.DensityMgM3, "undisturbed dry density [Mg/m^3]; default firm");
    Tyre->add_option("--load-n", TA.LoadN, "wheel load [N]");
    Tyre->add_option("--radius-m", TA.RadiusM, "unloaded radius [m]");
    Tyre->add_option("--width-m", TA.WidthM, "section width [m]");
    Tyre->add_option("--inflation-kpa", TA.InflationKpa, "inflation pressure [kPa]");
    Tyre->add_option("--vehicle", TA.Vehicle, "take the tyre from a vehicle: maxxum or polaris");
    Tyre->add_option("--axle", TA.Axle, "front or rear (with --vehicle)");
    Tyre->add_option("--carcass-kpa", TA.CarcassKpa, "carcass stiffness p_c [kPa] (20)");
    Tyre->add_option("--aspect-ratio", TA.AspectRatio, "section height / width (0.65)");
    Tyre->add_option("--lug-height-m", TA.LugHeightM, "lug height [m] (0.04)");
    Tyre->add_option("--lug-area-ratio", TA.LugAreaRatio, "lug face share of the contact (0.25)");
    Tyre->add_option("--tread-k-m", TA.TreadKM, "tread shear compliance K_tread [m] (0.01)");
    Tyre->add_option("--hysteresis", TA.Hysteresis, "k_h (0.25)");
    Tyre->add_option("--max-sinkage-m", TA.MaxSinkageM, "z_max [m] (0.35)");
    Tyre->add_option("--rut-m", TA.RutM, "rut depth before the pass [m]; the soil is then at the compacted density");
    Tyre->add_option("--slip-lag", TA.SlipLag, "lagged slip s~ [0 .. 0.9]");
    Tyre->add_option("--wetness", TA.Wetness, "surface wetness [0 .. 1]");
    Tyre->add_option("--root-cohesion-pa", TA.RootCohesionPa, "root cohesion [Pa]");
    Tyre->add_flag("--json", TA.bJson, "one JSON object in SI");
    Tyre->add_option("--csv", TA.Csv, "also write the slip table (slip, F_s/N, Brixius NT/W) as a CSV");
    Tyre->add_option("--plot", TA.PlotPath, "also plot the slip table, model against Brixius (PNG)");
    Commands.push_back({Tyre, [&Engine, Tyre] {
                            TA.bAxleGiven = Tyre->count("--axle") > 0;
                            return RunTyre(TA, Engine);
                        },
                        {"with --vehicle: " + VehicleConfigUse(), "the soil class (as --class; auto has no meaning here)",
                         "", "the class of the texture group fine, medium or coarse (as --class)"}});

    static FHardArgs HA;
    HA = FHardArgs{}; // afresh at each parse (the tests run the tool in-process)
    CLI::App* Hard = App.add_subcommand("hard", "the friction and force curve of a hard surface");
    Hard->add_option("--surface", HA.Surface, "asphalt, concrete or gravel (or -VehicleSurface=)");
    Hard->add_option("--wetness", HA.Wetness, "surface wetness [0 .. 1]");
    Hard->add_option("--load-n", HA.LoadN, "wheel load [N] (10000)");
    Hard->add_flag("--json", HA.bJson, "one JSON object");
    Hard->add_option("--csv", HA.Csv, "also write the curve (slip, F_s, F_s/muN) as a CSV");
    Hard->add_option("--plot", HA.PlotPath, "also plot the force over the slip (PNG)");
    Commands.push_back({Hard, [&Engine] { return RunHard(HA, Engine); },
                        {"the surface templates of tractor.json (default Content/Simulation/tractor.json)", "",
                         "the hard surface template (as --surface)", ""}});
}
} // namespace Acres::Cli
