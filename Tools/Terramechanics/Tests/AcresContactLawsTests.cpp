// Tests of AcresContactLaws: the XAndSlope forms (each value is its law's, bit for bit, and each slope is the law's
// derivative, by central differences where the law is smooth), and the force laws: shear displacement, effective
// resistance, lateral force and friction circle, water drag, the legacy soil contact.
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"
#include "TestSupport.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <limits>
#include <random>

using namespace Acres;

namespace
{
FSoilState F21Soil()
{
    const FSoilClass& C = *FindSoilClass("silt_loam");
    return SoilStateAt(C, 0.2242, C.FirmDensityKgM3); // clarification 7
}

constexpr double RearStaticLoadN = 17120.0; // spec, "Worked Example"

bool SameBits(double A, double B) { return std::memcmp(&A, &B, sizeof A) == 0; }

// The central difference of F at X with a step H, against the slope S: within 1e-5 of the larger of |S| and 1,
// plus the rounding of the difference itself, a few eps |F| / H (2e-5 for a force of 20 kN at H = 1e-7); its
// truncation, ~H^2 times the third derivative, is far below both.
template <typename TFunction>
void ExpectSlope(const TFunction& F, double X, double H, double S, const char* What, int I)
{
    const double Fp = F(X + H), Fm = F(X - H);
    const double Fd = (Fp - Fm) / (2.0 * H);
    const double Rounding = 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(Fp), std::abs(Fm)) / H;
    EXPECT_NEAR(Fd, S, 1e-5 * std::max({1.0, std::abs(S), std::abs(Fd)}) + Rounding) << What << " " << I << " at " << X;
}
} // namespace

TEST(VehicleModel, AndSlopeFormsAreTheLaws)
{
    std::mt19937_64 Rng(11);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    int Smooth = 0;
    for (int I = 0; I < 20000; ++I)
    {
        // ShearDisplacement: j, w r, v_x, h_r, dt; the slope in w for a radius R.
        const double J = (U(Rng) - 0.5) * 0.2, Vx = (U(Rng) - 0.3) * 6.0, Hr = 0.05 + 0.4 * U(Rng);
        const double R = 0.5 + 0.5 * U(Rng), Speed = Vx / R * (0.5 + U(Rng)), Dt = DefaultStepS * (0.5 + U(Rng));
        const FValueSlope Jp = ShearDisplacementAndSlope(J, Speed * R, Vx, Hr, Dt, R);
        ASSERT_TRUE(SameBits(Jp.Value, ShearDisplacement(J, Speed * R, Vx, Hr, Dt))) << I;
        // Slip: the steady slip of the legacy model.
        const FValueSlope S = SlipAndSlope(Speed * R, Vx, R);
        ASSERT_TRUE(SameBits(S.Value, Slip(Speed * R, Vx))) << I;
        // Janosi-Hanamoto and the hard surface, alone and in TyreForce with its clamp.
        const double H = 2e4 * U(Rng), St = (U(Rng) - 0.5) * 2.0, L = 0.1 + 0.6 * U(Rng), K = 0.01 + 0.03 * U(Rng);
        const FValueSlope Fj = JanosiForceAndSlope(H, St, L, K);
        ASSERT_TRUE(SameBits(Fj.Value, JanosiForce(H, St, L, K))) << I;
        const double Mu = 0.2 + U(Rng), N = 3e4 * U(Rng), Ks = 2.0 + 10.0 * U(Rng);
        const FValueSlope Fh = HardSurfaceForceAtGripAndSlope(Mu * N, St, Ks);
        ASSERT_TRUE(SameBits(Fh.Value, HardSurfaceForce(Mu, N, St, Ks))) << I;
        for (EContactLaw Law : {EContactLaw::Soil, EContactLaw::Hard})
        {
            const FTyreForceInput In{Law, Law == EContactLaw::Soil ? H : Mu * N, St, L, K, Ks, 3e4 * U(Rng)};
            ASSERT_TRUE(SameBits(TyreForceAndSlope(In).Value, TyreForce(In))) << I;
        }
        // The slopes, away from the kinks (the clamps at +-h_r, the max() of the rates, s_t = 0).
        const double Tread = Speed * R;
        const bool bKinkFree = std::abs(std::abs(Tread) - std::max(std::abs(Vx), SlipSpeedFloorMS)) > 1e-3 &&
                               std::abs(Jp.Value) < 0.99 * Hr && std::abs(St) > 1e-3;
        if (!bKinkFree)
            continue;
        ++Smooth;
        const double Dw = 1e-6 * std::max(1.0, std::abs(Speed));
        ExpectSlope([&](double W) { return ShearDisplacement(J, W * R, Vx, Hr, Dt); }, Speed, Dw, Jp.Slope, "j+", I);
        if (std::abs(std::abs(Tread) - std::max(std::abs(Vx), SlipSpeedFloorMS)) > 1e-3)
            ExpectSlope([&](double W) { return Slip(W * R, Vx); }, Speed, Dw, S.Slope, "slip", I);
        ExpectSlope([&](double X) { return JanosiForce(H, X, L, K); }, St, 1e-7, Fj.Slope, "Janosi", I);
        ExpectSlope([&](double X) { return HardSurfaceForce(Mu, N, X, Ks); }, St, 1e-7, Fh.Slope, "hard", I);
    }
    EXPECT_GT(Smooth, 5000); // the slopes were checked on many points
}

// ---- Force laws: shear displacement, resistance, lateral force, water drag, the legacy soil contact -----------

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

// Issue 25: each law at a value worked out by hand (the digits below), its floors where they act.
TEST(LawValues, ShearDisplacementJanosiHardAndTyreForceAtHandValues)
{
    // j+ = (j + dt (w r - v)) / (1 + dt max(|w r|, |v|, 0.2) / h_r): 0.01 x 0.1 / (1 + 0.01 x 1.1 / 0.2) = 9.4787e-4.
    EXPECT_NEAR(ShearDisplacement(0.0, 1.1, 1.0, 0.2, 0.01), 9.4787e-4, 1e-8);
    // The speed floor acts at w r = 0.05, v = 0: 0.0005 / (1 + 0.01 x 0.2 / 0.2) = 4.9505e-4 (4.9875e-4 without).
    EXPECT_NEAR(ShearDisplacement(0.0, 0.05, 0.0, 0.2, 0.01), 4.9505e-4, 1e-8);
    // The h_r floor of 0.05 m acts at h_r = 0.01 m: 0.1 x 10 / (1 + 0.1 x 10 / 0.05) = 1/21 = 0.047619 m (without
    // it 1/101, clamped to 0.01 m); and the clamp holds j+ at +-h_r.
    EXPECT_NEAR(ShearDisplacement(0.0, 10.0, 0.0, 0.01, 0.1), 0.047619, 5e-7);
    EXPECT_NEAR(ShearDisplacement(0.0, -10.0, 0.0, 0.01, 0.1), -0.047619, 5e-7);
    EXPECT_DOUBLE_EQ(ShearDisplacement(0.05, 10.0, 0.0, 0.01, 0.1), 0.05);
    // Janosi-Hanamoto: 10 kN (1 - e^-2) = 8646.6 N at s_t = 0.2, l = 0.4 m, K = 0.02 m; slope 10 kN x 10 e^-2.
    EXPECT_NEAR(JanosiForce(1e4, 0.2, 0.4, 0.02), 8646.6, 0.05);
    EXPECT_NEAR(JanosiForce(1e4, -0.2, 0.4, 0.02), -8646.6, 0.05);
    EXPECT_NEAR(JanosiForceAndSlope(1e4, 0.2, 0.4, 0.02).Slope, 13533.5, 0.05);
    // Hard surface: 5 kN tanh(0.9) = 3581.5 N; slope 5 kN x 9 (1 - tanh^2 0.9) = 21911.3.
    EXPECT_NEAR(HardSurfaceForceAtGrip(5000.0, 0.1, 9.0), 3581.5, 0.05);
    EXPECT_NEAR(HardSurfaceForceAtGripAndSlope(5000.0, 0.1, 9.0).Slope, 21911.3, 0.05);
    EXPECT_NEAR(HardSurfaceForce(0.5, 10000.0, 0.1, 9.0), 3581.5, 0.05);
    // TyreForce: the law, then the friction circle; its slope is 0 where the circle holds it.
    const FTyreForceInput Soil{EContactLaw::Soil, 1e4, 0.2, 0.4, 0.02, 9.0, 1e5};
    EXPECT_NEAR(TyreForce(Soil), 8646.6, 0.05);
    FTyreForceInput Held = Soil;
    Held.LimitN = 3000.0;
    EXPECT_DOUBLE_EQ(TyreForce(Held), 3000.0);
    EXPECT_DOUBLE_EQ(TyreForceAndSlope(Held).Slope, 0.0);
    Held.SlipT = -0.2;
    EXPECT_DOUBLE_EQ(TyreForce(Held), -3000.0);
    const FTyreForceInput Hard{EContactLaw::Hard, 5000.0, 0.1, 0.4, 0.02, 9.0, 1e5};
    EXPECT_NEAR(TyreForce(Hard), 3581.5, 0.05);
}

TEST(LawValues, ResistanceLagAndLateralRelaxationWithTheirFloorsActing)
{
    // R_eff = R tanh(v / 0.1): 1000 N tanh(0.5) = 462.12 N at 0.05 m/s (761.59 N with a 0.05 m/s smoothing).
    EXPECT_NEAR(EffectiveResistance(1000.0, 0.05, 1e6, 0.01), 462.12, 0.005);
    EXPECT_NEAR(EffectiveResistance(1000.0, -0.05, 1e6, 0.01), -462.12, 0.005);
    // The limit N_0 |v| / (g dt) acts for a light wheel: 100 N x 0.05 / (9.80665 x 0.01) = 50.986 N.
    EXPECT_NEAR(EffectiveResistance(1000.0, 0.05, 100.0, 0.01), 50.986, 0.0005);
    // The slip lag at standstill: T_s = 0.6 / max(0.3, 0) = 2 s; 0.5 (1 - e^-0.005) = 2.4938e-3 (8.33e-4 with a
    // 0.1 m/s floor).
    EXPECT_NEAR(LagSlip(0.0, 0.5, 0.6, 0.0, 0.01), 2.4938e-3, 1e-7);
    // The contact-length floor 0.1 m: T_s = 0.1 / 0.3 s at l = 0.05 m: 0.5 (1 - e^-0.03) = 0.014777.
    EXPECT_NEAR(LagSlip(0.0, 0.5, 0.05, 0.0, 0.01), 0.014777, 1e-6);
    // Lateral relaxation at standstill: the speed floor 0.2 m/s still relaxes it: 1000 N (1 - e^-0.004) = 3.9920 N
    // after 0.01 s with L_r = 0.5 m (0 without the floor).
    EXPECT_NEAR(RelaxLateralForce(0.0, 1000.0, 0.0, 0.5, 0.01), 3.9920, 5e-5);
    EXPECT_NEAR(RelaxLateralForce(0.0, 1000.0, 0.1, 0.5, 0.01), 3.9920, 5e-5);
}

TEST(WaterDragLaw, QuadraticDragOnTheWetFace)
{
    const FVec2 F = WaterDrag({2.0, 0.0}, 0.65, 0.9051, 0.12, 1.1);
    EXPECT_NEAR(F.X, -0.5 * 1000.0 * 1.1 * 0.65 * 0.12 * 4.0, 1e-9);
    EXPECT_DOUBLE_EQ(F.Y, 0.0);
    EXPECT_NEAR(WaterDrag({0.0, -1.0}, 0.65, 0.5, 5.0, 1.1).Y, 0.5 * 1000.0 * 1.1 * 0.65 * 1.0, 1e-9); // h_w <= 2 r
    EXPECT_DOUBLE_EQ(WaterDrag({3.0, 1.0}, 0.65, 0.9, 0.0, 1.1).X, 0.0);
}

TEST(LegacySoil, FixedFootprintAndRollingCoefficient)
{
    const FLegacySoilParams P; // the defaults of the block soil
    const double R = 0.9051, B = 0.65, N = RearStaticLoadN;
    const FLegacyContact C = SoilContact(P, 0.245, N, R, B, 0.0, 0.35);
    // Worked by hand from the spec's legacy equations (not from the code): delta = 0.5 d_r r = 9.051 cm;
    // l = 2 sqrt(2 r delta - delta^2) = 0.7890 m; p = N / (b l) = 33.38 kPa; S_e = (0.245 - 0.06) / 0.37 = 0.5;
    // k = (k_c / b + k_phi)(1 + (q_sat - 1) S_e) = 1.4215e6; z = (p / k)^(1/n) = 3.303 cm;
    // f = 0.01 + b k z^(n+1) / ((n + 1) N) = 0.02993; psi = 13.99 kPa; H = A (c + (p + S_e psi) tan 28 deg) = 12549 N.
    EXPECT_NEAR(C.DeflectionM, 0.09051, 5e-6);
    EXPECT_NEAR(C.ContactLengthM, 0.7890, 5e-5);
    EXPECT_NEAR(C.PressurePa, 33380.0, 5.0);
    EXPECT_NEAR(C.EffectiveSaturation, 0.5, 1e-12);
    EXPECT_NEAR(C.BekkerKPaM, 1.4215e6, 50.0);
    EXPECT_NEAR(C.SinkageM, 0.03303, 5e-6);
    EXPECT_NEAR(C.RollingCoefficient, 0.02993, 5e-6);
    EXPECT_NEAR(C.SuctionPa, 13990.0, 5.0);
    EXPECT_NEAR(C.ShearCapacityN, 12549.0, 0.5);
    // A rut of half the sinkage: the compaction work from z_r to z is the Bekker integral, so the soil part of f
    // falls by z_r^(n+1) / z^(n+1): to 1 - 0.5^2.1 = 0.76674 of it.
    const FLegacyContact Half = SoilContact(P, 0.245, N, R, B, 0.5 * C.SinkageM, 0.35);
    EXPECT_NEAR((Half.RollingCoefficient - 0.01) / (C.RollingCoefficient - 0.01), 0.76674, 5e-6);
    // The sinkage limit acts: z_max = 2 cm holds z there.
    EXPECT_DOUBLE_EQ(SoilContact(P, 0.245, N, R, B, 0.0, 0.02).SinkageM, 0.02);
    // The suction is capped at psi_cap; a rut as deep as the sinkage removes the soil part.
    EXPECT_DOUBLE_EQ(SoilContact(P, 0.07, N, R, B, 0.0, 0.35).SuctionPa, 100000.0); // the cap acts
    EXPECT_DOUBLE_EQ(SoilContact(P, 0.245, N, R, B, 1.0, 0.35).RollingCoefficient, 0.01);
    // Steady-slip Janosi force: 12549 N (1 - exp(-0.1 x 0.7890 / 0.05)) = 9958.9 N.
    EXPECT_NEAR(Longitudinal(C, 0.1, 0.025), 9958.9, 0.5);
}

TEST(LegacySoil, CompactionWorkIsTheSoilModelsBekkerWork)
{
    // Issue 25: one compaction work. W = b k (z^(n+1) - min(z_rut, z)^(n+1)) / (n + 1) (spec, "Motion Resistance"),
    // by hand: b = 0.5 m, k = 1e6 Pa/m, n = 1, z = 4 cm: 0.5 1e6 0.0016 / 2 = 400 N; a 2 cm rut: 0.5 1e6 0.0012 / 2
    // = 300 N; a rut as deep as z or deeper: 0; a negative rut is none.
    EXPECT_NEAR(BekkerCompactionWorkN(0.5, 1e6, 1.0, 0.04, 0.0), 400.0, 1e-9);
    EXPECT_NEAR(BekkerCompactionWorkN(0.5, 1e6, 1.0, 0.04, 0.02), 300.0, 1e-9);
    EXPECT_EQ(BekkerCompactionWorkN(0.5, 1e6, 1.0, 0.04, 0.04), 0.0);
    EXPECT_EQ(BekkerCompactionWorkN(0.5, 1e6, 1.0, 0.04, 0.5), 0.0);
    EXPECT_NEAR(BekkerCompactionWorkN(0.5, 1e6, 1.0, 0.04, -0.01), 400.0, 1e-9);
    // n = 2: b k z^3 / 3 = 0.5 1e6 6.4e-5 / 3 = 10.667 N.
    EXPECT_NEAR(BekkerCompactionWorkN(0.5, 1e6, 2.0, 0.04, 0.0), 10.6667, 5e-5);
    // The legacy rolling coefficient is 0.01 + W / N of the contact's own k and z (spec, "Legacy Soil Model").
    const FLegacySoilParams P;
    const double N = RearStaticLoadN;
    for (const double Rut : {0.0, 0.01, 0.03, 0.2})
    {
        const FLegacyContact C = SoilContact(P, 0.245, N, 0.9051, 0.65, Rut, 0.35);
        const double Z = C.SinkageM, Np1 = P.BekkerN + 1.0, Share = std::clamp(Rut / Z, 0.0, 1.0);
        const double Spec = 0.01 + 0.65 * C.BekkerKPaM * std::pow(Z, Np1) / (Np1 * N) * (1.0 - std::pow(Share, Np1));
        EXPECT_NEAR(C.RollingCoefficient, Spec, 1e-12) << Rut;
    }
}

// Issue 25: TyreForceAndSlope's slope against the central difference, soil and hard, and 0 where the clamp to +-F_lim
// holds the force (the value is checked bit for bit in AndSlopeFormsAreTheLaws).
TEST(VehicleModel, TyreForceAndSlopeHasTheFiniteDifferenceSlope)
{
    std::mt19937_64 Rng(17);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    int Smooth = 0, Clamped = 0;
    for (int I = 0; I < 4000; ++I)
    {
        const EContactLaw Law = U(Rng) < 0.5 ? EContactLaw::Soil : EContactLaw::Hard;
        const double G = 2e4 * U(Rng), St = (U(Rng) - 0.5) * 2.0;
        FTyreForceInput In{Law, G, St, 0.1 + 0.6 * U(Rng), 0.01 + 0.03 * U(Rng), 2.0 + 10.0 * U(Rng), G * 1.2 * U(Rng)};
        const FValueSlope F = TyreForceAndSlope(In);
        auto At = [&](double X) {
            FTyreForceInput Q = In;
            Q.SlipT = X;
            return TyreForce(Q);
        };
        if (std::abs(F.Value) >= In.LimitN) // held at +-F_lim (equal to it, within rounding: the clamp)
        {
            if (std::abs(At(St + 1e-4)) >= In.LimitN && std::abs(At(St - 1e-4)) >= In.LimitN)
            {
                EXPECT_EQ(F.Slope, 0.0) << I;
                ++Clamped;
            }
            continue;
        }
        // Away from the kinks: s_t = 0 (|s_t| of Janosi) and the clamp's edge.
        if (std::abs(St) < 1e-3 || std::abs(At(St + 1e-4)) >= In.LimitN || std::abs(At(St - 1e-4)) >= In.LimitN)
            continue;
        ++Smooth;
        ExpectSlope(At, St, 1e-7, F.Slope, "TyreForce", I);
    }
    EXPECT_GT(Smooth, 1000);
    EXPECT_GT(Clamped, 200);
}
