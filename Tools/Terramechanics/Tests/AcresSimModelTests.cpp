// Tests of AcresSimModel: the longitudinal slip, its slope, and the slip angle (spec, "Longitudinal Force" and
// "Lateral Force and Combined Slip"), against hand-computed values and their symmetries.
#include "AcresSimModel.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace Acres;

TEST(SimModel, SlipIsTheTreadSpeedMinusTheSpeedOverTheLargerOfTheTwo)
{
    // s = (w r - v_x) / max(0.2, |w r|, |v_x|).
    EXPECT_NEAR(Slip(1.0, 0.9), 0.1, 1e-15);     // driving: over w r
    EXPECT_NEAR(Slip(0.9, 1.0), -0.1, 1e-15);    // braking: over v_x
    EXPECT_NEAR(Slip(0.0, 3.0), -1.0, 1e-15);    // a locked wheel
    EXPECT_NEAR(Slip(3.0, 0.0), 1.0, 1e-15);     // spinning on the spot
    EXPECT_NEAR(Slip(1.0, -1.0), 2.0, 1e-15);    // turning against the motion
    EXPECT_NEAR(Slip(2.0, 2.0), 0.0, 1e-15);     // free rolling
    // Below 0.2 m/s the floor keeps it finite: (0.1 - 0.05) / 0.2.
    EXPECT_NEAR(Slip(0.1, 0.05), 0.25, 1e-15);
    EXPECT_NEAR(Slip(0.0, 0.0), 0.0, 1e-15);
    // The steady slip of a tread speed v / (1 - s) is s.
    for (double S : {0.05, 0.1, 0.15, 0.2, 0.4})
        EXPECT_NEAR(Slip(2.0 / (1.0 - S), 2.0), S, 1e-15) << S;
}

TEST(SimModel, SlipIsOddAndSwapsSignWithItsArguments)
{
    // The denominator is symmetric in w r and v_x: exchanging them, or reversing both, negates the slip; |s| <= 2.
    for (double A : {-7.0, -1.0, -0.15, 0.0, 0.03, 0.3, 2.5, 40.0})
        for (double B : {-5.0, -0.2, -0.01, 0.0, 0.1, 1.0, 9.0})
        {
            const double S = Slip(A, B);
            ASSERT_TRUE(std::isfinite(S)) << A << " " << B;
            EXPECT_DOUBLE_EQ(Slip(B, A), -S) << A << " " << B;
            EXPECT_DOUBLE_EQ(Slip(-A, -B), -S) << A << " " << B;
            EXPECT_LE(std::abs(S), 2.0) << A << " " << B;
        }
}

TEST(SimModel, SlipSlopeByHand)
{
    // x = w, d(w r)/dw = r = 0.5.
    // w r = 1 > v_x = 0.5: s = 1 - v_x / (w r), ds/dw = v_x r / (w r)^2 = 0.25.
    const FValueSlope Driving = SlipAndSlope(1.0, 0.5, 0.5);
    EXPECT_NEAR(Driving.Value, 0.5, 1e-15);
    EXPECT_NEAR(Driving.Slope, 0.25, 1e-15);
    // v_x = 1 > w r = 0.5: s = (w r - v_x) / v_x, ds/dw = r / v_x = 0.5.
    const FValueSlope Braking = SlipAndSlope(0.5, 1.0, 0.5);
    EXPECT_NEAR(Braking.Value, -0.5, 1e-15);
    EXPECT_NEAR(Braking.Slope, 0.5, 1e-15);
    // Under the floor: ds/dw = r / 0.2 = 2.5.
    const FValueSlope Slow = SlipAndSlope(0.1, 0.05, 0.5);
    EXPECT_NEAR(Slow.Value, 0.25, 1e-15);
    EXPECT_NEAR(Slow.Slope, 2.5, 1e-15);
    // Reversing: w r = -1, v_x = -0.5: s = -1 + v_x / (w r) = -0.5, ds/dw = -v_x r / (w r)^2 = 0.25.
    const FValueSlope Reverse = SlipAndSlope(-1.0, -0.5, 0.5);
    EXPECT_NEAR(Reverse.Value, -0.5, 1e-15);
    EXPECT_NEAR(Reverse.Slope, 0.25, 1e-15);
}

TEST(SimModel, SlipAngleHasTheSpeedFloor)
{
    // alpha = atan2(v_y, max(0.2, |v_x|)).
    EXPECT_NEAR(SlipAngle(1.0, 1.0), Pi / 4.0, 1e-15);
    EXPECT_NEAR(SlipAngle(1.0, -1.0), Pi / 4.0, 1e-15);   // |v_x|: reversing does not turn the angle round
    EXPECT_NEAR(SlipAngle(-1.0, 1.0), -Pi / 4.0, 1e-15);  // odd in v_y
    EXPECT_NEAR(SlipAngle(0.2, 0.0), Pi / 4.0, 1e-15);    // the 0.2 m/s floor at standstill
    EXPECT_NEAR(SlipAngle(0.1, 0.05), std::atan(0.5), 1e-15);
    EXPECT_DOUBLE_EQ(SlipAngle(0.0, 5.0), 0.0);
    EXPECT_NEAR(SlipAngle(1e9, 0.0), Pi / 2.0, 1e-9);     // bounded by pi / 2
}

// Issue 25: the slip laws at hand values, their floor where it acts.
TEST(SlipLaws, SlipAndSlipAngleAtHandValues)
{
    // Slip: (w r - v) / max(0.2, |w r|, |v|); the floor acts below 0.2 m/s.
    EXPECT_DOUBLE_EQ(Slip(2.0, 1.0), 0.5);
    EXPECT_DOUBLE_EQ(Slip(0.1, 0.0), 0.5);
    EXPECT_DOUBLE_EQ(Slip(0.0, 1.0), -1.0);
    EXPECT_DOUBLE_EQ(SlipAndSlope(2.0, 1.0, 1.0).Slope, 1.0 / 2.0 - 1.0 / 4.0); // d/dx (x - 1) / x = 1 / x^2
    EXPECT_DOUBLE_EQ(SlipAndSlope(0.1, 0.0, 1.0).Slope, 5.0);                   // 1 / 0.2 under the floor
    // Slip angle: atan2(0.1, max(0.2, 0)) = 0.46365 rad under the floor; atan(0.1 / 0.5) = 0.19740 rad above it.
    EXPECT_NEAR(SlipAngle(0.1, 0.0), 0.46365, 5e-6);
    EXPECT_NEAR(SlipAngle(0.1, -0.5), 0.19740, 5e-6);
}

// Issue 25: the small laws of the shared math, at hand values.
TEST(SimModel, SmoothstepAndTheAngleUnits)
{
    // smoothstep(t) = t^2 (3 - 2t) for t in 0..1 (spec, "Undrained Strength of Wet Fines"), clamped outside.
    EXPECT_DOUBLE_EQ(Smoothstep(0.5), 0.5);
    EXPECT_DOUBLE_EQ(Smoothstep(0.25), 0.15625); // 0.0625 x 2.5
    EXPECT_DOUBLE_EQ(Smoothstep(0.75), 0.84375); // 0.5625 x 1.5
    EXPECT_DOUBLE_EQ(Smoothstep(-0.3), 0.0);
    EXPECT_DOUBLE_EQ(Smoothstep(1.7), 1.0);
    // Clarification 5: every trigonometric function takes radians; 180 deg = pi rad.
    EXPECT_DOUBLE_EQ(DegToRad(180.0), Pi);
    EXPECT_DOUBLE_EQ(RadToDeg(Pi / 2.0), 90.0);
    EXPECT_NEAR(RadToDeg(DegToRad(33.0)), 33.0, 1e-13);
}
