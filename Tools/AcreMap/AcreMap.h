// AcreMap.h: the generator of the stand-in ACRE map (Content/Simulation/ACRE). The surveyed files are not
// available; this builds a representative farm of about 1,400 acres with the same file formats (Docs/Content.md).
#pragma once

#include "AcresSurfaceMap.h"

#include <string>
#include <vector>

namespace Acres::AcreMap
{
inline constexpr double MapSizeM = 2420.0;     ///< [m] east and north, origin at the south-west corner
inline constexpr int PolygonCount = 521;       ///< as the surveyed file the spec describes

/// The F21 field box (tutorial field, silt loam) and the scenario's straight line across it.
struct FBox
{
    double MinX, MinY, MaxX, MaxY;
};
FBox FieldBox(int Row, int Column);            ///< fields F<row><column>, rows and columns 1 .. 6

struct FContent
{
    std::vector<FSurfacePolygon> Polygons;
    std::string SurfacePolygonsJson;   ///< surface_polygons.json
    std::string SurfacesU8;            ///< surfaces.u8 (4 m cells, ESurfaceClass codes)
    std::string SoilUnitsU8;           ///< soil_units.u8 (10 m cells, unit ids)
    std::string SoilsJson;             ///< soils.json
};
/// Deterministic: the same bytes every time.
FContent Generate();
} // namespace Acres::AcreMap
