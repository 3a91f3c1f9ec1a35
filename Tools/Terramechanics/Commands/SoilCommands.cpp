// soil-state and soil-table: a soil class at one state, and across water contents.
#include "AcresSoilModel.h"
#include "Commands.h"
#include "OptionChecks.h"
#include "SoilLibraryFile.h"
#include "TableOutputs.h"

#include <cmath>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <optional>

namespace Acres::Cli
{
namespace
{
const FEngineOptions* EngineOptions = nullptr;

// --class, or the class of -VehicleSoilClass= / -VehicleSoilTexture=.
const FSoilClass& RequireClass(const std::string& Id, const char* Subcommand)
{
    return *FindSoilClass(ResolveClassId(Id, *EngineOptions, Subcommand));
}

struct FSoilArgs
{
    std::string ClassId;
    std::optional<double> Theta, Se, DensityMgM3;
    double Wetness = 0.0;
    double RootCohesionPa = 0.0;
    bool bJson = false;
    std::string Csv, PlotPath; ///< --csv, --plot (soil-table)
};

void AddSoilOptions(CLI::App* Sub, FSoilArgs& A, bool bWithWater)
{
    Sub->add_option("--class", A.ClassId, "soil class id (sand ... clay); or -VehicleSoilClass= / -VehicleSoilTexture=");
    if (bWithWater)
    {
        auto* Theta = Sub->add_option("--theta", A.Theta, "volumetric water content [m^3/m^3]");
        auto* Se = Sub->add_option("--se", A.Se, "effective saturation instead of --theta [-]");
        Theta->excludes(Se);
        Se->excludes(Theta);
        Sub->add_option("--wetness", A.Wetness, "surface wetness xi [0..1]");
        Sub->add_option("--root-cohesion-pa", A.RootCohesionPa, "root cohesion c_R [Pa], 0 .. 50000");
        Sub->add_flag("--json", A.bJson, "one JSON object in SI");
        Sub->add_option("--csv", A.Csv, "also write the state as a CSV of one row, the --json keys as its header");
    }
    else
    {
        Sub->add_flag("--json", A.bJson, "the table as one JSON object in SI (rows: the CSV's columns)");
        Sub->add_option("--csv", A.Csv, "also write the table as a CSV in SI");
        Sub->add_option("--plot", A.PlotPath, "also plot cohesion, cone index and rubber friction over theta (PNG)");
    }
    Sub->add_option("--density", A.DensityMgM3, "dry density [Mg/m^3]; default the firm density of the class");
}

int RunSoilState(const FSoilArgs& A)
{
    const FSoilClass& C = RequireClass(A.ClassId, "soil-state");
    FSoilClamps Clamps;
    const FSoilState S = CheckedSoilState(C, A.Theta, A.Se, A.DensityMgM3, A.Wetness, A.RootCohesionPa, &Clamps);
    nlohmann::json J = Tools::SoilStateJson(S);
    J["se_clamped"] = Clamps.bSe;           // the spec's S_e clamp [0.001, 1] acted (a note on stderr)
    J["density_clamped"] = Clamps.bDensity; // the density clamp 0.7 rho_l .. rho_m acted
    auto Files = [&] {
        if (!A.Csv.empty())
            WriteOutput(A.Csv, JsonObjectCsv(J), A.bJson ? stderr : stdout, true);
    };
    if (A.bJson)
    {
        fmt::print("{}\n", J.dump(2));
        Files();
        return 0;
    }
    fmt::print("Soil state: {} ({})\n", C.Name, C.Id);
    auto Row = [](const char* Name, double V, const char* Unit, int Dec) {
        fmt::print("  {:<36} {:>12.{}f} {}\n", Name, V, Dec, Unit);
    };
    Row("water content theta", S.Theta, "m^3/m^3", 4);
    Row("effective saturation S_e", S.EffectiveSaturation, Clamps.bSe ? "- (clamped)" : "-", 3);
    Row("dry density rho", S.DensityKgM3 / 1000.0, Clamps.bDensity ? "Mg/m^3 (clamped)" : "Mg/m^3", 3);
    Row("density position P", S.DensityPosition, "-", 3);
    Row("looseness Lambda", S.Looseness, "-", 3);
    Row("saturated water content theta_s(rho)", S.ThetaSaturated, "m^3/m^3", 4);
    Row("gravimetric water w", S.GravimetricWater, "kg/kg", 4);
    Row("moist unit weight gamma", S.UnitWeightNM3 / 1000.0, "kN/m^3", 2);
    Row("matric suction psi", S.SuctionPa / 1000.0, "kPa", 1);
    Row("suction stress sigma_s", S.SuctionStressPa / 1000.0, "kPa", 1);
    Row("drained cohesion c'", S.DrainedCohesionPa / 1000.0, "kPa", 2);
    Row("drained friction phi'", S.DrainedFrictionDeg, "deg", 1);
    Row("cohesion with suction c_d", S.CohesionWithSuctionPa / 1000.0, "kPa", 1);
    Row("liquidity index LI", S.LiquidityIndex, "-", 3);
    Row("undrained strength c_u", S.UndrainedStrengthPa / 1000.0, "kPa", 1);
    Row("undrained share f_u", S.UndrainedShare, "-", 3);
    Row("cohesion c (at 100 kPa)", S.CohesionPa / 1000.0, "kPa", 1);
    Row("friction angle phi (at 100 kPa)", S.FrictionDeg, "deg", 1);
    Row("bearing capacity Q", S.BearingCapacityPa / 1000.0, "kPa", 1);
    Row("bearing ratio beta_Q", S.BearingRatio, "-", 2);
    Row("Bekker k_c", S.BekkerKc / 1000.0, "kN/m^(n+1)", 1);
    Row("Bekker k_phi", S.BekkerKphi / 1000.0, "kN/m^(n+2)", 0);
    Row("Bekker n", S.BekkerN, "-", 2);
    Row("shear deformation modulus K_soil", S.JanosiKM * 100.0, "cm", 2);
    Row("cone index CI", S.ConeIndexPa / 1e6, "MPa", 2);
    Row("rubber friction mu_r", S.RubberFriction, "-", 2);
    Row("rubber adhesion c_a", S.RubberAdhesionPa / 1000.0, "kPa", 1);
    Row("metal friction delta_m", S.MetalFrictionDeg, "deg", 1);
    Row("metal adhesion a_m", S.MetalAdhesionPa / 1000.0, "kPa", 2);
    Row("bulldozing share beta", S.BulldozingShare, "-", 3);
    Row("field capacity (33 kPa, firm)", FieldCapacityTheta(C), "m^3/m^3", 4);
    Row("wilting point (1500 kPa, firm)", WiltingTheta(C), "m^3/m^3", 4);
    Files();
    return 0;
}

int RunSoilTable(const FSoilArgs& A, int Steps)
{
    const FSoilClass& C = RequireClass(A.ClassId, "soil-table");
    const double Rho = A.DensityMgM3 ? *A.DensityMgM3 * 1000.0 : C.FirmDensityKgM3;
    if (auto Error = CheckSoilInputs(0.2, Rho, 0.0, 0.0))
        throw FUsageError(*Error);
    if (Steps < 1 || Steps > 1000)
        throw FUsageError(fmt::format("--steps = {}: must be 1 .. 1000", Steps));
    const double ThetaWp = SoilThetaAtSuction(C, WiltingSuctionPa, Rho);
    const double ThetaSat = SaturatedThetaAtDensity(C, std::clamp(Rho, 0.7 * C.LooseDensityKgM3, C.MaxDensityKgM3));
    // The rows in SI: the columns of --csv and the keys of --json's rows.
    const std::vector<std::string> Columns = {"theta", "se", "cohesion_pa", "friction_deg", "kc", "kphi",
                                              "cone_index_pa", "rubber_friction"};
    std::vector<std::vector<double>> Rows;
    for (int I = 0; I <= Steps; ++I)
    {
        const double Theta = ThetaWp + (ThetaSat - ThetaWp) * I / Steps;
        const FSoilState S = SoilStateAt(C, Theta, Rho);
        Rows.push_back({Theta, S.EffectiveSaturation, S.CohesionPa, S.FrictionDeg, S.BekkerKc, S.BekkerKphi,
                        S.ConeIndexPa, S.RubberFriction});
    }
    std::FILE* Info = A.bJson ? stderr : stdout;
    if (A.bJson)
    {
        nlohmann::json J{{"class", C.Id}, {"density_kg_m3", Rho}, {"theta_wilting", ThetaWp},
                         {"theta_saturated", ThetaSat}, {"rows", nlohmann::json::array()}};
        for (const std::vector<double>& R : Rows)
        {
            nlohmann::json Row;
            for (size_t K = 0; K < Columns.size(); ++K)
                Row[Columns[K]] = R[K];
            J["rows"].push_back(Row);
        }
        fmt::print("{}\n", J.dump(2));
    }
    else
    {
        fmt::print("{} ({}) at {:.3f} Mg/m^3, from the wilting point to saturation\n", C.Name, C.Id, Rho / 1000.0);
        fmt::print("{:>7} {:>6} {:>8} {:>6} {:>10} {:>10} {:>7} {:>5}\n", "theta", "S_e", "c", "phi", "k_c", "k_phi",
                   "CI", "mu_r");
        fmt::print("{:>7} {:>6} {:>8} {:>6} {:>10} {:>10} {:>7} {:>5}\n", "m3/m3", "-", "kPa", "deg", "kN/m^n+1",
                   "kN/m^n+2", "MPa", "-");
        for (const std::vector<double>& R : Rows)
            fmt::print("{:7.4f} {:6.3f} {:8.1f} {:6.1f} {:10.1f} {:10.0f} {:7.2f} {:5.2f}\n", R[0], R[1], R[2] / 1000.0,
                       R[3], R[4] / 1000.0, R[5] / 1000.0, R[6] / 1e6, R[7]);
    }
    if (!A.Csv.empty())
        WriteOutput(A.Csv, TableCsv(Columns, Rows), Info, true);
    if (!A.PlotPath.empty())
    {
        // Cohesion and cone index in kPa on a log scale on the left (c of tens of kPa, CI of hundreds to thousands),
        // the rubber friction on the right; the key below the chart, off the curves.
        std::vector<std::vector<double>> Plotted;
        for (const std::vector<double>& R : Rows)
            Plotted.push_back({R[0], R[2] / 1000.0, R[6] / 1000.0, R[7]});
        Tools::FPlot Plot;
        Plot.Title = fmt::format("{} ({}) at {:.3f} Mg/m^3, wilting point to saturation", C.Name, C.Id, Rho / 1000.0);
        Plot.XLabel = "water content theta [m^3/m^3]";
        Plot.YLabel = "cohesion c, cone index CI [kPa] (log scale)";
        Plot.Y2Label = "rubber friction mu_r [-]";
        Plot.Series = {{"cohesion c [kPa]", 1, 2, "linespoints lw 2 pt 7", "x1y1", ""},
                       {"cone index CI [kPa]", 1, 3, "linespoints lw 2 pt 5", "x1y1", ""},
                       {"rubber friction mu_r (right)", 1, 4, "linespoints lw 2 pt 6 dt 2", "x1y2", ""}};
        Plot.Extra = "set logscale y\nset y2range [0:*]\nset key outside bottom center horizontal";
        PlotTable(A.PlotPath, Plot, {"theta", "cohesion_kpa", "cone_index_kpa", "rubber_friction"}, Plotted, Info);
    }
    return 0;
}
} // namespace

void AddSoilCommands(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    EngineOptions = &Engine;
    const FEngineUse Uses{"", "the soil class (as --class; auto has no meaning here)", "",
                          "the class of the texture group fine, medium or coarse (as --class)"};
    static FSoilArgs StateArgs, TableArgs;
    static int Steps = 12;
    StateArgs = TableArgs = FSoilArgs{}; // afresh at each parse (the tests run the tool in-process)
    Steps = 12;
    CLI::App* State = App.add_subcommand("soil-state", "a soil class at one water content, density and wetness");
    AddSoilOptions(State, StateArgs, true);
    Commands.push_back({State, [] { return RunSoilState(StateArgs); }, Uses});

    CLI::App* Table = App.add_subcommand("soil-table", "a soil class across water contents, wilting point to saturation");
    AddSoilOptions(Table, TableArgs, false);
    Table->add_option("--steps", Steps, "rows after the first (default 12)");
    Commands.push_back({Table, [] { return RunSoilTable(TableArgs, Steps); }, Uses});
}
} // namespace Acres::Cli
