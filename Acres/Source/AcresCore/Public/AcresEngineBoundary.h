// AcresEngineBoundary.h: the one conversion between the engine's frame and units and the core's.
// Unreal: x forward, y right, z up, centimetres, degrees, yaw clockwise seen from above.
// Core:   x forward (east on maps), y left (north), z up, metres, radians, yaw counter-clockwise.
// The shim calls these functions from one file (AcresVehicle.cpp) and does no other arithmetic on physics values.
#pragma once

namespace Acres
{
struct FCoreVector
{
    double X = 0, Y = 0, Z = 0; ///< [m] core frame
};
struct FEngineVector
{
    double X = 0, Y = 0, Z = 0; ///< [cm] engine frame
};

inline constexpr double EngineUnitsPerMetre = 100.0;

FCoreVector ToCore(const FEngineVector& V);     ///< position or velocity (cm, cm/s -> m, m/s)
FEngineVector ToEngine(const FCoreVector& V);   ///< force stays a force: use ForceToEngine
FEngineVector ForceToEngine(const FCoreVector& ForceN); ///< [N] -> [kg cm/s^2] (Unreal's force unit)
double YawToCore(double EngineYawDeg);          ///< [deg clockwise] -> [rad counter-clockwise]
double YawToEngine(double CoreYawRad);
/// [deg, + nose up] (FRotator::Pitch) -> [rad] about the core's y axis, right-handed (+ nose down).
double PitchToCore(double EnginePitchDeg);
/// [deg, + right side down] (FRotator::Roll) -> [rad] about the core's x axis, right-handed (+ left side up, which is
/// the same motion).
double RollToCore(double EngineRollDeg);
/// [rad/s] engine (the left-handed frame: the same formulas as right-handed ones) -> core. The y flip is a
/// reflection, under which an angular velocity (an axial vector) turns into -M w: (-w_x, w_y, -w_z).
FCoreVector AngularVelocityToCore(double EngineXRadS, double EngineYRadS, double EngineZRadS);
/// [N m] core -> [kg cm^2/s^2] engine. A torque is an axial vector like the angular velocity: (-t_x, t_y, -t_z),
/// times 100^2; it is the engine's FVector::CrossProduct of the converted arm and force.
FEngineVector TorqueToEngine(const FCoreVector& TorqueNm);
/// Principal moments of inertia [kg m^2] about x, y, z -> [kg cm^2] (the y flip keeps a diagonal tensor's values).
FEngineVector InertiaToEngine(const FCoreVector& PrincipalKgM2);
/// 1 / I of each principal moment (Chaos keeps both); 0 for a moment of 0.
FEngineVector InverseInertia(const FEngineVector& Principal);
} // namespace Acres
