// drive: the headless game host on the ACRE map with the farm runtime; writes the session log and the rut map.
#include "AcreMap.h"
#include "AcresRouteFollower.h"
#include "AcresSessionLog.h"
#include "BulletHost.h"
#include "Commands.h"
#include "DriveHost.h"
#include "FarmMapPlot.h"
#include "OptionChecks.h"
#include "OutputFile.h"
#include "Plot.h"
#include "ToolConfig.h"
#include "VehicleBench.h"

#include <cmath>
#include <filesystem>
#include <fmt/core.h>
#include <fmt/os.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace Acres::Cli
{
namespace
{
struct FDriveArgs
{
    std::string Vehicle = "maxxum", RouteFile, Scenario, Surface, FarmState, SaveFarmState, Log, RutMap;
    std::string Step = "fast";
    std::string EngineName = "headless", Terrain; ///< --engine headless|bullet, --terrain (bullet only)
    std::string Map = "Content/Simulation/ACRE";
    double MaxTimeS = 600.0, SpeedMS = 2.0, RainMmH = 0.0;
    std::string Gear = "config";            ///< N, auto, or config (driveline.gear when it holds the speed)
    bool bNoFarm = false;
    std::string Dt = "1/120", Condition, FarmMap, FarmMapPlot;
    std::optional<double> Theta;
    double RainBeforeH = 0.0, RainBeforeMmH = 5.0, DrawbarN = 0.0, TillWidthM = 0.0, LogHz = 10.0, RutScaleCm = 5.0;
    bool bTill = false, bNoLog = false, bNoRutMap = false, bJson = false;
    bool bLogHzGiven = false, bRutScaleGiven = false, bVehicleGiven = false;
    std::vector<std::string> FieldPresets, FieldCustomSoils; ///< FIELD=VALUE: the menu's settings of a field
};

// --field-texture-preset FIELD=CLASS and --field-custom-soil FIELD=WILTING_THETA: the menu's rows of
// SoilLibraryClassAt from the command line, over the block fields of the configuration (a field set here replaces
// that field's setting there).
void ApplyFieldOptions(const FDriveArgs& A, FFieldSoilSettings& Out)
{
    auto Split = [](const std::string& Option, const std::string& Text) {
        const size_t Eq = Text.find('=');
        if (Eq == std::string::npos || Eq == 0 || Eq + 1 == Text.size())
            throw FUsageError(fmt::format("{} {}: must be FIELD=VALUE (e.g. F21=clay)", Option, Text));
        return std::pair{Text.substr(0, Eq), Text.substr(Eq + 1)};
    };
    FFieldSoilSettings Given;
    for (const std::string& T : A.FieldPresets)
    {
        const auto [Field, Value] = Split("--field-texture-preset", T);
        Given[Field].PresetClassId = Value;
    }
    for (const std::string& T : A.FieldCustomSoils)
    {
        const auto [Field, Value] = Split("--field-custom-soil", T);
        char* End = nullptr;
        const double V = std::strtod(Value.c_str(), &End);
        if (End == Value.c_str() || *End != '\0')
            throw FUsageError(fmt::format("--field-custom-soil {}: the wilting point must be a number in 0 .. {} m^3/m^3",
                                          T, MaxCustomWiltingTheta));
        Given[Field].CustomWiltingTheta = V;
    }
    for (const auto& [Field, S] : Given)
    {
        if (const std::string Problem = CheckFieldSoilSetting(S); !Problem.empty())
            throw FUsageError("field " + Field + " (--field-texture-preset / --field-custom-soil): " + Problem);
        Out[Field] = S;
    }
}

// The map's extent: the polygons' (or the survey grid's) [m].
Tools::FMapBox MapExtent(const FMapFiles& Map)
{
    Tools::FMapBox B;
    if (Map.bHasPolygons)
        for (const FSurfacePolygon& P : Map.Polygons.Polygons())
            B.MaxX = std::max(B.MaxX, P.MaxX), B.MaxY = std::max(B.MaxY, P.MaxY);
    else if (Map.bHasSurvey)
        B.MaxX = Map.SurveyGrid.OriginXM + Map.SurveyGrid.Width * Map.SurveyGrid.CellM,
        B.MaxY = Map.SurveyGrid.OriginYM + Map.SurveyGrid.Height * Map.SurveyGrid.CellM;
    return B;
}

bool Inside(const Tools::FMapBox& B, double X, double Y)
{
    return X >= B.MinX && X <= B.MaxX && Y >= B.MinY && Y <= B.MaxY;
}

// A route file (Docs/Outputs.md, "Route files"): a regular file of at most MaxRouteFileBytes, parsed strictly
// (ParseRoutePoints); every point on the map.
std::vector<FRoutePoint> ReadRoute(const std::string& Path, const Tools::FMapBox& Extent)
{
    std::error_code Ec;
    const auto Status = std::filesystem::status(Path, Ec);
    if (Ec || !std::filesystem::exists(Status))
        throw FUsageError("--route " + Path + ": cannot open the route file (no such file)");
    if (!std::filesystem::is_regular_file(Status))
        throw FUsageError("--route " + Path + ": not a regular file (a route is a text file of x,y lines)");
    if (std::filesystem::file_size(Path, Ec) > MaxRouteFileBytes)
        throw FUsageError(fmt::format("--route {}: larger than {} bytes, the limit of a route file", Path,
                                      MaxRouteFileBytes));
    std::ifstream In(Path, std::ios::binary);
    if (!In)
        throw FUsageError("--route " + Path + ": cannot open the route file");
    std::string Text(MaxRouteFileBytes + 1, '\0');
    In.read(Text.data(), static_cast<std::streamsize>(Text.size()));
    Text.resize(static_cast<size_t>(In.gcount()));
    if (Text.size() > MaxRouteFileBytes)
        throw FUsageError(fmt::format("--route {}: larger than {} bytes, the limit of a route file", Path,
                                      MaxRouteFileBytes));
    std::vector<FRoutePoint> Points;
    std::string Error;
    if (!ParseRoutePoints(Text, Points, Error))
        throw FUsageError("--route " + Path + ": " + Error);
    for (size_t I = 0; I < Points.size(); ++I)
        if (!Inside(Extent, Points[I].XM, Points[I].YM))
            throw FUsageError(fmt::format("--route {}: point {} ({}, {}) is outside the map (x {} .. {} m, y {} .. {} m)",
                                          Path, I + 1, Points[I].XM, Points[I].YM, Extent.MinX, Extent.MaxX,
                                          Extent.MinY, Extent.MaxY));
    return Points;
}

// The gear of the drive (Docs/Outputs.md, "drive"): --gear N, --gear auto, or by default the config's
// driveline.gear when it holds the speed asked and pulls the load; else the gear for the load (ChooseGearForLoad:
// the gear that holds the speed, or a slower one that pulls the load, at its top speed), with a note.
struct FGearPick
{
    int Gear = 0;
    double SpeedMS = 0.0;               ///< [m/s] the speed driven (lower than asked when a slower gear pulls the load)
    std::string Source;                 ///< why this gear, for the header
    std::string LoadNote;               ///< the load and the pulls of the gears, for the log
};

FGearPick ResolveGear(const FDriveArgs& A, const FVehicleConfig& Config, const FRouteLoad& Load)
{
    const FDrivelineParameters& D = Config.Vehicle.Driveline;
    const double R = MakeRouteFollowerParams(Config.Vehicle, A.SpeedMS, 0).RearRadiusM;
    FGearPick Pick;
    Pick.SpeedMS = A.SpeedMS;
    if (D.Kind != EDrivelineKind::Powershift)
    {
        if (A.Gear != "config" && A.Gear != "auto")
            throw FUsageError(fmt::format("--gear {}: the {} has a CVT and no gears (--gear auto or leave it out)",
                                          A.Gear, A.Vehicle));
        Pick.Source = "CVT";
        return Pick;
    }
    const double LoadN = Load.TotalN();
    const FLoadGearChoice Choice = ChooseGearForLoad(D, R, A.SpeedMS, LoadN);
    const int Last = static_cast<int>(D.GearRatios.size()) - 1;
    Pick.LoadNote = fmt::format("load {:.1f} kN (draft {:.1f} + rolling {:.1f} + grade {:.1f}; the ACRE map is flat)",
                                LoadN / 1e3, Load.DraftN / 1e3, Load.RollingN / 1e3, Load.GradeN / 1e3);
    if (A.Gear == "auto" || A.Gear == "config")
    {
        if (Choice.SpeedGear < 0)
            throw FUsageError(fmt::format("--speed {}: faster than the {}'s fastest gear holds ({:.2f} m/s in gear {})",
                                          A.SpeedMS, A.Vehicle, GearTopSpeedMS(D, Last, R), Last));
        const double ConfigPull = GearPullN(D, D.Gear, R, A.SpeedMS);
        if (A.Gear == "config" && GearTopSpeedMS(D, D.Gear, R) >= A.SpeedMS && ConfigPull >= 1.1 * LoadN)
        {
            Pick.Gear = D.Gear;
            Pick.Source = "driveline.gear of " + std::filesystem::path(Config.SourcePath).filename().string();
            Pick.LoadNote += fmt::format(": gear {} pulls {:.1f} kN at {:.1f} m/s", D.Gear, ConfigPull / 1e3, A.SpeedMS);
            return Pick;
        }
        Pick.Gear = Choice.Gear;
        Pick.SpeedMS = Choice.SpeedMS;
        Pick.LoadNote += fmt::format(": gear {} for {:.1f} m/s pulls {:.1f} kN", Choice.SpeedGear, A.SpeedMS,
                                     Choice.SpeedGearPullN / 1e3);
        if (Choice.Gear != Choice.SpeedGear)
            Pick.LoadNote += fmt::format("; gear {} pulls {:.1f} kN at its top speed {:.2f} m/s", Choice.Gear,
                                         Choice.PullN / 1e3, Choice.SpeedMS);
        if (!Choice.bHolds)
            Pick.LoadNote += fmt::format("; no gear pulls the load with 10 % to spare (the slowest, gear {}, is used)",
                                         Choice.Gear);
        Pick.Source = Choice.Gear == Choice.SpeedGear
                          ? fmt::format("{} for {:.1f} m/s and {:.1f} kN", A.Gear == "auto" ? "--gear auto" : "chosen",
                                        A.SpeedMS, LoadN / 1e3)
                          : fmt::format("chosen for {:.1f} kN: {:.2f} m/s instead of {:.1f}", LoadN / 1e3,
                                        Choice.SpeedMS, A.SpeedMS);
        if (A.Gear == "config" && Choice.Gear != D.Gear)
            fmt::print(stderr, "note: driveline.gear = {} of {} does not hold {:.1f} m/s with {:.1f} kN of load; gear "
                               "{} drives {:.2f} m/s (--gear N to choose)\n",
                       D.Gear, Config.SourcePath, A.SpeedMS, LoadN / 1e3, Choice.Gear, Choice.SpeedMS);
        return Pick;
    }
    size_t Used = 0;
    int Gear = -1;
    try
    {
        Gear = std::stoi(A.Gear, &Used);
    }
    catch (const std::exception&)
    {
        Used = 0;
    }
    if (Used != A.Gear.size() || Gear < 0 || Gear > Last)
        throw FUsageError(fmt::format("--gear {}: must be auto or a gear index in 0 .. {}", A.Gear, Last));
    if (GearTopSpeedMS(D, Gear, R, 1.08, 1.0) < A.SpeedMS)
        throw FUsageError(fmt::format("--gear {} holds up to {:.2f} m/s at rated engine speed, slower than --speed {}; "
                                      "--gear auto takes gear {}",
                                      Gear, GearTopSpeedMS(D, Gear, R, 1.08, 1.0), A.SpeedMS, Choice.Gear));
    const double Pull = GearPullN(D, Gear, R, std::min(A.SpeedMS, GearTopSpeedMS(D, Gear, R)));
    Pick.Gear = Gear;
    Pick.Source = "--gear";
    Pick.LoadNote += fmt::format(": gear {} pulls {:.1f} kN", Gear, Pull / 1e3);
    if (Pull < LoadN)
        fmt::print(stderr, "warning: --gear {} pulls at most {:.1f} kN, less than the load of {:.1f} kN; --gear auto "
                           "takes gear {}\n",
                   Gear, Pull / 1e3, LoadN / 1e3, Choice.Gear);
    return Pick;
}

// The default name of a drive's outputs: the route or scenario, the vehicle and every option that changes the run
// (Docs/Outputs.md), so that two different drives never write the same files.
std::string RunName(const FDriveArgs& A, const std::string& RouteName, int Gear)
{
    std::string N = RouteName + "_" + A.Vehicle;
    auto Add = [&N](const std::string& Part) { N += "_" + Part; };
    if (A.Step != "fast")
        Add(A.Step);
    if (A.EngineName != "headless")
        Add(A.EngineName);
    if (!A.Terrain.empty() && A.Terrain != "flat")
        Add(A.Terrain.rfind("heightmap:", 0) == 0
                ? "hm-" + std::filesystem::path(A.Terrain.substr(10)).stem().string()
                : A.Terrain);
    if (A.SpeedMS != 2.0)
        Add(fmt::format("{:g}ms", A.SpeedMS));
    if (A.Gear != "config")
        Add(fmt::format("gear{}", Gear));
    if (A.DrawbarN > 0.0)
        Add(fmt::format("{:g}kN", A.DrawbarN / 1e3));
    if (A.bTill)
        Add("till");
    if (!A.Condition.empty())
        Add(A.Condition);
    if (A.Theta)
        Add(fmt::format("theta{:g}", *A.Theta));
    if (A.RainBeforeH > 0.0)
        Add(fmt::format("rain{:g}h", A.RainBeforeH));
    if (A.RainMmH > 0.0)
        Add(fmt::format("rain{:g}mmh", A.RainMmH));
    for (const std::string& F : A.FieldPresets)
        Add(F);
    for (const std::string& F : A.FieldCustomSoils)
        Add(F);
    if (!A.Surface.empty())
        Add(A.Surface);
    if (!A.FarmState.empty())
        Add("saved");
    if (A.bNoFarm)
        Add("nofarm");
    if (A.Dt != "1/120")
        Add("dt" + A.Dt);
    for (char& C : N) // a file name: letters, digits, '.', '-' and '_' only
        if (!std::isalnum(static_cast<unsigned char>(C)) && C != '.' && C != '-' && C != '_')
            C = '-';
    return N.substr(0, 160);
}

int RunDrive(FDriveArgs A, const FEngineOptions& Engine)
{
    // Options that contradict each other are refused before anything runs.
    if (!A.RouteFile.empty() && !A.Scenario.empty())
        throw FUsageError("--route and --scenario: give one (a scenario has its own route)");
    const std::pair<bool, const char*> FarmOptions[] = {
        {!A.FarmState.empty(), "--farm-state"}, {!A.SaveFarmState.empty(), "--save-farm-state"},
        {A.Theta.has_value(), "--theta"},       {!A.Condition.empty(), "--condition"},
        {A.RainBeforeH > 0.0, "--rain-before-h"}, {A.bTill, "--till"},
        {!A.FarmMap.empty(), "--farm-map"},     {A.RainMmH > 0.0, "--rain-mm-h"}};
    for (const auto& [bSet, Name] : FarmOptions)
        if (A.bNoFarm && bSet)
            throw FUsageError(fmt::format("--no-farm with {}: without the farm runtime there is no field state for {} "
                                          "to act on",
                                          Name, Name));
    // Every number at the door (OptionChecks.h): no NaN or infinity reaches the model or a save, none is printed.
    CheckOption("--speed", A.SpeedMS, 0.1, 15.0, "m/s", "the route speed", 0.02);
    CheckOption("--max-time", A.MaxTimeS, 0.01, 86400.0, "s", "at most a day");
    CheckOption("--drawbar-n", A.DrawbarN, 0.0, 200e3, "N", "a pull at the hitch");
    CheckOption("--rain-mm-h", A.RainMmH, 0.0, 300.0, "mm/h", "300 mm/h is beyond the heaviest recorded hourly rain", 0.1);
    CheckOption("--rain-before-h", A.RainBeforeH, 0.0, 240.0, "h");
    CheckOption("--rain-before-mm-h", A.RainBeforeMmH, 0.01, 300.0, "mm/h");
    CheckOption("--rut-scale-cm", A.RutScaleCm, 0.5, 100.0, "cm");
    CheckOption("--till-width-m", A.TillWidthM, 0.0, 24.0, "m", "0: the rear track plus a tyre");
    const double DtS = ParseStepS("--dt", A.Dt);
    CheckOption("--log-hz", A.LogHz, 0.001, 1.0 / DtS + 1e-9, "rows per second", "one row per wheel and physics step at most");
    for (const auto& [Option, Path] : {std::pair{"--rut-map", &A.RutMap}, std::pair{"--farm-map-plot", &A.FarmMapPlot}})
        if (!Path->empty())
            if (const auto Why = Tools::CheckPlotPath(*Path))
                throw FUsageError(std::string(Option) + " " + *Path + ": " + *Why);
    Tools::EFarmMapKind FarmMapKind = Tools::EFarmMapKind::Water;
    if (!A.FarmMap.empty() && !Tools::ParseFarmMapKind(A.FarmMap, FarmMapKind))
        throw FUsageError("--farm-map " + A.FarmMap + ": valid: water, density, cone-index, ruts");
    if (A.FarmMap.empty() && !A.FarmMapPlot.empty())
        throw FUsageError("--farm-map-plot without --farm-map: say which map (water, density, cone-index, ruts)");
    if (A.bNoRutMap && !A.RutMap.empty())
        throw FUsageError("--no-rut-map with --plot/--rut-map: one asks for the rut map, the other for none");
    if (A.bNoLog && !A.Log.empty())
        throw FUsageError("--no-log with --csv/--log: one asks for the session log, the other for none");
    if (A.bNoLog && A.bLogHzGiven)
        throw FUsageError("--log-hz with --no-log: the rate is of the session log, and --no-log asks for none");
    if (A.bRutScaleGiven && A.bNoRutMap && A.FarmMap != "ruts")
        throw FUsageError("--rut-scale-cm with --no-rut-map and no --farm-map ruts: the scale is of the rut maps, and "
                          "none is drawn");
    if (A.RainBeforeMmH != 5.0 && A.RainBeforeH <= 0.0)
        throw FUsageError("--rain-before-mm-h without --rain-before-h: say how long it rained");
    if (A.TillWidthM > 0.0 && !A.bTill)
        throw FUsageError("--till-width-m without --till");
    if (A.EngineName != "headless" && A.EngineName != "bullet")
        throw FUsageError("--engine " + A.EngineName + ": valid: headless, bullet");
    const bool bBullet = A.EngineName == "bullet";
    if (!A.Terrain.empty() && !bBullet)
        throw FUsageError("--terrain " + A.Terrain + ": the headless host's body moves on the flat plane of the map "
                          "(no roll, no ground height); a terrain needs a rigid-body engine: --engine bullet");
    BulletHost::FTerrainSpec TerrainSpec;
    if (bBullet)
    {
        std::string Error;
        if (!BulletHost::ParseTerrain(A.Terrain.empty() ? "flat" : A.Terrain, TerrainSpec, Error))
            throw FUsageError(Error);
    }

    FVehicleConfig Config = Tools::LoadToolVehicle(A.Vehicle, Engine.VehicleConfig);
    // Without --vehicle the file says which vehicle it is (the loader recognises a vehicle file: polaris.json).
    if (!A.bVehicleGiven && !Config.Vehicle.Name.empty())
        A.Vehicle = Config.Vehicle.Name;
    else if (A.bVehicleGiven && A.Vehicle == "maxxum" && Config.Vehicle.Name == "polaris")
        throw FUsageError(fmt::format("--vehicle maxxum and -VehicleConfig={} (the Polaris's file) disagree: give one",
                                      Engine.VehicleConfig));
    if (const auto Pitch = PitchStepProblem(Config.Vehicle, DtS)) // the loader checked 1/120 s (issue 24, class 6)
        throw FUsageError(*Pitch);
    ApplyFieldOptions(A, Config.FieldSoils);
    if (!std::filesystem::is_directory(Tools::ContentPath(A.Map)))
        throw FUsageError(fmt::format("--map {}: no such map folder ({})", A.Map, Tools::ContentPath(A.Map)));
    std::vector<std::string> Errors;
    const std::shared_ptr<const FMapFiles> Loaded = Tools::LoadMapFilesOnce(Tools::ContentPath(A.Map), Errors);
    static const FMapFiles NoMap;
    const FMapFiles& Map = Loaded ? *Loaded : NoMap;
    if (Loaded)
        Errors = CheckFieldSoilsOnMap(Config, Map);
    if (!Errors.empty())
    {
        std::string Text;
        for (const std::string& E : Errors)
            Text += E + "\n";
        throw Tools::FConfigError(Text);
    }
    const Tools::FMapBox Extent = MapExtent(Map);
    Host::FHostOptions O;
    O.DtS = DtS;
    O.Weather.RainMmH = A.RainMmH;
    if (A.Step != "fast" && A.Step != "reference")
        throw FUsageError("--step " + A.Step + ": valid: fast, reference");
    O.Step = A.Step == "reference" ? EStepPath::Reference : EStepPath::Fast;
    if (!A.Surface.empty() && !Engine.VehicleSurface.empty() && A.Surface != Engine.VehicleSurface)
        throw FUsageError(fmt::format("--surface {} and -VehicleSurface={} disagree: give one", A.Surface,
                                      Engine.VehicleSurface));
    const std::string SurfaceName = !A.Surface.empty() ? A.Surface : Engine.VehicleSurface;
    {
        // -VehicleSurface= (or --surface), -VehicleSoilClass=, -VehicleSoilTexture=: the core's decision, the pawn's.
        FEngineGroundOptions Given;
        if (!SurfaceName.empty())
            Given.Surface = SurfaceName;
        if (!Engine.VehicleSoilClass.empty())
            Given.SoilClass = Engine.VehicleSoilClass;
        if (!Engine.VehicleSoilTexture.empty())
            Given.SoilTexture = Engine.VehicleSoilTexture;
        FGroundOptions Ground{O.Choice, O.OptionClass, O.OptionTexture};
        std::string Error;
        if (!ResolveEngineGroundOptions(Config, Given, Ground, Error))
            throw FUsageError(Error);
        O.Choice = Ground.Choice, O.OptionClass = Ground.OptionClass, O.OptionTexture = Ground.OptionTexture;
    }
    // The route: a file, a scenario, or the shipped f21. --speed and --gear apply to either.
    std::optional<Host::FScenario> Scenario;
    std::vector<FRoutePoint> Points;
    if (!A.RouteFile.empty())
        Points = ReadRoute(A.RouteFile, Extent);
    else
    {
        const std::string Name = A.Scenario.empty() ? "f21" : A.Scenario;
        Scenario = Host::FindScenario(Name);
        if (!Scenario)
            throw FUsageError(fmt::format("--scenario {}: unknown scenario; valid scenarios: f21", Name));
        for (const FPoint2& P : Scenario->Route.Points)
            Points.push_back({P.X, P.Y});
    }
    const std::string RouteLabel = A.RouteFile.empty() ? "--scenario " + Scenario->Name : "--route " + A.RouteFile;
    {
        // The route as planned (its headland turns) must lie on the map: refused before the drive.
        Host::FDriveSetup Trial;
        std::string Error;
        if (!Host::MakeDriveSetup(Config, Points, A.SpeedMS, 0, 0.0, 0.0, Trial, Error))
            throw FUsageError(RouteLabel + ": " + Error);
        for (size_t I = 0; I < Trial.Route.Points.size(); ++I)
            if (const FRoutePoint& P = Trial.Route.Points[I]; !Inside(Extent, P.XM, P.YM))
                throw FUsageError(fmt::format("{}: the headland turn planned for the {}'s turning radius of {:.1f} m "
                                              "reaches ({:.1f}, {:.1f}), outside the map (x {} .. {} m, y {} .. {} m); "
                                              "move the passes' ends inwards",
                                              RouteLabel, A.Vehicle, Trial.Follower.TurnRadiusM, P.XM, P.YM,
                                              Extent.MinX, Extent.MaxX, Extent.MinY, Extent.MaxY));
    }
    // The field: the scenario's, or the route's box with 20 m around it (within the map).
    Tools::FMapBox Field;
    if (Scenario)
        Field = {Scenario->FieldMinX, Scenario->FieldMinY, Scenario->FieldMaxX, Scenario->FieldMaxY};
    else
    {
        Field = {Points[0].XM, Points[0].YM, Points[0].XM, Points[0].YM};
        for (const FRoutePoint& P : Points)
            Field.MinX = std::min(Field.MinX, P.XM - 20), Field.MinY = std::min(Field.MinY, P.YM - 20),
            Field.MaxX = std::max(Field.MaxX, P.XM + 20), Field.MaxY = std::max(Field.MaxY, P.YM + 20);
        Field = {std::max(Field.MinX, Extent.MinX), std::max(Field.MinY, Extent.MinY), std::min(Field.MaxX, Extent.MaxX),
                 std::min(Field.MaxY, Extent.MaxY)};
    }
    // The farm: built from the map; a saved state replaces it; the scenario sets its field's water; then the
    // field state asked for: --condition, --theta, --rain-before-h.
    FAcresFarmRuntime Farm;
    const FSoilSelectionContext Soil = MakeSoilSelection(Config, Map, FGroundOptions{O.Choice, O.OptionClass, O.OptionTexture});
    const bool bFarm = !A.bNoFarm;
    std::string Conditions;
    double StartConeIndexPa = 0.0; // [Pa] of the soil at the start (0 on hard ground or without the farm)
    const double X0 = Points.front().XM, Y0 = Points.front().YM;
    if (bFarm)
    {
        std::string Error;
        if (!MakeVehicleFarm(Config, Map, FGroundOptions{O.Choice, O.OptionClass, O.OptionTexture}, Farm, Error))
            throw std::runtime_error(Error);
        if (Scenario && Scenario->Theta >= 0.0)
            Farm.SetTheta(Scenario->FieldMinX, Scenario->FieldMinY, Scenario->FieldMaxX, Scenario->FieldMaxY, Scenario->Theta);
        if (!A.FarmState.empty() && !Farm.Load(A.FarmState, Error))
            throw FUsageError("--farm-state: " + Error + " (the file is refused; nothing was loaded)");
        const FSoilClass* StartClass = SoilLibraryClassAt(Soil, X0, Y0).Class;
        if ((!A.Condition.empty() || A.Theta) && !StartClass)
            throw FUsageError("--condition/--theta: the route starts on hard ground or the legacy soil, where the farm "
                              "holds no soil class for the water content");
        if (!A.Condition.empty())
        {
            const auto C = Bench::NamedCondition(*StartClass, A.Condition);
            if (!C || A.Condition == "compacted" || A.Condition == "reference")
                throw FUsageError("--condition " + A.Condition +
                                  ": valid for drive: firm, tilled, wet, saturated, fc, dry, loose (the farm's density "
                                  "follows its templates and tillage, so compacted and reference belong to drawbar)");
            Farm.SetTheta(Field.MinX, Field.MinY, Field.MaxX, Field.MaxY, C->Theta);
            if (A.Condition == "tilled" || A.Condition == "loose")
                Farm.Till(0.5 * (Field.MinX + Field.MaxX), 0.5 * (Field.MinY + Field.MaxY), 0.0, Field.MaxY - Field.MinY,
                          Field.MaxX - Field.MinX);
            Conditions += fmt::format(", {}", A.Condition);
        }
        if (A.Theta)
        {
            const double Lo = StartClass->ThetaResidual, Hi = ThetaAtSaturation(*StartClass, 1.0, StartClass->FirmDensityKgM3);
            if (!(std::isfinite(*A.Theta) && *A.Theta >= Lo && *A.Theta <= Hi))
                throw FUsageError(fmt::format("--theta {}: must be in {:.4f} .. {:.4f} for {} (residual .. saturation at "
                                              "the firm density)",
                                              *A.Theta, Lo, Hi, StartClass->Id));
            Farm.SetTheta(Field.MinX, Field.MinY, Field.MaxX, Field.MaxY, *A.Theta);
        }
        if (A.RainBeforeH > 0.0)
        {
            FFarmWeather Rain = O.Weather;
            Rain.RainMmH = A.RainBeforeMmH;
            const double TotalS = A.RainBeforeH * 3600.0;
            int Reported = 0;
            for (double T = 0.0; T < TotalS - 1e-9; T += 600.0)
            {
                Farm.Advance(std::min(600.0, TotalS - T), Rain);
                // Progress on stderr at each tenth of the rain (a 240 h rain takes most of a minute).
                if (const int Tenth = static_cast<int>(10.0 * std::min(1.0, (T + 600.0) / TotalS)); Tenth > Reported)
                {
                    Reported = Tenth;
                    fmt::print(stderr, "  rain before the drive: {:g} of {:g} h ({} %)\n",
                               std::min(A.RainBeforeH, (T + 600.0) / 3600.0), A.RainBeforeH, 10 * Tenth);
                }
            }
            Conditions += fmt::format(", after {:g} h of rain at {:g} mm/h", A.RainBeforeH, A.RainBeforeMmH);
        }
        const FFarmSample Start = Farm.Sample(X0, Y0, StartClass, StartClass ? StartClass->FirmDensityKgM3 : 0.0);
        if (StartClass)
        {
            Conditions = fmt::format(", {} theta {:.3f}", StartClass->Id, Start.Theta) + Conditions;
            StartConeIndexPa = SoilStateAt(*StartClass, Start.Theta, StartClass->FirmDensityKgM3).ConeIndexPa;
        }
    }
    // The gear for the load (the draft, the rolling resistance on the ground at the start, the grade) and the setup.
    const FRouteLoad Load = RouteLoad(Config.Vehicle, A.DrawbarN, StartConeIndexPa);
    const FGearPick Pick = ResolveGear(A, Config, Load);
    const int Gear = Pick.Gear;
    Host::FDriveSetup Setup;
    {
        std::string Error;
        if (!Host::MakeDriveSetup(Config, Points, Pick.SpeedMS, Gear, A.DrawbarN, StartConeIndexPa, Setup, Error))
            throw FUsageError(RouteLabel + ": " + Error);
        Setup.MaxTimeS = A.MaxTimeS;
        if (Config.Vehicle.Driveline.Kind == EDrivelineKind::Powershift)
        {
            const FDrivelineParameters& D = Config.Vehicle.Driveline;
            const double R = Setup.Follower.RearRadiusM;
            FLoadGearChoice& C = Setup.GearChoice;
            C.Gear = Gear;
            C.SpeedMS = Pick.SpeedMS;
            C.PullN = GearPullN(D, Gear, R, std::min(Pick.SpeedMS, GearTopSpeedMS(D, Gear, R)));
            C.bHolds = C.PullN >= 1.1 * Load.TotalN();
        }
    }
    const FAcresRoute& Route = Setup.Route;
    if (A.DrawbarN > 0.0)
        Conditions += fmt::format(", drawbar {:.1f} kN", A.DrawbarN / 1e3);
    if (A.bTill)
        Conditions += ", tilling";
    if (A.RainMmH > 0.0)
        Conditions += fmt::format(", rain {:g} mm/h", A.RainMmH);
    const double Yaw0 = std::atan2(Points[1].YM - Y0, Points[1].XM - X0);
    // The vehicle: the headless host's small rigid body, or Bullet's (--engine bullet) on the --terrain ground.
    std::unique_ptr<Host::FDriveHost> Headless;
    std::unique_ptr<Host::FHeadlessDriven> HeadlessDriven;
    std::unique_ptr<BulletHost::FBulletHost> Bullet;
    BulletHost::FHeightGrid TerrainGrid;
    Host::IDrivenVehicle* Driven = nullptr;
    if (bBullet)
    {
        std::string Error;
        if (!BulletHost::MakeTerrainGrid(TerrainSpec, Extent.MinX, Extent.MinY, Extent.MaxX, Extent.MaxY, TerrainGrid, Error))
            throw FUsageError(Error);
        const double GridMaxX = TerrainGrid.OriginXM + (TerrainGrid.Width - 1) * TerrainGrid.CellM;
        const double GridMaxY = TerrainGrid.OriginYM + (TerrainGrid.Height - 1) * TerrainGrid.CellM;
        for (const FRoutePoint& P : Points)
            if (P.XM < TerrainGrid.OriginXM + 5.0 || P.XM > GridMaxX - 5.0 || P.YM < TerrainGrid.OriginYM + 5.0 ||
                P.YM > GridMaxY - 5.0)
                throw FUsageError(fmt::format("--terrain {}: the route's point ({:.1f}, {:.1f}) is not on the ground "
                                              "(x {:.1f} .. {:.1f}, y {:.1f} .. {:.1f} m, 5 m in from its edges)",
                                              A.Terrain, P.XM, P.YM, TerrainGrid.OriginXM, GridMaxX,
                                              TerrainGrid.OriginYM, GridMaxY));
        Bullet = std::make_unique<BulletHost::FBulletHost>(Config, Map, bFarm ? &Farm : nullptr, O, TerrainGrid, X0, Y0, Yaw0);
        Driven = Bullet.get();
    }
    else
    {
        Headless = std::make_unique<Host::FDriveHost>(Config, Map, bFarm ? &Farm : nullptr, O, X0, Y0, Yaw0);
        HeadlessDriven = std::make_unique<Host::FHeadlessDriven>(*Headless);
        Driven = HeadlessDriven.get();
    }
    const FAcresVehicleRuntime& Rt = Driven->Runtime();

    const std::string RouteName =
        Scenario ? Scenario->Name : std::filesystem::path(A.RouteFile).stem().string();
    const std::string Stem = "out/drive_" + RunName(A, RouteName, Gear);
    // With --json, stdout holds the JSON object only; the rest goes to stderr.
    FILE* Info = A.bJson ? stderr : stdout;
    const std::string LogPath = A.bNoLog ? std::string() : A.Log.empty() ? Stem + "_session.csv" : A.Log;
    std::optional<Tools::FOutputFile> Log;
    FAcresSessionLog SessionLog(bBullet); // the core's writer, the pawn's too; roll and pitch with --engine bullet
    if (!LogPath.empty())
    {
        if (const auto Dir = std::filesystem::path(LogPath).parent_path(); !Dir.empty())
            std::filesystem::create_directories(Dir);
        Log.emplace(LogPath);
        Log->print("{}", Tools::CsvPreamble()); // the version, the git commit and the command, as every CSV
        Log->print("{}", SessionLog.Header());
    }
    static const char* Names[WheelCount] = {"FL", "FR", "RL", "RR"};
    const std::string GearText = Config.Vehicle.Driveline.Kind == EDrivelineKind::Powershift
                                     ? fmt::format("gear {} ({})", Gear, Pick.Source)
                                     : std::string("CVT");
    fmt::print(Info, "Drive: {} on {} from ({:.1f}, {:.1f}), {} points ({:.0f} m) at {:.1f} m/s in {}, dt {:.5f} s, "
                     "{} step, {}, farm {}{}\n",
               A.Vehicle, A.Map, X0, Y0, Points.size(), Route.LengthM(), Pick.SpeedMS, GearText, DtS, A.Step,
               bBullet ? "engine bullet on terrain " + (A.Terrain.empty() ? std::string("flat") : A.Terrain)
                       : std::string("headless host"),
               bFarm ? "on" : "off (the vehicle keeps its own ruts)", Conditions);
    if (!Pick.LoadNote.empty())
        fmt::print(Info, "gear: {}\n", Pick.LoadNote);
    if (Route.Points.size() != Points.size())
    {
        int Turns = 0;
        for (size_t I = 0; I < Route.Points.size(); ++I)
            Turns += Route.PlannedTurn[I] && (I == 0 || !Route.PlannedTurn[I - 1]);
        fmt::print(Info, "route: {} headland turn{} planned (run-out, Dubins path of radius {:.1f} m, run-in): "
                         "{} points, {:.0f} m\n",
                   Turns, Turns == 1 ? "" : "s", Setup.Follower.TurnRadiusM, Route.Points.size(), Route.LengthM());
    }
    double NextReport = 10.0, NextLog = 0.0, SpeedSum = 0.0;
    int SpeedN = 0;
    bool bReached = false;
    const double LogEveryS = 1.0 / A.LogHz;
    const double TillWidth = A.TillWidthM > 0.0 ? A.TillWidthM
                                                : Config.Vehicle.Rear.TrackM + Config.Vehicle.Rear.Tyre.WidthM;
    struct FMean { double Sinkage = 0, Ci = 0, Rut = 0, Load = 0, Slip = 0, Theta = 0; int N = 0; } Mean[WheelCount];
    const Host::FDriveResult Result = Host::DriveRoute(*Driven, Setup, [&](const FRouteFollowerOutput& D,
                                                                      const FRouteFollowerState& Follow) -> std::string {
        const Host::FDrivenPose H = Driven->Pose();
        if (!Inside(Extent, H.X, H.Y))
            return fmt::format("the vehicle left the map at ({:.1f}, {:.1f}) after {:.1f} s", H.X, H.Y, H.TimeS);
        if (A.bTill && H.U > 0.0)
        {
            // The implement behind the hitch works the strip the vehicle just crossed (its own ruts included).
            const double Back = -Config.Vehicle.WheelForwardOfCgM(RL) + Config.Vehicle.HitchBehindRearAxleM + 1.0;
            Farm.Till(H.X - Back * std::cos(H.Yaw), H.Y - Back * std::sin(H.Yaw), H.Yaw, TillWidth,
                      H.U * DtS + RutCellM);
        }
        const bool bLogRow = Log && H.TimeS >= NextLog - 1e-9;
        if (bLogRow)
            NextLog += LogEveryS;
        const bool bSteady = H.TimeS > 5.0 && H.U > 0.5 * Pick.SpeedMS;
        bReached = bReached || H.U >= 0.95 * Pick.SpeedMS;
        if (D.TargetSpeedMS >= Pick.SpeedMS && bReached)
            SpeedSum += H.U, ++SpeedN; // the speed held on the straight parts, once reached
        FEngineBodyPose Body; // the body's roll and pitch (the log's roll_deg, pitch_deg with --engine bullet)
        if (bLogRow && Bullet)
            Body = Bullet->ReadPose();
        for (int I = 0; I < WheelCount; ++I)
        {
            const FWheelGround& G = Rt.Ground(I);
            const FPreparedWheel& P = Rt.StepOutput().Prepared[I];
            const FWheelForces& F = Rt.StepOutput().Forces[I];
            const bool bSoil = G.Sample.Model == EGroundModel::SoilLibrary;
            const double Ci = bSoil ? G.Sample.Soil.ConeIndexPa : 0.0;
            if (bLogRow)
            {
                FSessionLogRow Row = SessionLogRowOf(I, H.TimeS, G, Rt.StepOutput(), Rt.ContactPoint(I), H.U);
                Row.RollRad = Body.RollRad, Row.PitchRad = Body.PitchRad;
                Log->print("{}", SessionLog.Row(Row));
            }
            if (bSteady)
            {
                FMean& Mn = Mean[I];
                Mn.Sinkage += P.WheelDepthM, Mn.Ci += Ci, Mn.Rut += G.Sample.RutDepthM, Mn.Load += P.LoadN;
                Mn.Slip += F.SlipValue, Mn.Theta += G.Sample.Theta, ++Mn.N;
            }
        }
        if (H.TimeS >= NextReport)
        {
            fmt::print(stderr, "  t {:5.1f} s  x {:7.1f}  y {:7.1f}  speed {:4.2f} m/s  {:3.0f} % of the route\n",
                       H.TimeS, H.X, H.Y, H.U, 100.0 * Follow.ProgressM / Route.LengthM());
            NextReport += 10.0;
        }
        return {};
    });
    const FRouteFollowerState& Follow = Result.Follower;
    const Host::FDrivenPose H = Driven->Pose();
    const double Distance = Result.DistanceM;
    const std::string Failure = Result.Reason;
    std::string LogError;
    const bool bLogWritten = !Log || Log->Close(LogError); // a failed log (a full disk) must not cost the farm state
    // From the rear axle, the driver's reference point (the CG stands a little beyond the last point).
    const double RearBack = Setup.Follower.RearAxleBehindCgM;
    const double EndErrorM = std::hypot(H.X - RearBack * std::cos(H.Yaw) - Points.back().XM,
                                        H.Y - RearBack * std::sin(H.Yaw) - Points.back().YM);
    const double MeanSpeed = SpeedN ? SpeedSum / SpeedN : 0.0;
    const bool bDone = Follow.Status == ERouteStatus::Done;
    const bool bStuck = Follow.Status == ERouteStatus::Stuck;
    const char* StatusName = bStuck ? "stuck" : !Failure.empty() ? "failed" : bDone ? "done" : "max-time";
    const std::string Outcome =
        !Failure.empty() ? std::string(StatusName)
        : bDone          ? fmt::format("done: stopped with the rear axle {:.2f} m from the route's last point", EndErrorM)
                         : fmt::format("max-time: stopped by --max-time {:g} s at {:.0f} % of the route (not a "
                                       "failure: the time asked ran out)",
                                       A.MaxTimeS, 100.0 * Follow.ProgressM / Route.LengthM());
    nlohmann::json J;
    J["vehicle"] = A.Vehicle;
    J["config"] = Config.SourcePath;
    J["route"] = RouteName;
    J["speed_asked_m_s"] = A.SpeedMS;
    J["engine"] = A.EngineName;
    if (bBullet)
        J["terrain"] = A.Terrain.empty() ? "flat" : A.Terrain;
    J["step"] = A.Step; // fast or reference: the same bits by design (the state hash), the path named here
    J["dt_s"] = DtS;
    J["farm"] = bFarm;
    J["gear"] = Gear;
    J["time_s"] = H.TimeS;
    J["distance_m"] = Distance;
    J["route_length_m"] = Route.LengthM();
    J["end_error_m"] = EndErrorM;
    J["speed_driven_m_s"] = Pick.SpeedMS;
    J["load_n"] = Load.TotalN();
    J["status"] = StatusName;
    if (!Failure.empty())
        J["reason"] = Failure;
    if (SpeedN)
        J["mean_speed_m_s"] = MeanSpeed;
    J["wheels"] = nlohmann::json::array();
    fmt::print(Info, "{} after {:.1f} s, {:.1f} m driven", Outcome, H.TimeS, Distance);
    if (SpeedN)
        fmt::print(Info, ", {:.2f} m/s on the straight parts (asked {:.1f}{})", MeanSpeed, A.SpeedMS,
                   Pick.SpeedMS < A.SpeedMS ? fmt::format(", {:.2f} in gear {} for the load", Pick.SpeedMS, Gear)
                                            : std::string());
    fmt::print(Info, "\n");
    if (Mean[0].N == 0)
        fmt::print(Info, "no means: the vehicle never drove steadily (after 5 s at half the speed driven or more){}\n",
                   !Failure.empty() || bDone ? std::string()
                                             : fmt::format("; drive longer than --max-time {:g} s", A.MaxTimeS));
    else
    {
        fmt::print(Info, "{:>5} {:>8} {:>9} {:>9} {:>9} {:>8} {:>8}\n", "wheel", "theta", "sinkage", "rut", "CI", "load", "slip");
        fmt::print(Info, "{:>5} {:>8} {:>9} {:>9} {:>9} {:>8} {:>8}\n", "", "-", "cm", "cm", "MPa", "kN", "-");
        for (int I = 0; I < WheelCount; ++I)
        {
            const FMean& Mn = Mean[I];
            const double N = std::max(1, Mn.N);
            fmt::print(Info, "{:>5} {:8.4f} {:9.3f} {:9.3f} {:9.3f} {:8.2f} {:8.4f}\n", Names[I], Mn.Theta / N,
                       Mn.Sinkage / N * 100, Mn.Rut / N * 100, Mn.Ci / N / 1e6, Mn.Load / N / 1e3, Mn.Slip / N);
            J["wheels"].push_back({{"wheel", Names[I]}, {"theta", Mn.Theta / N}, {"sinkage_m", Mn.Sinkage / N},
                                   {"rut_m", Mn.Rut / N}, {"cone_index_pa", Mn.Ci / N}, {"load_n", Mn.Load / N},
                                   {"slip", Mn.Slip / N}});
        }
    }
    if (!LogPath.empty() && bLogWritten)
        fmt::print(Info, "wrote {} ({:.1f} s driven, {:g} rows per second per wheel)\n", LogPath, H.TimeS, A.LogHz);
    if (bFarm && !A.SaveFarmState.empty())
    {
        std::string Error;
        if (!Farm.Save(A.SaveFarmState, Error))
            throw std::runtime_error(Error);
        fmt::print(Info, "wrote {}\n", A.SaveFarmState);
    }
    if (!bLogWritten)
    {
        fmt::print(stderr, "terramechanics: the session log failed: {}\n", LogError);
        return 1;
    }
    const bool bRutMapAsked = !A.RutMap.empty();
    if (!A.bNoRutMap && !bRutMapAsked && !Tools::HaveGnuplot())
        fmt::print(stderr, "terramechanics: warning: gnuplot not found (Debian package gnuplot-nox): no rut map\n");
    else if (!A.bNoRutMap)
    {
        const std::string RutPng = A.RutMap.empty() ? Stem + "_ruts.png" : A.RutMap;
        if (const auto Dir = std::filesystem::path(RutPng).parent_path(); !Dir.empty())
            std::filesystem::create_directories(Dir);
        const FRutMap& Ruts = bFarm ? Farm.Ruts() : Rt.OwnRuts();
        Tools::FMapBox Box{X0 - 10, Y0 - 10, X0 + 10, Y0 + 10};
        Tools::RuttedBox(Ruts, 4.0, Box);
        Tools::RenderRutMap(Ruts, Box, A.RutScaleCm, RutPng,
                            fmt::format("Ruts: {} on {}, {:.1f} m/s{} (0 .. {:g} cm)", A.Vehicle, RouteName, A.SpeedMS,
                                        Conditions, A.RutScaleCm));
        fmt::print(Info, "wrote {}\n", RutPng);
    }
    if (!A.FarmMap.empty())
    {
        const std::string Png = A.FarmMapPlot.empty() ? Stem + "_farm_" + A.FarmMap + ".png" : A.FarmMapPlot;
        if (const auto Dir = std::filesystem::path(Png).parent_path(); !Dir.empty())
            std::filesystem::create_directories(Dir);
        const FGroundContext Ground =
            MakeGroundContext(Config, Map, &Farm, nullptr, FGroundOptions{O.Choice, O.OptionClass, O.OptionTexture});
        // The field and 30 m around it (the neighbouring tracks and verges), within the map.
        const Tools::FMapBox Around{std::max(Extent.MinX, Field.MinX - 30), std::max(Extent.MinY, Field.MinY - 30),
                                    std::min(Extent.MaxX, Field.MaxX + 30), std::min(Extent.MaxY, Field.MaxY + 30)};
        Tools::RenderFarmMap(FarmMapKind, Ground, Farm, Config.MaxSinkageM(), Around, A.RutScaleCm, Png,
                             fmt::format("Farm {} after the drive: {} on {}, {:.1f} m/s{}", A.FarmMap, A.Vehicle,
                                         RouteName, A.SpeedMS, Conditions));
        fmt::print(Info, "wrote {}\n", Png);
    }
    // The whole state at the end (vehicle, driveline, ruts, farm): the same bits for both --step paths. The last line
    // of stdout, or a key of the JSON object with --json.
    const std::string StateHash = fmt::format("0x{:016x}", Driven->DriveStateHash());
    if (A.bJson)
    {
        J["state_hash"] = StateHash;
        fmt::print("{}\n", J.dump(2));
    }
    else
        fmt::print("state hash {}\n", StateHash);
    if (!Failure.empty())
    {
        fmt::print(stderr, "terramechanics: drive: {}\n", Failure);
        return 1;
    }
    return 0;
}
} // namespace

void AddDriveCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    static FDriveArgs A;
    A = FDriveArgs{}; // afresh at each parse (the tests run the tool in-process)
    CLI::App* D = App.add_subcommand("drive", "the headless game host: a vehicle driven on the ACRE map with the farm");
    D->add_option("--vehicle", A.Vehicle, "maxxum or polaris");
    D->add_option("--route", A.RouteFile, "route file: lines x,y in metres, Docs/Outputs.md \"Route files\" (not with --scenario)");
    D->add_option("--scenario", A.Scenario, "a shipped scenario: f21 (the default; not with --route)");
    D->add_option("--surface", A.Surface, "mapped (default) or a template name (as -VehicleSurface=)");
    D->add_option("--farm-state", A.FarmState, "load a saved farm state");
    D->add_option("--save-farm-state", A.SaveFarmState, "save the farm state at the end (atomic)");
    D->add_option("--csv,--log", A.Log, "session log CSV (out/drive_RUN_session.csv, RUN: the route, vehicle and options); columns: Docs/Outputs.md");
    D->add_option("--plot,--rut-map", A.RutMap, "rut map PNG (out/drive_RUN_ruts.png)");
    D->add_option("--map", A.Map, "map folder (Content/Simulation/ACRE)");
    D->add_option("--speed", A.SpeedMS, "speed asked [m/s] (2), held by throttle and gear; slower in headland turns");
    D->add_option("--gear", A.Gear, "gear index, or auto (the gear that holds --speed and pulls the load, or a slower "
                                    "one at its top speed); default driveline.gear of the config when it does, else auto");
    D->add_option("--dt", A.Dt, "physics step [s] (1/120), a number or a fraction such as 1/240");
    D->add_option("--rain-mm-h", A.RainMmH, "rain during the drive [mm/h]");
    D->add_option("--max-time", A.MaxTimeS, "stop after this time [s] (600)");
    D->add_option("--engine", A.EngineName, "headless (default: the host's small rigid body) or bullet (the pawn's path "
                                            "through the Bullet engine; Docs/Engine.md)");
    D->add_option("--terrain", A.Terrain, "with --engine bullet: flat (default), tilted:PITCH_PCT,ROLL_PCT or "
                                          "heightmap:FILE.u16 (Docs/Engine.md, \"Heightmaps\")");
    D->add_option("--step", A.Step, "fast (default) or reference: StepWheels or StepWheelsReference (the same bits)");
    D->add_flag("--no-farm", A.bNoFarm, "without the farm runtime: the vehicle keeps its own rut map");
    D->add_option("--theta", A.Theta, "water content of the field at the start [m^3/m^3]");
    D->add_option("--condition", A.Condition, "field state at the start: firm, tilled, wet, saturated, fc, dry, loose");
    D->add_option("--rain-before-h", A.RainBeforeH, "rain on the farm for this long before the drive [h]");
    D->add_option("--rain-before-mm-h", A.RainBeforeMmH, "the rain rate of --rain-before-h [mm/h] (5)");
    D->add_option("--drawbar-n", A.DrawbarN, "pull of an implement at the hitch [N] (0)");
    D->add_flag("--till", A.bTill, "till the vehicle's track with an implement behind the hitch");
    D->add_option("--till-width-m", A.TillWidthM, "working width of --till [m] (rear track plus a tyre width)");
    D->add_option("--log-hz", A.LogHz, "session log rows per second per wheel (10)");
    D->add_flag("--no-log", A.bNoLog, "no session log");
    D->add_flag("--no-rut-map", A.bNoRutMap, "no rut map");
    D->add_option("--rut-scale-cm", A.RutScaleCm, "rut depth of the darkest colour of the maps [cm] (5)");
    D->add_option("--farm-map", A.FarmMap, "draw the farm after the drive: water, density, cone-index or ruts");
    D->add_option("--farm-map-plot", A.FarmMapPlot, "its PNG (out/drive_RUN_farm_KIND.png)");
    D->add_flag("--json", A.bJson, "the summary as one JSON object on stdout (the rest on stderr)");
    D->add_option("--field-texture-preset", A.FieldPresets,
                  "FIELD=CLASS: the menu's texture preset of a field (a class id or fine, medium, coarse); repeatable");
    D->add_option("--field-custom-soil", A.FieldCustomSoils,
                  "FIELD=WILTING_THETA: the menu's custom soil of a field by its wilting point [m^3/m^3]; repeatable");
    D->footer("Reads -VehicleConfig=PATH (default Content/Simulation/tractor.json; either vehicle's file: a polaris.json "
              "takes the tractor.json beside it; --vehicle polaris picks the shipped polaris.json), the map folder (--map), and -VehicleSurface=, -VehicleSoilClass=, -VehicleSoilTexture=. "
              "Outputs and their columns: Docs/Outputs.md.");
    Commands.push_back({D, [D, &Engine] {
                            A.bLogHzGiven = D->count("--log-hz") > 0;
                            A.bVehicleGiven = D->count("--vehicle") > 0;
                            A.bRutScaleGiven = D->count("--rut-scale-cm") > 0;
                            return RunDrive(A, Engine);
                        },
                        {VehicleConfigUse(), "the soil class of every wheel, or auto (the mapped soil unit)",
                         "the surface template of every wheel, or mapped (as --surface)",
                         "the class of the texture group fine, medium or coarse for every wheel"}});
}
} // namespace Acres::Cli
