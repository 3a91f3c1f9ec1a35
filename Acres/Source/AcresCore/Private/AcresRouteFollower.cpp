// AcresRouteFollower.cpp: pure pursuit on a polyline, the speed held by throttle in a chosen gear (AcresRouteFollower.h).
#include "AcresRouteFollower.h"

#include "AcresSimModel.h" // Pi

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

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

namespace
{
std::string_view Trim(std::string_view S)
{
    while (!S.empty() && (S.front() == ' ' || S.front() == '\t'))
        S.remove_prefix(1);
    while (!S.empty() && (S.back() == ' ' || S.back() == '\t'))
        S.remove_suffix(1);
    return S;
}

// A whole field as one finite number (locale-free), or false.
bool ParseNumber(std::string_view Field, double& Value)
{
    Field = Trim(Field);
    if (Field.empty())
        return false;
    const char* End = Field.data() + Field.size();
    const auto [Ptr, Ec] = std::from_chars(Field.data(), End, Value);
    return Ec == std::errc() && Ptr == End && std::isfinite(Value);
}

// The line as echoed in a message: at most 40 characters, control characters as '?'.
std::string Echo(std::string_view Line)
{
    std::string E(Line.substr(0, 40));
    for (char& C : E)
        if (static_cast<unsigned char>(C) < 0x20 || C == 0x7f)
            C = '?';
    return Line.size() > 40 ? E + "..." : E;
}

bool BuildRoute(const std::vector<FRoutePoint>& Points, const std::vector<uint8_t>* Planned, FAcresRoute& Out,
                std::string& Error)
{
    Out = FAcresRoute{};
    for (size_t I = 0; I < Points.size(); ++I)
    {
        const FRoutePoint& P = Points[I];
        if (!std::isfinite(P.XM) || !std::isfinite(P.YM))
        {
            Error = "a route point is not a finite number";
            return false;
        }
        if (std::abs(P.XM) > MaxRouteCoordinateM || std::abs(P.YM) > MaxRouteCoordinateM)
        {
            // Beyond any map: its distances would overflow to infinity (found by fuzz_route).
            char Text[96];
            std::snprintf(Text, sizeof Text, "a route point (%.6g, %.6g) is more than %.0f km from the origin", P.XM,
                          P.YM, MaxRouteCoordinateM / 1000.0);
            Error = Text;
            return false;
        }
        const uint8_t Flag = Planned ? (*Planned)[I] : 0;
        if (!Out.Points.empty() && std::hypot(P.XM - Out.Points.back().XM, P.YM - Out.Points.back().YM) < 0.01)
        {
            Out.PlannedTurn.back() = std::max(Out.PlannedTurn.back(), Flag);
            continue; // a repeated point would give a segment without a heading
        }
        Out.Points.push_back(P);
        Out.PlannedTurn.push_back(Flag);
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

double Mod2Pi(double A)
{
    return A - 2.0 * Pi * std::floor(A / (2.0 * Pi));
}

enum class ETurn { L, S, R };
struct FDubinsWord
{
    ETurn Kinds[3];
    double Lengths[3]; // normalised by the radius (arcs in rad)
    bool bValid = false;
};

// The six words for the normalised problem: start heading Alpha, goal at (D, 0) with heading Beta (Shkel & Lumelsky
// 2001, with the conventions of A. Walker's dubins.c).
std::array<FDubinsWord, 6> DubinsWords(double D, double Alpha, double Beta)
{
    const double Sa = std::sin(Alpha), Sb = std::sin(Beta), Ca = std::cos(Alpha), Cb = std::cos(Beta);
    const double Cab = std::cos(Alpha - Beta);
    std::array<FDubinsWord, 6> W{};
    using enum ETurn;
    {   // LSL
        const double P2 = 2.0 + D * D - 2.0 * Cab + 2.0 * D * (Sa - Sb);
        const double T = std::atan2(Cb - Ca, D + Sa - Sb);
        W[0] = {{L, S, L}, {Mod2Pi(T - Alpha), std::sqrt(std::max(0.0, P2)), Mod2Pi(Beta - T)}, P2 >= 0.0};
    }
    {   // RSR
        const double P2 = 2.0 + D * D - 2.0 * Cab + 2.0 * D * (Sb - Sa);
        const double T = std::atan2(Ca - Cb, D - Sa + Sb);
        W[1] = {{R, S, R}, {Mod2Pi(Alpha - T), std::sqrt(std::max(0.0, P2)), Mod2Pi(T - Beta)}, P2 >= 0.0};
    }
    {   // LSR
        const double P2 = -2.0 + D * D + 2.0 * Cab + 2.0 * D * (Sa + Sb);
        const double P = std::sqrt(std::max(0.0, P2));
        const double T = std::atan2(-Ca - Cb, D + Sa + Sb) - std::atan2(-2.0, P);
        W[2] = {{L, S, R}, {Mod2Pi(T - Alpha), P, Mod2Pi(T - Mod2Pi(Beta))}, P2 >= 0.0};
    }
    {   // RSL
        const double P2 = -2.0 + D * D + 2.0 * Cab - 2.0 * D * (Sa + Sb);
        const double P = std::sqrt(std::max(0.0, P2));
        const double T = std::atan2(Ca + Cb, D - Sa - Sb) - std::atan2(2.0, P);
        W[3] = {{R, S, L}, {Mod2Pi(Alpha - T), P, Mod2Pi(Beta - T)}, P2 >= 0.0};
    }
    {   // RLR
        const double C = (6.0 - D * D + 2.0 * Cab + 2.0 * D * (Sa - Sb)) / 8.0;
        const double Phi = std::atan2(Ca - Cb, D - Sa + Sb);
        const double P = Mod2Pi(2.0 * Pi - std::acos(std::clamp(C, -1.0, 1.0)));
        const double T = Mod2Pi(Alpha - Phi + Mod2Pi(P / 2.0));
        W[4] = {{R, L, R}, {T, P, Mod2Pi(Alpha - Beta - T + Mod2Pi(P))}, std::abs(C) <= 1.0};
    }
    {   // LRL
        const double C = (6.0 - D * D + 2.0 * Cab + 2.0 * D * (Sb - Sa)) / 8.0;
        const double Phi = std::atan2(Ca - Cb, D + Sa - Sb);
        const double P = Mod2Pi(2.0 * Pi - std::acos(std::clamp(C, -1.0, 1.0)));
        const double T = Mod2Pi(-Alpha - Phi + P / 2.0);
        W[5] = {{L, R, L}, {T, P, Mod2Pi(Mod2Pi(Beta) - Alpha - T + Mod2Pi(P))}, std::abs(C) <= 1.0};
    }
    return W;
}

// Advances a pose along an arc or a line of length Length [m].
FRoutePose Advance(FRoutePose A, ETurn Kind, double Length, double Radius)
{
    if (Kind == ETurn::S)
        return {A.XM + Length * std::cos(A.YawRad), A.YM + Length * std::sin(A.YawRad), A.YawRad};
    const double Sign = Kind == ETurn::L ? 1.0 : -1.0, Yaw = A.YawRad + Sign * Length / Radius;
    // Left: the centre at R (-sin, cos) from the pose; right: mirrored.
    return {A.XM + Sign * Radius * (std::sin(Yaw) - std::sin(A.YawRad)),
            A.YM - Sign * Radius * (std::cos(Yaw) - std::cos(A.YawRad)), Yaw};
}
} // namespace

bool MakeRoute(const std::vector<FRoutePoint>& Points, FAcresRoute& Out, std::string& Error)
{
    return BuildRoute(Points, nullptr, Out, Error);
}

bool ParseRoutePoints(std::string_view Text, std::vector<FRoutePoint>& Out, std::string& Error)
{
    Out.clear();
    size_t LineNo = 0;
    for (size_t Pos = 0; Pos < Text.size();)
    {
        const size_t End = std::min(Text.find('\n', Pos), Text.size());
        std::string_view Line = Text.substr(Pos, End - Pos);
        Pos = End + 1;
        ++LineNo;
        if (!Line.empty() && Line.back() == '\r')
            Line.remove_suffix(1);
        auto Fail = [&](const std::string& Why) {
            Error = "line " + std::to_string(LineNo) + ": " + Why + " (\"" + Echo(Line) + "\")";
            return false;
        };
        if (Line.find('\0') != std::string_view::npos)
            return Fail("a NUL byte: not a text file");
        if (LineNo == 1 && (Line == "x,y" || Line == "x_m,y_m"))
            continue;
        const std::string_view Body = Trim(Line);
        if (Body.empty() || Body.front() == '#')
            continue;
        if (Body.front() == 'x')
            return Fail("a header is read only as the first line, exactly \"x,y\" or \"x_m,y_m\"");
        const size_t Comma = Body.find(',');
        if (Comma == std::string_view::npos || Body.find(',', Comma + 1) != std::string_view::npos)
            return Fail("must be one point x,y in metres: two numbers and one comma");
        FRoutePoint P;
        if (!ParseNumber(Body.substr(0, Comma), P.XM) || !ParseNumber(Body.substr(Comma + 1), P.YM))
            return Fail("must be one point x,y in metres: two finite numbers and nothing else");
        if (Out.size() >= MaxRoutePoints)
            return Fail("more than " + std::to_string(MaxRoutePoints) + " points");
        Out.push_back(P);
    }
    if (Out.size() < 2)
    {
        Error = "a route needs at least two points, found " + std::to_string(Out.size());
        return false;
    }
    return true;
}

double DubinsPath(const FRoutePose& A, const FRoutePose& B, double Radius, double StepM, std::vector<FRoutePoint>& Out)
{
    const double Dx = B.XM - A.XM, Dy = B.YM - A.YM;
    const double D = std::hypot(Dx, Dy) / Radius;
    const double Theta = D > 1e-12 ? Mod2Pi(std::atan2(Dy, Dx)) : 0.0;
    const auto Words = DubinsWords(D, Mod2Pi(A.YawRad - Theta), Mod2Pi(B.YawRad - Theta));
    const FDubinsWord* Best = nullptr;
    auto Length = [](const FDubinsWord& W) { return W.Lengths[0] + W.Lengths[1] + W.Lengths[2]; };
    for (const FDubinsWord& W : Words)
        if (W.bValid && (!Best || Length(W) < Length(*Best)))
            Best = &W;
    FRoutePose Pose = A;
    for (int K = 0; K < 3; ++K)
    {
        const double Segment = Best->Lengths[K] * Radius;
        const int Steps = std::max(1, static_cast<int>(std::ceil(Segment / StepM)));
        const FRoutePose Start = Pose;
        for (int I = 1; I <= Steps; ++I)
        {
            Pose = Advance(Start, Best->Kinds[K], Segment * I / Steps, Radius);
            Out.push_back({Pose.XM, Pose.YM});
        }
    }
    Out.back() = {B.XM, B.YM}; // the closed form ends on B to rounding
    return Length(*Best) * Radius;
}

bool PlanRouteTurns(const FAcresRoute& Given, double TurnRadiusM, double RunM, FAcresRoute& Out, std::string& Error,
                    double CornerAngleRad)
{
    const std::vector<FRoutePoint>& G = Given.Points;
    const size_t N = G.size();
    auto Leg = [&](size_t I) { return Given.DistanceM[I + 1] - Given.DistanceM[I]; };
    auto Corner = [&](size_t I) { return I > 0 && I + 1 < N && Given.TurnRad[I] > CornerAngleRad; };
    std::vector<FRoutePoint> Points{G[0]};
    std::vector<uint8_t> Planned{0};
    for (size_t I = 1; I < N; ++I)
    {
        if (!Corner(I))
        {
            Points.push_back(G[I]), Planned.push_back(0);
            continue;
        }
        // The turn: this corner and the corners after it joined by legs shorter than two turning radii.
        size_t J = I;
        while (Corner(J + 1) && Leg(J) < 2.0 * TurnRadiusM)
            ++J;
        // A lone corner whose arc fits on its legs (half of a leg shared with another corner) is left as drawn.
        const double In = Corner(I - 1) ? 0.5 * Leg(I - 1) : Leg(I - 1), OutLeg = Corner(I + 1) ? 0.5 * Leg(I) : Leg(I);
        if (J == I && Given.TurnRad[I] < 2.5 && TurnRadiusM * std::tan(0.5 * Given.TurnRad[I]) <= std::min(In, OutLeg))
        {
            Points.push_back(G[I]), Planned.push_back(0);
            continue;
        }
        const double HeadIn = SegmentHeading(Given, I - 1), HeadOut = SegmentHeading(Given, J);
        const FRoutePose A{G[I].XM + RunM * std::cos(HeadIn), G[I].YM + RunM * std::sin(HeadIn), HeadIn};
        const FRoutePose B{G[J].XM - RunM * std::cos(HeadOut), G[J].YM - RunM * std::sin(HeadOut), HeadOut};
        Points.push_back(G[I]), Planned.push_back(0);
        Points.push_back({A.XM, A.YM}), Planned.push_back(1);
        DubinsPath(A, B, TurnRadiusM, 0.5, Points);
        Planned.resize(Points.size(), 1);
        Points.push_back(G[J]), Planned.push_back(0);
        I = J;
    }
    if (Points.size() > 4 * MaxRoutePoints)
    {
        Error = "the planned turns give more than " + std::to_string(4 * MaxRoutePoints) + " points";
        return false;
    }
    return BuildRoute(Points, &Planned, Out, Error);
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

double GearPullN(const FDrivelineParameters& D, int Gear, double RearRadiusM, double SpeedMS, double TreadAllowance)
{
    if (Gear < 0 || Gear >= static_cast<int>(D.GearRatios.size()) || D.TorqueCurve.empty())
        return 0.0;
    const double G = D.GearRatios[static_cast<size_t>(Gear)];
    const double Engine = std::max(D.IdleSpeedRadS, G * SpeedMS * TreadAllowance / RearRadiusM);
    if (Engine > D.RatedSpeedRadS * (1.0 + 1e-9))
        return 0.0;
    // The full-load curve, linear between its points (the governor gives it up to rated speed).
    double Torque = D.TorqueCurve.front().TorqueNm;
    for (size_t I = 1; I < D.TorqueCurve.size(); ++I)
        if (Engine >= D.TorqueCurve[I - 1].SpeedRadS)
        {
            const FEngineCurvePoint &A = D.TorqueCurve[I - 1], &B = D.TorqueCurve[I];
            const double T = std::clamp((Engine - A.SpeedRadS) / (B.SpeedRadS - A.SpeedRadS), 0.0, 1.0);
            Torque = A.TorqueNm + T * (B.TorqueNm - A.TorqueNm);
        }
    return Torque * G * D.Efficiency / RearRadiusM;
}

FLoadGearChoice ChooseGearForLoad(const FDrivelineParameters& D, double RearRadiusM, double SpeedMS, double LoadN,
                                  double Margin, double TreadAllowance)
{
    FLoadGearChoice C;
    C.SpeedGear = ChooseGear(D, RearRadiusM, SpeedMS, TreadAllowance);
    if (C.SpeedGear < 0)
        return C;
    C.SpeedGearPullN = GearPullN(D, C.SpeedGear, RearRadiusM, SpeedMS, TreadAllowance);
    // Slower gears in turn (higher ratios), each at the speed asked or its top speed, until one pulls the load.
    std::vector<int> Order;
    for (int G = 0; G < static_cast<int>(D.GearRatios.size()); ++G)
        if (D.GearRatios[static_cast<size_t>(G)] >= D.GearRatios[static_cast<size_t>(C.SpeedGear)])
            Order.push_back(G);
    std::sort(Order.begin(), Order.end(), [&](int A, int B) { return D.GearRatios[A] < D.GearRatios[B]; });
    for (int G : Order)
    {
        C.Gear = G;
        C.SpeedMS = std::min(SpeedMS, GearTopSpeedMS(D, G, RearRadiusM, TreadAllowance));
        C.PullN = GearPullN(D, G, RearRadiusM, C.SpeedMS, TreadAllowance);
        C.bHolds = C.PullN >= Margin * LoadN;
        if (C.bHolds)
            break;
    }
    return C;
}

FRouteLoad RouteLoad(const FVehicleParameters& V, double DraftN, double ConeIndexPa, double Grade)
{
    FRouteLoad L;
    L.DraftN = DraftN;
    const double Weight = V.MassKg * GravityMS2;
    const double Rear = -V.WheelForwardOfCgM(RL), Front = V.WheelForwardOfCgM(FL);
    const double AxleLoad[2] = {Weight * Rear / (Front + Rear), Weight * Front / (Front + Rear)}; // front, rear
    const FTyreParams* Tyres[2] = {&V.Front.Tyre, &V.Rear.Tyre};
    for (int A = 0; A < 2; ++A)
        L.RollingN += ConeIndexPa > 0.0
                          ? 2.0 * BrixiusTraction(ConeIndexPa, *Tyres[A], 0.5 * AxleLoad[A], 0.1).MotionResistanceRatio *
                                0.5 * AxleLoad[A]
                          : 0.04 * AxleLoad[A];
    L.GradeN = Weight * std::sin(std::atan(Grade));
    return L;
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
    P.TurnRadiusM = 1.4 * V.WheelbaseM / std::tan(P.MaxSteerRad); // room for slip and the driver's lag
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
        if ((Route.TurnRad[I] > P.CornerAngleRad || (I < Route.PlannedTurn.size() && Route.PlannedTurn[I])) &&
            Route.DistanceM[I] >= State.ProgressM)
        {
            // Slow from before the turn begins (the goal reaches the corner a lookahead early) until it is made.
            const double Distance = Route.DistanceM[I] - State.ProgressM - Lookahead;
            Target = std::min(Target, std::sqrt(P.HeadlandSpeedMS * P.HeadlandSpeedMS +
                                                2.0 * P.DecelerationMS2 * std::max(0.0, Distance)));
        }
    if (std::abs(Alpha) > 0.35)
        Target = std::min(Target, P.HeadlandSpeedMS); // still turning onto the path (a corner just passed)
    Target = std::min(Target, std::sqrt(2.0 * P.DecelerationMS2 * std::max(0.0, Remaining - P.StopToleranceM)));
    Target = std::max(Target, std::min(P.CreepSpeedMS, P.SpeedMS)); // creep onto the last point, never stand short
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
    // Below the band too while the vehicle no longer speeds up: a load that holds it far below the speed asked
    // (an implement, mud, the CVT's engagement) would otherwise leave the throttle at its feed-forward.
    const bool bHeldBack = Error > P.IntegralBandMS && (Speed - State.LastSpeedMS) < P.SpeedingUpMS2 * In.DtS;
    State.LastSpeedMS = Speed;
    if ((Unclamped < 1.0 || Error < 0.0) && (Unclamped > 0.0 || Error > 0.0) &&
        (std::abs(Error) < P.IntegralBandMS || bHeldBack))
        State.SpeedIntegralM = std::clamp(State.SpeedIntegralM + Error * In.DtS, -IntegralLimitM, IntegralLimitM);
    if (Error < -0.2)
        Out.Controls.Brake = std::clamp(P.BrakeGainPerMS * (-Error - 0.2), 0.0, 1.0);

    // A route that cannot be followed ends the drive.
    if (std::abs(State.CrossTrackM) > P.MaxCrossTrackM)
        State.Status = ERouteStatus::OffRoute;
    // No progress: the projection has not moved StuckProgressM along the route for StuckTimeS, whatever the controls.
    if (State.ProgressM >= State.ProgressMarkM + P.StuckProgressM)
        State.ProgressMarkM = State.ProgressM, State.StuckS = 0.0;
    else
        State.StuckS += In.DtS;
    if (State.StuckS >= P.StuckTimeS)
        State.Status = ERouteStatus::Stuck;
    return Out;
}
} // namespace Acres
