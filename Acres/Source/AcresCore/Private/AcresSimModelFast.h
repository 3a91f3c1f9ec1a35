// AcresSimModelFast.h: the memo of a cosine and sine, for the vehicle runtime's fast step (its FRuntimeScratch).
#pragma once

#include "AcresSimModel.h"

#include <cstring>

namespace Acres
{
/// FSinCos::Of, computed again only when the angle changes in any bit: a vehicle that drives straight keeps its
/// heading and its steering from step to step, and its step needs them several times. The same bits as Of.
class FSinCosMemo
{
public:
    const FSinCos& Of(double AngleRad)
    {
        if (!bValid || std::memcmp(&AngleRad, &Angle, sizeof Angle) != 0)
            Value = FSinCos::Of(AngleRad), Angle = AngleRad, bValid = true;
        return Value;
    }

private:
    double Angle = 0.0;
    FSinCos Value;
    bool bValid = false;
};
} // namespace Acres
