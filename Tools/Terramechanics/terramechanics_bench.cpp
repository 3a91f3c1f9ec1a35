// terramechanics_bench: Google Benchmark timings of the model, reported per call and per wheel step, with a floor
// of 10 pow and 10 exp in one dependent chain measured in the same run (the least a wheel step needs).
//   Tools/Terramechanics/terramechanics_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "AcreMap.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"
#include "DriveHost.h"
#include "ToolConfig.h"

#include <benchmark/benchmark.h>
#include <cmath>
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

const FSoilState& F21State()
{
    static const FSoilState S = SoilStateAt(*FindSoilClass("silt_loam"), 0.2242, 1450.0);
    return S;
}

// Vehicles driving east across the fields of row Row, restarted at the field's west edge.
struct FFleet
{
    std::vector<std::unique_ptr<Host::FDriveHost>> Hosts;
    std::vector<double> StartX;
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
            Hosts.push_back(std::make_unique<Host::FDriveHost>(World().Config, World().Map, &World().Farm, O,
                                                               StartX.back(), Y, 0.0));
            Hosts.back()->U = 2.0;
        }
    }
    void Step()
    {
        FDriveControls C;
        C.Gear = 3;
        C.Throttle = 0.9;
        for (size_t I = 0; I < Hosts.size(); ++I)
        {
            Host::FDriveHost& H = *Hosts[I];
            H.Step(C, 0.0);
            if (H.X > StartX[I] + 300.0)
                H.X = StartX[I];
        }
    }
    // The same step with the wheels of all vehicles in one batch (StepWheelsBatch).
    std::vector<FWheelBatchItem> Items;
    void StepBatched()
    {
        FDriveControls C;
        C.Gear = 3;
        C.Throttle = 0.9;
        Items.clear();
        for (auto& H : Hosts)
        {
            H->BeginStep(C, 0.0);
            Items.push_back(H->BatchItem());
        }
        StepWheelsBatch(Items);
        for (size_t I = 0; I < Hosts.size(); ++I)
        {
            Hosts[I]->EndStep();
            if (Hosts[I]->X > StartX[I] + 300.0)
                Hosts[I]->X = StartX[I];
        }
    }
};
} // namespace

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
}
BENCHMARK(BM_Floor);

static void BM_SoilStateAt(benchmark::State& State)
{
    const FSoilClass& C = *FindSoilClass("silt_loam");
    double Theta = 0.2242;
    for (auto _ : State)
    {
        Theta = Theta > 0.3 ? 0.2242 : Theta + 1e-6;
        benchmark::DoNotOptimize(SoilStateAt(C, Theta, 1450.0, 0.0, 0.0));
    }
}
BENCHMARK(BM_SoilStateAt);

static void BM_TyreOnSoil(benchmark::State& State)
{
    const FTyreParams T = FTyreParams::MaxxumRear();
    double N = 17120.0;
    for (auto _ : State)
    {
        N = N > 18000.0 ? 17120.0 : N + 0.1;
        benchmark::DoNotOptimize(TyreOnSoil(F21State(), T, N, 0.05, 0.0, 0.35));
    }
}
BENCHMARK(BM_TyreOnSoil);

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
}
BENCHMARK(BM_PrepareWheel);

// One whole step of one Maxxum on F21 with the farm: surface sample, farm sample, soil state, prepare, driveline,
// settle, rut update, for four wheels; reported per wheel.
static void BM_WheelStep(benchmark::State& State)
{
    FFleet Fleet(1);
    for (int I = 0; I < 240; ++I)
        Fleet.Step();
    for (auto _ : State)
        Fleet.Step();
    State.SetItemsProcessed(State.iterations() * WheelCount);
    State.counters["ns_per_wheel"] =
        benchmark::Counter(static_cast<double>(State.iterations() * WheelCount), benchmark::Counter::kIsRate |
                                                                                    benchmark::Counter::kInvert);
}
BENCHMARK(BM_WheelStep)->Unit(benchmark::kNanosecond);

static void BM_VehicleStep(benchmark::State& State)
{
    FFleet Fleet(static_cast<int>(State.range(0)));
    for (int I = 0; I < 120; ++I)
        Fleet.Step();
    for (auto _ : State)
        Fleet.Step();
    const double Vehicles = static_cast<double>(State.range(0));
    State.SetItemsProcessed(State.iterations() * State.range(0));
    State.counters["ns_per_vehicle"] = benchmark::Counter(static_cast<double>(State.iterations()) * Vehicles, benchmark::Counter::kIsRate |
                                                                                             benchmark::Counter::kInvert);
}
BENCHMARK(BM_VehicleStep)->Arg(1)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The whole step of many vehicles with their wheels batched: per wheel and per vehicle.
static void BM_VehicleStepBatched(benchmark::State& State)
{
    FFleet Fleet(static_cast<int>(State.range(0)));
    for (int I = 0; I < 120; ++I)
        Fleet.StepBatched();
    for (auto _ : State)
        Fleet.StepBatched();
    const double Wheels = static_cast<double>(State.range(0)) * WheelCount;
    State.SetItemsProcessed(State.iterations() * State.range(0));
    State.counters["ns_per_wheel"] = benchmark::Counter(static_cast<double>(State.iterations()) * Wheels,
                                                        benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    State.counters["ns_per_vehicle"] = benchmark::Counter(static_cast<double>(State.iterations()) * Wheels / WheelCount,
                                                          benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_VehicleStepBatched)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

// The farm's water model over the whole ACRE map (about 366,000 cells of 4 m), one step.
static void BM_FarmAdvance(benchmark::State& State)
{
    for (auto _ : State)
        World().Farm.Advance(1.0, FFarmWeather{2.0, 3.0});
    State.counters["cells"] = static_cast<double>(World().Farm.Width()) * World().Farm.Height();
}
BENCHMARK(BM_FarmAdvance)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
