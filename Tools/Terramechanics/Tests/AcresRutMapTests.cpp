// Tests of AcresRutMap: the rut rule (0.65 z_w, never shallower, the 0.35 m cap), the 0.25 m cells, the footprint
// walk, tillage, the memory and the hash.
#include "AcresRutMap.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>

using namespace Acres;

TEST(Ruts, RuleCapAndCells)
{
    FRutMap M;
    M.Press(1.1, 1.1, 0.10);
    EXPECT_NEAR(M.DepthAt(1.1, 1.1), 0.065, 1e-5);          // 0.65 z_w
    M.Press(1.1, 1.1, 0.05);
    EXPECT_NEAR(M.DepthAt(1.1, 1.1), 0.065, 1e-5);          // never shallower
    M.Press(1.1, 1.1, 1.00);
    EXPECT_NEAR(M.DepthAt(1.1, 1.1), 0.35, 1e-5);           // the 0.35 m cap
    EXPECT_NEAR(M.DepthAt(1.0, 1.249), 0.35, 1e-5);         // same 0.25 m cell
    EXPECT_DOUBLE_EQ(M.DepthAt(1.26, 1.1), 0.0);            // the next cell
    EXPECT_DOUBLE_EQ(M.DepthAt(-0.01, 1.1), 0.0);
    M.Press(-0.01, -0.01, 0.1);                              // negative coordinates: cell -1
    EXPECT_NEAR(M.DepthAt(-0.2, -0.2), 0.065, 1e-5);
    EXPECT_DOUBLE_EQ(M.DepthAt(0.01, 0.01), 0.0);
    // The footprint walk in 0.125 m steps over the length and the width.
    FRutMap F;
    F.PressFootprint(10.0, 10.0, 0.0, 0.2, 0.3, 0.5, 0.02);
    EXPECT_NEAR(F.DepthAt(9.85, 10.0), 0.013, 1e-5);
    EXPECT_NEAR(F.DepthAt(10.29, 9.76), 0.013, 1e-5);
    EXPECT_DOUBLE_EQ(F.DepthAt(10.6, 10.0), 0.0);
    EXPECT_DOUBLE_EQ(F.DepthAt(10.0, 10.5), 0.0);
    EXPECT_EQ(F.CellCountDriven(), 3u * 3u); // 0.5 m x 0.5 m over 0.25 m cells, from 9.8 .. 10.3 and 9.75 .. 10.25
}

TEST(RutRule, NeverShallowerAndNoDeeperThanTheDeepestPass)
{
    // The invariant of RutAfterPass that the footprint press, the farm's layout bound and the save loader rely on:
    // z_rut <- max(z_rut, RutOfOnePass(z_w)) never lowers a rut, and any sequence of passes leaves the deepest
    // single pass's rut, DeepestRutM(max z_w).
    EXPECT_DOUBLE_EQ(RutOfOnePass(0.10), 0.065);  // 0.65 z_w
    EXPECT_DOUBLE_EQ(RutOfOnePass(1.00), 0.35);   // the cap
    EXPECT_DOUBLE_EQ(DeepestRutM(0.50), 0.325);   // below the cap
    EXPECT_DOUBLE_EQ(DeepestRutM(-0.1), 0.0);     // no sinkage: no rut
    const double Depths[] = {0.0, 0.003, 0.02, 0.065, 0.1, 0.2, 0.3, 0.5, 0.6, 1.0};
    for (const double Z : Depths)
        for (const double W : Depths)
        {
            const double After = RutAfterPass(Z, W);
            EXPECT_GE(After, Z) << Z << " " << W;                                  // never shallower
            EXPECT_EQ(After, std::max(Z, RutOfOnePass(W))) << Z << " " << W;      // the press's one target
        }
    // Passes in any order: the deepest pass's rut, never more.
    for (const double W1 : Depths)
        for (const double W2 : Depths)
            for (const double W3 : Depths)
            {
                const double Rut = RutAfterPass(RutAfterPass(RutAfterPass(0.0, W1), W2), W3);
                EXPECT_EQ(Rut, DeepestRutM(std::max({W1, W2, W3}))) << W1 << " " << W2 << " " << W3;
            }
}

TEST(Ruts, MemoryGrowsWithTheAreaDriven)
{
    FRutMap M;
    EXPECT_EQ(M.ChunkCount(), 0u);
    for (double X = 0; X < 100.0; X += 0.02)
        M.PressFootprint(X, 50.0, 0.0, 0.1, 0.2, 0.65, 0.02);
    const size_t After100 = M.MemoryBytes();
    for (double X = 100; X < 200.0; X += 0.02)
        M.PressFootprint(X, 50.0, 0.0, 0.1, 0.2, 0.65, 0.02);
    const size_t After200 = M.MemoryBytes();
    EXPECT_NEAR(static_cast<double>(After200) / static_cast<double>(After100), 2.0, 0.15);
    // Per square metre of track (0.65 m wide): a 4 m chunk of 548 bytes holds 4 m of track.
    const double PerM2 = static_cast<double>(After200) / (200.0 * 0.65);
    EXPECT_LT(PerM2, 300.0);
    // Pressing with no depth makes no chunk.
    FRutMap Empty;
    Empty.PressFootprint(0, 0, 0, 1, 1, 1, 0.0);
    EXPECT_EQ(Empty.ChunkCount(), 0u);
}

TEST(Ruts, CellsAndChunkKeysRoundTrip)
{
    // 0.25 m cells, the cell of a negative coordinate is below zero (floor, not truncation).
    EXPECT_EQ(FRutMap::CellOf(0.0), 0);
    EXPECT_EQ(FRutMap::CellOf(0.2499), 0);
    EXPECT_EQ(FRutMap::CellOf(0.25), 1);
    EXPECT_EQ(FRutMap::CellOf(-0.01), -1);
    EXPECT_EQ(FRutMap::CellOf(-0.25), -1);
    EXPECT_EQ(FRutMap::CellOf(-0.2501), -2);
    for (int64_t X : {int64_t{0}, int64_t{1}, int64_t{-1}, int64_t{123456}, int64_t{-2000000}})
        for (int64_t Y : {int64_t{0}, int64_t{7}, int64_t{-1}, int64_t{-98765}, int64_t{3000000}})
        {
            int64_t Bx = 0, By = 0;
            FRutMap::ChunkCoords(FRutMap::ChunkKey(X, Y), Bx, By);
            EXPECT_EQ(Bx, X);
            EXPECT_EQ(By, Y);
        }
    EXPECT_NE(FRutMap::ChunkKey(1, 0), FRutMap::ChunkKey(0, 1));
}

TEST(Ruts, DepthsAreKeptToTenMicrometresAndTheChunkVolumeIsTheirSum)
{
    FRutMap M;
    M.Press(0.1, 0.1, 0.0123456 / RutShare); // rut 12.3456 mm, kept as 12.35 mm
    EXPECT_NEAR(M.DepthAt(0.1, 0.1), 0.0123456, 0.5 * FRutMap::DepthUnitM);
    EXPECT_NEAR(M.DepthAt(0.1, 0.1), 0.01235, 1e-12);
    M.Press(0.4, 0.1, 0.10);                 // the next cell: 65 mm
    M.Press(3.9, 3.9, 1.00);                 // the same 4 m chunk: 0.35 m
    // Volume: depth x 0.0625 m^2 per cell (a float: 7 digits).
    const double Volume = (0.01235 + 0.065 + 0.35) * RutCellM * RutCellM;
    EXPECT_NEAR(M.ChunkVolumeM3(2.0, 2.0), Volume, 1e-6 * Volume);
    EXPECT_DOUBLE_EQ(M.ChunkVolumeM3(4.1, 2.0), 0.0); // the next chunk
    EXPECT_EQ(M.ChunkCount(), 1u);
    EXPECT_EQ(M.CellCountDriven(), 3u);
    // A press of no depth, a negative or NaN depth, or at a NaN point makes nothing.
    FRutMap Empty;
    Empty.Press(1.0, 1.0, 0.0);
    Empty.Press(1.0, 1.0, -0.1);
    Empty.Press(1.0, 1.0, NAN);
    Empty.Press(NAN, 1.0, 0.1);
    Empty.Press(1.0, INFINITY, 0.1);
    EXPECT_EQ(Empty.ChunkCount(), 0u);
}

TEST(Ruts, TillingRemovesTheRutOfItsCellOnly)
{
    FRutMap M;
    M.Press(1.1, 1.1, 0.10);
    M.Press(1.4, 1.1, 0.10);
    M.Till(1.1, 1.1);
    EXPECT_DOUBLE_EQ(M.DepthAt(1.1, 1.1), 0.0);
    EXPECT_TRUE(M.IsTilled(1.1, 1.1));
    EXPECT_TRUE(M.CellAt(1.0, 1.2).bTilled); // the same cell
    EXPECT_NEAR(M.DepthAt(1.4, 1.1), 0.065, 1e-12);
    EXPECT_FALSE(M.IsTilled(1.4, 1.1));
    EXPECT_NEAR(M.ChunkVolumeM3(1.1, 1.1), 0.065 * RutCellM * RutCellM, 1e-9);
    // A later pass ruts the tilled cell again; it stays marked tilled.
    M.Press(1.1, 1.1, 0.02);
    EXPECT_NEAR(M.DepthAt(1.1, 1.1), 0.013, 1e-12);
    EXPECT_TRUE(M.IsTilled(1.1, 1.1));
}

TEST(Ruts, HashIsOfTheContentNotOfTheHistory)
{
    FRutMap A, B;
    A.Press(1.0, 1.0, 0.05);
    A.Press(-7.0, 30.0, 0.20);
    A.Press(1.0, 1.0, 0.10);
    B.Press(-7.0, 30.0, 0.20);
    B.Press(1.0, 1.0, 0.10);
    EXPECT_EQ(A.Hash(), B.Hash());
    const FRutMap Copy = A;
    EXPECT_EQ(Copy.Hash(), A.Hash());
    B.Press(1.0, 1.0, 0.11); // 71.5 mm instead of 65 mm
    EXPECT_NE(A.Hash(), B.Hash());
    FRutMap C = A;
    C.Till(50.0, 50.0); // a tillage mark where there was no rut
    EXPECT_NE(C.Hash(), A.Hash());
    A.Clear();
    EXPECT_EQ(A.Hash(), FRutMap().Hash());
}
