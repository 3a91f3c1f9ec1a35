// drive: the headless game host on the ACRE map with the farm runtime; writes the session log and the rut map.
#include "AcreMap.h"
#include "AcresRouteFollower.h"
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
    std::string Map = "Content/Simulation/ACRE";
    double MaxTimeS = 600.0, SpeedMS = 2.0, RainMmH = 0.0;
    std::string Gear = "config";            ///< N, auto, or config (driveline.gear when it holds the speed)
    bool bNoFarm = false;
    std::string Dt = "1/120", Condition, FarmMap, FarmMapPlot;
    std::optional<double> Theta;
    double RainBeforeH = 0.0, RainBeforeMmH = 5.0, DrawbarN = 0.0, TillWidthM = 0.0, LogHz = 10.0, RutScaleCm = 5.0;
    bool bTill = false, bNoLog = false, bNoRutMap = false, bJson = false;
    bool bLogHzGiven = false, bRutScaleGiven = false;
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

// The soil_class column: the class of the soil library, "legacy" for the legacy soil model, "hard" on a hard surface.
const char* SoilColumnLabel(const FWheelGround& G)
{
    switch (G.Sample.Model)
    {
    case EGroundModel::SoilLibrary: return G.Class ? G.Class->Id : "";
    case EGroundModel::LegacySoil: return "legacy";
    case EGroundModel::Hard: break;
    }
    return "hard";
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

std::vector<FRoutePoint> ReadRoute(const std::string& Path, const Tools::FMapBox& Extent)
{
    std::ifstream In(Path);
    if (!In)
        throw FUsageError(Path + ": cannot open the route file");
    std::vector<FRoutePoint> Points;
    std::string Line;
    int LineNo = 0;
    while (std::getline(In, Line))
    {
        ++LineNo;
        if (Line.empty() || Line[0] == '#' || Line.rfind("x", 0) == 0)
            continue;
        std::replace(Line.begin(), Line.end(), ',', ' ');
        std::istringstream S(Line);
        double X = 0, Y = 0;
        if (!(S >> X >> Y) || !std::isfinite(X) || !std::isfinite(Y))
            throw FUsageError(fmt::format("{}:{}: must be \"x,y\" in metres", Path, LineNo));
        if (!Inside(Extent, X, Y))
            throw FUsageError(fmt::format("{}:{}: the point ({}, {}) is outside the map (x {} .. {} m, y {} .. {} m)",
                                          Path, LineNo, X, Y, Extent.MinX, Extent.MaxX, Extent.MinY, Extent.MaxY));
        Points.push_back({X, Y});
    }
    if (Points.size() < 2)
        throw FUsageError(Path + ": a route needs at least two points");
    return Points;
}


// The gear of the drive (Docs/Outputs.md, "drive"): --gear N, --gear auto, or by default the config's
// driveline.gear when it holds the speed asked (else the gear auto picks, with a note).
int ResolveGear(const FDriveArgs& A, const FVehicleConfig& Config, std::string& Source)
{
    const FDrivelineParameters& D = Config.Vehicle.Driveline;
    const double R = MakeRouteFollowerParams(Config.Vehicle, A.SpeedMS, 0).RearRadiusM;
    if (D.Kind != EDrivelineKind::Powershift)
    {
        if (A.Gear != "config" && A.Gear != "auto")
            throw FUsageError(fmt::format("--gear {}: the {} has a CVT and no gears (--gear auto or leave it out)",
                                          A.Gear, A.Vehicle));
        Source = "CVT";
        return 0;
    }
    const int Auto = ChooseGear(D, R, A.SpeedMS);
    const int Last = static_cast<int>(D.GearRatios.size()) - 1;
    if (A.Gear == "auto" || A.Gear == "config")
    {
        const bool bConfigHolds = A.Gear == "config" && GearTopSpeedMS(D, D.Gear, R) >= A.SpeedMS;
        if (bConfigHolds)
        {
            Source = "driveline.gear of " + std::filesystem::path(Config.SourcePath).filename().string();
            return D.Gear;
        }
        if (Auto < 0)
            throw FUsageError(fmt::format("--speed {}: faster than the {}'s fastest gear holds ({:.2f} m/s in gear {})",
                                          A.SpeedMS, A.Vehicle, GearTopSpeedMS(D, Last, R), Last));
        if (A.Gear == "config")
        {
            Source = fmt::format("chosen for {:.1f} m/s: driveline.gear {} holds up to {:.2f} m/s", A.SpeedMS, D.Gear,
                                 GearTopSpeedMS(D, D.Gear, R));
            fmt::print(stderr, "note: driveline.gear = {} of {} holds up to {:.2f} m/s; gear {} drives {:.1f} m/s "
                               "(--gear N to choose)\n",
                       D.Gear, Config.SourcePath, GearTopSpeedMS(D, D.Gear, R), Auto, A.SpeedMS);
        }
        else
            Source = "--gear auto";
        return Auto;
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
                                      Gear, GearTopSpeedMS(D, Gear, R, 1.08, 1.0), A.SpeedMS, Auto));
    Source = "--gear";
    return Gear;
}

int RunDrive(const FDriveArgs& A, const FEngineOptions& Engine)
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

    FVehicleConfig Config = Tools::LoadToolVehicle(A.Vehicle, Engine.VehicleConfig);
    if (const auto Pitch = PitchStepProblem(Config.Vehicle, DtS)) // the loader checked 1/120 s (issue 24, class 6)
        throw FUsageError(*Pitch);
    ApplyFieldOptions(A, Config.FieldSoils);
    if (!std::filesystem::is_directory(Tools::ContentPath(A.Map)))
        throw FUsageError(fmt::format("--map {}: no such map folder ({})", A.Map, Tools::ContentPath(A.Map)));
    FMapFiles Map;
    std::vector<std::string> Errors;
    if (LoadMapFiles(Tools::ContentPath(A.Map), Map, Errors))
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
    if (!SurfaceName.empty())
    {
        std::string Error;
        const auto Choice = SurfaceChoiceForName(Config, SurfaceName, Error);
        if (!Choice)
            throw FUsageError(Error);
        O.Choice = *Choice;
    }
    if (!Engine.VehicleSoilClass.empty())
    {
        if (Engine.VehicleSoilClass != "auto" && !FindSoilClass(Engine.VehicleSoilClass))
            throw FUsageError(fmt::format("-VehicleSoilClass={}: valid: auto, {}", Engine.VehicleSoilClass, SoilClassIdList()));
        O.OptionClass = Engine.VehicleSoilClass;
    }
    if (!Engine.VehicleSoilTexture.empty())
    {
        O.OptionTexture = ParseSoilTexture(Engine.VehicleSoilTexture);
        if (!O.OptionTexture)
            throw FUsageError("-VehicleSoilTexture=" + Engine.VehicleSoilTexture + ": valid: fine, medium, coarse");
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
    FAcresRoute Route;
    {
        std::string Error;
        if (!MakeRoute(Points, Route, Error))
            throw FUsageError((A.RouteFile.empty() ? std::string("scenario") : A.RouteFile) + ": " + Error);
    }
    std::string GearSource;
    const int Gear = ResolveGear(A, Config, GearSource);
    FRouteFollowerParams Driver = MakeRouteFollowerParams(Config.Vehicle, A.SpeedMS, Gear);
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
    const double X0 = Points.front().XM, Y0 = Points.front().YM;
    if (bFarm)
    {
        std::string Error;
        if (!Host::MakeFarm(Config, Map, Soil, Farm, Error))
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
            for (double T = 0.0; T < A.RainBeforeH * 3600.0 - 1e-9; T += 600.0)
                Farm.Advance(std::min(600.0, A.RainBeforeH * 3600.0 - T), Rain);
            Conditions += fmt::format(", after {:g} h of rain at {:g} mm/h", A.RainBeforeH, A.RainBeforeMmH);
        }
        const FFarmSample Start = Farm.Sample(X0, Y0, StartClass, StartClass ? StartClass->FirmDensityKgM3 : 0.0);
        if (StartClass)
            Conditions = fmt::format(", {} theta {:.3f}", StartClass->Id, Start.Theta) + Conditions;
    }
    if (A.DrawbarN > 0.0)
        Conditions += fmt::format(", drawbar {:.1f} kN", A.DrawbarN / 1e3);
    if (A.bTill)
        Conditions += ", tilling";
    if (A.RainMmH > 0.0)
        Conditions += fmt::format(", rain {:g} mm/h", A.RainMmH);
    const double Yaw0 = std::atan2(Points[1].YM - Y0, Points[1].XM - X0);
    Host::FDriveHost H(Config, Map, bFarm ? &Farm : nullptr, O, X0, Y0, Yaw0);

    const std::string RouteName =
        Scenario ? Scenario->Name : std::filesystem::path(A.RouteFile).stem().string();
    const std::string Stem = "out/drive_" + (Scenario ? Scenario->Name : std::string("route"));
    // With --json, stdout holds the JSON object only; the rest goes to stderr.
    FILE* Info = A.bJson ? stderr : stdout;
    const std::string LogPath = A.bNoLog ? std::string() : A.Log.empty() ? Stem + "_session.csv" : A.Log;
    std::optional<Tools::FOutputFile> Log;
    if (!LogPath.empty())
    {
        if (const auto Dir = std::filesystem::path(LogPath).parent_path(); !Dir.empty())
            std::filesystem::create_directories(Dir);
        Log.emplace(LogPath);
        Log->print("time_s,wheel,x_m,y_m,surface_index,selection,soil_class,theta,se,density_kg_m3,cone_index_pa,"
                   "sinkage_m,rut_m,load_n,slip,fx_n,fy_n,speed_m_s\n");
    }
    static const char* Names[WheelCount] = {"FL", "FR", "RL", "RR"};
    const std::string GearText = Config.Vehicle.Driveline.Kind == EDrivelineKind::Powershift
                                     ? fmt::format("gear {} ({})", Gear, GearSource)
                                     : std::string("CVT");
    fmt::print(Info, "Drive: {} on {} from ({:.1f}, {:.1f}), {} points ({:.0f} m) at {:.1f} m/s in {}, dt {:.5f} s, "
                     "{} step, farm {}{}\n",
               A.Vehicle, A.Map, X0, Y0, Route.Points.size(), Route.LengthM(), A.SpeedMS, GearText, DtS, A.Step,
               bFarm ? "on" : "off (the vehicle keeps its own ruts)", Conditions);
    double NextReport = 10.0, NextLog = 0.0, SpeedSum = 0.0, Distance = 0.0;
    int SpeedN = 0;
    bool bReached = false;
    const double LogEveryS = 1.0 / A.LogHz;
    const double TillWidth = A.TillWidthM > 0.0 ? A.TillWidthM
                                                : Config.Vehicle.Rear.TrackM + Config.Vehicle.Rear.Tyre.WidthM;
    struct FMean { double Sinkage = 0, Ci = 0, Rut = 0, Load = 0, Slip = 0, Theta = 0; int N = 0; } Mean[WheelCount];
    FRouteFollowerState Follow;
    std::string Failure;
    while (H.TimeS < A.MaxTimeS - 1e-9)
    {
        const FRouteFollowerOutput D = UpdateRouteFollower(Driver, Route, {H.X, H.Y, H.Yaw, H.U, DtS}, Follow);
        if (Follow.Status == ERouteStatus::OffRoute)
        {
            Failure = fmt::format("the route cannot be followed: the vehicle is {:.1f} m from it at ({:.1f}, {:.1f}) "
                                  "after {:.1f} s, {:.0f} m along its {:.0f} m",
                                  std::abs(Follow.CrossTrackM), H.X, H.Y, H.TimeS, Follow.ProgressM, Route.LengthM());
            break;
        }
        if (Follow.Status == ERouteStatus::Stuck)
        {
            Failure = fmt::format("the vehicle is stuck at ({:.1f}, {:.1f}) after {:.1f} s: no progress for {:.0f} s at "
                                  "full throttle, {:.0f} m along the route's {:.0f} m",
                                  H.X, H.Y, H.TimeS, Driver.StuckTimeS, Follow.ProgressM, Route.LengthM());
            break;
        }
        if (Follow.Status == ERouteStatus::Done)
            break;
        const double X = H.X, Y = H.Y;
        // The implement's draft resists the motion (Coulomb, regularised below 0.1 m/s): it never pulls the vehicle
        // backwards.
        H.Step(D.Controls, D.SteerRad, A.DrawbarN * std::clamp(H.U / 0.1, -1.0, 1.0));
        Distance += std::hypot(H.X - X, H.Y - Y);
        if (!Inside(Extent, H.X, H.Y))
        {
            Failure = fmt::format("the vehicle left the map at ({:.1f}, {:.1f}) after {:.1f} s", H.X, H.Y, H.TimeS);
            break;
        }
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
        const bool bSteady = H.TimeS > 5.0 && H.U > 0.5 * A.SpeedMS;
        bReached = bReached || H.U >= 0.95 * A.SpeedMS;
        if (D.TargetSpeedMS >= A.SpeedMS && bReached)
            SpeedSum += H.U, ++SpeedN; // the speed held on the straight parts, once reached
        for (int I = 0; I < WheelCount; ++I)
        {
            const FWheelGround& G = H.LastGround[I];
            const FPreparedWheel& P = H.Last.Prepared[I];
            const FWheelForces& F = H.Last.Forces[I];
            const bool bSoil = G.Sample.Model == EGroundModel::SoilLibrary;
            const double Ci = bSoil ? G.Sample.Soil.ConeIndexPa : 0.0;
            if (bLogRow)
                Log->print("{:.4f},{},{:.3f},{:.3f},{},{},{},{:.5f},{:.4f},{:.1f},{:.0f},{:.6f},{:.6f},{:.1f},{:.5f},{:.1f},{:.1f},{:.4f}\n",
                      H.TimeS, Names[I], H.ContactPoints[I].X, H.ContactPoints[I].Y, G.Surface.Template->Index,
                      G.Surface.SelectionIndex(), SoilColumnLabel(G), G.Sample.Theta,
                      bSoil ? G.Sample.Soil.EffectiveSaturation : 0.0, bSoil ? G.Sample.Soil.DensityKgM3 : 0.0, Ci,
                      P.WheelDepthM, G.Sample.RutDepthM, P.LoadN, F.SlipValue, F.LongitudinalForceN, F.LateralForceN, H.U);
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
    }
    std::string LogError;
    const bool bLogWritten = !Log || Log->Close(LogError); // a failed log (a full disk) must not cost the farm state
    const double EndErrorM = std::hypot(H.X - Points.back().XM, H.Y - Points.back().YM);
    const double MeanSpeed = SpeedN ? SpeedSum / SpeedN : 0.0;
    const bool bDone = Follow.Status == ERouteStatus::Done;
    const std::string Outcome =
        !Failure.empty() ? "failed"
        : bDone          ? fmt::format("stopped {:.2f} m from the route's last point", EndErrorM)
                         : fmt::format("stopped by --max-time {:g} s at {:.0f} % of the route", A.MaxTimeS,
                                       100.0 * Follow.ProgressM / Route.LengthM());
    nlohmann::json J;
    J["vehicle"] = A.Vehicle;
    J["config"] = Config.SourcePath;
    J["route"] = RouteName;
    J["speed_asked_m_s"] = A.SpeedMS;
    J["step"] = A.Step; // fast or reference: the same bits by design (the state hash), the path named here
    J["dt_s"] = DtS;
    J["farm"] = bFarm;
    J["gear"] = Gear;
    J["time_s"] = H.TimeS;
    J["distance_m"] = Distance;
    J["route_length_m"] = Route.LengthM();
    J["end_error_m"] = EndErrorM;
    J["status"] = !Failure.empty() ? "failed" : bDone ? "done" : "max-time";
    if (SpeedN)
        J["mean_speed_m_s"] = MeanSpeed;
    J["wheels"] = nlohmann::json::array();
    fmt::print(Info, "{} after {:.1f} s, {:.1f} m driven", Outcome, H.TimeS, Distance);
    if (SpeedN)
        fmt::print(Info, ", {:.2f} m/s on the straight parts (asked {:.1f})", MeanSpeed, A.SpeedMS);
    fmt::print(Info, "\n");
    if (Mean[0].N == 0)
        fmt::print(Info, "no means: the vehicle never drove steadily (after 5 s at half the speed asked or more); "
                         "drive longer than --max-time {:g} s\n",
                   A.MaxTimeS);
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
        const FRutMap& Ruts = bFarm ? Farm.Ruts() : H.OwnRuts;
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
    const std::string StateHash = fmt::format("0x{:016x}", H.WholeStateHash());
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
    CLI::App* D = App.add_subcommand("drive", "the headless game host: a vehicle driven on the ACRE map with the farm");
    D->add_option("--vehicle", A.Vehicle, "maxxum or polaris");
    D->add_option("--route", A.RouteFile, "route file: lines x,y in metres (not with --scenario)");
    D->add_option("--scenario", A.Scenario, "a shipped scenario: f21 (the default; not with --route)");
    D->add_option("--surface", A.Surface, "mapped (default) or a template name (as -VehicleSurface=)");
    D->add_option("--farm-state", A.FarmState, "load a saved farm state");
    D->add_option("--save-farm-state", A.SaveFarmState, "save the farm state at the end (atomic)");
    D->add_option("--csv,--log", A.Log, "session log CSV (out/drive_SCENARIO_session.csv); columns: Docs/Outputs.md");
    D->add_option("--plot,--rut-map", A.RutMap, "rut map PNG (out/drive_SCENARIO_ruts.png)");
    D->add_option("--map", A.Map, "map folder (Content/Simulation/ACRE)");
    D->add_option("--speed", A.SpeedMS, "speed asked [m/s] (2), held by throttle and gear; slower in headland turns");
    D->add_option("--gear", A.Gear, "gear index, or auto (the slowest gear that holds --speed); default driveline.gear "
                                    "of the config when it holds --speed, else auto");
    D->add_option("--dt", A.Dt, "physics step [s] (1/120), a number or a fraction such as 1/240");
    D->add_option("--rain-mm-h", A.RainMmH, "rain during the drive [mm/h]");
    D->add_option("--max-time", A.MaxTimeS, "stop after this time [s] (600)");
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
    D->add_option("--farm-map-plot", A.FarmMapPlot, "its PNG (out/drive_SCENARIO_farm_KIND.png)");
    D->add_flag("--json", A.bJson, "the summary as one JSON object on stdout (the rest on stderr)");
    D->add_option("--field-texture-preset", A.FieldPresets,
                  "FIELD=CLASS: the menu's texture preset of a field (a class id or fine, medium, coarse); repeatable");
    D->add_option("--field-custom-soil", A.FieldCustomSoils,
                  "FIELD=WILTING_THETA: the menu's custom soil of a field by its wilting point [m^3/m^3]; repeatable");
    D->footer("Reads -VehicleConfig=PATH (default Content/Simulation/tractor.json; --vehicle polaris reads polaris.json "
              "beside it), the map folder (--map), and -VehicleSurface=, -VehicleSoilClass=, -VehicleSoilTexture=. "
              "Outputs and their columns: Docs/Outputs.md.");
    Commands.push_back({D, [D, &Engine] {
                            A.bLogHzGiven = D->count("--log-hz") > 0;
                            A.bRutScaleGiven = D->count("--rut-scale-cm") > 0;
                            return RunDrive(A, Engine);
                        },
                        {VehicleConfigUse(), "the soil class of every wheel, or auto (the mapped soil unit)",
                         "the surface template of every wheel, or mapped (as --surface)",
                         "the class of the texture group fine, medium or coarse for every wheel"}});
}
} // namespace Acres::Cli
