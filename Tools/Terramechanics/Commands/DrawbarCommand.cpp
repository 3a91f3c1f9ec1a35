// drawbar: the test stand at set slips against Brixius (ASABE D497.7). The README's main job.
#include "Commands.h"
#include "OptionChecks.h"
#include "OutputFile.h"
#include "Plot.h"
#include "ToolConfig.h"
#include "VehicleBench.h"

#include <filesystem>
#include <fmt/core.h>
#include <fmt/os.h>
#include <sstream>

namespace Acres::Cli
{
namespace
{
struct FDrawbarArgs
{
    std::string Vehicle = "maxxum", ClassId = "loam", Condition = "firm", Slips = "0.05:0.30:0.05";
    std::optional<double> Theta, DensityMgM3;
    std::string Csv, PlotPath;
    double DtS = DefaultStepS, SpeedMS = 2.0;
    bool bNoPlot = false;
    bool bRuts = false;
};

std::vector<double> ParseSlips(const std::string& Text)
{
    std::vector<double> Slips;
    try
    {
        if (Text.find(':') != std::string::npos)
        {
            std::stringstream S(Text);
            std::string A, B, C;
            std::getline(S, A, ':');
            std::getline(S, B, ':');
            std::getline(S, C, ':');
            const double From = std::stod(A), To = std::stod(B), Step = C.empty() ? 0.05 : std::stod(C);
            if (!(Step > 0.0) || To < From || (To - From) / Step > 1000)
                throw std::invalid_argument("range");
            for (int I = 0; From + I * Step <= To + 1e-9; ++I)
                Slips.push_back(From + I * Step);
        }
        else
        {
            std::stringstream S(Text);
            std::string Item;
            while (std::getline(S, Item, ','))
                Slips.push_back(std::stod(Item));
        }
    }
    catch (const std::exception&)
    {
        throw FUsageError(fmt::format("--slips = {}: must be FROM:TO:STEP or a comma list of slips", Text));
    }
    for (double S : Slips)
        if (!(S >= 0.0 && S < 0.95))
            throw FUsageError(fmt::format("--slips: slip {} must be in 0 .. 0.95", S));
    if (Slips.empty())
        throw FUsageError("--slips: no slip given");
    return Slips;
}

int RunDrawbar(const FDrawbarArgs& A, const FEngineOptions& Engine)
{
    const FVehicleConfig Config = Tools::LoadToolVehicle(A.Vehicle, Engine.VehicleConfig);
    std::string ClassId = A.ClassId;
    if (!Engine.VehicleSoilClass.empty() && Engine.VehicleSoilClass != "auto")
        ClassId = Engine.VehicleSoilClass;
    const FSoilClass* C = FindSoilClass(ClassId);
    if (!C)
        throw FUsageError(fmt::format("unknown soil class '{}'; valid classes: {}", ClassId, SoilClassIdList()));
    if (A.Theta && !(std::isfinite(*A.Theta) && *A.Theta >= 0.0 && *A.Theta <= 1.0))
        throw FUsageError(fmt::format("--theta = {}: must be in 0 .. 1", *A.Theta));
    auto Soil = Bench::NamedCondition(*C, A.Condition, A.Theta.value_or(-1.0));
    if (!Soil)
    {
        std::string Names;
        for (const std::string& N : Bench::ConditionNames())
            Names += (Names.empty() ? "" : ", ") + N;
        throw FUsageError(fmt::format("unknown condition '{}'; valid conditions: {}", A.Condition, Names));
    }
    if (A.DensityMgM3)
    {
        if (auto E = CheckSoilInputs(Soil->Theta, *A.DensityMgM3 * 1000.0, 0.0, 0.0))
            throw FUsageError(*E);
        Soil->DensityKgM3 = *A.DensityMgM3 * 1000.0;
    }
    if (A.Theta)
        CheckTheta("--theta", *A.Theta, *C, Soil->DensityKgM3); // plausibility (OptionChecks.h)
    CheckOption("--speed", A.SpeedMS, 0.05, 15.0, "m/s", "the stand's travel speed", 0.02);
    if (!(A.DtS >= 1.0 / 2000.0 && A.DtS <= 0.05))
        throw FUsageError(fmt::format("--dt = {}: must be in 0.0005 .. 0.05 s", A.DtS));
    const std::vector<double> Slips = ParseSlips(A.Slips);
    Bench::FBenchOptions Options;
    Options.DtS = A.DtS;
    Options.SpeedMS = A.SpeedMS;
    Options.CompactionLayerM = Config.Soil.CompactionLayerM;
    Options.bRuts = A.bRuts;
    const FSoilState S0 = Soil->Undisturbed();
    fmt::print("Drawbar test: {} on {} {} (theta {:.4f}, S_e {:.3f}, {:.3f} Mg/m^3, CI {:.2f} MPa), {:.1f} m/s, dt {:.5f} s\n",
               A.Vehicle, A.Condition, C->Id, Soil->Theta, S0.EffectiveSaturation, S0.DensityKgM3 / 1000.0,
               S0.ConeIndexPa / 1e6, A.SpeedMS, A.DtS);
    const auto Points = Bench::DrawbarSweep(Config, *Soil, Slips, Options, [&](size_t I, size_t N) {
        fmt::print(stderr, "  [{}/{}] slip {:.3f} done\n", I, N, Slips[I - 1]);
    });
    fmt::print("{:>5} {:>8} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>6} {:>8} {:>6}\n", "slip", "pull", "NTR", "TE",
               "N_f", "N_r", "z_f", "z_r", "s_f", "s_r", "Brixius", "dist");
    fmt::print("{:>5} {:>8} {:>6} {:>6} {:>7} {:>7} {:>7} {:>7} {:>6} {:>6} {:>8} {:>6}\n", "-", "kN", "-", "-", "kN",
               "kN", "cm", "cm", "-", "-", "NTR", "-");
    double MaxDistance = 0.0;
    for (const Bench::FDrawbarPoint& P : Points)
    {
        fmt::print("{:5.3f} {:8.2f} {:6.3f} {:6.3f} {:7.2f} {:7.2f} {:7.2f} {:7.2f} {:6.3f} {:6.3f} {:8.3f} {:6.4f}\n",
                   P.Slip, P.PullN / 1e3, P.NetTractionRatio, P.TractiveEfficiency, P.FrontLoadN / 1e3,
                   P.RearLoadN / 1e3, P.FrontSinkageM * 100, P.RearSinkageM * 100, P.FrontSlip, P.Slip,
                   P.BrixiusNetTractionRatio, P.Distance);
        MaxDistance = std::max(MaxDistance, P.Distance);
    }
    fmt::print("maximum distance to Brixius: {:.4f} in net traction ratio\n", MaxDistance);

    const std::string Stem = fmt::format("out/drawbar_{}_{}_{}", A.Vehicle, C->Id, A.Condition);
    const std::string Csv = A.Csv.empty() ? Stem + ".csv" : A.Csv;
    if (const auto Dir = std::filesystem::path(Csv).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
    {
        auto Out = Tools::OutputFile(Csv);
        Out.print("slip,pull_n,net_traction_ratio,tractive_efficiency,brixius_net_traction_ratio,front_load_n,"
                  "rear_load_n,front_sinkage_m,rear_sinkage_m,front_slip,rear_slip,distance,cone_index_pa,"
                  "rolling_resistance_n,front_rut_m,rear_rut_m\n");
        for (const Bench::FDrawbarPoint& P : Points)
            Out.print("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", P.Slip, P.PullN, P.NetTractionRatio,
                      P.TractiveEfficiency, P.BrixiusNetTractionRatio, P.FrontLoadN, P.RearLoadN, P.FrontSinkageM,
                      P.RearSinkageM, P.FrontSlip, P.Slip, P.Distance, P.ConeIndexPa, P.RollingResistanceN, P.FrontRutM,
                      P.RearRutM);
        Out.close(); // a failed write (a full disk) is an error with the file's name, exit 1
    }
    fmt::print("wrote {}\n", Csv);
    if (A.bNoPlot)
        return 0;
    if (A.PlotPath.empty() && !Tools::HaveGnuplot())
    {
        fmt::print(stderr, "terramechanics: warning: gnuplot not found (Debian package gnuplot-nox): no plot\n");
        return 0; // the plot was not asked for by name
    }
    const std::string Png = A.PlotPath.empty() ? Stem + ".png" : A.PlotPath;
    if (const auto Why = Tools::CheckPlotPath(Png))
        throw FUsageError("--plot " + Png + ": " + *Why);
    if (const auto Dir = std::filesystem::path(Png).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
    const std::string Data = Png + ".dat";
    {
        auto Out = Tools::OutputFile(Data);
        Out.print("# slip ntr brixius te\n");
        for (const Bench::FDrawbarPoint& P : Points)
            Out.print("{} {} {} {}\n", P.Slip, P.NetTractionRatio, P.BrixiusNetTractionRatio, P.TractiveEfficiency);
        Out.close();
    }
    Tools::FPlot Plot;
    Plot.Title = fmt::format("{} on {} {}: net traction ratio (model and Brixius) and tractive efficiency", A.Vehicle,
                             A.Condition, C->Id);
    Plot.XLabel = "slip of the rear wheels";
    Plot.YLabel = "net traction ratio  pull / weight";
    Plot.Y2Label = "tractive efficiency";
    Plot.DataPath = Data;
    Plot.Series = {{"model (VehicleBench)", 1, 2, "linespoints lw 2 pt 7", "x1y1", ""},
                   {"Brixius, ASABE D497.7", 1, 3, "linespoints lw 2 pt 5 dt 2", "x1y1", ""},
                   {"tractive efficiency (model)", 1, 4, "linespoints lw 2 pt 6 dt 3", "x1y2", ""}};
    Plot.Extra = "set yrange [0:1]\nset y2range [0:1]";
    std::string Error;
    if (!Tools::RenderPlot(Plot, Png, Error))
    {
        fmt::print(stderr, "terramechanics: no plot: {}\n", Error);
        return 1;
    }
    fmt::print("wrote {}\n", Png);
    return 0;
}
} // namespace

void AddDrawbarCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    static FDrawbarArgs A;
    CLI::App* D = App.add_subcommand("drawbar", "the drawbar test on the planar stand against Brixius (ASABE D497.7)");
    D->add_option("--vehicle", A.Vehicle, "maxxum or polaris (maxxum)");
    D->add_option("--class", A.ClassId, "soil class (loam)");
    D->add_option("--condition", A.Condition, "firm, tilled, wet, saturated, fc, dry, loose, compacted, reference (firm)");
    D->add_option("--theta", A.Theta, "water content instead of the condition's");
    D->add_option("--density", A.DensityMgM3, "undisturbed dry density [Mg/m^3] instead of the condition's");
    D->add_option("--slips", A.Slips, "FROM:TO:STEP or a comma list (0.05:0.30:0.05)");
    D->add_option("--csv", A.Csv, "CSV file (out/drawbar_VEHICLE_CLASS_CONDITION.csv)");
    D->add_option("--plot", A.PlotPath, "PNG plot (out/drawbar_VEHICLE_CLASS_CONDITION.png)");
    D->add_flag("--no-plot", A.bNoPlot, "no plot");
    D->add_flag("--ruts", A.bRuts, "with the vehicle's rut map: the rears run in the front ruts (off for Brixius)");
    D->add_option("--dt", A.DtS, "physics step [s] (1/120)");
    D->add_option("--speed", A.SpeedMS, "travel speed [m/s] (2)");
    Commands.push_back({D, [&Engine] { return RunDrawbar(A, Engine); },
                        {VehicleConfigUse(), "the soil class of the stand (as --class)", "", ""}});
}
} // namespace Acres::Cli
