// AcresVehicleModel.h: the force laws of one tyre (spec, "Longitudinal Force", "Lateral Force and Combined Slip",
// "Force on the axle", "Standing Water", "Legacy Soil Model") and the wheels of a vehicle (PrepareWheel,
// SettleWheels, the drivelines) that use them.
//
// References: Janosi and Hanamoto (1961) shear force; Bekker (1960) legacy sinkage; van Genuchten (1980).
// Units: SI; speeds in m/s along the wheel heading (x) and to its right (y) as the spec defines v_x, v_y.
#pragma once

#include <optional>
#include <string>

namespace Acres
{
// ---- Longitudinal ------------------------------------------------------------------------------------------

/// Backward-Euler step of dj/dt = (w r - v_x) - j / h_r max(|w r|, |v_x|, 0.2), clamped to +-h_r:
/// j+ = clamp((j + dt (w r - v_x)) / (1 + dt max(|w r|, |v_x|, 0.2) / h_r), -h_r, h_r). Returns j+ [m].
double ShearDisplacement(double ShearDisplacementM, double TreadSpeedMS, double VxMS, double RelaxationLengthM,
                         double DtS);

/// Janosi and Hanamoto (1961) at the middle of the contact: sign(s_t) H (1 - exp(-|s_t| l / (2 K))) [N].
double JanosiForce(double ShearCapacityN, double SlipT, double ContactLengthM, double ShearModulusM);

/// Which force law a contact uses.
enum class EContactLaw
{
    Soil,  ///< Janosi-Hanamoto on the shear capacity H
    Hard,  ///< mu N tanh(k_s s_t)
};

/// The inputs of the shear force of one contact in one step.
struct FTyreForceInput
{
    EContactLaw Law = EContactLaw::Soil;
    double GripForceN = 0;      ///< [N] mu N: H on soil, mu N on a hard surface
    double SlipT = 0;           ///< [-] transient slip s_t = j / h_r (the steady slip s in the legacy model)
    double ContactLengthM = 0;  ///< [m] l (soil)
    double ShearModulusM = 0;   ///< [m] K = K_soil + K_tread (soil)
    double SlipStiffness = 9;   ///< [-] k_s (hard)
    double LimitN = 0;          ///< [N] F_lim of the friction circle
};
/// F_s of the law, then clamped to +-F_lim (function TyreForce of the spec) [N].
double TyreForce(const FTyreForceInput& In);

/// R_eff = clamp(R tanh(v_x / 0.1), -N_0 |v_x| / (g dt), N_0 |v_x| / (g dt)) [N]: the motion resistance on the axle,
/// zero at standstill and never large enough to reverse the wheel's motion in one step.
double EffectiveResistance(double ResistanceN, double VxMS, double StaticLoadN, double DtS);

/// Lagged slip s~ <- |s| + (s~ - |s|) exp(-dt / T_s), T_s = max(0.1, l) / max(0.3, |v_x|), limited to 0 .. 0.9.
double LagSlip(double SlipLag, double Slip, double ContactLengthM, double VxMS, double DtS);

// ---- Lateral -----------------------------------------------------------------------------------------------

/// F_y* = clamp(-C_alpha N alpha, -mu N, mu N) [N].
double LateralForceTarget(double CorneringStiffnessPerLoad, double LoadN, double SlipAngleRad, double GripForceN);
/// F_y <- F_y* + (F_y - F_y*) exp(-dt max(0.2, |v_x|) / L_r) [N].
double RelaxLateralForce(double LateralForceN, double TargetN, double VxMS, double RelaxationLengthM, double DtS);
/// F_lim = sqrt(max(0, (mu N)^2 - F_y^2)) [N]: the lateral force has priority.
double FrictionCircleLimit(double GripForceN, double LateralForceN);

// ---- Standing water ---------------------------------------------------------------------------------------

struct FVec2
{
    double X = 0, Y = 0;
};
/// F_w = -1/2 rho_w C_d A_w |v_h| v_h with A_w = b min(2 r, h_w) [N]; no buoyancy.
FVec2 WaterDrag(FVec2 HorizontalVelocityMS, double WidthM, double RadiusM, double WaterDepthM, double DragCd);

// ---- Legacy soil model -------------------------------------------------------------------------------------

/// The legacy keys of the block soil of tractor.json, in SI.
struct FLegacySoilParams
{
    double BekkerKc = 20000;            ///< [N/m^(n+1)]
    double BekkerKphi = 2000000;        ///< [N/m^(n+2)]
    double BekkerN = 1.1;               ///< [-]
    double SaturatedBekkerRatio = 0.4;  ///< [-] q_sat
    double CohesionPa = 3000;           ///< [Pa] c
    double FrictionDeg = 28;            ///< [deg] phi
    double JanosiKM = 0.025;            ///< [m] K
    double ThetaResidual = 0.06;        ///< [m^3/m^3]
    double ThetaSaturated = 0.43;       ///< [m^3/m^3]
    double VgAlphaPerM = 2;             ///< [1/m]
    double VgN = 1.6;                   ///< [-]
    double SuctionCapPa = 100000;       ///< [Pa] psi_cap
    double TireDeflectionRatio = 0.2;   ///< [-] d_r
    double MaxSinkageM = 0.35;          ///< [m] z_max
};

/// The legacy rigid footprint on the fixed Bekker soil (function SoilContact of the spec).
struct FLegacyContact
{
    double DeflectionM = 0;         ///< [m] clamp(0.5 d_r r, 0.005, 0.4 r)
    double ContactLengthM = 0;      ///< [m] 2 sqrt(2 r delta - delta^2)
    double ContactAreaM2 = 0;       ///< [m^2] b l
    double PressurePa = 0;          ///< [Pa] N / A
    double EffectiveSaturation = 0; ///< [-]
    double SuctionPa = 0;           ///< [Pa] capped at psi_cap
    double BekkerKPaM = 0;          ///< [Pa/m^n] (k_c/b + k_phi)(1 + (q_sat - 1) S_e)
    double SinkageM = 0;            ///< [m] min((p/k)^(1/n), z_max)
    double ShearCapacityN = 0;      ///< [N] A (c + (p + S_e psi) tan phi)
    double RollingCoefficient = 0;  ///< [-] 0.01 + soil part
};
FLegacyContact SoilContact(const FLegacySoilParams& Soil, double Theta, double LoadN, double RadiusM, double WidthM,
                           double RutDepthM);
/// The legacy longitudinal force: Janosi-Hanamoto on the steady slip s, no shear displacement state [N].
double Longitudinal(const FLegacyContact& Contact, double Slip, double JanosiKM);
} // namespace Acres
