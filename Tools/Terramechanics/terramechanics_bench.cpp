// terramechanics_bench: Google Benchmark timings of the model, reported per call and per wheel step, with a floor
// of 10 pow and 10 exp in one dependent chain measured in the same run (the least a wheel step needs).
// Each benchmark reports the median and the minimum of its repetitions (the machine is shared):
//   Tools/Terramechanics/terramechanics_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include "AcreMap.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"
#include "DrawbarRun.h"
#include "DriveHost.h"
#include "ToolConfig.h"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cmath>
#include <fmt/core.h>
#include <memory>

using namespace Acres;

namespace
{
struct FWorld
{
    FVehicleConfig Config;
    FMapFiles Map;
    FAcresFarmRuntime Farm;
    FSoilSelectionContext Soil;
    FWorld()
    {
        Config = Tools::LoadToolVehicle("maxxum");
        std::vector<std::string> Errors;
        LoadMapFiles(Tools::ContentPath("Content/Simulation/ACRE"), Map, Errors);
        Soil.Soil = &Config.Soil;
        Soil.Map = &Map.Polygons;
        Soil.Units = &Map.SoilUnits;
        std::string Error;
        Host::MakeFarm(Config, Map, Soil, Farm, Error);
        const Host::FScenario S = *Host::FindScenario("f21");
        Farm.SetTheta(S.FieldMinX, S.FieldMinY, S.FieldMaxX, S.FieldMaxY, S.Theta);
    }
};

FWorld& World()
{
    static FWorld W;
    return W;
}

// Every benchmark reports the same counters (the CSV reporter needs one header): per wheel and per vehicle step
// where they apply (0 elsewhere), and the memory figures of the farm benchmark.
void SetCounters(benchmark::State& State, double WheelsPerIteration, double VehiclesPerIteration)
{
    const double Iterations = static_cast<double>(State.iterations());
    auto PerItem = [&](double Items) {
        return Items > 0.0 ? benchmark::Counter(Iterations * Items, benchmark::Counter::kIsRate | benchmark::Counter::kInvert)
                           : benchmark::Counter(0.0);
    };
    State.counters["s_per_wheel"] = PerItem(WheelsPerIteration);
    State.counters["s_per_vehicle"] = PerItem(VehiclesPerIteration);
    for (const char* Name : {"farm_state_mb", "saved_state_mb", "rut_bytes_per_m2_driven", "track_area_m2", "cells"})
        if (!State.counters.count(Name))
            State.counters[Name] = 0.0;
}

const FSoilState& F21State()
{
    static const FSoilState S = SoilStateAt(*FindSoilClass("silt_loam"), 0.2242, 1450.0);
    return S;
}

// Vehicles driving east across the fields, restarted at the field's west edge (checked once a second of game time:
// a pass over the fleet that touches every host costs a cache miss per vehicle).
struct FFleet
{
    Host::FDriveFleet Vehicles;
    std::vector<double> StartX;
    int StepsSinceWrap = 0;
    explicit FFleet(int Count)
    {
        for (int I = 0; I < Count; ++I)
        {
            const int Row = 1 + I % 6, Col = 1 + (I / 6) % 6;
            const AcreMap::FBox B = AcreMap::FieldBox(Row, Col);
            const double Y = B.MinY + 20.0 + 3.0 * ((I / 36) % 110);
            StartX.push_back(B.MinX + 30.0);
            Host::FHostOptions O;
            O.bAdvanceFarm = false; // the farm's water step is its own benchmark (BM_FarmAdvance)
            Vehicles.Add(std::make_unique<Host::FDriveHost>(World().Config, World().Map, &World().Farm, O,
                                                            StartX.back(), Y, 0.0))
                .U = 2.0;
        }
    }
    static FDriveControls Controls()
    {
        FDriveControls C;
        C.Gear = 3;
        C.Throttle = 0.9;
        return C;
    }
    void Wrap()
    {
        if (++StepsSinceWrap < 120)
            return;
        StepsSinceWrap = 0;
        for (size_t I = 0; I < Vehicles.Size(); ++I)
            if (Vehicles[I].X > StartX[I] + 300.0)
                Vehicles[I].X = StartX[I];
    }
    void Step()
    {
        Vehicles.Step(Controls(), 0.0);
        Wrap();
    }
    // The same step with the wheels batched (StepWheelsBatch) in blocks of BlockVehicles vehicles.
    void StepBatched(size_t BlockVehicles)
    {
        Vehicles.StepBatched(Controls(), 0.0, 0.0, BlockVehicles);
        Wrap();
    }
};
} // namespace

// The machine is shared: besides the median of the repetitions, their minimum (the run least disturbed by the
// neighbours, the best estimate of the cost itself).
double MinOf(const std::vector<double>& Values) { return *std::min_element(Values.begin(), Values.end()); }

static void BM_Floor(benchmark::State& State)
{
    double X = 1.2345;
    for (auto _ : State)
    {
        for (int I = 0; I < 10; ++I)
            X = std::pow(X, 0.87) + 0.5;
        for (int I = 0; I < 10; ++I)
            X = std::exp(-X) + 1.0;
        benchmark::DoNotOptimize(X);
    }
    SetCounters(State, 0.0, 0.0);
}
BENCHMARK(BM_Floor)->ComputeStatistics("min", MinOf);

static void BM_SoilStateAt(benchmark::State& State)
{
    const FSoilClass& C = *FindSoilClass("silt_loam");
    double Theta = 0.2242;
    for (auto _ : State)
    {
        Theta = Theta > 0.3 ? 0.2242 : Theta + 1e-6;
        benchmark::DoNotOptimize(SoilStateAt(C, Theta, 1450.0, 0.0, 0.0));
    }
    SetCounters(State, 0.0, 0.0);
}
BENCHMARK(BM_SoilStateAt)->ComputeStatistics("min", MinOf);

static void BM_TyreOnSoil(benchmark::State& State)
{
    const FTyreParams T = FTyreParams::MaxxumRear();
    double N = 17120.0;
    for (auto _ : State)
    {
        N = N > 18000.0 ? 17120.0 : N + 0.1;
        benchmark::DoNotOptimize(TyreOnSoil(F21State(), T, N, 0.05, 0.0, 0.35));
    }
    SetCounters(State, 0.0, 0.0);
}
BENCHMARK(BM_TyreOnSoil)->ComputeStatistics("min", MinOf);

static void BM_PrepareWheel(benchmark::State& State)
{
    const FWheelParams W = MakeVehicleWheels(World().Config.Vehicle).Params[RL];
    FGroundSample G;
    G.Model = EGroundModel::SoilLibrary;
    G.Soil = F21State();
    FWheelKinematics K;
    K.VxMS = 2.0;
    K.CompressionM = StaticCompressionM(W) + 0.011;
    FWheelState S;
    for (auto _ : State)
    {
        K.CompressionM += 1e-9;
        benchmark::DoNotOptimize(PrepareWheel(W, G, K, S, DefaultStepS));
    }
    SetCounters(State, 0.0, 0.0);
}
BENCHMARK(BM_PrepareWheel)->ComputeStatistics("min", MinOf);

// One whole step of one Maxxum on F21 with the farm: surface sample, farm sample, soil state, prepare, driveline,
// settle, rut update, for four wheels; reported per wheel.
static void BM_WheelStep(benchmark::State& State)
{
    FFleet Fleet(1);
    for (int I = 0; I < 240; ++I)
        Fleet.Step();
    for (auto _ : State)
        Fleet.Step();
    SetCounters(State, WheelCount, 1.0);
}
BENCHMARK(BM_WheelStep)->Unit(benchmark::kNanosecond)->ComputeStatistics("min", MinOf);

// The same step with StepWheelsReference (the plain sequence of the spec's laws: no cache, no shortcut), the ground
// looked up afresh and the ruts pressed without hints or memos: what the fast step's caches buy.
static void BM_WheelStepReference(benchmark::State& State)
{
    Host::FHostOptions O;
    O.bAdvanceFarm = false;
    O.Step = EStepPath::Reference;
    const AcreMap::FBox B = AcreMap::FieldBox(1, 1);
    Host::FDriveHost H(World().Config, World().Map, &World().Farm, O, B.MinX + 30.0, B.MinY + 20.0, 0.0);
    H.U = 2.0;
    int Steps = 0;
    for (auto _ : State)
    {
        H.Step(FFleet::Controls(), 0.0);
        if (++Steps % 120 == 0 && H.X > B.MinX + 330.0)
            H.X = B.MinX + 30.0;
    }
    SetCounters(State, WheelCount, 1.0);
}
BENCHMARK(BM_WheelStepReference)->Unit(benchmark::kNanosecond)->ComputeStatistics("min", MinOf);

// One Maxxum on ground that changes under every wheel in every step: F21 with a water content drawn at random for
// each 4 m cell (0.16 to 0.34 m^3/m^3, so the blend of the four cells around a wheel changes with every 1.7 cm it
// moves) and random ruts of 1 to 8 cm across the field (the density below the rut changes from cell to cell): the
// soil state is computed again almost every step, and the flexible sinkage's cache misses with it.
struct FVariedGround
{
    FAcresFarmRuntime Farm = World().Farm;
    AcreMap::FBox Field = AcreMap::FieldBox(2, 1);
    FVariedGround()
    {
        uint64_t Seed = 12345;
        auto Next = [&] { // a small LCG: the same field on every run
            Seed = Seed * 6364136223846793005ull + 1442695040888963407ull;
            return static_cast<double>(Seed >> 11) / 9007199254740992.0;
        };
        for (double X = std::floor(Field.MinX / 4.0) * 4.0; X < Field.MaxX; X += 4.0)
            for (double Y = std::floor(Field.MinY / 4.0) * 4.0; Y < Field.MaxY; Y += 4.0)
                Farm.SetTheta(X + 0.5, Y + 0.5, X + 3.5, Y + 3.5, 0.16 + 0.18 * Next());
        for (int I = 0; I < 40000; ++I)
            Farm.Wheel(Field.MinX + (Field.MaxX - Field.MinX) * Next(), Field.MinY + (Field.MaxY - Field.MinY) * Next(),
                       3.2 * Next(), 0.2, 0.2, 0.5, (0.01 + 0.07 * Next()) / RutShare);
    }
};

static void BM_WheelStepVariedGround(benchmark::State& State)
{
    static FVariedGround Ground;
    FAcresFarmRuntime Farm = Ground.Farm; // this run's ruts stay out of the next run's field
    Host::FHostOptions O;
    O.bAdvanceFarm = false;
    const double StartX = Ground.Field.MinX + 30.0, Y = 0.5 * (Ground.Field.MinY + Ground.Field.MaxY);
    Host::FDriveHost H(World().Config, World().Map, &Farm, O, StartX, Y, 0.0);
    H.U = 2.0;
    int Steps = 0;
    for (auto _ : State)
    {
        H.Step(FFleet::Controls(), 0.0);
        if (++Steps % 120 == 0 && H.X > StartX + 300.0)
            H.X = StartX;
    }
    SetCounters(State, WheelCount, 1.0);
}
BENCHMARK(BM_WheelStepVariedGround)->Unit(benchmark::kNanosecond)->ComputeStatistics("min", MinOf);

// The whole step of many vehicles, one by one or with their wheels batched (StepWheelsBatch, in blocks of the second
// argument's vehicles): per wheel and per vehicle.
static void VehicleStep(benchmark::State& State, bool bBatched)
{
    FFleet Fleet(static_cast<int>(State.range(0)));
    const size_t Block = bBatched ? static_cast<size_t>(State.range(1)) : 0;
    for (int I = 0; I < 120; ++I)
        bBatched ? Fleet.StepBatched(Block) : Fleet.Step();
    for (auto _ : State)
        bBatched ? Fleet.StepBatched(Block) : Fleet.Step();
    const double Vehicles = static_cast<double>(State.range(0));
    SetCounters(State, Vehicles * WheelCount, Vehicles);
}
static void BM_VehicleStep(benchmark::State& State) { VehicleStep(State, false); }
static void BM_VehicleStepBatched(benchmark::State& State) { VehicleStep(State, true); }
BENCHMARK(BM_VehicleStep)
    ->Arg(1)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", MinOf);
BENCHMARK(BM_VehicleStepBatched)
    ->Args({100, 16})
    ->Args({1000, 16})
    ->Args({1000, 1000})
    ->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", MinOf);

// The wheel physics alone (prepare with its bisection, driveline, settle) for many vehicles whose ground was sampled:
// one by one (the runtime's StepWheelsAlone) and batched (StepWheelsBatch, the bisections interleaved).
static void WheelPhysics(benchmark::State& State, bool bBatched)
{
    FFleet Fleet(static_cast<int>(State.range(0)));
    for (int I = 0; I < 120; ++I)
        Fleet.Step();
    std::vector<FAcresVehicleRuntime*> Runtimes;
    for (size_t I = 0; I < Fleet.Vehicles.Size(); ++I)
    {
        Fleet.Vehicles[I].BeginStep(FFleet::Controls(), 0.0);
        Runtimes.push_back(&Fleet.Vehicles[I].Runtime());
    }
    for (auto _ : State)
    {
        if (bBatched)
            FAcresVehicleRuntime::StepWheelsBatch(Runtimes);
        else
            for (FAcresVehicleRuntime* R : Runtimes)
                R->StepWheelsAlone();
    }
    const double Vehicles = static_cast<double>(State.range(0));
    SetCounters(State, Vehicles * WheelCount, Vehicles);
}
static void BM_WheelPhysics(benchmark::State& State) { WheelPhysics(State, false); }
static void BM_WheelPhysicsBatched(benchmark::State& State) { WheelPhysics(State, true); }
BENCHMARK(BM_WheelPhysics)->Arg(1000)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", MinOf);
BENCHMARK(BM_WheelPhysicsBatched)->Arg(1000)->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", MinOf);

// The farm's water model over the whole ACRE map (about 366,000 cells of 4 m), one step.
static void BM_FarmAdvance(benchmark::State& State)
{
    for (auto _ : State)
        World().Farm.Advance(1.0, FFarmWeather{2.0, 3.0});
    State.counters["cells"] = static_cast<double>(World().Farm.Width()) * World().Farm.Height();
    SetCounters(State, 0.0, 0.0);
}
BENCHMARK(BM_FarmAdvance)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", MinOf);

// Memory: a day of field work on the ACRE map. Three fields of 14.4 ha worked with a 6 m implement (63 passes of
// 380 m each, about 8 h at 2.4 m/s), both tracks of the Maxxum pressed as the farm's Wheel does every 1/120 s.
static void BM_FarmDayOfFieldWork(benchmark::State& State)
{
    double Bytes = 0, SaveBytes = 0, PerM2 = 0, Driven = 0;
    for (auto _ : State)
    {
        FAcresFarmRuntime Farm = World().Farm;
        const size_t Before = Farm.MemoryBytes();
        double Track = 0.0;
        for (int Field : {0, 1, 2})
        {
            const AcreMap::FBox B = AcreMap::FieldBox(2, 1 + Field);
            for (int Pass = 0; Pass < 63; ++Pass)
            {
                const double Y = B.MinY + 3.0 + 6.0 * Pass;
                for (double X = B.MinX; X < B.MaxX; X += 2.4 / 120.0)
                    for (double Side : {-0.915, 0.915})
                        Farm.Wheel(X, Y + Side, 0.0, 0.15, 0.19, 0.65, 0.011);
                Track += 2.0 * (B.MaxX - B.MinX) * 0.65;
            }
        }
        Bytes = static_cast<double>(Farm.MemoryBytes());
        SaveBytes = static_cast<double>(Farm.Serialize().size());
        PerM2 = (Bytes - static_cast<double>(Before)) / Track;
        Driven = Track;
    }
    State.counters["farm_state_mb"] = Bytes / 1e6;
    State.counters["saved_state_mb"] = SaveBytes / 1e6;
    State.counters["rut_bytes_per_m2_driven"] = PerM2;
    State.counters["track_area_m2"] = Driven;
    SetCounters(State, 0.0, 0.0);
}
BENCHMARK(BM_FarmDayOfFieldWork)->Unit(benchmark::kMillisecond)->Iterations(1);

// ---- The drawbar point (issue 16): one set-slip point of the stand, as drawbar, sweep and the Python module run it
// (ResolveDrawbar once, RunDrawbarPoint per point), the Maxxum on firm loam over the spec's six slips in turn.
// Arg 1: the converged settling (the default); Arg 0: the old fixed 8 s run. The label gives the steps per point.

static void BM_DrawbarPoint(benchmark::State& State)
{
    Tools::FResolvedDrawbar Run = Tools::ResolveDrawbar(Tools::FDrawbarRequest{});
    Run.Options.bConverge = State.range(0) != 0;
    const double Slips[] = {0.05, 0.10, 0.15, 0.20, 0.25, 0.30};
    size_t I = 0;
    long long Steps = 0;
    for (auto _ : State)
    {
        const Bench::FDrawbarPoint P = Tools::RunDrawbarPoint(Run, Slips[I++ % 6]);
        Steps += P.Steps;
        benchmark::DoNotOptimize(P.PullN);
    }
    State.SetLabel(fmt::format("{:.0f} steps/point", static_cast<double>(Steps) / static_cast<double>(State.iterations())));
    SetCounters(State, 0.0, 0.0);
}
BENCHMARK(BM_DrawbarPoint)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->ComputeStatistics("min", MinOf);

BENCHMARK_MAIN();
