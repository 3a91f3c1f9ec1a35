// AcresUnits.h: the factors from the JSON and table units to SI, one home for the files that convert at load
// (AcresConfig.cpp, AcresSoilModel.cpp), so that the core also compiles as one translation unit (unity build).
#pragma once

namespace Acres
{
inline constexpr double KPa = 1e3;  ///< kPa -> Pa
inline constexpr double MgM3 = 1e3; ///< Mg/m^3 -> kg/m^3
} // namespace Acres
