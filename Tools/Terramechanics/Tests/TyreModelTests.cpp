// Tests of the tyre functions of AcresSoilModel (TyreDeflection, TyreOnSoil, HardSurfaceFriction, BrixiusTraction)
// and the force laws of AcresVehicleModel, against the spec's Worked Example and named tests.
#include "AcresConfig.h"
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"
#include "TestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace Acres;

namespace
{
double Printed(int Decimals) { return 0.5 * std::pow(10.0, -Decimals) + 1e-12; }

const FSoilClass& Class(const char* Id) { return *FindSoilClass(Id); }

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

// ---- Tyre on hard ground -------------------------------------------------------------------------------------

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

// ---- Worked Example ------------------------------------------------------------------------------------------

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

// ---- Named tests of the spec -----------------------------------------------------------------------------------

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

// ---- Hard surfaces ---------------------------------------------------------------------------------------------

TEST(HardSurface, FrictionTable)
{
    // Spec, "Hard Surfaces": the shipped templates' dry friction, wet-to-dry ratio and rolling coefficient, and the
    // wet friction HardSurfaceFriction gives at xi = 1, against the table at its printed digits.
    const FConfigResult Loaded = LoadVehicleConfig(Tests::RepoPath("Content/Simulation/tractor.json"));
    ASSERT_TRUE(Loaded.Config.has_value()) << Loaded.ErrorText();
    struct FRow { const char* Name; double Dry, Ratio, Wet, Rolling; };
    const FRow Rows[] = {{"asphalt", 0.90, 0.706, 0.635, 0.015},
                         {"concrete", 0.85, 0.941, 0.800, 0.012},
                         {"gravel", 0.65, 0.85, 0.553, 0.035}};
    for (const FRow& R : Rows)
    {
        const FSurfaceTemplate* T = Loaded.Config->FindSurface(R.Name);
        ASSERT_NE(T, nullptr) << R.Name;
        EXPECT_NEAR(T->Friction, R.Dry, Printed(2)) << R.Name;
        EXPECT_NEAR(T->WetToDryRatio, R.Ratio, Printed(R.Ratio == 0.85 ? 2 : 3)) << R.Name;
        EXPECT_NEAR(T->Rolling, R.Rolling, Printed(3)) << R.Name;
        EXPECT_DOUBLE_EQ(HardSurfaceFriction(T->Friction, T->WetToDryRatio, 0.0), T->Friction) << R.Name;
        EXPECT_NEAR(HardSurfaceFriction(T->Friction, T->WetToDryRatio, 1.0), R.Wet, Printed(3)) << R.Name;
        // xi is clamped to 0 .. 1.
        EXPECT_DOUBLE_EQ(HardSurfaceFriction(T->Friction, T->WetToDryRatio, 5.0),
                         HardSurfaceFriction(T->Friction, T->WetToDryRatio, 1.0))
            << R.Name;
    }
    // The legacy model's wet factor 1 - 0.35 xi (spec, "Hard Surfaces").
    EXPECT_NEAR(LegacyHardWetFactor(1.0), 0.65, 1e-15);
    EXPECT_NEAR(LegacyHardWetFactor(0.5), 0.825, 1e-15);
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

// ---- Longitudinal and lateral laws ------------------------------------------------------------------------------

TEST(ShearDisplacement, SettlesToSlipTimesRelaxationLength)
{
    for (double S : {-0.3, -0.05, 0.02, 0.1, 0.4})
    {
        const double Vx = 3.0, Tread = S >= 0 ? Vx / (1.0 - S) : Vx * (1.0 + S);
        const double Hr = 0.16;
        double J = 0.0;
        for (int I = 0; I < 5000; ++I)
            J = ShearDisplacement(J, Tread, Vx, Hr, DefaultStepS);
        EXPECT_NEAR(J / Hr, Slip(Tread, Vx), 1e-12) << S;
    }
    // The clamp: |s_t| <= 1 (clarification 13).
    EXPECT_DOUBLE_EQ(ShearDisplacement(0.5, 0.0, 0.0, 0.1, 1.0), 0.1);   // 0.5 / 3 -> h_r
    EXPECT_DOUBLE_EQ(ShearDisplacement(-0.5, 0.0, 0.0, 0.1, 1.0), -0.1);
    EXPECT_NEAR(ShearDisplacement(0.0, 100.0, 0.0, 0.1, 1.0), 100.0 / 1001.0, 1e-15);
}

TEST(ShearDisplacement, StandingWheelIsASpringWithoutChatter)
{
    // A locked wheel (w = 0) carrying a quarter of a tractor, pushed at 0.1 m/s and left alone: the shear
    // displacement acts as a spring (H / K = 780 kN/m with the wheel's 1746 kg: 3.4 Hz), lightly damped by the
    // relaxation term (zeta = (0.2 / h_r) / (2 omega) = 0.03). The motion decays smoothly; the force never flips
    // sign on two steps running (the 60 Hz chatter of a steady-slip model at standstill).
    const FTyreContact C = TyreOnSoil(F21Soil(), FTyreParams::MaxxumRear(), RearStaticLoadN);
    const double Mass = RearStaticLoadN / GravityMS2, Dt = DefaultStepS;
    double V = 0.1, J = 0.0, LastF = 0.0, Peak = 0.0;
    int Flips = 0, Chatter = 0;
    bool bLastFlip = false;
    for (int I = 0; I < 1200; ++I)
    {
        J = ShearDisplacement(J, 0.0, V, C.RelaxationLengthM, Dt);
        FTyreForceInput In{EContactLaw::Soil, C.ShearCapacityN, J / C.RelaxationLengthM, C.ContactLengthM,
                           C.ShearModulusM, DefaultHardSlipStiffness, C.ShearCapacityN};
        const double F = TyreForce(In);
        ASSERT_TRUE(std::isfinite(F));
        const bool bFlip = I > 0 && F * LastF < 0.0;
        Flips += bFlip;
        Chatter += bFlip && bLastFlip;
        bLastFlip = bFlip;
        if (I > 600)
            Peak = std::max(Peak, std::abs(V));
        LastF = F;
        V += F / Mass * Dt;
    }
    EXPECT_EQ(Chatter, 0);
    EXPECT_NEAR(Flips, 2 * 3.4 * 10.0, 8.0); // two sign changes per period of the 3.4 Hz mode, over 10 s
    EXPECT_LT(Peak, 0.01);                   // decayed to a tenth after 5 s
    // At rest with no slip speed the state stays exactly zero: no vibration.
    EXPECT_DOUBLE_EQ(ShearDisplacement(0.0, 0.0, 0.0, 0.16, Dt), 0.0);
}

TEST(Resistance, EffectiveResistanceNeverReversesInOneStep)
{
    const double N0 = RearStaticLoadN, Dt = DefaultStepS, Mass = N0 / GravityMS2;
    for (double Vx : {-3.0, -0.2, -0.01, -1e-6, 0.0, 1e-6, 0.003, 0.05, 0.5, 4.0})
        for (double R : {0.0, 100.0, 1398.0, 5e4, 1e7})
        {
            const double Reff = EffectiveResistance(R, Vx, N0, Dt);
            ASSERT_TRUE(std::isfinite(Reff));
            const double VNext = Vx - Reff / Mass * Dt; // resistance alone on the wheel's share of the mass
            EXPECT_GE(VNext * Vx, -1e-15) << Vx << " " << R;
            EXPECT_LE(std::abs(Reff), R + 1e-12);
        }
    EXPECT_DOUBLE_EQ(EffectiveResistance(1000.0, 0.0, N0, Dt), 0.0);
    EXPECT_NEAR(EffectiveResistance(1000.0, 2.0, N0, Dt), 1000.0 * std::tanh(20.0), 1e-9);
}

TEST(Lateral, TargetRelaxationAndFrictionCircle)
{
    EXPECT_NEAR(SlipAngle(0.2, 0.0), std::atan(1.0), 1e-15); // speed floor 0.2 m/s
    EXPECT_DOUBLE_EQ(LateralForceTarget(5.0, 10000.0, 0.01, 9000.0), -500.0);
    EXPECT_DOUBLE_EQ(LateralForceTarget(5.0, 10000.0, 1.0, 9000.0), -9000.0); // clamped by mu N
    const double Fy = RelaxLateralForce(0.0, -500.0, 5.0, 0.6, DefaultStepS);
    EXPECT_NEAR(Fy, -500.0 * (1.0 - std::exp(-DefaultStepS * 5.0 / 0.6)), 1e-9);
    EXPECT_DOUBLE_EQ(FrictionCircleLimit(5.0, 3.0), 4.0);
    EXPECT_DOUBLE_EQ(FrictionCircleLimit(5.0, 6.0), 0.0); // lateral priority
    EXPECT_DOUBLE_EQ(LagSlip(0.0, 0.5, 0.3, 0.0, 1e9), 0.5);
    EXPECT_DOUBLE_EQ(LagSlip(0.0, -2.0, 0.3, 1.0, 1e9), 0.9);
    // T_s = max(0.1, l) / max(0.3, |v_x|): one contact length of travel.
    EXPECT_NEAR(LagSlip(0.0, 0.2, 0.3, 3.0, 0.1), 0.2 * (1.0 - std::exp(-1.0)), 1e-12);
}

TEST(WaterDragLaw, QuadraticDragOnTheWetFace)
{
    const FVec2 F = WaterDrag({2.0, 0.0}, 0.65, 0.9051, 0.12, 1.1);
    EXPECT_NEAR(F.X, -0.5 * 1000.0 * 1.1 * 0.65 * 0.12 * 4.0, 1e-9);
    EXPECT_DOUBLE_EQ(F.Y, 0.0);
    EXPECT_NEAR(WaterDrag({0.0, -1.0}, 0.65, 0.5, 5.0, 1.1).Y, 0.5 * 1000.0 * 1.1 * 0.65 * 1.0, 1e-9); // h_w <= 2 r
    EXPECT_DOUBLE_EQ(WaterDrag({3.0, 1.0}, 0.65, 0.9, 0.0, 1.1).X, 0.0);
}

// ---- Legacy soil -------------------------------------------------------------------------------------------------

TEST(LegacySoil, FixedFootprintAndRollingCoefficient)
{
    const FLegacySoilParams P; // the defaults of the block soil
    const double R = 0.9051, B = 0.65, N = RearStaticLoadN;
    const FLegacyContact C = SoilContact(P, 0.245, N, R, B, 0.0, 0.35);
    const double Delta = 0.5 * 0.2 * R;
    EXPECT_DOUBLE_EQ(C.DeflectionM, Delta);
    EXPECT_NEAR(C.ContactLengthM, 2.0 * std::sqrt(2 * R * Delta - Delta * Delta), 1e-12);
    EXPECT_NEAR(C.EffectiveSaturation, 0.5, 1e-12);
    const double K = (20000.0 / B + 2e6) * (1.0 + (0.4 - 1.0) * 0.5);
    EXPECT_NEAR(C.BekkerKPaM, K, 1e-6);
    EXPECT_NEAR(C.SinkageM, std::pow(C.PressurePa / K, 1.0 / 1.1), 1e-12);
    EXPECT_NEAR(C.RollingCoefficient, 0.01 + B * K * std::pow(C.SinkageM, 2.1) / (2.1 * N), 1e-12);
    // The suction is capped at psi_cap; a rut as deep as the sinkage removes the soil part.
    EXPECT_LE(SoilContact(P, 0.07, N, R, B, 0.0, 0.35).SuctionPa, 100000.0);
    EXPECT_DOUBLE_EQ(SoilContact(P, 0.245, N, R, B, 1.0, 0.35).RollingCoefficient, 0.01);
    // Steady-slip Janosi force.
    EXPECT_NEAR(Longitudinal(C, 0.1, 0.025), C.ShearCapacityN * (1 - std::exp(-0.1 * C.ContactLengthM / 0.05)), 1e-9);
}

// ---- Invariants and bad input ------------------------------------------------------------------------------------

TEST(TyreInvariants, FiniteOverLoadsSpeedsAndSoils)
{
    const FTyreParams Tyres[] = {FTyreParams::MaxxumFront(), FTyreParams::MaxxumRear()};
    int Checked = 0;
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
                                ++Checked;
                            }
            }
    EXPECT_EQ(Checked, 7 * 4 * 3 * 2 * 6 * 3 * 3);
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
