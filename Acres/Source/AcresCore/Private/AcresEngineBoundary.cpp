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
} // namespace Acres
