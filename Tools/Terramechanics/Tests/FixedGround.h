// FixedGround.h: the test double of a wheel's ground (IWheelGroundSource), one ground for every wheel: a hard
// surface or a soil class, with standing water; ruts pressed when asked. Core only, so that acres_tsan_tests
// (SnapshotThreadTests.cpp) can use it without the tooling.
#pragma once

#include "AcresSoilModel.h"
#include "AcresVehicleRuntime.h"

namespace Acres::Tests
{
class FFixedGround : public IWheelGroundSource
{
public:
    FGroundSample Sample;
    bool bReadsRuts = false;
    int Calls = 0;
    void SampleWheel(int, const FPoint2&, const FPoint2&, FWheelGround& Out) override
    {
        Out.Sample = Sample;
        Out.bReadsRuts = bReadsRuts;
        ++Calls;
    }
};

/// A hard surface: friction 0.8, rolling 0.015, no ruts.
inline FFixedGround HardGround(double WaterDepthM = 0.0)
{
    FFixedGround G;
    G.Sample.Model = EGroundModel::Hard;
    G.Sample.Friction = 0.8;
    G.Sample.Rolling = 0.015;
    G.Sample.WaterDepthM = WaterDepthM;
    return G;
}

/// Firm loam at S_e 0.6 (surface 3), ruts pressed.
inline FFixedGround SoilGround()
{
    FFixedGround G;
    const FSoilClass& Loam = *FindSoilClass("loam");
    G.Sample.Model = EGroundModel::SoilLibrary;
    G.Sample.SurfaceIndex = 3;
    G.Sample.Soil = SoilStateAt(Loam, ThetaAtSaturation(Loam, 0.6, Loam.FirmDensityKgM3), Loam.FirmDensityKgM3);
    G.Sample.MaxSinkageM = 0.35;
    G.bReadsRuts = true;
    return G;
}
} // namespace Acres::Tests
