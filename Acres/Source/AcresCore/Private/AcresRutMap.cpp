#include "AcresRutMap.h"
#include "AcresRutMapFast.h"

#include "AcresSimModel.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define ACRES_FOOTPRINT_SSE2 1
#else
#define ACRES_FOOTPRINT_SSE2 0
#endif

namespace Acres
{
namespace
{
int64_t FloorDiv(int64_t A, int64_t B) { return (A >= 0) ? A / B : -((-A + B - 1) / B); }
/// The last index of the walk's points over a length: ceil(L / 0.125), at least 0.
int FootprintPoints(double LengthM) { return std::max(0, static_cast<int>(std::ceil(LengthM / FootprintStepM))); }

// The footprint walk of PressFootprint: along the heading from BackM behind (x, y) to AheadM ahead, across the width,
// in steps of 0.125 m; calls Visit(CellX, CellY) for each point whose cell differs from the point before's. Cells are
// FloorToInt(4 (B + A)) with B the row's point and A the offset across, taken as FloorToInt(4 B + 4 A): a product by
// 4 is exact, so 4 B + 4 A rounds to 4 fl(B + A) (a sum in the subnormal range is exact), and the walk saves a
// product per point. With SSE2, and while the footprint lies within 10^8 m of the origin (int32 cells), both
// coordinates of a point take one vector sum and truncation: the same cells (test FootprintCellsAreFloorToInt).
// Margins, where given (SSE2 path only; false where the walk took the scalar path): the least distance of any point
// to the lower and the upper edge of its cell, {down x, down y, up x, up y} [cells] (FPressMemo).
template <typename TVisit>
ACRES_INLINE inline bool ForEachFootprintCell(double XM, double YM, const FSinCos& Heading, double BackM, double AheadM,
                                              double WidthM, bool bVector, const TVisit& Visit,
                                              double* Margins = nullptr)
{
    const double Cx = Heading.Cos, Cy = Heading.Sin;
    const int Along = FootprintPoints(BackM + AheadM);
    const int Across = FootprintPoints(WidthM);
    constexpr double Scale = 1.0 / RutCellM; // 4: cells per metre
    alignas(16) double Offsets[2 * 81]; // 4 x, 4 y of the offsets across the width (at most 10 m / 0.125 m + 1)
    for (int K = 0; K <= Across; ++K)
    {
        const double T = -0.5 * WidthM + std::min(WidthM, K * FootprintStepM);
        Offsets[2 * K] = -T * Cy * Scale;
        Offsets[2 * K + 1] = T * Cx * Scale;
    }
#if ACRES_FOOTPRINT_SSE2
    const double Reach = std::abs(BackM) + std::abs(AheadM) + WidthM; // no point lies farther from (x, y)
    if (bVector && std::abs(XM) + Reach < 1e8 && std::abs(YM) + Reach < 1e8)
    {
        // floor = truncation, minus one where the truncation lies above the value (FloorToInt's rule); the two
        // int32 cells of a point packed in 64 bits (x low), so the test against the point before is one compare.
        const __m128d Four = _mm_set1_pd(Scale), One = _mm_set1_pd(1.0);
        __m128d Down = One, Up = One;
        uint64_t Last = 0x8000000080000000ull; // cells of -2^31: beyond 10^8 m, never a point's
        for (int I = 0; I <= Along; ++I)
        {
            const double S = -BackM + std::min(BackM + AheadM, I * FootprintStepM);
            const __m128d B = _mm_mul_pd(_mm_set_pd(YM + S * Cy, XM + S * Cx), Four);
            for (int K = 0; K <= Across; ++K)
            {
                const __m128d V = _mm_add_pd(B, _mm_load_pd(Offsets + 2 * K));
                const __m128i T = _mm_cvttpd_epi32(V);
                const __m128i Above = _mm_shuffle_epi32(_mm_castpd_si128(_mm_cmplt_pd(V, _mm_cvtepi32_pd(T))), 0x08);
                const __m128i Floor = _mm_add_epi32(T, Above);
                if (Margins)
                {
                    const __m128d Frac = _mm_sub_pd(V, _mm_cvtepi32_pd(Floor)); // in [0, 1)
                    Down = _mm_min_pd(Down, Frac);
                    Up = _mm_min_pd(Up, _mm_sub_pd(One, Frac));
                }
                const uint64_t Cells = static_cast<uint64_t>(_mm_cvtsi128_si64(Floor));
                if (Cells == Last)
                    continue;
                Last = Cells;
                Visit(static_cast<int64_t>(static_cast<int32_t>(static_cast<uint32_t>(Cells))),
                      static_cast<int64_t>(static_cast<int32_t>(static_cast<uint32_t>(Cells >> 32))));
            }
        }
        if (Margins)
        {
            _mm_storeu_pd(Margins, Down);
            _mm_storeu_pd(Margins + 2, Up);
        }
        return true;
    }
#else
    static_cast<void>(bVector);
#endif
    int64_t LastCellX = INT64_MIN, LastCellY = INT64_MIN;
    for (int I = 0; I <= Along; ++I)
    {
        const double S = -BackM + std::min(BackM + AheadM, I * FootprintStepM);
        const double Bx = (XM + S * Cx) * Scale, By = (YM + S * Cy) * Scale;
        for (int K = 0; K <= Across; ++K)
        {
            const int64_t CellX = FloorToInt(Bx + Offsets[2 * K]);
            const int64_t CellY = FloorToInt(By + Offsets[2 * K + 1]);
            if (CellX == LastCellX && CellY == LastCellY)
                continue;
            LastCellX = CellX, LastCellY = CellY;
            Visit(CellX, CellY);
        }
    }
    return false;
}

bool FootprintInRange(double XM, double YM, const FSinCos& Heading, double BackM, double AheadM, double WidthM)
{
    // Within 10 km of the point (a wheel's footprint is under a metre): every point's cell fits FloorToInt.
    return std::abs(XM) < 1e12 && std::abs(YM) < 1e12 && std::abs(BackM) <= 1e4 && std::abs(AheadM) <= 1e4 &&
           WidthM < 10.0 && std::abs(Heading.Cos) <= 1.0 && std::abs(Heading.Sin) <= 1.0;
}
} // namespace

void FRutMap::FootprintCells(double XM, double YM, const FSinCos& Heading, double BackM, double AheadM,
                             double WidthM, bool bVector, std::vector<std::pair<int64_t, int64_t>>& Cells)
{
    Cells.clear();
    if (FootprintInRange(XM, YM, Heading, BackM, AheadM, WidthM))
        ForEachFootprintCell(XM, YM, Heading, BackM, AheadM, WidthM, bVector,
                             [&](int64_t X, int64_t Y) { Cells.emplace_back(X, Y); });
}

int64_t FRutMap::CellOf(double M)
{
    // floor(M / 0.25) = floor(4 M), exactly; coordinates beyond 10^15 m are clamped (no cell is that far).
    const double Scaled = M * (1.0 / RutCellM);
    return FloorToInt(std::clamp(Scaled, -4e15, 4e15));
}

uint64_t FRutMap::ChunkKey(int64_t ChunkX, int64_t ChunkY)
{
    return (static_cast<uint64_t>(static_cast<uint32_t>(ChunkX)) << 32) | static_cast<uint32_t>(ChunkY);
}

void FRutMap::ChunkCoords(uint64_t Key, int64_t& ChunkX, int64_t& ChunkY)
{
    ChunkX = static_cast<int32_t>(static_cast<uint32_t>(Key >> 32));
    ChunkY = static_cast<int32_t>(static_cast<uint32_t>(Key & 0xffffffffu));
}

const FRutMap::FChunk* FRutMap::Find(int64_t CellX, int64_t CellY, int& Index) const
{
    const int64_t Cx = FloorDiv(CellX, ChunkCells), Cy = FloorDiv(CellY, ChunkCells);
    const auto It = Chunks.find(ChunkKey(Cx, Cy));
    if (It == Chunks.end())
        return nullptr;
    Index = static_cast<int>((CellY - Cy * ChunkCells) * ChunkCells + (CellX - Cx * ChunkCells));
    return &It->second;
}

uint64_t FRutMap::NextGeneration()
{
    static std::atomic<uint64_t> Counter{1};
    return Counter.fetch_add(1, std::memory_order_relaxed);
}

// ---- The fast path: a wheel's chunk hint and press memo (AcresRutMapFast.h) ------------------------------------


const FRutMap::FChunk* FRutMapFastAccess::FindHinted(const FRutMap& Map, int64_t CellX, int64_t CellY, int& Index,
                                                     FHint& Hint)
{
    const uint64_t Key = FRutMap::ChunkKey(CellX >> 4, CellY >> 4);
    Index = static_cast<int>(((CellY & 15) << 4) | (CellX & 15));
    const FChunk* C = HintedChunk(Map, &Hint, Key);
    if (!C)
    {
        const auto It = Map.Chunks.find(Key);
        if (It == Map.Chunks.end())
        {
            Hint.Read = nullptr;
            return nullptr;
        }
        C = &It->second;
        Hint.Remember(Key, C, Map.Generation);
    }
    Hint.Read = C, Hint.ReadIndex = Index;
    return C;
}

void FRutMapFastAccess::PrefetchRead(const FRutMap& Map, const FHint& Hint)
{
    if (!Hint.Read || Hint.Generation != Map.Generation)
        return;
    PrefetchBytes(&Hint.Read->Depth[Hint.ReadIndex], sizeof(uint16_t));
    PrefetchBytes(&Hint.Read->Tilled[0], sizeof(Hint.Read->Tilled) + sizeof(float));
}

double FRutMapFastAccess::DepthAt(const FRutMap& Map, double XM, double YM, FHint& Hint)
{
    int Index = 0;
    const FChunk* C = FindHinted(Map, FRutMap::CellOf(XM), FRutMap::CellOf(YM), Index, Hint);
    return C ? C->Depth[Index] * FRutMap::DepthUnitM : 0.0;
}

FRutMap::FCellView FRutMapFastAccess::CellAt(const FRutMap& Map, double XM, double YM, FHint& Hint)
{
    int Index = 0;
    const FChunk* C = FindHinted(Map, FRutMap::CellOf(XM), FRutMap::CellOf(YM), Index, Hint);
    if (!C)
        return {};
    return {C->Depth[Index] * FRutMap::DepthUnitM, C->IsTilled(Index), C->VolumeM3};
}

// ---- The plain map ---------------------------------------------------------------------------------------------

FRutMap::FChunk& FRutMap::Get(int64_t CellX, int64_t CellY, int& Index)
{
    const int64_t Cx = FloorDiv(CellX, ChunkCells), Cy = FloorDiv(CellY, ChunkCells);
    Index = static_cast<int>((CellY - Cy * ChunkCells) * ChunkCells + (CellX - Cx * ChunkCells));
    return Chunks[ChunkKey(Cx, Cy)];
}

namespace
{
constexpr double RutCellAreaM2 = RutCellM * RutCellM;
uint16_t Quantize(double DepthM)
{
    // Round to the nearest 10 um; the depth is in 0 .. 0.35 m, so + 0.5 and truncation is the rounding.
    return static_cast<uint16_t>(std::clamp(DepthM, 0.0, MaxRutDepthM) / FRutMap::DepthUnitM + 0.5);
}
} // namespace

void FRutMap::SetDepth(FChunk& C, int Index, uint16_t Depth)
{
    if (Depth < C.Depth[Index])
        ++Lowerings;
    C.VolumeM3 += static_cast<float>((static_cast<double>(Depth) - C.Depth[Index]) * FRutMap::DepthUnitM * RutCellAreaM2);
    C.Depth[Index] = Depth;
}

void FRutMap::RestoreChunk(uint64_t Key, const FChunk& Chunk)
{
    ++Lowerings; // a whole chunk at once: its cells may be shallower than those it replaces
    Chunks[Key] = Chunk;
}

double FRutMap::DepthAt(double XM, double YM) const
{
    int Index = 0;
    const FChunk* C = Find(CellOf(XM), CellOf(YM), Index);
    return C ? C->Depth[Index] * DepthUnitM : 0.0;
}

double FRutMap::ChunkVolumeM3(double XM, double YM) const
{
    int Index = 0;
    const FChunk* C = Find(CellOf(XM), CellOf(YM), Index);
    return C ? C->VolumeM3 : 0.0;
}

void FRutMap::Press(double XM, double YM, double WheelDepthM)
{
    if (!(WheelDepthM > 0.0) || !std::isfinite(XM) || !std::isfinite(YM))
        return;
    int Index = 0;
    const FChunk* Existing = Find(CellOf(XM), CellOf(YM), Index);
    const double Current = Existing ? Existing->Depth[Index] * DepthUnitM : 0.0;
    const uint16_t New = Quantize(RutAfterPass(Current, WheelDepthM));
    if (New == (Existing ? Existing->Depth[Index] : 0))
        return; // the rut is already as deep: no change, and no chunk is made for nothing
    FChunk& C = Get(CellOf(XM), CellOf(YM), Index);
    SetDepth(C, Index, New);
}

void FRutMap::Till(double XM, double YM)
{
    int Index = 0;
    FChunk& C = Get(CellOf(XM), CellOf(YM), Index);
    SetDepth(C, Index, 0);
    C.Tilled[Index >> 3] = static_cast<uint8_t>(C.Tilled[Index >> 3] | (1u << (Index & 7)));
}

FRutMap::FCellView FRutMap::CellAt(double XM, double YM) const
{
    int Index = 0;
    const FChunk* C = Find(CellOf(XM), CellOf(YM), Index);
    if (!C)
        return {};
    return {C->Depth[Index] * DepthUnitM, C->IsTilled(Index), C->VolumeM3};
}

bool FRutMap::IsTilled(double XM, double YM) const
{
    int Index = 0;
    const FChunk* C = Find(CellOf(XM), CellOf(YM), Index);
    return C && C->IsTilled(Index);
}

void FRutMap::PressFootprint(double XM, double YM, double HeadingRad, double BackM, double AheadM, double WidthM,
                             double WheelDepthM)
{
    FRutMapFastAccess::PressFootprintWith(*this, XM, YM, FSinCos::Of(HeadingRad), BackM, AheadM, WidthM, WheelDepthM,
                                          nullptr, nullptr);
}

void FRutMap::PressFootprint(double XM, double YM, const FSinCos& Heading, double BackM, double AheadM, double WidthM,
                             double WheelDepthM)
{
    FRutMapFastAccess::PressFootprintWith(*this, XM, YM, Heading, BackM, AheadM, WidthM, WheelDepthM, nullptr,
                                          nullptr);
}

namespace
{
bool SameBits(double A, double B) { return std::bit_cast<uint64_t>(A) == std::bit_cast<uint64_t>(B); }
} // namespace

bool FRutMapFastAccess::PressChangesNothing(const FRutMap& Map, double XM, double YM, const FSinCos& Heading,
                                            double BackM, double AheadM, double WidthM, uint16_t Target, int Along,
                                            const FPressMemo& M)
{
    if (!M.bValid || M.Generation != Map.Generation || M.Lowerings != Map.Lowerings || Target > M.Target ||
        !SameBits(M.Cos, Heading.Cos) || !SameBits(M.Sin, Heading.Sin) || !SameBits(M.WidthM, WidthM) ||
        M.Along != Along) // the same width: the same points across
        return false;
    // Point (I, K) is 4 (x + S_I c) + O_K with O_K the same as in the walk and S_I = -b + I 0.125 or -b + (b + a):
    // it moved by 4 dx + 4 dS c, |dS| <= |db| + |d(b + a)|, plus the rounding of both computations, far below Eps.
    const double Ds = std::abs(BackM - M.BackM) + std::abs((BackM + AheadM) - (M.BackM + M.AheadM));
    const double Reach = std::abs(BackM) + std::abs(AheadM) + WidthM;
    const double Eps = 1e-12 * (std::abs(XM) + std::abs(YM) + Reach + 1.0);
    constexpr double Scale = 1.0 / RutCellM; // 4: cells per metre
    const double Dx = (XM - M.XM) * Scale, Dy = (YM - M.YM) * Scale;
    const double Sx = Ds * std::abs(Heading.Cos) * Scale + Eps, Sy = Ds * std::abs(Heading.Sin) * Scale + Eps;
    return Dx + Sx < M.UpX && Sx - Dx < M.DownX && Dy + Sy < M.UpY && Sy - Dy < M.DownY;
}

void FRutPresser::Press(FRutMap& Map, double XM, double YM, const FSinCos& Heading, double BackM, double AheadM,
                        double WidthM, double WheelDepthM)
{
    FRutMapFastAccess::PressFootprintWith(Map, XM, YM, Heading, BackM, AheadM, WidthM, WheelDepthM, &Hint, &Memo);
}

void FRutMapFastAccess::PressFootprintWith(FRutMap& Map, double XM, double YM, const FSinCos& Heading, double BackM,
                                           double AheadM, double WidthM, double WheelDepthM, FHint* Hint,
                                           FPressMemo* Memo)
{
    if (!(WheelDepthM > 0.0) || !FootprintInRange(XM, YM, Heading, BackM, AheadM, WidthM))
        return;
    // The target depth is the same for the whole footprint: max(z_rut, q) with q the quantized min(0.35, 0.65 z_w)
    // (RutAfterPass), so each point compares integers. The points fall into one or two chunks: keep the last one
    // instead of a hash look-up per point. Cells are floor(x / 0.25) = floor(4 x), chunks are cells >> 4.
    const uint16_t Target = Quantize(DeepestRutM(WheelDepthM)); // RutAfterPass(z, w) = max(z, this): its invariant
    if (Target == 0)
        return;
    const int Along = Memo ? FootprintPoints(BackM + AheadM) : 0; // once for the memo's check and its update
    if (Memo && PressChangesNothing(Map, XM, YM, Heading, BackM, AheadM, WidthM, Target, Along, *Memo))
        return; // every cell the walk would visit holds at least the target already
    static_assert(FRutMap::ChunkCells == 16, "the shifts below assume 16 cells per chunk");
    uint64_t LastKey = ~0ull;
    FChunk* Chunk = nullptr;
    uint16_t Least = UINT16_MAX; // the shallowest cell of the walk, after it (for the memo)
    // A point in the cell of the point before is not visited: already pressed.
    const auto Press = [&](int64_t CellX, int64_t CellY) ACRES_INLINE {
        const uint64_t Key = FRutMap::ChunkKey(CellX >> 4, CellY >> 4);
        const int Index = static_cast<int>(((CellY & 15) << 4) | (CellX & 15));
        if (Key != LastKey)
        {
            if (const FChunk* Hinted = HintedChunk(Map, Hint, Key))
                Chunk = const_cast<FChunk*>(Hinted); // the map owns it; the hint only remembers it
            else
            {
                const auto It = Map.Chunks.find(Key);
                Chunk = It == Map.Chunks.end() ? nullptr : &It->second;
                if (Chunk && Hint)
                    Hint->Remember(Key, Chunk, Map.Generation);
            }
            LastKey = Key;
        }
        if (Chunk && Chunk->Depth[Index] >= Target)
        {
            Least = std::min(Least, Chunk->Depth[Index]);
            return;
        }
        if (!Chunk)
        {
            Chunk = &Map.Chunks[Key]; // made only when a cell deepens
            if (Hint)
                Hint->Remember(Key, Chunk, Map.Generation);
        }
        Map.SetDepth(*Chunk, Index, Target);
        Least = Target;
    };
    if (!Memo)
    {
        ForEachFootprintCell(XM, YM, Heading, BackM, AheadM, WidthM, true, Press);
        return;
    }
    double Margins[4] = {0.0, 0.0, 0.0, 0.0}; // the scalar walk measures none: a memo without margins skips nothing
    const bool bMargins = ForEachFootprintCell(XM, YM, Heading, BackM, AheadM, WidthM, true, Press, Margins);
    // Every cell the walk visited holds at least Least now. Lowerings is read after the walk: a walk only deepens.
    *Memo = FPressMemo{bMargins, Least, Along, Map.Generation,
                       Map.Lowerings, XM, YM, BackM, AheadM, WidthM, Heading.Cos, Heading.Sin,
                       Margins[0], Margins[1], Margins[2], Margins[3]};
}

uint64_t FRutMap::Hash() const
{
    std::vector<uint64_t> Keys;
    Keys.reserve(Chunks.size());
    for (const auto& [Key, C] : Chunks)
        Keys.push_back(Key);
    std::sort(Keys.begin(), Keys.end());
    uint64_t H = FnvOffsetBasis;
    for (uint64_t Key : Keys)
    {
        const FChunk& C = Chunks.at(Key);
        H = Fnv1a(&Key, sizeof Key, H);
        H = Fnv1a(C.Depth, sizeof C.Depth, H);
        H = Fnv1a(C.Tilled, sizeof C.Tilled, H);
    }
    return H;
}

size_t FRutMap::CellCountDriven() const
{
    size_t N = 0;
    for (const auto& [Key, C] : Chunks)
        for (int I = 0; I < ChunkCells * ChunkCells; ++I)
            N += (C.Depth[I] > 0 || C.IsTilled(I)) ? 1 : 0;
    return N;
}

size_t FRutMap::MemoryBytes() const
{
    // Each node holds the key, the chunk and the next pointer (libstdc++), plus one bucket pointer.
    const size_t Node = sizeof(void*) + sizeof(uint64_t) + sizeof(FChunk) + sizeof(size_t);
    return Chunks.size() * Node + Chunks.bucket_count() * sizeof(void*) + sizeof(*this);
}
} // namespace Acres
