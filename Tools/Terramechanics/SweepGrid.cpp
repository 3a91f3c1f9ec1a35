#include "SweepGrid.h"

#include "Version.h"
#include "ToolConfig.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <mutex>
#include <sstream>
#include <thread>

namespace Acres::Tools
{
namespace
{
[[noreturn]] void Fail(const std::string& Message) { throw FDrawbarInputError(Message); }

std::vector<std::string> SplitText(const std::string& Text)
{
    std::vector<std::string> Items;
    std::stringstream S(Text);
    for (std::string Item; std::getline(S, Item, ',');)
        if (!Item.empty())
            Items.push_back(Item);
    return Items;
}

std::vector<std::optional<double>> OptionalList(const std::map<std::string, std::string>& O, const std::string& Key)
{
    const auto It = O.find(Key);
    if (It == O.end())
        return {std::nullopt};
    std::vector<std::optional<double>> L;
    for (double V : ParseNumberList(It->second, "--" + Key))
        L.emplace_back(V);
    return L;
}

std::string OptionalText(const std::optional<double>& V) { return V ? CsvNumber(*V) : std::string(); }
} // namespace

const std::vector<std::string>& SweepOptionNames()
{
    static const std::vector<std::string> Names = {
        "vehicle", "config", "surface", "class", "condition", "theta", "density", "wetness", "inflation-kpa",
        "front-inflation-kpa", "rear-inflation-kpa", "ballast-kg", "speed", "slope-pct", "mode", "gear", "dt",
        "slips", "pulls"};
    return Names;
}

uint64_t FSweepGrid::ConditionCount() const
{
    return uint64_t(Vehicles.size()) * Configs.size() * Grounds.size() * Wetness.size() * Inflations.size() *
           Ballasts.size() * Speeds.size() * Slopes.size();
}

FDrawbarRequest FSweepGrid::Condition(uint64_t C) const
{
    // Mixed radix, the last list fastest: slope, speed, ballast, inflation, wetness, ground, config, vehicle.
    auto Digit = [&C](size_t Size) {
        const size_t D = static_cast<size_t>(C % Size);
        C /= Size;
        return D;
    };
    FDrawbarRequest Q;
    Q.SlopePct = Slopes[Digit(Slopes.size())];
    Q.SpeedMS = Speeds[Digit(Speeds.size())];
    Q.BallastKg = Ballasts[Digit(Ballasts.size())];
    const auto& Inflation = Inflations[Digit(Inflations.size())];
    Q.FrontInflationKpa = Inflation.first;
    Q.RearInflationKpa = Inflation.second;
    Q.Wetness = Wetness[Digit(Wetness.size())];
    const FGround& G = Grounds[Digit(Grounds.size())];
    Q.Surface = G.Surface;
    Q.ClassId = G.ClassId;
    Q.Condition = G.Condition;
    Q.Theta = G.Theta;
    Q.DensityMgM3 = G.DensityMgM3;
    Q.ConfigPath = Configs[Digit(Configs.size())];
    Q.Vehicle = Vehicles[Digit(Vehicles.size())];
    Q.Mode = Mode;
    Q.Gear = Gear;
    Q.DtS = DtS;
    return Q;
}

const FVehicleConfig& FSweepGrid::LoadedFor(uint64_t C) const
{
    const uint64_t Inner = ConditionCount() / (Vehicles.size() * Configs.size());
    const uint64_t Outer = C / Inner; // config + Configs.size() * vehicle
    const uint64_t Config = Outer % Configs.size(), Vehicle = Outer / Configs.size();
    return *Loaded[Vehicle * Configs.size() + Config];
}

FSweepGrid BuildSweepGrid(const std::map<std::string, std::string>& O)
{
    const std::vector<std::string>& Names = SweepOptionNames();
    for (const auto& [Key, Value] : O)
        if (std::find(Names.begin(), Names.end(), Key) == Names.end())
        {
            std::string Valid;
            for (const std::string& N : Names)
                Valid += (Valid.empty() ? "" : ", ") + N;
            Fail(fmt::format("sweep: unknown option '{}'; valid: {}", Key, Valid));
        }
    auto Text = [&O](const std::string& Key, const std::string& Default) {
        const auto It = O.find(Key);
        return It == O.end() ? Default : It->second;
    };
    FSweepGrid G;
    G.Vehicles = SplitText(Text("vehicle", "maxxum"));
    G.Configs = O.count("config") ? SplitText(O.at("config")) : std::vector<std::string>{""};
    G.Surfaces = SplitText(Text("surface", ""));
    G.Classes = SplitText(Text("class", ""));
    G.Conditions = SplitText(Text("condition", ""));
    const std::string Mode = Text("mode", "set-slip");
    if (Mode != "set-slip" && Mode != "set-pull")
        Fail(fmt::format("--mode = {}: must be set-slip or set-pull", Mode));
    G.Mode = Mode == "set-slip" ? EDrawbarMode::SetSlip : EDrawbarMode::SetPull;
    if (O.count(G.Mode == EDrawbarMode::SetSlip ? "pulls" : "slips"))
        Fail(G.Mode == EDrawbarMode::SetSlip ? "--pulls: only with --mode set-pull (set-slip takes --slips)"
                                             : "--slips: only with --mode set-slip (set-pull takes --pulls)");
    G.Inputs = G.Mode == EDrawbarMode::SetSlip ? ParseNumberList(Text("slips", "0.05:0.30:0.05"), "--slips")
                                               : ParseNumberList(Text("pulls", "0.1:0.8:0.05"), "--pulls");
    CheckDrawbarInputs(G.Mode, G.Inputs);
    G.Wetness = OptionalList(O, "wetness");
    G.Ballasts = ParseNumberList(Text("ballast-kg", "0"), "--ballast-kg");
    G.Speeds = ParseNumberList(Text("speed", "2"), "--speed");
    G.Slopes = ParseNumberList(Text("slope-pct", "0"), "--slope-pct");
    // In set-pull a powershift vehicle's speed follows its gear at full throttle; only a CVT (the Polaris) holds a
    // set speed. A grid of only Polaris configs may give --speed there (the configs' kinds are checked when loaded).
    const bool bOnlyPolaris = !G.Vehicles.empty() && std::all_of(G.Vehicles.begin(), G.Vehicles.end(),
                                                                   [](const std::string& V) { return V == "polaris"; });
    if (O.count("speed") && G.Mode == EDrawbarMode::SetPull && !bOnlyPolaris)
        Fail("--speed: with --mode set-pull only for --vehicle polaris (a CVT holds the set speed; a powershift "
             "vehicle drives at full throttle in --gear, so its speed follows)");
    if (O.count("gear") && G.Mode == EDrawbarMode::SetSlip)
        Fail("--gear: only with --mode set-pull (set-slip sets the wheel speeds, no gear is engaged)");
    if (O.count("gear") && bOnlyPolaris)
        Fail("--gear: the polaris has a CVT and no gears (its set-pull holds --speed)");
    if (O.count("gear"))
    {
        const std::vector<double> Gear = ParseNumberList(O.at("gear"), "--gear");
        if (Gear.size() != 1 || Gear[0] != std::floor(Gear[0]) || std::abs(Gear[0]) > 100)
            Fail(fmt::format("--gear = {}: one gear index", O.at("gear")));
        G.Gear = static_cast<int>(Gear[0]);
    }
    if (O.count("dt"))
    {
        const std::vector<double> Dt = ParseNumberList(O.at("dt"), "--dt");
        if (Dt.size() != 1)
            Fail(fmt::format("--dt = {}: one step [s]", O.at("dt")));
        G.DtS = Dt[0];
    }
    // The inflations: --inflation-kpa P (both axles at P), or the product of --front-inflation-kpa and
    // --rear-inflation-kpa.
    if (O.count("inflation-kpa") && (O.count("front-inflation-kpa") || O.count("rear-inflation-kpa")))
        Fail("--inflation-kpa and --front-/--rear-inflation-kpa: give one (--inflation-kpa sets both axles)");
    if (O.count("inflation-kpa"))
        for (double P : ParseNumberList(O.at("inflation-kpa"), "--inflation-kpa"))
            G.Inflations.emplace_back(P, P);
    else
        for (const auto& F : OptionalList(O, "front-inflation-kpa"))
            for (const auto& R : OptionalList(O, "rear-inflation-kpa"))
                G.Inflations.emplace_back(F, R);
    // The grounds: the classes in their conditions, water contents and densities, then the surfaces.
    const auto Thetas = OptionalList(O, "theta"), Densities = OptionalList(O, "density");
    std::vector<std::string> Classes = G.Classes, Conditions = G.Conditions;
    const bool bSoilOptions = !Conditions.empty() || O.count("theta") || O.count("density");
    if (Classes.empty() && !G.Surfaces.empty() && bSoilOptions)
        Fail("sweep: --condition, --theta or --density with --surface and no --class: a surface template sets its "
             "own water and density; give --class for the soil grounds they are meant for");
    if (Classes.empty() && G.Surfaces.empty())
        Classes = {""};
    if (Conditions.empty())
        Conditions = {""};
    for (const std::string& C : Classes)
        for (const std::string& K : Conditions)
            for (const auto& T : Thetas)
                for (const auto& D : Densities)
                    G.Grounds.push_back({"", C, K, T, D});
    for (const std::string& S : G.Surfaces)
        G.Grounds.push_back({S, "", "", std::nullopt, std::nullopt});
    if (G.Vehicles.empty() || G.Configs.empty() || G.Grounds.empty())
        Fail("sweep: an empty list (--vehicle, --config, --class or --surface)");
    if (G.PointCount() > 100000000ull)
        Fail(fmt::format("sweep: {} points; at most 100000000 in one sweep", G.PointCount()));
    // Read every configuration once, then resolve every condition once: a bad value stops the sweep here.
    for (const std::string& V : G.Vehicles)
        for (const std::string& C : G.Configs)
        {
            if (V != "maxxum" && V != "polaris")
                Fail(fmt::format("--vehicle = {}: must be maxxum or polaris", V));
            G.Loaded.push_back(std::make_shared<const FVehicleConfig>(LoadToolVehicle(V, C)));
        }
    for (uint64_t C = 0; C < G.ConditionCount(); ++C)
        ResolveDrawbar(G.Condition(C), &G.LoadedFor(C));
    return G;
}

std::map<std::string, std::string> SweepOptionsFromJson(const std::string& Text, const std::string& FileName)
{
    nlohmann::json J;
    try
    {
        J = nlohmann::json::parse(Text);
    }
    catch (const nlohmann::json::exception& E)
    {
        Fail(fmt::format("{}: not valid JSON: {}", FileName, E.what()));
    }
    if (!J.is_object())
        Fail(fmt::format("{}: must be an object of sweep options, e.g. {{\"class\": [\"loam\", \"clay\"]}}", FileName));
    std::map<std::string, std::string> O;
    for (const auto& Item : J.items())
    {
        // (no structured binding: clang 14, the fuzz preset's, cannot capture one in the lambda below)
        const std::string Key = Item.key();
        const nlohmann::json& Value = Item.value();
        // "front_inflation_kpa" and "front-inflation-kpa" alike.
        std::string Name = Key;
        std::replace(Name.begin(), Name.end(), '_', '-');
        auto One = [&](const nlohmann::json& V) -> std::string {
            if (V.is_string())
                return V.get<std::string>();
            if (V.is_number())
                return CsvNumber(V.get<double>());
            Fail(fmt::format("{}: {}: a string, a number or a list of them", FileName, Key));
        };
        std::string S;
        if (Value.is_array())
            for (const auto& V : Value)
                S += (S.empty() ? "" : ",") + One(V);
        else
            S = One(Value);
        O[Name] = S;
    }
    return O;
}

std::string SweepHeader()
{
    return "point,vehicle,config,surface,class,condition,theta,density,wetness,front_inflation_kpa,"
           "rear_inflation_kpa,ballast_kg,speed,slope_pct,mode,gear,dt,set_slip,set_pull_ratio,"
           // the outputs: the resolved condition, then the point
           "config_file,ground,soil_class,soil_theta,density_kg_m3,effective_saturation,tyre_front_inflation_kpa,"
           "tyre_rear_inflation_kpa,mass_kg,brixius_outside_range," +
           DrawbarPointHeader();
}

std::string SweepRow(const FSweepGrid& G, uint64_t Point, const FResolvedDrawbar& R, const Bench::FDrawbarPoint& P)
{
    const FDrawbarRequest& Q = R.Request;
    const double Input = G.Inputs[Point % G.Inputs.size()];
    const bool bSlip = Q.Mode == EDrawbarMode::SetSlip;
    return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},", Point, CsvText(Q.Vehicle),
                       CsvText(Q.ConfigPath), CsvText(Q.Surface), CsvText(Q.ClassId), CsvText(Q.Condition),
                       OptionalText(Q.Theta), OptionalText(Q.DensityMgM3), OptionalText(Q.Wetness),
                       OptionalText(Q.FrontInflationKpa), OptionalText(Q.RearInflationKpa), CsvNumber(Q.BallastKg),
                       CsvNumber(Q.SpeedMS), CsvNumber(Q.SlopePct), bSlip ? "set-slip" : "set-pull",
                       Q.Gear >= 0 ? fmt::format("{}", Q.Gear) : std::string(), CsvNumber(Q.DtS),
                       bSlip ? CsvNumber(Input) : std::string(), bSlip ? std::string() : CsvNumber(Input)) +
           fmt::format("{},{},{},{},{},{},{},{},{},{},", CsvText(R.ConfigFile), CsvText(R.Ground), CsvText(R.ClassId),
                       CsvNumber(R.Theta), CsvNumber(R.DensityKgM3), CsvNumber(R.EffectiveSaturation),
                       CsvNumber(R.FrontInflationKpa), CsvNumber(R.RearInflationKpa),
                       CsvNumber(R.Config.Vehicle.MassKg), CsvText(R.BrixiusOutsideRange)) +
           DrawbarPointRow(P);
}

void RunSweep(const FSweepGrid& G, uint64_t Shard, uint64_t ShardCount, int Jobs,
              const std::function<void(uint64_t, const std::string&)>& Row,
              const std::function<void(const FSweepProgress&)>& Progress)
{
    const uint64_t Total = G.PointCount();
    const uint64_t Mine = Total > Shard ? (Total - Shard + ShardCount - 1) / ShardCount : 0;
    const size_t Threads = static_cast<size_t>(std::max(1, Jobs));
    // Blocks of points: the threads take points of a block by an atomic counter, the calling thread writes the
    // block in order, then the next block starts. A point depends on nothing but its index.
    const uint64_t Block = 64 * Threads;
    const auto Start = std::chrono::steady_clock::now();
    auto Elapsed = [&Start] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - Start).count();
    };
    double LastReport = 0.0;
    std::vector<std::string> Rows(static_cast<size_t>(std::min<uint64_t>(Block, std::max<uint64_t>(Mine, 1))));
    for (uint64_t From = 0; From < Mine; From += Block)
    {
        const uint64_t Count = std::min(Block, Mine - From);
        std::atomic<uint64_t> Next{0};
        std::exception_ptr Error;
        std::mutex ErrorLock;
        auto Work = [&] {
            // The resolved condition is kept while consecutive points share it (the slips of one condition).
            uint64_t Condition = UINT64_MAX;
            std::optional<FResolvedDrawbar> Run;
            for (uint64_t K; (K = Next.fetch_add(1)) < Count;)
            {
                try
                {
                    const uint64_t Point = Shard + (From + K) * ShardCount;
                    const uint64_t C = Point / G.Inputs.size();
                    if (C != Condition || !Run)
                    {
                        Run = ResolveDrawbar(G.Condition(C), &G.LoadedFor(C));
                        Condition = C;
                    }
                    const double Input = G.Inputs[Point % G.Inputs.size()];
                    const double Value = G.Mode == EDrawbarMode::SetSlip ? Input : Input * Run->Config.Vehicle.WeightN();
                    Rows[static_cast<size_t>(K)] = SweepRow(G, Point, *Run, RunDrawbarPoint(*Run, Value));
                }
                catch (...)
                {
                    const std::lock_guard<std::mutex> Lock(ErrorLock);
                    Error = std::current_exception();
                    Next = Count;
                }
            }
        };
        std::vector<std::thread> Pool;
        for (size_t T = 1; T < Threads; ++T)
            Pool.emplace_back(Work);
        Work();
        for (std::thread& T : Pool)
            T.join();
        if (Error)
            std::rethrow_exception(Error);
        for (uint64_t K = 0; K < Count; ++K)
            Row(Shard + (From + K) * ShardCount, Rows[static_cast<size_t>(K)]);
        const double Now = Elapsed();
        if (Progress && (Now - LastReport >= 1.0 || From + Count == Mine))
        {
            LastReport = Now;
            Progress({From + Count, Mine, Now});
        }
    }
    if (Progress && Mine == 0)
        Progress({0, 0, Elapsed()});
}

std::string SweepMetadata(const std::string& Command, uint64_t Points)
{
    return fmt::format("# terramechanics sweep, version {}\n# git commit: {}\n# command: {}\n# points: {}\n",
                       Tools::ToolVersion(), Tools::GitCommit, Command, Points);
}

std::pair<uint64_t, uint64_t> ParseShard(const std::string& Text)
{
    const size_t Slash = Text.find('/');
    uint64_t I = 0, N = 0;
    try
    {
        if (Slash == std::string::npos || Text.find_first_not_of("0123456789/") != std::string::npos)
            throw std::invalid_argument("form");
        I = std::stoull(Text.substr(0, Slash));
        N = std::stoull(Text.substr(Slash + 1));
    }
    catch (const std::exception&)
    {
        N = 0;
    }
    if (N == 0 || I >= N || N > 100000)
        Fail(fmt::format("--shard = {}: must be I/N with 0 <= I < N <= 100000 (shard I of N: every N-th point from "
                         "point I)",
                         Text));
    return {I, N};
}
} // namespace Acres::Tools
