// AcresSurfaceMap.cpp: polygons in buckets, survey grids, the surface and soil selection of a wheel.
#include "AcresSurfaceMap.h"

#include "AcresFileIO.h"
#include "AcresSimModel.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace Acres
{
namespace
{
struct FClassInfo
{
    ESurfaceClass Class;
    const char* Name;
    int Priority;
    const char* Template;
};
// Spec, "Surface under a Wheel": map class, priority, template.
constexpr FClassInfo ClassTable[SurfaceClassCount] = {
    {ESurfaceClass::Field, "field", 0, "dry_soil"},        {ESurfaceClass::Asphalt, "asphalt", 60, "asphalt"},
    {ESurfaceClass::Concrete, "concrete", 55, "concrete"}, {ESurfaceClass::Gravel, "gravel", 40, "gravel"},
    {ESurfaceClass::Dirt, "dirt", 30, "dirt_track"},       {ESurfaceClass::GrassLane, "grass_lane", 20, "sod_lane"},
    {ESurfaceClass::Grass, "grass", 10, "sod"},
};

const FClassInfo& Info(ESurfaceClass C) { return ClassTable[static_cast<int>(C)]; }

bool OnSegment(const FPoint2& A, const FPoint2& B, double X, double Y)
{
    const double Cross = (B.X - A.X) * (Y - A.Y) - (B.Y - A.Y) * (X - A.X);
    const double Scale = std::max({std::abs(B.X - A.X), std::abs(B.Y - A.Y), 1.0});
    if (std::abs(Cross) > 1e-9 * Scale * Scale)
        return false;
    return X >= std::min(A.X, B.X) - 1e-12 && X <= std::max(A.X, B.X) + 1e-12 && Y >= std::min(A.Y, B.Y) - 1e-12 &&
           Y <= std::max(A.Y, B.Y) + 1e-12;
}

constexpr char U8Magic[8] = {'A', 'C', 'R', 'E', 'S', 'U', '8', '\0'};
constexpr size_t U8HeaderBytes = 64;

template <typename T>
void PutU8(std::string& Out, T Value)
{
    char B[sizeof(T)];
    std::memcpy(B, &Value, sizeof(T));
    Out.append(B, sizeof(T));
}

template <typename T>
T Take(const std::string& In, size_t Offset)
{
    T V;
    std::memcpy(&V, In.data() + Offset, sizeof(T));
    return V;
}
} // namespace

const char* SurfaceClassName(ESurfaceClass C) { return Info(C).Name; }
int SurfaceClassPriority(ESurfaceClass C) { return Info(C).Priority; }
const char* TemplateForSurfaceClass(ESurfaceClass C) { return Info(C).Template; }

std::optional<ESurfaceClass> ParseSurfaceClass(std::string_view Name)
{
    for (const FClassInfo& I : ClassTable)
        if (Name == I.Name)
            return I.Class;
    return std::nullopt;
}

bool PointInPolygon(const std::vector<FPoint2>& P, double X, double Y)
{
    const size_t N = P.size();
    if (N < 3)
        return false;
    bool bInside = false;
    for (size_t I = 0, J = N - 1; I < N; J = I++)
    {
        if (OnSegment(P[J], P[I], X, Y))
            return true; // the boundary belongs to the polygon
        if ((P[I].Y > Y) != (P[J].Y > Y))
        {
            const double XCross = P[J].X + (Y - P[J].Y) * (P[I].X - P[J].X) / (P[I].Y - P[J].Y);
            if (X < XCross)
                bInside = !bInside;
        }
    }
    return bInside;
}

// ---- FSurfaceMap ---------------------------------------------------------------------------------------------

bool FSurfaceMap::Load(const std::string& Path, std::vector<std::string>& Errors)
{
    std::string Error;
    const auto Text = ReadWholeFile(Path, Error);
    if (!Text)
    {
        Errors.push_back(Error);
        return false;
    }
    return Parse(*Text, Path, Errors);
}

FSurfaceMap::FSpan FSurfaceMap::SpanOf(const FSurfacePolygon& P) const
{
    return {static_cast<int64_t>(std::floor((P.MinX - OriginX) / BucketM)),
            static_cast<int64_t>(std::floor((P.MaxX - OriginX) / BucketM)),
            static_cast<int64_t>(std::floor((P.MinY - OriginY) / BucketM)),
            static_cast<int64_t>(std::floor((P.MaxY - OriginY) / BucketM))};
}

bool FSurfaceMap::Build(std::vector<FSurfacePolygon> Polygons, std::string* Error)
{
    Items = std::move(Polygons);
    All = Fields = FBucketTable{};
    Columns = Rows = 0;
    if (Items.empty())
        return true;
    double MinX = INFINITY, MinY = INFINITY, MaxX = -INFINITY, MaxY = -INFINITY;
    for (FSurfacePolygon& P : Items)
    {
        P.MinX = P.MinY = INFINITY;
        P.MaxX = P.MaxY = -INFINITY;
        for (const FPoint2& Q : P.Points)
        {
            P.MinX = std::min(P.MinX, Q.X), P.MaxX = std::max(P.MaxX, Q.X);
            P.MinY = std::min(P.MinY, Q.Y), P.MaxY = std::max(P.MaxY, Q.Y);
        }
        MinX = std::min(MinX, P.MinX), MaxX = std::max(MaxX, P.MaxX);
        MinY = std::min(MinY, P.MinY), MaxY = std::max(MaxY, P.MaxY);
    }
    OriginX = std::floor(MinX / BucketM) * BucketM;
    OriginY = std::floor(MinY / BucketM) * BucketM;
    // The limits before any allocation, in doubles (points are within 10^7 m: nothing overflows).
    const double ColumnCount = std::floor((MaxX - OriginX) / BucketM) + 1.0;
    const double RowCount = std::floor((MaxY - OriginY) / BucketM) + 1.0;
    double Entries = 0.0;
    for (const FSurfacePolygon& P : Items)
    {
        const FSpan S = SpanOf(P);
        Entries += static_cast<double>(S.C1 - S.C0 + 1) * static_cast<double>(S.R1 - S.R0 + 1);
    }
    std::string Why;
    if (!(ColumnCount * RowCount <= MaxBuckets))
        Why = "the polygons span " + std::to_string(static_cast<int64_t>(MaxX - MinX)) + " m x " +
              std::to_string(static_cast<int64_t>(MaxY - MinY)) + " m: the map must fit in 4,194,304 buckets of 2 m " +
              "(for example 4096 m x 4096 m)";
    else if (!(Entries <= MaxBucketEntries))
        Why = "the polygons' boxes cover " + std::to_string(static_cast<int64_t>(Entries)) +
              " buckets of 2 m in all (overlaps counted): at most 16,777,216";
    if (!Why.empty())
    {
        Items.clear();
        if (Error)
            *Error = Why;
        return false;
    }
    Columns = static_cast<int64_t>(ColumnCount);
    Rows = static_cast<int64_t>(RowCount);
    // Precedence: higher priority first; equal priority, the later polygon in the file first.
    std::vector<uint32_t> Order(Items.size());
    for (uint32_t I = 0; I < Order.size(); ++I)
        Order[I] = I;
    std::stable_sort(Order.begin(), Order.end(), [&](uint32_t A, uint32_t B) {
        return Items[A].Priority != Items[B].Priority ? Items[A].Priority > Items[B].Priority : A > B;
    });
    BuildTable(All, Order, false);
    BuildTable(Fields, Order, true);
    return true;
}

void FSurfaceMap::BuildTable(FBucketTable& Table, const std::vector<uint32_t>& Order, bool bFieldsOnly)
{
    const size_t Count = static_cast<size_t>(Columns * Rows);
    Table.Start.assign(Count + 1, 0);
    // Two passes: count, then fill in precedence order (a counting sort by bucket keeps that order).
    for (int Pass = 0; Pass < 2; ++Pass)
    {
        std::vector<uint32_t> Fill;
        if (Pass == 1)
        {
            for (size_t B = 0; B < Count; ++B)
                Table.Start[B + 1] += Table.Start[B];
            Table.Items.assign(Table.Start[Count], 0);
            Fill.assign(Table.Start.begin(), Table.Start.end() - 1);
        }
        for (uint32_t I : Order)
        {
            const FSurfacePolygon& P = Items[I];
            if (bFieldsOnly && P.Class != ESurfaceClass::Field)
                continue;
            const FSpan S = SpanOf(P);
            for (int64_t R = S.R0; R <= S.R1; ++R)
                for (int64_t C = S.C0; C <= S.C1; ++C)
                {
                    const size_t B = static_cast<size_t>(R * Columns + C);
                    if (Pass == 0)
                        ++Table.Start[B + 1];
                    else
                        Table.Items[Fill[B]++] = static_cast<uint16_t>(I);
                }
        }
    }
    // Buckets answered without a search: empty ones, and those inside the first rectangle of their list.
    // Whether a polygon is an axis-aligned rectangle is a property of the polygon: found once, not per bucket.
    std::vector<unsigned char> bAxisRectangle(Items.size(), 0);
    for (size_t I = 0; I < Items.size(); ++I)
    {
        const std::vector<FPoint2>& Points = Items[I].Points;
        bool bRectangle = Points.size() == 4;
        for (size_t K = 0; bRectangle && K < 4; ++K)
        {
            const FPoint2& A = Points[K];
            const FPoint2& C = Points[(K + 1) % 4];
            bRectangle = A.X == C.X || A.Y == C.Y;
        }
        bAxisRectangle[I] = bRectangle ? 1 : 0;
    }
    Table.Uniform.assign(Count, -2);
    for (int64_t R = 0; R < Rows; ++R)
        for (int64_t C = 0; C < Columns; ++C)
        {
            const size_t B = static_cast<size_t>(R * Columns + C);
            if (Table.Start[B] == Table.Start[B + 1])
            {
                Table.Uniform[B] = -1;
                continue;
            }
            const uint16_t First = Table.Items[Table.Start[B]];
            const FSurfacePolygon& P = Items[First];
            const double X0 = OriginX + static_cast<double>(C) * BucketM;
            const double Y0 = OriginY + static_cast<double>(R) * BucketM;
            if (bAxisRectangle[First] && P.MinX <= X0 && P.MaxX >= X0 + BucketM && P.MinY <= Y0 &&
                P.MaxY >= Y0 + BucketM)
                Table.Uniform[B] = First;
        }
}

int64_t FSurfaceMap::BucketIndex(double X, double Y) const
{
    const double U = (X - OriginX) * (1.0 / BucketM), V = (Y - OriginY) * (1.0 / BucketM); // exact: 1/2 m
    if (All.Start.empty() || !(U >= 0.0 && V >= 0.0 && U < static_cast<double>(Columns) && V < static_cast<double>(Rows)))
        return -1; // also NaN
    return FloorToInt(V) * Columns + FloorToInt(U);
}

void FSurfaceMap::PrefetchBucket(int64_t B) const
{
    if (B >= 0 && static_cast<size_t>(B) < All.Uniform.size())
        PrefetchBytes(&All.Uniform[B], sizeof(int32_t));
}

FMapHit FSurfaceMap::HitAt(double X, double Y, int64_t* Bucket) const
{
    FMapHit Hit;
    const int64_t B = BucketIndex(X, Y);
    if (Bucket)
        *Bucket = B;
    if (B < 0 || All.Uniform[B] == -1)
        return Hit;
    if (All.Uniform[B] >= 0)
    {
        Hit.Polygon = All.Uniform[B];
        Hit.Class = Items[Hit.Polygon].Class;
        return Hit;
    }
    for (uint32_t K = All.Start[B]; K < All.Start[B + 1]; ++K)
    {
        const FSurfacePolygon& P = Items[All.Items[K]];
        if (X < P.MinX || X > P.MaxX || Y < P.MinY || Y > P.MaxY)
            continue;
        if (PointInPolygon(P.Points, X, Y))
        {
            Hit.Class = P.Class;
            Hit.Polygon = All.Items[K];
            return Hit;
        }
    }
    return Hit;
}

const std::string* FSurfaceMap::FieldAt(double X, double Y) const
{
    const int64_t B = BucketIndex(X, Y);
    if (B < 0 || Fields.Uniform[B] == -1)
        return nullptr;
    if (Fields.Uniform[B] >= 0)
        return &Items[Fields.Uniform[B]].Id;
    for (uint32_t K = Fields.Start[B]; K < Fields.Start[B + 1]; ++K)
    {
        const FSurfacePolygon& P = Items[Fields.Items[K]];
        if (X >= P.MinX && X <= P.MaxX && Y >= P.MinY && Y <= P.MaxY && PointInPolygon(P.Points, X, Y))
            return &P.Id;
    }
    return nullptr;
}

size_t FSurfaceMap::MemoryBytes() const
{
    size_t Bytes = sizeof(*this);
    for (const FSurfacePolygon& P : Items)
        Bytes += sizeof(P) + P.Points.capacity() * sizeof(FPoint2) + P.Id.capacity();
    for (const FBucketTable* T : {&All, &Fields})
        Bytes += T->Start.capacity() * sizeof(uint32_t) + T->Items.capacity() * sizeof(uint16_t) +
                 T->Uniform.capacity() * sizeof(int32_t);
    return Bytes;
}

// ---- FU8Grid -------------------------------------------------------------------------------------------------

void FU8Grid::Reset(uint32_t InWidth, uint32_t InHeight, double InCellM, double InOriginXM, double InOriginYM,
                    uint8_t Fill)
{
    Width = InWidth, Height = InHeight, CellM = InCellM, OriginXM = InOriginXM, OriginYM = InOriginYM;
    Cells.assign(static_cast<size_t>(Width) * Height, Fill);
}

bool FU8Grid::Parse(const std::string& Bytes, const std::string& FileName, std::string& Error)
{
    if (Bytes.size() < U8HeaderBytes || std::memcmp(Bytes.data(), U8Magic, 8) != 0)
    {
        Error = FileName + ": not an ACRESU8 grid (the header must start with \"ACRESU8\")";
        return false;
    }
    const uint32_t Version = Take<uint32_t>(Bytes, 8), W = Take<uint32_t>(Bytes, 12), H = Take<uint32_t>(Bytes, 16);
    bool bReservedZero = Take<uint32_t>(Bytes, 20) == 0;
    for (size_t I = 48; I < U8HeaderBytes; ++I)
        bReservedZero = bReservedZero && Bytes[I] == 0;
    const double Cell = Take<double>(Bytes, 24), Ox = Take<double>(Bytes, 32), Oy = Take<double>(Bytes, 40);
    if (Version != 1)
    {
        Error = FileName + ": version " + std::to_string(Version) + ": only version 1 is known";
        return false;
    }
    if (!bReservedZero)
    {
        Error = FileName + ": the reserved header bytes (20 .. 23, 48 .. 63) must be 0";
        return false;
    }
    if (W == 0 || H == 0 || W > 100000 || H > 100000)
    {
        Error = FileName + ": width " + std::to_string(W) + " x height " + std::to_string(H) + ": must be 1 .. 100000 each";
        return false;
    }
    if (!std::isfinite(Cell) || !(Cell > 0.0) || !std::isfinite(Ox) || !std::isfinite(Oy))
    {
        Error = FileName + ": cell size and origin must be finite, the cell size > 0";
        return false;
    }
    // Bound what a small file can ask for: a farm is laid out over the grid's extent.
    if (!(Cell >= MinCellM && Cell <= MaxCellM) || !(W * Cell <= MaxExtentM && H * Cell <= MaxExtentM) ||
        !(std::abs(Ox) <= MaxOriginM && std::abs(Oy) <= MaxOriginM))
    {
        Error = FileName + ": cell " + std::to_string(Cell) + " m, " + std::to_string(W) + " x " + std::to_string(H) +
                " cells from (" + std::to_string(Ox) + ", " + std::to_string(Oy) + ") m: the cell must be " +
                std::to_string(MinCellM) + " .. " + std::to_string(MaxCellM) + " m, the grid at most " +
                std::to_string(MaxExtentM) + " m on a side, the origin within " + std::to_string(MaxOriginM) + " m";
        return false;
    }
    const size_t Expected = U8HeaderBytes + static_cast<size_t>(W) * H;
    if (Bytes.size() != Expected)
    {
        Error = FileName + ": " + std::to_string(Bytes.size()) + " bytes: a " + std::to_string(W) + " x " +
                std::to_string(H) + " grid has " + std::to_string(Expected) + " (truncated or padded)";
        return false;
    }
    Reset(W, H, Cell, Ox, Oy, 0);
    std::memcpy(Cells.data(), Bytes.data() + U8HeaderBytes, Cells.size());
    return true;
}

std::optional<size_t> FU8Grid::FirstCellNotIn(const std::array<bool, 256>& Allowed) const
{
    for (size_t I = 0; I < Cells.size(); ++I)
        if (!Allowed[Cells[I]])
            return I;
    return std::nullopt;
}

std::string FU8Grid::CellName(size_t Index) const
{
    return "cell (" + std::to_string(Index % Width) + ", " + std::to_string(Index / Width) + ")";
}

bool FU8Grid::Load(const std::string& Path, std::string& Error)
{
    const auto Bytes = ReadWholeFile(Path, Error);
    return Bytes && Parse(*Bytes, Path, Error);
}

std::string FU8Grid::Serialize() const
{
    std::string Out(U8Magic, 8);
    PutU8<uint32_t>(Out, 1);
    PutU8<uint32_t>(Out, Width);
    PutU8<uint32_t>(Out, Height);
    PutU8<uint32_t>(Out, 0);
    PutU8<double>(Out, CellM);
    PutU8<double>(Out, OriginXM);
    PutU8<double>(Out, OriginYM);
    Out.append(16, '\0');
    Out.append(reinterpret_cast<const char*>(Cells.data()), Cells.size());
    return Out;
}

std::optional<size_t> FU8Grid::CellIndex(double X, double Y) const
{
    const double U = (X - OriginXM) / CellM, V = (Y - OriginYM) / CellM;
    if (Cells.empty() || !(U >= 0.0 && V >= 0.0 && U < Width && V < Height))
        return std::nullopt; // also NaN
    // Non-negative: truncation is the floor.
    return static_cast<size_t>(static_cast<uint32_t>(V)) * Width + static_cast<uint32_t>(U);
}

std::optional<uint8_t> FU8Grid::ValueAt(double X, double Y) const
{
    int64_t Cell = -1;
    return ValueAt(X, Y, Cell);
}

std::optional<uint8_t> FU8Grid::ValueAt(double X, double Y, int64_t& Cell) const
{
    const std::optional<size_t> I = CellIndex(X, Y);
    Cell = I ? static_cast<int64_t>(*I) : -1;
    return I ? std::optional<uint8_t>(Cells[*I]) : std::nullopt;
}

void FU8Grid::PrefetchCell(int64_t Cell) const
{
    if (Cell >= 0 && static_cast<size_t>(Cell) < Cells.size())
        PrefetchBytes(&Cells[static_cast<size_t>(Cell)], 1);
}

// ---- Selection -------------------------------------------------------------------------------------------------

ESurfaceClass FSurfaceSource::ClassAt(double X, double Y) const
{
    if (Polygons && !Polygons->Empty())
        return Polygons->ClassAt(X, Y);
    if (SurveyGrid)
    {
        const auto V = SurveyGrid->ValueAt(X, Y);
        return V && *V < SurfaceClassCount ? static_cast<ESurfaceClass>(*V) : ESurfaceClass::Field;
    }
    if (RoadMask)
    {
        const auto V = RoadMask->ValueAt(X, Y);
        return V && *V != 0 ? ESurfaceClass::Gravel : ESurfaceClass::Field;
    }
    return ESurfaceClass::Field;
}

std::optional<FSurfaceChoice> SurfaceChoiceForKey(int Key)
{
    if (Key == 0)
        return FSurfaceChoice{};
    if (Key >= 1 && Key <= 6)
        return FSurfaceChoice{Key - 1};
    return std::nullopt;
}

std::optional<FSurfaceChoice> SurfaceChoiceForName(const FVehicleConfig& Config, const std::string& Name,
                                                   std::string& Error)
{
    if (Name == "mapped")
        return FSurfaceChoice{};
    if (const FSurfaceTemplate* T = Config.FindSurface(Name))
        return FSurfaceChoice{T->Index};
    std::string Names = "mapped";
    for (const FSurfaceTemplate& T : Config.Surfaces)
        Names += ", " + T.Name;
    Error = "-VehicleSurface=" + Name + ": unknown surface template; valid: " + Names;
    return std::nullopt;
}

FClassTemplates MappedTemplates(const FVehicleConfig& Config)
{
    FClassTemplates T{};
    const FSurfaceTemplate* Fallback = Config.FindSurface("dry_soil");
    if (!Fallback && !Config.Surfaces.empty())
        Fallback = &Config.Surfaces.front();
    for (int K = 0; K < SurfaceClassCount; ++K)
    {
        T[K] = Config.FindSurface(TemplateForSurfaceClass(static_cast<ESurfaceClass>(K)));
        if (!T[K])
            T[K] = Fallback;
    }
    return T;
}

FSurfaceSelection SampleSurface(const FVehicleConfig& Config, const FClassTemplates& Templates,
                                const FSurfaceChoice& Choice, const FSurfaceSource& Source, double X, double Y,
                                int64_t* Bucket)
{
    FSurfaceSelection S;
    if (Bucket)
        *Bucket = -1;
    if (!Choice.bMapped())
    {
        S.bMapped = false;
        S.Template = Config.SurfaceByIndex(Choice.TemplateIndex);
        if (!S.Template)
            S.Template = Templates[static_cast<int>(ESurfaceClass::Field)];
        return S;
    }
    if (Source.Polygons && !Source.Polygons->Empty())
    {
        const FMapHit Hit = Source.Polygons->HitAt(X, Y, Bucket);
        S.MapClass = Hit.Class;
        S.MapPolygon = Hit.Polygon;
    }
    else
        S.MapClass = Source.ClassAt(X, Y);
    S.Template = Templates[static_cast<int>(S.MapClass)];
    return S;
}

FSurfaceSelection SampleSurface(const FVehicleConfig& Config, const FSurfaceChoice& Choice,
                                const FSurfaceSource& Source, double X, double Y)
{
    return SampleSurface(Config, MappedTemplates(Config), Choice, Source, X, Y);
}

const FSoilUnit* FSoilUnits::UnitAt(double X, double Y, int64_t* Cell) const
{
    int64_t Unused = -1;
    const auto V = Grid.ValueAt(X, Y, Cell ? *Cell : Unused);
    if (!V || *V == 255)
        return nullptr;
    for (const FSoilUnit& U : Units)
        if (U.Id == *V)
            return &U;
    return nullptr;
}

FSoilClassAt SoilLibraryClassAt(const FSoilSelectionContext& Ctx, double X, double Y, int64_t* UnitCell)
{
    FSoilClassAt R;
    if (UnitCell)
        *UnitCell = -1;
    const std::string* Field = Ctx.Map && Ctx.Fields ? Ctx.Map->FieldAt(X, Y) : nullptr; // no settings: no look-up
    const FFieldSoilSetting* Setting = nullptr;
    if (Field)
    {
        const auto It = Ctx.Fields->find(*Field);
        if (It != Ctx.Fields->end())
            Setting = &It->second;
    }
    // 1. A texture preset of the field (a class id, or a texture group name).
    if (Setting && !Setting->PresetClassId.empty())
    {
        if (const FSoilClass* C = FindSoilClass(Setting->PresetClassId))
            return {C, ESoilRule::FieldPreset, std::nullopt};
        if (const auto T = ParseSoilTexture(Setting->PresetClassId))
            return {&SoilClassFromTexture(*T), ESoilRule::FieldPreset, T};
    }
    // soil.class (or -VehicleSoilClass=) as a class id: all wheels use it, after the presets.
    const std::string_view Configured =
        !Ctx.OptionClass.empty() ? std::string_view(Ctx.OptionClass) : (Ctx.Soil ? std::string_view(Ctx.Soil->ClassId) : std::string_view("auto"));
    if (Configured != "auto")
        if (const FSoilClass* C = FindSoilClass(Configured))
            return {C, ESoilRule::ConfiguredClass, std::nullopt};
    // 2. -VehicleSoilTexture=.
    if (Ctx.OptionTexture)
        return {&SoilClassFromTexture(*Ctx.OptionTexture), ESoilRule::OptionTexture, Ctx.OptionTexture};
    // 3. A custom soil of the field: the group of its wilting point.
    if (Setting && Setting->CustomWiltingTheta)
    {
        const ESoilTexture T = SoilTextureFromWiltingPoint(*Setting->CustomWiltingTheta);
        return {&SoilClassFromTexture(T), ESoilRule::CustomSoil, T};
    }
    // 4 to 6. The soil unit of the survey cell.
    if (const FSoilUnit* U = Ctx.Units ? Ctx.Units->UnitAt(X, Y, UnitCell) : nullptr)
    {
        const ESoilTexture T = SoilTextureFromWiltingPoint(U->WiltingTheta);
        return {&SoilClassFromTexture(T), ESoilRule::SoilUnit, T};
    }
    // 7. Outside the soil grid.
    R.Class = &SoilClassFromTexture(ESoilTexture::Medium); // silt loam
    R.Rule = ESoilRule::OutsideGrid;
    return R;
}

// The texture of the rule that chose the class, so that the two never disagree (a preset or a configured class
// before the option, a configured class before the soil unit).
std::optional<ESoilTexture> SoilTextureAt(const FSoilSelectionContext& Ctx, double X, double Y)
{
    return SoilLibraryClassAt(Ctx, X, Y).Texture;
}

double UndisturbedDensityKgM3(const FSoilClass& Class, bool bTilled, double TrafficCompaction,
                              double ConfiguredDensityKgM3)
{
    if (bTilled)
        return Class.LooseDensityKgM3;
    if (TrafficCompaction > 0.0)
        return DensityFromCompaction(Class, TrafficCompaction);
    if (ConfiguredDensityKgM3 > 0.0)
        return ConfiguredDensityKgM3;
    return Class.FirmDensityKgM3;
}
} // namespace Acres
