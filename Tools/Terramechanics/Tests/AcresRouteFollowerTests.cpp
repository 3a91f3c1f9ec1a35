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

// The shipped tractor's soil selection on the ACRE map, and its farm at F21's water content (theta 0.2242).
FSoilSelectionContext F21Soil()
{
    FSoilSelectionContext Soil;
    Soil.Soil = &Tractor().Soil;
    Soil.Map = &Acre().Polygons;
    Soil.Units = &Acre().SoilUnits;
    return Soil;
}
void MakeF21Farm(const FSoilSelectionContext& Soil, FAcresFarmRuntime& Farm)
{
    std::string Error;
    EXPECT_TRUE(Host::MakeFarm(Tractor(), Acre(), Soil, Farm, Error)) << Error;
    Farm.SetTheta(0.2242);
}

// Drives the Maxxum of the host on F21 (farm at the tutorial's theta) along Points at SpeedMS; measures the CG's
// distance to the straight parts (each pass from HeadlandM after its start to HeadlandM before its end) and the
// mean speed on them.
FHostRun DriveOnF21(const std::vector<FRoutePoint>& Points, double SpeedMS, double HeadlandM)
{
    const FAcresRoute R = Route(Points);
    FAcresFarmRuntime Farm;
    const FSoilSelectionContext Soil = F21Soil();
    MakeF21Farm(Soil, Farm);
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

// ---- Issue 23 (drives that finish) and issue 24 (route files parsed strictly) ----------------------------------

TEST(AcresRouteFollower, RouteFilesAreParsedStrictlyWithTheLineNumber)
{
    std::vector<FRoutePoint> P;
    std::string Error;
    ASSERT_TRUE(ParseRoutePoints("x,y\n# a comment\n\n60,610\r\n 120.5 , 610 \n", P, Error)) << Error;
    ASSERT_EQ(P.size(), 2u);
    EXPECT_DOUBLE_EQ(P[1].XM, 120.5);
    EXPECT_DOUBLE_EQ(P[1].YM, 610.0);
    ASSERT_TRUE(ParseRoutePoints("x_m,y_m\n1e1,2\n3,4", P, Error)) << Error; // no final newline
    EXPECT_DOUBLE_EQ(P[0].XM, 10.0);
    // Each refused with its line number.
    const std::pair<std::string, const char*> Bad[] = {
        {"60,610\n120.5.3,610\n", "line 2:"},      // was (120.5, 0.3)
        {"60,610;120,610\n70,610\n", "line 1:"},   // was one point
        {"60,610\n120,610m\n", "line 2:"},         // trailing letters
        {"60,610\n120,610,5\n", "line 2:"},        // a third column
        {"60,610\nx,y\n70,610\n", "line 2:"},      // a header below the first line
        {"xylophone\n60,610\n70,610\n", "line 1:"}, // a first line that is not exactly the header
        {"60,610\n70,nan\n", "line 2:"},           // not finite
        {"60,610\n70,1e999\n", "line 2:"},         // overflows
        {"60,610\n70 610\n", "line 2:"},           // no comma
        {std::string("60,610\n7\0,610\n", 13), "line 2:"}, // a NUL byte
        {"60,610\n", "at least two points"},
    };
    for (const auto& [Text, Expected] : Bad)
    {
        EXPECT_FALSE(ParseRoutePoints(Text, P, Error)) << Text;
        EXPECT_NE(Error.find(Expected), std::string::npos) << Text << " -> " << Error;
    }
}

TEST(AcresRouteFollower, DubinsPathsEndOnTheGoalPoseWithTheTurnRadius)
{
    // Invariant: every planned path starts at A, ends exactly on B, is no shorter than the straight line, and has no
    // bend sharper than its radius allows (chord 0.5 m or less, heading change per chord <= chord / R + rounding).
    const double R = 5.0;
    const FRoutePose Starts[] = {{0, 0, 0}, {3, -2, 1.0}, {0, 0, 2.5}};
    const FRoutePose Goals[] = {{0, 0, std::numbers::pi}, {0, 6, std::numbers::pi}, {20, 1, -0.5}, {2, 0, 0}};
    for (const FRoutePose& A : Starts)
        for (const FRoutePose& B : Goals)
        {
            std::vector<FRoutePoint> Path;
            const double Length = DubinsPath(A, B, R, 0.5, Path);
            ASSERT_GE(Path.size(), 2u);
            EXPECT_DOUBLE_EQ(Path.back().XM, B.XM);
            EXPECT_GE(Length + 1e-9, std::hypot(B.XM - A.XM, B.YM - A.YM));
            double Sum = std::hypot(Path[0].XM - A.XM, Path[0].YM - A.YM), PrevYaw = A.YawRad;
            FRoutePoint Prev = Path[0];
            PrevYaw = std::atan2(Path[0].YM - A.YM, Path[0].XM - A.XM);
            for (size_t I = 1; I < Path.size(); ++I)
            {
                const double Chord = std::hypot(Path[I].XM - Prev.XM, Path[I].YM - Prev.YM);
                EXPECT_LE(Chord, 0.5 + 1e-6);
                const double Yaw = std::atan2(Path[I].YM - Prev.YM, Path[I].XM - Prev.XM);
                if (Chord > 1e-6)
                {
                    EXPECT_LE(std::abs(std::remainder(Yaw - PrevYaw, 2 * std::numbers::pi)), 1.0 / R + 1e-3);
                    PrevYaw = Yaw;
                }
                Sum += Chord;
                Prev = Path[I];
            }
            // The end heading: the last chord points along B's heading (within one chord's turn).
            EXPECT_LE(std::abs(std::remainder(PrevYaw - B.YawRad, 2 * std::numbers::pi)), 0.5 / R + 1e-3);
            EXPECT_NEAR(Sum, Length, 0.02 * Length + 1e-6); // chords of arcs: a little shorter than the arcs
        }
}

TEST(AcresRouteFollower, TurnsTighterThanTheTurningCircleArePlannedAndOthersKept)
{
    const double R = 5.4, Run = 5.4;
    FAcresRoute Out;
    std::string Error;
    // A 90 degree corner with 50 m legs: its arc (tangent R tan 45 = 5.4 m) fits: kept as drawn.
    ASSERT_TRUE(PlanRouteTurns(Route({{0, 0}, {50, 0}, {50, 50}}), R, Run, Out, Error)) << Error;
    EXPECT_EQ(Out.Points.size(), 3u);
    // Passes 6 m apart (a U-turn narrower than 2 R = 10.8 m) and a route that turns back on its own line: planned,
    // beyond the passes' ends (x > 50), and the passes themselves kept.
    for (const std::vector<FRoutePoint>& Given : {std::vector<FRoutePoint>{{0, 0}, {50, 0}, {50, 6}, {0, 6}},
                                                  std::vector<FRoutePoint>{{0, 0}, {50, 0}, {0, 0}}})
    {
        ASSERT_TRUE(PlanRouteTurns(Route(Given), R, Run, Out, Error)) << Error;
        EXPECT_GT(Out.Points.size(), 20u);
        double MaxX = 0;
        size_t Planned = 0;
        for (size_t I = 0; I < Out.Points.size(); ++I)
            MaxX = std::max(MaxX, Out.Points[I].XM), Planned += Out.PlannedTurn[I];
        EXPECT_GT(MaxX, 50.0 + Run - 1e-9);
        EXPECT_GT(Planned, 10u);
        EXPECT_DOUBLE_EQ(Out.Points.front().XM, 0.0);
        EXPECT_DOUBLE_EQ(Out.Points.back().XM, 0.0);
        EXPECT_DOUBLE_EQ(Out.Points.back().YM, Given.back().YM);
    }
}

TEST(AcresRouteFollower, GearForTheLoadFromTheDrivelinesPull)
{
    // Maxxum, r = 0.8689 m, tread allowance 1.08, efficiency 0.88. Gear 8 (36.1) at 4 m/s: engine
    // 36.1 x 4 x 1.08 / 0.8689 = 179.5 rad/s (1714 rpm), full-load torque 660 - 50 x 214/300 = 624.3 N m,
    // pull 624.3 x 36.1 x 0.88 / 0.8689 = 22.83 kN. Gear 7 (48.1) at its top speed 0.9 x 230.4 / 48.1 x 0.8689 / 1.08
    // = 3.468 m/s: engine 207.4 rad/s (1980 rpm), 565 N m, 27.53 kN.
    const FVehicleParameters& V = Tractor().Vehicle;
    const double R = 0.96 * V.Rear.Tyre.RadiusM;
    EXPECT_NEAR(GearPullN(V.Driveline, 8, R, 4.0), 22830, 15);
    EXPECT_NEAR(GearTopSpeedMS(V.Driveline, 7, R), 3.468, 0.0005);
    EXPECT_NEAR(GearPullN(V.Driveline, 7, R, GearTopSpeedMS(V.Driveline, 7, R)), 27530, 20);
    EXPECT_EQ(GearPullN(V.Driveline, 8, R, 6.0), 0.0); // beyond rated engine speed
    // The README's 4 m/s with 20 kN: the load is 20 kN plus rolling resistance: gear 8 pulls too little.
    const FRouteLoad Load = RouteLoad(V, 20000.0, 1.0e6);
    EXPECT_GT(Load.RollingN, 0.03 * V.MassKg * GravityMS2);
    EXPECT_LT(Load.RollingN, 0.12 * V.MassKg * GravityMS2);
    EXPECT_EQ(Load.GradeN, 0.0);
    const FLoadGearChoice C = ChooseGearForLoad(V.Driveline, R, 4.0, Load.TotalN());
    EXPECT_EQ(C.SpeedGear, 8);
    EXPECT_LT(C.Gear, 8);
    EXPECT_TRUE(C.bHolds);
    EXPECT_GE(C.PullN, 1.1 * Load.TotalN());
    EXPECT_LT(C.SpeedMS, 4.0);
    // Without a load the gear for the speed stays; a load no gear pulls: the slowest gear, not held.
    EXPECT_EQ(ChooseGearForLoad(V.Driveline, R, 4.0, 0.0).Gear, 8);
    const FLoadGearChoice None = ChooseGearForLoad(V.Driveline, R, 2.0, 500e3);
    EXPECT_EQ(None.Gear, 0);
    EXPECT_FALSE(None.bHolds);
}

namespace
{
struct FDriveCheck
{
    Host::FDriveResult Result;
    double EndErrorM = 0, TimeS = 0;
    std::vector<double> MaxPassErrorM; ///< per given pass: the largest distance of the CG from it while on it
    std::vector<int> PassSteps;        ///< per given pass: the steps measured on it
};

// Drives Points on F21 (the tutorial's theta) through the tools' own DriveRoute with the gear for the load; for each
// given segment at least MinPassM long, the CG's largest distance from it while its foot lies on it (the passes).
FDriveCheck DriveThrough(const std::vector<FRoutePoint>& Points, double SpeedMS, double DrawbarN, double MinPassM,
                         double MaxTimeS = 400.0)
{
    FAcresFarmRuntime Farm;
    const FSoilSelectionContext Soil = F21Soil();
    MakeF21Farm(Soil, Farm);
    const FSoilClass* Class = SoilLibraryClassAt(Soil, Points[0].XM, Points[0].YM).Class;
    const double Ci = Class ? SoilStateAt(*Class, 0.2242, Class->FirmDensityKgM3).ConeIndexPa : 0.0;
    Host::FDriveSetup Setup;
    std::string Error;
    EXPECT_TRUE(Host::MakeDriveSetup(Tractor(), Points, SpeedMS, -1, DrawbarN, Ci, Setup, Error)) << Error;
    Setup.MaxTimeS = MaxTimeS;
    const FAcresRoute Given = Route(Points);
    const double Yaw0 = std::atan2(Points[1].YM - Points[0].YM, Points[1].XM - Points[0].XM);
    auto H = std::make_unique<Host::FDriveHost>(Tractor(), Acre(), &Farm, Host::FHostOptions{}, Points[0].XM,
                                                Points[0].YM, Yaw0);
    FDriveCheck C;
    C.MaxPassErrorM.assign(Given.Points.size() - 1, 0.0);
    C.PassSteps.assign(Given.Points.size() - 1, 0);
    C.Result = Host::DriveRoute(*H, Setup, [&](const FRouteFollowerOutput&, const FRouteFollowerState&) {
        for (size_t I = 0; I + 1 < Given.Points.size(); ++I)
        {
            if (Given.DistanceM[I + 1] - Given.DistanceM[I] < MinPassM)
                continue;
            // On pass I: the foot within it, the heading along it (a pass driven back the other way is another).
            double Foot = 0;
            const double D = DistanceToSegment(Given, I, H->X, H->Y, &Foot);
            const double Heading = std::atan2(Given.Points[I + 1].YM - Given.Points[I].YM,
                                              Given.Points[I + 1].XM - Given.Points[I].XM);
            const bool bOn = Foot > Given.DistanceM[I] + 1e-6 && Foot < Given.DistanceM[I + 1] - 1e-6;
            if (bOn && D < 3.0 && std::cos(H->Yaw - Heading) > 0.5)
                C.MaxPassErrorM[I] = std::max(C.MaxPassErrorM[I], D), ++C.PassSteps[I];
        }
        return std::string();
    });
    C.TimeS = H->TimeS;
    // From the rear axle, the driver's reference point.
    const double Back = Setup.Follower.RearAxleBehindCgM;
    C.EndErrorM = std::hypot(H->X - Back * std::cos(H->Yaw) - Points.back().XM,
                             H->Y - Back * std::sin(H->Yaw) - Points.back().YM);
    return C;
}
} // namespace

TEST(AcresRouteFollower, F21WithAFiveAndATwentyKilonewtonImplementEndsDone)
{
    // Issue 23: "drive --scenario f21 --drawbar-n 5000" stood on the last point until --max-time (0.75 m short).
    const auto S = Host::FindScenario("f21");
    ASSERT_TRUE(S);
    for (double DrawbarN : {5000.0, 20000.0})
    {
        std::vector<FRoutePoint> Points;
        for (const FPoint2& P : S->Route.Points)
            Points.push_back({P.X, P.Y});
        const FDriveCheck C = DriveThrough(Points, 2.0, DrawbarN, 1e9);
        EXPECT_EQ(C.Result.Status, ERouteStatus::Done) << DrawbarN << " N: " << RouteStatusName(C.Result.Status)
                                                       << " " << C.Result.Reason;
        EXPECT_LT(C.EndErrorM, 0.5) << DrawbarN;
        std::printf("f21 with %.0f kN: %s after %.1f s, %.2f m from the last point\n", DrawbarN / 1e3,
                    RouteStatusName(C.Result.Status), C.TimeS, C.EndErrorM);
    }
}

TEST(AcresRouteFollower, FourShortPassesSixMetresApartWithTwentyKilonewtons)
{
    // Four 12 m passes 6 m apart (closer than the Maxxum's turning circle: bulb turns in the headland) at 3 m/s
    // with 20 kN: each pass within 1.0 m, the drive ends done.
    const AcreMap::FBox F = AcreMap::FieldBox(2, 1);
    const double X0 = F.MinX + 60, X1 = X0 + 12, Y = 0.5 * (F.MinY + F.MaxY);
    const FDriveCheck C = DriveThrough({{X0, Y}, {X1, Y}, {X1, Y + 6}, {X0, Y + 6}, {X0, Y + 12}, {X1, Y + 12},
                                        {X1, Y + 18}, {X0, Y + 18}},
                                       3.0, 20000.0, 10.0);
    EXPECT_EQ(C.Result.Status, ERouteStatus::Done) << RouteStatusName(C.Result.Status) << " " << C.Result.Reason;
    for (size_t I = 0; I < C.MaxPassErrorM.size(); I += 2)
    {
        EXPECT_LT(C.MaxPassErrorM[I], 1.0) << "pass " << I / 2;
        EXPECT_GT(C.PassSteps[I], 120 * 12 / 4) << "pass " << I / 2 << ": driven along its 12 m"; // 12 m at <= 4 m/s
        std::printf("pass %zu: %.3f m over %d steps\n", I / 2, C.MaxPassErrorM[I], C.PassSteps[I]);
    }
    EXPECT_LT(C.EndErrorM, 0.5);
}

TEST(AcresRouteFollower, ThereAndBackOnOneLineIsFollowedBothWays)
{
    // Issue 23: a route that turns back on its own line drove straight on past the turn, off the field.
    const AcreMap::FBox F = AcreMap::FieldBox(2, 1);
    const double X0 = F.MinX + 60, X1 = X0 + 30, Y = 0.5 * (F.MinY + F.MaxY);
    const FDriveCheck C = DriveThrough({{X0, Y}, {X1, Y}, {X0, Y}}, 2.0, 0.0, 10.0);
    EXPECT_EQ(C.Result.Status, ERouteStatus::Done) << RouteStatusName(C.Result.Status) << " " << C.Result.Reason;
    ASSERT_EQ(C.MaxPassErrorM.size(), 2u);
    EXPECT_LT(C.MaxPassErrorM[0], 1.0);
    EXPECT_LT(C.MaxPassErrorM[1], 1.0);
    EXPECT_GT(C.PassSteps[0], 120 * 30 / 3); // 30 m each way at 2 m/s or less: both ways driven along the line
    EXPECT_GT(C.PassSteps[1], 120 * 30 / 3);
    EXPECT_LT(C.EndErrorM, 0.5);
    std::printf("there and back: %.3f m out, %.3f m back, end %.2f m\n", C.MaxPassErrorM[0], C.MaxPassErrorM[1],
                C.EndErrorM);
}

// A point beyond MaxRouteCoordinateM is refused: two such points make a route whose length overflows to infinity
// (found by fuzz_route). A point at the limit is a route.
TEST(AcresRouteFollower, PointsBeyondTenThousandKilometresAreRefused)
{
    Acres::FAcresRoute Route;
    std::string Error;
    EXPECT_FALSE(Acres::MakeRoute({{3.0, 1e308}, {300.0, -1e308}}, Route, Error));
    EXPECT_NE(Error.find("km from the origin"), std::string::npos) << Error;
    EXPECT_LT(Error.size(), 120u) << "the coordinate is printed short: " << Error;
    Error.clear();
    ASSERT_TRUE(Acres::MakeRoute({{0.0, 0.0}, {0.0, Acres::MaxRouteCoordinateM}}, Route, Error)) << Error;
    EXPECT_EQ(Route.LengthM(), Acres::MaxRouteCoordinateM);
}
