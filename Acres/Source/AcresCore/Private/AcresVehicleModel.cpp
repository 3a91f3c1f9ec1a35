// AcresVehicleModel.cpp: tyre force laws and the wheels of a vehicle. See AcresVehicleModel.h.
#include "AcresVehicleModel.h"

#include "AcresSimModel.h"
#include "AcresSoilModel.h"

#include <algorithm>
#include <cmath>

namespace Acres
{
double ShearDisplacement(double ShearDisplacementM, double TreadSpeedMS, double VxMS, double RelaxationLengthM,
                         double DtS)
{
    const double Hr = std::max(0.05, RelaxationLengthM);
    const double Rate = std::max({std::abs(TreadSpeedMS), std::abs(VxMS), SlipSpeedFloorMS});
    const double J = (ShearDisplacementM + DtS * (TreadSpeedMS - VxMS)) / (1.0 + DtS * Rate / Hr);
    return std::clamp(J, -Hr, Hr);
}

double JanosiForce(double ShearCapacityN, double SlipT, double ContactLengthM, double ShearModulusM)
{
    const double Magnitude = ShearCapacityN * (1.0 - std::exp(-std::abs(SlipT) * ContactLengthM / (2.0 * ShearModulusM)));
    return SlipT >= 0.0 ? Magnitude : -Magnitude;
}

double TyreForce(const FTyreForceInput& In)
{
    const double Fs = In.Law == EContactLaw::Soil
                          ? JanosiForce(In.GripForceN, In.SlipT, In.ContactLengthM, In.ShearModulusM)
                          : In.GripForceN * std::tanh(In.SlipStiffness * In.SlipT);
    const double Limit = std::max(0.0, In.LimitN);
    return std::clamp(Fs, -Limit, Limit);
}

double EffectiveResistance(double ResistanceN, double VxMS, double StaticLoadN, double DtS)
{
    const double Limit = StaticLoadN * std::abs(VxMS) / (GravityMS2 * DtS);
    return std::clamp(ResistanceN * std::tanh(VxMS / 0.1), -Limit, Limit);
}

double LagSlip(double SlipLag, double SlipValue, double ContactLengthM, double VxMS, double DtS)
{
    const double Abs = std::abs(SlipValue);
    const double Ts = std::max(0.1, ContactLengthM) / std::max(0.3, std::abs(VxMS));
    return std::clamp(Abs + (SlipLag - Abs) * std::exp(-DtS / Ts), 0.0, 0.9);
}

double LateralForceTarget(double CorneringStiffnessPerLoad, double LoadN, double SlipAngleRad, double GripForceN)
{
    const double Limit = std::max(0.0, GripForceN);
    return std::clamp(-CorneringStiffnessPerLoad * LoadN * SlipAngleRad, -Limit, Limit);
}

double RelaxLateralForce(double LateralForceN, double TargetN, double VxMS, double RelaxationLengthM, double DtS)
{
    return TargetN + (LateralForceN - TargetN) *
                         std::exp(-DtS * std::max(SlipSpeedFloorMS, std::abs(VxMS)) / RelaxationLengthM);
}

double FrictionCircleLimit(double GripForceN, double LateralForceN)
{
    return std::sqrt(std::max(0.0, GripForceN * GripForceN - LateralForceN * LateralForceN));
}

FVec2 WaterDrag(FVec2 V, double WidthM, double RadiusM, double WaterDepthM, double DragCd)
{
    const double Aw = WidthM * std::clamp(WaterDepthM, 0.0, 2.0 * RadiusM);
    const double Speed = std::hypot(V.X, V.Y);
    const double Scale = -0.5 * WaterDensityKgM3 * DragCd * Aw * Speed;
    return {Scale * V.X, Scale * V.Y};
}

FLegacyContact SoilContact(const FLegacySoilParams& S, double Theta, double LoadN, double RadiusM, double WidthM,
                           double RutDepthM)
{
    FLegacyContact C;
    const double R = RadiusM, B = WidthM, N = std::max(0.0, LoadN);
    C.DeflectionM = std::clamp(0.5 * S.TireDeflectionRatio * R, 0.005, 0.4 * R);
    C.ContactLengthM = 2.0 * std::sqrt(2.0 * R * C.DeflectionM - C.DeflectionM * C.DeflectionM);
    C.ContactAreaM2 = B * C.ContactLengthM;
    C.PressurePa = N / C.ContactAreaM2;
    C.EffectiveSaturation = std::clamp((Theta - S.ThetaResidual) / (S.ThetaSaturated - S.ThetaResidual), 0.001, 1.0);
    const double Se = C.EffectiveSaturation;
    C.BekkerKPaM = (S.BekkerKc / B + S.BekkerKphi) * (1.0 + (S.SaturatedBekkerRatio - 1.0) * Se);
    C.SinkageM = std::min(std::pow(C.PressurePa / C.BekkerKPaM, 1.0 / S.BekkerN), S.MaxSinkageM);
    C.SuctionPa = std::min(S.SuctionCapPa, VanGenuchtenSuctionPa(Se, S.VgAlphaPerM, S.VgN));
    C.ShearCapacityN =
        C.ContactAreaM2 * (S.CohesionPa + (C.PressurePa + Se * C.SuctionPa) * std::tan(DegToRad(S.FrictionDeg)));
    // The soil resistance is part of the rolling coefficient in this model.
    const double Z = C.SinkageM, Np1 = S.BekkerN + 1.0;
    const double RutShare = Z > 0.0 ? std::clamp(RutDepthM / Z, 0.0, 1.0) : 1.0;
    const double SoilPart = N > 0.0 ? B * C.BekkerKPaM * std::pow(Z, Np1) / (Np1 * N) * (1.0 - std::pow(RutShare, Np1))
                                    : 0.0;
    C.RollingCoefficient = 0.01 + SoilPart;
    return C;
}

double Longitudinal(const FLegacyContact& Contact, double SlipValue, double JanosiKM)
{
    return JanosiForce(Contact.ShearCapacityN, SlipValue, Contact.ContactLengthM, JanosiKM);
}
} // namespace Acres
