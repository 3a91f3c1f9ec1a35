// AcresSoilModel.h: the soil library, the soil state and the tyre on the ground.
//
// Reference: the Acres page "Tyre and Soil" (the spec). Published laws, one function each:
//   van Genuchten (1980) retention, Lu and Likos (2006) suction stress, Wroth and Wood (1978) undrained
//   strength, Prandtl/Reissner/Vesic (1973) bearing factors, Reece (1965) scaling of the Bekker moduli,
//   Ayers and Perumpral (1982) cone index, Bekker (1960, 1969) sinkage and compaction work,
//   Wong (2008) flexible tyre and rigid wheel, Lyasko (2010) slip sinkage, Janosi and Hanamoto (1961),
//   Brixius (1987) / ASABE D497.7 as the test reference.
// Units: SI everywhere (m, N, Pa, kg/m^3, m/s); angles in radians unless the name ends in Deg.
// Bekker moduli: k_c in N/m^(n+1), k_phi in N/m^(n+2) (the spec's kN values times 1000).
// Validated against: every value of the spec's Example States and Worked Example (physics_tests).
#pragma once

#include "AcresSimModel.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace Acres
{
/// One texture class of the soil library (spec, "Soil Library"). SI units; angles in degrees as named.
struct FSoilClass
{
    const char* Id;                 ///< identifier, e.g. "silt_loam"
    const char* Name;               ///< display name, e.g. "Silt Loam"
    double SandPct;                 ///< [%] representative sand content (information only)
    double ClayPct;                 ///< [%] representative clay content (information only)
    double ThetaResidual;           ///< [m^3/m^3] theta_r
    double ThetaSaturated;          ///< [m^3/m^3] theta_s of the class (before the density limit)
    double VgAlphaPerM;             ///< [1/m] alpha_vg
    double VgN;                     ///< [-] n_vg
    double LooseDensityKgM3;        ///< [kg/m^3] rho_l, tilled soil
    double FirmDensityKgM3;         ///< [kg/m^3] rho_f, settled soil
    double MaxDensityKgM3;          ///< [kg/m^3] rho_m, compaction limit
    double LiquidLimit;             ///< [kg/kg] LL (0 for a soil without plasticity)
    double PlasticLimit;            ///< [kg/kg] PL
    double ConductivityMS;          ///< [m/s] saturated conductivity K_s
    double LooseCohesionPa;         ///< [Pa] c' at rho_l
    double FirmCohesionPa;          ///< [Pa] c' at rho_f
    double LooseFrictionDeg;        ///< [deg] phi' at rho_l
    double FirmFrictionDeg;         ///< [deg] phi' at rho_f
    double BekkerN;                 ///< [-] sinkage exponent n
    double BekkerKc;                ///< [N/m^(n+1)] k_c at the reference state
    double BekkerKphi;              ///< [N/m^(n+2)] k_phi at the reference state
    double ReferenceDensityKgM3;    ///< [kg/m^3] density of the reference state
    double ReferenceSaturation;     ///< [-] S_e of the reference state
    double LooseJanosiM;            ///< [m] shear deformation modulus K at rho_l
    double FirmJanosiM;             ///< [m] K at rho_f
    double BulldozingShare;         ///< [-] beta_class, bulldozing share of loose soil
    double StructureFactor;         ///< [-] S_t, intact over remoulded strength
    double RubberFrictionDry;       ///< [-] mu_r dry
    double RubberFrictionWet;       ///< [-] mu_r wet
    double RubberAdhesionPa;        ///< [Pa] c_a
    double MetalFrictionDryDeg;     ///< [deg] soil-metal friction angle, dry
    double MetalFrictionWetDeg;     ///< [deg] soil-metal friction angle, wet
    double MetalAdhesionPa;         ///< [Pa] peak soil-metal adhesion
    double ConeIndexPa;             ///< [Pa] CI_ref at rho_f and S_e 0.6
    double ConeWidth;               ///< [(kg/kg)^2] C_2
    double ConePeak;                ///< [kg/kg] C_3
    double ConeDensityExponent;     ///< [-] 3 for all classes
    double ConeShapeExponent;       ///< [-] q (source table only, not in soil_library.json)
};

/// The seven classes in the order of the spec's tables (sand ... clay).
std::span<const FSoilClass> SoilLibrary();
/// Class by index 0..6 of the library; the index is clamped to the table.
const FSoilClass& SoilClassAt(int Index);
/// The index in SoilLibrary() of a class that is the table's own entry (its address), or nullopt for any other
/// class (a copy, a custom class of a test or a tool), found by comparing addresses as integers and then by
/// equality, never by a pointer difference (undefined for a class outside the table).
std::optional<size_t> SoilLibraryIndexOf(const FSoilClass& Class);
/// Class by identifier, or nullptr when unknown.
const FSoilClass* FindSoilClass(std::string_view Id);
/// The valid identifiers, comma separated, for error messages.
std::string SoilClassIdList();

/// Texture groups of the soil units of a survey (spec, "Surface under a Wheel").
enum class ESoilTexture { Fine, Medium, Coarse };
/// fine -> silty_clay_loam, medium -> silt_loam, coarse -> sandy_loam.
const FSoilClass& SoilClassFromTexture(ESoilTexture Texture);
/// The texture group of a wilting point [m^3/m^3]: >= 0.19 fine, <= 0.10 coarse, otherwise medium.
ESoilTexture SoilTextureFromWiltingPoint(double WiltingTheta);
/// "fine", "medium", "coarse" -> group; anything else -> nullopt.
std::optional<ESoilTexture> ParseSoilTexture(std::string_view Name);

// ---- Published laws, one pure function each --------------------------------------------------------------

/// van Genuchten (1980): matric suction [Pa] at the effective saturation, psi = rho_w g / alpha ((S_e^(-1/m) - 1)^(1/n)),
/// m = 1 - 1/n, without the spec's 1.5 MPa cap (the caller applies it).
double VanGenuchtenSuctionPa(double Se, double AlphaPerM, double N);
/// Inverse of van Genuchten (1980): effective saturation at a suction [Pa].
double VanGenuchtenSaturation(double SuctionPa, double AlphaPerM, double N);
/// Mualem (1976) with van Genuchten (1980): unsaturated conductivity K_s S_e^0.5 [1 - (1 - S_e^(1/m))^m]^2 [m/s].
double MualemConductivityMS(double Se, double SaturatedConductivityMS, double VgN);
/// Lu and Likos (2006): suction stress S_e psi [Pa], capped at 150 kPa (spec).
double LuLikosSuctionStressPa(double Se, double SuctionPa);
/// Wroth and Wood (1978): undrained strength S_t 170 kPa 100^(-max(0, LI)) + c_R [Pa].
double WrothWoodUndrainedStrengthPa(double LiquidityIndex, double StructureFactor, double RootCohesionPa);

/// Bearing capacity factors for a friction angle phi [rad]: Prandtl N_c, Reissner N_q, Vesic (1973) N_gamma.
struct FBearingFactors
{
    double Nc;      ///< [-] (N_q - 1)/tan phi; pi + 2 for tan phi < 1e-4
    double Nq;      ///< [-] e^(pi tan phi) tan^2(pi/4 + phi/2)
    double Ngamma;  ///< [-] 2 (N_q + 1) tan phi
};
FBearingFactors BearingFactors(double PhiRad);
/// Bearing capacity Q = c N_c + 1/2 gamma B N_gamma of a strip of width B = 0.5 m [Pa] (spec, "Bekker Moduli").
double BearingCapacityPa(double CohesionPa, double PhiRad, double UnitWeightNM3);
/// The same with the factors given (the undrained 4 deg's are a constant).
double BearingCapacityPa(double CohesionPa, const FBearingFactors& Factors, double UnitWeightNM3);

/// Ayers and Perumpral (1982) cone index with the spec's shape exponent, before the undrained limit [Pa].
double AyersPerumpralConeIndexPa(const FSoilClass& Class, double DensityKgM3, double GravimetricWater);

// ---- Soil state ------------------------------------------------------------------------------------------

/// Spec constants of SoilStateAt.
inline constexpr double ParticleDensityKgM3 = 2650.0;     ///< [kg/m^3]
inline constexpr double SuctionLimitPa = 1.5e6;           ///< [Pa] cap of the van Genuchten suction
inline constexpr double SuctionStressLimitPa = 150e3;     ///< [Pa] cap of the suction stress
inline constexpr double UndrainedFrictionDeg = 4.0;       ///< [deg]
inline constexpr double BearingFootingWidthM = 0.5;       ///< [m] B of the bearing measure
inline constexpr double ConeFactor = 15.0;                ///< [-] CI <= 15 c_u for undrained soil
inline constexpr double ConeIndexMinPa = 20e3;            ///< [Pa]
inline constexpr double ConeIndexMaxPa = 6e6;             ///< [Pa]
inline constexpr double RepresentativeStressPa = 100e3;   ///< [Pa] normal stress of CohesionPa / FrictionDeg
inline constexpr double MaxRootCohesionPa = 50e3;         ///< [Pa] range of c_R is 0 .. 50 kPa
inline constexpr double FieldCapacitySuctionPa = 33e3;    ///< [Pa]
inline constexpr double WiltingSuctionPa = 1500e3;        ///< [Pa]

/// The soil of one class at one water content, density, surface wetness and root cohesion (spec, "Soil State").
struct FSoilState
{
    const FSoilClass* Class = nullptr;
    double Theta = 0;                   ///< [m^3/m^3] water content as given
    double DensityKgM3 = 0;             ///< [kg/m^3] dry density after the clamp 0.7 rho_l .. rho_m
    double Wetness = 0;                 ///< [-] surface wetness xi, 0..1
    double RootCohesionPa = 0;          ///< [Pa] c_R, 0..50 kPa
    double DensityPosition = 0;         ///< [-] P: 0 loose, 1 firm
    double Looseness = 0;               ///< [-] Lambda = clamp(1 - P, 0, 1)
    double DrainedFrictionDeg = 0;      ///< [deg] phi'
    double TanDrainedFriction = 0;      ///< [-] tan phi', for SoilShearStrengthPa
    double DrainedCohesionPa = 0;       ///< [Pa] c'
    double JanosiKM = 0;                ///< [m] K_soil, shear deformation modulus of the soil
    double ThetaSaturated = 0;          ///< [m^3/m^3] theta_s(rho)
    double EffectiveSaturation = 0;     ///< [-] S_e, 0.001 .. 1
    double GravimetricWater = 0;        ///< [kg/kg] w = theta rho_w / rho
    double UnitWeightNM3 = 0;           ///< [N/m^3] gamma, moist unit weight
    double BuoyantUnitWeightNM3 = 0;    ///< [N/m^3] gamma', of the bearing capacity
    double SuctionPa = 0;               ///< [Pa] psi
    double SuctionStressPa = 0;         ///< [Pa] sigma_s
    double CohesionWithSuctionPa = 0;   ///< [Pa] c_d = c' + sigma_s tan phi' + c_R
    double LiquidityIndex = 0;          ///< [-] LI (0 for a soil without plasticity)
    double UndrainedStrengthPa = 0;     ///< [Pa] c_u
    double UndrainedShare = 0;          ///< [-] f_u
    double CohesionPa = 0;              ///< [Pa] c, representative for 100 kPa
    double FrictionDeg = 0;             ///< [deg] phi, representative for 100 kPa
    double BearingCapacityPa = 0;       ///< [Pa] Q_state
    double BearingRatio = 0;            ///< [-] beta_Q = Q_state / Q_ref, 0.02 .. 50
    double BekkerKc = 0;                ///< [N/m^(n+1)] k_c
    double BekkerKphi = 0;              ///< [N/m^(n+2)] k_phi
    double BekkerN = 0;                 ///< [-] n
    double ConeIndexPa = 0;             ///< [Pa] CI, 20 kPa .. 6 MPa
    double RubberFriction = 0;          ///< [-] mu_r
    double RubberAdhesionPa = 0;        ///< [Pa] c_a
    double MetalFrictionDeg = 0;        ///< [deg] delta_m
    double MetalAdhesionPa = 0;         ///< [Pa] a_m
    double BulldozingShare = 0;         ///< [-] beta = beta_class Lambda
};

/// Evaluates a class at a water content, a dry density, a surface wetness and a root cohesion.
/// Documented behaviour for input outside the model's domain (the simulation never sees NaN):
///   - density is clamped to 0.7 rho_l .. rho_m (spec); a non-finite or non-positive density uses rho_f;
///   - theta enters through S_e, clamped to 0.001 .. 1 (spec); a non-finite theta uses theta_r (dry);
///   - wetness is clamped to 0..1 and root cohesion to 0..50 kPa; non-finite values use 0.
/// Callers that take user input check it first with CheckSoilInputs, which names the bad value.
FSoilState SoilStateAt(const FSoilClass& Class, double Theta, double DensityKgM3, double Wetness = 0.0,
                       double RootCohesionPa = 0.0);

/// Shear strength tau(sigma) [Pa] at a normal stress [Pa], the drained and undrained blend of the spec.
double SoilShearStrengthPa(const FSoilState& State, double NormalStressPa);

/// Water content [m^3/m^3] of a class at a suction [Pa] and a density (inverse van Genuchten, theta_s(rho)).
double SoilThetaAtSuction(const FSoilClass& Class, double SuctionPa, double DensityKgM3);
/// theta_s(rho) = max(theta_r + 0.02, min(theta_s, 0.95 (1 - rho / 2650))).
double SaturatedThetaAtDensity(const FSoilClass& Class, double DensityKgM3);
/// S_e = clamp((theta - theta_r) / (theta_s - theta_r), 0.001, 1) (spec, Soil State): the one effective saturation
/// of the soil state, the legacy contact and the water model.
inline double EffectiveSaturation(double Theta, double ThetaResidual, double ThetaSaturated)
{
    return std::clamp((Theta - ThetaResidual) / (ThetaSaturated - ThetaResidual), 0.001, 1.0);
}
/// h_r = max(0.05, l / 2) [m]: the relaxation length of a contact of length l (spec, Tyre on Soil and Hard Surfaces).
inline double RelaxationLengthOf(double ContactLengthM) { return std::max(0.05, ContactLengthM / 2.0); }
/// theta at an effective saturation and a density (the inverse of the S_e of the spec).
double ThetaAtSaturation(const FSoilClass& Class, double Se, double DensityKgM3);
/// Field capacity (33 kPa) and wilting point (1500 kPa) at the firm density.
double FieldCapacityTheta(const FSoilClass& Class);
/// The water content at the field-capacity suction at a dry density [m^3/m^3] (SoilThetaAtSuction's value).
double FieldCapacityThetaAt(const FSoilClass& Class, double DensityKgM3);
double WiltingTheta(const FSoilClass& Class);

/// Density of undisturbed ground from the traffic compaction t_c: rho_f + t_c (rho_m - rho_f).
double DensityFromCompaction(const FSoilClass& Class, double TrafficCompaction);
/// Density below a rut by mass conservation in the layer H_c (half of the rut volume is compaction):
/// min(rho_m, max(rho_0, rho_0 H_c / (H_c - 0.5 z_rut))), z_rut limited to 0 .. 0.8 H_c.
double CompactedDensity(const FSoilClass& Class, double UndisturbedDensityKgM3, double RutDepthM,
                        double CompactionLayerM);

// ---- Tyre on hard ground (spec, "Tyre on Hard Ground") -----------------------------------------------------

/// One tyre: the keys of the block vehicle of tractor.json for one axle, in SI.
struct FTyreParams
{
    double RadiusM = 0.9051;            ///< [m] r, unloaded radius
    double WidthM = 0.65;               ///< [m] b, section width
    double InflationPa = 80e3;          ///< [Pa] p_i; 0 selects a tyre with a fixed footprint (rigid on soil)
    double CarcassPa = 20e3;            ///< [Pa] p_c, carcass stiffness as a pressure
    double AspectRatio = 0.65;          ///< [-] a_r, section height over width
    double Hysteresis = 0.25;           ///< [-] k_h, rolling resistance per unit relative deflection
    double LugHeightM = 0.04;           ///< [m] h_l; 0 is a smooth tyre
    double LugAreaRatio = 0.25;         ///< [-] a_l, share of the contact under the lug faces
    double TreadKM = 0.01;              ///< [m] K_tread, shear compliance of tread and carcass
    double FixedRateNM = 400e3;         ///< [N/m] vertical rate used only when InflationPa is 0

    double GroundPressurePa() const { return InflationPa + CarcassPa; } ///< p_g = p_i + p_c
    double SectionHeightM() const { return AspectRatio * WidthM; }      ///< h = a_r b
    static FTyreParams MaxxumFront();   ///< 540/65R28 at 80 kPa
    static FTyreParams MaxxumRear();    ///< 650/65R38 at 80 kPa
};

/// Checks a tyre for the model: a message naming the bad value and its range, or nullopt.
std::optional<std::string> CheckTyre(const FTyreParams& Tyre);

/// The inflated torus membrane on hard ground (function TyreDeflection of the spec).
struct FTyreDeflection
{
    double DeflectionM = 0;         ///< [m] delta = min(0.45 r, N / k_t)
    double VerticalRateNM = 0;      ///< [N/m] k_t = 2 pi p_g sqrt(r b / 2), or the fixed rate at p_i = 0
    double ContactAreaM2 = 0;       ///< [m^2] A = N / p_g (b l at p_i = 0)
    double ContactLengthM = 0;      ///< [m] l = 2 sqrt(2 r delta)
    double RollingCoefficient = 0;  ///< [-] f on soil: k_h delta / max(0.05, b a_r), or 0.01 at p_i = 0
};
/// LoadN below zero is taken as zero (a wheel off the ground); CheckTyre and CheckLoad report bad input.
FTyreDeflection TyreDeflection(const FTyreParams& Tyre, double LoadN);

/// The rolling-resistance torque T_h = min(f, 0.45) N r [N m] (spec, "Motion Resistance").
inline constexpr double MaxRollingCoefficient = 0.45;
double RollingResistanceTorqueNm(double RollingCoefficient, double LoadN, double RadiusM);

/// Checks a wheel load: finite and not negative.
std::optional<std::string> CheckLoad(double LoadN);

// ---- Tyre on soil (spec, "Pressure and Sinkage", "Motion Resistance", "Shear Capacity") ---------------------

enum class ETyreMode : int
{
    None = 0,      ///< no load: the wheel does not touch the ground
    Flexible = 1,  ///< p_i > 0 and p_g < p_gcr: flat bottom at p_g
    Rigid = 2,     ///< all other conditions: a rigid wheel at z_0
};

/// One contact of a tyre on a soil state, with every intermediate a HUD or a test needs.
struct FTyreContact
{
    ETyreMode Mode = ETyreMode::None;
    double LoadN = 0;                   ///< [N] N
    double BekkerKPaM = 0;              ///< [Pa/m^n] k = k_c / b + k_phi
    double RigidSinkageM = 0;           ///< [m] z_0 (Bekker)
    double RigidPressurePa = 0;         ///< [Pa] p_gcr = k z_0^n
    double SinkageM = 0;                ///< [m] z of the mode, before the limit
    double SinkageNoSlipM = 0;          ///< [m] z_s = min(z, z_max)
    double SlipSinkageM = 0;            ///< [m] z_j (Lyasko), at the slip lag
    double WheelDepthM = 0;             ///< [m] z_w = max(z_rut, z_j)
    double RutDepthM = 0;               ///< [m] z_rut before the pass
    double FlatLengthM = 0;             ///< [m] l_f
    double DeflectionM = 0;             ///< [m] delta on soil
    double ContactLengthM = 0;          ///< [m] l
    double ContactAreaM2 = 0;           ///< [m^2] A = b l
    double PressurePa = 0;              ///< [Pa] p = N / A
    double CompactionResistanceN = 0;   ///< [N] R_c
    double BulldozingResistanceN = 0;   ///< [N] R_b
    double LugEmbedding = 0;            ///< [-] e
    double LugRatio = 0;                ///< [-] lambda = e h_l / b
    double SoilCapacityN = 0;           ///< [N] H_soil
    double InterfaceCapacityN = 0;      ///< [N] H_int
    double InterfaceShare = 0;          ///< [-] eta_i
    double ShearCapacityN = 0;          ///< [N] H
    double GripRatio = 0;               ///< [-] mu = H / N
    double ShearModulusM = 0;           ///< [m] K = K_soil + K_tread
    double RelaxationLengthM = 0;       ///< [m] h_r = max(0.05, l / 2)

    double ResistanceN() const { return CompactionResistanceN + BulldozingResistanceN; } ///< R = R_c + R_b
};

/// The sinkage part of TyreOnSoil: the mode, z_0, p_gcr, z, z_s and z_j. PrepareWheel's bisection calls it.
struct FTyreSinkage
{
    ETyreMode Mode = ETyreMode::None;
    double RigidSinkageM = 0;   ///< [m] z_0
    double RigidPressurePa = 0; ///< [Pa] p_gcr
    double SinkageM = 0;        ///< [m] z
    double SinkageNoSlipM = 0;  ///< [m] z_s
    double SlipSinkageM = 0;    ///< [m] z_j
    double FlatLengthM = 0;     ///< [m] l_f
    double DeflectionM = 0;     ///< [m] delta on soil
};

// ---- The laws of TyreOnSoil, one pure function each (spec, "Pressure and Sinkage", "Motion Resistance",
// ---- "Shear Capacity"); TyreOnSoil is their composition -------------------------------------------------------

/// Bekker's pressure-sinkage modulus k = k_c / b + k_phi [Pa/m^n] (spec, "Pressure and Sinkage").
double BekkerModulusPaM(double Kc, double Kphi, double WidthM);
/// Bekker (1960): sinkage z_0 of a rigid wheel, [3 N / ((3 - n)(k_c + b k_phi) sqrt(2 r))]^(2 / (2 n + 1))
/// (spec, "Pressure and Sinkage"; clarification 2: (k_c + b k_phi)).
double BekkerRigidSinkageM(double LoadN, double Kc, double Kphi, double N, double WidthM, double RadiusM);
/// Bekker's pressure at a sinkage, p = k z^n [Pa]: p_gcr = k z_0^n below the rigid wheel (spec, "Pressure and Sinkage").
double BekkerPressurePa(double BekkerKPaM, double N, double SinkageM);
/// Wong (2008) flexible tyre: the flat bottom carries p_g, so z_f = (p_g / k)^(1/n) [m], whatever the load
/// (spec, "Pressure and Sinkage", the flexible mode's sinkage).
double FlexibleSinkageM(double GroundPressurePa, double BekkerKPaM, double N);
/// The load N* at which the rigid wheel's ground pressure reaches p_g, so that every load above it is in the flexible
/// mode: z_0(N*) = z_f gives N* = z_f^((2n+1)/2) (3 - n)(k_c + b k_phi) sqrt(2 r) / 3 [N] (the inverse of
/// BekkerRigidSinkageM; spec, "Pressure and Sinkage", the mode condition p_g < p_gcr).
double FlexibleThresholdLoadN(double FlexibleSinkageM, double Kc, double Kphi, double N, double WidthM,
                              double RadiusM);
/// Flat length of the flexible mode, l_f = min(N / (b p_g), 1.6 r) [m] (spec, "Pressure and Sinkage").
double FlexibleFlatLengthM(double LoadN, double WidthM, double GroundPressurePa, double RadiusM);
/// Deflection of the flexible mode, delta = r - sqrt(r^2 - l_f^2 / 4) [m] (spec, "Pressure and Sinkage").
double FlexibleDeflectionM(double RadiusM, double FlatLengthM);
/// Lyasko (2010): slip sinkage z (1 + s~) / (1 - 0.5 s~), s~ in 0 .. 0.9 (spec, "Pressure and Sinkage").
double LyaskoSlipSinkageM(double SinkageM, double SlipLag);

/// The mode and the sinkage of a tyre on a soil state at a load (the sinkage part of TyreOnSoil): z_0 and p_gcr, the
/// mode, z, l_f and delta, z_s = min(z, z_max), z_j = min(Lyasko(z), z_max). A load of zero or less: Mode None.
FTyreSinkage TyreSinkage(const FSoilState& Soil, const FTyreParams& Tyre, double LoadN, double SlipLag,
                         double MaxSinkageM);
/// The contact of the spec: the rear half of the flat part plus the front arc up to the soil surface.
struct FContactGeometry
{
    double ContactLengthM = 0;      ///< [m] l = max(0.05, l_f / 2 + sqrt(r^2 - (r - delta - z_j)^2)), arc r where r - delta - z_j <= 0
    double ContactAreaM2 = 0;       ///< [m^2] A = b l
    double PressurePa = 0;          ///< [Pa] p = N / A
    double RelaxationLengthM = 0;   ///< [m] h_r = max(0.05, l / 2) (spec, "Longitudinal Force")
};
FContactGeometry ContactGeometry(double RadiusM, double WidthM, double LoadN, double FlatLengthM, double DeflectionM,
                                 double SlipSinkageM);

/// Bekker compaction work per metre: b k (z_s^(n+1) - z_r^(n+1)) / (n + 1) [N], z_r = min(z_rut, z_s), before the
/// entry-angle factor (spec, "Motion Resistance").
double BekkerCompactionWorkN(double WidthM, double BekkerKPaM, double N, double SinkageM, double RutDepthM);
/// Compaction resistance R_c = work(z_s, z_rut) sqrt(z_j / z_s), 0 for z_s = 0 [N]: the slip sinkage only in the
/// entry angle (spec, "Motion Resistance").
double CompactionResistanceN(double WidthM, double BekkerKPaM, double N, double SinkageNoSlipM, double SlipSinkageM,
                             double RutDepthM);
/// Bulldozing resistance R_b = beta b (0.67 (2/3) c z_f K_pc + 1/2 z_f^2 gamma K_pgamma) on the new sinkage
/// z_f = max(0, z_j - z_rut), with Terzaghi's local shear tan phi* = 2/3 tan phi (clarification 10) and the bearing
/// factors of phi*; 0 for beta = 0 or z_f = 0 [N] (spec, "Motion Resistance").
double BulldozingResistanceN(const FSoilState& Soil, double WidthM, double SlipSinkageM, double RutDepthM);
/// Embedded fraction of the lugs e = clamp((p / (a_l k))^(1/n) / h_l, 0, 1); 0 for a smooth tyre (h_l = 0)
/// (spec, "Shear Capacity", Lugs).
double LugEmbedding(double PressurePa, const FTyreParams& Tyre, double BekkerKPaM, double N);
/// Soil shear capacity with Bekker's grouser factors, H_soil = A [tau(0)(1 + 2 lambda) + (tau(p) - tau(0))
/// (1 + 0.64 lambda (pi/2 - atan lambda))], lambda = e h_l / b [N] (spec, "Shear Capacity", Soil).
double GrouserSoilCapacityN(const FSoilState& Soil, double ContactAreaM2, double PressurePa, double LugRatio);
/// Interface capacity of rubber on soil, H_int = c_a A + mu_r N [N] (spec, "Shear Capacity", Interface).
double InterfaceCapacityN(const FSoilState& Soil, double ContactAreaM2, double LoadN);
/// Interface share eta_i = 1 - (1 - a_l) e (1 - f_u) (spec, "Shear Capacity", Interface).
double InterfaceShare(double LugAreaRatio, double LugEmbedding, double UndrainedShare);
/// Shear capacity H = H_soil - eta_i max(0, H_soil - H_int) [N] (spec, "Shear Capacity").
double ShearCapacityN(double SoilCapacityN, double InterfaceCapacityN, double InterfaceShare);

/// The contact of a tyre at a sinkage already found (TyreSinkage at this load, or the fast step's equal one): the
/// contact geometry, R_c, R_b, the lugs and the shear capacity, written into Out (every field; a load of zero or less
/// gives Mode None and no force). TyreOnSoil is TyreSinkage followed by this.
void TyreContactAtSinkage(const FSoilState& Soil, const FTyreParams& Tyre, double LoadN, double RutDepthM,
                          const FTyreSinkage& Sinkage, FTyreContact& Out);

/// Puts a tyre on a soil state (function TyreOnSoil of the spec). SlipLag is s~, clamped to 0 .. 0.9;
/// RutDepthM is the rut before the pass (the caller gives the state at the compacted density);
/// MaxSinkageM is z_max (soil.max_sinkage_m). A load of zero or less gives Mode None and no force.
FTyreContact TyreOnSoil(const FSoilState& Soil, const FTyreParams& Tyre, double LoadN, double SlipLag = 0.0,
                        double RutDepthM = 0.0, double MaxSinkageM = 0.35);

// ---- Hard surfaces (spec, "Hard Surfaces") ----------------------------------------------------------------

inline constexpr double DefaultHardSlipStiffness = 9.0; ///< [-] k_s of the Maxxum (FVehicleParameters::HardSlipStiffness)
/// mu = mu_0 (1 - clamp(xi, 0, 1) (1 - q_w)).
double HardSurfaceFriction(double DryFriction, double WetToDryRatio, double Wetness);
/// The legacy model's wet factor 1 - 0.35 xi, for all hard surfaces.
double LegacyHardWetFactor(double Wetness);
/// F_s = mu N tanh(k_s s_t): the smooth friction curve of a hard surface [N].
double HardSurfaceForce(double Friction, double LoadN, double SlipT, double SlipStiffness = DefaultHardSlipStiffness);
/// HardSurfaceForceAtGrip and its slope dF/ds_t = G k_s (1 - tanh^2), with one tanh: the law's one definition.
FValueSlope HardSurfaceForceAtGripAndSlope(double GripForceN, double SlipT, double SlipStiffness);
/// The same at the grip mu N of a contact: F_s = G tanh(k_s s_t) [N] (TyreForce's hard law), its AndSlope's value.
inline double HardSurfaceForceAtGrip(double GripForceN, double SlipT, double SlipStiffness)
{
    return HardSurfaceForceAtGripAndSlope(GripForceN, SlipT, SlipStiffness).Value;
}

// ---- Brixius (1987), ASABE D497.7: the reference of the tests --------------------------------------------

struct FBrixiusResult
{
    double MobilityNumber = 0;          ///< [-] B_n
    double GrossTractionRatio = 0;      ///< [-] GT / W
    double MotionResistanceRatio = 0;   ///< [-] MR / W
    double NetTractionRatio = 0;        ///< [-] NT / W
    double TractiveEfficiency = 0;      ///< [-] (1 - s) NT / GT
};
/// B_n = (CI b d / W) (1 + 5 delta/h) / (1 + 3 b/d); GT/W = 0.88 (1 - e^(-0.1 B_n))(1 - e^(-7.5 s)) + 0.04;
/// MR/W = 1/B_n + 0.04 + 0.5 s / sqrt(B_n) (bias-ply equations, ASABE D497.7).
FBrixiusResult BrixiusTraction(double ConeIndexPa, double WidthM, double DiameterM, double SectionHeightM,
                               double DeflectionM, double LoadN, double Slip);
/// The same for a tyre of the model, with its hard-ground deflection at the load.
FBrixiusResult BrixiusTraction(double ConeIndexPa, const FTyreParams& Tyre, double LoadN, double Slip);

/// Checks user input for SoilStateAt. Returns a message naming the bad value and the allowed range, or nullopt.
std::optional<std::string> CheckSoilInputs(double Theta, double DensityKgM3, double Wetness, double RootCohesionPa);
} // namespace Acres
