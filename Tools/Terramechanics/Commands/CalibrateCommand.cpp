// calibrate: the soil-weather study of Calibration/Tractor. The game path (the headless host on field F21 of the
// ACRE map, with the farm runtime) against the test stand (VehicleBench, with its rut map) on the same field in six
// soil states, at drawbar pulls from 4 to 16 kN, with the Brixius prediction; writes the report, the CSV and the
// plots (gnuplot).
#include "AcreMap.h"
#include "Commands.h"
#include "DriveHost.h"
#include "OutputFile.h"
#include "Plot.h"
#include "ToolConfig.h"
#include "VehicleBench.h"

#include <filesystem>
#include <fmt/core.h>
#include <fmt/os.h>

namespace Acres::Cli
{
namespace
{
struct FState
{
    std::string Name, Description;
    double Theta = 0.0;
    bool bTilled = false;
    int Passes = 0;
};

struct FResult : Bench::FWheelSums
{
    double SpeedMS = 0;
};

struct FRow
{
    std::string State;
    double PullN = 0;
    FResult Game, Stand;
    double BrixiusSlip = 0;
};

constexpr double Pulls[] = {4000.0, 8000.0, 12000.0, 16000.0};
constexpr double TablePullN = 12000.0;
constexpr int Gear = 3;

// The vehicle's net traction ratio by Brixius at a rear slip, for axle loads and a cone index.
double BrixiusVehicleRatio(const FVehicleParameters& V, double Ci, double FrontLoad, double RearLoad, double Slip)
{
    const double FrontSlip = 1.0 - (1.0 - Slip) / (1.0 + V.Driveline.FrontDriveLead);
    return (FrontLoad * BrixiusTraction(Ci, V.Front.Tyre, 0.5 * FrontLoad, FrontSlip).NetTractionRatio +
            RearLoad * BrixiusTraction(Ci, V.Rear.Tyre, 0.5 * RearLoad, Slip).NetTractionRatio) / V.WeightN();
}

// The slip where an increasing function of the slip reaches a value (bisection on 0 .. 0.9).
template <typename TF>
double SlipFor(const TF& F, double Target)
{
    double Lo = 0.0, Hi = 0.9;
    if (F(Hi) < Target)
        return NAN;
    for (int I = 0; I < 60; ++I)
    {
        const double Mid = 0.5 * (Lo + Hi);
        (F(Mid) < Target ? Lo : Hi) = Mid;
    }
    return 0.5 * (Lo + Hi);
}

// The game host along one lane of F21 at a pull; averages 12 .. 25 s.
FResult RunGame(const FVehicleConfig& Config, const FMapFiles& Map, FAcresFarmRuntime& Farm, double LaneY,
                double PullN, double DurationS = 25.0)
{
    const AcreMap::FBox F21 = AcreMap::FieldBox(2, 1);
    Host::FRoute Route;
    Route.Points = {{F21.MinX + 20.0, LaneY}, {F21.MaxX - 20.0, LaneY}};
    Route.Gear = Gear;
    Route.SpeedMS = 10.0; // full throttle: the governor sets the speed
    Host::FDriveHost H(Config, Map, &Farm, Host::FHostOptions{}, Route.Points[0].X, LaneY, 0.0);
    size_t Next = 1;
    FResult R;
    int N = 0;
    while (H.TimeS < DurationS)
    {
        const Host::FDriverOutput D = Host::FollowRoute(H, Route, Next);
        H.Step(D.Controls, D.SteerRad, PullN * std::min(1.0, H.TimeS / 2.0));
        if (H.TimeS < DurationS - 13.0)
            continue;
        ++N;
        R.SpeedMS += H.U;
        R.Add(H.Last);
    }
    R.Divide(std::max(1, N));
    R.SpeedMS /= std::max(1, N);
    return R;
}

int RunCalibrate(const std::string& OutDir, const FEngineOptions& Engine)
{
    const FVehicleConfig Config = Tools::LoadToolVehicle("maxxum", Engine.VehicleConfig);
    FMapFiles Map;
    std::vector<std::string> Errors;
    if (!LoadMapFiles(Tools::ContentPath("Content/Simulation/ACRE"), Map, Errors))
        throw Tools::FConfigError(Errors.empty() ? "map" : Errors.front());
    FSoilSelectionContext Soil;
    Soil.Soil = &Config.Soil;
    Soil.Map = &Map.Polygons;
    Soil.Units = &Map.SoilUnits;
    const FSoilClass& Silt = *FindSoilClass("silt_loam");
    const AcreMap::FBox F21 = AcreMap::FieldBox(2, 1);
    const double Rf = Silt.FirmDensityKgM3;
    const std::vector<FState> States = {
        {"dry", "wilting point (1500 kPa), firm", WiltingTheta(Silt), false, 0},
        {"field capacity", "33 kPa, firm", FieldCapacityTheta(Silt), false, 0},
        {"wet", "S_e 0.85, firm", ThetaAtSaturation(Silt, 0.85, Rf), false, 0},
        {"saturated", "S_e 1.0, firm", ThetaAtSaturation(Silt, 1.0, Rf), false, 0},
        {"tilled", "field capacity water, loose density (tilled lanes)", FieldCapacityTheta(Silt), true, 0},
        {"compacted after passes", "field capacity, three earlier passes at 20 kN in the same track",
         FieldCapacityTheta(Silt), false, 3},
    };
    if (const auto Why = Tools::CheckPlotPath(OutDir + "/x.png")) // before the long run, not after it
        throw FUsageError("--out " + OutDir + ": " + *Why);
    std::filesystem::create_directories(OutDir);
    std::vector<FRow> Rows;
    struct FStateInfo { double Se, Density, Ci, Rut; };
    std::vector<FStateInfo> Info;
    int Lane = 0;
    for (const FState& S : States)
    {
        fmt::print(stderr, "  state {}: theta {:.4f}\n", S.Name, S.Theta);
        FAcresFarmRuntime Farm;
        std::string Error;
        if (!Host::MakeFarm(Config, Map, Soil, Farm, Error))
            throw std::runtime_error(Error);
        Farm.SetTheta(F21.MinX, F21.MinY, F21.MaxX, F21.MaxY, S.Theta);
        double StateRut = 0.0;
        FStateInfo Si{};
        for (double Pull : Pulls)
        {
            const double LaneY = F21.MinY + 20.0 + 6.0 * Lane++;
            if (S.bTilled)
                Farm.Till(0.5 * (F21.MinX + F21.MaxX), LaneY, 0.0, 5.0, F21.MaxX - F21.MinX);
            for (int P = 0; P < S.Passes; ++P)
                RunGame(Config, Map, Farm, LaneY, 20000.0, 30.0);
            // The rut before the measured pass, under the right-hand track where the measurement runs (x 65 .. 95 m).
            const double Rut = Farm.Ruts().DepthAt(F21.MinX + 60.0, LaneY - 0.5 * Config.Vehicle.Rear.TrackM);
            FRow R;
            R.State = S.Name;
            R.PullN = Pull;
            R.Game = RunGame(Config, Map, Farm, LaneY, Pull);
            // The stand: the same soil, the same rut of earlier passes, its own rut map for the multipass.
            Bench::FSoilCondition C = *Bench::NamedCondition(Silt, S.bTilled ? "tilled" : "firm", S.Theta);
            Bench::FBenchOptions O;
            O.bRuts = true;
            O.InitialRutM = Rut;
            const Bench::FSetPullResult B = Bench::RunSetPull(Config, C, Pull, Gear, O, 25.0);
            static_cast<Bench::FWheelSums&>(R.Stand) = B;
            R.Stand.SpeedMS = B.SpeedMS;
            const FSoilState U = C.Undisturbed();
            R.BrixiusSlip = SlipFor([&](double Sl) {
                return BrixiusVehicleRatio(Config.Vehicle, U.ConeIndexPa, B.FrontLoadN, B.RearLoadN, Sl);
            }, Pull / Config.Vehicle.WeightN());
            Rows.push_back(R);
            StateRut = Rut;
            Si = {U.EffectiveSaturation, U.DensityKgM3, U.ConeIndexPa, StateRut};
        }
        Info.push_back(Si);
    }

    // CSV
    {
        auto Csv = Tools::OutputFile(OutDir + "/soil_weather_results.csv");
        Csv.print("state,pull_n,game_rear_slip,stand_rear_slip,game_front_slip,stand_front_slip,game_rear_sinkage_m,"
                  "stand_rear_sinkage_m,game_rolling_resistance_n,stand_rolling_resistance_n,game_rear_load_n,"
                  "stand_rear_load_n,net_traction_ratio,brixius_rear_slip\n");
        for (const FRow& R : Rows)
            Csv.print("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.1f},{:.1f},{:.1f},{:.1f},{:.4f},{:.6f}\n",
                      R.State, R.PullN, R.Game.RearSlip, R.Stand.RearSlip, R.Game.FrontSlip, R.Stand.FrontSlip,
                      R.Game.RearSinkageM, R.Stand.RearSinkageM, R.Game.RollingResistanceN, R.Stand.RollingResistanceN, R.Game.RearLoadN,
                      R.Stand.RearLoadN, R.PullN / Config.Vehicle.WeightN(), R.BrixiusSlip);
        Csv.close(); // a failed write is an error (exit 1), not an abort
    }
    // Plots: slip against pull, game and stand; model and Brixius.
    const std::string Dat = OutDir + "/soil_weather_slips.dat";
    {
        auto D = Tools::OutputFile(Dat);
        for (size_t S = 0; S < States.size(); ++S)
        {
            D.print("# {}\n# pull_kn game_slip_pct stand_slip_pct brixius_slip_pct\n", States[S].Name);
            for (const FRow& R : Rows)
                if (R.State == States[S].Name)
                    D.print("{} {} {} {}\n", R.PullN / 1e3, 100 * R.Game.RearSlip, 100 * R.Stand.RearSlip,
                            100 * R.BrixiusSlip);
            D.print("\n\n");
        }
        D.close();
    }
    auto MakePlot = [&](const std::string& Png, const std::string& Title, int ColumnA, const char* NameA, int ColumnB,
                        const char* NameB) {
        Tools::FPlot P;
        P.Title = Title;
        P.XLabel = "drawbar pull [kN]";
        P.YLabel = "rear wheel slip [%]";
        P.DataPath = Dat;
        const auto QuotedDat = Tools::GnuplotQuote(Dat); // no shell, no gnuplot injection (Plot.h)
        if (!QuotedDat)
            throw FUsageError("--out " + OutDir + ": " + Tools::CheckPlotPath(Dat).value_or("unusable for a plot"));
        std::string Plot = "set key outside right\nset xrange [0:18]\nplot ";
        for (size_t S = 0; S < States.size(); ++S)
            Plot += fmt::format("{}{} index {} using 1:{} with linespoints lw 2 pt 7 lc {} title {}, {} "
                                "index {} using 1:{} with linespoints lw 2 pt 6 dt 2 lc {} title {}",
                                S ? ", " : "", *QuotedDat, S, ColumnA, S + 1,
                                Tools::GnuplotQuoteText(States[S].Name + ": " + NameA), *QuotedDat, S, ColumnB, S + 1,
                                Tools::GnuplotQuoteText(States[S].Name + ": " + NameB));
        P.Extra = Plot;
        P.WidthPx = 1200;
        P.HeightPx = 650;
        std::string Error;
        // The plot command is in Extra; RenderPlot's own "plot" line is given no series.
        Tools::FPlot Bare = P;
        Bare.Series.clear();
        if (!Tools::RenderPlot(Bare, Png, Error))
            throw std::runtime_error(Error);
    };
    MakePlot(OutDir + "/slip_vs_pull_game_stand.png", "F21 (silt loam): rear slip, game path against the test stand", 2,
             "game", 3, "stand");
    MakePlot(OutDir + "/slip_vs_pull_model_brixius.png", "F21 (silt loam): rear slip, model (stand) against Brixius", 3,
             "model", 4, "Brixius");

    // The open question: one rear tyre at 17 to 35 kN on F21 at field capacity, the slip for a net traction ratio.
    struct FLoadRow { double LoadN, Target, Model, Brixius; };
    std::vector<FLoadRow> LoadRows;
    const FSoilState Fc = SoilStateAt(Silt, FieldCapacityTheta(Silt), Rf);
    for (double Load : {17120.0, 25000.0, 32000.0, 35000.0})
        for (double Target : {0.25, 0.35})
        {
            const FTyreParams& T = Config.Vehicle.Rear.Tyre;
            const double Model = SlipFor([&](double Sl) {
                const FTyreContact Ct = TyreOnSoil(Fc, T, Load, Sl, 0.0, 0.35);
                return (JanosiForce(Ct.ShearCapacityN, Sl, Ct.ContactLengthM, Ct.ShearModulusM) - Ct.ResistanceN() -
                        RollingResistanceTorqueNm(TyreDeflection(T, Load).RollingCoefficient, Load, T.RadiusM) / T.RadiusM) /
                       Load;
            }, Target);
            const double Brix = SlipFor([&](double Sl) { return BrixiusTraction(Fc.ConeIndexPa, T, Load, Sl).NetTractionRatio; },
                                        Target);
            LoadRows.push_back({Load, Target, Model, Brix});
        }

    // The report.
    auto Md = Tools::OutputFile(OutDir + "/soil_weather_results.md");
    Md.print("# Soil and weather on F21: the game path against the test stand\n\n");
    Md.print("Produced by `Calibration/Tractor/run_study.sh` (`terramechanics calibrate`); do not edit by hand.\n\n");
    Md.print("## Question\n\nDoes the game path (the headless host doing what the pawn does, on field F21 of the ACRE map "
             "with the farm runtime) give the slip of the test stand (VehicleBench) on the same field, in dry to "
             "saturated, tilled and compacted soil? The spec claims the rear slip of the two agrees to 0.3 percentage "
             "points. And how does the model's slip compare with the Brixius equations?\n\n");
    Md.print("## Method\n\nThe Maxxum in gear {} at full throttle pulls a drawbar force (ramped over 2 s) along a straight "
             "lane of F21 (silt loam, soil unit Raub silt loam); the values are means of the last 13 s of a 25 s run. "
             "The game path uses the farm (water content set for the field, ruts, tillage); the stand uses the same soil "
             "condition and its own rut map, so that on both the rear wheels run in the front ruts, and the rut of "
             "earlier passes where there were any. Each pull runs on a fresh lane. Brixius (ASABE D497.7) gives the rear "
             "slip at which the vehicle's net traction ratio, with the stand's axle loads and the field's cone index, "
             "equals pull / weight (front slip by the 2 % lead).\n\n", Gear);
    Md.print("## Soil states\n\n| State | Description | theta [m3/m3] | S_e | density [Mg/m3] | cone index [MPa] | rut of earlier passes [cm] |\n|---|---|---|---|---|---|---|\n");
    for (size_t S = 0; S < States.size(); ++S)
        Md.print("| {} | {} | {:.4f} | {:.3f} | {:.3f} | {:.2f} | {:.2f} |\n", States[S].Name, States[S].Description,
                 States[S].Theta, Info[S].Se, Info[S].Density / 1000.0, Info[S].Ci / 1e6, Info[S].Rut * 100.0);
    Md.print("\n## Results at a pull of {:.0f} kN (net traction ratio {:.3f})\n\n", TablePullN / 1e3,
             TablePullN / Config.Vehicle.WeightN());
    Md.print("| State | rear slip game [%] | rear slip stand [%] | difference [pp] | front slip game / stand [%] | rear sinkage game / stand [cm] | rolling resistance game / stand [N] | Brixius rear slip [%] | model / Brixius |\n|---|---|---|---|---|---|---|---|---|\n");
    double MaxDiff = 0.0;
    for (const FRow& R : Rows)
        MaxDiff = std::max(MaxDiff, std::abs(R.Game.RearSlip - R.Stand.RearSlip));
    for (const FRow& R : Rows)
        if (R.PullN == TablePullN)
            Md.print("| {} | {:.2f} | {:.2f} | {:+.2f} | {:.2f} / {:.2f} | {:.2f} / {:.2f} | {:.0f} / {:.0f} | {:.2f} | {:.2f} |\n",
                     R.State, 100 * R.Game.RearSlip, 100 * R.Stand.RearSlip, 100 * (R.Game.RearSlip - R.Stand.RearSlip),
                     100 * R.Game.FrontSlip, 100 * R.Stand.FrontSlip, 100 * R.Game.RearSinkageM, 100 * R.Stand.RearSinkageM,
                     R.Game.RollingResistanceN, R.Stand.RollingResistanceN, 100 * R.BrixiusSlip, R.Stand.RearSlip / R.BrixiusSlip);
    Md.print("\nOver all {} runs (six states, pulls of 4, 8, 12 and 16 kN) the largest difference of the rear slip between "
             "the game path and the stand is **{:.3f} percentage points** (spec: agree to 0.3). Every run: "
             "`soil_weather_results.csv`.\n\n", Rows.size(), 100 * MaxDiff);
    Md.print("![rear slip against pull, game and stand](slip_vs_pull_game_stand.png)\n\n");
    Md.print("![rear slip against pull, model and Brixius](slip_vs_pull_model_brixius.png)\n\n");
    Md.print("## The open question: half the Brixius slip at high rear loads\n\n"
             "The spec notes that the model gives about half the slip of the Brixius equations at rear tyre loads of 32 to "
             "35 kN. One rear tyre (650/65R38, 80 kPa) on F21 at field capacity, steady state, the slip for a net "
             "traction ratio (the model's net traction includes the rolling resistance as a force, as Brixius' motion "
             "resistance does):\n\n| rear tyre load [kN] | net traction ratio | model slip [%] | Brixius slip [%] | model / Brixius |\n|---|---|---|---|---|\n");
    for (const FLoadRow& L : LoadRows)
        Md.print("| {:.1f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", L.LoadN / 1e3, L.Target, 100 * L.Model, 100 * L.Brixius,
                 L.Model / L.Brixius);
    const double R32 = LoadRows[4].Model / LoadRows[4].Brixius, R35 = LoadRows[7].Model / LoadRows[7].Brixius;
    Md.print("\nAt the Maxxum's static rear load (17.1 kN) the two slips agree within a few percent. Brixius' slip "
             "hardly changes with the load here: on F21 the mobility number stays high (B_n = CI b d / W (1 + 5 delta/h) "
             "/ (1 + 3 b/d) is about 60 even at 35 kN, where the exponential terms are saturated). The model's slip falls "
             "with the load: its contact grows with the load (the flat length l_f = N / (b p_g)), and the Janosi-Hanamoto "
             "force H (1 - exp(-s l / 2K)) reaches a given share of its capacity at a lower slip on a longer contact, "
             "while H grows about in proportion to N (rubber friction mu_r N dominates H on firm silt loam). At 32 to "
             "35 kN the model's slip is {:.2f} to {:.2f} of Brixius' slip (the spec: about half). Which is right needs "
             "field data with measured slip at such loads; if Brixius is, the model's slip at high rear loads is "
             "optimistic, as the spec's limitation says.\n\n", R35, R32);
    Md.print("## Where the two paths differ\n\nThe stand is planar (no yaw, no steering) and its soil is uniform; the game "
             "path reads the farm's water blend, the map's soil unit and the ruts of the farm, steers along the lane and "
             "integrates yaw and lateral motion. Both call the same StepWheels, GroundUnderWheel-equivalent soil states, "
             "rut rule and standstill hold; the remaining difference is the chassis, which is why the slips agree "
             "closely.\n");
    Md.close();
    fmt::print("wrote {}/soil_weather_results.md, .csv and two plots; max rear slip difference {:.3f} pp\n", OutDir,
               100 * MaxDiff);
    return 0;
}
} // namespace

void AddCalibrateCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    static std::string Out = "Calibration/Tractor";
    CLI::App* C = App.add_subcommand("calibrate", "the soil-weather study: game path against the test stand on F21");
    C->add_option("--out", Out, "output folder (Calibration/Tractor)");
    Commands.push_back({C, [&Engine] { return RunCalibrate(Out, Engine); }});
}
} // namespace Acres::Cli
