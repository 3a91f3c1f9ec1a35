// AcresMapConfig.cpp: the loaders of the map files ACRE/surface_polygons.json and ACRE/soils.json.
#include "AcresSurfaceMap.h"

#include "AcresJson.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

namespace Acres
{
namespace
{
using MapJson = nlohmann::json;

std::optional<MapJson> ParseJson(const std::string& Text, const std::string& FileName, std::vector<std::string>& Errors)
{
    MapJson J;
    std::string Error;
    if (!ParseJsonStrict(Text, FileName, J, Error))
    {
        Errors.push_back(Error);
        return std::nullopt;
    }
    return J;
}

// "format" and "version", where a file has them, name this kind of file and version 1.
void CheckFormat(const MapJson& J, const std::string& FileName, const char* Format, bool bRequired,
                 std::vector<std::string>& Errors)
{
    if (J.contains("format") ? !(J["format"].is_string() && J["format"] == Format) : bRequired)
        Errors.push_back(FileName + ": format" + (J.contains("format") ? " = " + ShortJson(J["format"]) : ": missing") +
                         ": must be \"" + Format + "\"");
    if (J.contains("version") ? !(J["version"].is_number_integer() && J["version"] == 1) : bRequired)
        Errors.push_back(FileName + ": version" +
                         (J.contains("version") ? " = " + ShortJson(J["version"]) : ": missing") +
                         ": this build reads version 1 of " + Format);
    if (J.contains("note") && !J["note"].is_string())
        Errors.push_back(FileName + ": note: must be a string");
}

// True when segments AB and CD share a point (touching and collinear overlaps included).
bool SegmentsMeet(const FPoint2& A, const FPoint2& B, const FPoint2& C, const FPoint2& D)
{
    auto Cross = [](const FPoint2& O, const FPoint2& P, const FPoint2& Q) {
        return (P.X - O.X) * (Q.Y - O.Y) - (P.Y - O.Y) * (Q.X - O.X);
    };
    auto Sign = [](double V) { return (V > 0.0) - (V < 0.0); };
    auto OnSegment = [](const FPoint2& P, const FPoint2& Q, const FPoint2& R) { // R on PQ, given collinear
        return std::min(P.X, Q.X) <= R.X && R.X <= std::max(P.X, Q.X) && std::min(P.Y, Q.Y) <= R.Y &&
               R.Y <= std::max(P.Y, Q.Y);
    };
    const int D1 = Sign(Cross(A, B, C)), D2 = Sign(Cross(A, B, D)), D3 = Sign(Cross(C, D, A)), D4 = Sign(Cross(C, D, B));
    if (D1 * D2 < 0 && D3 * D4 < 0)
        return true;
    return (D1 == 0 && OnSegment(A, B, C)) || (D2 == 0 && OnSegment(A, B, D)) || (D3 == 0 && OnSegment(C, D, A)) ||
           (D4 == 0 && OnSegment(C, D, B));
}

// The reason a polygon is not simple (a repeated point, a doubled loop, a bow-tie), or empty. O(n^2) in the points,
// bounded by MaxPolygonPoints.
std::string NotSimple(const std::vector<FPoint2>& P)
{
    const size_t N = P.size();
    for (size_t I = 0; I < N; ++I)
        for (size_t J = I + 1; J < N; ++J)
            if (P[I].X == P[J].X && P[I].Y == P[J].Y)
                return "points[" + std::to_string(J) + "] repeats points[" + std::to_string(I) +
                       "] (the polygon is closed implicitly; a loop must not be given twice)";
    for (size_t I = 0; I < N; ++I)
        for (size_t J = I + 1; J < N; ++J)
        {
            if (J == I + 1 || (I == 0 && J == N - 1))
                continue; // neighbouring edges share their corner
            if (SegmentsMeet(P[I], P[(I + 1) % N], P[J], P[(J + 1) % N]))
                return "edges " + std::to_string(I) + " and " + std::to_string(J) +
                       " cross or touch (a bow-tie or a doubled loop; a polygon must be simple)";
        }
    return {};
}

double SignedArea(const std::vector<FPoint2>& P)
{
    double A = 0.0;
    for (size_t I = 0, J = P.size() - 1; I < P.size(); J = I++)
        A += (P[J].X * P[I].Y - P[I].X * P[J].Y);
    return 0.5 * A;
}
} // namespace

bool FSurfaceMap::Parse(const std::string& Text, const std::string& FileName, std::vector<std::string>& Errors)
{
    const size_t Before = Errors.size();
    const auto J = ParseJson(Text, FileName, Errors);
    if (!J)
        return false;
    if (!J->is_object() || !J->contains("polygons") || !(*J)["polygons"].is_array())
    {
        Errors.push_back(FileName + ": must be an object with a list \"polygons\"");
        return false;
    }
    for (auto It = J->begin(); It != J->end(); ++It)
        if (It.key() != "polygons" && It.key() != "format" && It.key() != "version" && It.key() != "note")
            Errors.push_back(FileName + ": " + It.key() + ": unknown key");
    CheckFormat(*J, FileName, "acres-surface-polygons", false, Errors);
    const MapJson& List = (*J)["polygons"];
    if (List.size() > 65535)
        Errors.push_back(FileName + ": polygons: " + std::to_string(List.size()) + " polygons: at most 65535");
    size_t TotalPoints = 0;
    for (const MapJson& E : List)
        if (E.is_object() && E.contains("points") && E["points"].is_array())
            TotalPoints += E["points"].size();
    if (TotalPoints > MaxMapPoints)
        Errors.push_back(FileName + ": polygons: " + std::to_string(TotalPoints) + " points in all: at most " +
                         std::to_string(MaxMapPoints));
    std::vector<FSurfacePolygon> Polygons;
    for (size_t I = 0; I < List.size() && Errors.size() == Before; ++I)
    {
        const MapJson& E = List[I];
        const std::string Path = FileName + ": polygons[" + std::to_string(I) + "]";
        if (!E.is_object())
        {
            Errors.push_back(Path + ": must be an object with class and points");
            continue;
        }
        FSurfacePolygon P;
        if (E.contains("id") && E["id"].is_string())
            P.Id = E["id"].get<std::string>();
        const auto Class = E.contains("class") && E["class"].is_string()
                               ? ParseSurfaceClass(E["class"].get<std::string>())
                               : std::nullopt;
        if (!Class)
        {
            Errors.push_back(Path + ".class" + (E.contains("class") ? " = " + ShortJson(E["class"]) : std::string()) +
                             ": must be one of field, asphalt, concrete, gravel, dirt, grass_lane, grass");
            continue;
        }
        P.Class = *Class;
        P.Priority = SurfaceClassPriority(P.Class);
        if (E.contains("priority"))
        {
            if (!E["priority"].is_number_integer() || E["priority"].get<int64_t>() < 0 || E["priority"].get<int64_t>() > 1000)
            {
                Errors.push_back(Path + ".priority = " + ShortJson(E["priority"]) + ": must be an integer in 0 .. 1000");
                continue;
            }
            P.Priority = E["priority"].get<int>();
        }
        const MapJson* Points = E.contains("points") ? &E["points"] : nullptr;
        if (!Points || !Points->is_array() || Points->size() < 3 || Points->size() > MaxPolygonPoints)
        {
            Errors.push_back(Path + ".points" + (Points && Points->is_array() ? " (" + std::to_string(Points->size()) + " points)" : std::string()) +
                             ": must be a list of 3 .. " + std::to_string(MaxPolygonPoints) + " [x, y] points in metres");
            continue;
        }
        bool bGood = true;
        for (size_t K = 0; K < Points->size() && bGood; ++K)
        {
            const MapJson& Q = (*Points)[K];
            if (!Q.is_array() || Q.size() != 2 || !Q[0].is_number() || !Q[1].is_number() ||
                !std::isfinite(Q[0].get<double>()) || !std::isfinite(Q[1].get<double>()) ||
                std::abs(Q[0].get<double>()) > 1e7 || std::abs(Q[1].get<double>()) > 1e7)
            {
                Errors.push_back(Path + ".points[" + std::to_string(K) + "] = " + ShortJson(Q) +
                                 ": must be [x, y], finite, within 10000 km");
                bGood = false;
                break;
            }
            P.Points.push_back({Q[0].get<double>(), Q[1].get<double>()});
        }
        if (!bGood)
            continue;
        if (const std::string Why = NotSimple(P.Points); !Why.empty())
        {
            Errors.push_back(Path + ".points: " + Why);
            continue;
        }
        if (std::abs(SignedArea(P.Points)) < 1e-6)
        {
            Errors.push_back(Path + ".points: the polygon has no area (malformed)");
            continue;
        }
        for (auto K = E.begin(); K != E.end(); ++K)
            if (K.key() != "id" && K.key() != "class" && K.key() != "priority" && K.key() != "points")
                Errors.push_back(Path + "." + K.key() + ": unknown key");
        Polygons.push_back(std::move(P));
    }
    if (Errors.size() != Before)
        return false;
    std::string Error;
    if (!Build(std::move(Polygons), &Error))
    {
        Errors.push_back(FileName + ": polygons: " + Error);
        return false;
    }
    return true;
}

bool FSoilUnits::Parse(const std::string& Text, const std::string& FileName, std::vector<std::string>& Errors)
{
    const size_t Before = Errors.size();
    const auto J = ParseJson(Text, FileName, Errors);
    if (!J)
        return false;
    if (!J->is_object() || !J->contains("units") || !(*J)["units"].is_array())
    {
        Errors.push_back(FileName + ": must be an object with a list \"units\"");
        return false;
    }
    for (auto It = J->begin(); It != J->end(); ++It)
        if (It.key() != "units" && It.key() != "format" && It.key() != "version" && It.key() != "note")
            Errors.push_back(FileName + ": " + It.key() + ": unknown key");
    CheckFormat(*J, FileName, "acres-soils", true, Errors);
    Units.clear();
    const MapJson& List = (*J)["units"];
    if (List.size() > 255)
        Errors.push_back(FileName + ": units: " + std::to_string(List.size()) + " units: at most 255 (ids 0 .. 254)");
    std::set<int64_t> Ids;
    for (size_t I = 0; I < List.size() && I < 255; ++I)
    {
        const MapJson& E = List[I];
        const std::string Path = FileName + ": units[" + std::to_string(I) + "]";
        if (E.is_object())
            for (auto K = E.begin(); K != E.end(); ++K)
                if (K.key() != "id" && K.key() != "name" && K.key() != "wilting_theta")
                    Errors.push_back(Path + "." + K.key() + ": unknown key");
        if (E.is_object() && E.contains("name") && !E["name"].is_string())
            Errors.push_back(Path + ".name = " + ShortJson(E["name"]) + ": must be a string");
        if (E.is_object() && E.contains("id") && E["id"].is_number_integer() && !Ids.insert(E["id"].get<int64_t>()).second)
        {
            Errors.push_back(Path + ".id = " + ShortJson(E["id"]) + ": a second unit with this id");
            continue;
        }
        if (!E.is_object() || !E.contains("id") || !E["id"].is_number_integer() || E["id"].get<int64_t>() < 0 ||
            E["id"].get<int64_t>() > 254)
        {
            Errors.push_back(Path + ".id: must be an integer in 0 .. 254 (255 is outside the survey)");
            continue;
        }
        if (!E.contains("wilting_theta") || !E["wilting_theta"].is_number() ||
            !(E["wilting_theta"].get<double>() >= 0.0 && E["wilting_theta"].get<double>() <= 0.6))
        {
            Errors.push_back(Path + ".wilting_theta" +
                             (E.contains("wilting_theta") ? " = " + ShortJson(E["wilting_theta"]) : std::string()) +
                             ": must be a number in 0 .. 0.6 m^3/m^3");
            continue;
        }
        FSoilUnit U;
        U.Id = E["id"].get<int>();
        U.WiltingTheta = E["wilting_theta"].get<double>();
        if (E.contains("name") && E["name"].is_string())
            U.Name = E["name"].get<std::string>();
        Units.push_back(U);
    }
    return Errors.size() == Before;
}
} // namespace Acres
