// AcresSurfaceMap.h: the surface under a wheel (spec, "Surface under a Wheel").
//
//   FSurfaceMap      the polygons of ACRE/surface_polygons.json in 2 m buckets; ClassAt: highest priority wins,
//                    equal priority the later polygon in the file, no polygon is field soil.
//   FU8Grid          the survey grids ACRE/surfaces.u8 and ACRE/soil_units.u8, and road masks (format below).
//   FSurfaceSource   polygons when the file exists, else the survey grid, else (other maps) a road mask.
//   SampleSurface    the template of a wheel: the user's selection over mapped over the map's class.
//   SoilTextureAt, SoilLibraryClassAt, UndisturbedDensityKgM3: the soil class and the density at a point.
//
// The .u8 grid format (this project's, Docs/Content.md): 64-byte header, little endian:
//   char[8] "ACRESU8\0"; uint32 version (1); uint32 width; uint32 height; uint32 reserved (0);
//   float64 cell_m; float64 origin_x_m; float64 origin_y_m; uint8[16] reserved;
//   then width x height bytes, row by row from the origin (row 0 at origin_y, column 0 at origin_x), x east, y north.
#pragma once

#include "AcresConfig.h"
#include "AcresSoilModel.h"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace Acres
{
/// The classes of the surface map (spec, the table of map classes).
enum class ESurfaceClass : uint8_t
{
    Field = 0,
    Asphalt = 1,
    Concrete = 2,
    Gravel = 3,
    Dirt = 4,
    GrassLane = 5,
    Grass = 6,
};
inline constexpr int SurfaceClassCount = 7;
const char* SurfaceClassName(ESurfaceClass Class);          ///< "field", "asphalt", ... as in the map files
std::optional<ESurfaceClass> ParseSurfaceClass(std::string_view Name);
int SurfaceClassPriority(ESurfaceClass Class);              ///< asphalt 60, concrete 55, gravel 40, dirt 30, grass_lane 20, grass 10, field 0
const char* TemplateForSurfaceClass(ESurfaceClass Class);   ///< field -> dry_soil, dirt -> dirt_track, ...

struct FPoint2
{
    double X = 0, Y = 0; ///< [m] east, north
};

struct FSurfacePolygon
{
    std::string Id;                 ///< e.g. "F21", "road_3"
    ESurfaceClass Class = ESurfaceClass::Field;
    int Priority = 0;
    std::vector<FPoint2> Points;    ///< closed implicitly; concave allowed
    double MinX = 0, MinY = 0, MaxX = 0, MaxY = 0;
};

/// True when the point is inside the polygon or on its boundary (crossing number; edges exact).
bool PointInPolygon(const std::vector<FPoint2>& Points, double X, double Y);

/// What the map says at a point.
struct FMapHit
{
    ESurfaceClass Class = ESurfaceClass::Field;
    int Polygon = -1;               ///< index in the file, -1 for no polygon (field soil)
};

class FSurfaceMap
{
public:
    static constexpr double BucketM = 2.0;

    /// Parses surface_polygons.json; false with every error ("FILE: polygons[i].key ...").
    bool Parse(const std::string& Text, const std::string& FileName, std::vector<std::string>& Errors);
    bool Load(const std::string& Path, std::vector<std::string>& Errors);
    /// The limits of the bucket table, so that a map file cannot ask for more memory than a farm needs: the map's
    /// extent in 2 m buckets (4096 m x 4096 m; ACRE is about 2.4 km square) and the bucket entries of all polygons'
    /// boxes, overlaps counted (ACRE has about 1.6 million).
    static constexpr double MaxBuckets = 4194304.0;
    /// The points of one polygon and of the whole file (ACRE: at most 6 and 2,108 in all): they bound the cost of
    /// each point-in-polygon test and of the simple-polygon check of the loader (Docs/Config.md, "Limits").
    static constexpr size_t MaxPolygonPoints = 1024;
    static constexpr size_t MaxMapPoints = 262144;
    static constexpr double MaxBucketEntries = 16777216.0;
    /// Builds the buckets from polygons (Parse, tests, generator). Beyond the limits above it allocates nothing,
    /// leaves the map empty and returns false with the reason in Error.
    bool Build(std::vector<FSurfacePolygon> Polygons, std::string* Error = nullptr);

    /// What the map says at a point; Bucket, when given, gets the bucket looked in (-1 outside the map): the
    /// caller's cursor for PrefetchBucket.
    FMapHit HitAt(double X, double Y, int64_t* Bucket = nullptr) const;
    ESurfaceClass ClassAt(double X, double Y) const { return HitAt(X, Y).Class; }
    /// The id of the field polygon (class field) at the point, or empty.
    const std::string* FieldAt(double X, double Y) const;

    /// Asks the cache for a bucket HitAt named (a hint ahead of HitAt; no effect on any result).
    void PrefetchBucket(int64_t Bucket) const;

    const std::vector<FSurfacePolygon>& Polygons() const { return Items; }
    bool Empty() const { return Items.empty(); }
    size_t MemoryBytes() const;

private:
    // Per bucket, the polygons whose box touches it, in the order of precedence (priority, then the later polygon of
    // the file first), as compressed rows: the polygons of bucket b are Items[Start[b] .. Start[b + 1]).
    struct FBucketTable
    {
        std::vector<uint32_t> Start;
        std::vector<uint16_t> Items;
        // Per bucket: the polygon that covers the whole bucket ahead of every other (an axis-aligned rectangle
        // first in precedence), -1 when no polygon touches it, -2 when the point must be searched.
        std::vector<int32_t> Uniform;
    };
    std::vector<FSurfacePolygon> Items;
    FBucketTable All, Fields;
    double OriginX = 0, OriginY = 0;
    int64_t Columns = 0, Rows = 0;
    int64_t BucketIndex(double X, double Y) const;
    /// The buckets a polygon's box touches: columns C0 .. C1, rows R0 .. R1.
    struct FSpan
    {
        int64_t C0, C1, R0, R1;
    };
    FSpan SpanOf(const FSurfacePolygon& P) const;
    void BuildTable(FBucketTable& Table, const std::vector<uint32_t>& Order, bool bFieldsOnly);
};

/// A grid of bytes with an origin and a cell size (format in the header comment).
class FU8Grid
{
public:
    bool Parse(const std::string& Bytes, const std::string& FileName, std::string& Error);
    bool Load(const std::string& Path, std::string& Error);
    /// The serialized form, header included.
    std::string Serialize() const;
    void Reset(uint32_t Width, uint32_t Height, double CellM, double OriginXM, double OriginYM, uint8_t Fill);

    /// The limits of a grid file (Docs/Config.md, "Limits"): a farm is laid out over the grid's extent.
    static constexpr double MinCellM = 0.01, MaxCellM = 100.0, MaxExtentM = 8192.0, MaxOriginM = 1e7;
    /// The index of the first cell whose value is not Allowed, or nullopt (codes checked by the map loader).
    std::optional<size_t> FirstCellNotIn(const std::array<bool, 256>& Allowed) const;
    std::string CellName(size_t Index) const; ///< "cell (column, row)"
    uint8_t ValueAtIndex(size_t Index) const { return Cells[Index]; }

    std::optional<uint8_t> ValueAt(double X, double Y) const;
    /// The same with the index of the cell read (-1 outside the grid), for PrefetchCell.
    std::optional<uint8_t> ValueAt(double X, double Y, int64_t& Cell) const;
    void PrefetchCell(int64_t Cell) const; ///< a cell ValueAt named into the cache (a hint; -1: nothing)
    uint8_t& At(uint32_t Column, uint32_t Row) { return Cells[static_cast<size_t>(Row) * Width + Column]; }
    uint8_t At(uint32_t Column, uint32_t Row) const { return Cells[static_cast<size_t>(Row) * Width + Column]; }
    uint32_t Width = 0, Height = 0;
    double CellM = 1.0, OriginXM = 0.0, OriginYM = 0.0;
    bool Empty() const { return Cells.empty(); }

private:
    /// The index in Cells of the cell that contains a point, or nullopt outside the grid (also NaN).
    std::optional<size_t> CellIndex(double X, double Y) const;
    std::vector<uint8_t> Cells;
};

/// Where the class of a point comes from (spec, steps 3 to 5 of the selection).
struct FSurfaceSource
{
    const FSurfaceMap* Polygons = nullptr;  ///< ACRE: surface_polygons.json
    const FU8Grid* SurveyGrid = nullptr;    ///< ACRE without the polygon file: surfaces.u8 (ESurfaceClass codes)
    const FU8Grid* RoadMask = nullptr;      ///< other maps: nonzero = road (gravel), else dry_soil
    ESurfaceClass ClassAt(double X, double Y) const;
    /// Other maps: the template is gravel on a road and dry_soil elsewhere.
    bool bRoadMaskMap() const { return !Polygons && !SurveyGrid && RoadMask; }
};

/// The user's choice of surface: a template (keys 1 to 6, -VehicleSurface=NAME) or mapped (key 0, the default).
struct FSurfaceChoice
{
    int TemplateIndex = MappedSurfaceIndex; ///< a template's index, or 6 for mapped
    bool bMapped() const { return TemplateIndex == MappedSurfaceIndex; }
};
/// Key 0 selects mapped; keys 1 to 6 select the templates of index 0 to 5 (asphalt ... mud).
std::optional<FSurfaceChoice> SurfaceChoiceForKey(int Key);
/// -VehicleSurface=NAME: "mapped" or a template name of the configuration; an error lists the valid names.
std::optional<FSurfaceChoice> SurfaceChoiceForName(const FVehicleConfig& Config, const std::string& Name,
                                                   std::string& Error);

/// The surface of one wheel in one step.
struct FSurfaceSelection
{
    const FSurfaceTemplate* Template = nullptr;
    bool bMapped = true;                    ///< the farm state applies (water, ruts, tillage)
    ESurfaceClass MapClass = ESurfaceClass::Field;
    int MapPolygon = -1;
    int SelectionIndex() const { return bMapped ? MappedSurfaceIndex : Template->Index; }
};
/// The template of each map class in a configuration (dry_soil, or the first template, where one is missing).
using FClassTemplates = std::array<const FSurfaceTemplate*, SurfaceClassCount>;
FClassTemplates MappedTemplates(const FVehicleConfig& Config);
/// AAcresVehiclePawn::SampleSurface in the core: the user's template over mapped over the map's class.
FSurfaceSelection SampleSurface(const FVehicleConfig& Config, const FSurfaceChoice& Choice,
                                const FSurfaceSource& Source, double X, double Y);
/// The same with the table of MappedTemplates (no name look-up per call); Bucket as for FSurfaceMap::HitAt (-1 where
/// no polygon bucket was read).
FSurfaceSelection SampleSurface(const FVehicleConfig& Config, const FClassTemplates& Templates,
                                const FSurfaceChoice& Choice, const FSurfaceSource& Source, double X, double Y,
                                int64_t* Bucket = nullptr);

// ---- Soil class and density at a point (spec, SoilLibraryClassAt) -------------------------------------------------

/// ACRE/soils.json: the soil units of soil_units.u8 with their wilting points.
struct FSoilUnit
{
    int Id = 0;
    std::string Name;
    double WiltingTheta = 0.15;     ///< [m^3/m^3]
};
struct FSoilUnits
{
    std::vector<FSoilUnit> Units;   ///< by id
    FU8Grid Grid;                   ///< soil_units.u8: unit id per cell, 255 outside the survey
    const FSoilUnit* UnitAt(double X, double Y, int64_t* Cell = nullptr) const; ///< Cell: the grid cell read
    bool Parse(const std::string& Json, const std::string& FileName, std::vector<std::string>& Errors);
};

struct FSoilSelectionContext
{
    const FSoilConfig* Soil = nullptr;                      ///< soil.class: "auto" or a class id
    std::string OptionClass;                                ///< -VehicleSoilClass= (overrides soil.class)
    std::optional<ESoilTexture> OptionTexture;              ///< -VehicleSoilTexture=
    const FFieldSoilSettings* Fields = nullptr;             ///< menu settings by field id (FVehicleConfig::FieldSoils)
    const FSurfaceMap* Map = nullptr;                       ///< field polygons
    const FSoilUnits* Units = nullptr;                      ///< soil_units.u8 and soils.json
};

/// Which rule of the spec's table gave the class (for tests and the HUD).
enum class ESoilRule
{
    FieldPreset,        ///< the field has a texture preset from the menu
    ConfiguredClass,    ///< soil.class or -VehicleSoilClass= is a class id
    OptionTexture,      ///< -VehicleSoilTexture=
    CustomSoil,         ///< the field has a custom soil from the menu: the group of its wilting point
    SoilUnit,           ///< the soil unit of the survey cell: fine, medium or coarse by its wilting point
    OutsideGrid,        ///< silt_loam
};
struct FSoilClassAt
{
    const FSoilClass* Class = nullptr;
    ESoilRule Rule = ESoilRule::OutsideGrid;
    std::optional<ESoilTexture> Texture;
};
/// The soil class at a point: the first true rule of the spec's table. UnitCell, when given, gets the soil-unit grid
/// cell read (rules 4 to 7; -1 for none): the caller's cursor for FU8Grid::PrefetchCell.
FSoilClassAt SoilLibraryClassAt(const FSoilSelectionContext& Context, double X, double Y, int64_t* UnitCell = nullptr);
/// The texture group at a point: SoilLibraryClassAt's Texture (the group of the rule that chose the class: a preset
/// group name, the option, a custom soil, a soil unit); nullopt where a class id or the outside-grid rule chose it.
std::optional<ESoilTexture> SoilTextureAt(const FSoilSelectionContext& Context, double X, double Y);

/// The density of undisturbed ground: the first value > 0 of the loose density (tilled), the density of the
/// traffic compaction, soil.density_mg_m3, the firm density (spec, "Surface under a Wheel").
double UndisturbedDensityKgM3(const FSoilClass& Class, bool bTilled, double TrafficCompaction,
                              double ConfiguredDensityKgM3);
} // namespace Acres
