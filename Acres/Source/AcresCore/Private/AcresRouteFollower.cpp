// AcresRouteFollower.cpp: pure pursuit on a polyline, the speed held by throttle in a chosen gear (AcresRouteFollower.h).
#include "AcresRouteFollower.h"

#include "AcresSimModel.h" // Pi

#include <algorithm>
#include <cmath>

namespace Acres
{
namespace
{
double WrapAngle(double A)
{
    return std::remainder(A, 2.0 * Pi);
}

double SegmentHeading(const FAcresRoute& Route, size_t I)
{
    const FRoutePoint& A = Route.Points[I];
    const FRoutePoint& B = Route.Points[I + 1];
    return std::atan2(B.YM - A.YM, B.XM - A.XM);
}
} // namespace

bool MakeRoute(const std::vector<FRoutePoint>& Points, FAcresRoute& Out, std::string& Error)
{
    Out = FAcresRoute{};
    for (const FRoutePoint& P : Points)
    {
        if (!std::isfinite(P.XM) || !std::isfinite(P.YM))
        {
            Error = "a route point is not a finite number";
            return false;
        }
        if (!Out.Points.empty() && std::hypot(P.XM - Out.Points.back().XM, P.YM - Out.Points.back().YM) < 0.01)
            continue; // a repeated point would give a segment without a heading
        Out.Points.push_back(P);
    }
    if (Out.Points.size() < 2)
    {
        Error = "a route needs at least two distinct points (1 cm apart or more)";
        return false;
    }
    Out.DistanceM.assign(Out.Points.size(), 0.0);
    Out.TurnRad.assign(Out.Points.size(), 0.0);
    for (size_t I = 1; I < Out.Points.size(); ++I)
        Out.DistanceM[I] = Out.DistanceM[I - 1] + std::hypot(Out.Points[I].XM - Out.Points[I - 1].XM,
                                                             Out.Points[I].YM - Out.Points[I - 1].YM);
    for (size_t I = 1; I + 1 < Out.Points.size(); ++I)
        Out.TurnRad[I] = std::abs(WrapAngle(SegmentHeading(Out, I) - SegmentHeading(Out, I - 1)));
    return true;
}

FRoutePoint RoutePointAt(const FAcresRoute& Route, double S, double* HeadingRad)
{
    const size_t Last = Route.Points.size() - 1;
    size_t I = static_cast<size_t>(std::upper_bound(Route.DistanceM.begin(), Route.DistanceM.end(), S) -
                                   Route.DistanceM.begin());
    I = std::clamp<size_t>(I, 1, Last) - 1; // the segment I .. I + 1 that holds S
    const double Length = Route.DistanceM[I + 1] - Route.DistanceM[I];
    const double T = std::clamp((S - Route.DistanceM[I]) / Length, 0.0, 1.0);
    const FRoutePoint& A = Route.Points[I];
    const FRoutePoint& B = Route.Points[I + 1];
    if (HeadingRad)
        *HeadingRad = SegmentHeading(Route, I);
    return {A.XM + T * (B.XM - A.XM), A.YM + T * (B.YM - A.YM)};
}

double DistanceToSegment(const FAcresRoute& Route, size_t I, double X, double Y, double* FootDistanceM)
{
    const FRoutePoint& A = Route.Points[I];
    const FRoutePoint& B = Route.Points[I + 1];
    const double Dx = B.XM - A.XM, Dy = B.YM - A.YM;
    const double Length = Route.DistanceM[I + 1] - Route.DistanceM[I];
    const double T = std::clamp(((X - A.XM) * Dx + (Y - A.YM) * Dy) / (Length * Length), 0.0, 1.0);
    if (FootDistanceM)
        *FootDistanceM = Route.DistanceM[I] + T * Length;
    return std::hypot(X - (A.XM + T * Dx), Y - (A.YM + T * Dy));
}

double GearTopSpeedMS(const FDrivelineParameters& D, int Gear, double RearRadiusM, double TreadAllowance,
                      double WorkingShare)
{
    if (Gear < 0 || Gear >= static_cast<int>(D.GearRatios.size()))
        return 0.0;
    // Travel speed = engine speed / ratio * rolling radius / (tread speed over travel speed).
    return WorkingShare * D.RatedSpeedRadS / D.GearRatios[static_cast<size_t>(Gear)] * RearRadiusM / TreadAllowance;
}

int ChooseGear(const FDrivelineParameters& D, double RearRadiusM, double SpeedMS, double TreadAllowance,
               double WorkingShare)
{
    int Best = -1;
    for (int G = 0; G < static_cast<int>(D.GearRatios.size()); ++G)
        if (GearTopSpeedMS(D, G, RearRadiusM, TreadAllowance, WorkingShare) >= SpeedMS &&
            (Best < 0 || D.GearRatios[static_cast<size_t>(G)] > D.GearRatios[static_cast<size_t>(Best)]))
            Best = G;
    return Best;
}

FRouteFollowerParams MakeRouteFollowerParams(const FVehicleParameters& V, double SpeedMS, int Gear)
{
    FRouteFollowerParams P;
    P.WheelbaseM = V.WheelbaseM;
    P.RearAxleBehindCgM = -V.WheelForwardOfCgM(RL);
    P.SpeedMS = SpeedMS;
    P.HeadlandSpeedMS = std::min(P.HeadlandSpeedMS, SpeedMS);
    P.Kind = V.Driveline.Kind;
    P.IdleSpeedRadS = V.Driveline.IdleSpeedRadS;
    P.HighIdleSpeedRadS = V.Driveline.HighIdleSpeedRadS;
    P.RearRadiusM = 0.96 * V.Rear.Tyre.RadiusM; // the loaded rolling radius of a radial tyre, about 96 % of r
    if (P.Kind == EDrivelineKind::Powershift)
    {
        P.Gear = Gear >= 0 ? Gear : ChooseGear(V.Driveline, P.RearRadiusM, SpeedMS, P.TreadSpeedAllowance);
        P.GearRatio = P.Gear >= 0 && P.Gear < static_cast<int>(V.Driveline.GearRatios.size())
                          ? V.Driveline.GearRatios[static_cast<size_t>(P.Gear)]
                          : 0.0;
    }
    else
        P.Gear = 0, P.GearRatio = 0.0; // the CVT has no gears: the throttle alone holds the speed
    return P;
}

double StuckSpeedMS(const FRouteFollowerParams& P)
{
    return std::max(0.05, P.StuckSpeedShare * P.SpeedMS);
}

const char* RouteStatusName(ERouteStatus S)
{
    switch (S)
    {
    case ERouteStatus::Driving: return "driving";
    case ERouteStatus::Done: return "done";
    case ERouteStatus::OffRoute: return "off the route";
    case ERouteStatus::Stuck: return "stuck";
    }
    return "?";
}

FRouteFollowerOutput UpdateRouteFollower(const FRouteFollowerParams& P, const FAcresRoute& Route,
                                         const FRouteFollowerInput& In, FRouteFollowerState& State)
{
    FRouteFollowerOutput Out;
    const double Cy = std::cos(In.YawRad), Sy = std::sin(In.YawRad);
    const double Xr = In.XM - P.RearAxleBehindCgM * Cy, Yr = In.YM - P.RearAxleBehindCgM * Sy;
    const double Speed = std::max(0.0, In.SpeedMS);
    const double Lookahead = std::clamp(P.LookaheadMinM + P.LookaheadTimeS * Speed, P.LookaheadMinM, P.LookaheadMaxM);
    Out.LookaheadM = Lookahead;

    // Projection of the rear axle on the path: the nearest segment from the current one up to a lookahead ahead
    // (the segment index only moves forward, so a vehicle between two passes 6 m apart keeps to its own pass).
    const size_t Segments = Route.Points.size() - 1;
    double Best = DistanceToSegment(Route, State.Segment, Xr, Yr, &State.ProgressM);
    for (size_t I = State.Segment + 1; I < Segments && Route.DistanceM[I] <= State.ProgressM + Lookahead; ++I)
    {
        double Foot = 0.0;
        const double D = DistanceToSegment(Route, I, Xr, Yr, &Foot);
        if (D < Best)
            Best = D, State.Segment = I, State.ProgressM = Foot;
    }
    {
        double Heading = 0.0;
        const FRoutePoint Foot = RoutePointAt(Route, State.ProgressM, &Heading);
        State.CrossTrackM = -(Xr - Foot.XM) * std::sin(Heading) + (Yr - Foot.YM) * std::cos(Heading);
    }
    const double Remaining = Route.LengthM() - State.ProgressM;

    // The goal point L_d ahead on the path; past the end, on the last segment's extension (so the heading holds
    // while the vehicle stops).
    const double GoalS = State.ProgressM + Lookahead;
    double EndHeading = 0.0;
    Out.Goal = RoutePointAt(Route, GoalS, &EndHeading);
    if (GoalS > Route.LengthM())
    {
        const double Beyond = GoalS - Route.LengthM();
        Out.Goal.XM += Beyond * std::cos(EndHeading), Out.Goal.YM += Beyond * std::sin(EndHeading);
    }
    // Pure pursuit (Coulter 1992): kappa = 2 sin(alpha) / l, l the distance to the goal; delta = atan(L kappa).
    const double Gx = Out.Goal.XM - Xr, Gy = Out.Goal.YM - Yr;
    const double Alpha = WrapAngle(std::atan2(Gy, Gx) - In.YawRad);
    const double Kappa = 2.0 * std::sin(Alpha) / std::max(1e-3, std::hypot(Gx, Gy));
    const double Wanted = std::clamp(std::atan(P.WheelbaseM * Kappa), -P.MaxSteerRad, P.MaxSteerRad);
    const double MaxChange = P.SteerRateRadS * In.DtS;
    State.SteerRad += std::clamp(Wanted - State.SteerRad, -MaxChange, MaxChange);
    Out.SteerRad = State.SteerRad;

    // The speed asked here: slow for corners ahead and for the end, v = sqrt(v_c^2 + 2 a d).
    double Target = P.SpeedMS;
    const double Reach = P.SpeedMS * P.SpeedMS / (2.0 * P.DecelerationMS2) + Lookahead + 5.0;
    // Only corners ahead of the projection count: one passed is left to the rule on alpha below (a corner kept
    // after it was passed held the headland speed along the whole next pass).
    for (size_t I = State.Segment; I < Route.Points.size() && Route.DistanceM[I] <= State.ProgressM + Reach; ++I)
        if (Route.TurnRad[I] > P.CornerAngleRad && Route.DistanceM[I] >= State.ProgressM)
        {
            // Slow from before the turn begins (the goal reaches the corner a lookahead early) until it is made.
            const double Distance = Route.DistanceM[I] - State.ProgressM - Lookahead;
            Target = std::min(Target, std::sqrt(P.HeadlandSpeedMS * P.HeadlandSpeedMS +
                                                2.0 * P.DecelerationMS2 * std::max(0.0, Distance)));
        }
    if (std::abs(Alpha) > 0.35)
        Target = std::min(Target, P.HeadlandSpeedMS); // still turning onto the path (a corner just passed)
    Target = std::min(Target, std::sqrt(2.0 * P.DecelerationMS2 * std::max(0.0, Remaining - P.StopToleranceM)));
    Out.TargetSpeedMS = Target;

    Out.Controls.Gear = P.Gear;
    const bool bAtEnd = Remaining <= P.StopToleranceM || (Segments - 1 == State.Segment && Remaining < 1.0 &&
                                                          (Gx * Cy + Gy * Sy) < 0.0);
    if (bAtEnd)
    {
        // On the last point: brake, out of gear, and done once stopped.
        Out.Controls.Brake = 1.0;
        Out.Controls.Gear = P.Kind == EDrivelineKind::Powershift ? -1 : P.Gear;
        Out.TargetSpeedMS = 0.0;
        State.SpeedIntegralM = 0.0;
        if (Speed < 0.02)
            State.Status = ERouteStatus::Done;
        return Out;
    }

    // Throttle: the governor's set speed for the speed asked in the gear (feed-forward), plus PI on the speed error
    // in travel speed, turned into throttle by the gear: throttle 0 .. 1 spans idle .. high idle, so one m/s of
    // travel speed is G / (r (w_hi - w_idle)) of throttle.
    const double Error = Target - In.SpeedMS;
    double Forward = 0.0, Gain = P.CvtThrottlePerMS;
    if (P.Kind == EDrivelineKind::Powershift && P.GearRatio > 0.0)
    {
        const double Range = P.HighIdleSpeedRadS - P.IdleSpeedRadS;
        Forward = (P.GearRatio * Target * P.ForwardAllowance / P.RearRadiusM - P.IdleSpeedRadS) / Range;
        Gain = P.GearRatio / (P.RearRadiusM * Range);
    }
    else
        Forward = 0.02 * Target; // the CVT: throttle is a share of the engine's power
    const double Unclamped = Forward + Gain * (P.SpeedGain * Error + P.SpeedIntegralPerS * State.SpeedIntegralM);
    Out.Controls.Throttle = std::clamp(Unclamped, 0.0, 1.0);
    // Anti-windup: integrate only while the throttle is not held at a limit by the same error; the integral's share
    // of the throttle stays within +-0.5.
    const double IntegralLimitM = 0.5 / (Gain * P.SpeedIntegralPerS);
    // Conditional integration as well: only within IntegralBandMS of the speed asked, so that the acceleration
    // from rest winds nothing up (at 6 m/s that overshot to 6.37 m/s and held 6.12 on average over 250 m).
    if ((Unclamped < 1.0 || Error < 0.0) && (Unclamped > 0.0 || Error > 0.0) && std::abs(Error) < P.IntegralBandMS)
        State.SpeedIntegralM = std::clamp(State.SpeedIntegralM + Error * In.DtS, -IntegralLimitM, IntegralLimitM);
    if (Error < -0.2)
        Out.Controls.Brake = std::clamp(P.BrakeGainPerMS * (-Error - 0.2), 0.0, 1.0);

    // A route that cannot be followed ends the drive.
    if (std::abs(State.CrossTrackM) > P.MaxCrossTrackM)
        State.Status = ERouteStatus::OffRoute;
    State.StuckS = Out.Controls.Throttle >= 0.99 && Speed < StuckSpeedMS(P) ? State.StuckS + In.DtS : 0.0;
    if (State.StuckS >= P.StuckTimeS)
        State.Status = ERouteStatus::Stuck;
    return Out;
}
} // namespace Acres
