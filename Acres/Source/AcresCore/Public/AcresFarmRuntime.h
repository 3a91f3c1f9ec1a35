// AcresFarmRuntime.h: the live state of the farm's ground: water in 4 m cells, ruts and tillage in 0.25 m cells.
//
// Sample (spec, "Surface under a Wheel"): the water content is a bilinear blend of the four nearest 4 m cells plus
// the sub-grid value of the wheel tracks; the surface wetness on soil is the largest of the wetting of the layer, the
// rain film and the water depth / 2 mm; on a hard surface it is the water depth / 2 mm, at most 1.
// Wheel (spec, "Ruts and Compaction"): the footprint walk in 0.125 m steps with z_rut <- max(z_rut, min(0.35, 0.65 z_w)).
// The water model is this project's design (the page Soil Water is not available): Docs/SoilWater.md.
#pragma once

#include "AcresRutMap.h"
#include "AcresSoilModel.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace Acres
{
/// Weather of a farm step.
struct FFarmWeather
{
    double RainMmH = 0.0;           ///< [mm/h]
    double EvaporationMmDay = 3.0;  ///< [mm/day] potential evaporation
};

/// What the farm gives for a point of the mapped surface.
struct FFarmSample
{
    double Theta = 0.2;             ///< [m^3/m^3] blend of the 4 m cells plus the tracks
    double Wetness = 0.0;           ///< [-] xi
    double WaterDepthM = 0.0;       ///< [m] standing water at the point (open water plus water in the rut)
    double RutDepthM = 0.0;         ///< [m]
    bool bTilled = false;
    bool bOnFarm = false;           ///< false outside the water grid: the caller keeps the template's values
    double LayerWetting = 0.0, RainFilm = 0.0; ///< [-] the parts of the wetness on soil
};

/// Constants of the farm runtime.
inline constexpr double WaterCellM = 4.0;           ///< [m] cells of the water model
inline constexpr double SoilLayerM = 0.3;           ///< [m] the layer of one water content (spec, assumptions)
inline constexpr double FullWetnessWaterM = 0.002;  ///< [m] water film for full wetness (spec, constants)
inline constexpr double FullWetnessFilmM = 0.5e-3;  ///< [m] rain film for full wetness (this project)
inline constexpr double RainFilmTimeS = 1200.0;     ///< [s] the rain film dries with this time constant

/// How the farm was laid out: the water grid and, per 4 m cell, its soil class (nullptr: a hard surface) and its
/// traffic compaction. The class of a cell comes from SoilLibraryClassAt at its centre.
struct FFarmLayout
{
    double OriginXM = 0.0, OriginYM = 0.0;      ///< [m] multiples of 4 m (the rut chunks align with the cells)
    uint32_t Width = 0, Height = 0;             ///< cells
    std::function<const FSoilClass*(double X, double Y)> ClassAt;   ///< nullptr for a hard surface
    std::function<double(double X, double Y)> TrafficCompactionAt;  ///< 0 .. 1
    std::function<double(double X, double Y)> InitialThetaAt;
    /// [m] the deepest rut the farm's vehicles can make, DeepestRutM(z_max) = min(0.35, 0.65 z_max) of their sinkage limit; the
    /// loader refuses a save with a deeper one.
    double MaxRutDepthM = Acres::MaxRutDepthM;
};
/// Rut chunks of a save lie within the water grid and this margin around it (in 4 m chunks: 256 m).
inline constexpr int RutChunkMarginChunks = 64;

class FAcresFarmRuntime
{
public:
    /// Builds the grid. False with a message when the layout is unusable (no cells, origin not on 4 m).
    bool Init(const FFarmLayout& Layout, std::string& Error);

    /// The farm state at a point of the mapped surface; Class and DensityKgM3 are those of the point (for theta_s
    /// and the field capacity of the layer wetting). WaterCell, when given, gets the water cell read (-1 outside the
    /// farm): the caller's cursor for PrefetchCell.
    FFarmSample Sample(double X, double Y, const FSoilClass* Class, double DensityKgM3,
                       int64_t* WaterCell = nullptr) const;
    /// The same with the rut cell of the point already read (GroundUnderWheel reads it once for both), and the rut
    /// the wheel runs in (TrackRutDepthM, read where the wheel meets new ground, ahead of its contact; negative: the
    /// rut of the cell at the point). The sub-grid value of the wheel tracks is the water standing in that rut.
    FFarmSample Sample(double X, double Y, const FSoilClass* Class, double DensityKgM3,
                       const FRutMap::FCellView& Cell, double TrackRutDepthM = -1.0, int64_t* WaterCell = nullptr) const;

    /// Asks the cache for the cells Sample reads around a water cell Sample named (-1: nothing): the cell and the
    /// rows above and below (a hint; no effect on any result).
    void PrefetchCell(int64_t Cell) const;

    /// A wheel pass: presses the footprint (BackM behind to AheadM ahead of the point, over the width) with the
    /// wheel depth z_w, by the rut rule.
    void Wheel(double X, double Y, double HeadingRad, double BackM, double AheadM, double WidthM, double WheelDepthM);
    /// The same with the heading's cosine and sine (the runtime presses Ruts() with a wheel's hint and memo).
    void Wheel(double X, double Y, const FSinCos& Heading, double BackM, double AheadM, double WidthM,
               double WheelDepthM);

    /// Tillage over a rectangle of the implement (centre, heading, working width, length): removes the ruts of the
    /// worked cells and marks them tilled.
    void Till(double X, double Y, double HeadingRad, double WidthM, double LengthM);

    /// Advances the water model by DtS (any step up to an hour; the fluxes are limited by the storages).
    void Advance(double DtS, const FFarmWeather& Weather);

    /// Sets the water content of every soil cell, or of the cells inside a box.
    void SetTheta(double Theta);
    void SetTheta(double MinX, double MinY, double MaxX, double MaxY, double Theta);
    void AddPondM(double X, double Y, double DepthM); ///< pours water on the cell of a point (tests, events)

    const FRutMap& Ruts() const { return RutMap; }
    FRutMap& Ruts() { return RutMap; }
    double TimeS() const { return Time; }
    uint32_t Width() const { return GridWidth; }
    uint32_t Height() const { return GridHeight; }
    double CellTheta(uint32_t C, uint32_t R) const { return Theta[Index(C, R)]; }
    double CellPondM3(uint32_t C, uint32_t R) const { return Pond[Index(C, R)]; }
    /// The soil class of a cell; nullptr for a hard cell (its water content is its soil neighbours').
    const FSoilClass* CellClass(uint32_t C, uint32_t R) const { return Classes[Index(C, R)]; }
    double OriginXM() const { return OriginX; }
    double OriginYM() const { return OriginY; }

    /// The saved state: versioned binary with a checksum (Docs/SoilWater.md, "Saves").
    std::string Serialize() const;
    /// Replaces the state from a saved one; on any error (truncated, corrupt, another map) the state is kept.
    bool Deserialize(const std::string& Bytes, const std::string& FileName, std::string& Error);
    /// Atomic save (temporary file, flush, rename) and a checked load.
    /// Save refuses (and keeps the old file) a state that its own loader would refuse.
    bool Save(const std::string& Path, std::string& Error) const;
    bool Load(const std::string& Path, std::string& Error);

    uint64_t Hash() const;              ///< FNV-1a of the serialized state
    size_t MemoryBytes() const;         ///< water grid plus rut map

private:
    /// Serialize's payload (state and chunks) and its header (magic, version, size, the payload's FNV-1a).
    std::string SerializedPayload() const;
    static std::string SerializedHeader(const std::string& Payload);
    /// Deserialize's checks and parse into Next (a copy of this farm); this farm is not changed.
    bool ParseSaved(const std::string& Bytes, const std::string& FileName, FAcresFarmRuntime& Next,
                    std::string& Error) const;
    size_t Index(uint32_t C, uint32_t R) const { return static_cast<size_t>(R) * GridWidth + C; }
    bool CellOf(double X, double Y, uint32_t& C, uint32_t& R) const;
    /// The four water cells around a point and their bilinear weights (bInside false far outside the grid).
    struct FBlendCells
    {
        bool bInside = false;
        size_t Cells[4] = {};
        double Weights[4] = {};
    };
    FBlendCells BlendCellsAt(double X, double Y) const;
    double BlendTheta(const FBlendCells& Blend) const;
    /// The standing water around a point, blended as the water content: the fill share of the ruts [-], the open
    /// water over them [m] and the rain film [m].
    struct FBlendWater
    {
        double RutFill = 0.0, OpenM = 0.0, FilmM = 0.0;
    };
    FBlendWater BlendWater(const FBlendCells& Blend) const;
    double RutVolumeM3(uint32_t C, uint32_t R) const;

    double OriginX = 0, OriginY = 0, Time = 0;
    uint32_t GridWidth = 0, GridHeight = 0;
    std::vector<float> Theta, Pond, Film;           // per cell: water content, ponded volume [m^3], rain film [m]
    std::vector<const FSoilClass*> Classes;         // per cell, nullptr for hard
    // Per library class, the constants of the water model (theta_s at rho_f, field capacity, wilting point).
    struct FClassWater
    {
        double ThetaS = 0, ThetaFc = 0, ThetaWp = 0;
    };
    std::vector<FClassWater> ClassWater;
    std::vector<float> Compaction;                  // per cell, traffic compaction of the template
    uint64_t LayoutHash = 0;                        // classes and compaction, checked on load
    double RutLimitM = MaxRutDepthM;                // FFarmLayout::MaxRutDepthM
    FRutMap RutMap;
};
} // namespace Acres
