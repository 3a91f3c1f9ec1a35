// Tests of AcresSoilModel: the soil library and SoilStateAt against the spec's tables, and the tyre functions
// (TyreDeflection, TyreOnSoil, HardSurfaceFriction, BrixiusTraction) against the spec's Worked Example and named tests.
// Tolerances follow the printed digits: half a unit of the last printed digit.
#include "AcresConfig.h"
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"
#include "TestSupport.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace Acres;

namespace
{
const FSoilClass& Class(const char* Id)
{
    const FSoilClass* C = FindSoilClass(Id);
    EXPECT_NE(C, nullptr) << Id;
    return *C;
}

// Half a unit of the last digit of a value printed with Decimals decimals.
double Printed(int Decimals) { return 0.5 * std::pow(10.0, -Decimals) + 1e-12; }

FSoilState FirmAtSe(const char* Id, double Se)
{
    const FSoilClass& C = Class(Id);
    return SoilStateAt(C, ThetaAtSaturation(C, Se, C.FirmDensityKgM3), C.FirmDensityKgM3);
}

FSoilState F21Soil()
{
    const FSoilClass& C = Class("silt_loam");
    return SoilStateAt(C, 0.2242, C.FirmDensityKgM3); // clarification 7
}

constexpr double RearStaticLoadN = 17120.0; // spec, "Worked Example"

// Steady state of the shear displacement at a slip s: iterate the backward-Euler step at v_x = 2 m/s.
double SteadyTractionRatio(const FTyreContact& C, double S)
{
    const double Vx = 2.0, Tread = Vx / (1.0 - S);
    double J = 0.0;
    for (int I = 0; I < 2000; ++I)
        J = ShearDisplacement(J, Tread, Vx, C.RelaxationLengthM, DefaultStepS);
    FTyreForceInput In;
    In.GripForceN = C.ShearCapacityN;
    In.SlipT = J / C.RelaxationLengthM;
    In.ContactLengthM = C.ContactLengthM;
    In.ShearModulusM = C.ShearModulusM;
    In.LimitN = C.ShearCapacityN;
    return TyreForce(In) / C.LoadN;
}
} // namespace

TEST(SoilLibrary, SevenClassesInTableOrder)
{
    ASSERT_EQ(SoilLibrary().size(), 7u);
    const char* Ids[] = {"sand", "loamy_sand", "sandy_loam", "loam", "silt_loam", "silty_clay_loam", "clay"};
    for (int I = 0; I < 7; ++I)
        EXPECT_STREQ(SoilClassAt(I).Id, Ids[I]);
    EXPECT_STREQ(SoilClassAt(99).Id, "clay"); // the index is clamped
    EXPECT_EQ(FindSoilClass("peat"), nullptr);
    EXPECT_EQ(SoilClassIdList(), "sand, loamy_sand, sandy_loam, loam, silt_loam, silty_clay_loam, clay");
}

TEST(SoilLibrary, SiltLoamKeysInSI)
{
    // The default column of "Keys of a Soil Class" (spec), in SI.
    const FSoilClass& C = Class("silt_loam");
    EXPECT_DOUBLE_EQ(C.BekkerKc, 20000.0);
    EXPECT_DOUBLE_EQ(C.BekkerKphi, 4000000.0);
    EXPECT_DOUBLE_EQ(C.FirmDensityKgM3, 1450.0);
    EXPECT_DOUBLE_EQ(C.LooseCohesionPa, 2500.0);
    EXPECT_DOUBLE_EQ(C.FirmJanosiM, 0.01);
    EXPECT_NEAR(C.ConductivityMS * 3.6e6, 6.5, 1e-12);
    EXPECT_DOUBLE_EQ(C.ConeIndexPa, 1.2e6);
}

TEST(SoilLibrary, TextureGroups)
{
    EXPECT_STREQ(SoilClassFromTexture(ESoilTexture::Fine).Id, "silty_clay_loam");
    EXPECT_STREQ(SoilClassFromTexture(ESoilTexture::Medium).Id, "silt_loam");
    EXPECT_STREQ(SoilClassFromTexture(ESoilTexture::Coarse).Id, "sandy_loam");
    // Spec, "Surface under a Wheel": fine at 0.19 or more, coarse at 0.10 or less.
    EXPECT_EQ(SoilTextureFromWiltingPoint(0.19), ESoilTexture::Fine);
    EXPECT_EQ(SoilTextureFromWiltingPoint(0.1899), ESoilTexture::Medium);
    EXPECT_EQ(SoilTextureFromWiltingPoint(0.10), ESoilTexture::Coarse);
    EXPECT_EQ(SoilTextureFromWiltingPoint(0.1001), ESoilTexture::Medium);
    EXPECT_EQ(ParseSoilTexture("coarse"), ESoilTexture::Coarse);
    EXPECT_FALSE(ParseSoilTexture("gritty").has_value());
    // The wilting points of the library classes fall in the groups their names suggest.
    EXPECT_EQ(SoilTextureFromWiltingPoint(WiltingTheta(Class("silty_clay_loam"))), ESoilTexture::Fine);
    EXPECT_EQ(SoilTextureFromWiltingPoint(WiltingTheta(Class("silt_loam"))), ESoilTexture::Medium);
    EXPECT_EQ(SoilTextureFromWiltingPoint(WiltingTheta(Class("sandy_loam"))), ESoilTexture::Coarse);
}

// ---- Published laws against hand-computed values -----------------------------------------------------------

TEST(SoilLaws, VanGenuchtenRoundTrip)
{
    // Silt loam (Carsel and Parrish 1988: alpha 2.0 /m, n 1.41), S_e 0.5:
    // m = 0.290780, S_e^(-1/m) = 2^3.43902 = 10.8462, psi = 9806.65/2 * 9.8462^0.709220 = 24.826 kPa.
    const double Psi = VanGenuchtenSuctionPa(0.5, 2.0, 1.41);
    EXPECT_NEAR(Psi, 24.826e3, 1.0);
    EXPECT_NEAR(VanGenuchtenSaturation(Psi, 2.0, 1.41), 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(VanGenuchtenSuctionPa(1.0, 2.0, 1.41), 0.0);
}

TEST(SoilLaws, BearingFactorsOfVesic)
{
    // Vesic (1973), Table 1: phi = 30 deg: N_c 30.14, N_q 18.40, N_gamma 22.40; phi = 0: N_c = pi + 2, N_q = 1.
    const FBearingFactors F30 = BearingFactors(DegToRad(30.0));
    EXPECT_NEAR(F30.Nc, 30.14, 0.005);
    EXPECT_NEAR(F30.Nq, 18.40, 0.005);
    EXPECT_NEAR(F30.Ngamma, 22.40, 0.005);
    const FBearingFactors F0 = BearingFactors(0.0);
    EXPECT_DOUBLE_EQ(F0.Nc, Pi + 2.0);
    EXPECT_DOUBLE_EQ(F0.Nq, 1.0);
    EXPECT_DOUBLE_EQ(F0.Ngamma, 0.0);
    // Q of a 0.5 m strip: c N_c + 0.25 gamma N_gamma.
    EXPECT_NEAR(BearingCapacityPa(10e3, DegToRad(30.0), 16e3), 10e3 * F30.Nc + 0.25 * 16e3 * F30.Ngamma, 1e-6);
}

TEST(SoilLaws, LuLikosAndWrothWood)
{
    EXPECT_DOUBLE_EQ(LuLikosSuctionStressPa(0.5, 40e3), 20e3);
    EXPECT_DOUBLE_EQ(LuLikosSuctionStressPa(0.9, 1.5e6), 150e3); // the 150 kPa limit
    // LI = 0: 170 kPa S_t; LI = 1 (liquid limit): 1.7 kPa S_t (Wroth and Wood: a factor 100 from PL to LL).
    EXPECT_DOUBLE_EQ(WrothWoodUndrainedStrengthPa(0.0, 3.0, 0.0), 510e3);
    EXPECT_NEAR(WrothWoodUndrainedStrengthPa(1.0, 3.0, 0.0), 5.1e3, 1e-9);
    EXPECT_DOUBLE_EQ(WrothWoodUndrainedStrengthPa(-0.5, 1.0, 2000.0), 172e3);
}

TEST(SoilLaws, MualemConductivity)
{
    // Mualem (1976) with van Genuchten's m = 1 - 1/n: K = K_s sqrt(S_e) (1 - (1 - S_e^(1/m))^m)^2. At n = 2 (m = 0.5),
    // S_e = 0.5: sqrt(0.5) (1 - sqrt(0.75))^2 = 0.70711 x 0.017949 = 0.012692 of K_s.
    EXPECT_NEAR(MualemConductivityMS(0.5, 1.0, 2.0), 0.012692, 5e-7);
    // Silt loam (n 1.41), S_e 0.8: m = 0.29078, 0.8^(1/m) = 0.46422, (1 - 0.46422)^m = 0.83405,
    // sqrt(0.8) (0.16595)^2 = 0.024631 of K_s.
    EXPECT_NEAR(MualemConductivityMS(0.8, 1.0, 1.41), 0.024631, 5e-6);
    EXPECT_DOUBLE_EQ(MualemConductivityMS(1.0, 2e-6, 1.41), 2e-6); // saturated: K_s
    EXPECT_DOUBLE_EQ(MualemConductivityMS(0.0, 2e-6, 1.41), 0.0);
    EXPECT_DOUBLE_EQ(MualemConductivityMS(1.5, 2e-6, 1.41), 2e-6); // S_e clamped to 0 .. 1
}

TEST(SoilLaws, EffectiveSaturationAndRelaxationLengthWithTheirClamps)
{
    // S_e = clamp((theta - theta_r) / (theta_s - theta_r), 0.001, 1) (spec, Soil State): one definition.
    EXPECT_DOUBLE_EQ(EffectiveSaturation(0.245, 0.06, 0.43), 0.5);
    EXPECT_DOUBLE_EQ(EffectiveSaturation(0.50, 0.06, 0.43), 1.0);   // above theta_s
    EXPECT_DOUBLE_EQ(EffectiveSaturation(0.06, 0.06, 0.43), 0.001); // at theta_r: the floor acts
    EXPECT_DOUBLE_EQ(EffectiveSaturation(0.0, 0.06, 0.43), 0.001);
    // The soil state uses it: silt loam at 1.45 Mg/m^3, theta_s = 0.43019: theta 0.5 is S_e 1, theta_r is 0.001.
    const FSoilClass& C = *FindSoilClass("silt_loam");
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.5, 1450.0).EffectiveSaturation, 1.0);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.067, 1450.0).EffectiveSaturation, 0.001);
    EXPECT_NEAR(SoilStateAt(C, 0.25, 1450.0).EffectiveSaturation, (0.25 - 0.067) / (0.430188679 - 0.067), 1e-9);
    // theta_s(rho) = max(theta_r + 0.02, min(theta_s, 0.95 (1 - rho / 2.65))): 0.43019 at 1.45; the class's 0.45
    // below 1.3 Mg/m^3 (0.95 x (1 - 1.2/2.65) = 0.5198); theta_r + 0.02 at 2.6 Mg/m^3.
    EXPECT_NEAR(SaturatedThetaAtDensity(C, 1450.0), 0.430188679, 1e-9);
    EXPECT_DOUBLE_EQ(SaturatedThetaAtDensity(C, 1200.0), 0.45);
    EXPECT_DOUBLE_EQ(SaturatedThetaAtDensity(C, 2600.0), 0.067 + 0.02);
    // h_r = max(0.05, l / 2).
    EXPECT_DOUBLE_EQ(RelaxationLengthOf(0.6), 0.3);
    EXPECT_DOUBLE_EQ(RelaxationLengthOf(0.04), 0.05); // the floor acts
}

TEST(SoilLaws, ConeIndexReference)
{
    // CI_ref at the firm density and S_e 0.6 (spec, "Cone Index"), for every class.
    for (const FSoilClass& C : SoilLibrary())
    {
        const double W = ThetaAtSaturation(C, 0.6, C.FirmDensityKgM3) * 1000.0 / C.FirmDensityKgM3;
        EXPECT_NEAR(AyersPerumpralConeIndexPa(C, C.FirmDensityKgM3, W), C.ConeIndexPa, 1e-6) << C.Id;
        // Density exponent 3: 10 % denser gives 1.1^3.
        EXPECT_NEAR(AyersPerumpralConeIndexPa(C, 1.1 * C.FirmDensityKgM3, W), 1.331 * C.ConeIndexPa, 1e-3) << C.Id;
    }
}

// ---- Spec tables ---------------------------------------------------------------------------------------------

TEST(SoilState, ExampleStatesSiltLoam)
{
    // Spec, "Example States": silt loam at 1.45 Mg/m^3; 7 quantities at 4 saturations, 28 values.
    struct FRow { double Se, Theta, CKPa, PhiDeg, KcKN, KphiKN, CiMPa, MuR; };
    const FRow Rows[] = {
        {0.2, 0.140, 38.2, 33.0, 53.2, 10646, 6.00, 0.90},
        {0.5, 0.249, 14.1, 33.0, 22.8, 4555, 1.73, 0.90},
        {0.8, 0.358, 8.8, 33.0, 16.4, 3280, 0.64, 0.80},
        {1.0, 0.430, 7.6, 23.0, 7.0, 1403, 0.29, 0.50},
    };
    for (const FRow& R : Rows)
    {
        const FSoilState S = FirmAtSe("silt_loam", R.Se);
        SCOPED_TRACE(testing::Message() << "S_e " << R.Se);
        EXPECT_NEAR(S.Theta, R.Theta, Printed(3));
        EXPECT_NEAR(S.CohesionPa / 1e3, R.CKPa, Printed(1));
        EXPECT_NEAR(S.FrictionDeg, R.PhiDeg, Printed(1));
        EXPECT_NEAR(S.BekkerKc / 1e3, R.KcKN, Printed(1));
        EXPECT_NEAR(S.BekkerKphi / 1e3, R.KphiKN, Printed(0));
        EXPECT_NEAR(S.ConeIndexPa / 1e6, R.CiMPa, Printed(2));
        EXPECT_NEAR(S.RubberFriction, R.MuR, Printed(2));
    }
}

TEST(SoilState, WorkedExampleSoil)
{
    // Spec, "Worked Example", field F21: silt loam, theta 0.2242 (clarification 7), firm, dry surface.
    const FSoilClass& C = Class("silt_loam");
    const FSoilState S = SoilStateAt(C, 0.2242, C.FirmDensityKgM3);
    EXPECT_NEAR(S.EffectiveSaturation, 0.433, Printed(3));
    EXPECT_NEAR(S.SuctionPa / 1e3, 36.3, Printed(1));
    EXPECT_NEAR(S.SuctionStressPa / 1e3, 15.7, Printed(1));
    EXPECT_NEAR(S.CohesionPa / 1e3, 16.2, Printed(1));
    EXPECT_NEAR(S.FrictionDeg, 33.0, Printed(1));
    EXPECT_NEAR(S.BearingRatio, 1.27, Printed(2));
    EXPECT_NEAR(S.BekkerKc / 1e3, 25.4, Printed(1));
    EXPECT_NEAR(S.BekkerKphi / 1e3, 5086, Printed(0));
    EXPECT_NEAR(S.ConeIndexPa / 1e6, 2.26, Printed(2));
    EXPECT_DOUBLE_EQ(S.BulldozingShare, 0.0); // firm soil does not bulldoze
    EXPECT_DOUBLE_EQ(S.UndrainedShare, 0.0);
}

TEST(SoilState, FieldCapacityAndWiltingPoint)
{
    // "Keys of a Soil Class": silt loam 0.2301 and 0.1018 (clarification 4: 0.23006 and 0.10175).
    const FSoilClass& C = Class("silt_loam");
    EXPECT_NEAR(FieldCapacityTheta(C), 0.2301, Printed(4));
    EXPECT_NEAR(WiltingTheta(C), 0.1018, Printed(4));
    // The inverse: the suction at the field capacity is 33 kPa.
    const FSoilState S = SoilStateAt(C, FieldCapacityTheta(C), C.FirmDensityKgM3);
    EXPECT_NEAR(S.SuctionPa, 33e3, 1e-6);
    // The per-step form (its saturation computed once per class) is SoilThetaAtSuction bit for bit, for the table's
    // classes and for a class outside the table.
    FSoilClass Copy = C;
    Copy.VgN *= 1.01;
    const FSoilClass* const Classes[] = {&SoilLibrary()[0], &SoilLibrary()[3], &SoilLibrary()[6], &C, &Copy};
    for (const FSoilClass* K : Classes)
        for (const double Rho : {0.8 * K->LooseDensityKgM3, K->FirmDensityKgM3, K->MaxDensityKgM3})
            EXPECT_EQ(FieldCapacityThetaAt(*K, Rho), SoilThetaAtSuction(*K, FieldCapacitySuctionPa, Rho));
    EXPECT_NE(FieldCapacityThetaAt(Copy, Copy.FirmDensityKgM3), FieldCapacityTheta(C));
}

TEST(SoilLibrary, IndexOfFindsOnlyTheTablesOwnEntries)
{
    // Issue 25: the per-class caches found a class's row by a pointer difference, undefined for a class outside the
    // table. SoilLibraryIndexOf names the row of the table's own entries and refuses every other class.
    const std::span<const FSoilClass> Library = SoilLibrary();
    for (size_t I = 0; I < Library.size(); ++I)
    {
        EXPECT_EQ(SoilLibraryIndexOf(Library[I]), std::optional<size_t>(I));
        EXPECT_EQ(SoilLibraryIndexOf(SoilClassAt(static_cast<int>(I))), std::optional<size_t>(I));
    }
    const FSoilClass Copy = Library[3];
    EXPECT_EQ(SoilLibraryIndexOf(Copy), std::nullopt);
    const std::vector<FSoilClass> Copies(Library.begin(), Library.end()); // a table of the same classes elsewhere
    for (const FSoilClass& C : Copies)
        EXPECT_EQ(SoilLibraryIndexOf(C), std::nullopt) << C.Id;
    // A class outside the table takes the uncached path, which gives the cached path's numbers for the same class.
    for (size_t I = 0; I < Library.size(); ++I)
    {
        const FSoilState Table = SoilStateAt(Library[I], 0.25, Library[I].FirmDensityKgM3);
        const FSoilState Outside = SoilStateAt(Copies[I], 0.25, Copies[I].FirmDensityKgM3);
        EXPECT_EQ(Table.BearingRatio, Outside.BearingRatio) << Library[I].Id;
        EXPECT_EQ(FieldCapacityTheta(Library[I]), FieldCapacityTheta(Copies[I])) << Library[I].Id;
    }
}

TEST(SoilState, DensityPositionAndClamps)
{
    const FSoilClass& C = Class("silt_loam");
    const double Theta = 0.25;
    const FSoilState Loose = SoilStateAt(C, Theta, C.LooseDensityKgM3);
    EXPECT_DOUBLE_EQ(Loose.DensityPosition, 0.0);
    EXPECT_DOUBLE_EQ(Loose.Looseness, 1.0);
    EXPECT_DOUBLE_EQ(Loose.DrainedFrictionDeg, 29.0);
    EXPECT_DOUBLE_EQ(Loose.DrainedCohesionPa, 2500.0);
    EXPECT_DOUBLE_EQ(Loose.JanosiKM, 0.02);
    EXPECT_NEAR(Loose.BulldozingShare, 0.15, 1e-15);
    // Denser than the maximum: clamped to rho_m; P = (1.75-1.15)/(1.45-1.15) = 2; phi' = 29 + 4*2 = 37 = phi_f + 4.
    const FSoilState Dense = SoilStateAt(C, Theta, 2500.0);
    EXPECT_DOUBLE_EQ(Dense.DensityKgM3, 1750.0);
    EXPECT_NEAR(Dense.DensityPosition, 2.0, 1e-12);
    EXPECT_NEAR(Dense.DrainedFrictionDeg, 37.0, 1e-12);
    EXPECT_NEAR(Dense.JanosiKM, 0.005, 1e-15); // 0.5 K_f
    // Looser than 0.7 rho_l: clamped; P = -0.5 floor: phi' = 27 = phi_l - 2 (above the -3 deg limit).
    const FSoilState VeryLoose = SoilStateAt(C, Theta, 500.0);
    EXPECT_NEAR(VeryLoose.DensityKgM3, 805.0, 1e-9);
    EXPECT_DOUBLE_EQ(VeryLoose.DensityPosition, -0.5);
    EXPECT_NEAR(VeryLoose.DrainedFrictionDeg, 27.0, 1e-12);
    // theta_s(rho) falls with density: 0.95 (1 - 1.75/2.65) = 0.3226.
    EXPECT_NEAR(Dense.ThetaSaturated, 0.95 * (1.0 - 1.75 / 2.65), 1e-12);
    EXPECT_DOUBLE_EQ(Loose.ThetaSaturated, 0.45);
}

TEST(SoilState, RootCohesionAddsToDrainedAndUndrained)
{
    const FSoilClass& C = Class("silt_loam");
    const FSoilState Bare = SoilStateAt(C, 0.25, C.FirmDensityKgM3, 0.0, 0.0);
    const FSoilState Sod = SoilStateAt(C, 0.25, C.FirmDensityKgM3, 0.0, 6000.0);
    EXPECT_NEAR(Sod.CohesionWithSuctionPa - Bare.CohesionWithSuctionPa, 6000.0, 1e-9);
    EXPECT_NEAR(Sod.UndrainedStrengthPa - Bare.UndrainedStrengthPa, 6000.0, 1e-9);
    EXPECT_GT(Sod.BearingRatio, Bare.BearingRatio);
}

TEST(SoilState, WetnessLowersRubberFriction)
{
    const FSoilClass& C = Class("loam");
    const double Theta = ThetaAtSaturation(C, 0.4, C.FirmDensityKgM3);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, Theta, C.FirmDensityKgM3, 0.0).RubberFriction, 0.90);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, Theta, C.FirmDensityKgM3, 1.0).RubberFriction, 0.55);
    EXPECT_NEAR(SoilStateAt(C, Theta, C.FirmDensityKgM3, 0.5).RubberFriction, 0.725, 1e-12);
}

TEST(SoilState, MetalInterface)
{
    // delta_m = delta_dry - (delta_dry - delta_wet) S_e; a_m peaks at the plastic limit (plastic soils).
    const FSoilClass& C = Class("silt_loam");
    const double Rho = C.FirmDensityKgM3;
    const FSoilState AtPl = SoilStateAt(C, C.PlasticLimit * Rho / 1000.0, Rho);
    EXPECT_NEAR(AtPl.MetalAdhesionPa, 5000.0, 1e-9);
    EXPECT_NEAR(AtPl.MetalFrictionDeg, 22.0 - 5.0 * AtPl.EffectiveSaturation, 1e-12);
    // Non-plastic sand: the peak is at the water content of 33 kPa suction (clarification 11).
    const FSoilClass& S = Class("sand");
    const double ThetaFc = SoilThetaAtSuction(S, 33e3, S.FirmDensityKgM3);
    EXPECT_NEAR(SoilStateAt(S, ThetaFc, S.FirmDensityKgM3).MetalAdhesionPa, 300.0, 1e-9);
    EXPECT_DOUBLE_EQ(SoilStateAt(S, 0.3, S.FirmDensityKgM3).UndrainedShare, 0.0);
}

TEST(SoilState, UndrainedShareOfSaturatedSiltLoam)
{
    // f_u at S_e = 1: (0.09/0.14) (10/16.5) = 0.38961; phi = atan((1-f_u) tan 33 + f_u tan 4) = 23.0 deg.
    const FSoilState S = FirmAtSe("silt_loam", 1.0);
    EXPECT_NEAR(S.UndrainedShare, (0.09 / 0.14) * (10.0 / 16.5), 1e-9);
    EXPECT_DOUBLE_EQ(FirmAtSe("silt_loam", 0.8).UndrainedShare, 0.0);
}

TEST(SoilDensity, CompactionAndRuts)
{
    const FSoilClass& C = Class("silt_loam");
    // Second pass in the rut (clarifications): 1.250 Mg/m^3 and a rut of 2.57 cm give 1.306 Mg/m^3.
    EXPECT_NEAR(CompactedDensity(C, 1250.0, 0.0257, 0.3) / 1000.0, 1.306, Printed(3));
    EXPECT_DOUBLE_EQ(CompactedDensity(C, 1250.0, 0.0, 0.3), 1250.0);
    EXPECT_DOUBLE_EQ(CompactedDensity(C, 1700.0, 0.2, 0.3), 1750.0); // rho_m limit
    // The rut is limited to 0.8 H_c: 0.3 / (0.3 - 0.12) = 1.667 x rho_0, then rho_m.
    EXPECT_NEAR(CompactedDensity(C, 1000.0, 5.0, 0.3), 1000.0 * 0.3 / 0.18, 1e-9);
    EXPECT_DOUBLE_EQ(CompactedDensity(C, 1250.0, -0.1, 0.3), 1250.0);
    // Traffic compaction: rho_f + t_c (rho_m - rho_f); sod 0.2, lane 0.6, dirt 0.7.
    EXPECT_NEAR(DensityFromCompaction(C, 0.2), 1510.0, 1e-9);
    EXPECT_NEAR(DensityFromCompaction(C, 0.6), 1630.0, 1e-9);
    EXPECT_NEAR(DensityFromCompaction(C, 0.7), 1660.0, 1e-9);
    EXPECT_DOUBLE_EQ(DensityFromCompaction(C, 0.0), C.FirmDensityKgM3);
}

// ---- Invariants over every class x density x water x wetness ------------------------------------------------

TEST(SoilState, InvariantsOverTheDomain)
{
    // Every class x 13 densities (0.7 rho_l .. rho_m) x 41 water contents (theta_r .. theta_s(rho)) x wetness 0, 1.
    // Strength and water: the Lu-Likos suction stress S_e psi rises with water below its peak (dry sand is weaker
    // than moist sand; the peak is at S_e 0.57 for sand, 0.43 for loamy sand, below 0.1 for the finer classes).
    // So the invariant is checked where the spec's equations make it hold: from the suction-stress peak to
    // saturation the strength never increases with water, and everywhere the undrained blend never exceeds the
    // drained strength ("the minimum makes sure that more water cannot increase the strength").
    for (const FSoilClass& C : SoilLibrary())
    {
        for (int Di = 0; Di <= 12; ++Di)
        {
            const double Rho = 0.7 * C.LooseDensityKgM3 + (C.MaxDensityKgM3 - 0.7 * C.LooseDensityKgM3) * Di / 12.0;
            for (double Wet : {0.0, 1.0})
            {
                double LastTau0 = INFINITY, LastTau100 = INFINITY, PeakSigmaS = -1.0;
                bool bPastPeak = false;
                const double ThetaS = SaturatedThetaAtDensity(C, Rho);
                for (int Ti = 0; Ti <= 40; ++Ti)
                {
                    const double Theta = C.ThetaResidual + (ThetaS - C.ThetaResidual) * Ti / 40.0;
                    const FSoilState S = SoilStateAt(C, Theta, Rho, Wet, 0.0);
                    SCOPED_TRACE(testing::Message() << C.Id << " rho " << Rho << " theta " << Theta << " xi " << Wet);
                    for (double V : {S.EffectiveSaturation, S.SuctionPa, S.SuctionStressPa, S.CohesionPa, S.FrictionDeg,
                                     S.BearingCapacityPa, S.BearingRatio, S.BekkerKc, S.BekkerKphi, S.ConeIndexPa,
                                     S.RubberFriction, S.MetalFrictionDeg, S.MetalAdhesionPa, S.UndrainedStrengthPa,
                                     S.UndrainedShare, S.JanosiKM, S.UnitWeightNM3, S.BulldozingShare})
                        ASSERT_TRUE(std::isfinite(V));
                    ASSERT_GE(S.ConeIndexPa, 20e3);
                    ASSERT_LE(S.ConeIndexPa, 6e6);
                    ASSERT_GE(S.BearingRatio, 0.02);
                    ASSERT_LE(S.BearingRatio, 50.0);
                    ASSERT_GT(S.BekkerKphi, 0.0);
                    const double Tau0 = SoilShearStrengthPa(S, 0.0), Tau100 = SoilShearStrengthPa(S, 100e3);
                    const double TanPhi = std::tan(DegToRad(S.DrainedFrictionDeg));
                    ASSERT_LE(Tau100, S.CohesionWithSuctionPa + 100e3 * TanPhi + 1e-9);
                    ASSERT_NEAR(Tau100, S.CohesionPa + 100e3 * std::tan(DegToRad(S.FrictionDeg)), 1e-6 * Tau100);
                    if (S.SuctionStressPa < PeakSigmaS)
                        bPastPeak = true;
                    PeakSigmaS = std::max(PeakSigmaS, S.SuctionStressPa);
                    if (bPastPeak)
                    {
                        ASSERT_LE(Tau0, LastTau0 * (1.0 + 1e-12));
                        ASSERT_LE(Tau100, LastTau100 * (1.0 + 1e-12));
                    }
                    LastTau0 = Tau0;
                    LastTau100 = Tau100;
                }
                EXPECT_TRUE(bPastPeak) << C.Id; // the monotone range is never empty
            }
        }
    }
}

TEST(SoilState, SuctionStressPeakOfSand)
{
    // Lu and Likos (2006): the suction stress of a sand peaks at an intermediate saturation and is small.
    double Peak = 0.0, PeakSe = 0.0;
    for (int I = 1; I <= 1000; ++I)
    {
        const FSoilState S = FirmAtSe("sand", I / 1000.0);
        if (S.SuctionStressPa > Peak)
            Peak = S.SuctionStressPa, PeakSe = S.EffectiveSaturation;
    }
    EXPECT_NEAR(PeakSe, 0.567, 0.002);
    EXPECT_NEAR(Peak, 0.44e3, 0.01e3);
}

// ---- Bad input ------------------------------------------------------------------------------------------------

TEST(SoilState, BadInputHasDocumentedBehaviour)
{
    const FSoilClass& C = Class("silt_loam");
    // NaN water content: evaluated as theta_r (dry), every output finite.
    const FSoilState Nan = SoilStateAt(C, NAN, C.FirmDensityKgM3);
    const FSoilState Dry = SoilStateAt(C, C.ThetaResidual, C.FirmDensityKgM3);
    EXPECT_DOUBLE_EQ(Nan.ConeIndexPa, Dry.ConeIndexPa);
    EXPECT_DOUBLE_EQ(Nan.CohesionPa, Dry.CohesionPa);
    // NaN or negative density: the firm density.
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.25, NAN).DensityKgM3, C.FirmDensityKgM3);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.25, -1.0).DensityKgM3, C.FirmDensityKgM3);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.25, INFINITY).DensityKgM3, C.FirmDensityKgM3);
    // Negative water content: S_e at its floor 0.001; wetness and root cohesion clamped.
    EXPECT_DOUBLE_EQ(SoilStateAt(C, -0.2, C.FirmDensityKgM3).EffectiveSaturation, 0.001);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.25, C.FirmDensityKgM3, 7.0).Wetness, 1.0);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.25, C.FirmDensityKgM3, 0.0, 1e9).RootCohesionPa, 50e3);
    EXPECT_DOUBLE_EQ(SoilStateAt(C, 0.25, C.FirmDensityKgM3, NAN, NAN).RootCohesionPa, 0.0);

    // The checker names the value and the range.
    EXPECT_FALSE(CheckSoilInputs(0.25, 1450.0, 0.0, 0.0).has_value());
    const auto NanTheta = CheckSoilInputs(NAN, 1450.0, 0.0, 0.0);
    ASSERT_TRUE(NanTheta.has_value());
    EXPECT_NE(NanTheta->find("theta"), std::string::npos);
    EXPECT_NE(NanTheta->find("0 .. 1"), std::string::npos);
    const auto NegTheta = CheckSoilInputs(-0.1, 1450.0, 0.0, 0.0);
    ASSERT_TRUE(NegTheta.has_value());
    const auto NegRho = CheckSoilInputs(0.2, -5.0, 0.0, 0.0);
    ASSERT_TRUE(NegRho.has_value());
    EXPECT_NE(NegRho->find("density"), std::string::npos);
    EXPECT_NE(NegRho->find("Mg/m^3"), std::string::npos);
    const auto Root = CheckSoilInputs(0.2, 1450.0, 0.0, 60000.0);
    ASSERT_TRUE(Root.has_value());
    EXPECT_NE(Root->find("root_cohesion_pa"), std::string::npos);
    EXPECT_NE(Root->find("0 .. 50000"), std::string::npos);
    EXPECT_TRUE(CheckSoilInputs(0.2, 1450.0, 1.5, 0.0).has_value());
    // Issue 23: what the spec's clamps define is accepted (theta above theta_s(rho), a density above rho_m or the
    // particle density); only theta outside 0 .. 1 and a density <= 0 are refused, with the value shown in full.
    EXPECT_FALSE(CheckSoilInputs(0.45, 1450.0, 0.0, 0.0).has_value());
    EXPECT_FALSE(CheckSoilInputs(0.001, 3000.0, 0.0, 0.0).has_value());
    EXPECT_FALSE(CheckSoilInputs(1.0, 1.0, 0.0, 0.0).has_value());
    const auto JustAbove = CheckSoilInputs(1.0000001, 1450.0, 0.0, 0.0);
    ASSERT_TRUE(JustAbove.has_value());
    EXPECT_NE(JustAbove->find("theta = 1.0000001:"), std::string::npos) << *JustAbove;
    EXPECT_TRUE(CheckSoilInputs(0.2, 0.0, 0.0, 0.0).has_value());
    EXPECT_TRUE(CheckSoilInputs(0.2, INFINITY, 0.0, 0.0).has_value());
}


// ---- Tyre laws (TyreDeflection, TyreOnSoil, HardSurfaceFriction, BrixiusTraction) --------------------------

TEST(TyreDeflection, MaxxumRatesAndRearDeflection)
{
    // Spec: k_t 274 kN/m front, 341 kN/m rear at 80 kPa; the rear deflects 5.0 cm at 17.1 kN; f = 0.030.
    const FTyreDeflection Front = TyreDeflection(FTyreParams::MaxxumFront(), 11000.0);
    const FTyreDeflection Rear = TyreDeflection(FTyreParams::MaxxumRear(), RearStaticLoadN);
    EXPECT_NEAR(Front.VerticalRateNM / 1e3, 274, Printed(0));
    EXPECT_NEAR(Rear.VerticalRateNM / 1e3, 341, Printed(0));
    EXPECT_NEAR(Rear.DeflectionM * 100.0, 5.0, Printed(1));
    EXPECT_NEAR(Rear.RollingCoefficient, 0.030, Printed(3));
    // Contact on hard ground: A = N / p_g, l = 2 sqrt(2 r delta).
    EXPECT_NEAR(Rear.ContactAreaM2, RearStaticLoadN / 100e3, 1e-12);
    EXPECT_NEAR(Rear.ContactLengthM, 2.0 * std::sqrt(2.0 * 0.9051 * Rear.DeflectionM), 1e-12);
    // The deflection is limited to 0.45 r, and T_h uses f limited to 0.45.
    EXPECT_DOUBLE_EQ(TyreDeflection(FTyreParams::MaxxumRear(), 1e7).DeflectionM, 0.45 * 0.9051);
    EXPECT_DOUBLE_EQ(RollingResistanceTorqueNm(0.030, RearStaticLoadN, 0.9051), 0.030 * RearStaticLoadN * 0.9051);
    EXPECT_DOUBLE_EQ(RollingResistanceTorqueNm(0.9, 1000.0, 1.0), 450.0);
}

TEST(TyreDeflection, ZeroInflationUsesTheFixedRate)
{
    // Clarification 12: p_i = 0 uses tire_stiffness_n_m and f = 0.01.
    FTyreParams T = FTyreParams::MaxxumRear();
    T.InflationPa = 0.0;
    const FTyreDeflection D = TyreDeflection(T, 20000.0);
    EXPECT_DOUBLE_EQ(D.VerticalRateNM, 400e3);
    EXPECT_DOUBLE_EQ(D.DeflectionM, 0.05);
    EXPECT_DOUBLE_EQ(D.RollingCoefficient, 0.01);
    const FTyreContact C = TyreOnSoil(F21Soil(), T, 20000.0);
    EXPECT_EQ(C.Mode, ETyreMode::Rigid);
    EXPECT_DOUBLE_EQ(C.FlatLengthM, 0.0);
    EXPECT_DOUBLE_EQ(C.DeflectionM, 0.0);
    EXPECT_DOUBLE_EQ(C.SinkageM, C.RigidSinkageM);
}

TEST(WorkedExample, RearTyreOnF21)
{
    const FSoilState S = F21Soil();
    const FTyreContact C = TyreOnSoil(S, FTyreParams::MaxxumRear(), RearStaticLoadN);
    EXPECT_NEAR(C.RigidPressurePa / 1e3, 186, Printed(0));
    EXPECT_EQ(C.Mode, ETyreMode::Flexible);
    EXPECT_NEAR(C.SinkageNoSlipM * 100.0, 1.08, Printed(2));
    EXPECT_DOUBLE_EQ(C.SinkageNoSlipM, C.SlipSinkageM); // z_s = z_j at s~ = 0
    EXPECT_NEAR(C.FlatLengthM, 0.263, Printed(3));
    EXPECT_NEAR(C.DeflectionM * 100.0, 0.96, Printed(2));
    EXPECT_NEAR(C.ContactLengthM, 0.323, Printed(3));
    EXPECT_NEAR(C.ContactAreaM2, 0.210, Printed(3));
    EXPECT_NEAR(C.PressurePa / 1e3, 81.5, Printed(1));
    EXPECT_NEAR(C.CompactionResistanceN, 377, Printed(0));
    EXPECT_DOUBLE_EQ(C.BulldozingResistanceN, 0.0);
    EXPECT_NEAR(C.ShearCapacityN / 1e3, 15.6, Printed(1));
    EXPECT_NEAR(C.GripRatio, 0.91, Printed(2));
    // F_s / N at 5, 10, 15, 20 % (clarification 8: 0.303 / 0.505 / 0.640 / 0.730; the spec prints 0.51 at 10 %,
    // which is 0.5049 rounded twice; tested at 0.505 +- 0.001).
    EXPECT_NEAR(SteadyTractionRatio(C, 0.05), 0.30, Printed(2));
    EXPECT_NEAR(SteadyTractionRatio(C, 0.10), 0.505, 0.001);
    EXPECT_NEAR(SteadyTractionRatio(C, 0.15), 0.64, Printed(2));
    EXPECT_NEAR(SteadyTractionRatio(C, 0.20), 0.73, Printed(2));
}

TEST(WorkedExample, BrixiusReference)
{
    // Clarifications: B_n about 119 on F21 (CI 2.26 MPa); NT/W 0.265 / 0.451 / 0.579 / 0.666 at 5 ... 20 %.
    const FSoilState S = F21Soil();
    const FTyreParams T = FTyreParams::MaxxumRear();
    EXPECT_NEAR(BrixiusTraction(S.ConeIndexPa, T, RearStaticLoadN, 0.1).MobilityNumber, 119, Printed(0));
    const double Slips[] = {0.05, 0.10, 0.15, 0.20}, Net[] = {0.265, 0.451, 0.579, 0.666};
    for (int I = 0; I < 4; ++I)
        EXPECT_NEAR(BrixiusTraction(S.ConeIndexPa, T, RearStaticLoadN, Slips[I]).NetTractionRatio, Net[I], Printed(3));
    // Hand check of the equations at B_n = 50, s = 0.1 (ASABE D497.7).
    const double Bn = 50.0, Sl = 0.1;
    const double Gt = 0.88 * (1 - std::exp(-0.1 * Bn)) * (1 - std::exp(-7.5 * Sl)) + 0.04;
    const double Mr = 1 / Bn + 0.04 + 0.5 * Sl / std::sqrt(Bn);
    // CI such that B_n = 50 for a 0.65 x 1.8 m tyre with delta/h = 0.1 at 20 kN.
    const double Ci = 50.0 * 20000.0 / (0.65 * 1.8) * (1 + 3 * 0.65 / 1.8) / (1 + 5 * 0.1);
    const FBrixiusResult B = BrixiusTraction(Ci, 0.65, 1.8, 0.4, 0.04, 20000.0, Sl);
    EXPECT_NEAR(B.MobilityNumber, 50.0, 1e-9);
    EXPECT_NEAR(B.GrossTractionRatio, Gt, 1e-12);
    EXPECT_NEAR(B.MotionResistanceRatio, Mr, 1e-12);
    EXPECT_NEAR(B.TractiveEfficiency, (1 - Sl) * (Gt - Mr) / Gt, 1e-12);
}

TEST(SlipSinkage, LooseSand)
{
    // Clarifications: sand at loose density, theta 0.0505 .. 0.052, rear tyre at 80 kPa: 4.2 cm at 0 %, 7.4 cm at 40 %.
    const FSoilClass& C = Class("sand");
    for (double Theta : {0.0505, 0.051, 0.052})
    {
        const FSoilState S = SoilStateAt(C, Theta, C.LooseDensityKgM3);
        const FTyreContact Still = TyreOnSoil(S, FTyreParams::MaxxumRear(), RearStaticLoadN, 0.0);
        const FTyreContact Slipping = TyreOnSoil(S, FTyreParams::MaxxumRear(), RearStaticLoadN, 0.4);
        EXPECT_NEAR(Still.SlipSinkageM * 100.0, 4.2, Printed(1)) << Theta;
        EXPECT_NEAR(Slipping.SlipSinkageM * 100.0, 7.4, Printed(1)) << Theta;
        EXPECT_NEAR(Slipping.SlipSinkageM / Still.SlipSinkageM, 1.75, 1e-12); // (1 + 0.4) / (1 - 0.2)
    }
}

TEST(SlipSinkage, MoistureSiltLoam)
{
    // Clarifications: silt loam firm, rear tyre, 15 % slip: 0.93 cm at S_e 0.3 and 5.92 cm at saturation.
    const FSoilClass& C = Class("silt_loam");
    const double Rho = C.FirmDensityKgM3;
    const FSoilState Dry = SoilStateAt(C, ThetaAtSaturation(C, 0.3, Rho), Rho);
    const FSoilState Wet = SoilStateAt(C, ThetaAtSaturation(C, 1.0, Rho), Rho);
    EXPECT_NEAR(TyreOnSoil(Dry, FTyreParams::MaxxumRear(), RearStaticLoadN, 0.15).SlipSinkageM * 100, 0.93, Printed(2));
    EXPECT_NEAR(TyreOnSoil(Wet, FTyreParams::MaxxumRear(), RearStaticLoadN, 0.15).SlipSinkageM * 100, 5.92, Printed(2));
    // Spec rounding: 0.9 -> 5.9 cm.
    EXPECT_NEAR(TyreOnSoil(Wet, FTyreParams::MaxxumRear(), 20000.0, 0.15).SlipSinkageM * 100, 5.9, Printed(1));
}

TEST(SlipSinkage, LyaskoLimitsAndZMax)
{
    // z (1 + s~) / (1 - 0.5 s~): 0.04 x 1.4 / 0.8 = 0.07 m (spec, "Pressure and Sinkage"; the sand test's 1.75).
    EXPECT_NEAR(LyaskoSlipSinkageM(0.04, 0.4), 0.07, 1e-15);
    EXPECT_DOUBLE_EQ(LyaskoSlipSinkageM(0.02, 0.0), 0.02);
    EXPECT_DOUBLE_EQ(LyaskoSlipSinkageM(0.02, 2.0), LyaskoSlipSinkageM(0.02, 0.9)); // s~ <= 0.9
    EXPECT_DOUBLE_EQ(LyaskoSlipSinkageM(0.02, -1.0), 0.02);
    const FSoilClass& C = Class("silt_loam");
    const FSoilState Mud = SoilStateAt(C, 0.45, C.LooseDensityKgM3);
    const FTyreContact Deep = TyreOnSoil(Mud, FTyreParams::MaxxumRear(), 60000.0, 0.9, 0.0, 0.05);
    EXPECT_DOUBLE_EQ(Deep.SlipSinkageM, 0.05);
    EXPECT_LE(Deep.SinkageNoSlipM, 0.05);
}

TEST(SecondPass, RutOnWetSiltLoam)
{
    // Clarifications: silt loam at 1.25 Mg/m^3, theta 0.3757 (S_e 0.806), rear tyre at 80 kPa, s~ = 0.10.
    const FSoilClass& C = Class("silt_loam");
    const FTyreParams T = FTyreParams::MaxxumRear();
    const FSoilState S1 = SoilStateAt(C, 0.3757, 1250.0);
    EXPECT_NEAR(S1.EffectiveSaturation, 0.806, Printed(3));
    const FTyreContact P1 = TyreOnSoil(S1, T, RearStaticLoadN, 0.10);
    EXPECT_NEAR(P1.CompactionResistanceN, 1278, Printed(0));
    EXPECT_NEAR(P1.BulldozingResistanceN, 120, Printed(0));
    EXPECT_NEAR(P1.ResistanceN(), 1398, Printed(0));
    // Clarification 9: the rut keeps 65 % of the wheel depth z_w.
    const double Rut = std::min(0.35, 0.65 * P1.WheelDepthM);
    EXPECT_NEAR(Rut * 100.0, 2.57, Printed(2));
    const double Rho2 = CompactedDensity(C, 1250.0, Rut, 0.3);
    EXPECT_NEAR(Rho2 / 1000.0, 1.306, Printed(3));
    const FTyreContact P2 = TyreOnSoil(SoilStateAt(C, 0.3757, Rho2), T, RearStaticLoadN, 0.10, Rut);
    EXPECT_NEAR(P2.ResistanceN(), 189, Printed(0));
    EXPECT_NEAR(P2.BulldozingResistanceN, 15, Printed(0));
    EXPECT_DOUBLE_EQ(P2.WheelDepthM, std::max(Rut, P2.SlipSinkageM));
}

TEST(Inflation, LowerPressureSinksLess)
{
    // The spec gives 2.8 cm at 60 kPa and 5.7 cm at 160 kPa on an unnamed test soil. Our test soil: tilled loam
    // (loose density 1.25 Mg/m^3) at S_e 0.5, rear tyre 650/65R38 at 17.12 kN. It gives 2.76 cm at 60 kPa
    // (flexible) and 4.68 cm at 160 kPa, where p_g = 180 kPa exceeds p_gcr = 136 kPa and the tyre is rigid.
    // 2.76 cm, 4.68 cm and 136 kPa are regression goldens: captured from the program, not given by the spec (the
    // spec's soil is not named); the modes, the order and the flexible law are the spec's.
    const FSoilClass& C = Class("loam");
    const FSoilState S = SoilStateAt(C, ThetaAtSaturation(C, 0.5, C.LooseDensityKgM3), C.LooseDensityKgM3);
    FTyreParams Low = FTyreParams::MaxxumRear(), High = FTyreParams::MaxxumRear();
    Low.InflationPa = 60e3;
    High.InflationPa = 160e3;
    const FTyreContact A = TyreOnSoil(S, Low, RearStaticLoadN);
    const FTyreContact B = TyreOnSoil(S, High, RearStaticLoadN);
    EXPECT_EQ(A.Mode, ETyreMode::Flexible);
    EXPECT_EQ(B.Mode, ETyreMode::Rigid);
    EXPECT_NEAR(A.SinkageM * 100.0, 2.76, Printed(2));
    EXPECT_NEAR(B.SinkageM * 100.0, 4.68, Printed(2));
    EXPECT_NEAR(B.RigidPressurePa / 1e3, 136, Printed(0));
    EXPECT_LT(A.SinkageM, B.SinkageM);
    // Flexible sinkage is (p_g / k)^(1/n); rigid is z_0.
    EXPECT_NEAR(A.SinkageM, std::pow(80e3 / A.BekkerKPaM, 1.0 / S.BekkerN), 1e-15);
    EXPECT_DOUBLE_EQ(B.SinkageM, B.RigidSinkageM);
}

TEST(Inflation, ModeSwitchesWhereGroundPressureReachesCritical)
{
    // Sweep the inflation on F21 at the static load: rigid exactly where p_g >= p_gcr.
    const FSoilState S = F21Soil();
    int Flexible = 0, Rigid = 0;
    for (double Kpa = 10; Kpa <= 400; Kpa += 5)
    {
        FTyreParams T = FTyreParams::MaxxumRear();
        T.InflationPa = Kpa * 1e3;
        const FTyreContact C = TyreOnSoil(S, T, RearStaticLoadN);
        const bool bRigid = T.GroundPressurePa() >= C.RigidPressurePa;
        EXPECT_EQ(C.Mode, bRigid ? ETyreMode::Rigid : ETyreMode::Flexible) << Kpa;
        (bRigid ? Rigid : Flexible)++;
    }
    EXPECT_GT(Flexible, 0);
    EXPECT_GT(Rigid, 0);
}

TEST(HardSurface, FrictionTable)
{
    // Spec, "Hard Surfaces": dry friction, wet-to-dry ratio and wet friction of asphalt, concrete and gravel. The
    // law mu = mu_dry (1 - xi (1 - r)) of the table's dry friction and ratio gives the table's wet friction at
    // xi = 1, at its printed digits; it is linear in xi between, and xi is clamped to 0 .. 1. (That the shipped
    // templates carry these values: Config.ShippedSurfaceTemplates.)
    struct FRow { const char* Name; double Dry, Ratio, Wet; };
    const FRow Rows[] = {{"asphalt", 0.90, 0.706, 0.635}, {"concrete", 0.85, 0.941, 0.800}, {"gravel", 0.65, 0.85, 0.553}};
    for (const FRow& R : Rows)
    {
        EXPECT_DOUBLE_EQ(HardSurfaceFriction(R.Dry, R.Ratio, 0.0), R.Dry) << R.Name;
        EXPECT_NEAR(HardSurfaceFriction(R.Dry, R.Ratio, 1.0), R.Wet, Printed(3)) << R.Name;
        EXPECT_NEAR(HardSurfaceFriction(R.Dry, R.Ratio, 0.5), 0.5 * (R.Dry + R.Wet), Printed(3)) << R.Name;
        EXPECT_DOUBLE_EQ(HardSurfaceFriction(R.Dry, R.Ratio, 5.0), HardSurfaceFriction(R.Dry, R.Ratio, 1.0)) << R.Name;
        EXPECT_DOUBLE_EQ(HardSurfaceFriction(R.Dry, R.Ratio, -1.0), R.Dry) << R.Name;
    }
    // The legacy model's wet factor 1 - 0.35 xi (spec, "Hard Surfaces").
    EXPECT_NEAR(LegacyHardWetFactor(1.0), 0.65, 1e-15);
    EXPECT_NEAR(LegacyHardWetFactor(0.5), 0.825, 1e-15);
    EXPECT_DOUBLE_EQ(LegacyHardWetFactor(3.0), LegacyHardWetFactor(1.0));
}

TEST(HardSurface, CurveReaches95PercentAt20PercentSlip)
{
    // Clarification 14: tanh(9 x 0.2) = tanh(1.8) = 0.947.
    EXPECT_NEAR(HardSurfaceForce(0.9, 10000.0, 0.2) / 9000.0, 0.947, Printed(3));
    EXPECT_NEAR(HardSurfaceForce(0.9, 10000.0, 0.2) / 9000.0, std::tanh(1.8), 1e-15);
    EXPECT_DOUBLE_EQ(HardSurfaceForce(0.9, 10000.0, -0.2), -HardSurfaceForce(0.9, 10000.0, 0.2));
    FTyreForceInput In;
    In.Law = EContactLaw::Hard;
    In.GripForceN = 9000.0;
    In.SlipT = 1.0;
    In.SlipStiffness = DefaultHardSlipStiffness;
    In.LimitN = 5000.0; // a lateral force takes part of the circle
    EXPECT_DOUBLE_EQ(TyreForce(In), 5000.0);
}

TEST(TyreInvariants, FiniteOverLoadsSpeedsAndSoils)
{
    const FTyreParams Tyres[] = {FTyreParams::MaxxumFront(), FTyreParams::MaxxumRear()};
    for (const FSoilClass& Cl : SoilLibrary())
        for (double Se : {0.001, 0.3, 0.8, 1.0})
            for (double Rho : {0.7 * Cl.LooseDensityKgM3, Cl.FirmDensityKgM3, Cl.MaxDensityKgM3})
            {
                const FSoilState S = SoilStateAt(Cl, ThetaAtSaturation(Cl, Se, Rho), Rho, 1.0);
                for (const FTyreParams& T : Tyres)
                    for (double LoadShare : {0.0, 1e-6, 0.1, 1.0, 3.0, 6.0})
                        for (double Lag : {0.0, 0.4, 0.9})
                            for (double Rut : {0.0, 0.05, 0.35})
                            {
                                const double N = LoadShare * RearStaticLoadN;
                                const FTyreContact C = TyreOnSoil(S, T, N, Lag, Rut, 0.35);
                                for (double V : {C.SinkageM, C.SlipSinkageM, C.ContactLengthM, C.PressurePa,
                                                 C.CompactionResistanceN, C.BulldozingResistanceN, C.ShearCapacityN,
                                                 C.GripRatio, C.LugEmbedding, C.RelaxationLengthM})
                                    ASSERT_TRUE(std::isfinite(V)) << Cl.Id << " N " << N;
                                ASSERT_GE(C.ShearCapacityN, 0.0);
                                ASSERT_LE(C.SlipSinkageM, 0.35);
                                if (N <= 0.0)
                                {
                                    EXPECT_EQ(C.Mode, ETyreMode::None);
                                    EXPECT_DOUBLE_EQ(C.ShearCapacityN, 0.0);
                                    EXPECT_DOUBLE_EQ(C.ResistanceN(), 0.0);
                                }
                                // Forces over any wheel speed: |F_s| <= F_lim.
                                const double Flim = FrictionCircleLimit(C.ShearCapacityN, 0.3 * C.ShearCapacityN);
                                for (double Tread : {-20.0, -1.0, 0.0, 0.05, 3.0, 50.0})
                                    for (double Vx : {-5.0, -0.1, 0.0, 0.1, 5.0})
                                    {
                                        const double J = ShearDisplacement(0.01, Tread, Vx, C.RelaxationLengthM, 0.01);
                                        FTyreForceInput In{EContactLaw::Soil, C.ShearCapacityN, J / C.RelaxationLengthM,
                                                           C.ContactLengthM, C.ShearModulusM, 9.0, Flim};
                                        const double F = TyreForce(In);
                                        ASSERT_TRUE(std::isfinite(F));
                                        ASSERT_LE(std::abs(F), Flim + 1e-9);
                                        ASSERT_LE(std::abs(J), C.RelaxationLengthM + 1e-15);
                                    }
                            }
            }
}

TEST(TyreInvariants, WheelBuriedBeyondItsCentre)
{
    // r - delta - z_j <= 0: the front arc term is r.
    FTyreParams T = FTyreParams::MaxxumRear();
    T.RadiusM = 0.1;
    const FSoilClass& C = Class("silt_loam");
    const FSoilState Mud = SoilStateAt(C, 0.45, C.LooseDensityKgM3);
    const FTyreContact Ct = TyreOnSoil(Mud, T, 60000.0, 0.9, 0.0, 0.35);
    ASSERT_LE(T.RadiusM - Ct.DeflectionM - Ct.SlipSinkageM, 0.0);
    EXPECT_NEAR(Ct.ContactLengthM, std::max(0.05, Ct.FlatLengthM / 2 + T.RadiusM), 1e-15);
    EXPECT_TRUE(std::isfinite(Ct.ShearCapacityN));
}

TEST(TyreInvariants, SmoothTyreTakesTheSmallerCapacity)
{
    FTyreParams T = FTyreParams::MaxxumRear();
    T.LugHeightM = 0.0;
    const FTyreContact C = TyreOnSoil(F21Soil(), T, RearStaticLoadN);
    EXPECT_DOUBLE_EQ(C.InterfaceShare, 1.0);
    EXPECT_DOUBLE_EQ(C.ShearCapacityN, std::min(C.SoilCapacityN, C.InterfaceCapacityN));
}

TEST(TyreBadInput, ClearErrors)
{
    FTyreParams T = FTyreParams::MaxxumRear();
    EXPECT_FALSE(CheckTyre(T).has_value());
    T.RadiusM = 0.0;
    ASSERT_TRUE(CheckTyre(T).has_value());
    EXPECT_NE(CheckTyre(T)->find("radius_m"), std::string::npos);
    T = FTyreParams::MaxxumRear();
    T.WidthM = 0.0;
    ASSERT_TRUE(CheckTyre(T).has_value());
    EXPECT_NE(CheckTyre(T)->find("width_m"), std::string::npos);
    T = FTyreParams::MaxxumRear();
    T.InflationPa = -5e3;
    ASSERT_TRUE(CheckTyre(T).has_value());
    EXPECT_NE(CheckTyre(T)->find("inflation_kpa = -5"), std::string::npos) << *CheckTyre(T);
    EXPECT_NE(CheckTyre(T)->find("0 .. 1000 kPa"), std::string::npos);
    ASSERT_TRUE(CheckLoad(-1.0).has_value());
    EXPECT_NE(CheckLoad(-1.0)->find(">= 0 N"), std::string::npos);
    EXPECT_TRUE(CheckLoad(NAN).has_value());
    EXPECT_FALSE(CheckLoad(0.0).has_value());
    // The functions themselves take a negative or NaN load as no load (documented): no force, no NaN.
    const FTyreContact C = TyreOnSoil(F21Soil(), FTyreParams::MaxxumRear(), -100.0);
    EXPECT_EQ(C.Mode, ETyreMode::None);
    EXPECT_DOUBLE_EQ(TyreDeflection(FTyreParams::MaxxumRear(), NAN).DeflectionM, 0.0);
}

TEST(Sod, FieldVergeAndLaneSinkage)
{
    // Spec, "Verification": 1.8 cm on field soil, 1.0 cm on a grass lane, 1.2 cm on a grass verge. The test soil is
    // not given (clarifications). Ours: loam at theta 0.3, the rear tyre at 17.12 kN; field soil at the firm density,
    // the lane and the verge with the traffic compaction and root cohesion of the templates sod_lane and sod.
    // Measured 1.79, 0.84 and 1.00 cm: the order and the size of the effect of the spec. Regression goldens: the
    // tolerances of the lane and the verge (0.25 cm) were set around these values captured from the program, as the
    // spec's soil is not given; the field's 1.8 +- 0.05 and the order are the spec's.
    const FVehicleConfig& C = Tests::ShippedTractor();
    const FSoilClass& Loam = *FindSoilClass("loam");
    auto Sinkage = [&](const FSurfaceTemplate* T) {
        const double Rho = T ? DensityFromCompaction(Loam, T->TrafficCompaction) : Loam.FirmDensityKgM3;
        const FSoilState S = SoilStateAt(Loam, 0.3, Rho, 0.0, T ? T->RootCohesionPa : 0.0);
        return TyreOnSoil(S, C.Vehicle.Rear.Tyre, 17120.0).SinkageNoSlipM * 100.0;
    };
    const double Field = Sinkage(nullptr), Lane = Sinkage(C.FindSurface("sod_lane")), Verge = Sinkage(C.FindSurface("sod"));
    EXPECT_NEAR(Field, 1.8, 0.05);
    EXPECT_GT(Field, Verge);
    EXPECT_GT(Verge, Lane);
    EXPECT_NEAR(Lane, 1.0, 0.25);   // 0.84
    EXPECT_NEAR(Verge, 1.2, 0.25);  // 1.00
    EXPECT_NEAR(Verge / Lane, 1.2 / 1.0, 0.05);
}

// ---- Issue 25: a direct test per law of TyreOnSoil. Each law is called by name, at the spec's Worked Example (the
// printed value, at its printed digits) and at hand inputs where the equation gives a round number or a floor acts.

TEST(TyreOnSoilLaws, BekkerSinkageAndPressureLaws)
{
    // k = k_c / b + k_phi (spec, "Pressure and Sinkage"). Worked Example: k_c 25.4, k_phi 5086 kN (printed), b 0.65 m:
    // k = 25.4e3 / 0.65 + 5086e3 = 5125.1e3 Pa/m^n, within the printed digits (0.05e3 / 0.65 + 0.5e3).
    const FSoilState S = F21Soil();
    const FTyreParams T = FTyreParams::MaxxumRear();
    const double K = BekkerModulusPaM(S.BekkerKc, S.BekkerKphi, T.WidthM);
    EXPECT_NEAR(K, 25.4e3 / 0.65 + 5086e3, 0.05e3 / 0.65 + 0.5e3);
    EXPECT_DOUBLE_EQ(BekkerModulusPaM(1000.0, 4000.0, 0.5), 6000.0); // 1000 / 0.5 + 4000
    // z_0 = [3 N / ((3 - n)(k_c + b k_phi) sqrt(2 r))]^(2 / (2n + 1)); clarification 2: (k_c + b k_phi). With n = 0.5
    // the exponent is 1: N 2500, k_c 1000, k_phi 4000, b 0.5, r 0.5: 7500 / (2.5 x 3000 x 1) = 1.0 m ((k_c / b + k_phi)
    // would give 0.5 m).
    EXPECT_NEAR(BekkerRigidSinkageM(2500.0, 1000.0, 4000.0, 0.5, 0.5, 0.5), 1.0, 1e-12);
    // n = 1: exponent 2/3: N 1000, k_c 0, k_phi 1e6, b 0.5, r 0.5: (3000 / (2 x 0.5e6 x 1))^(2/3) = 0.003^(2/3).
    EXPECT_NEAR(BekkerRigidSinkageM(1000.0, 0.0, 1e6, 1.0, 0.5, 0.5), std::pow(0.003, 2.0 / 3.0), 1e-15);
    EXPECT_DOUBLE_EQ(BekkerRigidSinkageM(0.0, 1000.0, 4000.0, 0.5, 0.5, 0.5), 0.0);
    // p = k z^n: 4e6 x 0.01^0.5 = 4e5 Pa. Worked Example: p_gcr = k z_0^n = 186 kPa, thus the flexible mode.
    EXPECT_NEAR(BekkerPressurePa(4e6, 0.5, 0.01), 4e5, 1e-6);
    const double Z0 = BekkerRigidSinkageM(RearStaticLoadN, S.BekkerKc, S.BekkerKphi, S.BekkerN, T.WidthM, T.RadiusM);
    EXPECT_NEAR(BekkerPressurePa(K, S.BekkerN, Z0) / 1e3, 186, Printed(0));
    // Flexible mode: z = (p_g / k)^(1/n): (4e5 / 4e6)^(1 / 0.5) = 0.01 m. Worked Example: p_g 100 kPa, z 1.08 cm.
    EXPECT_NEAR(FlexibleSinkageM(4e5, 4e6, 0.5), 0.01, 1e-15);
    const double Z = FlexibleSinkageM(T.GroundPressurePa(), K, S.BekkerN);
    EXPECT_NEAR(Z * 100.0, 1.08, Printed(2));
    // The threshold load is the inverse of z_0: N* = z^((2n+1)/2)(3 - n)(k_c + b k_phi) sqrt(2 r) / 3 = 2500 N at
    // z = 1 m for the inputs above; and z_0(N*) = z at the Worked Example's soil.
    EXPECT_NEAR(FlexibleThresholdLoadN(1.0, 1000.0, 4000.0, 0.5, 0.5, 0.5), 2500.0, 1e-9);
    const double NStar = FlexibleThresholdLoadN(Z, S.BekkerKc, S.BekkerKphi, S.BekkerN, T.WidthM, T.RadiusM);
    EXPECT_NEAR(BekkerRigidSinkageM(NStar, S.BekkerKc, S.BekkerKphi, S.BekkerN, T.WidthM, T.RadiusM), Z, 1e-12);
    EXPECT_LT(NStar, RearStaticLoadN); // the Worked Example's load is above it: flexible
}

TEST(TyreOnSoilLaws, FlatLengthDeflectionAndContactGeometry)
{
    const FSoilState S = F21Soil();
    const FTyreParams T = FTyreParams::MaxxumRear();
    // l_f = min(N / (b p_g), 1.6 r): Worked Example 17120 / (0.65 x 100e3) = 0.263 m; the 1.6 r limit acting at 1 MN.
    const double Lf = FlexibleFlatLengthM(RearStaticLoadN, T.WidthM, T.GroundPressurePa(), T.RadiusM);
    EXPECT_NEAR(Lf, 0.263, Printed(3));
    EXPECT_DOUBLE_EQ(FlexibleFlatLengthM(1e6, T.WidthM, T.GroundPressurePa(), T.RadiusM), 1.6 * T.RadiusM);
    // delta = r - sqrt(r^2 - l_f^2 / 4): r 0.5, l_f 0.8: 0.5 - sqrt(0.25 - 0.16) = 0.2 m. Worked Example 0.96 cm.
    EXPECT_NEAR(FlexibleDeflectionM(0.5, 0.8), 0.2, 1e-15);
    const double Delta = FlexibleDeflectionM(T.RadiusM, Lf);
    EXPECT_NEAR(Delta * 100.0, 0.96, Printed(2));
    // l = max(0.05, l_f / 2 + sqrt(r^2 - (r - delta - z_j)^2)), A = b l, p = N / A, h_r = max(0.05, l / 2).
    // Worked Example: l 0.323 m, A 0.210 m^2, p 81.5 kPa.
    const double K = BekkerModulusPaM(S.BekkerKc, S.BekkerKphi, T.WidthM);
    const double Zj = FlexibleSinkageM(T.GroundPressurePa(), K, S.BekkerN);
    const FContactGeometry G = ContactGeometry(T.RadiusM, T.WidthM, RearStaticLoadN, Lf, Delta, Zj);
    EXPECT_NEAR(G.ContactLengthM, 0.323, Printed(3));
    EXPECT_NEAR(G.ContactAreaM2, 0.210, Printed(3));
    EXPECT_NEAR(G.PressurePa / 1e3, 81.5, Printed(1));
    EXPECT_DOUBLE_EQ(G.RelaxationLengthM, G.ContactLengthM / 2.0);
    // Hand values: r 0.5, l_f 0.2, delta 0.05, z_j 0.15: 0.1 + sqrt(0.25 - 0.09) = 0.5 m, A 0.2 m^2, p 5 kPa.
    const FContactGeometry H = ContactGeometry(0.5, 0.4, 1000.0, 0.2, 0.05, 0.15);
    EXPECT_NEAR(H.ContactLengthM, 0.5, 1e-15);
    EXPECT_NEAR(H.ContactAreaM2, 0.2, 1e-15);
    EXPECT_NEAR(H.PressurePa, 5000.0, 1e-9);
    // r - delta - z_j <= 0: the front arc term is r (0.1 + 0.5 = 0.6 m).
    EXPECT_NEAR(ContactGeometry(0.5, 0.4, 1000.0, 0.2, 0.1, 0.5).ContactLengthM, 0.6, 1e-15);
    // The floors acting: no flat part, no sinkage: l = 0.05 m, h_r = 0.05 m, p = 1000 / (0.4 x 0.05) = 50 kPa.
    const FContactGeometry F = ContactGeometry(0.5, 0.4, 1000.0, 0.0, 0.0, 0.0);
    EXPECT_DOUBLE_EQ(F.ContactLengthM, 0.05);
    EXPECT_DOUBLE_EQ(F.RelaxationLengthM, 0.05);
    EXPECT_NEAR(F.PressurePa, 50000.0, 1e-9);
}

TEST(TyreOnSoilLaws, CompactionAndBulldozingResistance)
{
    // R_c = b k (z_s^(n+1) - z_r^(n+1)) / (n + 1) sqrt(z_j / z_s), z_r = min(z_rut, z_s) (spec, "Motion Resistance").
    // b 0.5, k 4e6, n 0.5, z_s 0.01, z_j 0.04: work 0.5 x 4e6 x 0.001 / 1.5 = 1333.33 N, x sqrt(4) = 2666.67 N.
    EXPECT_NEAR(BekkerCompactionWorkN(0.5, 4e6, 0.5, 0.01, 0.0), 2000.0 / 1.5, 1e-9);
    EXPECT_NEAR(CompactionResistanceN(0.5, 4e6, 0.5, 0.01, 0.04, 0.0), 2.0 * 2000.0 / 1.5, 1e-9);
    // A rut of 2.5 mm: z_r^1.5 = 1.25e-4: work 2e6 x 8.75e-4 / 1.5 = 1166.67 N, x 2.
    EXPECT_NEAR(CompactionResistanceN(0.5, 4e6, 0.5, 0.01, 0.04, 0.0025), 2.0 * 2e6 * 8.75e-4 / 1.5, 1e-9);
    // z_r = min(z_rut, z_s) acting: a rut at or below the sinkage leaves no compaction work; z_s = 0 gives 0.
    EXPECT_DOUBLE_EQ(CompactionResistanceN(0.5, 4e6, 0.5, 0.01, 0.04, 0.02), 0.0);
    EXPECT_DOUBLE_EQ(CompactionResistanceN(0.5, 4e6, 0.5, 0.0, 0.0, 0.0), 0.0);
    // Worked Example: R_c 377 N at z_s = z_j = 1.08 cm, no rut.
    const FSoilState S = F21Soil();
    const FTyreParams T = FTyreParams::MaxxumRear();
    const double K = BekkerModulusPaM(S.BekkerKc, S.BekkerKphi, T.WidthM);
    const double Z = FlexibleSinkageM(T.GroundPressurePa(), K, S.BekkerN);
    EXPECT_NEAR(CompactionResistanceN(T.WidthM, K, S.BekkerN, Z, Z, 0.0), 377, Printed(0));
    // R_b: beta = 0 at the firm density (Worked Example R_b 0 N, at any sinkage).
    EXPECT_DOUBLE_EQ(S.BulldozingShare, 0.0);
    EXPECT_DOUBLE_EQ(BulldozingResistanceN(S, T.WidthM, 0.05, 0.0), 0.0);
    // Clarifications, second pass in the rut: silt loam 1.25 Mg/m^3, theta 0.3757, s~ 0.10: R_b 120 N; in the rut of
    // 2.57 cm at 1.306 Mg/m^3, R_b 15 N (the sinkages z_j from TyreSinkage at those states).
    const FSoilClass& C = Class("silt_loam");
    const FSoilState S1 = SoilStateAt(C, 0.3757, 1250.0);
    const double Zj1 = TyreSinkage(S1, T, RearStaticLoadN, 0.10, 0.35).SlipSinkageM;
    EXPECT_NEAR(BulldozingResistanceN(S1, T.WidthM, Zj1, 0.0), 120, Printed(0));
    const double Rut = std::min(0.35, 0.65 * Zj1);
    const FSoilState S2 = SoilStateAt(C, 0.3757, CompactedDensity(C, 1250.0, Rut, 0.3));
    const double Zj2 = TyreSinkage(S2, T, RearStaticLoadN, 0.10, 0.35).SlipSinkageM;
    EXPECT_NEAR(BulldozingResistanceN(S2, T.WidthM, Zj2, Rut), 15, Printed(0));
    // The equation written out at S1, z_j 3 cm in a rut of 1 cm (z_f = 2 cm): tan phi* = 2/3 tan phi, N_q, N_c of phi*,
    // K_pc = (N_c - tan phi*) cos^2 phi*, K_pgamma = (4 (N_q + 1) + 1) cos^2 phi*,
    // R_b = beta b (0.67 (2/3) c z_f K_pc + 1/2 z_f^2 gamma K_pgamma).
    const double TanStar = 2.0 / 3.0 * std::tan(S1.FrictionDeg * Pi / 180.0), PhiStar = std::atan(TanStar);
    const double Nq = std::exp(Pi * TanStar) * std::pow(std::tan(Pi / 4.0 + PhiStar / 2.0), 2.0);
    const double Nc = (Nq - 1.0) / TanStar, Cos2 = std::cos(PhiStar) * std::cos(PhiStar);
    const double Zf = 0.02;
    const double Rb = S1.BulldozingShare * T.WidthM *
                      (0.67 * (2.0 / 3.0) * S1.CohesionPa * Zf * (Nc - TanStar) * Cos2 +
                       0.5 * Zf * Zf * S1.UnitWeightNM3 * (4.0 * (Nq + 1.0) + 1.0) * Cos2);
    ASSERT_GT(S1.BulldozingShare, 0.0);
    EXPECT_NEAR(BulldozingResistanceN(S1, T.WidthM, 0.03, 0.01), Rb, 1e-9 * Rb);
    // z_f = max(0, z_j - z_rut) acting: a wheel that stays in its rut bulldozes nothing.
    EXPECT_DOUBLE_EQ(BulldozingResistanceN(S1, T.WidthM, 0.01, 0.02), 0.0);
}

TEST(TyreOnSoilLaws, LugsGrousersInterfaceAndShearCapacity)
{
    const FSoilState S = F21Soil();
    const FTyreParams T = FTyreParams::MaxxumRear();
    // e = clamp((p / (a_l k))^(1/n) / h_l, 0, 1) (spec, "Shear Capacity", Lugs): a_l 0.25, h_l 0.04, k 4e6, n 0.5,
    // p = 0.25 x 4e6 x 0.02^0.5 gives a lug sinkage of 2 cm: e = 0.5. A smooth tyre (h_l = 0): 0.
    EXPECT_NEAR(LugEmbedding(0.25 * 4e6 * std::sqrt(0.02), T, 4e6, 0.5), 0.5, 1e-12);
    FTyreParams Smooth = T;
    Smooth.LugHeightM = 0.0;
    EXPECT_DOUBLE_EQ(LugEmbedding(81.5e3, Smooth, 4e6, 0.5), 0.0);
    // The clamp acting at the Worked Example: (81.5e3 / (0.25 x 5125e3))^(1/0.87) = 4.2 cm > h_l 4 cm: e = 1.
    const double K = BekkerModulusPaM(S.BekkerKc, S.BekkerKphi, T.WidthM);
    EXPECT_DOUBLE_EQ(LugEmbedding(81.5e3, T, K, S.BekkerN), 1.0);
    EXPECT_DOUBLE_EQ(LugEmbedding(1e9, T, 4e6, 0.5), 1.0);
    // H_soil = A [tau(0)(1 + 2 lambda) + (tau(p) - tau(0))(1 + 0.64 lambda (pi/2 - atan lambda))]: lambda = 0 gives
    // A tau(p); lambda = 1 gives A [3 tau(0) + (tau(p) - tau(0))(1 + 0.16 pi)].
    const double Tau0 = SoilShearStrengthPa(S, 0.0), TauP = SoilShearStrengthPa(S, 80e3);
    EXPECT_NEAR(GrouserSoilCapacityN(S, 0.2, 80e3, 0.0), 0.2 * TauP, 1e-9);
    EXPECT_NEAR(GrouserSoilCapacityN(S, 0.2, 80e3, 1.0), 0.2 * (3.0 * Tau0 + (TauP - Tau0) * (1.0 + 0.16 * Pi)), 1e-9);
    // H_int = c_a A + mu_r N: silt loam c_a 1.5 kPa and mu_r dry 0.90 (spec, "Interfaces and cone index"; F21 is dry,
    // S_e 0.433 < 0.7): 1500 x 0.2 + 0.9 x 17120 = 15708 N.
    EXPECT_NEAR(InterfaceCapacityN(S, 0.2, RearStaticLoadN), 1500.0 * 0.2 + 0.9 * RearStaticLoadN, 1e-9);
    // eta_i = 1 - (1 - a_l) e (1 - f_u): 0.25 at full embedding of dry soil; 1 for a smooth tyre; 0.8125 at e 0.5, f_u 0.5.
    EXPECT_DOUBLE_EQ(InterfaceShare(0.25, 1.0, 0.0), 0.25);
    EXPECT_DOUBLE_EQ(InterfaceShare(0.25, 0.0, 0.3), 1.0);
    EXPECT_DOUBLE_EQ(InterfaceShare(0.25, 0.5, 0.5), 0.8125);
    // H = H_soil - eta_i max(0, H_soil - H_int): 10 - 0.25 x 2 = 9.5; H_int above H_soil: H_soil; eta_i 1: the smaller.
    EXPECT_DOUBLE_EQ(ShearCapacityN(10.0, 8.0, 0.25), 9.5);
    EXPECT_DOUBLE_EQ(ShearCapacityN(10.0, 12.0, 0.25), 10.0);
    EXPECT_DOUBLE_EQ(ShearCapacityN(10.0, 8.0, 1.0), 8.0);
    // Worked Example, the laws in turn: H 15.6 kN, mu 0.91.
    const double Lf = FlexibleFlatLengthM(RearStaticLoadN, T.WidthM, T.GroundPressurePa(), T.RadiusM);
    const double Zj = FlexibleSinkageM(T.GroundPressurePa(), K, S.BekkerN);
    const FContactGeometry G =
        ContactGeometry(T.RadiusM, T.WidthM, RearStaticLoadN, Lf, FlexibleDeflectionM(T.RadiusM, Lf), Zj);
    const double E = LugEmbedding(G.PressurePa, T, K, S.BekkerN);
    const double Hsoil = GrouserSoilCapacityN(S, G.ContactAreaM2, G.PressurePa, E * T.LugHeightM / T.WidthM);
    const double Hint = InterfaceCapacityN(S, G.ContactAreaM2, RearStaticLoadN);
    const double H = ShearCapacityN(Hsoil, Hint, InterfaceShare(T.LugAreaRatio, E, S.UndrainedShare));
    EXPECT_NEAR(H / 1e3, 15.6, Printed(1));
    EXPECT_NEAR(H / RearStaticLoadN, 0.91, Printed(2));
}

TEST(TyreOnSoilLaws, TyreSinkageModesAndTheContactAtASinkage)
{
    const FSoilState S = F21Soil();
    const FTyreParams T = FTyreParams::MaxxumRear();
    // Worked Example through TyreSinkage and TyreContactAtSinkage (TyreOnSoil's two halves): flexible, z_s = z_j
    // 1.08 cm, l_f 0.263 m, delta 0.96 cm; l 0.323 m, R_c 377 N, H 15.6 kN.
    const FTyreSinkage Z = TyreSinkage(S, T, RearStaticLoadN, 0.0, 0.35);
    EXPECT_EQ(Z.Mode, ETyreMode::Flexible);
    EXPECT_NEAR(Z.SinkageNoSlipM * 100.0, 1.08, Printed(2));
    EXPECT_DOUBLE_EQ(Z.SlipSinkageM, Z.SinkageNoSlipM);
    EXPECT_NEAR(Z.FlatLengthM, 0.263, Printed(3));
    EXPECT_NEAR(Z.DeflectionM * 100.0, 0.96, Printed(2));
    FTyreContact C;
    TyreContactAtSinkage(S, T, RearStaticLoadN, 0.0, Z, C);
    EXPECT_NEAR(C.ContactLengthM, 0.323, Printed(3));
    EXPECT_NEAR(C.CompactionResistanceN, 377, Printed(0));
    EXPECT_NEAR(C.ShearCapacityN / 1e3, 15.6, Printed(1));
    // Slip: z_j = z (1 + s~) / (1 - 0.5 s~): 1.2 / 0.9 at s~ 0.2; z_max acting on both z_s and z_j.
    EXPECT_NEAR(TyreSinkage(S, T, RearStaticLoadN, 0.2, 0.35).SlipSinkageM, Z.SinkageM * 1.2 / 0.9, 1e-15);
    const FTyreSinkage Capped = TyreSinkage(S, T, RearStaticLoadN, 0.2, 0.005);
    EXPECT_DOUBLE_EQ(Capped.SinkageNoSlipM, 0.005);
    EXPECT_DOUBLE_EQ(Capped.SlipSinkageM, 0.005);
    // Clarification 12: inflation 0 is the rigid mode: z = z_0, l_f = 0, delta = 0.
    FTyreParams Rigid = T;
    Rigid.InflationPa = 0.0;
    const FTyreSinkage R = TyreSinkage(S, Rigid, RearStaticLoadN, 0.0, 0.35);
    EXPECT_EQ(R.Mode, ETyreMode::Rigid);
    EXPECT_DOUBLE_EQ(R.SinkageM, BekkerRigidSinkageM(RearStaticLoadN, S.BekkerKc, S.BekkerKphi, S.BekkerN, T.WidthM,
                                                     T.RadiusM));
    EXPECT_DOUBLE_EQ(R.FlatLengthM, 0.0);
    EXPECT_DOUBLE_EQ(R.DeflectionM, 0.0);
    // p_g >= p_gcr: rigid as well (the mode condition of the spec's table); no load: no contact.
    FTyreParams Hard = T;
    Hard.InflationPa = 400e3; // p_g 420 kPa > p_gcr 186 kPa
    EXPECT_EQ(TyreSinkage(S, Hard, RearStaticLoadN, 0.0, 0.35).Mode, ETyreMode::Rigid);
    EXPECT_EQ(TyreSinkage(S, T, 0.0, 0.0, 0.35).Mode, ETyreMode::None);
}

TEST(SoilLaws, ShearStrengthIsTheRepresentativePairAtOneHundredKilopascals)
{
    // tau(sigma) = (1 - f_u) tau_d + f_u min(tau_d, c_u + sigma tan 4 deg) (spec, "Undrained Strength of Wet Fines"),
    // and the representative pair (c, phi) is defined so that c + 100 kPa tan phi = tau(100 kPa).
    // Worked Example (F21): c 16.2 kPa, phi 33.0 deg: tau(100 kPa) = 16.2 + 100 tan 33 = 81.14 kPa; the printed digits
    // allow 0.05 kPa + 100 kPa x 0.05 deg / cos^2 33 = 0.16 kPa.
    const double Tol33 = 0.05 + 100.0 * DegToRad(0.05) / std::pow(std::cos(DegToRad(33.0)), 2.0);
    EXPECT_NEAR(SoilShearStrengthPa(F21Soil(), 100e3) / 1e3, 16.2 + 100.0 * std::tan(DegToRad(33.0)), Tol33);
    // Example States, silt loam at S_e 1.0 (f_u > 0, the undrained part acts): c 7.6 kPa, phi 23.0 deg.
    const FSoilState Wet = FirmAtSe("silt_loam", 1.0);
    ASSERT_GT(Wet.UndrainedShare, 0.0);
    const double Tol23 = 0.05 + 100.0 * DegToRad(0.05) / std::pow(std::cos(DegToRad(23.0)), 2.0);
    EXPECT_NEAR(SoilShearStrengthPa(Wet, 100e3) / 1e3, 7.6 + 100.0 * std::tan(DegToRad(23.0)), Tol23);
    // The equation written out at the wet state, at 300 kPa (where the undrained minimum acts).
    const double TauD = Wet.CohesionWithSuctionPa + 300e3 * std::tan(DegToRad(Wet.DrainedFrictionDeg));
    const double TauU = Wet.UndrainedStrengthPa + 300e3 * std::tan(DegToRad(4.0));
    const double Fu = Wet.UndrainedShare;
    EXPECT_NEAR(SoilShearStrengthPa(Wet, 300e3), (1.0 - Fu) * TauD + Fu * std::min(TauD, TauU), 1e-6);
    // No plasticity (sand): f_u = 0, tau = c_d + sigma tan phi'.
    const FSoilState Sand = FirmAtSe("sand", 1.0);
    EXPECT_NEAR(SoilShearStrengthPa(Sand, 50e3),
                Sand.CohesionWithSuctionPa + 50e3 * std::tan(DegToRad(Sand.DrainedFrictionDeg)), 1e-6);
}

TEST(SoilLaws, ThetaAtSaturationGivesTheExampleStatesWaterContents)
{
    // theta = theta_r + S_e (theta_s(rho) - theta_r), the inverse of S_e (spec, "Water Content and Suction"). Example
    // States, silt loam at 1.45 Mg/m^3: 0.140, 0.249, 0.358, 0.430 at S_e 0.2, 0.5, 0.8, 1.0.
    const FSoilClass& C = Class("silt_loam");
    const double Se[] = {0.2, 0.5, 0.8, 1.0}, Theta[] = {0.140, 0.249, 0.358, 0.430};
    for (int I = 0; I < 4; ++I)
        EXPECT_NEAR(ThetaAtSaturation(C, Se[I], 1450.0), Theta[I], Printed(3)) << Se[I];
    // theta_s(rho) acting: at 1.75 Mg/m^3, 0.95 (1 - 1.75 / 2.65) = 0.32264 < 0.45.
    EXPECT_NEAR(ThetaAtSaturation(C, 1.0, 1750.0), 0.95 * (1.0 - 1.75 / 2.65), 1e-12);
    EXPECT_NEAR(SoilStateAt(C, ThetaAtSaturation(C, 0.37, 1300.0), 1300.0).EffectiveSaturation, 0.37, 1e-12);
}

TEST(SoilLaws, ConeIndexWaterTermAndShapeExponent)
{
    // CI_d = CI_ref (rho / rho_f)^3 [(C_2 + (w_ref - C_3)^2) / (C_2 + (w - C_3)^2)]^q,
    // w_ref = (theta_r + 0.6 (theta_s(rho_f) - theta_r)) / rho_f (spec, "Cone Index"), with the spec's table values.
    auto Expected = [](double CiRef, double ThetaR, double ThetaS, double RhoF, double C2, double C3, double Q,
                       double W) {
        const double ThetaSF = std::max(ThetaR + 0.02, std::min(ThetaS, 0.95 * (1.0 - RhoF / 2.65)));
        const double WRef = (ThetaR + 0.6 * (ThetaSF - ThetaR)) / RhoF;
        return CiRef * std::pow((C2 + (WRef - C3) * (WRef - C3)) / (C2 + (W - C3) * (W - C3)), Q);
    };
    // Loam (q 1.5, C_3 0) at w 0.25: 0.641 MPa; sandy loam (q 1, C_3 0.03) at w 0.10: 2.30 MPa.
    EXPECT_NEAR(AyersPerumpralConeIndexPa(Class("loam"), 1450.0, 0.25),
                Expected(1.2e6, 0.078, 0.43, 1.45, 0.004, 0.0, 1.5, 0.25), 1e-6 * 1.2e6);
    EXPECT_NEAR(AyersPerumpralConeIndexPa(Class("sandy_loam"), 1520.0, 0.10),
                Expected(1.0e6, 0.065, 0.41, 1.52, 0.008, 0.03, 1.0, 0.10), 1e-6 * 1.0e6);
    // The curve peaks at w = C_3 (0.03 for sandy loam).
    EXPECT_GT(AyersPerumpralConeIndexPa(Class("sandy_loam"), 1520.0, 0.03),
              AyersPerumpralConeIndexPa(Class("sandy_loam"), 1520.0, 0.01));
}

TEST(SoilState, FloorsAndCapsWhereTheyAct)
{
    // Spec, "Water Content and Suction": psi = min(1.5 MPa, van Genuchten), sigma_s = min(150 kPa, S_e psi). Clay at
    // S_e 0.2 (n_vg 1.09: the curve is far above 1.5 MPa): psi = 1.5 MPa, S_e psi = 300 kPa, so sigma_s = 150 kPa.
    const FSoilState Clay = FirmAtSe("clay", 0.2);
    ASSERT_GT(VanGenuchtenSuctionPa(Clay.EffectiveSaturation, 0.8, 1.09), 1.5e6);
    EXPECT_DOUBLE_EQ(Clay.SuctionPa, 1.5e6);
    EXPECT_DOUBLE_EQ(Clay.SuctionStressPa, 150e3);
    // At S_e 0.001 (theta_r): psi capped, sigma_s = 0.001 x 1.5 MPa = 1.5 kPa (the cap of psi acting, not sigma_s's).
    const FSoilState Driest = SoilStateAt(Class("clay"), 0.068, Class("clay").FirmDensityKgM3);
    EXPECT_DOUBLE_EQ(Driest.EffectiveSaturation, 0.001);
    EXPECT_NEAR(Driest.SuctionStressPa, 1.5e3, 1e-9);
    // Spec, "Cone Index": CI = clamp((1 - f_u) CI_d + f_u min(CI_d, 15 c_u), 20 kPa, 6 MPa). Saturated clay at its
    // loosest (0.7 rho_l): the blend written out is below 20 kPa, so CI is 20 kPa. (6 MPa acts in the Example States.)
    const FSoilClass& C = Class("clay");
    const FSoilState Mush = SoilStateAt(C, 0.38, 500.0);
    const double CiD = AyersPerumpralConeIndexPa(C, Mush.DensityKgM3, Mush.GravimetricWater);
    const double Blend = (1.0 - Mush.UndrainedShare) * CiD + Mush.UndrainedShare * std::min(CiD, 15.0 * Mush.UndrainedStrengthPa);
    ASSERT_LT(Blend, 20e3);
    EXPECT_DOUBLE_EQ(Mush.ConeIndexPa, 20e3);
    // Spec, "Density Position": phi' >= phi_l - 3 deg and c' >= 0. A class of this test (silt loam with phi_f 41 deg
    // and c'_f 8 kPa) at P = -0.5: phi' = 29 - 0.5 x 12 = 23 -> 26 deg; c' = 2500 - 0.5 x 5500 < 0 -> 0.
    FSoilClass Steep = Class("silt_loam");
    Steep.FirmFrictionDeg = 41.0;
    Steep.FirmCohesionPa = 8000.0;
    const FSoilState Loosest = SoilStateAt(Steep, 0.25, 0.7 * Steep.LooseDensityKgM3);
    EXPECT_DOUBLE_EQ(Loosest.DensityPosition, -0.5);
    EXPECT_NEAR(Loosest.DrainedFrictionDeg, 26.0, 1e-12);
    EXPECT_DOUBLE_EQ(Loosest.DrainedCohesionPa, 0.0);
}
