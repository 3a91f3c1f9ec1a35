// VehicleBench.h: the planar test stand. The Maxxum (or the Polaris) on a flat plane or a slope, with the same
// vehicle runtime as the game (FAcresVehicleRuntime: StepWheels, the standstill hold, the wheel forces, the rut map
// with the game's rule). The chassis moves in the pitch plane (x along the plane, z normal to it, pitch);
// the wheel loads come from the suspension; a drawbar force acts at the hitch. Fixed step, 1/120 s by default.
//
// Modes: a drawbar-pull sweep at set slips (the wheel speeds are set, the travel speed is held by the drawbar),
// a set pull (the driveline drives against a given drawbar force), a parked vehicle, a coast-down.
#pragma once

#include "AcresConfig.h"
#include "AcresRutMap.h"
#include "AcresVehicleRuntime.h"
#include "AcresVehicleStep.h"

#include <functional>
#include <string>
#include <vector>

namespace Acres::Bench
{
/// A uniform soil condition of the stand (or a hard surface).
struct FSoilCondition
{
    std::string Name = "firm";
    EGroundModel Model = EGroundModel::SoilLibrary;
    const FSoilClass* Class = nullptr;
    double Theta = 0.2;                 ///< [m^3/m^3]
    double DensityKgM3 = 0.0;           ///< [kg/m^3] undisturbed
    double Wetness = 0.0;               ///< [-]
    double RootCohesionPa = 0.0;        ///< [Pa]
    FSurfaceTemplate Hard;              ///< Model == Hard
    FLegacySoilParams Legacy;           ///< Model == LegacySoil
    FSoilState Undisturbed() const;     ///< the state without ruts (SoilLibrary)
};

/// The named conditions of a class (Docs/TestStand.md): firm (rho_f, S_e 0.6: the cone index is CI_ref, the ASABE
/// D497 reference value), tilled (rho_l, S_e 0.8), wet (rho_f, S_e 0.85), saturated (rho_f, S_e 1), fc (rho_f, field
/// capacity), dry (rho_f, wilting point), loose (rho_l, S_e 0.02), compacted (traffic compaction 0.7, S_e 0.6) and
/// reference (the class's reference density and saturation, where beta_Q = 1).
/// Theta, when given (>= 0), replaces the condition's water content. Unknown names return nullopt.
std::optional<FSoilCondition> NamedCondition(const FSoilClass& Class, const std::string& Name, double Theta = -1.0);
std::vector<std::string> ConditionNames();

struct FBenchOptions
{
    double DtS = DefaultStepS;          ///< [s]
    double SlopeRad = 0.0;              ///< [rad] uphill along +x
    double SpeedMS = 2.0;               ///< [m/s] travel speed of the set-slip mode
    /// The vehicle's own rut map (the rears run in the front ruts). Off for the drawbar test against Brixius,
    /// whose equations predict each tyre on undisturbed soil of the field's cone index.
    bool bRuts = false;
    double CompactionLayerM = 0.3;      ///< [m] H_c
    double InitialRutM = 0.0;           ///< [m] ruts of earlier passes along both tracks (with bRuts)
    /// The settling of a set-slip point (Docs/TestStand.md, "Settling"): the stand runs until the pull and the
    /// front slip have converged -- over the last ConvergeWindowS neither moved by more than ConvergeTolerance
    /// (the pull relative to the weight, the slip absolute) -- and then averages AverageS. bConverge false is the
    /// old fixed run: the whole DurationS, averaging the last second.
    bool bConverge = true;
    double ConvergeTolerance = 1e-4;    ///< [-]
    double ConvergeWindowS = 0.5;       ///< [s]
    double MinSettleS = 0.5;            ///< [s] no check before this (the chassis drops onto its tyres)
    double AverageS = 0.25;             ///< [s] averaging window after convergence
    /// The converged run's start (Docs/TestStand.md, "Settling"): the chassis at the static sinkage of its tyres and
    /// each wheel's slip lag at its slip; for the first StaticStartS the chassis is held at rest and moved to the
    /// balance of its forces each step (StepStatic), then released. 0: the chassis drops from the surface.
    double StaticStartS = 0.5;          ///< [s]
    EStepPath Step = EStepPath::Fast;   ///< StepWheels or StepWheelsReference (the same bits)
    /// [-] set-pull: the stall limit, the highest rear slip of a held point (Docs/TestStand.md, "Held"): 0.3 on soil,
    /// 0.15 on hard surfaces (the slip up to which OECD Code 2 reports the maximum pull).
    double StallSlip = 0.3;
};

namespace Detail
{
/// What the stand keeps besides the runtime, constructed before it (the runtime holds a reference to the config).
struct FBenchSetup
{
    FVehicleConfig Config;
    FSoilCondition Soil;
    FBenchOptions Options;
};
} // namespace Detail

/// One planar vehicle on the stand: the vehicle runtime (AcresVehicleRuntime.h, a member) on the stand's uniform
/// ground, and the stand's constraint (the pitch plane; in set-slip mode the kinematic wheel speeds and the held travel speed).
class FVehicleBench : private Detail::FBenchSetup, private IWheelGroundSource
{
public:
    FVehicleBench(const FVehicleConfig& Config, const FSoilCondition& Soil, const FBenchOptions& Options);

    /// One step. DrawbarN pulls back at the hitch. With SetSlip >= 0 the rear wheels turn at v / (r (1 - s)), the
    /// fronts with the drive lead (with front_drive_engaged false they roll free: AcresVehicleStep.h), and the
    /// travel speed is held (the drawbar takes the pull).
    void Step(const FDriveControls& Controls, double DrawbarN, double SetSlip = -1.0);
    /// One step of static relaxation: the same forces at the pose with no heave or pitch rate, then the pose moved
    /// toward their balance by a Newton step on the springs' stiffness, dz = F_z / sum k, dtheta = M_y / sum k x^2
    /// (the soil in series only softens the springs, so the step never overshoots). The travel and the clock advance.
    void StepStatic(const FDriveControls& Controls, double DrawbarN, double SetSlip);
    /// The start of a set-slip point at rest on the ground: each wheel's slip lag at its set slip, the heave and
    /// pitch at which every wheel carries its static load N_0 at its static depth z_w(N_0) (WheelDepthAtLoad).
    void StartAtStaticSinkage(double SetSlip);

    // Chassis state, in the plane's frame.
    double X = 0, Z = 0, Pitch = 0;     ///< [m], [m], [rad] nose up
    double U = 0, W = 0, Q = 0;         ///< [m/s], [m/s], [rad/s] (Q nose up)
    double TimeS = 0;
    double LastPullN = 0;               ///< [N] drawbar force of the last step (set-slip mode: the pull)

    const FVehicleParameters& Vehicle() const { return Config.Vehicle; }
    double WheelX(int I) const;         ///< [m] longitudinal offset of a wheel from the CG, + forward
    double WheelY(int I) const;         ///< [m] lateral offset, + left
    double LoadSumN() const;
    /// A hash of the whole state (FNV-1a over the bytes of every double), for determinism tests.
    uint64_t StateHash() const;
    /// The vehicle runtime the stand moves (its wheels, ground, forces and ruts of the last step).
    FAcresVehicleRuntime& Runtime() { return VehicleRuntime; }
    const FAcresVehicleRuntime& Runtime() const { return VehicleRuntime; }

private:
    FAcresVehicleRuntime VehicleRuntime;
    /// The runtime's step at the pose, and what the stand's constraint makes of it.
    struct FStandForces
    {
        double ForwardN = 0, NormalN = 0, PitchUpNm = 0; ///< [N], [N], [Nm] net on the chassis, along the plane
    };
    FStandForces StepForces(const FDriveControls& Controls, double DrawbarN, double SetSlip);
    /// [rad/s] the rear wheels' speed at a set slip and the fronts' with the drive lead
    void SetSlipSpeeds(double SetSlip, double& FrontRadS, double& RearRadS) const;
    /// The stand's ground: the condition's soil state at the density below the rut (read ahead of the contact).
    void SampleWheel(int Wheel, const FPoint2& Contact, const FPoint2& Read, FWheelGround& Out) override;
};

/// One point of the drawbar test at a set slip, averaged over the last second of the run.
struct FDrawbarPoint
{
    double Slip = 0;                    ///< [-] set slip of the rear wheels
    double FrontSlip = 0;               ///< [-]
    double PullN = 0;                   ///< [N]
    double NetTractionRatio = 0;        ///< [-] pull / weight
    double TractiveEfficiency = 0;      ///< [-] pull v / axle power
    double FrontLoadN = 0, RearLoadN = 0;        ///< [N] per axle
    double FrontSinkageM = 0, RearSinkageM = 0;  ///< [m] wheel depth z_w
    double FrontRutM = 0, RearRutM = 0;          ///< [m] rut before the wheel
    double RollingResistanceN = 0;      ///< [N] R_eff + T_h / r, all wheels
    double BrixiusNetTractionRatio = 0; ///< [-] for the same loads, slips and cone index
    double Distance = 0;                ///< [-] |model - Brixius|
    double ConeIndexPa = 0;             ///< [Pa] of the undisturbed soil
    double DistanceM = 0;               ///< [m] travelled
    double SpeedMS = 0;                 ///< [m/s]
    int Steps = 0;                      ///< steps run (settling and averaging)
    bool bConverged = false;            ///< steady: the convergence test passed before DurationS (set-pull: the speed)
    /// Held (Docs/TestStand.md, "Held"): set-slip, steady; set-pull, steady at no less than half the asked speed
    /// and a rear slip no higher than the stall limit. NotHeld says why not ("" when held).
    bool bHeld = false;
    std::string NotHeld;
    double AskedSpeedMS = 0;            ///< [m/s] set-slip: the set speed; set-pull: the CVT's or the gear's (GearSpeedMS)
    int LoadsSumToWeight = -1;          ///< 1: the axle loads sum to the weight on the grade within 1 %, 0: not, -1: unchecked
};

/// Why a point is not held, or "" when it is (Docs/TestStand.md, "Held"): not steady, below half the asked speed, or
/// a slip above the stall limit; the reasons that apply, joined by "; " (no comma: a CSV field as it is).
std::string NotHeldReason(bool bSteady, double SpeedMS, double AskedSpeedMS, double Slip, double StallSlip);
/// [m/s] the asked speed of a gear at full throttle: the rated engine speed through the gear's overall ratio on the
/// rear tyre, w_rated / G r_r, the no-slip travel speed at which the governor gives full power.
double GearSpeedMS(const FVehicleParameters& Vehicle, int Gear);

/// Runs the stand at one set slip: until converged, then the averaging window (Options.bConverge), or for
/// DurationS averaging the last second. DurationS caps the converging run too.
FDrawbarPoint RunSetSlip(const FVehicleConfig& Config, const FSoilCondition& Soil, double Slip,
                         const FBenchOptions& Options, double DurationS = 8.0);
/// The sweep over slips; Progress(i, n) is called after each point.
std::vector<FDrawbarPoint> DrawbarSweep(const FVehicleConfig& Config, const FSoilCondition& Soil,
                                        const std::vector<double>& Slips, const FBenchOptions& Options,
                                        const std::function<void(size_t, size_t)>& Progress = {});

/// Sums over the steps of a steady run of what the stand and the game host both report: per axle the mean slip and
/// sinkage of its two wheels and its load, and the rolling resistance of all four wheels (R_eff + T_r / r).
struct FWheelSums
{
    double RearSlip = 0, FrontSlip = 0, RearSinkageM = 0, FrontSinkageM = 0, FrontLoadN = 0, RearLoadN = 0;
    double RollingResistanceN = 0;
    void Add(const FWheelStepOutput& Step);
    void Divide(int Steps); ///< the sums of Steps steps into their means
};

/// The set pull: the driveline at full throttle in a gear pulls DrawbarN until the speed is steady (the means of the
/// last 2 s). A CVT (the Polaris) has no gear: its throttle holds Options.SpeedMS (Gear is not used), up to full
/// throttle, beyond which the speed falls as the pull rises.
struct FSetPullResult : FWheelSums
{
    double SpeedMS = 0, EngineSpeedRadS = 0, NetTractionRatio = 0;
    double AxlePowerW = 0;              ///< [W] sum of drive torque x wheel speed, mean of the last 2 s
    int Steps = 0;
    bool bSteady = false;
};
FSetPullResult RunSetPull(const FVehicleConfig& Config, const FSoilCondition& Soil, double DrawbarN, int Gear,
                          const FBenchOptions& Options, double DurationS = 20.0);

/// The set pull as a drawbar point (the Nebraska / OECD Code 2 practice: the pull is set, the slip measured):
/// Slip is the measured rear slip, SpeedMS the steady speed, bConverged the steadiness of the speed.
FDrawbarPoint RunSetPullPoint(const FVehicleConfig& Config, const FSoilCondition& Soil, double DrawbarN, int Gear,
                              const FBenchOptions& Options, double DurationS = 20.0);
/// Brixius (ASABE D497.7) for a point's loads and slips on the soil's cone index, and the distance to it.
void AddBrixius(FDrawbarPoint& P, const FVehicleConfig& Config, const FSoilCondition& Soil);

/// A parked vehicle (brake on, neutral) for DurationS: how far and how fast it moved after the first second.
struct FParkedResult
{
    double MaxSpeedMS = 0, DriftM = 0, MaxPitchRateRadS = 0, LoadSumN = 0, WeightNormalN = 0;
    bool bHeld = false;
};
FParkedResult RunParked(const FVehicleConfig& Config, const FSoilCondition& Soil, const FBenchOptions& Options,
                        double DurationS = 10.0);

/// A coast-down from a speed in neutral: the time and distance to stop.
struct FCoastResult
{
    double TimeS = 0, DistanceM = 0, MeanDecelerationMS2 = 0;
};
FCoastResult RunCoastDown(const FVehicleConfig& Config, const FSoilCondition& Soil, double SpeedMS,
                          const FBenchOptions& Options, double MaxTimeS = 120.0);
} // namespace Acres::Bench
