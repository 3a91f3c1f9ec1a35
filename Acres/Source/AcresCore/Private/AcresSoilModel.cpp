// AcresSoilModel.cpp: the soil library table and SoilStateAt. See AcresSoilModel.h for the references.
#include "AcresSoilModel.h"
#include "AcresSoilModelFast.h"

#include "AcresSimModel.h"
#include "AcresUnits.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cmath>

namespace Acres
{
namespace
{
constexpr double Cm = 1e-2;
constexpr double MmH = 1e-3 / 3600.0; // mm/h -> m/s
constexpr double Kilo = 1e3;          // kN/m^(n+1) -> N/m^(n+1)

// The spec's three tables, column by column, converted to SI here and nowhere else.
// Sources per group: see the spec's "References" (Carsel and Parrish 1988, Wong 2008 Table 2.3, ...).
constexpr std::array<FSoilClass, 7> Library = {{
    // Id, Name, sand, clay, th_r, th_s, alpha, n, rho_l, rho_f, rho_m, LL, PL, K_s,
    // c'_l, c'_f, phi'_l, phi'_f, n, k_c, k_phi, rho_ref, Se_ref, K_l, K_f, beta, S_t,
    // mu_dry, mu_wet, c_a, metal dry, metal wet, metal adhesion, CI_ref, C2, C3, exponent, q
    {"sand", "Sand", 92, 3, 0.045, 0.43, 14.5, 2.68, 1.45 * MgM3, 1.60 * MgM3, 1.80 * MgM3, 0, 0, 117.8 * MmH,
     0.2 * KPa, 0.5 * KPa, 30, 36, 0.95, 10 * Kilo, 2850 * Kilo, 1.50 * MgM3, 0.02, 2.5 * Cm, 1.2 * Cm, 1.0, 1,
     0.75, 0.65, 0 * KPa, 25, 22, 0.3 * KPa, 0.425e6, 0.010, 0.06, 3, 1},
    {"loamy_sand", "Loamy Sand", 82, 6, 0.057, 0.41, 12.4, 2.28, 1.40 * MgM3, 1.58 * MgM3, 1.80 * MgM3, 0, 0,
     29.9 * MmH, 0.4 * KPa, 1.0 * KPa, 30, 35, 0.85, 8 * Kilo, 1600 * Kilo, 1.45 * MgM3, 0.20, 2.5 * Cm, 1.2 * Cm,
     0.8, 1, 0.78, 0.62, 0 * KPa, 24, 21, 0.5 * KPa, 0.50e6, 0.010, 0.07, 3, 1},
    {"sandy_loam", "Sandy Loam", 65, 10, 0.065, 0.41, 7.5, 1.89, 1.30 * MgM3, 1.52 * MgM3, 1.80 * MgM3, 0.20, 0.16,
     10.9 * MmH, 1.5 * KPa, 3.0 * KPa, 29, 34, 0.66, 6.9 * Kilo, 752 * Kilo, 1.30 * MgM3, 0.50, 2.2 * Cm, 1.2 * Cm,
     0.5, 3, 0.85, 0.60, 0.5 * KPa, 24, 20, 2 * KPa, 1.00e6, 0.008, 0.03, 3, 1},
    {"loam", "Loam", 40, 20, 0.078, 0.43, 3.6, 1.56, 1.25 * MgM3, 1.45 * MgM3, 1.75 * MgM3, 0.30, 0.19, 3.4 * MmH,
     3.0 * KPa, 5.0 * KPa, 30, 34, 1.01, 0.06 * Kilo, 5880 * Kilo, 1.45 * MgM3, 0.60, 2.0 * Cm, 1.0 * Cm, 0.2, 3,
     0.90, 0.55, 1.0 * KPa, 23, 18, 4 * KPa, 1.20e6, 0.004, 0, 3, 1.5},
    {"silt_loam", "Silt Loam", 20, 18, 0.067, 0.45, 2.0, 1.41, 1.15 * MgM3, 1.45 * MgM3, 1.75 * MgM3, 0.31, 0.22,
     6.5 * MmH, 2.5 * KPa, 6.0 * KPa, 29, 33, 0.87, 20 * Kilo, 4000 * Kilo, 1.45 * MgM3, 0.60, 2.0 * Cm, 1.0 * Cm,
     0.15, 3, 0.90, 0.50, 1.5 * KPa, 22, 17, 5 * KPa, 1.20e6, 0.004, 0, 3, 1.5},
    {"silty_clay_loam", "Silty Clay Loam", 10, 34, 0.089, 0.43, 1.0, 1.23, 1.10 * MgM3, 1.40 * MgM3, 1.65 * MgM3,
     0.41, 0.22, 1.0 * MmH, 4.0 * KPa, 10.0 * KPa, 25, 29, 0.73, 41.6 * Kilo, 2471 * Kilo, 1.40 * MgM3, 0.85,
     1.8 * Cm, 0.8 * Cm, 0.1, 3, 0.90, 0.45, 2.0 * KPa, 21, 15, 8 * KPa, 1.30e6, 0.004, 0, 3, 1.5},
    {"clay", "Clay", 20, 55, 0.068, 0.38, 0.8, 1.09, 1.00 * MgM3, 1.25 * MgM3, 1.47 * MgM3, 0.45, 0.22, 0.3 * MmH,
     6.0 * KPa, 15.0 * KPa, 20, 24, 0.50, 13.19 * Kilo, 692.15 * Kilo, 1.25 * MgM3, 0.95, 1.5 * Cm, 0.6 * Cm, 0.1,
     3, 0.85, 0.35, 3.0 * KPa, 20, 12, 10 * KPa, 1.50e6, 0.004, 0, 3, 1.5},
}};

double ClampDensity(const FSoilClass& Class, double DensityKgM3)
{
    if (!std::isfinite(DensityKgM3) || DensityKgM3 <= 0.0)
        DensityKgM3 = Class.FirmDensityKgM3;
    return std::clamp(DensityKgM3, 0.7 * Class.LooseDensityKgM3, Class.MaxDensityKgM3);
}

double Plasticity(const FSoilClass& Class) { return Class.LiquidLimit - Class.PlasticLimit; }

// f_u = smoothstep((S_e - 0.8)/0.2) (LL - PL)/(LL - PL + 0.05) 10/(10 + K_s), K_s in mm/h (spec).
double UndrainedShareOf(const FSoilClass& Class, double Se)
{
    const double Ip = Plasticity(Class);
    if (Ip <= 0.0)
        return 0.0;
    const double KsMmH = Class.ConductivityMS / MmH;
    return Smoothstep((Se - 0.8) / 0.2) * (Ip / (Ip + 0.05)) * (10.0 / (10.0 + KsMmH));
}

// BearingFactors with tan phi given (the soil state has it): the same expressions, so the same bits.
FBearingFactors BearingFactorsWithTan(double PhiRad, double TanPhi);

// The part of the state that the reference state shares: everything up to Q_state.
struct FStrengthCore
{
    double DensityKgM3, P, Lambda, PhiDeg, CPrimePa, JanosiKM, ThetaS, Se, W, Gamma, GammaBuoyant;
    double Psi, SigmaS, Cd, LI, Cu, Fu, QState;
    double TanPhi; // tan phi', once for the state (c_d, the representative pair, TanDrainedFriction)
};

// The undrained friction of 4 deg (spec, "Soil Strength"): its tangent and bearing factors are constants, computed
// once rather than in every soil state (the same expressions, so the same bits).
// (Function statics: a soil state computed in another unit's static initialisation finds them initialised.)
double TanUndrainedFriction()
{
    static const double T = std::tan(DegToRad(UndrainedFrictionDeg));
    return T;
}
const FBearingFactors& UndrainedBearingFactors()
{
    static const FBearingFactors F = BearingFactors(DegToRad(UndrainedFrictionDeg));
    return F;
}

FStrengthCore StrengthCore(const FSoilClass& Class, double Theta, double DensityKgM3, double RootCohesionPa)
{
    FStrengthCore S{};
    const double Rho = ClampDensity(Class, DensityKgM3);
    S.DensityKgM3 = Rho;
    const double Rl = Class.LooseDensityKgM3, Rf = Class.FirmDensityKgM3, Rm = Class.MaxDensityKgM3;
    S.P = std::clamp((Rho - Rl) / (Rf - Rl), -0.5, (Rm - Rl) / (Rf - Rl));
    S.Lambda = std::clamp(1.0 - S.P, 0.0, 1.0);
    const double Pl = Class.LooseFrictionDeg, Pf = Class.FirmFrictionDeg;
    S.PhiDeg = std::clamp(Pl + (Pf - Pl) * S.P, Pl - 3.0, Pf + 4.0);
    S.CPrimePa = std::max(0.0, Class.LooseCohesionPa + (Class.FirmCohesionPa - Class.LooseCohesionPa) * S.P);
    const double Kl = Class.LooseJanosiM, Kf = Class.FirmJanosiM;
    S.JanosiKM = std::clamp(Kl + (Kf - Kl) * S.P, 0.5 * Kf, 1.5 * Kl);

    S.ThetaS = SaturatedThetaAtDensity(Class, Rho);
    S.Se = EffectiveSaturation(Theta, Class.ThetaResidual, S.ThetaS);
    S.W = Theta * WaterDensityKgM3 / Rho;
    S.Gamma = Rho * GravityMS2 * (1.0 + S.W);
    S.GammaBuoyant = S.Gamma - Smoothstep((S.Se - 0.9) / 0.1) * WaterUnitWeightNM3;

    const double PhiRad = DegToRad(S.PhiDeg);
    S.Psi = std::min(SuctionLimitPa, VanGenuchtenSuctionPa(S.Se, Class.VgAlphaPerM, Class.VgN));
    S.SigmaS = LuLikosSuctionStressPa(S.Se, S.Psi);
    S.TanPhi = std::tan(PhiRad);
    S.Cd = S.CPrimePa + S.SigmaS * S.TanPhi + RootCohesionPa;

    const double Ip = Plasticity(Class);
    S.LI = Ip > 0.0 ? (S.W - Class.PlasticLimit) / Ip : 0.0; // 0/0 for non-plastic soils: 0 (convention)
    S.Cu = WrothWoodUndrainedStrengthPa(S.LI, Class.StructureFactor, RootCohesionPa);
    S.Fu = UndrainedShareOf(Class, S.Se);

    // Q_state = (1 - f_u) Q(c_d, phi', gamma') + f_u min(Q(c_d, phi', gamma'), Q(c_u, 4 deg, gamma')).
    const double QDrained = BearingCapacityPa(S.Cd, BearingFactorsWithTan(PhiRad, S.TanPhi), S.GammaBuoyant);
    const double QUndrained = S.Fu > 0.0 ? BearingCapacityPa(S.Cu, UndrainedBearingFactors(), S.GammaBuoyant)
                                         : QDrained;
    S.QState = (1.0 - S.Fu) * QDrained + S.Fu * std::min(QDrained, QUndrained);
    return S;
}

// Q_ref: the full Q_state at the reference density and saturation, no root cohesion (clarification 3).
std::array<double, Library.size()> ComputeReferenceBearing()
{
    std::array<double, Library.size()> Q{};
    for (size_t I = 0; I < Library.size(); ++I)
    {
        const FSoilClass& C = Library[I];
        const double Rho = ClampDensity(C, C.ReferenceDensityKgM3);
        const double Theta = ThetaAtSaturation(C, C.ReferenceSaturation, Rho);
        Q[I] = StrengthCore(C, Theta, Rho, 0.0).QState;
    }
    return Q;
}

double ReferenceBearingPa(const FSoilClass& Class)
{
    static const std::array<double, Library.size()> Q = ComputeReferenceBearing();
    if (const std::optional<size_t> Index = SoilLibraryIndexOf(Class))
        return Q[*Index];
    // A class outside the table (a test fixture): compute on the spot.
    const double Rho = ClampDensity(Class, Class.ReferenceDensityKgM3);
    return StrengthCore(Class, ThetaAtSaturation(Class, Class.ReferenceSaturation, Rho), Rho, 0.0).QState;
}

// S_e at the field-capacity suction of each table class, computed once: the same function, so the same bits.
double FieldCapacitySaturation(const FSoilClass& Class)
{
    static const std::array<double, Library.size()> Se = [] {
        std::array<double, Library.size()> Out{};
        for (size_t I = 0; I < Library.size(); ++I)
            Out[I] = VanGenuchtenSaturation(FieldCapacitySuctionPa, Library[I].VgAlphaPerM, Library[I].VgN);
        return Out;
    }();
    if (const std::optional<size_t> Index = SoilLibraryIndexOf(Class))
        return Se[*Index];
    return VanGenuchtenSaturation(FieldCapacitySuctionPa, Class.VgAlphaPerM, Class.VgN);
}
} // namespace

std::span<const FSoilClass> SoilLibrary() { return Library; }

std::optional<size_t> SoilLibraryIndexOf(const FSoilClass& Class)
{
    const auto At = reinterpret_cast<std::uintptr_t>(&Class), Begin = reinterpret_cast<std::uintptr_t>(Library.data());
    if (At < Begin || (At - Begin) % sizeof(FSoilClass) != 0)
        return std::nullopt;
    const size_t Index = (At - Begin) / sizeof(FSoilClass);
    if (Index >= Library.size() || &Library[Index] != &Class)
        return std::nullopt;
    return Index;
}

const FSoilClass& SoilClassAt(int Index)
{
    return Library[static_cast<size_t>(std::clamp(Index, 0, static_cast<int>(Library.size()) - 1))];
}

const FSoilClass* FindSoilClass(std::string_view Id)
{
    for (const FSoilClass& C : Library)
        if (Id == C.Id)
            return &C;
    return nullptr;
}

std::string SoilClassIdList()
{
    std::string List;
    for (const FSoilClass& C : Library)
    {
        if (!List.empty())
            List += ", ";
        List += C.Id;
    }
    return List;
}

const FSoilClass& SoilClassFromTexture(ESoilTexture Texture)
{
    // Looked up once: this runs for every wheel every step.
    static const FSoilClass* const Fine = FindSoilClass("silty_clay_loam");
    static const FSoilClass* const Coarse = FindSoilClass("sandy_loam");
    static const FSoilClass* const Medium = FindSoilClass("silt_loam");
    switch (Texture)
    {
    case ESoilTexture::Fine: return *Fine;
    case ESoilTexture::Coarse: return *Coarse;
    case ESoilTexture::Medium: break;
    }
    return *Medium;
}

ESoilTexture SoilTextureFromWiltingPoint(double WiltingThetaValue)
{
    if (WiltingThetaValue >= 0.19)
        return ESoilTexture::Fine;
    if (WiltingThetaValue <= 0.10)
        return ESoilTexture::Coarse;
    return ESoilTexture::Medium;
}

std::optional<ESoilTexture> ParseSoilTexture(std::string_view Name)
{
    if (Name == "fine")
        return ESoilTexture::Fine;
    if (Name == "medium")
        return ESoilTexture::Medium;
    if (Name == "coarse")
        return ESoilTexture::Coarse;
    return std::nullopt;
}

// ---- Published laws ---------------------------------------------------------------------------------------

double VanGenuchtenSuctionPa(double Se, double AlphaPerM, double N)
{
    const double M = 1.0 - 1.0 / N;
    return WaterUnitWeightNM3 / AlphaPerM * std::pow(std::pow(Se, -1.0 / M) - 1.0, 1.0 / N);
}

double VanGenuchtenSaturation(double SuctionPa, double AlphaPerM, double N)
{
    const double M = 1.0 - 1.0 / N;
    return std::pow(1.0 + std::pow(AlphaPerM * std::max(0.0, SuctionPa) / WaterUnitWeightNM3, N), -M);
}

double MualemConductivityMS(double Se, double SaturatedConductivityMS, double VgN)
{
    const double S = std::clamp(Se, 0.0, 1.0);
    const double M = 1.0 - 1.0 / VgN;
    const double Inner = 1.0 - std::pow(1.0 - std::pow(S, 1.0 / M), M);
    return SaturatedConductivityMS * std::sqrt(S) * Inner * Inner;
}

double LuLikosSuctionStressPa(double Se, double SuctionPa) { return std::min(SuctionStressLimitPa, Se * SuctionPa); }

double WrothWoodUndrainedStrengthPa(double LiquidityIndex, double StructureFactor, double RootCohesionPa)
{
    return StructureFactor * 170e3 * std::pow(100.0, -std::max(0.0, LiquidityIndex)) + RootCohesionPa;
}

FBearingFactors BearingFactors(double PhiRad) { return BearingFactorsWithTan(PhiRad, std::tan(PhiRad)); }

namespace
{
FBearingFactors BearingFactorsWithTan(double PhiRad, double T)
{
    const double Tq = std::tan(Pi / 4.0 + PhiRad / 2.0);
    FBearingFactors F{};
    F.Nq = std::exp(Pi * T) * Tq * Tq;
    F.Nc = T < 1e-4 ? Pi + 2.0 : (F.Nq - 1.0) / T;
    F.Ngamma = 2.0 * (F.Nq + 1.0) * T;
    return F;
}
} // namespace

double BearingCapacityPa(double CohesionPa, double PhiRad, double UnitWeightNM3)
{
    return BearingCapacityPa(CohesionPa, BearingFactors(PhiRad), UnitWeightNM3);
}

double BearingCapacityPa(double CohesionPa, const FBearingFactors& F, double UnitWeightNM3)
{
    return CohesionPa * F.Nc + 0.5 * UnitWeightNM3 * BearingFootingWidthM * F.Ngamma;
}

double AyersPerumpralConeIndexPa(const FSoilClass& Class, double DensityKgM3, double GravimetricWater)
{
    const double Rf = Class.FirmDensityKgM3;
    const double WRef = ThetaAtSaturation(Class, 0.6, Rf) * WaterDensityKgM3 / Rf;
    const double DRef = WRef - Class.ConePeak, D = GravimetricWater - Class.ConePeak;
    const double Moisture = (Class.ConeWidth + DRef * DRef) / (Class.ConeWidth + D * D);
    return Class.ConeIndexPa * std::pow(DensityKgM3 / Rf, Class.ConeDensityExponent) *
           std::pow(Moisture, Class.ConeShapeExponent);
}

// ---- Soil state -------------------------------------------------------------------------------------------

double SaturatedThetaAtDensity(const FSoilClass& Class, double DensityKgM3)
{
    return std::max(Class.ThetaResidual + 0.02,
                    std::min(Class.ThetaSaturated, 0.95 * (1.0 - DensityKgM3 / ParticleDensityKgM3)));
}

double ThetaAtSaturation(const FSoilClass& Class, double Se, double DensityKgM3)
{
    const double Rho = ClampDensity(Class, DensityKgM3);
    return Class.ThetaResidual + Se * (SaturatedThetaAtDensity(Class, Rho) - Class.ThetaResidual);
}

double SoilThetaAtSuction(const FSoilClass& Class, double SuctionPa, double DensityKgM3)
{
    return ThetaAtSaturation(Class, VanGenuchtenSaturation(SuctionPa, Class.VgAlphaPerM, Class.VgN), DensityKgM3);
}

double FieldCapacityThetaAt(const FSoilClass& Class, double DensityKgM3)
{
    return ThetaAtSaturation(Class, FieldCapacitySaturation(Class), DensityKgM3);
}

double FieldCapacityTheta(const FSoilClass& Class) { return FieldCapacityThetaAt(Class, Class.FirmDensityKgM3); }

double WiltingTheta(const FSoilClass& Class)
{
    return SoilThetaAtSuction(Class, WiltingSuctionPa, Class.FirmDensityKgM3);
}

FSoilState SoilStateAt(const FSoilClass& Class, double Theta, double DensityKgM3, double Wetness,
                       double RootCohesionPa)
{
    if (!std::isfinite(Theta))
        Theta = Class.ThetaResidual;
    Wetness = std::isfinite(Wetness) ? std::clamp(Wetness, 0.0, 1.0) : 0.0;
    RootCohesionPa = std::isfinite(RootCohesionPa) ? std::clamp(RootCohesionPa, 0.0, MaxRootCohesionPa) : 0.0;

    const FStrengthCore S = StrengthCore(Class, Theta, DensityKgM3, RootCohesionPa);
    FSoilState St;
    St.Class = &Class;
    St.Theta = Theta;
    St.DensityKgM3 = S.DensityKgM3;
    St.Wetness = Wetness;
    St.RootCohesionPa = RootCohesionPa;
    St.DensityPosition = S.P;
    St.Looseness = S.Lambda;
    St.DrainedFrictionDeg = S.PhiDeg;
    St.TanDrainedFriction = S.TanPhi;
    St.DrainedCohesionPa = S.CPrimePa;
    St.JanosiKM = S.JanosiKM;
    St.ThetaSaturated = S.ThetaS;
    St.EffectiveSaturation = S.Se;
    St.GravimetricWater = S.W;
    St.UnitWeightNM3 = S.Gamma;
    St.BuoyantUnitWeightNM3 = S.GammaBuoyant;
    St.SuctionPa = S.Psi;
    St.SuctionStressPa = S.SigmaS;
    St.CohesionWithSuctionPa = S.Cd;
    St.LiquidityIndex = S.LI;
    St.UndrainedStrengthPa = S.Cu;
    St.UndrainedShare = S.Fu;

    // Representative pair for 100 kPa: c = (1-f_u) c_d + f_u min(c_u, c_d + 100 kPa (tan phi' - tan 4 deg)).
    const double TanPhi = S.TanPhi;
    const double Tan4 = TanUndrainedFriction();
    St.CohesionPa = (1.0 - S.Fu) * S.Cd + S.Fu * std::min(S.Cu, S.Cd + RepresentativeStressPa * (TanPhi - Tan4));
    St.FrictionDeg = RadToDeg(std::atan((1.0 - S.Fu) * TanPhi + S.Fu * Tan4));

    // Bekker moduli scaled with the bearing capacity (Reece 1965).
    St.BearingCapacityPa = S.QState;
    St.BearingRatio = std::clamp(S.QState / ReferenceBearingPa(Class), 0.02, 50.0);
    St.BekkerKc = St.BearingRatio * Class.BekkerKc;
    St.BekkerKphi = St.BearingRatio * Class.BekkerKphi;
    St.BekkerN = Class.BekkerN;

    // Cone index: Ayers and Perumpral, limited by 15 c_u where the soil is undrained.
    const double CiDrained = AyersPerumpralConeIndexPa(Class, S.DensityKgM3, S.W);
    St.ConeIndexPa = std::clamp((1.0 - S.Fu) * CiDrained + S.Fu * std::min(CiDrained, ConeFactor * S.Cu),
                                ConeIndexMinPa, ConeIndexMaxPa);

    // Interfaces: rubber (Wong 2008 trends), metal (McKyes 1985, Fountaine 1954).
    const double WetShare = std::max(Wetness, Smoothstep((S.Se - 0.7) / 0.3));
    St.RubberFriction = Class.RubberFrictionDry - (Class.RubberFrictionDry - Class.RubberFrictionWet) * WetShare;
    St.RubberAdhesionPa = Class.RubberAdhesionPa;
    St.MetalFrictionDeg = Class.MetalFrictionDryDeg - (Class.MetalFrictionDryDeg - Class.MetalFrictionWetDeg) * S.Se;
    const double WPeak = Plasticity(Class) > 0.0
                             ? Class.PlasticLimit
                             : FieldCapacityThetaAt(Class, S.DensityKgM3) * WaterDensityKgM3 /
                                   S.DensityKgM3; // clarification 11
    const double DW = (S.W - WPeak) / 0.06;
    St.MetalAdhesionPa = Class.MetalAdhesionPa * std::exp(-DW * DW);
    St.BulldozingShare = Class.BulldozingShare * S.Lambda;
    return St;
}

double SoilShearStrengthPa(const FSoilState& State, double NormalStressPa)
{
    // tau = (1 - f_u) tau_d + f_u min(tau_d, c_u + sigma tan 4 deg); tau_d = c_d + sigma tan phi'.
    const double TauD = State.CohesionWithSuctionPa + NormalStressPa * State.TanDrainedFriction;
    if (State.UndrainedShare <= 0.0)
        return TauD;
    const double TauU = State.UndrainedStrengthPa + NormalStressPa * TanUndrainedFriction();
    return (1.0 - State.UndrainedShare) * TauD + State.UndrainedShare * std::min(TauD, TauU);
}

double DensityFromCompaction(const FSoilClass& Class, double TrafficCompaction)
{
    return Class.FirmDensityKgM3 + TrafficCompaction * (Class.MaxDensityKgM3 - Class.FirmDensityKgM3);
}

double CompactedDensity(const FSoilClass& Class, double UndisturbedDensityKgM3, double RutDepthM,
                        double CompactionLayerM)
{
    const double Rut = std::clamp(RutDepthM, 0.0, 0.8 * CompactionLayerM);
    const double Rho0 = UndisturbedDensityKgM3;
    return std::min(Class.MaxDensityKgM3,
                    std::max(Rho0, Rho0 * CompactionLayerM / (CompactionLayerM - 0.5 * Rut)));
}

std::optional<std::string> CheckSoilInputs(double Theta, double DensityKgM3, double Wetness, double RootCohesionPa)
{
    // The value in the shortest text that reads back as it (1.0000001 is not shown as 1.000000 beside "0 .. 1").
    auto Bad = [](const char* What, double V, const char* Range) {
        char Text[32] = "not a number";
        if (std::isfinite(V))
            *std::to_chars(Text, Text + sizeof(Text) - 1, V).ptr = '\0';
        else if (std::isinf(V))
            std::snprintf(Text, sizeof(Text), "%s", V > 0 ? "infinite" : "minus infinite");
        return std::string(What) + " = " + Text + ": must be " + Range;
    };
    // Only what the spec's clamps do not define is refused: a water content outside 0 .. 1 and a density that is not
    // positive. Outside theta_r .. theta_s(rho) S_e is clamped to [0.001, 1], and the density to 0.7 rho_l .. rho_m.
    if (!std::isfinite(Theta) || Theta < 0.0 || Theta > 1.0)
        return Bad("theta", Theta, "a finite water content in 0 .. 1 m^3/m^3");
    if (!std::isfinite(DensityKgM3) || DensityKgM3 <= 0.0)
        return Bad("density", DensityKgM3 / 1000.0, "a finite dry density above 0 Mg/m^3");
    if (!std::isfinite(Wetness) || Wetness < 0.0 || Wetness > 1.0)
        return Bad("wetness", Wetness, "a finite surface wetness in 0 .. 1");
    if (!std::isfinite(RootCohesionPa) || RootCohesionPa < 0.0 || RootCohesionPa > MaxRootCohesionPa)
        return Bad("root_cohesion_pa", RootCohesionPa, "a finite root cohesion in 0 .. 50000 Pa");
    return std::nullopt;
}

// ---- Tyre on hard ground ----------------------------------------------------------------------------------

FTyreParams FTyreParams::MaxxumFront()
{
    FTyreParams T;
    T.RadiusM = 0.7066; // 540/65R28
    T.WidthM = 0.54;
    T.FixedRateNM = 250e3;
    return T;
}

FTyreParams FTyreParams::MaxxumRear()
{
    FTyreParams T;
    T.RadiusM = 0.9051; // 650/65R38
    T.WidthM = 0.65;
    T.FixedRateNM = 400e3;
    return T;
}

std::optional<std::string> CheckTyre(const FTyreParams& T)
{
    auto Bad = [](const char* Key, double V, const char* Range) {
        return std::string(Key) + " = " + std::to_string(V) + ": must be " + Range;
    };
    if (!std::isfinite(T.RadiusM) || T.RadiusM <= 0.0 || T.RadiusM > 5.0)
        return Bad("radius_m", T.RadiusM, "in (0, 5] m");
    if (!std::isfinite(T.WidthM) || T.WidthM <= 0.0 || T.WidthM > 3.0)
        return Bad("width_m", T.WidthM, "in (0, 3] m");
    if (!std::isfinite(T.InflationPa) || T.InflationPa < 0.0 || T.InflationPa > 1e6)
        return Bad("inflation_kpa", T.InflationPa / 1000.0, "in 0 .. 1000 kPa");
    if (!std::isfinite(T.CarcassPa) || T.CarcassPa < 0.0 || T.CarcassPa > 1e6)
        return Bad("tyre_carcass_kpa", T.CarcassPa / 1000.0, "in 0 .. 1000 kPa");
    if (T.InflationPa > 0.0 && T.GroundPressurePa() <= 0.0)
        return Bad("tyre_carcass_kpa", T.CarcassPa / 1000.0, "such that p_i + p_c > 0");
    if (!std::isfinite(T.AspectRatio) || T.AspectRatio <= 0.0 || T.AspectRatio > 2.0)
        return Bad("aspect_ratio", T.AspectRatio, "in (0, 2]");
    if (!std::isfinite(T.Hysteresis) || T.Hysteresis < 0.0 || T.Hysteresis > 2.0)
        return Bad("tyre_hysteresis", T.Hysteresis, "in 0 .. 2");
    if (!std::isfinite(T.LugHeightM) || T.LugHeightM < 0.0 || T.LugHeightM > 0.2)
        return Bad("tyre_lug_height_m", T.LugHeightM, "in 0 .. 0.2 m");
    if (!std::isfinite(T.LugAreaRatio) || T.LugAreaRatio <= 0.0 || T.LugAreaRatio > 1.0)
        return Bad("tyre_lug_area_ratio", T.LugAreaRatio, "in (0, 1]");
    if (!std::isfinite(T.TreadKM) || T.TreadKM < 0.0 || T.TreadKM > 0.5)
        return Bad("tyre_tread_k_m", T.TreadKM, "in 0 .. 0.5 m");
    if (!std::isfinite(T.FixedRateNM) || T.FixedRateNM <= 0.0 || T.FixedRateNM > 1e9)
        return Bad("tire_stiffness_n_m", T.FixedRateNM, "in (0, 1e9] N/m");
    return std::nullopt;
}

std::optional<std::string> CheckLoad(double LoadN)
{
    if (!std::isfinite(LoadN) || LoadN < 0.0)
        return "load = " + std::to_string(LoadN) + ": must be a finite wheel load >= 0 N";
    return std::nullopt;
}

FTyreDeflection TyreDeflection(const FTyreParams& Tyre, double LoadN)
{
    const double N = std::isfinite(LoadN) ? std::max(0.0, LoadN) : 0.0;
    const double R = Tyre.RadiusM, B = Tyre.WidthM;
    FTyreDeflection D;
    if (Tyre.InflationPa > 0.0)
    {
        // The ground plane cuts the torus in an ellipse of area 2 pi delta sqrt(r b / 2) at the pressure p_g.
        const double Pg = Tyre.GroundPressurePa();
        D.VerticalRateNM = 2.0 * Pi * Pg * std::sqrt(R * B / 2.0);
        D.DeflectionM = std::min(0.45 * R, N / D.VerticalRateNM);
        D.ContactAreaM2 = N / Pg;
        D.RollingCoefficient = Tyre.Hysteresis * D.DeflectionM / std::max(0.05, B * Tyre.AspectRatio);
    }
    else
    {
        // Fixed footprint (clarification 12): the configured rate, a circle on the plane, f = 0.01.
        D.VerticalRateNM = Tyre.FixedRateNM;
        D.DeflectionM = std::min(0.45 * R, N / D.VerticalRateNM);
        D.RollingCoefficient = 0.01;
    }
    D.ContactLengthM = 2.0 * std::sqrt(2.0 * R * D.DeflectionM);
    if (Tyre.InflationPa <= 0.0)
        D.ContactAreaM2 = B * D.ContactLengthM;
    return D;
}

double RollingResistanceTorqueNm(double RollingCoefficient, double LoadN, double RadiusM)
{
    return std::min(RollingCoefficient, MaxRollingCoefficient) * std::max(0.0, LoadN) * RadiusM;
}

// ---- Tyre on soil: the laws of TyreOnSoil ----------------------------------------------------------------

namespace
{
// z_max as the model uses it: a non-finite key gives 0, a negative one 0 (the loader refuses both).
double SinkageLimitM(double MaxSinkageM) { return std::isfinite(MaxSinkageM) ? std::max(0.0, MaxSinkageM) : 0.0; }
} // namespace

double BekkerModulusPaM(double Kc, double Kphi, double WidthM) { return Kc / WidthM + Kphi; }

double BekkerRigidSinkageM(double LoadN, double Kc, double Kphi, double N, double WidthM, double RadiusM)
{
    const double Base = 3.0 * LoadN / ((3.0 - N) * (Kc + WidthM * Kphi) * std::sqrt(2.0 * RadiusM));
    return std::pow(std::max(0.0, Base), 2.0 / (2.0 * N + 1.0));
}

double BekkerPressurePa(double BekkerKPaM, double N, double SinkageM) { return BekkerKPaM * std::pow(SinkageM, N); }

double FlexibleSinkageM(double GroundPressurePa, double BekkerKPaM, double N)
{
    return std::pow(GroundPressurePa / BekkerKPaM, 1.0 / N);
}

double FlexibleThresholdLoadN(double FlexibleSinkage, double Kc, double Kphi, double N, double WidthM, double RadiusM)
{
    return std::pow(FlexibleSinkage, (2.0 * N + 1.0) / 2.0) * (3.0 - N) * (Kc + WidthM * Kphi) *
           std::sqrt(2.0 * RadiusM) / 3.0;
}

double FlexibleFlatLengthM(double LoadN, double WidthM, double GroundPressurePa, double RadiusM)
{
    return std::min(LoadN / (WidthM * GroundPressurePa), 1.6 * RadiusM);
}

double FlexibleDeflectionM(double RadiusM, double FlatLengthM)
{
    return RadiusM - std::sqrt(RadiusM * RadiusM - FlatLengthM * FlatLengthM / 4.0);
}

double LyaskoSlipSinkageM(double SinkageM, double SlipLag)
{
    const double S = std::clamp(SlipLag, 0.0, 0.9);
    return SinkageM * (1.0 + S) / (1.0 - 0.5 * S);
}

namespace
{
// The flexible mode at its sinkage z_f: l_f, delta, z_s, z_j (the part TyreSinkage and FlexibleTyreSinkage share).
void FlexibleMode(const FTyreParams& Tyre, double LoadN, double SlipLag, double ZMax, double FlatSinkage,
                  FTyreSinkage& Z)
{
    Z.Mode = ETyreMode::Flexible;
    Z.SinkageM = FlatSinkage;
    Z.FlatLengthM = FlexibleFlatLengthM(LoadN, Tyre.WidthM, Tyre.GroundPressurePa(), Tyre.RadiusM);
    Z.DeflectionM = FlexibleDeflectionM(Tyre.RadiusM, Z.FlatLengthM);
    Z.SinkageNoSlipM = std::min(Z.SinkageM, ZMax);
    Z.SlipSinkageM = std::min(LyaskoSlipSinkageM(Z.SinkageM, SlipLag), ZMax);
}
} // namespace

FTyreSinkage TyreSinkage(const FSoilState& Soil, const FTyreParams& Tyre, double LoadN, double SlipLag,
                         double MaxSinkageM)
{
    FTyreSinkage Z;
    if (!(LoadN > 0.0) || !std::isfinite(LoadN))
        return Z;
    const double ZMax = SinkageLimitM(MaxSinkageM);
    const double Nb = Soil.BekkerN;
    const double K = BekkerModulusPaM(Soil.BekkerKc, Soil.BekkerKphi, Tyre.WidthM);
    const double Pg = Tyre.GroundPressurePa();
    // The rigid wheel first (Bekker), then the mode: flexible where p_i > 0 and p_g < p_gcr (Wong 2008).
    Z.RigidSinkageM = BekkerRigidSinkageM(LoadN, Soil.BekkerKc, Soil.BekkerKphi, Nb, Tyre.WidthM, Tyre.RadiusM);
    Z.RigidPressurePa = BekkerPressurePa(K, Nb, Z.RigidSinkageM);
    if (Tyre.InflationPa > 0.0 && Pg < Z.RigidPressurePa)
    {
        FlexibleMode(Tyre, LoadN, SlipLag, ZMax, FlexibleSinkageM(Pg, K, Nb), Z);
        return Z;
    }
    Z.Mode = ETyreMode::Rigid;
    Z.SinkageM = Z.RigidSinkageM;
    Z.SinkageNoSlipM = std::min(Z.SinkageM, ZMax);
    Z.SlipSinkageM = std::min(LyaskoSlipSinkageM(Z.SinkageM, SlipLag), ZMax);
    return Z;
}

FTyreSinkage FlexibleTyreSinkage(const FTyreParams& Tyre, double LoadN, double SlipLag, double MaxSinkageM,
                                 double FlatSinkageM)
{
    FTyreSinkage Z;
    if (!(LoadN > 0.0) || !std::isfinite(LoadN))
        return Z;
    FlexibleMode(Tyre, LoadN, SlipLag, SinkageLimitM(MaxSinkageM), FlatSinkageM, Z);
    return Z;
}

FContactGeometry ContactGeometry(double RadiusM, double WidthM, double LoadN, double FlatLengthM, double DeflectionM,
                                 double SlipSinkageM)
{
    const double R = RadiusM;
    const double H = R - DeflectionM - SlipSinkageM;
    const double Arc = H > 0.0 ? std::sqrt(R * R - H * H) : R;
    FContactGeometry G;
    G.ContactLengthM = std::max(0.05, FlatLengthM / 2.0 + Arc);
    G.ContactAreaM2 = WidthM * G.ContactLengthM;
    G.PressurePa = LoadN / G.ContactAreaM2;
    G.RelaxationLengthM = RelaxationLengthOf(G.ContactLengthM);
    return G;
}

double BekkerCompactionWorkN(double WidthM, double BekkerKPaM, double N, double SinkageM, double RutDepthM)
{
    const double Zr = std::clamp(RutDepthM, 0.0, SinkageM);
    return WidthM * BekkerKPaM * (std::pow(SinkageM, N + 1.0) - std::pow(Zr, N + 1.0)) / (N + 1.0);
}

double CompactionResistanceN(double WidthM, double BekkerKPaM, double N, double SinkageNoSlipM, double SlipSinkageM,
                             double RutDepthM)
{
    const double Zs = SinkageNoSlipM;
    return Zs > 0.0 ? BekkerCompactionWorkN(WidthM, BekkerKPaM, N, Zs, RutDepthM) * std::sqrt(SlipSinkageM / Zs) : 0.0;
}

double BulldozingResistanceN(const FSoilState& Soil, double WidthM, double SlipSinkageM, double RutDepthM)
{
    const double Zf = std::max(0.0, SlipSinkageM - RutDepthM);
    if (!(Soil.BulldozingShare > 0.0 && Zf > 0.0))
        return 0.0;
    const double PhiStar = std::atan(2.0 / 3.0 * std::tan(DegToRad(Soil.FrictionDeg)));
    const FBearingFactors F = BearingFactors(PhiStar);
    const double Cos2 = std::cos(PhiStar) * std::cos(PhiStar);
    const double Kpc = (F.Nc - std::tan(PhiStar)) * Cos2;
    const double Kpg = (4.0 * (F.Nq + 1.0) + 1.0) * Cos2;
    return Soil.BulldozingShare * WidthM *
           (0.67 * (2.0 / 3.0) * Soil.CohesionPa * Zf * Kpc + 0.5 * Zf * Zf * Soil.UnitWeightNM3 * Kpg);
}

double LugEmbedding(double PressurePa, const FTyreParams& Tyre, double BekkerKPaM, double N)
{
    if (!(Tyre.LugHeightM > 0.0))
        return 0.0;
    return std::clamp(std::pow(PressurePa / (Tyre.LugAreaRatio * BekkerKPaM), 1.0 / N) / Tyre.LugHeightM, 0.0, 1.0);
}

double GrouserSoilCapacityN(const FSoilState& Soil, double ContactAreaM2, double PressurePa, double LugRatio)
{
    const double Lam = LugRatio;
    const double Tau0 = SoilShearStrengthPa(Soil, 0.0);
    const double TauP = SoilShearStrengthPa(Soil, PressurePa);
    return ContactAreaM2 *
           (Tau0 * (1.0 + 2.0 * Lam) + (TauP - Tau0) * (1.0 + 0.64 * Lam * (Pi / 2.0 - std::atan(Lam))));
}

double InterfaceCapacityN(const FSoilState& Soil, double ContactAreaM2, double LoadN)
{
    return Soil.RubberAdhesionPa * ContactAreaM2 + Soil.RubberFriction * LoadN;
}

double InterfaceShare(double LugAreaRatio, double Embedding, double UndrainedShare)
{
    return 1.0 - (1.0 - LugAreaRatio) * Embedding * (1.0 - UndrainedShare);
}

double ShearCapacityN(double SoilCapacityN, double InterfaceCapacity, double Share)
{
    return SoilCapacityN - Share * std::max(0.0, SoilCapacityN - InterfaceCapacity);
}

void TyreContactAtSinkage(const FSoilState& Soil, const FTyreParams& Tyre, double LoadN, double RutDepthM,
                          const FTyreSinkage& Z, FTyreContact& C)
{
    C = FTyreContact{};
    const double R = Tyre.RadiusM, B = Tyre.WidthM;
    const double Rut = std::isfinite(RutDepthM) ? std::max(0.0, RutDepthM) : 0.0;
    C.RutDepthM = Rut;
    C.ShearModulusM = Soil.JanosiKM + Tyre.TreadKM; // K = K_soil + K_tread (spec, "Longitudinal Force")
    C.WheelDepthM = Rut;
    if (!(LoadN > 0.0) || !std::isfinite(LoadN))
    {
        C.RelaxationLengthM = 0.05;
        return; // off the ground: no contact, no force
    }
    const double N = LoadN;
    const double Nb = Soil.BekkerN;
    const double K = BekkerModulusPaM(Soil.BekkerKc, Soil.BekkerKphi, B);
    C.LoadN = N;
    C.BekkerKPaM = K;
    C.Mode = Z.Mode;
    C.RigidSinkageM = Z.RigidSinkageM;
    C.RigidPressurePa = Z.RigidPressurePa;
    C.SinkageM = Z.SinkageM;
    C.FlatLengthM = Z.FlatLengthM;
    C.DeflectionM = Z.DeflectionM;
    C.SinkageNoSlipM = Z.SinkageNoSlipM;
    C.SlipSinkageM = Z.SlipSinkageM;
    C.WheelDepthM = std::max(Rut, C.SlipSinkageM); // z_w = max(z_rut, z_j)

    const FContactGeometry G = ContactGeometry(R, B, N, C.FlatLengthM, C.DeflectionM, C.SlipSinkageM);
    C.ContactLengthM = G.ContactLengthM;
    C.ContactAreaM2 = G.ContactAreaM2;
    C.PressurePa = G.PressurePa;
    C.RelaxationLengthM = G.RelaxationLengthM;

    C.CompactionResistanceN = CompactionResistanceN(B, K, Nb, C.SinkageNoSlipM, C.SlipSinkageM, Rut);
    C.BulldozingResistanceN = BulldozingResistanceN(Soil, B, C.SlipSinkageM, Rut);

    C.LugEmbedding = LugEmbedding(C.PressurePa, Tyre, K, Nb);
    if (Tyre.LugHeightM > 0.0)
        C.LugRatio = C.LugEmbedding * Tyre.LugHeightM / B; // lambda = e h_l / b
    C.SoilCapacityN = GrouserSoilCapacityN(Soil, C.ContactAreaM2, C.PressurePa, C.LugRatio);
    C.InterfaceCapacityN = InterfaceCapacityN(Soil, C.ContactAreaM2, N);
    C.InterfaceShare = InterfaceShare(Tyre.LugAreaRatio, C.LugEmbedding, Soil.UndrainedShare);
    C.ShearCapacityN = ShearCapacityN(C.SoilCapacityN, C.InterfaceCapacityN, C.InterfaceShare);
    C.GripRatio = C.ShearCapacityN / N;
}

FTyreContact TyreOnSoil(const FSoilState& Soil, const FTyreParams& Tyre, double LoadN, double SlipLag,
                        double RutDepthM, double MaxSinkageM)
{
    FTyreContact C;
    TyreContactAtSinkage(Soil, Tyre, LoadN, RutDepthM, TyreSinkage(Soil, Tyre, LoadN, SlipLag, MaxSinkageM), C);
    return C;
}

// ---- Hard surfaces ----------------------------------------------------------------------------------------

double HardSurfaceFriction(double DryFriction, double WetToDryRatio, double Wetness)
{
    return DryFriction * (1.0 - std::clamp(Wetness, 0.0, 1.0) * (1.0 - WetToDryRatio));
}

double LegacyHardWetFactor(double Wetness) { return 1.0 - 0.35 * std::clamp(Wetness, 0.0, 1.0); }

double HardSurfaceForce(double Friction, double LoadN, double SlipT, double SlipStiffness)
{
    return HardSurfaceForceAtGrip(Friction * std::max(0.0, LoadN), SlipT, SlipStiffness);
}

FValueSlope HardSurfaceForceAtGripAndSlope(double GripForceN, double SlipT, double SlipStiffness)
{
    const double Th = SaturatingTanh(SlipStiffness * SlipT);
    return {GripForceN * Th, GripForceN * SlipStiffness * (1.0 - Th * Th)};
}

// ---- Brixius ----------------------------------------------------------------------------------------------

FBrixiusResult BrixiusTraction(double ConeIndexPa, double WidthM, double DiameterM, double SectionHeightM,
                               double DeflectionM, double LoadN, double Slip)
{
    FBrixiusResult R;
    if (!(LoadN > 0.0))
        return R;
    const double B = WidthM, D = DiameterM;
    R.MobilityNumber = (ConeIndexPa * B * D / LoadN) * (1.0 + 5.0 * DeflectionM / SectionHeightM) / (1.0 + 3.0 * B / D);
    const double Bn = R.MobilityNumber;
    R.GrossTractionRatio = 0.88 * (1.0 - std::exp(-0.1 * Bn)) * (1.0 - std::exp(-7.5 * Slip)) + 0.04;
    R.MotionResistanceRatio = 1.0 / Bn + 0.04 + 0.5 * Slip / std::sqrt(Bn);
    R.NetTractionRatio = R.GrossTractionRatio - R.MotionResistanceRatio;
    R.TractiveEfficiency = (1.0 - Slip) * R.NetTractionRatio / R.GrossTractionRatio;
    return R;
}

FBrixiusResult BrixiusTraction(double ConeIndexPa, const FTyreParams& Tyre, double LoadN, double Slip)
{
    return BrixiusTraction(ConeIndexPa, Tyre.WidthM, 2.0 * Tyre.RadiusM, Tyre.SectionHeightM(),
                           TyreDeflection(Tyre, LoadN).DeflectionM, LoadN, Slip);
}
} // namespace Acres
