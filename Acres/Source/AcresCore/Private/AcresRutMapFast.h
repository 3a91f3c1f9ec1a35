// AcresRutMapFast.h: the rut map's fast path, a wheel's chunk hint and press memo and the look-ups and the press that
// use them (FHint, held in a wheel's FSoilInputs; FRutPresser). Not part of the core's public API, whose rut map is
// the plain DepthAt, CellAt and PressFootprint: the ground (AcresWheelGround.cpp) and the presser call these, and the
// tests check them against the plain map bit for bit.
#pragma once

#include "AcresRutMap.h"

#include <cstdint>

namespace Acres
{
struct FRutMapFastAccess
{
    using FChunk = FRutMap::FChunk;

    /// A wheel's memory of the two chunks it used last: a look-up in one of them skips the hash table (a footprint
    /// on a chunk edge goes back and forth between two). Only chunks that exist are remembered (a chunk made later is
    /// found by the next full look-up); chunks are never removed but by Clear, which changes the map's generation
    /// and so forgets every hint.
    struct FHint
    {
        uint64_t Key[2] = {~0ull, ~0ull};
        const FChunk* Chunk[2] = {nullptr, nullptr};
        uint64_t Generation = 0;
        const FChunk* Read = nullptr; ///< the chunk and cell the last hinted look-up read (PrefetchRead)
        int ReadIndex = 0;
        /// Remembers a chunk the map holds, in front of the one used before it.
        void Remember(uint64_t InKey, const FChunk* InChunk, uint64_t InGeneration)
        {
            if (Generation != InGeneration)
                *this = FHint{};
            if (Key[0] != InKey)
            {
                Key[1] = Key[0], Chunk[1] = Chunk[0];
                Key[0] = InKey, Chunk[0] = InChunk;
            }
            Generation = InGeneration;
        }
    };

    /// A wheel's last walked footprint, so that the next press can be skipped where it provably changes no cell:
    /// every point of the walk stays in its cell (the footprint moved less than the points' distance to their cell
    /// edges, with the same heading, width and point count), the target depth is not deeper than the shallowest cell
    /// the walk left, and no cell was made shallower since (Till, Clear, a load, write access to the chunks). Then
    /// every cell the walk would visit holds at least the target, and the press would write nothing: the map keeps
    /// its bits.
    struct FPressMemo
    {
        bool bValid = false;
        uint16_t Target = 0;                ///< [10 um] every cell the walk visited holds at least this
        int Along = 0;                      ///< the walk's last point index along the heading
        uint64_t Generation = 0, Lowerings = 0;
        double XM = 0, YM = 0, BackM = 0, AheadM = 0, WidthM = 0, Cos = 0, Sin = 0;
        double DownX = 0, DownY = 0, UpX = 0, UpY = 0; ///< [cells] least distance of a point to its cell's edges
    };

    /// FRutMap::DepthAt and CellAt with a wheel's chunk hint: the same results.
    static double DepthAt(const FRutMap& Map, double XM, double YM, FHint& Hint);
    static FRutMap::FCellView CellAt(const FRutMap& Map, double XM, double YM, FHint& Hint);
    /// Asks the cache for the cell the hint's last look-up read and for its chunk's tillage bits and rut volume (a
    /// hint ahead of CellAt at the same place; nothing for a hint of another generation, whose chunk may be gone).
    static void PrefetchRead(const FRutMap& Map, const FHint& Hint);
    /// FRutMap::PressFootprint with a wheel's chunk hint and press memo (either may be nullptr): FRutPresser::Press.
    static void PressFootprintWith(FRutMap& Map, double XM, double YM, const FSinCos& Heading, double BackM,
                                   double AheadM, double WidthM, double WheelDepthM, FHint* Hint, FPressMemo* Memo);

    static const FChunk* FindHinted(const FRutMap& Map, int64_t CellX, int64_t CellY, int& Index, FHint& Hint);
    /// The hint's chunk when it remembers this key of this generation of the map, else nullptr.
    static const FChunk* HintedChunk(const FRutMap& Map, const FHint* Hint, uint64_t Key)
    {
        if (!Hint || Hint->Generation != Map.Generation)
            return nullptr;
        return Hint->Key[0] == Key ? Hint->Chunk[0] : (Hint->Key[1] == Key ? Hint->Chunk[1] : nullptr);
    }
    /// The memo proves that this press changes no cell (FPressMemo).
    static bool PressChangesNothing(const FRutMap& Map, double XM, double YM, const FSinCos& Heading, double BackM,
                                    double AheadM, double WidthM, uint16_t Target, int Along, const FPressMemo& Memo);
};

/// A wheel's press cursor, kept by the runtime (FRuntimeScratch, one per wheel): the wheel's last rut chunks and its
/// last walk. Press is FRutMap::PressFootprint with them: the same cells and depths, the map's bits; only the
/// look-ups and the walks that provably change nothing are saved.
struct FRutPresser
{
    FRutMapFastAccess::FHint Hint;
    FRutMapFastAccess::FPressMemo Memo; ///< the last walked press (XM, YM are its point): which presses were skipped
    void Press(FRutMap& Map, double XM, double YM, const FSinCos& Heading, double BackM, double AheadM, double WidthM,
               double WheelDepthM);
};
} // namespace Acres
