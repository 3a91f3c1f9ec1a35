// Tests of AcresVehicleModel: the XAndSlope forms (each value is its law's, bit for bit, and each slope is the law's
// derivative, by central differences where the law is smooth), and the force laws: shear displacement, effective
// resistance, lateral force and friction circle, water drag, the legacy soil contact.
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"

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

TEST(VehicleModel, ShearForceAndSlopeIsTheShearForceAtSpeed)
{
    // ShearForceAndSlope (the driveline solve's evaluation) against ShearForceAtSpeed: the same F_s and j+, bit for
    // bit, on soil, hard and legacy (steady-slip) contacts; and its slope against the central difference.
    std::mt19937_64 Rng(13);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int I = 0; I < 5000; ++I)
    {
        FPreparedWheel W;
        W.bContact = true;
        W.Law = U(Rng) < 0.5 ? EContactLaw::Soil : EContactLaw::Hard;
        W.bSteadySlip = U(Rng) < 0.2;
        W.GripForceN = 2e4 * U(Rng);
        W.LimitN = W.GripForceN * U(Rng) * 1.2;
        W.ContactLengthM = 0.1 + 0.6 * U(Rng);
        W.RelaxationLengthM = std::max(0.05, W.ContactLengthM / 2.0);
        W.ShearModulusM = 0.01 + 0.03 * U(Rng);
        W.RadiusM = 0.5 + 0.5 * U(Rng);
        W.VxMS = (U(Rng) - 0.3) * 6.0;
        FWheelState S;
        S.ShearDisplacementM = (U(Rng) - 0.5) * 0.1;
        const double Speed = W.VxMS / W.RadiusM * (0.7 + 0.6 * U(Rng)), Dt = DefaultStepS;
        double Ja = 0.0, Jb = 0.0;
        const FValueSlope F = ShearForceAndSlope(W, S, Speed, Dt, &Ja);
        ASSERT_TRUE(SameBits(F.Value, ShearForceAtSpeed(W, S, Speed, Dt, &Jb))) << I;
        ASSERT_TRUE(SameBits(Ja, Jb)) << I;
        ASSERT_TRUE(SameBits(F.Value, TyreForce({W.Law, W.GripForceN,
                                                 W.bSteadySlip ? Slip(Speed * W.RadiusM, W.VxMS)
                                                               : ShearDisplacement(S.ShearDisplacementM, Speed * W.RadiusM,
                                                                                   W.VxMS, W.RelaxationLengthM, Dt) /
                                                                     W.RelaxationLengthM,
                                                 W.ContactLengthM, W.ShearModulusM, W.SlipStiffness, W.LimitN})))
            << I;
    }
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
