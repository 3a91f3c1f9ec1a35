#include "SweepGrid.h"

#include "AcresFileIO.h"
#include "AcresJson.h"
#include "Version.h"
#include "ToolConfig.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <mutex>
#include <sstream>
#include <system_error>
#include <thread>

namespace Acres::Tools
{
namespace
{
[[noreturn]] void Fail(const std::string& Message) { throw FDrawbarInputError(Message); }

// A user's string in a message: at most 60 characters.
std::string ShortText(const std::string& S) { return S.size() <= 60 ? S : S.substr(0, 57) + "..."; }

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

// The files LoadToolVehicle may read for a vehicle and a config (all candidates that exist: a superset is harmless).
std::vector<std::string> ConfigFilesOf(const std::string& Vehicle, const std::string& Config)
{
    namespace fs = std::filesystem;
    std::vector<std::string> Files = {ContentPath("Content/Simulation/tractor.json")};
    if (Vehicle == "polaris")
        Files.push_back(ContentPath("Content/Simulation/polaris.json"));
    if (!Config.empty())
    {
        const fs::path Given = ContentPath(Config);
        Files.push_back(Given.string());
        if (Vehicle == "polaris")
            for (const char* Beside : {"polaris.json", "tractor.json"})
                Files.push_back((Given.parent_path() / Beside).string());
    }
    return Files;
}
} // namespace

uint64_t HashText(std::string_view Text, uint64_t Seed)
{
    for (const unsigned char C : Text)
        Seed = (Seed ^ C) * 0x100000001b3ull; // FNV-1a 64
    return Seed;
}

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
            Fail(fmt::format("sweep: unknown option '{}'; valid: {}", ShortText(Key), Valid));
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
    // Checked before the grounds are built: a product of lists that passes the limit is refused, never allocated.
    uint64_t GroundCount = 1;
    for (const size_t Size : {Classes.size(), Conditions.size(), Thetas.size(), Densities.size()})
        if (__builtin_mul_overflow(GroundCount, uint64_t(Size), &GroundCount) || GroundCount > MaxSweepGrounds)
            Fail(fmt::format("sweep: more than {} grounds (classes x conditions x thetas x densities); at most {} "
                             "in one sweep: split it by its lists",
                             MaxSweepGrounds, MaxSweepGrounds));
    for (const std::string& C : Classes)
        for (const std::string& K : Conditions)
            for (const auto& T : Thetas)
                for (const auto& D : Densities)
                    G.Grounds.push_back({"", C, K, T, D});
    for (const std::string& S : G.Surfaces)
        G.Grounds.push_back({S, "", "", std::nullopt, std::nullopt});
    if (G.Vehicles.empty() || G.Configs.empty() || G.Grounds.empty())
        Fail("sweep: an empty list (--vehicle, --config, --class or --surface)");
    // Checked arithmetic: a product of list sizes that passes the limit is refused before it can wrap.
    uint64_t Points = 1;
    for (const size_t Size : {G.Vehicles.size(), G.Configs.size(), G.Grounds.size(), G.Wetness.size(),
                              G.Inflations.size(), G.Ballasts.size(), G.Speeds.size(), G.Slopes.size(), G.Inputs.size()})
        if (Size == 0 || __builtin_mul_overflow(Points, uint64_t(Size), &Points) || Points > MaxSweepPoints)
            Fail(Size == 0 ? std::string("sweep: an empty list")
                           : fmt::format("sweep: more than {} points (the product of the lists' sizes); at most {} in "
                                         "one sweep: split it by its lists",
                                         MaxSweepPoints, MaxSweepPoints));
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
    // The hash of the resolved grid: the options (sorted by name, as the map holds them) and the configs' bytes.
    uint64_t H = HashText("acres sweep grid 1");
    for (const auto& [Key, Value] : O)
        H = HashText(std::string_view(Value.data(), Value.size() + 1), HashText(std::string_view(Key.data(), Key.size() + 1), H));
    for (const std::string& V : G.Vehicles)
        for (const std::string& C : G.Configs)
            for (const std::string& File : ConfigFilesOf(V, C))
            {
                std::string Error;
                const auto Bytes = std::filesystem::is_regular_file(File) ? ReadWholeFile(File, Error) : std::nullopt;
                H = HashText(File + '\0' + (Bytes ? *Bytes : std::string("(none)")) + '\0', H);
            }
    G.Hash = H;
    return G;
}

std::map<std::string, std::string> SweepOptionsFromJson(const std::string& Text, const std::string& FileName)
{
    // The one strict reader of every Acres JSON file: no key twice, nothing after the value, a bounded depth.
    nlohmann::json J;
    std::string Error;
    if (!ParseJsonStrict(Text, FileName, J, Error))
        Fail(Error);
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
            Fail(fmt::format("{}: {}: a string, a number or a list of them, not {}", FileName, ShortText(Key),
                             ShortJson(V)));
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
    // No more threads than points (and fewer when a thread cannot be started, below).
    const size_t Threads = static_cast<size_t>(std::min<uint64_t>(uint64_t(std::max(1, Jobs)), std::max<uint64_t>(Mine, 1)));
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
        {
            try
            {
                Pool.emplace_back(Work);
            }
            catch (const std::system_error&) // no thread could be started (EAGAIN: address space, a process limit)
            {
                break; // the threads that started, and this one, share the block
            }
        }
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

FShardHeader ParseShardHeader(const std::string& Lines, const std::string& Path)
{
    FShardHeader H;
    bool bShard = false, bPoints = false, bHeader = false;
    size_t Start = 0;
    while (Start < Lines.size() && !bHeader)
    {
        const size_t End = Lines.find('\n', Start);
        const std::string Line = Lines.substr(Start, End == std::string::npos ? std::string::npos : End - Start);
        Start = End == std::string::npos ? Lines.size() : End + 1;
        if (Line.empty() || Line[0] != '#')
        {
            H.Header = Line;
            bHeader = true;
        }
        else if (Line.rfind("# shard: ", 0) == 0)
        {
            std::pair<uint64_t, uint64_t> S;
            try
            {
                S = ParseShard(Line.substr(9));
            }
            catch (const FDrawbarInputError& E)
            {
                // The option's rule, with the file it was read from (found by fuzz_shard_header).
                Fail(fmt::format("sweep-merge: {}: '# shard: {}': {}", Path, ShortText(Line.substr(9)), E.what()));
            }
            H.Shard = S.first, H.Count = S.second, bShard = true;
        }
        else if (Line.rfind("# grid: ", 0) == 0)
            H.Grid = Line.substr(8);
        else
        {
            if (Line.rfind("# points: ", 0) == 0)
            {
                const std::string Text = Line.substr(10);
                const auto [Ptr, Ec] = std::from_chars(Text.data(), Text.data() + Text.size(), H.Points);
                if (Text.empty() || Ec != std::errc() || Ptr != Text.data() + Text.size() || H.Points > MaxSweepPoints)
                    Fail(fmt::format("sweep-merge: {}: '# points: {}': must be a whole number of points 0 .. {}", Path,
                                     ShortText(Text), MaxSweepPoints));
                bPoints = true;
            }
            H.Meta += Line + "\n";
        }
    }
    if (!bShard)
        Fail(fmt::format("sweep-merge: {} has no '# shard: I/N' line (not a shard of a sweep)", Path));
    if (!bPoints)
        Fail(fmt::format("sweep-merge: {} has no '# points: N' line (not a shard of a sweep)", Path));
    if (H.Grid.empty())
        Fail(fmt::format("sweep-merge: {} has no '# grid: HASH' line (a shard of an older tool: run the shards again)",
                         Path));
    if (!bHeader || H.Header.empty())
        Fail(fmt::format("sweep-merge: {} has no column header (not a shard of a sweep)", Path));
    return H;
}

std::pair<uint64_t, uint64_t> ParseShard(const std::string& Text)
{
    const size_t Slash = Text.find('/');
    uint64_t I = 0, N = 0;
    auto Whole = [](std::string_view S, uint64_t& Out) {
        const auto [End, Ec] = std::from_chars(S.data(), S.data() + S.size(), Out); // locale-free, no sign
        return !S.empty() && Ec == std::errc() && End == S.data() + S.size();
    };
    if (Slash == std::string::npos || !Whole(std::string_view(Text).substr(0, Slash), I) ||
        !Whole(std::string_view(Text).substr(Slash + 1), N))
        N = 0;
    if (N == 0 || I >= N || N > 100000)
        Fail(fmt::format("--shard = {}: must be I/N with 0 <= I < N <= 100000 (shard I of N: every N-th point from "
                         "point I)",
                         ShortText(Text)));
    return {I, N};
}
} // namespace Acres::Tools
