// Tests of AcresEngineBoundary: the engine's centimetres, left-handed axes and degrees against the core's metres,
// right-handed axes and radians.
#include "AcresEngineBoundary.h"
#include "AcresSimModel.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace Acres;

TEST(EngineBoundary, RoundTripAndAxes)
{
    const FEngineVector E{123.0, -456.0, 78.9};
    const FCoreVector C = ToCore(E);
    EXPECT_DOUBLE_EQ(C.X, 1.23);
    EXPECT_DOUBLE_EQ(C.Y, 4.56); // engine right is core right = -left
    EXPECT_DOUBLE_EQ(C.Z, 0.789);
    const FEngineVector Back = ToEngine(C);
    EXPECT_NEAR(Back.X, E.X, 1e-12);
    EXPECT_NEAR(Back.Y, E.Y, 1e-12);
    EXPECT_NEAR(Back.Z, E.Z, 1e-12);
    EXPECT_NEAR(YawToEngine(YawToCore(37.5)), 37.5, 1e-12);
    EXPECT_NEAR(YawToCore(90.0), -Pi / 2.0, 1e-15);
    EXPECT_DOUBLE_EQ(ForceToEngine({10.0, 1.0, 0.0}).X, 1000.0);
    EXPECT_DOUBLE_EQ(ForceToEngine({10.0, 1.0, 0.0}).Y, -100.0);
}

TEST(EngineBoundary, AnglesAndAngularVelocity)
{
    // Pitch: engine + nose up is core - (right-handed about y, + nose down); roll keeps its sign.
    EXPECT_NEAR(PitchToCore(10.0), -10.0 * Pi / 180.0, 1e-15);
    EXPECT_NEAR(RollToCore(10.0), 10.0 * Pi / 180.0, 1e-15);
    EXPECT_NEAR(YawToEngine(Pi), -180.0, 1e-12);
    const FCoreVector W = AngularVelocityToCore(1.0, 2.0, 3.0);
    EXPECT_DOUBLE_EQ(W.X, -1.0);
    EXPECT_DOUBLE_EQ(W.Y, 2.0);
    EXPECT_DOUBLE_EQ(W.Z, -3.0);
}

TEST(EngineBoundary, HeadingAndRotationAgreeInBothFrames)
{
    // A heading of yaw psi_E in the engine (x forward, y right, clockwise) points along (cos psi_E, sin psi_E); in
    // the core the same direction is (cos psi_C, sin psi_C) with psi_C = YawToCore(psi_E).
    for (double YawDeg : {-170.0, -90.0, -30.0, 0.0, 15.0, 90.0, 135.0})
    {
        const double E = YawDeg * Pi / 180.0;
        const FCoreVector D = ToCore({100.0 * std::cos(E), 100.0 * std::sin(E), 0.0});
        const double C = YawToCore(YawDeg);
        EXPECT_NEAR(D.X, std::cos(C), 1e-12) << YawDeg;
        EXPECT_NEAR(D.Y, std::sin(C), 1e-12) << YawDeg;
    }
    // The velocity of a point of a rotating body, w x r, is the same motion in both frames:
    // ToCore(w_E x r_E) = AngularVelocityToCore(w_E) x ToCore(r_E).
    auto Cross = [](double Ax, double Ay, double Az, double Bx, double By, double Bz) {
        return FEngineVector{Ay * Bz - Az * By, Az * Bx - Ax * Bz, Ax * By - Ay * Bx};
    };
    const double Ws[][3] = {{0.3, -1.2, 0.7}, {0.0, 0.0, 2.0}, {-1.5, 0.4, 0.0}};
    const double Rs[][3] = {{120.0, -45.0, 80.0}, {-300.0, 20.0, -10.0}};
    for (const auto& Wv : Ws)
        for (const auto& Rv : Rs)
        {
            const FEngineVector VE = Cross(Wv[0], Wv[1], Wv[2], Rv[0], Rv[1], Rv[2]);
            const FCoreVector V = ToCore(VE);
            const FCoreVector Wc = AngularVelocityToCore(Wv[0], Wv[1], Wv[2]);
            const FCoreVector Rc = ToCore({Rv[0], Rv[1], Rv[2]});
            EXPECT_NEAR(V.X, Wc.Y * Rc.Z - Wc.Z * Rc.Y, 1e-12);
            EXPECT_NEAR(V.Y, Wc.Z * Rc.X - Wc.X * Rc.Z, 1e-12);
            EXPECT_NEAR(V.Z, Wc.X * Rc.Y - Wc.Y * Rc.X, 1e-12);
        }
    // A force and a position convert alike but for the unit: 1 N = 100 kg cm/s^2.
    const FCoreVector F{3.0, -4.0, 5.0};
    EXPECT_DOUBLE_EQ(ForceToEngine(F).Z, 500.0);
    EXPECT_DOUBLE_EQ(ForceToEngine(F).Y, ToEngine(F).Y);
}
