// AcresRouteFollower.h: the driver that follows a route (a polyline of waypoints), for the headless host, the
// tools and the game's AI. One small component: params (constant), state (progress, integrator, steering), and a
// pure update that turns the vehicle's pose and speed into steering, throttle, brake and gear.
//
// Steering: pure pursuit (Coulter 1992, "Implementation of the Pure Pursuit Path Tracking Algorithm", CMU-RI-TR-92-01):
// the goal point lies a lookahead distance L_d ahead of the vehicle's projection on the path (on the path, not at the
// next corner); the arc through the rear axle and the goal has the curvature kappa = 2 sin(alpha) / L_d, alpha the
// goal's bearing from the heading; the front wheels take delta = atan(wheelbase * kappa) (bicycle model).
// Speed: the gear is chosen once for the speed asked and the load (ChooseGearForLoad: the gear that holds the speed
// with the engine below rated speed when it pulls the load, else a slower one at its top speed), then the throttle
// (the governor's set speed) holds the speed by feed-forward plus PI; the brake acts when the vehicle runs too
// fast. Turns: the speed asked falls to the headland speed before a corner of more than CornerAngleRad or a planned
// turn, within the distance that a gentle deceleration needs; turns tighter than the turning circle are planned
// beforehand (PlanRouteTurns: Dubins paths, bulbs for close passes). At the route's end the vehicle creeps onto its
// last point and stops there (Done); no progress along the route for StuckTimeS is Stuck. This is this project's
// design (the spec has no driver): Docs/Outputs.md, "The driver".
#pragma once

#include "AcresConfig.h"
#include "AcresVehicleModel.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace Acres
{
struct FRoutePoint
{
    double XM = 0.0, YM = 0.0;          ///< [m] world frame (x east, y north)
};

/// A route ready to follow: the points without repeats, the path length at each point and the turn at each.
struct FAcresRoute
{
    std::vector<FRoutePoint> Points;
    std::vector<double> DistanceM;      ///< [m] path length from the first point to each point
    std::vector<double> TurnRad;        ///< [rad] |heading change| at each point (0 at the ends)
    std::vector<uint8_t> PlannedTurn;   ///< 1 on the points of a headland turn planned by PlanRouteTurns, else 0
    double LengthM() const { return DistanceM.empty() ? 0.0 : DistanceM.back(); }
};

/// Route files (Docs/Outputs.md, "Route files"): one point "x,y" [m] a line (two numbers, one comma, spaces around
/// them allowed), blank lines and lines starting with '#' skipped, and a first line that is exactly "x,y" or
/// "x_m,y_m" skipped as the header. Anything else (a third column, trailing letters, "120.5.3", a second point on
/// the line, a header below line 1, a NUL byte, more than MaxRoutePoints points) is refused: false, with
/// "line N: ..." in Error. Numbers are read locale-free (std::from_chars).
inline constexpr size_t MaxRoutePoints = 100000;
inline constexpr double MaxRouteCoordinateM = 1e7; ///< [m] |x| and |y| of a route point at most (10,000 km)
inline constexpr size_t MaxRouteFileBytes = 4u << 20; ///< [bytes] a route file larger than this is refused unread
bool ParseRoutePoints(std::string_view Text, std::vector<FRoutePoint>& Out, std::string& Error);
/// Builds a route: drops repeated points (closer than 1 cm); false with a message when fewer than two points remain
/// or a coordinate is not finite or beyond MaxRouteCoordinateM.
bool MakeRoute(const std::vector<FRoutePoint>& Points, FAcresRoute& Out, std::string& Error);
/// A pose for the turn planner: position [m] and heading [rad, from x towards y].
struct FRoutePose
{
    double XM = 0.0, YM = 0.0, YawRad = 0.0;
};
/// The shortest forward path from A to B with turns of radius RadiusM (Dubins 1957; the six words LSL, RSR, LSR,
/// RSL, RLR, LRL in the closed forms of Shkel & Lumelsky 2001), sampled every StepM or closer: the points after A,
/// ending exactly on B. Returns its length [m].
double DubinsPath(const FRoutePose& A, const FRoutePose& B, double RadiusM, double StepM, std::vector<FRoutePoint>& Out);
/// Plans the turns the vehicle cannot make as drawn: a corner sharper than CornerAngleRad whose arc of TurnRadiusM
/// does not fit its legs, or corners joined by legs shorter than 2 TurnRadiusM (a headland turn between passes
/// closer than a turning circle, or a route that turns back on its own line), is replaced by a run-out of RunM
/// beyond the corner along the incoming pass, a Dubins path of TurnRadiusM (a bulb when the passes are close), and
/// a run-in of RunM onto the outgoing pass. Out marks the planned points (PlannedTurn).
bool PlanRouteTurns(const FAcresRoute& Given, double TurnRadiusM, double RunM, FAcresRoute& Out, std::string& Error,
                    double CornerAngleRad = 0.5);

/// The point at path length S (clamped to the route) and the heading of its segment [rad].
FRoutePoint RoutePointAt(const FAcresRoute& Route, double DistanceM, double* HeadingRad = nullptr);
/// The distance from a point to the route's segment Index (Index .. Index + 1) [m], and its path length at the foot.
double DistanceToSegment(const FAcresRoute& Route, size_t Index, double X, double Y, double* FootDistanceM = nullptr);

struct FRouteFollowerParams
{
    // Vehicle geometry (from the vehicle's config).
    double WheelbaseM = 2.642;          ///< [m]
    double RearAxleBehindCgM = 1.057;   ///< [m] the pure-pursuit reference point is the rear axle
    double MaxSteerRad = 0.6;           ///< [rad] steering lock of the front wheels
    double SteerRateRadS = 0.8;         ///< [rad/s] how fast the driver turns the wheels
    // Pure pursuit.
    double LookaheadMinM = 3.0;         ///< [m] L_d = clamp(LookaheadMinM + LookaheadTimeS * v, min, max)
    double LookaheadTimeS = 0.6;        ///< [s]
    double LookaheadMaxM = 8.0;         ///< [m]
    // Speed.
    double SpeedMS = 2.0;               ///< [m/s] asked for on the straight parts
    double HeadlandSpeedMS = 1.2;       ///< [m/s] through corners (a tractor slows for its headland turn)
    double CornerAngleRad = 0.5;        ///< [rad] a turn sharper than this is a corner (28.6 deg)
    double DecelerationMS2 = 0.5;       ///< [m/s^2] planned slowing before corners and the end
    double SpeedGain = 1.0;             ///< [-] P: travel speed the governor's set speed adds per m/s of error
    double SpeedIntegralPerS = 1.0;     ///< [1/s] I: the same per m of accumulated speed error
    double IntegralBandMS = 0.5;        ///< [m/s] the integral acts only this close to the speed asked, or below it
                                        ///< while the vehicle no longer speeds up (a load holds it back)
    double SpeedingUpMS2 = 0.05;        ///< [m/s^2] an acceleration below this is no longer speeding up
    double CvtThrottlePerMS = 0.25;     ///< [1/(m/s)] the CVT's throttle per m/s of set speed (no gear to scale by)
    double BrakeGainPerMS = 0.8;        ///< [1/(m/s)] brake per m/s above the speed asked (beyond 0.2 m/s)
    // The driveline (a gear only for a powershift).
    EDrivelineKind Kind = EDrivelineKind::Powershift;
    double IdleSpeedRadS = 89.0, HighIdleSpeedRadS = 246.1; ///< [rad/s] the governor's range (throttle 0 .. 1)
    double RearRadiusM = 0.87;          ///< [m] rolling radius of the driven rear wheels
    double TreadSpeedAllowance = 1.08;  ///< [-] tread speed over travel speed the gear choice allows (slip, droop)
    double ForwardAllowance = 1.03;     ///< [-] the same for the throttle's feed-forward (light slip and droop)
    int Gear = 4;                       ///< index into the gear ratios (Powershift), chosen by ChooseGear
    double GearRatio = 80.2;            ///< [-] of that gear
    double CreepSpeedMS = 0.3;          ///< [m/s] the speed asked never falls below this before the last point
    double TurnRadiusM = 5.4;           ///< [m] radius of the planned headland turns (1.4 x the steering's smallest)
    // When the route cannot be followed.
    double MaxCrossTrackM = 8.0;        ///< [m] farther from the path than this: failed
    double StuckTimeS = 15.0;           ///< [s] less than StuckProgressM of progress along the route this long: stuck
    double StuckProgressM = 0.5;        ///< [m]
    double StopToleranceM = 0.3;        ///< [m] the end point counts as reached within this
};

/// The slowest gear (highest ratio) in which SpeedMS is reached with the engine at or below WorkingShare of its
/// rated speed, with the tread speed allowance for slip; -1 when no gear is fast enough.
int ChooseGear(const FDrivelineParameters& Driveline, double RearRadiusM, double SpeedMS, double TreadAllowance = 1.08,
               double WorkingShare = 0.9);
/// The highest travel speed gear Gear holds by that rule [m/s].
double GearTopSpeedMS(const FDrivelineParameters& Driveline, int Gear, double RearRadiusM, double TreadAllowance = 1.08,
                      double WorkingShare = 0.9);
/// The pull at the driven wheels in gear Gear at travel speed SpeedMS [N]: the full-load torque at the engine speed
/// G v a / r (a the tread speed allowance for slip), times G eta / r; 0 when that engine speed is beyond rated.
double GearPullN(const FDrivelineParameters& Driveline, int Gear, double RearRadiusM, double SpeedMS,
                 double TreadAllowance = 1.08);
/// The gear for a load: the gear that holds the speed asked (ChooseGear) when it pulls LoadN with the margin; else
/// the fastest slower gear that does, driven at its top speed. bHolds false: no gear pulls the load (the slowest).
struct FLoadGearChoice
{
    int Gear = -1;                      ///< -1: no gear reaches the speed asked
    double SpeedMS = 0.0;               ///< [m/s] the speed driven: the speed asked, or the gear's top speed
    double PullN = 0.0;                 ///< [N] GearPullN of the gear at that speed
    int SpeedGear = -1;                 ///< the gear for the speed alone (ChooseGear)
    double SpeedGearPullN = 0.0;        ///< [N] its pull at the speed asked
    bool bHolds = false;                ///< PullN >= Margin x LoadN
};
FLoadGearChoice ChooseGearForLoad(const FDrivelineParameters& Driveline, double RearRadiusM, double SpeedMS,
                                  double LoadN, double Margin = 1.1, double TreadAllowance = 1.08);
/// The load the driveline pulls on a route [N]: the implement's draft, the rolling resistance (Brixius's motion
/// resistance ratio MR/W = 1/B_n + 0.04 + 0.5 s / sqrt(B_n) at s = 0.1 for each axle at its static load, ASABE
/// D497.7; 0.04 of the weight on hard ground, ConeIndexPa <= 0) and the grade (m g sin(atan(grade))).
struct FRouteLoad
{
    double DraftN = 0.0, RollingN = 0.0, GradeN = 0.0;
    double TotalN() const { return DraftN + RollingN + GradeN; }
};
FRouteLoad RouteLoad(const FVehicleParameters& Vehicle, double DraftN, double ConeIndexPa, double Grade = 0.0);

/// The params of a vehicle: its geometry and driveline, the speed asked and the gear (Gear < 0: none yet).
FRouteFollowerParams MakeRouteFollowerParams(const FVehicleParameters& Vehicle, double SpeedMS, int Gear);

enum class ERouteStatus
{
    Driving,
    Done,           ///< stopped on the last point
    OffRoute,       ///< farther from the path than MaxCrossTrackM
    Stuck,          ///< less than StuckProgressM of progress in StuckTimeS
};
const char* RouteStatusName(ERouteStatus Status);

struct FRouteFollowerState
{
    size_t Segment = 0;                 ///< the segment the vehicle is on (only moves forward)
    double ProgressM = 0.0;             ///< [m] path length of the vehicle's projection
    double CrossTrackM = 0.0;           ///< [m] distance to the path, + left of it
    double SpeedIntegralM = 0.0;        ///< [m] integral of the speed error
    double LastSpeedMS = 0.0;           ///< [m/s] the speed of the last update (is the vehicle still speeding up?)
    double SteerRad = 0.0;              ///< [rad] the wheels' angle last step
    double StuckS = 0.0;                ///< [s] time since the progress last grew by StuckProgressM
    double ProgressMarkM = 0.0;         ///< [m] the progress at that time
    ERouteStatus Status = ERouteStatus::Driving;
};

struct FRouteFollowerInput
{
    double XM = 0.0, YM = 0.0;          ///< [m] the CG in the world frame
    double YawRad = 0.0;                ///< [rad] heading, from x towards y
    double SpeedMS = 0.0;               ///< [m/s] forward speed
    double DtS = DefaultStepS;          ///< [s]
};

struct FRouteFollowerOutput
{
    FDriveControls Controls;            ///< throttle, brake, gear
    double SteerRad = 0.0;              ///< [rad] front wheels, + left
    double TargetSpeedMS = 0.0;         ///< [m/s] the speed asked at this point of the route
    double LookaheadM = 0.0;            ///< [m] L_d
    FRoutePoint Goal;                   ///< the pure-pursuit goal point
};

/// One step of the driver: pure pursuit on the path, the speed held by throttle (and brake) in the gear, slow for
/// corners, a stop on the last point. Updates State (progress, integral, steering, status).
FRouteFollowerOutput UpdateRouteFollower(const FRouteFollowerParams& Params, const FAcresRoute& Route,
                                         const FRouteFollowerInput& In, FRouteFollowerState& State);
} // namespace Acres
