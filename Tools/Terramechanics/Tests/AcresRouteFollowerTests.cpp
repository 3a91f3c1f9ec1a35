// Tests of the route follower (AcresRouteFollower.h): the route's geometry, the pure-pursuit law against a hand
// computation, the gear choice, the speed plan, the failure states, and the follower driving the Maxxum of the
// headless host on F21 (four passes 6 m apart, the speed asked held by throttle and gear).
#include "AcreMap.h"
#include "AcresRouteFollower.h"
#include "DriveHost.h"
#include "TestSupport.h"

#include <cmath>
#include <gtest/gtest.h>
#include <memory>
#include <numbers>

using namespace Acres;

namespace
{
const FVehicleConfig& Tractor() { return Acres::Tests::ShippedTractor(); }

const FMapFiles& Acre() { return Acres::Tests::ShippedAcre(); }

FAcresRoute Route(const std::vector<FRoutePoint>& Points)
{
    FAcresRoute R;
    std::string Error;
    EXPECT_TRUE(MakeRoute(Points, R, Error)) << Error;
    return R;
}

// A kinematic bicycle (rear-axle reference, no slip) for the tests of the steering law alone.
struct FBicycle
{
    double X = 0, Y = 0, Yaw = 0;
    void Step(double SteerRad, double SpeedMS, double WheelbaseM, double DtS)
    {
        X += DtS * SpeedMS * std::cos(Yaw);
        Y += DtS * SpeedMS * std::sin(Yaw);
        Yaw += DtS * SpeedMS / WheelbaseM * std::tan(SteerRad);
    }
};
} // namespace

TEST(AcresRouteFollower, RouteLengthsTurnsAndRepeatedPoints)
{
    const FAcresRoute R = Route({{0, 0}, {10, 0}, {10, 0.001}, {10, 5}, {0, 5}});
    ASSERT_EQ(R.Points.size(), 4u); // the point 1 mm from its predecessor is dropped
    EXPECT_DOUBLE_EQ(R.DistanceM[1], 10.0);
    EXPECT_DOUBLE_EQ(R.LengthM(), 25.0);
    EXPECT_NEAR(R.TurnRad[1], std::numbers::pi / 2, 1e-12); // two left turns of 90 degrees
    EXPECT_NEAR(R.TurnRad[2], std::numbers::pi / 2, 1e-12);
    EXPECT_EQ(R.TurnRad[0], 0.0);
    double Heading = 0;
    const FRoutePoint P = RoutePointAt(R, 12.5, &Heading);
    EXPECT_DOUBLE_EQ(P.XM, 10.0);
    EXPECT_DOUBLE_EQ(P.YM, 2.5);
    EXPECT_NEAR(Heading, std::numbers::pi / 2, 1e-12);
    FAcresRoute Bad;
    std::string Error;
    EXPECT_FALSE(MakeRoute({{1, 1}, {1, 1.001}}, Bad, Error));
    EXPECT_NE(Error.find("two distinct points"), std::string::npos) << Error;
    EXPECT_FALSE(MakeRoute({{0, 0}, {NAN, 1}}, Bad, Error));
    EXPECT_NE(Error.find("finite"), std::string::npos) << Error;
}

TEST(AcresRouteFollower, PurePursuitSteeringMatchesTheHandComputation)
{
    // Rear axle at (0, 1), heading east, the path the x axis; at standstill L_d = 3 m, so the goal is (3, 0):
    // alpha = atan2(-1, 3) = -0.32175, l = sqrt(10), kappa = 2 sin(alpha) / l = -0.2 1/m,
    // delta = atan(2.642 * -0.2) = -0.4861 rad (to the right, towards the path).
    FRouteFollowerParams P;
    P.SteerRateRadS = 1e9; // no rate limit for the law's value
    P.RearAxleBehindCgM = 1.0;
    const FAcresRoute R = Route({{0, 0}, {100, 0}});
    FRouteFollowerState S;
    const FRouteFollowerOutput O = UpdateRouteFollower(P, R, {1.0, 1.0, 0.0, 0.0, 1.0 / 120}, S);
    EXPECT_NEAR(O.Goal.XM, 3.0, 1e-12);
    EXPECT_NEAR(O.Goal.YM, 0.0, 1e-12);
    EXPECT_NEAR(O.SteerRad, -0.4861, 0.00005);
    EXPECT_NEAR(S.CrossTrackM, 1.0, 1e-12); // left of the path
    // On the path and along it: straight on.
    FRouteFollowerState S2;
    EXPECT_NEAR(UpdateRouteFollower(P, R, {11.0, 0.0, 0.0, 2.0, 1.0 / 120}, S2).SteerRad, 0.0, 1e-12);
    // The steering rate limit: one step of 1/120 s turns the wheels by at most 0.8 / 120 rad.
    FRouteFollowerParams Slow;
    Slow.RearAxleBehindCgM = 1.0;
    FRouteFollowerState S3;
    EXPECT_NEAR(UpdateRouteFollower(Slow, R, {1.0, 1.0, 0.0, 0.0, 1.0 / 120}, S3).SteerRad, -0.8 / 120, 1e-12);
}

TEST(AcresRouteFollower, AimsAlongThePathNotAtTheNextCorner)
{
    // 2 m left of a 300 m straight, the goal lies L_d ahead on the path, not at the far corner (the old driver's
    // aim): the steering is the pursuit's, not the ~0.4 deg towards (300, 0).
    FRouteFollowerParams P;
    P.SteerRateRadS = 1e9;
    P.RearAxleBehindCgM = 0.0;
    const FAcresRoute R = Route({{0, 0}, {300, 0}, {300, 50}});
    FRouteFollowerState S;
    const FRouteFollowerOutput O = UpdateRouteFollower(P, R, {10.0, 2.0, 0.0, 2.0, 1.0 / 120}, S);
    EXPECT_NEAR(O.LookaheadM, 3.0 + 0.6 * 2.0, 1e-12);
    EXPECT_NEAR(O.Goal.XM, 10.0 + 4.2, 1e-12);
    EXPECT_LT(O.SteerRad, -0.2);
}

TEST(AcresRouteFollower, KinematicVehicleConvergesOnThePathAndStopsAtTheEnd)
{
    // Invariant of pure pursuit: from 2 m off the path the error decays, with an overshoot below 10 % of the
    // offset (L_d > the wheelbase); the last point is reached.
    FRouteFollowerParams P;
    P.RearAxleBehindCgM = 0.0;
    const FAcresRoute R = Route({{0, 0}, {80, 0}});
    FRouteFollowerState S;
    FBicycle B{0, 2, 0};
    double MinY = 10, Overshoot = 0, Speed = 0;
    for (int I = 0; I < 120 * 100 && S.Status == ERouteStatus::Driving; ++I)
    {
        const FRouteFollowerOutput O = UpdateRouteFollower(P, R, {B.X, B.Y, B.Yaw, Speed, 1.0 / 120}, S);
        Speed = O.Controls.Brake > 0.5 ? std::max(0.0, Speed - 3.0 / 120) : O.TargetSpeedMS;
        B.Step(O.SteerRad, Speed, P.WheelbaseM, 1.0 / 120);
        if (B.X > 30)
            MinY = std::min(MinY, std::abs(B.Y));
        Overshoot = std::max(Overshoot, -B.Y);
    }
    EXPECT_LT(Overshoot, 0.2);
    EXPECT_EQ(S.Status, ERouteStatus::Done);
    EXPECT_LT(std::abs(B.Y), 0.05);
    EXPECT_LT(MinY, 0.05);
    EXPECT_NEAR(B.X, 80.0, 0.5);
}

TEST(AcresRouteFollower, SpeedPlanSlowsForCornersAndTheEnd)
{
    FRouteFollowerParams P;
    P.SpeedMS = 4.0;
    P.RearAxleBehindCgM = 0.0;
    const FAcresRoute R = Route({{0, 0}, {200, 0}, {200, 6}, {0, 6}});
    auto TargetAt = [&](double X, double Yaw, double Y = 0.0) {
        FRouteFollowerState S;
        return UpdateRouteFollower(P, R, {X, Y, Yaw, 0.0, 1.0 / 120}, S).TargetSpeedMS;
    };
    EXPECT_DOUBLE_EQ(TargetAt(50, 0), 4.0);
    // 20 m before the corner with L_d = 3 m: sqrt(1.2^2 + 2 * 0.5 * (20 - 3)) = 4.302 -> 4 (the speed asked);
    // 8 m before it: sqrt(1.44 + 5) = 2.538 m/s.
    EXPECT_DOUBLE_EQ(TargetAt(180, 0), 4.0);
    EXPECT_NEAR(TargetAt(192, 0), 2.538, 0.0005);
    EXPECT_NEAR(TargetAt(199, 0), 1.2, 1e-12);
    // 5 m before the end (0, 6), heading west: sqrt(2 * 0.5 * (5 - 0.3)) = 2.168 m/s.
    FRouteFollowerState S;
    S.Segment = 2;
    const FRouteFollowerOutput O = UpdateRouteFollower(P, R, {5, 6, std::numbers::pi, 2.0, 1.0 / 120}, S);
    EXPECT_NEAR(O.TargetSpeedMS, 2.168, 0.0005);
}

TEST(AcresRouteFollower, OffRouteAndStuckEndTheDrive)
{
    FRouteFollowerParams P;
    P.RearAxleBehindCgM = 0.0;
    const FAcresRoute R = Route({{0, 0}, {100, 0}});
    FRouteFollowerState S;
    UpdateRouteFollower(P, R, {10, 8.5, 0, 2, 1.0 / 120}, S);
    EXPECT_EQ(S.Status, ERouteStatus::OffRoute);
    FRouteFollowerState T;
    for (int I = 0; I < 120 * 21 && T.Status == ERouteStatus::Driving; ++I)
        UpdateRouteFollower(P, R, {10, 0, 0, 0, 1.0 / 120}, T); // full throttle (the integral grows), no motion
    EXPECT_EQ(T.Status, ERouteStatus::Stuck);
    EXPECT_STREQ(RouteStatusName(T.Status), "stuck");
}

TEST(AcresRouteFollower, GearChoiceForTheSpeedAsked)
{
    // Maxxum: rated 230.4 rad/s, r = 0.96 * 0.9051 = 0.8689 m, tread allowance 1.08, engine at 90 % of rated:
    // gear 4 (80.2) holds 0.9 * 230.4 / 80.2 * 0.8689 / 1.08 = 2.080 m/s, gear 3 (96.2) 1.734: 2 m/s -> gear 4.
    const FVehicleParameters& V = Tractor().Vehicle;
    const double R = 0.96 * V.Rear.Tyre.RadiusM;
    EXPECT_NEAR(GearTopSpeedMS(V.Driveline, 4, R), 2.080, 0.0005);
    EXPECT_EQ(ChooseGear(V.Driveline, R, 2.0), 4);
    // 6 m/s: gear 9 (28.9) holds 5.772, gear 10 (22.5) 7.414 -> gear 10. 20 m/s: no gear.
    EXPECT_NEAR(GearTopSpeedMS(V.Driveline, 9, R), 5.772, 0.0005);
    EXPECT_EQ(ChooseGear(V.Driveline, R, 6.0), 10);
    EXPECT_EQ(ChooseGear(V.Driveline, R, 20.0), -1);
    const FRouteFollowerParams P = MakeRouteFollowerParams(V, 6.0, -1);
    EXPECT_EQ(P.Gear, 10);
    EXPECT_DOUBLE_EQ(P.GearRatio, 22.5);
    EXPECT_EQ(MakeRouteFollowerParams(V, 6.0, 7).Gear, 7); // a gear given is kept
}

namespace
{
struct FHostRun
{
    double MaxStraightErrorM = 0, EndErrorM = 0, MeanSpeedMS = 0, TimeS = 0;
    ERouteStatus Status = ERouteStatus::Driving;
};

// Drives the Maxxum of the host on F21 (farm at the tutorial's theta) along Points at SpeedMS; measures the CG's
// distance to the straight parts (each pass from HeadlandM after its start to HeadlandM before its end) and the
// mean speed on them.
FHostRun DriveOnF21(const std::vector<FRoutePoint>& Points, double SpeedMS, double HeadlandM)
{
    const FAcresRoute R = Route(Points);
    FAcresFarmRuntime Farm;
    FSoilSelectionContext Soil;
    Soil.Soil = &Tractor().Soil;
    Soil.Map = &Acre().Polygons;
    Soil.Units = &Acre().SoilUnits;
    std::string Error;
    EXPECT_TRUE(Host::MakeFarm(Tractor(), Acre(), Soil, Farm, Error)) << Error;
    Farm.SetTheta(0.2242);
    const double Yaw0 = std::atan2(Points[1].YM - Points[0].YM, Points[1].XM - Points[0].XM);
    auto H = std::make_unique<Host::FDriveHost>(Tractor(), Acre(), &Farm, Host::FHostOptions{}, Points[0].XM,
                                                Points[0].YM, Yaw0);
    const FRouteFollowerParams P = MakeRouteFollowerParams(Tractor().Vehicle, SpeedMS, -1);
    FRouteFollowerState S;
    FHostRun Run;
    double SpeedSum = 0;
    int SpeedN = 0;
    while (S.Status == ERouteStatus::Driving && H->TimeS < 1500.0)
    {
        const FRouteFollowerOutput O = UpdateRouteFollower(P, R, {H->X, H->Y, H->Yaw, H->U, DefaultStepS}, S);
        H->Step(O.Controls, O.SteerRad);
        for (size_t I = 0; I + 1 < R.Points.size(); ++I)
        {
            const double Length = R.DistanceM[I + 1] - R.DistanceM[I];
            if (Length < 3 * HeadlandM)
                continue; // a turn, not a pass
            double Foot = 0;
            const double D = DistanceToSegment(R, I, H->X, H->Y, &Foot);
            if (Foot > R.DistanceM[I] + HeadlandM && Foot < R.DistanceM[I + 1] - HeadlandM && D < 3.0)
            {
                Run.MaxStraightErrorM = std::max(Run.MaxStraightErrorM, D);
                SpeedSum += H->U, ++SpeedN;
            }
        }
    }
    Run.Status = S.Status;
    Run.TimeS = H->TimeS;
    Run.EndErrorM = std::hypot(H->X - Points.back().XM, H->Y - Points.back().YM);
    Run.MeanSpeedMS = SpeedN ? SpeedSum / SpeedN : 0.0;
    return Run;
}
} // namespace

TEST(AcresRouteFollower, FourPassesOnF21StayOnTheirLinesAndEndOnTheLastPoint)
{
    // Issue 15: passes 6 m apart (a 6 m implement), 160 m long, joined by headland turns narrower than the
    // Maxxum's turning circle (2 x 2.642 / tan 0.6 = 7.7 m): the straight parts (beyond 15 m of headland at each
    // end) stay within 1.0 m, and the drive ends within 2 m of the last point.
    const AcreMap::FBox F = AcreMap::FieldBox(2, 1);
    const double X0 = F.MinX + 60, X1 = X0 + 160, Y = 0.5 * (F.MinY + F.MaxY);
    const FHostRun Run = DriveOnF21({{X0, Y}, {X1, Y}, {X1, Y + 6}, {X0, Y + 6}, {X0, Y + 12}, {X1, Y + 12},
                                     {X1, Y + 18}, {X0, Y + 18}},
                                    2.0, 15.0);
    EXPECT_EQ(Run.Status, ERouteStatus::Done) << RouteStatusName(Run.Status);
    EXPECT_LT(Run.MaxStraightErrorM, 1.0);
    EXPECT_LT(Run.EndErrorM, 2.0);
    EXPECT_NEAR(Run.MeanSpeedMS, 2.0, 0.05);
    std::printf("four passes: max error on the straights %.3f m, end %.3f m from the last point, %.3f m/s, %.0f s\n",
                Run.MaxStraightErrorM, Run.EndErrorM, Run.MeanSpeedMS, Run.TimeS);
}

TEST(AcresRouteFollower, HoldsTheSpeedAskedByThrottleAndGear)
{
    // 6 m/s (the route at --speed 6 drove at 2.3 m/s): gear 10 and the throttle hold 6.0 +- 0.05.
    const AcreMap::FBox F = AcreMap::FieldBox(2, 1);
    const double Y = 0.5 * (F.MinY + F.MaxY);
    const FHostRun Run = DriveOnF21({{F.MinX + 30, Y}, {F.MinX + 330, Y}}, 6.0, 60.0);
    EXPECT_EQ(Run.Status, ERouteStatus::Done);
    EXPECT_NEAR(Run.MeanSpeedMS, 6.0, 0.05);
    EXPECT_LT(Run.EndErrorM, 2.0);
}
