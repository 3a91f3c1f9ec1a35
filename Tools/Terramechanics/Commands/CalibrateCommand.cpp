// calibrate: the soil-weather study of Calibration/Tractor. The game path (the headless host on a field of the
// ACRE map, F21 by default, with the farm runtime) against the test stand (VehicleBench, with its rut map) on the
// same field in up to six soil states, at a list of drawbar pulls, with the Brixius prediction; writes the report
// (its text from its numbers), the CSV with what made it, and the plots (gnuplot). Exit 1 when the criterion fails.
#include "AcreMap.h"
#include "Commands.h"
#include "DriveHost.h"
#include "OutputFile.h"
#include "Plot.h"
#include "ToolConfig.h"
#include "VehicleBench.h"
#include "Version.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

#include <filesystem>
#include <fmt/core.h>
#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ranges.h>

namespace Acres::Cli
{
namespace
{
/// What the study runs: the vehicle and its configuration, the field, the soil states, the pulls (spec,
/// "Verification": the game against the test stand on one field in six soil states).
struct FCalibrateArgs
{
    std::string Vehicle = "maxxum";
    std::string Field = "F21";
    std::vector<std::string> States = {"dry", "field_capacity", "wet", "saturated", "tilled", "compacted"};
    std::vector<double> PullsKn = {4.0, 8.0, 12.0, 16.0};
    double TablePullKn = 12.0;
    int Gear = 3;
    double RunS = 25.0;            ///< [s] each pass; the pull ramps up over the first 2 s
    double AverageS = 13.0;        ///< [s] the means are taken over the last AverageS of a pass
    int EarlierPasses = 3;         ///< passes in the same track before the measured one (state "compacted")
    double EarlierPullKn = 20.0;   ///< [kN] their pull
    std::vector<double> LoadsKn = {17.12, 25.0, 32.0, 35.0}; ///< the open question: rear tyre loads
    std::vector<double> Ratios = {0.25, 0.35};                ///< ... at these net traction ratios
    double CriterionPp = 0.3;      ///< spec: the rear slips agree to 0.3 percentage points
    std::string Out = "Calibration/Tractor";
    std::string Csv;               ///< also the results CSV here (--csv)
    std::string PlotPath;          ///< also the game-against-stand chart here (--plot)
    bool bJson = false;
    bool bEarlierGiven = false;    ///< --earlier-passes or --earlier-pull-kn given
    bool bGearGiven = false;       ///< --gear given
};

struct FState
{
    std::string Id, Description;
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

// The soil states of the study, for a class at its firm density.
std::optional<FState> NamedState(const std::string& Id, const FSoilClass& C, const FCalibrateArgs& A)
{
    const double Rf = C.FirmDensityKgM3;
    if (Id == "dry")
        return FState{Id, "wilting point (1500 kPa), firm", WiltingTheta(C), false, 0};
    if (Id == "field_capacity")
        return FState{Id, "field capacity (33 kPa), firm", FieldCapacityTheta(C), false, 0};
    if (Id == "wet")
        return FState{Id, "S_e 0.85, firm", ThetaAtSaturation(C, 0.85, Rf), false, 0};
    if (Id == "saturated")
        return FState{Id, "S_e 1.0, firm", ThetaAtSaturation(C, 1.0, Rf), false, 0};
    if (Id == "tilled")
        return FState{Id, "field capacity water, loose density (tilled lanes)", FieldCapacityTheta(C), true, 0};
    if (Id == "compacted")
        return FState{Id,
                      fmt::format("field capacity, {} earlier passes at {:g} kN in the same track", A.EarlierPasses,
                                  A.EarlierPullKn),
                      FieldCapacityTheta(C), false, A.EarlierPasses};
    return std::nullopt;
}
constexpr const char* StateIds = "dry, field_capacity, wet, saturated, tilled, compacted";

// "F21" -> row 2, column 1 (fields F11 .. F66 of the ACRE map).
AcreMap::FBox ParseField(const std::string& Field)
{
    if (Field.size() != 3 || Field[0] != 'F' || Field[1] < '1' || Field[1] > '6' || Field[2] < '1' || Field[2] > '6')
        throw FUsageError(fmt::format("--field {}: must be a field of the ACRE map, F11 .. F66", Field));
    return AcreMap::FieldBox(Field[1] - '0', Field[2] - '0');
}

// The vehicle's net traction ratio by Brixius at a rear slip, for axle loads and a cone index.
double BrixiusVehicleRatio(const FVehicleParameters& V, double Ci, double FrontLoad, double RearLoad, double Slip)
{
    const double FrontSlip = 1.0 - (1.0 - Slip) / (1.0 + V.Driveline.FrontDriveLead);
    return (FrontLoad * BrixiusTraction(Ci, V.Front.Tyre, 0.5 * FrontLoad, FrontSlip).NetTractionRatio +
            RearLoad * BrixiusTraction(Ci, V.Rear.Tyre, 0.5 * RearLoad, Slip).NetTractionRatio) / V.WeightN();
}

// The slip where an increasing function of the slip reaches a value (bisection on 0 .. 0.9); nullopt when even
// 0.9 does not reach it.
template <typename TF>
std::optional<double> SlipFor(const TF& F, double Target)
{
    double Lo = 0.0, Hi = 0.9;
    if (!(F(Hi) >= Target))
        return std::nullopt;
    for (int I = 0; I < 60; ++I)
    {
        const double Mid = 0.5 * (Lo + Hi);
        (F(Mid) < Target ? Lo : Hi) = Mid;
    }
    return 0.5 * (Lo + Hi);
}

// The game host along one lane of the field at a pull; the means of the last AverageS.
FResult RunGame(const FVehicleConfig& Config, const FMapFiles& Map, FAcresFarmRuntime& Farm, const AcreMap::FBox& Box,
                double LaneY, double PullN, const FCalibrateArgs& A, double DurationS)
{
    Host::FRoute Route;
    Route.Points = {{Box.MinX + 20.0, LaneY}, {Box.MaxX - 20.0, LaneY}};
    Route.Gear = A.Gear;
    Route.SpeedMS = 10.0; // full throttle: the governor sets the speed
    Host::FDriveHost H(Config, Map, &Farm, Host::FHostOptions{}, Route.Points[0].X, LaneY, 0.0);
    const Host::FDriveSetup Driver = Host::MakeDriveSetup(Config, Route);
    FRouteFollowerState Follow;
    FResult R;
    int N = 0;
    while (H.TimeS < DurationS)
    {
        const FRouteFollowerOutput D = Host::UpdateDriver(Driver, H, Follow);
        H.Step(D.Controls, D.SteerRad, PullN * std::min(1.0, H.TimeS / 2.0));
        if (H.TimeS < DurationS - A.AverageS)
            continue;
        ++N;
        R.SpeedMS += H.U;
        R.Add(H.Runtime().StepOutput());
    }
    R.Divide(std::max(1, N));
    R.SpeedMS /= std::max(1, N);
    return R;
}

void CheckArgs(const FCalibrateArgs& A)
{
    if (A.PullsKn.empty() || A.States.empty())
        throw FUsageError("calibrate: --pulls-kn and --states need at least one value each");
    for (double P : A.PullsKn)
        if (!std::isfinite(P) || P <= 0.0 || P > 200.0)
            throw FUsageError(fmt::format("--pulls-kn {}: each pull must be in (0, 200] kN", P));
    if (std::find(A.PullsKn.begin(), A.PullsKn.end(), A.TablePullKn) == A.PullsKn.end())
        throw FUsageError(fmt::format("--table-pull-kn {:g}: must be one of --pulls-kn", A.TablePullKn));
    if (A.Gear < 1 || A.Gear > 16)
        throw FUsageError(fmt::format("--gear {}: must be 1 .. 16", A.Gear));
    if (!std::isfinite(A.RunS) || A.RunS < 5.0 || A.RunS > 600.0)
        throw FUsageError(fmt::format("--run-s {}: must be 5 .. 600 s", A.RunS));
    if (!std::isfinite(A.AverageS) || A.AverageS < 1.0 || A.AverageS > A.RunS - 3.0)
        throw FUsageError(fmt::format("--average-s {}: must be 1 s .. --run-s - 3 s (the pull ramps over 2 s)",
                                      A.AverageS));
    if (A.EarlierPasses < 0 || A.EarlierPasses > 20)
        throw FUsageError(fmt::format("--earlier-passes {}: must be 0 .. 20", A.EarlierPasses));
    if (!std::isfinite(A.EarlierPullKn) || A.EarlierPullKn < 0.0 || A.EarlierPullKn > 200.0)
        throw FUsageError(fmt::format("--earlier-pull-kn {}: must be 0 .. 200 kN", A.EarlierPullKn));
    for (double L : A.LoadsKn)
        if (!std::isfinite(L) || L <= 0.0 || L > 200.0)
            throw FUsageError(fmt::format("--loads-kn {}: each load must be in (0, 200] kN", L));
    for (double R : A.Ratios)
        if (!std::isfinite(R) || R <= 0.0 || R >= 0.9)
            throw FUsageError(fmt::format("--ratios {}: each net traction ratio must be in (0, 0.9)", R));
    if (!std::isfinite(A.CriterionPp) || A.CriterionPp <= 0.0 || A.CriterionPp > 100.0)
        throw FUsageError(fmt::format("--criterion-pp {}: must be in (0, 100] percentage points", A.CriterionPp));
    if (!A.PlotPath.empty())
        if (const auto Why = Tools::CheckPlotPath(A.PlotPath))
            throw FUsageError("--plot " + A.PlotPath + ": " + *Why);
}

std::string Percent(std::optional<double> Slip) { return Slip ? fmt::format("{:.2f}", 100 * *Slip) : "over 90"; }

int RunCalibrate(const FCalibrateArgs& A, const FEngineOptions& Engine)
{
    CheckArgs(A);
    const FVehicleConfig Config = Tools::LoadToolVehicle(A.Vehicle, Engine.VehicleConfig);
    if (!Config.Soil.bHasClass)
        throw FUsageError("calibrate compares the soil-library model with the stand: the configuration has no "
                          "soil.class (the legacy soil model)");
    if (A.bGearGiven && Config.Vehicle.Driveline.Kind != EDrivelineKind::Powershift)
        throw FUsageError(fmt::format("--gear {}: the {} has a CVT and no gears (leave --gear out)", A.Gear, A.Vehicle));
    std::vector<std::string> Errors;
    const std::shared_ptr<const FMapFiles> Loaded = Tools::LoadMapFilesOnce(Tools::ContentPath("Content/Simulation/ACRE"), Errors);
    if (!Loaded)
        throw Tools::FConfigError(Errors.empty() ? "map" : Errors.front());
    const FMapFiles& Map = *Loaded;
    const AcreMap::FBox Box = ParseField(A.Field);
    const size_t Lanes = A.States.size() * A.PullsKn.size();
    if (40.0 + 6.0 * static_cast<double>(Lanes) > Box.MaxY - Box.MinY)
        throw FUsageError(fmt::format("calibrate: {} states x {} pulls need {} lanes 6 m apart; the field holds {}",
                                      A.States.size(), A.PullsKn.size(), Lanes,
                                      static_cast<int>((Box.MaxY - Box.MinY - 40.0) / 6.0)));
    // The class of the field: the mapped soil unit at its centre, or the engine options (spec, SoilLibraryClassAt).
    FSoilSelectionContext Soil;
    Soil.Soil = &Config.Soil;
    Soil.Map = &Map.Polygons;
    Soil.Units = &Map.SoilUnits;
    Soil.OptionClass = Engine.VehicleSoilClass;
    if (!Engine.VehicleSoilTexture.empty())
    {
        Soil.OptionTexture = ParseSoilTexture(Engine.VehicleSoilTexture);
        if (!Soil.OptionTexture)
            throw FUsageError("-VehicleSoilTexture=" + Engine.VehicleSoilTexture + ": valid: fine, medium, coarse");
    }
    if (!Soil.OptionClass.empty() && Soil.OptionClass != "auto" && !FindSoilClass(Soil.OptionClass))
        throw FUsageError(fmt::format("-VehicleSoilClass={}: valid: auto, {}", Soil.OptionClass, SoilClassIdList()));
    const FSoilClassAt At = SoilLibraryClassAt(Soil, 0.5 * (Box.MinX + Box.MaxX), 0.5 * (Box.MinY + Box.MaxY));
    const FSoilClass& Cls = *At.Class;
    if (std::find(A.States.begin(), A.States.end(), "compacted") == A.States.end() && A.bEarlierGiven)
        throw FUsageError("--earlier-passes / --earlier-pull-kn without the state compacted in --states: the earlier "
                          "passes are run only before the compacted state's pass");
    std::vector<FState> States;
    for (const std::string& Id : A.States)
    {
        const std::optional<FState> S = NamedState(Id, Cls, A);
        if (!S)
            throw FUsageError(fmt::format("--states {}: valid states: {}", Id, StateIds));
        States.push_back(*S);
    }
    const std::string OutDir = A.Out;
    if (const auto Why = Tools::CheckPlotPath(OutDir + "/x.png")) // before the long run, not after it
        throw FUsageError("--out " + OutDir + ": " + *Why);
    std::filesystem::create_directories(OutDir);
    for (const std::string& Path : {A.Csv, A.PlotPath}) // the folders of --csv and --plot, as the other commands do
        if (const std::filesystem::path Dir = std::filesystem::path(Path).parent_path(); !Path.empty() && !Dir.empty())
            std::filesystem::create_directories(Dir);
    const FVehicleParameters& V = Config.Vehicle;
    const double WeightN = V.WeightN();
    const std::string ConfigName = Tools::ToolVehicleFile(A.Vehicle, Engine.VehicleConfig); // the file read

    std::vector<FRow> Rows;
    struct FStateInfo { double Se, Density, Ci, Rut; };
    std::vector<FStateInfo> Info;
    int Lane = 0;
    const auto Start = std::chrono::steady_clock::now();
    for (const FState& S : States)
    {
        FAcresFarmRuntime Farm;
        std::string Error;
        if (!Host::MakeFarm(Config, Map, Soil, Farm, Error))
            throw std::runtime_error(Error);
        Farm.SetTheta(Box.MinX, Box.MinY, Box.MaxX, Box.MaxY, S.Theta);
        FStateInfo Si{};
        for (double PullKn : A.PullsKn)
        {
            const double Pull = PullKn * 1e3;
            const double LaneY = Box.MinY + 20.0 + 6.0 * Lane++;
            if (S.bTilled)
                Farm.Till(0.5 * (Box.MinX + Box.MaxX), LaneY, 0.0, 5.0, Box.MaxX - Box.MinX);
            for (int P = 0; P < S.Passes; ++P)
                RunGame(Config, Map, Farm, Box, LaneY, A.EarlierPullKn * 1e3, A, A.RunS + 5.0);
            // The rut before the measured pass, under the right-hand track where the measurement runs.
            const double Rut = Farm.Ruts().DepthAt(Box.MinX + 60.0, LaneY - 0.5 * V.Rear.TrackM);
            FRow R;
            R.State = S.Id;
            R.PullN = Pull;
            R.Game = RunGame(Config, Map, Farm, Box, LaneY, Pull, A, A.RunS);
            // The stand: the same soil, the same rut of earlier passes, its own rut map for the multipass.
            Bench::FSoilCondition C = *Bench::NamedCondition(Cls, S.bTilled ? "tilled" : "firm", S.Theta);
            Bench::FBenchOptions O;
            O.bRuts = true;
            O.InitialRutM = Rut;
            const Bench::FSetPullResult B = Bench::RunSetPull(Config, C, Pull, A.Gear, O, A.RunS);
            static_cast<Bench::FWheelSums&>(R.Stand) = B;
            R.Stand.SpeedMS = B.SpeedMS;
            const FSoilState U = C.Undisturbed();
            R.BrixiusSlip = SlipFor([&](double Sl) {
                return BrixiusVehicleRatio(V, U.ConeIndexPa, B.FrontLoadN, B.RearLoadN, Sl);
            }, Pull / WeightN).value_or(0.9);
            Rows.push_back(R);
            Si = {U.EffectiveSaturation, U.DensityKgM3, U.ConeIndexPa, Rut};
            // Progress: runs done, the time per run so far, the time left.
            const double Elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - Start).count();
            const size_t Done = Rows.size();
            fmt::print(stderr, "calibrate: {}/{} runs ({} at {:g} kN), {:.1f} s, about {:.0f} s left\n", Done, Lanes,
                       S.Id, PullKn, Elapsed, Elapsed / static_cast<double>(Done) * static_cast<double>(Lanes - Done));
        }
        Info.push_back(Si);
    }
    double MaxDiff = 0.0;
    for (const FRow& R : Rows)
        MaxDiff = std::max(MaxDiff, std::abs(R.Game.RearSlip - R.Stand.RearSlip));
    const bool bPass = 100.0 * MaxDiff <= A.CriterionPp;
    // CSV: '#' lines first (what made it), then one row per run.
    const std::string Meta = Tools::CsvPreamble() + fmt::format("# vehicle: {}, config: {}\n# field: {}, class: {}\n",
                                                                V.Name, ConfigName, A.Field, Cls.Id);
    {
        std::string Text = Meta;
        Text += "state,pull_n,game_rear_slip,stand_rear_slip,game_front_slip,stand_front_slip,game_rear_sinkage_m,"
                "stand_rear_sinkage_m,game_rolling_resistance_n,stand_rolling_resistance_n,game_rear_load_n,"
                "stand_rear_load_n,net_traction_ratio,brixius_rear_slip\n";
        for (const FRow& R : Rows)
            Text += fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.1f},{:.1f},{:.1f},{:.1f},{:.4f},{:.6f}\n",
                                R.State, R.PullN, R.Game.RearSlip, R.Stand.RearSlip, R.Game.FrontSlip,
                                R.Stand.FrontSlip, R.Game.RearSinkageM, R.Stand.RearSinkageM,
                                R.Game.RollingResistanceN, R.Stand.RollingResistanceN, R.Game.RearLoadN,
                                R.Stand.RearLoadN, R.PullN / WeightN, R.BrixiusSlip);
        // The report links the file in --out by its name; --csv writes the same rows where the user asks.
        for (const std::string& Path : {OutDir + "/soil_weather_results.csv", A.Csv})
        {
            if (Path.empty())
                continue;
            auto Csv = Tools::OutputFile(Path);
            Csv.print("{}", Text);
            Csv.close(); // a failed write is an error (exit 1), not an abort
        }
    }
    // Plots: slip against pull, game and stand; model and Brixius.
    const std::string Dat = OutDir + "/soil_weather_slips.dat";
    Tools::FPlotText D;
    {
        for (size_t S = 0; S < States.size(); ++S)
        {
            D.print("# {}\n# pull_kn game_slip_pct stand_slip_pct brixius_slip_pct\n", States[S].Id);
            for (const FRow& R : Rows)
                if (R.State == States[S].Id)
                    D.print("{} {} {} {}\n", R.PullN / 1e3, 100 * R.Game.RearSlip, 100 * R.Stand.RearSlip,
                            100 * R.BrixiusSlip);
            D.print("\n\n");
        }
    }
    const double MaxPullKn = *std::max_element(A.PullsKn.begin(), A.PullsKn.end());
    auto MakePlot = [&](const std::string& Png, const std::string& Title, int ColumnA, const char* NameA, int ColumnB,
                        const char* NameB) {
        Tools::FPlot P;
        P.Title = Title;
        P.XLabel = "drawbar pull [kN]";
        P.YLabel = "rear wheel slip [%]";
        P.DataText = D.Text;
        P.DataPath = Dat; // kept once per plot, atomically (the same contents)
        for (size_t S = 0; S < States.size(); ++S)
        {
            const std::string Colour = std::to_string(S + 1);
            for (const bool bFirst : {true, false})
            {
                Tools::FPlotSeries Line;
                Line.Title = States[S].Id + ": " + (bFirst ? NameA : NameB);
                Line.YColumn = bFirst ? ColumnA : ColumnB;
                Line.Style = (bFirst ? "linespoints lw 2 pt 7 lc " : "linespoints lw 2 pt 6 dt 2 lc ") + Colour;
                Line.Index = static_cast<int>(S);
                P.Series.push_back(Line);
            }
        }
        P.Extra = fmt::format("set key outside right\nset xrange [0:{:g}]", 1.15 * MaxPullKn);
        P.WidthPx = 1200;
        P.HeightPx = 650;
        std::string Error;
        if (!Tools::RenderPlot(P, Png, Error))
            throw std::runtime_error(Error);
    };
    const std::string Where = fmt::format("{} ({}), {}", A.Field, Cls.Id, V.Name);
    MakePlot(OutDir + "/slip_vs_pull_game_stand.png", Where + ": rear slip, game path against the test stand", 2,
             "game", 3, "stand");
    MakePlot(OutDir + "/slip_vs_pull_model_brixius.png", Where + ": rear slip, model (stand) against Brixius", 3,
             "model", 4, "Brixius");
    if (!A.PlotPath.empty()) // the study's criterion chart, where the user asks
        MakePlot(A.PlotPath, Where + ": rear slip, game path against the test stand", 2, "game", 3, "stand");

    // The open question: one rear tyre at rising loads on the field at field capacity, the slip for a net
    // traction ratio, model against Brixius.
    struct FLoadRow { double LoadN, Target; std::optional<double> Model, Brixius; double Bn, GripRatio; };
    std::vector<FLoadRow> LoadRows;
    const FSoilState Fc = SoilStateAt(Cls, FieldCapacityTheta(Cls), Cls.FirmDensityKgM3);
    const FTyreParams& T = V.Rear.Tyre;
    for (double LoadKn : A.LoadsKn)
        for (double Target : A.Ratios)
        {
            const double Load = LoadKn * 1e3;
            const std::optional<double> Model = SlipFor([&](double Sl) {
                const FTyreContact Ct = TyreOnSoil(Fc, T, Load, Sl, 0.0, Config.MaxSinkageM());
                return (JanosiForce(Ct.ShearCapacityN, Sl, Ct.ContactLengthM, Ct.ShearModulusM) - Ct.ResistanceN() -
                        RollingResistanceTorqueNm(TyreDeflection(T, Load).RollingCoefficient, Load, T.RadiusM) /
                            T.RadiusM) / Load;
            }, Target);
            const std::optional<double> Brix = SlipFor(
                [&](double Sl) { return BrixiusTraction(Fc.ConeIndexPa, T, Load, Sl).NetTractionRatio; }, Target);
            LoadRows.push_back({Load, Target, Model, Brix, BrixiusTraction(Fc.ConeIndexPa, T, Load, 0.1).MobilityNumber,
                                TyreOnSoil(Fc, T, Load, 0.0, 0.0, Config.MaxSinkageM()).GripRatio});
        }
    auto RatioOf = [](const FLoadRow& L) -> std::optional<double> {
        if (!L.Model || !L.Brixius || *L.Brixius <= 0.0)
            return std::nullopt;
        return *L.Model / *L.Brixius;
    };

    // The report: every sentence is written from the numbers above it.
    auto Md = Tools::OutputFile(OutDir + "/soil_weather_results.md");
    Md.print("# Soil and weather on {}: the game path against the test stand\n\n", A.Field);
    Md.print("Produced by `{}` ({}); do not edit by hand. Vehicle {} from {}; rear tyre b {:.3f} m, r {:.4f} m, "
             "{:.0f} kPa.\n\n", Tools::CommandLine(), Tools::VersionLine(), V.Name, ConfigName, T.WidthM, T.RadiusM,
             T.InflationPa / 1e3);
    Md.print("## Question\n\nDoes the game path (the headless host doing what the pawn does, on field {} of the ACRE map "
             "with the farm runtime) give the slip of the test stand (VehicleBench) on the same field, in the soil "
             "states below? The criterion is that the rear slips of the two agree to {:g} percentage points (the spec: "
             "0.3). And how does the model's slip compare with the Brixius equations?\n\n", A.Field, A.CriterionPp);
    Md.print("## Method\n\nThe {} in gear {} at full throttle pulls a drawbar force (ramped over 2 s) along a straight "
             "lane of {} ({}, the class of the field's soil unit{}); the values are means of the last {:g} s of a {:g} s "
             "run. The game path uses the farm (water content set for the field, ruts, tillage); the stand uses the "
             "same soil condition and its own rut map, so that on both the rear wheels run in the front ruts, and the "
             "rut of earlier passes where there were any. Each pull runs on a fresh lane. Brixius (ASABE D497.7) gives "
             "the rear slip at which the vehicle's net traction ratio, with the stand's axle loads and the field's cone "
             "index, equals pull / weight (front slip by the {:.0f} % lead).\n\n",
             V.Name, A.Gear, A.Field, Cls.Id, Engine.VehicleSoilClass.empty() && Engine.VehicleSoilTexture.empty()
                                                  ? "" : ", or of the engine option",
             A.AverageS, A.RunS, 100 * V.Driveline.FrontDriveLead);
    Md.print("## Soil states\n\n| State | Description | theta [m3/m3] | S_e | density [Mg/m3] | cone index [MPa] | "
             "rut of earlier passes [cm] |\n|---|---|---|---|---|---|---|\n");
    for (size_t S = 0; S < States.size(); ++S)
        Md.print("| {} | {} | {:.4f} | {:.3f} | {:.3f} | {:.2f} | {:.2f} |\n", States[S].Id, States[S].Description,
                 States[S].Theta, Info[S].Se, Info[S].Density / 1000.0, Info[S].Ci / 1e6, Info[S].Rut * 100.0);
    Md.print("\n## Results at a pull of {:g} kN (net traction ratio {:.3f})\n\n", A.TablePullKn,
             A.TablePullKn * 1e3 / WeightN);
    Md.print("| State | rear slip game [%] | rear slip stand [%] | difference [pp] | front slip game / stand [%] | rear "
             "sinkage game / stand [cm] | rolling resistance game / stand [N] | Brixius rear slip [%] | model / Brixius "
             "|\n|---|---|---|---|---|---|---|---|---|\n");
    for (const FRow& R : Rows)
        if (R.PullN == A.TablePullKn * 1e3)
            Md.print("| {} | {:.2f} | {:.2f} | {:+.2f} | {:.2f} / {:.2f} | {:.2f} / {:.2f} | {:.0f} / {:.0f} | {:.2f} | "
                     "{:.2f} |\n", R.State, 100 * R.Game.RearSlip, 100 * R.Stand.RearSlip,
                     100 * (R.Game.RearSlip - R.Stand.RearSlip), 100 * R.Game.FrontSlip, 100 * R.Stand.FrontSlip,
                     100 * R.Game.RearSinkageM, 100 * R.Stand.RearSinkageM, R.Game.RollingResistanceN,
                     R.Stand.RollingResistanceN, 100 * R.BrixiusSlip,
                     R.BrixiusSlip > 0.0 ? R.Stand.RearSlip / R.BrixiusSlip : 0.0);
    Md.print("\nOver all {} runs ({} state(s), pulls of {} kN) the largest difference of the rear slip between the game "
             "path and the stand is **{:.3f} percentage points**: {} the criterion of {:g} pp, so the study **{}**. "
             "Every run: `soil_weather_results.csv`.\n\n", Rows.size(), States.size(),
             fmt::join(A.PullsKn, ", "), 100 * MaxDiff, bPass ? "within" : "outside", A.CriterionPp,
             bPass ? "passes" : "fails");
    Md.print("![rear slip against pull, game and stand](slip_vs_pull_game_stand.png)\n\n");
    Md.print("![rear slip against pull, model and Brixius](slip_vs_pull_model_brixius.png)\n\n");

    Md.print("## The open question: the model's slip against Brixius at high rear loads\n\n"
             "The spec notes that the model gives about half the slip of the Brixius equations at rear tyre loads of "
             "32 to 35 kN. One rear tyre on {} at field capacity, steady state, the slip for a net traction ratio (the "
             "model's net traction includes the rolling resistance as a force, as Brixius' motion resistance does):\n\n"
             "| rear tyre load [kN] | net traction ratio | model slip [%] | Brixius slip [%] | model / Brixius | B_n | "
             "H / N |\n|---|---|---|---|---|---|---|\n", A.Field);
    for (const FLoadRow& L : LoadRows)
    {
        const std::optional<double> R = RatioOf(L);
        Md.print("| {:.2f} | {:.2f} | {} | {} | {} | {:.0f} | {:.2f} |\n", L.LoadN / 1e3, L.Target, Percent(L.Model),
                 Percent(L.Brixius), R ? fmt::format("{:.2f}", *R) : "-", L.Bn, L.GripRatio);
    }
    // The sentences: the lowest load, the loads of 32 to 35 kN (or the highest load given), the trend.
    const FLoadRow& Low = *std::min_element(LoadRows.begin(), LoadRows.end(),
                                            [](const FLoadRow& X, const FLoadRow& Y) { return X.LoadN < Y.LoadN; });
    const FLoadRow& High = *std::max_element(LoadRows.begin(), LoadRows.end(),
                                             [](const FLoadRow& X, const FLoadRow& Y) { return X.LoadN < Y.LoadN; });
    std::vector<double> HighRatios;
    for (const FLoadRow& L : LoadRows)
        if (const std::optional<double> R = RatioOf(L); R && L.LoadN >= 32e3 - 1.0 && L.LoadN <= 35e3 + 1.0)
            HighRatios.push_back(*R);
    const bool bSpecLoads = !HighRatios.empty();
    if (!bSpecLoads)
        for (const FLoadRow& L : LoadRows)
            if (const std::optional<double> R = RatioOf(L); R && L.LoadN == High.LoadN)
                HighRatios.push_back(*R);
    Md.print("\n");
    if (const std::optional<double> R0 = RatioOf(Low))
        Md.print("At {:.1f} kN the model's slip is {:.2f} of Brixius' slip ({}). ", Low.LoadN / 1e3, *R0,
                 std::abs(*R0 - 1.0) <= 0.05 ? "they agree within 5 %" : "they differ by more than 5 %");
    if (!HighRatios.empty())
    {
        const double Lo = *std::min_element(HighRatios.begin(), HighRatios.end());
        const double Hi = *std::max_element(HighRatios.begin(), HighRatios.end());
        const bool bHalf = Lo >= 0.4 && Hi <= 0.6;
        Md.print("At {} the model's slip is {:.2f} to {:.2f} of Brixius' slip: {}. ",
                 bSpecLoads ? "32 to 35 kN" : fmt::format("{:.1f} kN (no load of 32 to 35 kN was given)", High.LoadN / 1e3),
                 Lo, Hi, bHalf ? "about half, as the spec says" : "not the half that the spec notes");
    }
    Md.print("Brixius' mobility number B_n = CI b d / W (1 + 5 delta/h) / (1 + 3 b/d) goes from {:.0f} at {:.1f} kN to "
             "{:.0f} at {:.1f} kN, where 1 - exp(-0.1 B_n) is {:.3f}. The model's grip ratio H / N goes from {:.2f} to "
             "{:.2f}; its contact grows with the load (the flat length l_f = N / (b p_g)), and the Janosi-Hanamoto force "
             "H (1 - exp(-s l / 2K)) reaches a given share of its capacity at a lower slip on a longer contact. Which "
             "is right needs field data with measured slip at such loads.\n\n",
             Low.Bn, Low.LoadN / 1e3, High.Bn, High.LoadN / 1e3, 1.0 - std::exp(-0.1 * High.Bn), Low.GripRatio,
             High.GripRatio);
    Md.print("## Where the two paths differ\n\nThe stand is planar (no yaw, no steering) and its soil is uniform; the game "
             "path reads the farm's water blend, the map's soil unit and the ruts of the farm, steers along the lane and "
             "integrates yaw and lateral motion. Both call the same StepWheels, soil states, rut rule and standstill "
             "hold; the remaining difference is the chassis.\n");
    Md.close();

    if (A.bJson)
    {
        nlohmann::json J{{"field", A.Field}, {"class", Cls.Id}, {"vehicle", V.Name}, {"config", ConfigName},
                         {"max_rear_slip_difference_pp", 100 * MaxDiff}, {"criterion_pp", A.CriterionPp},
                         {"pass", bPass}, {"out", OutDir}};
        for (const FRow& R : Rows)
            J["runs"].push_back({{"state", R.State}, {"pull_n", R.PullN}, {"game_rear_slip", R.Game.RearSlip},
                                 {"stand_rear_slip", R.Stand.RearSlip}, {"brixius_rear_slip", R.BrixiusSlip}});
        fmt::print("{}\n", J.dump(2));
    }
    else
        fmt::print("wrote {}/soil_weather_results.md, .csv and two plots; max rear slip difference {:.3f} pp ({} {:g} "
                   "pp)\n", OutDir, 100 * MaxDiff, bPass ? "within" : "OUTSIDE", A.CriterionPp);
    if (!bPass)
    {
        fmt::print(stderr, "calibrate: the rear slips of the game path and the stand differ by {:.3f} pp, more than "
                           "the criterion of {:g} pp\n", 100 * MaxDiff, A.CriterionPp);
        return 1;
    }
    return 0;
}
} // namespace

void AddCalibrateCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    static FCalibrateArgs A;
    A = FCalibrateArgs{}; // afresh at each parse (the tests run the tool in-process)
    CLI::App* C = App.add_subcommand("calibrate", "the soil-weather study: game path against the test stand on a field");
    C->add_option("--vehicle", A.Vehicle, "maxxum or polaris (maxxum)");
    C->add_option("--field", A.Field, "the ACRE field, F11 .. F66 (F21); its soil unit gives the class");
    C->add_option("--states", A.States, "soil states, comma list of dry, field_capacity, wet, saturated, tilled, "
                                        "compacted (all six)")->delimiter(',');
    C->add_option("--pulls-kn", A.PullsKn, "drawbar pulls [kN], comma list (4,8,12,16)")->delimiter(',');
    CLI::Option* TablePull = C->add_option("--table-pull-kn", A.TablePullKn,
                                           "the pull of the report's table [kN], one of --pulls-kn (the one nearest 12)");
    C->add_option("--gear", A.Gear, "gear (3)");
    C->add_option("--run-s", A.RunS, "duration of each pass [s] (25)");
    C->add_option("--average-s", A.AverageS, "the means are over the last this many seconds (13)");
    C->add_option("--earlier-passes", A.EarlierPasses, "passes before the measured one, state compacted (3)");
    C->add_option("--earlier-pull-kn", A.EarlierPullKn, "their drawbar pull [kN] (20)");
    C->add_option("--loads-kn", A.LoadsKn, "rear tyre loads of the open question [kN] (17.12,25,32,35)")->delimiter(',');
    C->add_option("--ratios", A.Ratios, "net traction ratios of the open question (0.25,0.35)")->delimiter(',');
    C->add_option("--criterion-pp", A.CriterionPp, "largest rear slip difference that passes [pp] (0.3); exit 1 above");
    C->add_option("--out", A.Out, "output folder: report, CSV and plots (Calibration/Tractor)");
    C->add_flag("--json", A.bJson, "print a JSON summary instead of the line");
    C->add_option("--csv", A.Csv, "also write the results CSV (OUT/soil_weather_results.csv) to this file");
    C->add_option("--plot", A.PlotPath, "also draw the game-against-stand chart (OUT/slip_vs_pull_game_stand.png) here");
    Commands.push_back({C, [C, &Engine, TablePull] {
                            // Not given: the pull of the list nearest 12 kN (the default list has 12 itself).
                            FCalibrateArgs Run = A;
                            Run.bEarlierGiven = C->count("--earlier-passes") + C->count("--earlier-pull-kn") > 0;
                            Run.bGearGiven = C->count("--gear") > 0;
                            if (TablePull->count() == 0 && !Run.PullsKn.empty())
                                Run.TablePullKn = *std::min_element(Run.PullsKn.begin(), Run.PullsKn.end(),
                                                                    [](double X, double Y) {
                                                                        return std::abs(X - 12.0) < std::abs(Y - 12.0);
                                                                    });
                            return RunCalibrate(Run, Engine);
                        },
                        {VehicleConfigUse(), "the soil class of the field instead of its soil unit", "",
                         "the class of the texture group fine, medium or coarse for the field"}});
}
} // namespace Acres::Cli
