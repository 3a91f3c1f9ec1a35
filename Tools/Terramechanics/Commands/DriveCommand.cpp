// drive: the headless game host on the ACRE map with the farm runtime; writes the session log and the rut map.
#include "AcreMap.h"
#include "Commands.h"
#include "DriveHost.h"
#include "Plot.h"
#include "ToolConfig.h"

#include <filesystem>
#include <fmt/core.h>
#include <fmt/os.h>
#include <fstream>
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
    int Gear = 3;
    bool bNoFarm = false;
};

Host::FRoute ReadRoute(const std::string& Path, double Speed, int Gear)
{
    std::ifstream In(Path);
    if (!In)
        throw FUsageError(Path + ": cannot open the route file");
    Host::FRoute R;
    R.SpeedMS = Speed;
    R.Gear = Gear;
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
        R.Points.push_back({X, Y});
    }
    if (R.Points.size() < 2)
        throw FUsageError(Path + ": a route needs at least two points");
    return R;
}

void RenderRutMap(const FRutMap& Ruts, const std::string& Png, const std::string& Title)
{
    int64_t MinX = INT64_MAX, MinY = INT64_MAX, MaxX = INT64_MIN, MaxY = INT64_MIN;
    for (const auto& [Key, C] : Ruts.AllChunks())
    {
        int64_t Cx = 0, Cy = 0;
        FRutMap::ChunkCoords(Key, Cx, Cy);
        MinX = std::min(MinX, Cx), MaxX = std::max(MaxX, Cx), MinY = std::min(MinY, Cy), MaxY = std::max(MaxY, Cy);
    }
    if (Ruts.AllChunks().empty())
        MinX = MinY = MaxX = MaxY = 0; // an empty map: one chunk of zeros
    const int64_t N = FRutMap::ChunkCells;
    const int64_t W = std::min<int64_t>((MaxX - MinX + 1) * N, 4000), H = std::min<int64_t>((MaxY - MinY + 1) * N, 4000);
    const std::string Data = Png + ".dat";
    {
        auto Out = fmt::output_file(Data);
        Out.print("# x_m y_m rut_cm\n");
        for (int64_t R = 0; R < H; ++R)
        {
            for (int64_t C = 0; C < W; ++C)
            {
                const double X = (static_cast<double>(MinX * N + C) + 0.5) * RutCellM;
                const double Y = (static_cast<double>(MinY * N + R) + 0.5) * RutCellM;
                Out.print("{:.3f} {:.3f} {:.3f}\n", X, Y, Ruts.DepthAt(X, Y) * 100.0);
            }
            Out.print("\n");
        }
    }
    Tools::FPlot Plot;
    Plot.Title = Title;
    Plot.XLabel = "x east [m]";
    Plot.YLabel = "y north [m]";
    Plot.DataPath = Data;
    Plot.Series = {{"rut depth [cm]", 1, 2, "image", "x1y1", "1:2:3"}};
    const double Aspect = static_cast<double>(H) / static_cast<double>(W);
    Plot.Extra = std::string(Aspect > 0.25 && Aspect < 4.0 ? "set size ratio -1\n" : "set size ratio 0.4\n") +
                 "set format y '%.1f'\nset palette defined (0 '#f2ead8', 0.3 '#c8a46e', 0.7 '#7a4a1c', 1.0 '#2b1a08')\n"
                 "set cblabel 'rut depth [cm]'\nset key off";
    Plot.WidthPx = 1200;
    Plot.HeightPx = 500;
    std::string Error;
    if (!Tools::RenderPlot(Plot, Png, Error))
        throw std::runtime_error(Error);
}

int RunDrive(const FDriveArgs& A, const FEngineOptions& Engine)
{
    const FVehicleConfig Config = Tools::LoadToolVehicle(A.Vehicle, Engine.VehicleConfig);
    FMapFiles Map;
    std::vector<std::string> Errors;
    if (!LoadMapFiles(Tools::ContentPath(A.Map), Map, Errors))
    {
        std::string Text;
        for (const std::string& E : Errors)
            Text += E + "\n";
        throw Tools::FConfigError(Text);
    }
    Host::FHostOptions O;
    O.Weather.RainMmH = A.RainMmH;
    if (A.Step != "fast" && A.Step != "reference")
        throw FUsageError("--step " + A.Step + ": valid: fast, reference");
    O.Step = A.Step == "reference" ? EStepPath::Reference : EStepPath::Fast;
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
    // The route: a file, a scenario, or the shipped f21.
    std::optional<Host::FScenario> Scenario;
    Host::FRoute Route;
    if (!A.RouteFile.empty())
        Route = ReadRoute(A.RouteFile, A.SpeedMS, A.Gear);
    else
    {
        const std::string Name = A.Scenario.empty() ? "f21" : A.Scenario;
        Scenario = Host::FindScenario(Name);
        if (!Scenario)
            throw FUsageError(fmt::format("unknown scenario '{}'; valid scenarios: f21", Name));
        Route = Scenario->Route;
    }
    // The farm: built from the map; a saved state replaces it; the scenario sets its field's water.
    FAcresFarmRuntime Farm;
    FSoilSelectionContext Soil;
    Soil.Soil = &Config.Soil;
    Soil.OptionClass = O.OptionClass;
    Soil.OptionTexture = O.OptionTexture;
    Soil.Map = Map.bHasPolygons ? &Map.Polygons : nullptr;
    Soil.Units = Map.SoilUnits.Units.empty() ? nullptr : &Map.SoilUnits;
    const bool bFarm = !A.bNoFarm;
    if (bFarm)
    {
        std::string Error;
        if (!Host::MakeFarm(Config, Map, Soil, Farm, Error))
            throw std::runtime_error(Error);
        if (Scenario && Scenario->Theta >= 0.0)
            Farm.SetTheta(Scenario->FieldMinX, Scenario->FieldMinY, Scenario->FieldMaxX, Scenario->FieldMaxY, Scenario->Theta);
        if (!A.FarmState.empty() && !Farm.Load(A.FarmState, Error))
            throw FUsageError("--farm-state: " + Error + " (the file is refused; nothing was loaded)");
    }
    const double X0 = Route.Points.front().X, Y0 = Route.Points.front().Y;
    const double Yaw0 = std::atan2(Route.Points[1].Y - Y0, Route.Points[1].X - X0);
    Host::FDriveHost H(Config, Map, bFarm ? &Farm : nullptr, O, X0, Y0, Yaw0);

    const std::string Stem = "out/drive_" + (Scenario ? Scenario->Name : std::string("route"));
    const std::string LogPath = A.Log.empty() ? Stem + "_session.csv" : A.Log;
    if (const auto Dir = std::filesystem::path(LogPath).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
    auto Log = fmt::output_file(LogPath);
    Log.print("time_s,wheel,x_m,y_m,surface_index,selection,soil_class,theta,se,density_kg_m3,cone_index_pa,"
              "sinkage_m,rut_m,load_n,slip,fx_n,fy_n,speed_m_s\n");
    static const char* Names[WheelCount] = {"FL", "FR", "RL", "RR"};
    fmt::print("Drive: {} on {} from ({:.1f}, {:.1f}), {} points at {:.1f} m/s, farm {}\n", A.Vehicle, A.Map, X0, Y0,
               Route.Points.size(), Route.SpeedMS, bFarm ? "on" : "off (the vehicle keeps its own ruts)");
    size_t Next = 1;
    double NextReport = 10.0;
    struct FMean { double Sinkage = 0, Ci = 0, Rut = 0, Load = 0, Slip = 0, Theta = 0; int N = 0; } Mean[WheelCount];
    while (H.TimeS < A.MaxTimeS)
    {
        const Host::FDriverOutput D = Host::FollowRoute(H, Route, Next);
        if (D.bDone)
            break;
        H.Step(D.Controls, D.SteerRad);
        for (int I = 0; I < WheelCount; ++I)
        {
            const FWheelGround& G = H.LastGround[I];
            const FPreparedWheel& P = H.Last.Prepared[I];
            const FWheelForces& F = H.Last.Forces[I];
            const bool bSoil = G.Sample.Model == EGroundModel::SoilLibrary;
            const double Ci = bSoil ? G.Sample.Soil.ConeIndexPa : 0.0;
            Log.print("{:.4f},{},{:.3f},{:.3f},{},{},{},{:.5f},{:.4f},{:.1f},{:.0f},{:.6f},{:.6f},{:.1f},{:.5f},{:.1f},{:.1f},{:.4f}\n",
                      H.TimeS, Names[I], H.ContactPoints[I].X, H.ContactPoints[I].Y, G.Surface.Template->Index,
                      G.Surface.SelectionIndex(), G.Class ? G.Class->Id : (bSoil ? "" : "hard"), G.Sample.Theta,
                      bSoil ? G.Sample.Soil.EffectiveSaturation : 0.0, bSoil ? G.Sample.Soil.DensityKgM3 : 0.0, Ci,
                      P.WheelDepthM, G.Sample.RutDepthM, P.LoadN, F.SlipValue, F.LongitudinalForceN, F.LateralForceN, H.U);
            if (H.TimeS > 15.0 && H.U > 0.5 * Route.SpeedMS)
            {
                FMean& Mn = Mean[I];
                Mn.Sinkage += P.WheelDepthM, Mn.Ci += Ci, Mn.Rut += G.Sample.RutDepthM, Mn.Load += P.LoadN;
                Mn.Slip += F.SlipValue, Mn.Theta += G.Sample.Theta, ++Mn.N;
            }
        }
        if (H.TimeS >= NextReport)
        {
            fmt::print(stderr, "  t {:5.1f} s  x {:7.1f}  y {:7.1f}  speed {:4.2f} m/s\n", H.TimeS, H.X, H.Y, H.U);
            NextReport += 10.0;
        }
    }
    Log.close();
    fmt::print("{:>5} {:>8} {:>9} {:>9} {:>9} {:>8} {:>8}\n", "wheel", "theta", "sinkage", "rut", "CI", "load", "slip");
    fmt::print("{:>5} {:>8} {:>9} {:>9} {:>9} {:>8} {:>8}\n", "", "-", "cm", "cm", "MPa", "kN", "-");
    for (int I = 0; I < WheelCount; ++I)
    {
        const FMean& Mn = Mean[I];
        const double N = std::max(1, Mn.N);
        fmt::print("{:>5} {:8.4f} {:9.3f} {:9.3f} {:9.3f} {:8.2f} {:8.4f}\n", Names[I], Mn.Theta / N, Mn.Sinkage / N * 100,
                   Mn.Rut / N * 100, Mn.Ci / N / 1e6, Mn.Load / N / 1e3, Mn.Slip / N);
    }
    fmt::print("wrote {} ({:.1f} s driven)\n", LogPath, H.TimeS);
    if (bFarm && !A.SaveFarmState.empty())
    {
        std::string Error;
        if (!Farm.Save(A.SaveFarmState, Error))
            throw std::runtime_error(Error);
        fmt::print("wrote {}\n", A.SaveFarmState);
    }
    const std::string RutPng = A.RutMap.empty() ? Stem + "_ruts.png" : A.RutMap;
    if (const auto Dir = std::filesystem::path(RutPng).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
    RenderRutMap(bFarm ? Farm.Ruts() : H.OwnRuts, RutPng,
                 fmt::format("Ruts after the drive ({}), 0.25 m cells", Scenario ? Scenario->Name : A.RouteFile));
    fmt::print("wrote {}\n", RutPng);
    // The last line: the whole state at the end (vehicle, driveline, ruts, farm), the same for both --step paths.
    fmt::print("state hash 0x{:016x}\n", H.WholeStateHash());
    return 0;
}
} // namespace

void AddDriveCommand(CLI::App& App, std::vector<FCommand>& Commands, const FEngineOptions& Engine)
{
    static FDriveArgs A;
    CLI::App* D = App.add_subcommand("drive", "the headless game host: a vehicle driven on the ACRE map with the farm");
    D->add_option("--vehicle", A.Vehicle, "maxxum or polaris");
    D->add_option("--route", A.RouteFile, "route file: lines x,y in metres");
    D->add_option("--scenario", A.Scenario, "a shipped scenario: f21 (the default)");
    D->add_option("--surface", A.Surface, "mapped (default) or a template name (as -VehicleSurface=)");
    D->add_option("--farm-state", A.FarmState, "load a saved farm state");
    D->add_option("--save-farm-state", A.SaveFarmState, "save the farm state at the end (atomic)");
    D->add_option("--log", A.Log, "session log CSV (out/drive_SCENARIO_session.csv)");
    D->add_option("--rut-map", A.RutMap, "rut map PNG (out/drive_SCENARIO_ruts.png)");
    D->add_option("--map", A.Map, "map folder (Content/Simulation/ACRE)");
    D->add_option("--speed", A.SpeedMS, "route speed [m/s] (2)");
    D->add_option("--gear", A.Gear, "gear index of the Maxxum (3)");
    D->add_option("--rain-mm-h", A.RainMmH, "rain during the drive [mm/h]");
    D->add_option("--max-time", A.MaxTimeS, "stop after this time [s] (600)");
    D->add_option("--step", A.Step, "fast (default) or reference: StepWheels or StepWheelsReference (the same bits)");
    D->add_flag("--no-farm", A.bNoFarm, "without the farm runtime: the vehicle keeps its own rut map");
    Commands.push_back({D, [&Engine] { return RunDrive(A, Engine); }});
}
} // namespace Acres::Cli
