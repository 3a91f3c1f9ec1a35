// AcresContactLaws.cpp: the force laws of one tyre: shear displacement, Janosi-Hanamoto and the friction circle with
// their slopes, the effective resistance, the slip lag, the lateral force, water drag, the legacy soil contact.
// See AcresVehicleModel.h.
#include "AcresVehicleModel.h"
#include "AcresVehicleModelInternal.h"

#include "AcresSimModel.h"
#include "AcresSoilModel.h"

#include <algorithm>
#include <cmath>

namespace Acres
{
// The shear displacement, Janosi-Hanamoto and the friction circle: their bodies are in AcresVehicleModelInternal.h
// (inline for the wheel-speed solve's ShearForceAndSlope in AcresDriveline.cpp).
FValueSlope ShearDisplacementAndSlope(double ShearDisplacementM, double TreadSpeedMS, double VxMS,
                                      double RelaxationLengthM, double DtS, double TreadSpeedSlope)
{
    return ContactLaws::ShearDisplacementAndSlope(ShearDisplacementM, TreadSpeedMS, VxMS, RelaxationLengthM, DtS,
                                                  TreadSpeedSlope);
}

FValueSlope JanosiForceAndSlope(double ShearCapacityN, double SlipT, double ContactLengthM, double ShearModulusM)
{
    return ContactLaws::JanosiForceAndSlope(ShearCapacityN, SlipT, ContactLengthM, ShearModulusM);
}

FValueSlope TyreForceAndSlope(const FTyreForceInput& In) { return ContactLaws::TyreForceAndSlope(In); }

double EffectiveResistance(double ResistanceN, double VxMS, double StaticLoadN, double DtS)
{
    const double Limit = StaticLoadN * std::abs(VxMS) / (GravityMS2 * DtS);
    return std::clamp(ResistanceN * SaturatingTanh(VxMS / 0.1), -Limit, Limit);
}

double LagSlip(double SlipLag, double SlipValue, double ContactLengthM, double VxMS, double DtS)
{
    const double Abs = std::abs(SlipValue);
    const double Ts = std::max(0.1, ContactLengthM) / std::max(0.3, std::abs(VxMS));
    return std::clamp(Abs + (SlipLag - Abs) * std::exp(-DtS / Ts), 0.0, 0.9);
}

// The lateral laws and water drag: their bodies are in AcresVehicleModelInternal.h (inline for PrepareWheel).
double LateralForceTarget(double CorneringStiffnessPerLoad, double LoadN, double SlipAngleRad, double GripForceN)
{
    return ContactLaws::LateralForceTarget(CorneringStiffnessPerLoad, LoadN, SlipAngleRad, GripForceN);
}

double RelaxLateralForce(double LateralForceN, double TargetN, double VxMS, double RelaxationLengthM, double DtS)
{
    return ContactLaws::RelaxLateralForce(LateralForceN, TargetN, VxMS, RelaxationLengthM, DtS);
}

double FrictionCircleLimit(double GripForceN, double LateralForceN)
{
    return ContactLaws::FrictionCircleLimit(GripForceN, LateralForceN);
}

FVec2 WaterDrag(FVec2 V, double WidthM, double RadiusM, double WaterDepthM, double DragCd)
{
    return ContactLaws::WaterDrag(V, WidthM, RadiusM, WaterDepthM, DragCd);
}

FLegacyContact SoilContact(const FLegacySoilParams& S, double Theta, double LoadN, double RadiusM, double WidthM,
                           double RutDepthM, double MaxSinkageM)
{
    FLegacyContact C;
    const double R = RadiusM, B = WidthM, N = std::max(0.0, LoadN);
    C.DeflectionM = std::clamp(0.5 * S.TireDeflectionRatio * R, 0.005, 0.4 * R);
    C.ContactLengthM = 2.0 * std::sqrt(2.0 * R * C.DeflectionM - C.DeflectionM * C.DeflectionM);
    C.ContactAreaM2 = B * C.ContactLengthM;
    C.PressurePa = N / C.ContactAreaM2;
    C.EffectiveSaturation = EffectiveSaturation(Theta, S.ThetaResidual, S.ThetaSaturated);
    const double Se = C.EffectiveSaturation;
    C.BekkerKPaM = (S.BekkerKc / B + S.BekkerKphi) * (1.0 + (S.SaturatedBekkerRatio - 1.0) * Se);
    // z = min((p / k)^(1/n), z_max): the same z_max as the soil library (spec, "Legacy Soil Model"), guarded alike.
    const double ZMax = std::isfinite(MaxSinkageM) ? std::max(0.0, MaxSinkageM) : 0.0;
    C.SinkageM = std::min(std::pow(C.PressurePa / C.BekkerKPaM, 1.0 / S.BekkerN), ZMax);
    C.SuctionPa = std::min(S.SuctionCapPa, VanGenuchtenSuctionPa(Se, S.VgAlphaPerM, S.VgN));
    C.ShearCapacityN =
        C.ContactAreaM2 * (S.CohesionPa + (C.PressurePa + Se * C.SuctionPa) * std::tan(DegToRad(S.FrictionDeg)));
    // The soil resistance is part of the rolling coefficient in this model: f = 0.01 + W / N with the Bekker
    // compaction work W = b k (z^(n+1) - min(z_rut, z)^(n+1)) / (n + 1) of the soil model (spec, "Legacy Soil
    // Model": b k z^(n+1) / ((n+1) N) (1 - clamp(z_rut / z, 0, 1)^(n+1)), the same law).
    const double SoilPart = N > 0.0 ? BekkerCompactionWorkN(B, C.BekkerKPaM, S.BekkerN, C.SinkageM, RutDepthM) / N : 0.0;
    C.RollingCoefficient = 0.01 + SoilPart;
    return C;
}

double Longitudinal(const FLegacyContact& Contact, double SlipValue, double JanosiKM)
{
    return JanosiForce(Contact.ShearCapacityN, SlipValue, Contact.ContactLengthM, JanosiKM);
}
} // namespace Acres
