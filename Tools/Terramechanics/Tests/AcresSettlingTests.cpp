// Tests of AcresSettling: the standstill hold of braked wheels.
#include "AcresVehicleModel.h"

#include <array>
#include <cmath>
#include <gtest/gtest.h>

using namespace Acres;

TEST(LawValues, StandstillHoldRefusesWhereTheTyresWouldSlide)
{
    // Four braked wheels at rest, 10 kN each, on a slope pulling 8 kN: each holds 2 kN. With a friction-circle limit
    // of 2.5 kN they hold; with 1.5 kN one cannot, and the hold is refused (the tyres slide).
    std::array<FPreparedWheel, WheelCount> Wheels{};
    std::array<FWheelState, WheelCount> States{};
    for (FPreparedWheel& W : Wheels)
        W.bContact = true, W.LoadN = 10000.0, W.LimitN = 2500.0;
    const double Mass = 4000.0, Dt = 0.01;
    const FStandstillHold H = StandstillHold(Wheels, States, 0.0, 8000.0, Mass, Dt);
    ASSERT_TRUE(H.bHeld);
    for (int I = 0; I < WheelCount; ++I)
        EXPECT_DOUBLE_EQ(H.LongitudinalForceN[I], -2000.0) << I;
    Wheels[RR].LimitN = 1500.0;
    EXPECT_FALSE(StandstillHold(Wheels, States, 0.0, 8000.0, Mass, Dt).bHeld);
    Wheels[RR].LimitN = 2500.0;
    // The chassis' own speed is stopped too: 0.01 m/s x 4000 kg / 0.01 s = 4 kN more.
    EXPECT_NEAR(StandstillHold(Wheels, States, 0.01, 0.0, Mass, Dt).LongitudinalForceN[FL], -1000.0, 1e-9);
    // A turning wheel or a moving chassis: no hold.
    States[FL].SpeedRadS = 0.1;
    EXPECT_FALSE(StandstillHold(Wheels, States, 0.0, 8000.0, Mass, Dt).bHeld);
    States[FL].SpeedRadS = 0.0;
    EXPECT_FALSE(StandstillHold(Wheels, States, StandstillHoldSpeedMS, 0.0, Mass, Dt).bHeld);
}

// Issue 25: SettleWheels at hand values (spec, "Longitudinal Force", "Force on the axle"). One wheel on asphalt:
// mu N 9 kN, k_s 9, h_r 0.15 m, r 0.9 m, v_x 2 m/s, w r 2.16 m/s, j 0, dt 1/120 s:
//   s = 0.16 / 2.16; j+ = dt 0.16 / (1 + dt 2.16 / 0.15); s_t = j+ / h_r; F_s = 9000 tanh(9 s_t);
//   R_eff = R tanh(v_x / 0.1) (its limit N_0 |v_x| / (g dt) far above); F_x = F_s - R_eff;
//   T_h = f N r tanh(w r / 0.1); s~ = |s| (1 - exp(-dt / T_s)), T_s = max(0.1, l) / max(0.3, |v_x|).
// A second wheel has a friction-circle limit of 300 N (F_s = 300 N); a wheel off the ground loses its shear.
TEST(Settling, SettleWheelsAppliesTheShearStepTheForceTheResistanceAndTheSlipLag)
{
    std::array<FPreparedWheel, WheelCount> Wheels{};
    std::array<FWheelState, WheelCount> States{};
    std::array<FWheelForces, WheelCount> Forces{};
    for (int I = 0; I < 2; ++I)
    {
        FPreparedWheel& W = Wheels[I];
        W.bContact = true, W.Law = EContactLaw::Hard, W.LoadN = 10000.0, W.StaticLoadN = 10000.0;
        W.GripForceN = 9000.0, W.LimitN = 8000.0, W.SlipStiffness = 9.0, W.ContactLengthM = 0.3;
        W.RelaxationLengthM = 0.15, W.RadiusM = 0.9, W.VxMS = 2.0, W.ResistanceN = 500.0, W.RollingCoefficient = 0.015;
        States[I].SpeedRadS = 2.16 / 0.9;
    }
    Wheels[1].LimitN = 300.0;
    States[RR].ShearDisplacementM = 0.05; // off the ground
    const double Dt = DefaultStepS;
    SettleWheels(Wheels, States, Forces, Dt);
    const double S = 0.16 / 2.16, J = Dt * 0.16 / (1.0 + Dt * 2.16 / 0.15), St = J / 0.15;
    const double Fs = 9000.0 * std::tanh(9.0 * St), Reff = 500.0 * std::tanh(2.0 / 0.1);
    EXPECT_NEAR(Forces[0].SlipValue, S, 1e-12);
    EXPECT_NEAR(States[0].ShearDisplacementM, J, 1e-15);
    EXPECT_NEAR(Forces[0].SlipT, St, 1e-12);
    EXPECT_NEAR(Forces[0].ShearForceN, Fs, 1e-9);
    EXPECT_NEAR(Forces[0].EffectiveResistanceN, Reff, 1e-9);
    EXPECT_NEAR(Forces[0].LongitudinalForceN, Fs - Reff, 1e-9);
    const double Th = 0.015 * 10000.0 * 0.9 * std::tanh(2.16 / 0.1);
    EXPECT_NEAR(Forces[0].RollingTorqueNm, Th, 1e-9);
    EXPECT_NEAR(Forces[0].DriveTorqueNm, 0.9 * Fs + Th, 1e-9);
    EXPECT_NEAR(States[0].SlipLag, S * (1.0 - std::exp(-Dt / (0.3 / 2.0))), 1e-12);
    ASSERT_GT(Fs, 300.0);
    EXPECT_DOUBLE_EQ(Forces[1].ShearForceN, 300.0); // the friction circle acting
    EXPECT_DOUBLE_EQ(States[RR].ShearDisplacementM, 0.0);
    EXPECT_DOUBLE_EQ(Forces[RR].ShearForceN, 0.0);
    EXPECT_DOUBLE_EQ(Forces[RR].LongitudinalForceN, 0.0);
}
