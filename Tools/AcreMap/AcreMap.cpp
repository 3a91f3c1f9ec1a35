// AcreMap.cpp: the stand-in ACRE map. A 6 x 6 grid of fields of 380 m, separated by 20 m corridors: the county
// roads (asphalt with grass verges) cross in the middle; gravel tracks with verges and dirt tracks with grass lanes
// between the other fields; a grass border; a farmstead with a concrete yard and gravel aprons in an L-shaped
// (concave) field; bent grass waterways; grass filter strips along field edges.
#include "AcreMap.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace Acres::AcreMap
{
namespace
{
constexpr double Pitch = 400.0, Corridor = 20.0, FieldSize = 380.0;

FSurfacePolygon Rect(std::string Id, ESurfaceClass C, double X0, double Y0, double X1, double Y1)
{
    FSurfacePolygon P;
    P.Id = std::move(Id);
    P.Class = C;
    P.Priority = SurfaceClassPriority(C);
    P.Points = {{X0, Y0}, {X1, Y0}, {X1, Y1}, {X0, Y1}};
    return P;
}

// A strip along a corridor: Along is x (horizontal corridor) or y; [A0, A1] along, [C0, C1] across.
FSurfacePolygon Strip(std::string Id, ESurfaceClass C, bool bHorizontal, double A0, double A1, double C0, double C1)
{
    return bHorizontal ? Rect(std::move(Id), C, A0, C0, A1, C1) : Rect(std::move(Id), C, C0, A0, C1, A1);
}

std::string Num(double V)
{
    char B[32];
    std::snprintf(B, sizeof B, "%.3f", V);
    return B;
}

// Soil unit of a point: smooth bands over the farm; F21 is Raub silt loam (medium) throughout.
int SoilUnit(double X, double Y)
{
    const FBox F21 = FieldBox(2, 1);
    if (X >= F21.MinX - 10 && X <= F21.MaxX + 10 && Y >= F21.MinY - 10 && Y <= F21.MaxY + 10)
        return 2;
    const double U = std::sin(X / 310.0) + std::cos(Y / 270.0) + 0.5 * std::sin((X + Y) / 150.0);
    if (X > 1900 && Y > 1900)
        return 5; // the sandy rise in the north-east
    if (U < -1.0)
        return 0;
    if (U < -0.1)
        return 1;
    if (U < 0.8)
        return 2;
    if (U < 1.4)
        return 3;
    return 4;
}
} // namespace

FBox FieldBox(int Row, int Column)
{
    const double X0 = Corridor + (Column - 1) * Pitch, Y0 = Corridor + (Row - 1) * Pitch;
    return {X0, Y0, X0 + FieldSize, Y0 + FieldSize};
}

FContent Generate()
{
    FContent Out;
    std::vector<FSurfacePolygon>& P = Out.Polygons;
    // Fields (class field, priority 0): they name the fields; the farmstead block (row 4, column 4) is an L.
    for (int Row = 1; Row <= 6; ++Row)
        for (int Col = 1; Col <= 6; ++Col)
        {
            const FBox B = FieldBox(Row, Col);
            const std::string Id = "F" + std::to_string(Row) + std::to_string(Col);
            if (Row == 4 && Col == 4)
            {
                FSurfacePolygon L;
                L.Id = Id;
                L.Class = ESurfaceClass::Field;
                L.Points = {{B.MinX, B.MinY}, {B.MaxX, B.MinY}, {B.MaxX, B.MinY + 180}, {B.MinX + 200, B.MinY + 180},
                            {B.MinX + 200, B.MaxY}, {B.MinX, B.MaxY}};
                P.push_back(L);
                continue;
            }
            P.push_back(Rect(Id, ESurfaceClass::Field, B.MinX, B.MinY, B.MaxX, B.MaxY));
        }
    // Corridors k = 0 .. 6 in both directions, split at the crossings.
    for (int Dir = 0; Dir < 2; ++Dir)
    {
        const bool bHorizontal = Dir == 0;
        for (int K = 0; K <= 6; ++K)
        {
            const double C0 = K * Pitch, Mid = C0 + 0.5 * Corridor;
            for (int S = 0; S < 6; ++S)
            {
                const double A0 = S * Pitch + Corridor, A1 = (S + 1) * Pitch;
                const std::string Tag = std::string(bHorizontal ? "ew" : "ns") + std::to_string(K) + "_" + std::to_string(S);
                if (K == 0 || K == 6)
                    P.push_back(Strip("border_" + Tag, ESurfaceClass::Grass, bHorizontal, A0 - Corridor, A1, C0, C0 + Corridor));
                else if (K == 3)
                {
                    P.push_back(Strip("road_" + Tag, ESurfaceClass::Asphalt, bHorizontal, A0 - Corridor, A1, Mid - 3.5, Mid + 3.5));
                    P.push_back(Strip("verge_a_" + Tag, ESurfaceClass::Grass, bHorizontal, A0, A1, Mid - 6.5, Mid - 3.5));
                    P.push_back(Strip("verge_b_" + Tag, ESurfaceClass::Grass, bHorizontal, A0, A1, Mid + 3.5, Mid + 6.5));
                }
                else if (K == 1 || K == 5)
                {
                    P.push_back(Strip("gravel_" + Tag, ESurfaceClass::Gravel, bHorizontal, A0 - Corridor, A1, Mid - 2.0, Mid + 2.0));
                    P.push_back(Strip("verge_a_" + Tag, ESurfaceClass::Grass, bHorizontal, A0, A1, Mid - 4.0, Mid - 2.0));
                    P.push_back(Strip("verge_b_" + Tag, ESurfaceClass::Grass, bHorizontal, A0, A1, Mid + 2.0, Mid + 4.0));
                }
                else
                {
                    P.push_back(Strip("dirt_" + Tag, ESurfaceClass::Dirt, bHorizontal, A0 - Corridor, A1, Mid - 1.5, Mid + 1.5));
                    P.push_back(Strip("lane_" + Tag, ESurfaceClass::GrassLane, bHorizontal, A0, A1, Mid + 1.5, Mid + 7.5));
                }
            }
        }
    }
    // Farmstead in the north-east notch of F44: a concrete yard, gravel aprons, building pads, a lawn.
    const FBox F44 = FieldBox(4, 4);
    const double Fx = F44.MinX + 200, Fy = F44.MinY + 180;
    P.push_back(Rect("farmstead_lawn", ESurfaceClass::Grass, Fx, Fy, F44.MaxX, F44.MaxY));
    P.push_back(Rect("farmstead_apron_w", ESurfaceClass::Gravel, Fx + 10, Fy + 10, Fx + 50, F44.MaxY - 10));
    P.push_back(Rect("farmstead_apron_n", ESurfaceClass::Gravel, Fx + 10, F44.MaxY - 50, F44.MaxX - 10, F44.MaxY - 10));
    P.push_back(Rect("farmstead_yard", ESurfaceClass::Concrete, Fx + 40, Fy + 40, F44.MaxX - 20, F44.MaxY - 40));
    for (int B = 0; B < 4; ++B)
        P.push_back(Rect("shed_pad_" + std::to_string(B), ESurfaceClass::Concrete, Fx + 60 + B * 25, Fy + 60,
                         Fx + 80 + B * 25, Fy + 100));
    P.push_back(Rect("farmstead_drive", ESurfaceClass::Asphalt, Fx + 60, F44.MaxY - 12, Fx + 67, F44.MaxY + 20));
    // Bent grass waterways (concave) across some fields.
    for (int Row = 1; Row <= 6; ++Row)
        for (int Col = 1; Col <= 6; ++Col)
        {
            if ((Row + 2 * Col) % 3 != 0 || (Row == 2 && Col == 1) || (Row == 4 && Col == 4))
                continue;
            const FBox B = FieldBox(Row, Col);
            FSurfacePolygon W;
            W.Id = "waterway_F" + std::to_string(Row) + std::to_string(Col);
            W.Class = ESurfaceClass::Grass;
            W.Priority = SurfaceClassPriority(W.Class);
            const double X = B.MinX + 150, Y = B.MinY;
            W.Points = {{X, Y}, {X + 12, Y}, {X + 12, Y + 200}, {X + 120, Y + 260}, {X + 114, Y + 270}, {X, Y + 208}};
            P.push_back(W);
        }
    // Filter strips along field edges, in a fixed order, to the count of the surveyed file.
    for (int I = 0; static_cast<int>(P.size()) < PolygonCount; ++I)
    {
        const int Row = 1 + (I / 4) % 6, Col = 1 + (I / 24) % 6, Side = I % 4;
        if ((Row == 2 && Col == 1) || (Row == 4 && Col == 4))
            continue;
        const FBox B = FieldBox(Row, Col);
        const double Slot = 95.0 * ((I / 144) % 4);
        const std::string Id = "strip_F" + std::to_string(Row) + std::to_string(Col) + "_" + std::to_string(I);
        const double A = Slot, Len = 90.0;
        switch (Side)
        {
        case 0: P.push_back(Rect(Id, ESurfaceClass::Grass, B.MinX + A, B.MinY, B.MinX + A + Len, B.MinY + 5)); break;
        case 1: P.push_back(Rect(Id, ESurfaceClass::Grass, B.MinX + A, B.MaxY - 5, B.MinX + A + Len, B.MaxY)); break;
        case 2: P.push_back(Rect(Id, ESurfaceClass::Grass, B.MinX, B.MinY + A, B.MinX + 5, B.MinY + A + Len)); break;
        default: P.push_back(Rect(Id, ESurfaceClass::Grass, B.MaxX - 5, B.MinY + A, B.MaxX, B.MinY + A + Len)); break;
        }
    }
    if (static_cast<int>(P.size()) != PolygonCount)
        throw std::logic_error("the ACRE stand-in has more polygons than the surveyed file");

    // surface_polygons.json: one polygon per line.
    std::string J = "{\n  \"format\": \"acres-surface-polygons\",\n  \"version\": 1,\n"
                    "  \"note\": \"Stand-in for the ACRE survey (Tools/AcreMap). x east, y north, metres from the "
                    "south-west corner.\",\n  \"polygons\": [\n";
    for (size_t I = 0; I < P.size(); ++I)
    {
        J += "    {\"id\": \"" + P[I].Id + "\", \"class\": \"" + SurfaceClassName(P[I].Class) +
             "\", \"priority\": " + std::to_string(P[I].Priority) + ", \"points\": [";
        for (size_t K = 0; K < P[I].Points.size(); ++K)
            J += (K ? ", [" : "[") + Num(P[I].Points[K].X) + ", " + Num(P[I].Points[K].Y) + "]";
        J += std::string("]}") + (I + 1 < P.size() ? ",\n" : "\n");
    }
    J += "  ]\n}\n";
    Out.SurfacePolygonsJson = J;

    // surfaces.u8: the class at the centre of each 4 m cell.
    FSurfaceMap Map;
    Map.Build(P);
    FU8Grid Surfaces;
    const uint32_t N4 = static_cast<uint32_t>(MapSizeM / 4.0) + 1;
    Surfaces.Reset(N4, N4, 4.0, 0.0, 0.0, 0);
    for (uint32_t R = 0; R < N4; ++R)
        for (uint32_t C = 0; C < N4; ++C)
            Surfaces.At(C, R) = static_cast<uint8_t>(Map.ClassAt((C + 0.5) * 4.0, (R + 0.5) * 4.0));
    Out.SurfacesU8 = Surfaces.Serialize();

    // soil_units.u8 (10 m cells) and soils.json.
    FU8Grid Units;
    const uint32_t N10 = static_cast<uint32_t>(MapSizeM / 10.0) + 1;
    Units.Reset(N10, N10, 10.0, 0.0, 0.0, 255);
    for (uint32_t R = 0; R < N10; ++R)
        for (uint32_t C = 0; C < N10; ++C)
            Units.At(C, R) = static_cast<uint8_t>(SoilUnit((C + 0.5) * 10.0, (R + 0.5) * 10.0));
    Out.SoilUnitsU8 = Units.Serialize();
    Out.SoilsJson = R"({
  "format": "acres-soils",
  "version": 1,
  "note": "Stand-in soil units for the ACRE map (Tools/AcreMap). Wilting points in m^3/m^3: fine >= 0.19, coarse <= 0.10.",
  "units": [
    {"id": 0, "name": "Drummer silty clay loam", "wilting_theta": 0.22},
    {"id": 1, "name": "Chalmers silty clay loam", "wilting_theta": 0.20},
    {"id": 2, "name": "Raub silt loam", "wilting_theta": 0.14},
    {"id": 3, "name": "Fincastle silt loam", "wilting_theta": 0.12},
    {"id": 4, "name": "Toronto silt loam", "wilting_theta": 0.13},
    {"id": 5, "name": "Tracy sandy loam", "wilting_theta": 0.08}
  ]
}
)";
    return Out;
}
} // namespace Acres::AcreMap
