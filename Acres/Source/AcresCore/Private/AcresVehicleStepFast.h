// AcresVehicleStepFast.h: the fast step's internal kernels, which take the stepper's sinkage cache (the scratch of
// FVehicleStepScratch). Not part of the core's public API: StepWheels and StepWheelsBatch call them, and the tests
// and the model fuzzer check them against the plain laws (WheelLoadBisection, TyreSinkage) bit for bit.
#pragma once

#include "AcresSoilModelFast.h"
#include "AcresVehicleModelFast.h"
#include "AcresVehicleStep.h"

#include <span>

namespace Acres
{
/// The fast step's load bisection: the decisions of WheelLoadBisection, bit for bit, with trial loads above the
/// cached N* answered by the constant flexible depth (the cache is filled for this soil and tyre first).
double WheelLoadBisectionFast(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                              double SlipLag, FSinkageCache& Cache);
/// The bisections of many wheels at once, their 18 steps interleaved; each load is that of WheelLoadBisection.
void WheelLoadBisectionBatch(std::span<const FWheelParams* const> Wheels, std::span<const FGroundSample* const> Grounds,
                             std::span<const FWheelKinematics* const> Motions, std::span<const double> SlipLags,
                             std::span<FSinkageCache* const> Caches, std::span<double> LoadsN);
/// The soil sinkage of the fast step at a bisected load: FlexibleTyreSinkage above the cache's N* (the mode is known),
/// else TyreSinkage; the same bits as TyreSinkage but z_0 and p_gcr, which decide nothing there.
FTyreSinkage FastTyreSinkage(const FGroundSample& Ground, const FTyreParams& Tyre, double LoadN, double SlipLag,
                             const FSinkageCache& Cache);
} // namespace Acres
