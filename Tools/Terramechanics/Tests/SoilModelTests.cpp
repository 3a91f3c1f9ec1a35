// Tests of AcresSoilModel: the soil library and SoilStateAt against the spec's tables.
// Tolerances follow the printed digits: half a unit of the last printed digit.
#include "AcresFileIO.h"
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "SoilLibraryFile.h"
#include "TestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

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
    int Checked = 0;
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
                    ++Checked;
                }
                EXPECT_TRUE(bPastPeak) << C.Id; // the monotone range is never empty
            }
        }
    }
    EXPECT_EQ(Checked, 7 * 13 * 2 * 41);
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
}

// ---- The soil library copy ------------------------------------------------------------------------------------

TEST(SoilLibraryCopy, ShippedCopyAgreesWithSourceTable)
{
    std::string Error;
    const std::string Path = Tests::RepoPath("Content/Simulation/soil_library.json");
    const auto Text = ReadWholeFile(Path, Error);
    ASSERT_TRUE(Text.has_value()) << Error;
    const auto Diffs = Tools::CompareSoilLibrary(*Text, "soil_library.json");
    for (const std::string& D : Diffs)
        ADD_FAILURE() << D << "\n(re-export: Tools/Terramechanics/physics_tests --export-soils " << Path << ")";
}

TEST(SoilLibraryCopy, ComparisonFindsAChangedValue)
{
    nlohmann::json J = Tools::SoilLibraryJson();
    EXPECT_TRUE(Tools::CompareSoilLibrary(J.dump(), "x.json").empty());
    J["classes"][4]["bekker_kc"] = 21000.0;
    J["classes"][0].erase("vg_n");
    const auto Diffs = Tools::CompareSoilLibrary(J.dump(), "x.json");
    ASSERT_EQ(Diffs.size(), 2u);
    EXPECT_NE(Diffs[0].find("classes[0].vg_n: missing"), std::string::npos) << Diffs[0];
    EXPECT_NE(Diffs[1].find("classes[4].bekker_kc = 21000"), std::string::npos) << Diffs[1];
    EXPECT_EQ(Tools::CompareSoilLibrary("{ not json", "x.json").size(), 1u);
}

TEST(SoilLibraryCopy, HasEveryKeyOfASoilClass)
{
    const nlohmann::json J = Tools::SoilClassJson(Class("silt_loam"));
    for (const char* Key :
         {"id", "sand_pct", "clay_pct", "theta_residual", "theta_saturated", "vg_alpha_per_m", "vg_n", "loose_density",
          "firm_density", "max_density", "liquid_limit", "plastic_limit", "loose_cohesion_pa", "firm_cohesion_pa",
          "loose_friction_deg", "firm_friction_deg", "bekker_n", "bekker_kc", "bekker_kphi", "reference_density",
          "reference_saturation", "loose_janosi_m", "firm_janosi_m", "rubber_friction_dry", "rubber_friction_wet",
          "rubber_adhesion_pa", "metal_friction_dry_deg", "metal_friction_wet_deg", "metal_adhesion_pa",
          "cone_index_pa", "cone_width", "cone_peak", "cone_density_exponent", "bulldozing_share", "structure_factor",
          "conductivity_mm_h", "field_capacity_theta", "wilting_theta", "states"})
        EXPECT_TRUE(J.contains(Key)) << Key;
    // The default column of the spec's key table.
    EXPECT_EQ(J["bekker_kc"], 20000.0);
    EXPECT_EQ(J["bekker_kphi"], 4000000.0);
    EXPECT_EQ(J["conductivity_mm_h"], 6.5);
    EXPECT_EQ(J["loose_density"], 1.15);
    EXPECT_NEAR(J["field_capacity_theta"].get<double>(), 0.2301, Printed(4));
    ASSERT_EQ(J["states"].size(), 4u);
    EXPECT_NEAR(J["states"][1]["se"].get<double>(), 0.5, 1e-12);
}
