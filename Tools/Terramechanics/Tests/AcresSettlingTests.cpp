// Tests of AcresSettling: the standstill hold of braked wheels.
#include "AcresVehicleModel.h"

#include <array>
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
