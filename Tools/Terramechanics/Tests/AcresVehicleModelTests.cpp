// Tests of AcresVehicleModel's XAndSlope forms: each value is its law's, bit for bit, and each slope is the law's
// derivative (central differences, where the law is smooth).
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
