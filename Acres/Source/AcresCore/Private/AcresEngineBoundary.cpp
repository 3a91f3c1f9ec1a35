#include "AcresEngineBoundary.h"

#include "AcresSimModel.h"

namespace Acres
{
FCoreVector ToCore(const FEngineVector& V)
{
    return {V.X / EngineUnitsPerMetre, -V.Y / EngineUnitsPerMetre, V.Z / EngineUnitsPerMetre};
}

FEngineVector ToEngine(const FCoreVector& V)
{
    return {V.X * EngineUnitsPerMetre, -V.Y * EngineUnitsPerMetre, V.Z * EngineUnitsPerMetre};
}

FEngineVector ForceToEngine(const FCoreVector& F)
{
    // 1 N = 1 kg m/s^2 = 100 kg cm/s^2, and the y axis flips.
    return {F.X * EngineUnitsPerMetre, -F.Y * EngineUnitsPerMetre, F.Z * EngineUnitsPerMetre};
}

double YawToCore(double EngineYawDeg) { return -DegToRad(EngineYawDeg); }
double YawToEngine(double CoreYawRad) { return -RadToDeg(CoreYawRad); }
double PitchToCore(double EnginePitchDeg) { return -DegToRad(EnginePitchDeg); }
double RollToCore(double EngineRollDeg) { return DegToRad(EngineRollDeg); }

FCoreVector AngularVelocityToCore(double X, double Y, double Z) { return {-X, Y, -Z}; }

FEngineVector TorqueToEngine(const FCoreVector& T)
{
    constexpr double Scale = EngineUnitsPerMetre * EngineUnitsPerMetre; // 1 N m = 10^4 kg cm^2/s^2
    return {-T.X * Scale, T.Y * Scale, -T.Z * Scale};
}

FEngineVector InertiaToEngine(const FCoreVector& I)
{
    constexpr double Scale = EngineUnitsPerMetre * EngineUnitsPerMetre;
    return {I.X * Scale, I.Y * Scale, I.Z * Scale};
}

FEngineVector InverseInertia(const FEngineVector& I)
{
    const auto Inv = [](double V) { return V > 0.0 ? 1.0 / V : 0.0; };
    return {Inv(I.X), Inv(I.Y), Inv(I.Z)};
}
} // namespace Acres
