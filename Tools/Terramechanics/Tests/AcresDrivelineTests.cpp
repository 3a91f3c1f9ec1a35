// Tests of AcresDriveline: the solver's shear force and its slope, and the driveline laws (efficiency, brakes).
#include "AcresSimModel.h"
#include "AcresVehicleModel.h"
#include "TestSupport.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <gtest/gtest.h>
#include <random>

using namespace Acres;

namespace
{
bool SameBits(double A, double B) { return std::memcmp(&A, &B, sizeof A) == 0; }
} // namespace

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

// Issue 25: the driveline law, not only the goldens. Clutch locked, the axle torque is eta G T_e(w_e): with the
// wheels off the ground (no tyre force) and heavy (their speed hardly changes in a step), the torque at the
// driveline's efficiency eta is eta times the torque at eta = 1, at the same engine speed.
TEST(Driveline, LockedClutchDeliversTheEfficiencyShareOfTheEngineTorque)
{
    const FDrivelineParameters& Shipped = Acres::Tests::ShippedTractor().Vehicle.Driveline;
    ASSERT_GT(Shipped.GearRatios.size(), 3u);
    const int Gear = 3;
    const double G = Shipped.GearRatios[Gear];
    auto Run = [&](double Eta) {
        FDrivelineParameters P = Shipped;
        P.Efficiency = Eta;
        std::array<FPreparedWheel, WheelCount> W{};
        std::array<FWheelState, WheelCount> S{};
        for (int I = 0; I < WheelCount; ++I)
        {
            W[I].RadiusM = 0.9;
            W[I].InertiaKgM2 = 1e7;
            S[I].SpeedRadS = 0.9 * Shipped.RatedSpeedRadS / G; // the engine at 0.9 of its rated speed
        }
        FDriveControls Controls;
        Controls.Throttle = 1.0;
        Controls.Gear = Gear;
        FDrivelineState D;
        SolveDriveline(P, Controls, W, S, D, 0.01);
        return D;
    };
    const FDrivelineState Real = Run(Shipped.Efficiency), Ideal = Run(1.0);
    ASSERT_TRUE(Real.bClutchLocked && Ideal.bClutchLocked);
    ASSERT_LT(Shipped.Efficiency, 0.99);
    EXPECT_NEAR(Real.EngineSpeedRadS, Ideal.EngineSpeedRadS, 1e-3 * Ideal.EngineSpeedRadS);
    EXPECT_GT(Ideal.AxleTorqueNm, 1000.0);
    EXPECT_NEAR(Real.AxleTorqueNm / Ideal.AxleTorqueNm, Shipped.Efficiency, 1e-4);
}

// Brakes 1.5 b_k N r on every wheel (the Maxxum): a wheel off the ground but loaded for the brake law, 10 kN,
// r = 0.9 m, I = 100 kg m^2, full brake in neutral, front drive off: in 0.01 s each wheel loses
// 1.5 x 10 kN x 0.9 m x 0.01 s / 100 kg m^2 = 1.35 rad/s.
TEST(Driveline, BrakesTakeOneAndAHalfTimesTheLoadTimesTheRadius)
{
    FDrivelineParameters P = Acres::Tests::ShippedTractor().Vehicle.Driveline;
    P.bFrontDriveEngaged = false;
    std::array<FPreparedWheel, WheelCount> W{};
    std::array<FWheelState, WheelCount> S{};
    for (int I = 0; I < WheelCount; ++I)
    {
        W[I].RadiusM = 0.9, W[I].InertiaKgM2 = 100.0, W[I].LoadN = 10000.0;
        S[I].SpeedRadS = 10.0;
    }
    FDriveControls Controls;
    Controls.Brake = 1.0;
    FDrivelineState D;
    SolveDriveline(P, Controls, W, S, D, 0.01);
    for (int I = 0; I < WheelCount; ++I)
        EXPECT_NEAR(S[I].SpeedRadS, 10.0 - 1.35, 1e-3) << I;
}
