#include "AcresRutMap.h"

#include <algorithm>
#include <cmath>

namespace Acres
{
namespace
{
int64_t FloorDiv(int64_t A, int64_t B) { return (A >= 0) ? A / B : -((-A + B - 1) / B); }
} // namespace

int64_t FRutMap::CellOf(double M) { return static_cast<int64_t>(std::floor(M / RutCellM)); }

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

FRutMap::FChunk& FRutMap::Get(int64_t CellX, int64_t CellY, int& Index)
{
    const int64_t Cx = FloorDiv(CellX, ChunkCells), Cy = FloorDiv(CellY, ChunkCells);
    Index = static_cast<int>((CellY - Cy * ChunkCells) * ChunkCells + (CellX - Cx * ChunkCells));
    return Chunks[ChunkKey(Cx, Cy)];
}

double FRutMap::DepthAt(double XM, double YM) const
{
    int Index = 0;
    const FChunk* C = Find(CellOf(XM), CellOf(YM), Index);
    return C ? C->DepthM[Index] : 0.0;
}

void FRutMap::Press(double XM, double YM, double WheelDepthM)
{
    if (!(WheelDepthM > 0.0))
        return;
    int Index = 0;
    FChunk& C = Get(CellOf(XM), CellOf(YM), Index);
    C.DepthM[Index] = static_cast<float>(RutAfterPass(C.DepthM[Index], WheelDepthM));
}

void FRutMap::SetDepth(int64_t CellX, int64_t CellY, float DepthM)
{
    int Index = 0;
    Get(CellX, CellY, Index).DepthM[Index] = DepthM;
}

void FRutMap::Till(double XM, double YM)
{
    int Index = 0;
    FChunk& C = Get(CellOf(XM), CellOf(YM), Index);
    C.DepthM[Index] = 0.0f;
    C.bTilled[Index] = 1;
}

bool FRutMap::IsTilled(double XM, double YM) const
{
    int Index = 0;
    const FChunk* C = Find(CellOf(XM), CellOf(YM), Index);
    return C && C->bTilled[Index];
}

void FRutMap::PressFootprint(double XM, double YM, double HeadingRad, double BackM, double AheadM, double WidthM,
                             double WheelDepthM)
{
    if (!(WheelDepthM > 0.0))
        return;
    const double Cx = std::cos(HeadingRad), Cy = std::sin(HeadingRad);
    const int Along = std::max(0, static_cast<int>(std::ceil((BackM + AheadM) / FootprintStepM)));
    const int Across = std::max(0, static_cast<int>(std::ceil(WidthM / FootprintStepM)));
    for (int I = 0; I <= Along; ++I)
    {
        const double S = -BackM + std::min(BackM + AheadM, I * FootprintStepM);
        for (int K = 0; K <= Across; ++K)
        {
            const double T = -0.5 * WidthM + std::min(WidthM, K * FootprintStepM);
            Press(XM + S * Cx - T * Cy, YM + S * Cy + T * Cx, WheelDepthM);
        }
    }
}

size_t FRutMap::CellCountDriven() const
{
    size_t N = 0;
    for (const auto& [Key, C] : Chunks)
        for (int I = 0; I < ChunkCells * ChunkCells; ++I)
            N += (C.DepthM[I] > 0.0f || C.bTilled[I]) ? 1 : 0;
    return N;
}

size_t FRutMap::MemoryBytes() const
{
    // Each node holds the key, the chunk and the next pointer (libstdc++), plus one bucket pointer.
    const size_t Node = sizeof(void*) + sizeof(uint64_t) + sizeof(FChunk) + sizeof(size_t);
    return Chunks.size() * Node + Chunks.bucket_count() * sizeof(void*) + sizeof(*this);
}
} // namespace Acres
