// AcresVehicleModel.h: the force laws of one tyre (spec, "Longitudinal Force", "Lateral Force and Combined Slip",
// "Force on the axle", "Standing Water", "Legacy Soil Model") and the wheels of a vehicle (PrepareWheel,
// SettleWheels, the drivelines) that use them.
//
// References: Janosi and Hanamoto (1961) shear force; Bekker (1960) legacy sinkage; van Genuchten (1980).
// Units: SI; speeds in m/s along the wheel heading (x) and to its right (y) as the spec defines v_x, v_y.
#pragma once

#include "AcresSoilModel.h"

#include <array>
#include <bit>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace Acres
{
// ---- Longitudinal ------------------------------------------------------------------------------------------

/// Backward-Euler step of dj/dt = (w r - v_x) - j / h_r max(|w r|, |v_x|, 0.2), clamped to +-h_r:
/// j+ = clamp((j + dt (w r - v_x)) / (1 + dt max(|w r|, |v_x|, 0.2) / h_r), -h_r, h_r). Returns j+ [m].
/// ShearDisplacement and its slope dj+/dx for a tread speed w r with d(w r)/dx = TreadSpeedSlope (the wheel radius
/// when x is the wheel speed); the slope is 0 where the clamp holds j+ at +-h_r (test
/// VehicleModel.AndSlopeFormsAreTheLaws, against a finite difference).
FValueSlope ShearDisplacementAndSlope(double ShearDisplacementM, double TreadSpeedMS, double VxMS,
                                      double RelaxationLengthM, double DtS, double TreadSpeedSlope);
/// The law is written once, in ShearDisplacementAndSlope; this is its value (one law in one place).
inline double ShearDisplacement(double ShearDisplacementM, double TreadSpeedMS, double VxMS, double RelaxationLengthM,
                                double DtS)
{
    return ShearDisplacementAndSlope(ShearDisplacementM, TreadSpeedMS, VxMS, RelaxationLengthM, DtS, 0.0).Value;
}

/// Janosi and Hanamoto (1961) at the middle of the contact: sign(s_t) H (1 - exp(-|s_t| l / (2 K))) [N].
/// JanosiForce and its slope dF/ds_t = H l / (2 K) exp(-|s_t| l / (2 K)), with one exp: the law's one definition.
FValueSlope JanosiForceAndSlope(double ShearCapacityN, double SlipT, double ContactLengthM, double ShearModulusM);
inline double JanosiForce(double ShearCapacityN, double SlipT, double ContactLengthM, double ShearModulusM)
{
    return JanosiForceAndSlope(ShearCapacityN, SlipT, ContactLengthM, ShearModulusM).Value;
}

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
/// TyreForce and its slope dF/ds_t (JanosiForceAndSlope or HardSurfaceForceAndSlope; 0 where the clamp to +-F_lim
/// holds).
FValueSlope TyreForceAndSlope(const FTyreForceInput& In);
/// F_s of the law, then clamped to +-F_lim (function TyreForce of the spec) [N]: TyreForceAndSlope's value.
inline double TyreForce(const FTyreForceInput& In) { return TyreForceAndSlope(In).Value; }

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
    // z_max is not here: soil.max_sinkage_m (or the vehicle's own limit, the Polaris's 0.2 m) is one value for both
    // soil models (spec, "Block soil"), and it reaches SoilContact as FGroundSample::MaxSinkageM.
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
/// MaxSinkageM is z_max, the vehicle's sinkage limit (soil.max_sinkage_m, or its own), as for TyreOnSoil.
FLegacyContact SoilContact(const FLegacySoilParams& Soil, double Theta, double LoadN, double RadiusM, double WidthM,
                           double RutDepthM, double MaxSinkageM);
/// The legacy longitudinal force: Janosi-Hanamoto on the steady slip s, no shear displacement state [N].
double Longitudinal(const FLegacyContact& Contact, double Slip, double JanosiKM);

// ---- The ground under one wheel ---------------------------------------------------------------------------

/// Which ground model a contact uses (spec, "Scope and Assumptions": three ground models).
enum class EGroundModel
{
    SoilLibrary, ///< a soil class is active: FSoilState and TyreOnSoil
    LegacySoil,  ///< soil.class is absent: the fixed Bekker soil (SoilContact)
    Hard,        ///< asphalt, concrete, gravel: a friction curve and a rolling coefficient
};

/// What the surface selection and the farm give for one wheel in one step.
struct FGroundSample
{
    EGroundModel Model = EGroundModel::Hard;
    int SurfaceIndex = 0;               ///< template index of the session log (6 = mapped)
    FSoilState Soil;                    ///< SoilLibrary: the state at the density below the rut
    const FLegacySoilParams* Legacy = nullptr; ///< LegacySoil: the parameters of the block soil
    double Theta = 0.2;                 ///< [m^3/m^3] water content (legacy and logs)
    double Friction = 0.9;              ///< [-] Hard: mu after the water film
    double Rolling = 0.015;             ///< [-] Hard: the template's rolling coefficient
    double RutDepthM = 0.0;             ///< [m] z_rut at the contact point
    double WaterDepthM = 0.0;           ///< [m] standing water
    double MaxSinkageM = 0.35;          ///< [m] z_max of the vehicle
    bool bSteadySlip = false;           ///< the legacy model: the force uses the steady slip s, also on hard ground
};

// ---- Suspension and wheel parameters -----------------------------------------------------------------------

/// The vertical spring of one wheel: the suspension in series with the tyre (spec, "Load and sinkage together").
struct FSuspensionParams
{
    double RateNM = 300e3;              ///< [N/m] series rate of suspension and tyre
    double DampingNsM = 5e3;            ///< [N s/m]
    double BumpStopM = 0.2;             ///< [m] compression where the bump stop engages
    double BumpStopRateNM = 3e6;        ///< [N/m] added rate beyond the bump stop
};
/// N = max(0, k c + d c' + k_b max(0, c - c_b)) for c > 0, else 0 [N]. c is the compression, c' its rate.
inline double SuspensionLoad(const FSuspensionParams& S, double CompressionM, double CompressionRateMS)
{
    if (!(CompressionM > 0.0))
        return 0.0;
    const double Bump = CompressionM > S.BumpStopM ? CompressionM - S.BumpStopM : 0.0;
    const double N = S.RateNM * CompressionM + S.DampingNsM * CompressionRateMS + S.BumpStopRateNM * Bump;
    return N > 0.0 ? N : 0.0;
}

/// One wheel of a vehicle, as PrepareWheel and SettleWheels need it.
struct FWheelParams
{
    FTyreParams Tyre;
    FSuspensionParams Suspension;
    double StaticLoadN = 17120.0;       ///< [N] N_0
    double InertiaKgM2 = 190.0;         ///< [kg m^2]
    double CorneringStiffnessPerLoad = 5.0; ///< [1/rad] C_alpha
    double LateralRelaxationM = 0.6;    ///< [m] L_r
    double HardSlipStiffness = DefaultHardSlipStiffness; ///< [-] k_s
    double WaterDragCd = 1.1;           ///< [-]
};

/// The state a wheel keeps from step to step: what a save, a replay or a state hash needs, and nothing else (the
/// stepper's caches are in FWheelScratch, AcresVehicleStep.h).
struct FWheelState
{
    double SpeedRadS = 0.0;             ///< [rad/s] omega
    double ShearDisplacementM = 0.0;    ///< [m] j
    double SlipLag = 0.0;               ///< [-] s~
    double LateralForceN = 0.0;         ///< [N] F_y (to the wheel's right, as v_y)
};

/// The motion of the wheel's contact point and its suspension in this step.
struct FWheelKinematics
{
    double CompressionM = 0.0;          ///< [m] of the spring on the undisturbed ground surface (no sinkage)
    double CompressionRateMS = 0.0;     ///< [m/s]
    double VxMS = 0.0;                  ///< [m/s] along the wheel heading
    double VyMS = 0.0;                  ///< [m/s] to the wheel's right
};

/// A wheel after PrepareWheel: the load and the contact, ready for the driveline solve.
struct FPreparedWheel
{
    bool bContact = false;              ///< false: the wheel is off the ground, no tyre force
    EGroundModel Model = EGroundModel::Hard;
    double LoadN = 0.0;                 ///< [N] N from the bisection
    FTyreContact Contact;               ///< SoilLibrary
    FLegacyContact Legacy;              ///< LegacySoil
    double HardDeflectionM = 0.0;       ///< [m] delta on hard ground at N (f, Brixius)
    double WheelDepthM = 0.0;           ///< [m] z_w: the forces act at the bottom of the rut
    double GripForceN = 0.0;            ///< [N] mu N (H on soil)
    double LateralForceN = 0.0;         ///< [N] F_y after the relaxation
    double LimitN = 0.0;                ///< [N] F_lim of the friction circle
    double RollingCoefficient = 0.0;    ///< [-] f
    double ResistanceN = 0.0;           ///< [N] R = R_c + R_b (soil library)
    double ContactLengthM = 0.05;       ///< [m] l
    double RelaxationLengthM = 0.05;    ///< [m] h_r
    double ShearModulusM = 0.02;        ///< [m] K
    EContactLaw Law = EContactLaw::Hard;
    bool bSteadySlip = false;           ///< legacy model: steady slip instead of the shear displacement state
    double SlipStiffness = DefaultHardSlipStiffness;
    double RadiusM = 0.9;               ///< [m]
    double StaticLoadN = 0.0;           ///< [N] N_0 of the R_eff limit
    double InertiaKgM2 = 1.0;           ///< [kg m^2]
    double VxMS = 0.0;                  ///< [m/s] of the contact point, this step
    FVec2 WaterDragN;                   ///< [N] on the contact point (x along, y right)

    double RollingTorqueNm() const { return RollingResistanceTorqueNm(RollingCoefficient, LoadN, RadiusM); }
};

/// The number of bisection steps of PrepareWheel and its range 0 .. 6 N_0 (spec).
inline constexpr int PrepareBisectionSteps = 18;
inline constexpr double PrepareLoadRange = 6.0;

/// The sinkage of the wheel bottom at a load: z_w = max(z_rut, z_j(N)) on soil, 0 on a hard surface [m].
double WheelDepthAtLoad(const FGroundSample& Ground, const FTyreParams& Tyre, double LoadN, double SlipLag);

/// The load of PrepareWheel: the N in 0 .. 6 N_0 with SuspensionLoad(c - z_w(N), c') = N, bisection in 18 steps;
/// 0 off the ground (spec, "Pressure and Sinkage", Load and sinkage together). The plain bisection: the fast step's
/// (AcresVehicleStep.cpp) makes the same decisions, bit for bit.
double WheelLoadBisection(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                          double SlipLag);

/// Load and sinkage solved together, the contact, the lateral force and the friction circle (spec, PrepareWheel).
/// The load is the N in 0 .. 6 N_0 for which SuspensionLoad(c - z_w(N), c') = N, by bisection in 18 steps.
/// Updates State.LateralForceN.
FPreparedWheel PrepareWheel(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                            FWheelState& State, double DtS);
/// PrepareWheel after its bisection: the contact, the lateral force and the friction circle at the load N.
FPreparedWheel PrepareWheelWithLoad(const FWheelParams& Wheel, const FGroundSample& Ground,
                                    const FWheelKinematics& Motion, FWheelState& State, double DtS, double LoadN);
/// The Polaris calls the same function with the wheel parameters of polaris.json (spec, "Shared Use by the Polaris").
FPreparedWheel PrepareUtvWheel(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                               FWheelState& State, double DtS);

// ---- The implicit wheel-speed solve -------------------------------------------------------------------------

/// The shear force of a prepared wheel at an end-of-step wheel speed: j+ by backward Euler (ShearDisplacement),
/// then TyreForce [N]; the legacy model uses the steady slip (Slip). Also returns j+ through ShearDisplacementOut.
double ShearForceAtSpeed(const FPreparedWheel& Wheel, const FWheelState& State, double SpeedRadS, double DtS,
                         double* ShearDisplacementOut = nullptr);
/// The same with its slope dF_s/dw, from ShearDisplacementAndSlope (or SlipAndSlope) and TyreForceAndSlope.
FValueSlope ShearForceAndSlope(const FPreparedWheel& Wheel, const FWheelState& State, double SpeedRadS, double DtS,
                               double* ShearDisplacementOut = nullptr);

/// The end-of-step speed of a wheel driven by an axle torque, with a Coulomb brake of capacity BrakeTorqueNm:
/// exactly 0 when the brake can hold it [rad/s].
double WheelSpeedForTorque(const FPreparedWheel& Wheel, const FWheelState& State, double AxleTorqueNm,
                           double BrakeTorqueNm, double DtS);

/// Drivelines of this project's design (the pages Maxxum 150 Dynamics and Polaris Ranger Dynamics are not available).
enum class EDrivelineKind
{
    Powershift, ///< Maxxum: engine torque curve, gear ratios, launch clutch, front-wheel-drive lead, differentials
    Cvt,        ///< Polaris: constant-power CVT-style drive, hydraulic brakes
};

struct FEngineCurvePoint
{
    double SpeedRadS;   ///< [rad/s]
    double TorqueNm;    ///< [N m] full-load torque
};

struct FDrivelineParameters
{
    EDrivelineKind Kind = EDrivelineKind::Powershift;
    // Powershift (Maxxum)
    double IdleSpeedRadS = 89.0;            ///< [rad/s] engine idle (850 rpm)
    double RatedSpeedRadS = 230.4;          ///< [rad/s] rated speed (2200 rpm)
    double HighIdleSpeedRadS = 246.1;       ///< [rad/s] governor cut-off (2350 rpm)
    std::vector<FEngineCurvePoint> TorqueCurve; ///< full-load torque against speed, ascending speed
    double EngineInertiaKgM2 = 1.8;         ///< [kg m^2]
    std::vector<double> GearRatios;         ///< [-] overall engine to rear axle, one per forward gear
    int Gear = 4;                           ///< index into GearRatios
    double Efficiency = 0.88;               ///< [-] engine to wheels
    double FrontDriveLead = 0.02;           ///< [-] front tread speed over rear tread speed, minus 1
    bool bFrontDriveEngaged = true;         ///< MFWD / AWD engaged
    bool bRearDiffLocked = false;
    bool bFrontDiffLocked = false;
    // Cvt (Polaris)
    double EnginePowerW = 61e3;             ///< [W] at the crankshaft
    double MaxAxleTorqueNm = 1800.0;        ///< [N m] at the rear axle carrier, lowest ratio
    double TopSpeedMS = 26.8;               ///< [m/s] tread speed where the drive torque has faded to zero
    double BrakeMaxPressurePa = 7e6;        ///< [Pa] line pressure at full pedal
    double FrontBrakeGainNmPerPa = 1.1e-4;  ///< [N m / Pa] per front wheel
    double RearBrakeGainNmPerPa = 0.9e-4;   ///< [N m / Pa] per rear wheel
};

/// The driver's controls.
struct FDriveControls
{
    double Throttle = 0.0;              ///< [0..1]
    double Brake = 0.0;                 ///< [0..1] b_k (Maxxum) or the pedal share of the line pressure (Polaris)
    int Gear = -1;                      ///< index of the gear ratio; -1 is neutral (Powershift)
    bool bReverse = false;
};

/// The driveline state between steps.
struct FDrivelineState
{
    double EngineSpeedRadS = 0.0;       ///< [rad/s]
    bool bClutchLocked = false;
    double AxleTorqueNm = 0.0;          ///< [N m] drive torque at the rear carrier, last step
};

/// The wheels of a four-wheel vehicle, in the order FL, FR, RL, RR.
inline constexpr int WheelCount = 4;
enum EWheelIndex : int { FL = 0, FR = 1, RL = 2, RR = 3 };
inline bool IsFrontWheel(int Index) { return Index < 2; }


/// The Maxxum: engine torque curve with a droop governor, the gear ratio, an automatic launch clutch, the front
/// drive with its lead, open or locked differentials, brakes 1.5 b_k N r on every wheel. Solves the end-of-step
/// wheel speeds with the shear displacement integrated by backward Euler for each trial speed. Writes the speeds
/// into States[i].SpeedRadS and updates Driveline.
void SolveDriveline(const FDrivelineParameters& Params, const FDriveControls& Controls,
                    std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                    FDrivelineState& Driveline, double DtS);
/// The Polaris: constant-power CVT-style drive limited by the low ratio and the top speed, hydraulic brakes
/// (line pressure times a torque gain per wheel), all-wheel drive without lead.
void SolveUtvDriveline(const FDrivelineParameters& Params, const FDriveControls& Controls,
                       std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                       FDrivelineState& Driveline, double DtS);

/// The forces of one wheel after the wheel speeds are known (spec, SettleWheels).
struct FWheelForces
{
    double SlipValue = 0.0;             ///< [-] s
    double SlipT = 0.0;                 ///< [-] s_t = j / h_r
    double ShearForceN = 0.0;           ///< [N] F_s after the friction circle
    double EffectiveResistanceN = 0.0;  ///< [N] R_eff
    double LongitudinalForceN = 0.0;    ///< [N] F_x = F_s - R_eff, along the wheel heading
    double LateralForceN = 0.0;         ///< [N] F_y, to the wheel's right
    double RollingTorqueNm = 0.0;       ///< [N m] T_h on the wheel
    double DriveTorqueNm = 0.0;         ///< [N m] axle torque the wheel took this step
};
/// Applies the shear displacement step, F_s, R_eff, F_x = F_s - R_eff and the slip lag to each wheel.
void SettleWheels(std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                  std::span<FWheelForces, WheelCount> Forces, double DtS);

// ---- Standstill hold (this project's brake design; the page Maxxum 150 Dynamics is not available) ---------------

/// Below this speed a braked vehicle whose wheels are all held by their brakes is held by static friction.
inline constexpr double StandstillHoldSpeedMS = 0.05;

/// The spec's shear displacement relaxes at least at 0.2 m/s / h_r, so a tyre under a steady force at standstill
/// creeps at 0.2 s_t m/s (3 mm/s for a Maxxum on a 10 % slope). A braked, stopped vehicle is instead held by static
/// friction: when every wheel in contact ended the driveline solve at zero speed and the chassis moves slower than
/// 0.05 m/s, the tyre force that stops the chassis in this step, -(F_ext + m v / dt), is shared by load, as long as
/// every wheel's share stays within its friction circle F_lim. Otherwise the spec's forces act unchanged.
struct FStandstillHold
{
    bool bHeld = false;
    std::array<double, WheelCount> LongitudinalForceN{}; ///< [N] along each wheel's heading
};
FStandstillHold StandstillHold(std::span<const FPreparedWheel, WheelCount> Wheels,
                               std::span<const FWheelState, WheelCount> States, double ChassisSpeedMS,
                               double ExternalForceN, double MassKg, double DtS);
} // namespace Acres
