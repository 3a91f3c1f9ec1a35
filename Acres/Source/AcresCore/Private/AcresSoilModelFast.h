// AcresSoilModelFast.h: the sinkage law's fast-path form, for the fast step (AcresVehicleStep.cpp) and the tests that
// check it against TyreSinkage. Not part of the core's public API (the laws are AcresSoilModel.h).
#pragma once

#include "AcresSoilModel.h"

namespace Acres
{
/// TyreSinkage in the flexible mode, for a caller that knows the mode from the load (LoadN above
/// FlexibleThresholdLoadN, with a margin beyond its rounding) and holds z_f = FlexibleSinkageM(p_g, k, n): the same
/// expressions, so the same bits as TyreSinkage there, but z_0 and p_gcr, left 0, which decide nothing above N*
/// (test VehicleStep.KnownFlexibleModeIsTyreSinkage).
FTyreSinkage FlexibleTyreSinkage(const FTyreParams& Tyre, double LoadN, double SlipLag, double MaxSinkageM,
                                 double FlatSinkageM);
} // namespace Acres
