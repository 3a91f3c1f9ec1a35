// AcresRutMap.h: the rut map of 0.25 m cells (spec, "Ruts and Compaction"), sparse: memory grows with the area
// driven, not with the map. Used by the farm runtime and, without a farm, by each vehicle.
#pragma once

#include "AcresSimModel.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace Acres
{
inline constexpr double RutCellM = 0.25;        ///< [m] FAcresFarmRuntime::Wheel
inline constexpr double RutShare = 0.65;        ///< [-] share of the wheel depth the rut keeps
inline constexpr double MaxRutDepthM = 0.35;    ///< [m]
inline constexpr double FootprintStepM = 0.125; ///< [m] step of the footprint walk
/// [m] how far ahead of the leading edge of the contact a wheel reads the rut: more than a cell diagonal, so a
/// wheel never reads the rut it is making (this project's reading; Docs/Ruts.md).
inline constexpr double RutLookAheadM = 0.375;

/// The rut one pass of a wheel at depth z_w leaves in fresh ground: min(0.35, 0.65 z_w) (spec, the rut rule).
inline double RutOfOnePass(double WheelDepthM) { return std::min(MaxRutDepthM, RutShare * WheelDepthM); }

/// The rut rule of the spec: z_rut <- max(z_rut, min(0.35, 0.65 z_w)).
///
/// Its invariant, stated here and relied on elsewhere: a pass never makes a rut shallower, and the rut after any
/// number of passes is the deepest single pass's, RutOfOnePass (no pass adds to the rut before it). So
///   - FRutMap::PressFootprint presses one integer target for a whole footprint and skips cells that hold it;
///   - the deepest rut of wheels that sink at most z_max is DeepestRutM(z_max): the farm's layout bound
///     (FFarmLayout::MaxRutDepthM) and the save loader's limit (FAcresFarmRuntime::LoadState).
/// A per-pass compaction law that deepens a rut with each pass breaks all three: change them with this function.
/// RutRule tests check the invariant.
inline double RutAfterPass(double RutDepthM, double WheelDepthM)
{
    const double New = RutOfOnePass(WheelDepthM);
    return RutDepthM > New ? RutDepthM : New;
}

/// The deepest rut that any number of passes of wheels sinking at most MaxWheelDepthM can leave (RutAfterPass's
/// invariant: one pass's rut; 0 for a depth <= 0).
inline double DeepestRutM(double MaxWheelDepthM) { return RutAfterPass(0.0, MaxWheelDepthM); }

/// Sparse map of rut depths and tillage marks in 0.25 m cells, in chunks of 16 x 16 cells (4 m x 4 m).
class FRutMap
{
public:
    static constexpr int ChunkCells = 16;

    /// Rut depth [m] of the cell that contains (x, y); 0 where nothing was driven.
    double DepthAt(double XM, double YM) const;
    /// Applies the rut rule to the cell that contains (x, y).
    void Press(double XM, double YM, double WheelDepthM);
    /// Rut volume [m^3] of the chunk that contains (x, y): the ruts of one 4 m water cell.
    double ChunkVolumeM3(double XM, double YM) const;
    /// Tillage: removes the rut of the cell that contains (x, y) and marks it tilled.
    void Till(double XM, double YM);
    bool IsTilled(double XM, double YM) const;
    /// One look-up for what the farm needs at a point: the cell's depth and tillage, and the chunk's rut volume.
    struct FCellView
    {
        double DepthM = 0.0;
        bool bTilled = false;
        double ChunkVolumeM3 = 0.0;
    };
    FCellView CellAt(double XM, double YM) const;
    void Clear() { Chunks.clear(); Generation = NextGeneration(); }
    FRutMap() : Generation(NextGeneration()) {}
    FRutMap(const FRutMap& Other) : Chunks(Other.Chunks), Generation(NextGeneration()) {}
    FRutMap& operator=(const FRutMap& Other) { Chunks = Other.Chunks; Generation = NextGeneration(); return *this; }
    FRutMap(FRutMap&& Other) noexcept : Chunks(std::move(Other.Chunks)), Generation(NextGeneration()) { Other.Clear(); }
    FRutMap& operator=(FRutMap&& Other) noexcept
    {
        Chunks = std::move(Other.Chunks);
        Generation = NextGeneration();
        Other.Clear();
        return *this;
    }

    /// Walks the footprint of a tyre: along the heading from BackM behind the point to AheadM ahead of it, and
    /// across the width, in steps of 0.125 m, pressing every cell it touches with the wheel depth.
    void PressFootprint(double XM, double YM, double HeadingRad, double BackM, double AheadM, double WidthM,
                        double WheelDepthM);
    /// The same with the heading's cosine and sine (the runtime presses with a wheel's hint and memo: the same bits).
    void PressFootprint(double XM, double YM, const FSinCos& Heading, double BackM, double AheadM, double WidthM,
                        double WheelDepthM);

    size_t ChunkCount() const { return Chunks.size(); }
    /// FNV-1a of every chunk's key, depths and tillage bits in key order (the content, not the history).
    uint64_t Hash() const;
    size_t CellCountDriven() const;
    /// Bytes held: chunks and the hash table's nodes and buckets.
    size_t MemoryBytes() const;

    /// Depths in units of 10 um (0.35 m is 35000), tillage as bits: 548 bytes per 4 m x 4 m.
    static constexpr double DepthUnitM = 1e-5;
    struct FChunk
    {
        uint16_t Depth[ChunkCells * ChunkCells] = {};
        uint8_t Tilled[ChunkCells * ChunkCells / 8] = {};
        float VolumeM3 = 0.0f; ///< rut volume of the chunk: sum of depth x cell area
        bool IsTilled(int Index) const { return (Tilled[Index >> 3] >> (Index & 7)) & 1; }
    };
    /// The chunks by key, for saving; the key packs the chunk coordinates (ChunkKey). Read only: every write of a
    /// depth goes through SetDepth, which counts the writes that make a cell shallower (the press memo relies on it).
    const std::unordered_map<uint64_t, FChunk>& AllChunks() const { return Chunks; }
    /// Puts a chunk read from a save into the map (replacing one of the same key; it may make cells shallower).
    void RestoreChunk(uint64_t Key, const FChunk& Chunk);
    static uint64_t ChunkKey(int64_t ChunkX, int64_t ChunkY);
    static void ChunkCoords(uint64_t Key, int64_t& ChunkX, int64_t& ChunkY);
    static int64_t CellOf(double M);
    /// The cells PressFootprint visits, in order (a point in the cell of the point before is skipped): with
    /// bVector, as PressFootprint walks them (SSE2 where there is SSE2), else one coordinate at a time.
    static void FootprintCells(double XM, double YM, const FSinCos& Heading, double BackM, double AheadM,
                               double WidthM, bool bVector, std::vector<std::pair<int64_t, int64_t>>& Cells);

private:
    friend struct FRutMapFastAccess; // the fast path's hinted look-ups and presses (the core's AcresRutMapFast.h)
    const FChunk* Find(int64_t CellX, int64_t CellY, int& Index) const;
    FChunk& Get(int64_t CellX, int64_t CellY, int& Index);
    /// The one writer of a cell's depth (and of the chunk's rut volume): counts every write that makes a cell
    /// shallower in Lowerings, so whether a wheel's last walk still holds is decided here and nowhere else.
    void SetDepth(FChunk& C, int Index, uint16_t Depth);
    static uint64_t NextGeneration();
    std::unordered_map<uint64_t, FChunk> Chunks;
    uint64_t Generation;
    uint64_t Lowerings = 0; ///< counts the writes that made a cell shallower (SetDepth, RestoreChunk)
};

} // namespace Acres
