#include "AcresSimModel.h"

namespace Acres
{
double Slip(double TreadSpeedMS, double VxMS)
{
    const double Scale = std::max({SlipSpeedFloorMS, std::abs(TreadSpeedMS), std::abs(VxMS)});
    return (TreadSpeedMS - VxMS) / Scale;
}

double SlipAngle(double VyMS, double VxMS)
{
    return std::atan2(VyMS, std::max(SlipSpeedFloorMS, std::abs(VxMS)));
}
} // namespace Acres
