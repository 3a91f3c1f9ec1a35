// FarmMapPlot.h: maps of the ground after a drive, drawn with gnuplot through Plot.h: the rut map of a drive and the
// farm state (water content, dry density, cone index, ruts) over a box, at equal aspect with a fixed colour scale.
#pragma once

#include "AcresFarmRuntime.h"
#include "AcresWheelGround.h"

#include <string>

namespace Acres::Tools
{
struct FMapBox
{
    double MinX = 0, MinY = 0, MaxX = 0, MaxY = 0; ///< [m] world frame
};

/// The box of the rut chunks that hold a rut, with a margin [m]; false when the map holds no rut.
bool RuttedBox(const FRutMap& Ruts, double MarginM, FMapBox& Out);

/// The rut depth over Box as a PNG: colour 0 .. ScaleCm [cm] (fixed, so runs compare), equal aspect, the cells of
/// the rut map (coarser when the box is wider than 1,000 cells). The data go to Png + ".dat" (x_m y_m rut_cm).
/// Throws std::runtime_error when gnuplot fails.
void RenderRutMap(const FRutMap& Ruts, const FMapBox& Box, double ScaleCm, const std::string& Png,
                  const std::string& Title);

enum class EFarmMapKind
{
    Water,      ///< volumetric water content theta of the farm's 4 m cells [m^3/m^3], colour 0 .. 0.5
    Density,    ///< dry density of the ground under a wheel [Mg/m^3], colour 1.0 .. 1.8
    ConeIndex,  ///< cone index of the ground under a wheel [MPa], colour 0 .. 5
    Ruts,       ///< rut depth [cm], colour 0 .. the rut scale
};
/// "water", "density", "cone-index", "ruts"; false for another name.
bool ParseFarmMapKind(const std::string& Name, EFarmMapKind& Out);
const char* FarmMapKindName(EFarmMapKind Kind);

/// The farm state over Box as a PNG (hard ground in grey), the data in Png + ".dat" (x_m y_m value). Density and
/// cone index are those GroundUnderWheel gives at each point (the mapped surface, the farm's water, the ruts).
void RenderFarmMap(EFarmMapKind Kind, const FGroundContext& Ground, const FAcresFarmRuntime& Farm, double MaxSinkageM,
                   const FMapBox& Box, double RutScaleCm, const std::string& Png, const std::string& Title);
} // namespace Acres::Tools
