// AcresVehicleModelInternal.h: the contact laws PrepareWheel calls for every wheel in every step, inline for
// AcresWheelLoad.cpp (as calls into AcresContactLaws.cpp they cost BM_WheelStep about 3 %), and the shear and force
// laws of each Newton evaluation, inline for ShearForceAndSlope in AcresDriveline.cpp. AcresContactLaws.cpp
// defines the public laws of AcresVehicleModel.h from these: one body each. Not part of the core's public API.
#pragma once

#include "AcresSimModel.h"
#include "AcresSoilModel.h"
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

ACRES_INLINE inline FValueSlope ShearDisplacementAndSlope(double ShearDisplacementM, double TreadSpeedMS, double VxMS,
                                                          double RelaxationLengthM, double DtS,
                                                          double TreadSpeedSlope)
{
    // ShearDisplacement's expressions, j+ = Num / Den, and d/dx of it where the clamp does not hold it.
    const double Hr = std::max(0.05, RelaxationLengthM);
    const double Rate = std::max({std::abs(TreadSpeedMS), std::abs(VxMS), SlipSpeedFloorMS});
    const double Num = ShearDisplacementM + DtS * (TreadSpeedMS - VxMS), Den = 1.0 + DtS * Rate / Hr;
    const double Free = Num / Den;
    FValueSlope J{std::clamp(Free, -Hr, Hr), 0.0};
    if (std::abs(Free) < Hr)
    {
        // The rate follows |w r| where that is the largest of the three.
        const double Sign = TreadSpeedMS > 0.0 ? 1.0 : (TreadSpeedMS < 0.0 ? -1.0 : 0.0);
        const double DRate =
            std::abs(TreadSpeedMS) >= std::max(std::abs(VxMS), SlipSpeedFloorMS) ? TreadSpeedSlope * Sign : 0.0;
        J.Slope = (DtS * TreadSpeedSlope * Den - Num * DtS * DRate / Hr) / (Den * Den);
    }
    return J;
}

ACRES_INLINE inline FValueSlope JanosiForceAndSlope(double ShearCapacityN, double SlipT, double ContactLengthM,
                                                    double ShearModulusM)
{
    const double E = std::exp(-std::abs(SlipT) * ContactLengthM / (2.0 * ShearModulusM));
    const double Magnitude = ShearCapacityN * (1.0 - E);
    return {SlipT >= 0.0 ? Magnitude : -Magnitude, ShearCapacityN * (ContactLengthM / (2.0 * ShearModulusM)) * E};
}

ACRES_INLINE inline FValueSlope TyreForceAndSlope(const FTyreForceInput& In)
{
    FValueSlope F = In.Law == EContactLaw::Soil
                        ? JanosiForceAndSlope(In.GripForceN, In.SlipT, In.ContactLengthM, In.ShearModulusM)
                        : HardSurfaceForceAtGripAndSlope(In.GripForceN, In.SlipT, In.SlipStiffness);
    const double Limit = std::max(0.0, In.LimitN);
    if (std::abs(F.Value) >= Limit)
        F = {std::clamp(F.Value, -Limit, Limit), 0.0}; // the friction circle holds it
    return F;
}
} // namespace Acres::ContactLaws
