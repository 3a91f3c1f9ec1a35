// libFuzzer targets for the loaders. One source, one target per loader (ACRES_FUZZ_TARGET picks the function).
// Every input must give a clean accept or a clean error: no crash, no sanitizer report, no NaN in what is accepted.
#include "AcresConfig.h"
#include "AcresFarmRuntime.h"
#include "AcresRouteFollower.h"
#include "AcresSimModel.h"
#include "AcresSurfaceMap.h"
#include "SoilLibraryFile.h"
#include "SweepGrid.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace Acres;

namespace
{
void Check(bool bCondition)
{
    if (!bCondition)
        std::abort();
}

void FuzzConfig(const std::string& Text)
{
    const FConfigResult R = ParseVehicleConfig(Text, "tractor.json");
    Check(R.Config.has_value() != !R.Errors.empty());
    if (R.Config)
    {
        Check(std::isfinite(R.Config->Vehicle.MassKg) && R.Config->Vehicle.MassKg > 0.0);
        Check(!CheckTyre(R.Config->Vehicle.Rear.Tyre).has_value());
        // polaris.json with the shipped tractor as the shared soil and surfaces.
        const FVehicleConfig Base = DefaultMaxxumConfig();
        const FConfigResult P = ParseVehicleConfig(Text, "polaris.json", &Base);
        Check(P.Config.has_value() != !P.Errors.empty());
    }
}

void FuzzSoilLibrary(const std::string& Text)
{
    const auto Diffs = Tools::CompareSoilLibrary(Text, "soil_library.json");
    (void)Diffs;
}

void FuzzSurfacePolygons(const std::string& Text)
{
    FSurfaceMap Map;
    std::vector<std::string> Errors;
    if (Map.Parse(Text, "surface_polygons.json", Errors))
    {
        Check(Errors.empty());
        // Look-ups anywhere, also on the box corners, are safe.
        for (const FSurfacePolygon& P : Map.Polygons())
        {
            Map.ClassAt(P.MinX, P.MinY);
            Map.ClassAt(P.MaxX, P.MaxY);
            Map.FieldAt(0.5 * (P.MinX + P.MaxX), 0.5 * (P.MinY + P.MaxY));
        }
        Map.ClassAt(NAN, 0.0);
    }
    else
        Check(!Errors.empty());
}

void FuzzU8Grid(const std::string& Bytes)
{
    FU8Grid Grid;
    std::string Error;
    if (Grid.Parse(Bytes, "grid.u8", Error))
    {
        Check(Grid.Width > 0 && Grid.Height > 0);
        Grid.ValueAt(Grid.OriginXM, Grid.OriginYM);
        Grid.ValueAt(Grid.OriginXM + Grid.Width * Grid.CellM * 0.999, Grid.OriginYM + Grid.Height * Grid.CellM * 0.999);
        Check(Grid.Serialize() == Bytes);
    }
    else
        Check(!Error.empty());
}

// A farm state with its header made consistent: the payload size and the FNV-1a checksum recomputed (FNV is easy
// to recompute, so a crafted save gets past them; issue 18, item 9), so that the fuzzer reaches the content checks.
std::string WithValidChecksum(const std::string& In)
{
    constexpr size_t HeaderBytes = 32; // "ACRESFRM", u32 version, u32 reserved, u64 payload bytes, u64 FNV-1a
    if (In.size() < HeaderBytes || In.compare(0, 8, "ACRESFRM") != 0)
        return In;
    std::string Out = In;
    const uint64_t Size = Out.size() - HeaderBytes;
    const uint64_t Sum = Fnv1a(Out.data() + HeaderBytes, Size);
    std::memcpy(Out.data() + 16, &Size, sizeof Size);
    std::memcpy(Out.data() + 24, &Sum, sizeof Sum);
    return Out;
}

void FuzzFarmState(const std::string& Raw)
{
    const std::string Bytes = WithValidChecksum(Raw);
    static FAcresFarmRuntime Base = [] {
        FAcresFarmRuntime F;
        FFarmLayout L;
        L.Width = L.Height = 4;
        std::string Error;
        F.Init(L, Error);
        F.Wheel(5.0, 5.0, 0.0, 0.3, 0.3, 0.6, 0.02);
        return F;
    }();
    FAcresFarmRuntime F = Base;
    const uint64_t Before = F.Hash();
    std::string Error;
    if (F.Deserialize(Bytes, "farm.sav", Error))
    {
        Check(F.Serialize() == Bytes); // what loads, saves back to the same bytes
        const FFarmSample S = F.Sample(8.0, 8.0, FindSoilClass("silt_loam"), 1450.0);
        Check(std::isfinite(S.Theta) && std::isfinite(S.Wetness) && std::isfinite(S.WaterDepthM));
    }
    else
        Check(F.Hash() == Before && !Error.empty()); // a refused file leaves the state as it was
}
// A sweep spec (issue 24): the strict reader, then every value as the sweep parses its lists (no grid is run: a
// grid loads configs from disk). A clean accept or FDrawbarInputError.
void FuzzSweepSpec(const std::string& Text)
{
    try
    {
        for (const auto& [Key, Value] : Tools::SweepOptionsFromJson(Text, "spec.json"))
        {
            try
            {
                for (const double V : Tools::ParseNumberList(Value, "--" + Key))
                    Check(std::isfinite(V));
            }
            catch (const Tools::FDrawbarInputError&)
            {
            }
        }
    }
    catch (const Tools::FDrawbarInputError&)
    {
    }
}

// The '#' lines and header of a shard (issue 24): parsed, or refused with a message naming the file.
void FuzzShardHeader(const std::string& Text)
{
    try
    {
        const Tools::FShardHeader H = Tools::ParseShardHeader(Text, "shard.csv");
        Check(H.Shard < H.Count && H.Points <= Tools::MaxSweepPoints && !H.Grid.empty() && !H.Header.empty());
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        Check(std::string(E.what()).find("shard.csv") != std::string::npos);
    }
}
// A route file (issue 24, class 5): parsed strictly, or refused with the line; an accepted route is finite, builds,
// and its headland turns plan to finite points or are refused with a reason.
void FuzzRoute(const std::string& Text)
{
    std::vector<FRoutePoint> Points;
    std::string Error;
    if (!ParseRoutePoints(Text, Points, Error))
    {
        Check(!Error.empty() && (Error.rfind("line ", 0) == 0 || Error.rfind("a route needs", 0) == 0));
        return;
    }
    Check(Points.size() >= 2 && Points.size() <= MaxRoutePoints);
    for (const FRoutePoint& P : Points)
        Check(std::isfinite(P.XM) && std::isfinite(P.YM));
    FAcresRoute Route, Planned;
    if (!MakeRoute(Points, Route, Error))
    {
        Check(!Error.empty());
        return;
    }
    Check(std::isfinite(Route.LengthM()) && Route.LengthM() >= 0.0);
    if (Points.size() > 200)
        return; // planning is linear in the points; the parse above is what a long file tests
    Error.clear();
    if (PlanRouteTurns(Route, 5.4, 2.0, Planned, Error))
        for (const FRoutePoint& P : Planned.Points)
            Check(std::isfinite(P.XM) && std::isfinite(P.YM));
    else
        Check(!Error.empty());
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* Data, size_t Size)
{
    const std::string Input(reinterpret_cast<const char*>(Data), Size);
    ACRES_FUZZ_TARGET(Input);
    return 0;
}
