// drawbar: the test stand on any ground against Brixius (ASABE D497.7). The README's main job.
// The computation is DrawbarRun.h (shared with sweep and the Python module); this file is the options, the table,
// the CSV and the plot.
#include "Commands.h"
#include "TableOutputs.h"
#include "OptionChecks.h"
#include "OutputFile.h"
#include "DrawbarRun.h"
#include "Plot.h"
#include "ToolConfig.h"
#include "Version.h"

#include <algorithm>
#include <filesystem>
#include <fmt/core.h>
#include <fmt/os.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace Acres::Cli
{
namespace
{
struct FDrawbarArgs
{
    Tools::FDrawbarRequest Request;
    std::string Mode = "set-slip", Slips = Tools::DefaultInputs(Tools::EDrawbarMode::SetSlip),
                Pulls = Tools::DefaultInputs(Tools::EDrawbarMode::SetPull), Inflation, AxleLoads;
    std::string Csv, PlotPath, Overlay, Dt = "1/120";
    bool bNoPlot = false, bJson = false;
    std::vector<std::string> Given; ///< the options given on the command line (to refuse those without effect)
};

bool Given(const FDrawbarArgs& A, const std::string& Option)
{
    return std::find(A.Given.begin(), A.Given.end(), Option) != A.Given.end();
}

std::vector<std::string> SplitComma(const std::string& Text)
{
    std::vector<std::string> Items;
    std::stringstream S(Text);
    for (std::string Item; std::getline(S, Item, ',');)
        Items.push_back(Item);
    return Items;
}
} // namespace

/// The engine options (-VehicleSurface=, -VehicleSoilClass=, -VehicleSoilTexture=, -VehicleConfig=) into a drawbar
/// request, refused where they conflict with the subcommand's own options or mean nothing on the stand.
void ApplyEngineOptions(Tools::FDrawbarRequest& Q, const FEngineOptions& Engine)
{
    if (!Engine.VehicleConfig.empty())
        Q.ConfigPath = Engine.VehicleConfig;
    if (!Engine.VehicleSurface.empty())
    {
        if (Engine.VehicleSurface == "mapped")
            throw FUsageError("-VehicleSurface=mapped: the stand has no map; give a template (asphalt, mud, ...)");
        if (!Q.Surface.empty() && Q.Surface != Engine.VehicleSurface)
            throw FUsageError(fmt::format("-VehicleSurface={} and --surface {}: give one", Engine.VehicleSurface,
                                          Q.Surface));
        Q.Surface = Engine.VehicleSurface;
    }
    std::string EngineClass;
    if (!Engine.VehicleSoilClass.empty() && Engine.VehicleSoilClass != "auto")
        EngineClass = Engine.VehicleSoilClass;
    if (!Engine.VehicleSoilTexture.empty())
    {
        const auto Texture = ParseSoilTexture(Engine.VehicleSoilTexture);
        if (!Texture)
            throw FUsageError("-VehicleSoilTexture=" + Engine.VehicleSoilTexture + ": valid: fine, medium, coarse");
        const std::string Id = SoilClassFromTexture(*Texture).Id;
        if (!EngineClass.empty() && EngineClass != Id)
            throw FUsageError(fmt::format("-VehicleSoilClass={} and -VehicleSoilTexture={} ({}): give one",
                                          EngineClass, Engine.VehicleSoilTexture, Id));
        EngineClass = Id;
    }
    if (!EngineClass.empty())
    {
        if (!Q.ClassId.empty() && Q.ClassId != EngineClass)
            throw FUsageError(fmt::format("--class {} and the engine option's class {}: give one", Q.ClassId,
                                          EngineClass));
        Q.ClassId = EngineClass;
    }
}

/// --inflation-kpa F[,R] and --axle-loads-n F,R into the request.
void ApplyPairs(Tools::FDrawbarRequest& Q, const std::string& Inflation, const std::string& AxleLoads)
{
    if (!Inflation.empty())
    {
        const std::vector<double> P = Tools::ParseNumberList(Inflation, "--inflation-kpa");
        if (P.size() > 2)
            throw FUsageError(fmt::format("--inflation-kpa = {}: give F or F,R [kPa]", Inflation));
        Q.FrontInflationKpa = P[0];
        Q.RearInflationKpa = P.back();
    }
    if (!AxleLoads.empty())
    {
        const std::vector<double> L = Tools::ParseNumberList(AxleLoads, "--axle-loads-n");
        if (L.size() != 2)
            throw FUsageError(fmt::format("--axle-loads-n = {}: give F,R (the static front and rear axle loads, N)",
                                          AxleLoads));
        Q.FrontAxleLoadN = L[0];
        Q.RearAxleLoadN = L[1];
    }
}

Tools::EDrawbarMode ParseMode(const std::string& Mode)
{
    if (Mode == "set-slip")
        return Tools::EDrawbarMode::SetSlip;
    if (Mode == "set-pull")
        return Tools::EDrawbarMode::SetPull;
    throw FUsageError(fmt::format("--mode = {}: must be set-slip or set-pull", Mode));
}

namespace
{
int RunOverlay(const FDrawbarArgs& A)
{
    // Several drawbar CSVs on one chart: the net traction ratio over the slip, one line per run, titled by its
    // metadata columns (vehicle, ground, inflation).
    if (A.PlotPath.empty())
        throw FUsageError("--overlay needs --plot P.png");
    if (const auto Why = Tools::CheckPlotPath(A.PlotPath))
        throw FUsageError("--plot " + A.PlotPath + ": " + *Why);
    struct FRun
    {
        std::string Title;
        std::vector<std::pair<double, double>> Points;
    };
    std::vector<FRun> Runs;
    for (const std::string& Path : SplitComma(A.Overlay))
    {
        std::ifstream In(Path);
        if (!In)
            throw FUsageError(fmt::format("--overlay: cannot open {}", Path));
        std::string Line;
        std::vector<std::string> Header;
        while (std::getline(In, Line) && (Line.empty() || Line[0] == '#'))
            ;
        Header = SplitComma(Line);
        std::map<std::string, size_t> Col;
        for (size_t I = 0; I < Header.size(); ++I)
            Col[Header[I]] = I;
        for (const char* Need : {"slip", "net_traction_ratio"})
            if (!Col.count(Need))
                throw FUsageError(fmt::format("--overlay: {} has no column {} (not a drawbar CSV)", Path, Need));
        FRun R;
        R.Title = std::filesystem::path(Path).stem().string();
        while (std::getline(In, Line))
        {
            if (Line.empty() || Line[0] == '#')
                continue;
            // The metadata columns may be quoted; the numbers before them are not.
            std::vector<std::string> F = SplitComma(Line);
            try
            {
                R.Points.emplace_back(std::stod(F.at(Col["slip"])), std::stod(F.at(Col["net_traction_ratio"])));
            }
            catch (const std::exception&)
            {
                throw FUsageError(fmt::format("--overlay: {}: a row without a number in slip or net_traction_ratio",
                                              Path));
            }
            if (Col.count("ground") && Col.count("rear_inflation_kpa") && R.Points.size() == 1 &&
                F.size() == Header.size())
                R.Title = fmt::format("{} on {}, {}/{} kPa", F[Col["vehicle"]], F[Col["ground"]],
                                      F[Col["front_inflation_kpa"]], F[Col["rear_inflation_kpa"]]);
        }
        Runs.push_back(std::move(R));
    }
    const std::string Data = A.PlotPath + ".dat";
    if (const auto Dir = std::filesystem::path(A.PlotPath).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
    Tools::FPlotText Out;
    {
        Out.print("# slip ntr, one pair of columns per run; ? where a run has fewer points\n");
        size_t Rows = 0;
        for (const FRun& R : Runs)
            Rows = std::max(Rows, R.Points.size());
        for (size_t I = 0; I < Rows; ++I)
        {
            for (const FRun& R : Runs)
                if (I < R.Points.size())
                    Out.print("{} {} ", R.Points[I].first, R.Points[I].second);
                else
                    Out.print("? ? ");
            Out.print("\n");
        }
    }
    Tools::FPlot Plot;
    Plot.Title = fmt::format("drawbar: net traction ratio of {} runs", Runs.size());
    Plot.XLabel = "slip of the rear wheels";
    Plot.YLabel = "net traction ratio  pull / weight";
    Plot.DataText = std::move(Out.Text);
    Plot.DataPath = Data;
    for (size_t I = 0; I < Runs.size(); ++I)
        Plot.Series.push_back({Runs[I].Title, static_cast<int>(2 * I + 1), static_cast<int>(2 * I + 2),
                               "linespoints lw 2", "x1y1", ""});
    Plot.Extra = "set datafile missing '?'\nset yrange [*:*]";
    std::string Error;
    if (!Tools::RenderPlot(Plot, A.PlotPath, Error))
    {
        fmt::print(stderr, "terramechanics: no plot: {}\n", Error);
        return 1;
    }
    fmt::print("wrote {}\n", A.PlotPath);
    return 0;
}

// Options that would have no effect on this run are refused, never ignored.
void RefuseOptionsWithoutEffect(const FDrawbarArgs& A)
{
    if (!A.Overlay.empty())
    {
        for (const std::string& O : A.Given)
            if (O != "--overlay" && O != "--plot")
                throw FUsageError(O + " with --overlay: the overlay only plots the CSVs of earlier runs (give --plot)");
        return;
    }
    const bool bSetPull = A.Mode == "set-pull";
    if (!bSetPull && Given(A, "--gear"))
        throw FUsageError("--gear without --mode set-pull: set-slip sets the wheel speeds, no gear is engaged");
    if (!bSetPull && Given(A, "--pulls"))
        throw FUsageError("--pulls without --mode set-pull: set-slip sets the slips (--slips)");
    if (bSetPull && Given(A, "--slips"))
        throw FUsageError("--slips with --mode set-pull: set-pull sets the pulls (--pulls) and measures the slip");
    if (!bSetPull && Given(A, "--stall-slip"))
        throw FUsageError("--stall-slip without --mode set-pull: set-slip sets the slip (the stall limit judges a "
                          "measured one)");
    if (A.bNoPlot && !A.PlotPath.empty())
        throw FUsageError("--no-plot with --plot: one asks for the plot, the other for none");
}

int RunDrawbar(FDrawbarArgs A, const FEngineOptions& Engine)
{
    RefuseOptionsWithoutEffect(A);
    if (!A.Overlay.empty())
        return RunOverlay(A);
    Tools::FDrawbarRequest& Q = A.Request;
    Q.DtS = ParseStepS("--dt", A.Dt);
    ApplyEngineOptions(Q, Engine);
    ApplyPairs(Q, A.Inflation, A.AxleLoads);
    Q.Mode = ParseMode(A.Mode);
    const bool bSetPull = Q.Mode == Tools::EDrawbarMode::SetPull;
    Tools::FResolvedDrawbar Run;
    std::vector<double> Inputs;
    try
    {
        Run = Tools::ResolveDrawbar(Q);
        Inputs = bSetPull ? Tools::ParseNumberList(A.Pulls, "--pulls") : Tools::ParseNumberList(A.Slips, "--slips");
        Tools::CheckDrawbarInputs(Q.Mode, Inputs);
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        throw FUsageError(E.what());
    }
    // With --json, stdout holds the JSON object only; the table and the rest go to stderr.
    std::FILE* Info = A.bJson ? stderr : stdout;
    const bool bCvt = Run.Config.Vehicle.Driveline.Kind != EDrivelineKind::Powershift;
    if (Given(A, "--gear") && bCvt)
        throw FUsageError(fmt::format("--gear {}: the {} has a CVT and no gears (leave --gear out)", Q.Gear, Q.Vehicle));
    if (bSetPull && Given(A, "--speed") && !bCvt)
        throw FUsageError("--speed with --mode set-pull: the speed follows from the gear at full throttle (--gear); "
                          "only a CVT (the Polaris) holds a set speed");
    if (Q.bRuts && Run.Soil.Model == EGroundModel::Hard)
        throw FUsageError("--ruts on " + Run.Ground + ": a hard surface takes no ruts (the rears run as the fronts)");
    const bool bBrixius = Run.BrixiusOutsideRange.empty();
    const bool bSoil = Run.Soil.Model == EGroundModel::SoilLibrary;
    fmt::print(Info, "Drawbar test: {} ({}) on {}", Q.Vehicle, Run.ConfigFile, Run.Ground);
    if (bSoil)
        fmt::print(Info, " (theta {:.4f}, S_e {:.3f}, {:.3f} Mg/m^3, CI {:.2f} MPa)", Run.Theta, Run.EffectiveSaturation,
                   Run.DensityKgM3 / 1000.0, Run.ConeIndexPa / 1e6);
    else
        fmt::print(Info, " (hard surface, wetness {:.2f})", Run.Soil.Wetness);
    fmt::print(Info, ", {:.0f}/{:.0f} kPa, {:.0f} kg, {}, slope {:.1f} %, dt {:.5f} s\n", Run.FrontInflationKpa,
               Run.RearInflationKpa, Run.Config.Vehicle.MassKg,
               !bSetPull ? fmt::format("set slip at {:.1f} m/s", Q.SpeedMS)
               : bCvt    ? fmt::format("set pull at {:.1f} m/s (the CVT's throttle holds the speed)", Q.SpeedMS)
                         : fmt::format("set pull in gear {}", Run.Gear),
               Q.SlopePct, Q.DtS);
    if (!bBrixius)
        fmt::print(Info, "Brixius: outside its range ({})\n", Run.BrixiusOutsideRange);
    if (bSetPull)
        fmt::print(Info, "a pull is held when steady at {:.2f} m/s or more (half the asked {:.2f} m/s{}) and a rear "
                         "slip of {:.3f} or less (--stall-slip)\n",
                   0.5 * (bCvt ? Q.SpeedMS : Bench::GearSpeedMS(Run.Config.Vehicle, Run.Gear)),
                   bCvt ? Q.SpeedMS : Bench::GearSpeedMS(Run.Config.Vehicle, Run.Gear),
                   bCvt ? "" : fmt::format(": gear {} at rated engine speed", Run.Gear), Run.Options.StallSlip);

    std::optional<size_t> Stopped;
    const std::vector<Bench::FDrawbarPoint> Points = Tools::RunDrawbarSeries(
        Run, Inputs,
        [&](size_t I, size_t N) {
            fmt::print(stderr, "  [{}/{}] {} {:.3f} done\n", I, N, bSetPull ? "pull/weight" : "slip", Inputs[I - 1]);
        },
        &Stopped);
    // Set pull (Nebraska): up to the maximum pull -- the first pull that is not held ends it (its row is the last).
    if (Stopped)
        fmt::print(Info, "pull {:.3f} of the weight is not held ({}): the maximum pull is reached\n", Inputs[*Stopped],
                   Points.back().NotHeld);
    fmt::print(Info, "{:>5} {:>8} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>6} {:>8} {:>6} {:>6} {:>4}\n", "slip",
               "pull", "NTR", "TE", "N_f", "N_r", "z_f", "z_r", "s_f", "s_r", "Brixius", "dist", "v",
               bSetPull ? "held" : "st");
    fmt::print(Info, "{:>5} {:>8} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>6} {:>8} {:>6} {:>6} {:>4}\n", "-", "kN",
               "-", "-", "kN", "kN", "cm", "cm", "-", "-", "NTR", "-", "m/s", "-");
    double MaxDistance = 0.0;
    const Bench::FDrawbarPoint* MaxHeld = nullptr;
    for (const Bench::FDrawbarPoint& P : Points)
    {
        fmt::print(Info, "{:5.3f} {:8.2f} {:6.3f} {:6.3f} {:7.2f} {:7.2f} {:7.2f} {:7.2f} {:6.3f} {:6.3f} ", P.Slip,
                   P.PullN / 1e3, P.NetTractionRatio, P.TractiveEfficiency, P.FrontLoadN / 1e3, P.RearLoadN / 1e3,
                   P.FrontSinkageM * 100, P.RearSinkageM * 100, P.FrontSlip, P.Slip);
        if (bSoil)
            fmt::print(Info, "{:8.3f}{} {:6.4f}", P.BrixiusNetTractionRatio, bBrixius ? " " : "*", P.Distance);
        else
            fmt::print(Info, "{:>8} {:>6}", "-", "-");
        // Set pull: held (yes / no and why); set slip: steady (yes / NO: the point did not converge).
        if (bSetPull)
            fmt::print(Info, " {:6.2f} {:>4}{}\n", P.SpeedMS, P.bHeld ? "yes" : "no",
                       P.bHeld ? "" : "  not held: " + P.NotHeld);
        else
            fmt::print(Info, " {:6.2f} {:>4}{}\n", P.SpeedMS, P.bConverged ? "yes" : "NO",
                       P.bConverged ? "" : "  not steady: the pull did not converge (averaged over the last 1 s)");
        MaxDistance = std::max(MaxDistance, P.Distance);
        if (P.bHeld && (!MaxHeld || P.PullN > MaxHeld->PullN))
            MaxHeld = &P;
    }
    if (!bSetPull && std::any_of(Points.begin(), Points.end(), [](const auto& P) { return !P.bConverged; }))
        fmt::print(Info, "warning: points marked NO did not settle (steady 0 in the CSV)\n");
    if (bBrixius)
        fmt::print(Info, "maximum distance to Brixius: {:.4f} in net traction ratio\n", MaxDistance);
    else if (bSoil)
        fmt::print(Info, "maximum distance to Brixius: {:.4f} (* Brixius outside its range: not a check of the model)\n",
                   MaxDistance);
    else
        fmt::print(Info, "no Brixius figure: {}\n", Run.BrixiusOutsideRange);
    if (bSetPull && MaxHeld)
        fmt::print(Info, "maximum pull held: {:.2f} kN ({:.3f} of the weight) at {:.3f} slip, {:.2f} m/s\n",
                   MaxHeld->PullN / 1e3, MaxHeld->NetTractionRatio, MaxHeld->Slip, MaxHeld->SpeedMS);
    else if (bSetPull)
        fmt::print(Info, "no pull held: the lowest pull asked, {:.3f} of the weight, is not held\n", Inputs.front());

    // The default names carry the inputs too (--slips, --pulls): a short run does not replace the main job's CSV.
    const std::string Stem = "out/drawbar_" + Run.Stem + Tools::InputsStem(Q.Mode, Inputs);
    const std::string Csv = A.Csv.empty() ? Stem + ".csv" : A.Csv;
    if (const auto Dir = std::filesystem::path(Csv).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
    {
        auto Out = Tools::OutputFile(Csv);
        Out.print("{}{}", Tools::CsvPreamble(), Tools::DrawbarCsv(Run, Points));
        Out.close(); // a full disk is an error naming the file (exit 1), not an abort
    }
    fmt::print(Info, "wrote {}\n", Csv);
    if (A.bJson)
    {
        // The CSV's columns as keys: the condition once, one object per point.
        nlohmann::json J{{"vehicle", Q.Vehicle},
                         {"config_file", Run.ConfigFile},
                         {"ground", Run.Ground},
                         {"class", Run.ClassId},
                         {"theta", Run.Theta},
                         {"se_clamped", Run.bSeClamped},
                         {"density_clamped", Run.bDensityClamped},
                         {"density_kg_m3", Run.DensityKgM3},
                         {"cone_index_pa", Run.ConeIndexPa},
                         {"front_inflation_kpa", Run.FrontInflationKpa},
                         {"rear_inflation_kpa", Run.RearInflationKpa},
                         {"speed_m_s", Run.Options.SpeedMS},
                         {"mode", bSetPull ? "set-pull" : "set-slip"},
                         {"slope_pct", Q.SlopePct},
                         {"mass_kg", Run.Config.Vehicle.MassKg},
                         {"dt_s", Q.DtS},
                         {"brixius_outside_range", Run.BrixiusOutsideRange},
                         {"max_distance_to_brixius", MaxDistance},
                         {"version", Tools::ToolVersion()},
                         {"git_commit", Tools::GitCommit},
                         {"command", Tools::CommandLine()},
                         {"csv", Csv},
                         {"points", nlohmann::json::array()}};
        if (bSetPull && !bCvt)
            J["gear"] = Run.Gear;
        if (bSetPull)
        {
            J["stall_slip"] = Run.Options.StallSlip;
            if (MaxHeld) // absent when no pull is held (no JSON null)
                J["max_pull_held_n"] = MaxHeld->PullN;
        }
        const std::vector<std::string> Columns = SplitComma(Tools::DrawbarPointHeader());
        for (const Bench::FDrawbarPoint& P : Points)
        {
            const std::vector<std::string> Values = SplitComma(Tools::DrawbarPointRow(P));
            nlohmann::json Point;
            for (size_t I = 0; I < Columns.size(); ++I)
                if (Columns[I] == "not_held")
                    Point[Columns[I]] = P.NotHeld; // the one text column ("" when held: SplitComma drops it)
                else if (I < Values.size())
                    Point[Columns[I]] = std::stod(Values[I]); // CsvNumber: finite, the shortest text of the double
            J["points"].push_back(Point);
        }
        fmt::print("{}\n", J.dump(2));
    }
    if (A.bNoPlot)
        return 0;
    if (A.PlotPath.empty() && !Tools::HaveGnuplot())
    {
        fmt::print(stderr, "terramechanics: warning: gnuplot not found (Debian package gnuplot-nox): no plot\n");
        return 0; // the plot was not asked for by name
    }
    const std::string Png = A.PlotPath.empty() ? Stem + ".png" : A.PlotPath;
    PreparePlotPath(Png);
    const std::string Data = Png + ".dat";
    Tools::FPlotText Out;
    Out.print("# slip ntr brixius te\n");
    for (const Bench::FDrawbarPoint& P : Points)
        Out.print("{} {} {} {}\n", P.Slip, P.NetTractionRatio, P.BrixiusNetTractionRatio, P.TractiveEfficiency);
    Tools::FPlot Plot;
    Plot.Title = fmt::format("{} on {}, {:.0f}/{:.0f} kPa, {}{}: net traction ratio and tractive efficiency",
                             Q.Vehicle, Run.Ground, Run.FrontInflationKpa, Run.RearInflationKpa,
                             bSetPull ? "set pull" : fmt::format("{:.1f} m/s", Q.SpeedMS),
                             bSoil ? fmt::format(", theta {:.3f}, {:.2f} Mg/m^3, CI {:.2f} MPa", Run.Theta,
                                                 Run.DensityKgM3 / 1000.0, Run.ConeIndexPa / 1e6)
                                   : std::string());
    Plot.XLabel = "slip of the rear wheels";
    Plot.YLabel = "net traction ratio  pull / weight";
    Plot.Y2Label = "tractive efficiency";
    Plot.DataText = std::move(Out.Text);
    Plot.DataPath = Data;
    Plot.Series = {{"model (VehicleBench)", 1, 2, "linespoints lw 2 pt 7", "x1y1", ""}};
    if (bSoil)
        Plot.Series.push_back({bBrixius ? "Brixius, ASABE D497.7" : "Brixius, ASABE D497.7 (outside its range)", 1, 3,
                               "linespoints lw 2 pt 5 dt 2", "x1y1", ""});
    Plot.Series.push_back({"tractive efficiency (model)", 1, 4, "linespoints lw 2 pt 6 dt 3", "x1y2", ""});
    Plot.Extra = "set yrange [0:1]\nset y2range [0:1]";
    std::string Error;
    if (!Tools::RenderPlot(Plot, Png, Error))
    {
        fmt::print(stderr, "terramechanics: no plot: {}\n", Error);
        return 1;
    }
    fmt::print(Info, "wrote {}\n", Png);
    return 0;
}
} // namespace

void AddDrawbarCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    static FDrawbarArgs A;
    A = FDrawbarArgs{}; // afresh at each parse (the tests run the tool in-process)
    Tools::FDrawbarRequest& Q = A.Request;
    CLI::App* D = App.add_subcommand("drawbar", "the drawbar test on the planar stand against Brixius (ASABE D497.7); "
                                                "reads -VehicleConfig= (Content/Simulation/tractor.json)");
    D->add_option("--vehicle", Q.Vehicle, "maxxum or polaris (maxxum)");
    D->add_option("--surface", Q.Surface, "a template of the config instead of a class: asphalt, concrete, gravel, "
                                          "mud, ... (as -VehicleSurface=)");
    D->add_option("--class", Q.ClassId, "soil class (loam)");
    D->add_option("--condition", Q.Condition, "firm, tilled, wet, saturated, fc, dry, loose, compacted, reference (firm)");
    D->add_option("--theta", Q.Theta, "water content instead of the condition's or the template's [m^3/m^3]");
    D->add_option("--density", Q.DensityMgM3, "undisturbed dry density [Mg/m^3] instead of the condition's");
    D->add_option("--wetness", Q.Wetness, "surface wetness [0 .. 1] (a hard surface's friction falls with it)");
    D->add_option("--inflation-kpa", A.Inflation, "F[,R]: inflation of the front and rear tyres [kPa] (the config's)");
    D->add_option("--ballast-kg", Q.BallastKg, "ballast at the CG [kg] (0)");
    D->add_option("--axle-loads-n", A.AxleLoads, "F,R: static axle loads [N] instead of the config's mass and CG");
    D->add_option("--mode", A.Mode, "set-slip (the spec's test) or set-pull (Nebraska: pull set, slip measured, "
                                    "up to the maximum pull) (set-slip)");
    D->add_option("--slips", A.Slips, "set-slip: FROM:TO:STEP or a comma list (0.05:0.30:0.05)");
    D->add_option("--pulls", A.Pulls, "set-pull: pulls / weight, FROM:TO:STEP or a list (0.1:0.8:0.05)");
    D->add_option("--gear", Q.Gear, "set-pull: gear index (the config's driveline.gear)")
        ->check(CLI::Range(0, 99)); // -1 inside means "the config's": never from the user
    D->add_option("--stall-slip", Q.StallSlip, "set-pull: the highest rear slip of a held pull (0.3 on soil, 0.15 on a "
                                               "hard surface: OECD Code 2)");
    D->add_option("--slope-pct", Q.SlopePct, "uphill grade [%] (0)");
    D->add_option("--csv", A.Csv, "CSV file (out/drawbar_VEHICLE_GROUND[_CONDITIONS].csv)");
    D->add_option("--plot", A.PlotPath, "PNG plot (out/drawbar_VEHICLE_GROUND[_CONDITIONS].png)");
    D->add_option("--overlay", A.Overlay, "A.csv,B.csv: plot the net traction ratio of earlier runs on one chart "
                                          "(with --plot)");
    D->add_flag("--no-plot", A.bNoPlot, "no plot");
    D->add_flag("--json", A.bJson, "the condition and the points (the CSV's columns) as one JSON object on stdout; "
                                   "the table on stderr");
    D->add_flag("--ruts", Q.bRuts, "with the vehicle's rut map: the rears run in the front ruts (off for Brixius)");
    D->add_option("--dt", A.Dt, "physics step [s] (1/120), a number or a fraction such as 1/240");
    D->add_option("--speed", Q.SpeedMS, "travel speed [m/s] (2)");
    Commands.push_back({D, [D, &Engine] {
                            A.Given.clear();
                            for (const CLI::Option* O : D->get_options())
                                if (O->count() > 0 && !O->get_lnames().empty())
                                    A.Given.push_back("--" + O->get_lnames().front());
                            return RunDrawbar(A, Engine);
                        },
                        {VehicleConfigUse(), "the soil class of the stand (as --class)",
                         "a surface template of the config (as --surface)",
                         "the class of the texture group fine, medium or coarse (as --class)"}});
}
} // namespace Acres::Cli
