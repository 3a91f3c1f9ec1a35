#include "AcresSimModel.h"

namespace Acres
{
FValueSlope SlipAndSlope(double TreadSpeedMS, double VxMS, double TreadSpeedSlope)
{
    // d/dx of (w r - v) / D, D = max(0.2, |w r|, |v|): D follows |w r| where that is the largest.
    const double D = std::max({SlipSpeedFloorMS, std::abs(TreadSpeedMS), std::abs(VxMS)});
    const double Sign = TreadSpeedMS > 0.0 ? 1.0 : (TreadSpeedMS < 0.0 ? -1.0 : 0.0);
    const double DScale =
        std::abs(TreadSpeedMS) >= D ? (TreadSpeedMS - VxMS) * TreadSpeedSlope * Sign / (D * D) : 0.0;
    return {(TreadSpeedMS - VxMS) / D, TreadSpeedSlope / D - DScale};
}

double SlipAngle(double VyMS, double VxMS)
{
    return std::atan2(VyMS, std::max(SlipSpeedFloorMS, std::abs(VxMS)));
}
} // namespace Acres
