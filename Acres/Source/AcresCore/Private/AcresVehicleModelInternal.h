// AcresVehicleModelInternal.h: the contact laws PrepareWheel calls for every wheel in every step, inline for
// AcresWheelLoad.cpp (as calls into AcresContactLaws.cpp they cost BM_WheelStep about 3 %). AcresContactLaws.cpp
// defines the public laws of AcresVehicleModel.h from these: one body each. Not part of the core's public API.
#pragma once

#include "AcresSimModel.h"
#include "AcresVehicleModel.h"

#include <algorithm>
#include <cmath>

namespace Acres::ContactLaws
{
ACRES_INLINE inline double LateralForceTarget(double CorneringStiffnessPerLoad, double LoadN, double SlipAngleRad,
                                              double GripForceN)
{
    const double Limit = std::max(0.0, GripForceN);
    return std::clamp(-CorneringStiffnessPerLoad * LoadN * SlipAngleRad, -Limit, Limit);
}

ACRES_INLINE inline double RelaxLateralForce(double LateralForceN, double TargetN, double VxMS,
                                             double RelaxationLengthM, double DtS)
{
    return TargetN + (LateralForceN - TargetN) *
                         std::exp(-DtS * std::max(SlipSpeedFloorMS, std::abs(VxMS)) / RelaxationLengthM);
}

ACRES_INLINE inline double FrictionCircleLimit(double GripForceN, double LateralForceN)
{
    return std::sqrt(std::max(0.0, GripForceN * GripForceN - LateralForceN * LateralForceN));
}

ACRES_INLINE inline FVec2 WaterDrag(FVec2 V, double WidthM, double RadiusM, double WaterDepthM, double DragCd)
{
    const double Aw = WidthM * std::clamp(WaterDepthM, 0.0, 2.0 * RadiusM);
    const double Speed = std::hypot(V.X, V.Y);
    const double Scale = -0.5 * WaterDensityKgM3 * DragCd * Aw * Speed;
    return {Scale * V.X, Scale * V.Y};
}
} // namespace Acres::ContactLaws
