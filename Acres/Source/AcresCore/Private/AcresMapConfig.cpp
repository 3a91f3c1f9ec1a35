// AcresMapConfig.cpp: the loaders of the map files ACRE/surface_polygons.json and ACRE/soils.json.
#include "AcresSurfaceMap.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace Acres
{
namespace
{
using Json = nlohmann::json;

std::optional<Json> ParseJson(const std::string& Text, const std::string& FileName, std::vector<std::string>& Errors)
{
    try
    {
        return Json::parse(Text);
    }
    catch (const Json::exception& E) // parse errors, and numbers out of range
    {
        Errors.push_back(FileName + ": not valid JSON: " + E.what());
        return std::nullopt;
    }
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
    const Json& List = (*J)["polygons"];
    if (List.size() > 65535)
        Errors.push_back(FileName + ": polygons: " + std::to_string(List.size()) + " polygons: at most 65535");
    std::vector<FSurfacePolygon> Polygons;
    for (size_t I = 0; I < List.size() && Errors.size() == Before; ++I)
    {
        const Json& E = List[I];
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
            Errors.push_back(Path + ".class" + (E.contains("class") ? " = " + E["class"].dump() : std::string()) +
                             ": must be one of field, asphalt, concrete, gravel, dirt, grass_lane, grass");
            continue;
        }
        P.Class = *Class;
        P.Priority = SurfaceClassPriority(P.Class);
        if (E.contains("priority"))
        {
            if (!E["priority"].is_number_integer() || E["priority"].get<int64_t>() < 0 || E["priority"].get<int64_t>() > 1000)
            {
                Errors.push_back(Path + ".priority = " + E["priority"].dump() + ": must be an integer in 0 .. 1000");
                continue;
            }
            P.Priority = E["priority"].get<int>();
        }
        const Json* Points = E.contains("points") ? &E["points"] : nullptr;
        if (!Points || !Points->is_array() || Points->size() < 3)
        {
            Errors.push_back(Path + ".points: must be a list of at least 3 [x, y] points in metres");
            continue;
        }
        bool bGood = true;
        for (size_t K = 0; K < Points->size() && bGood; ++K)
        {
            const Json& Q = (*Points)[K];
            if (!Q.is_array() || Q.size() != 2 || !Q[0].is_number() || !Q[1].is_number() ||
                !std::isfinite(Q[0].get<double>()) || !std::isfinite(Q[1].get<double>()) ||
                std::abs(Q[0].get<double>()) > 1e7 || std::abs(Q[1].get<double>()) > 1e7)
            {
                Errors.push_back(Path + ".points[" + std::to_string(K) + "] = " + Q.dump() +
                                 ": must be [x, y], finite, within 10000 km");
                bGood = false;
                break;
            }
            P.Points.push_back({Q[0].get<double>(), Q[1].get<double>()});
        }
        if (!bGood)
            continue;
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
    Units.clear();
    const Json& List = (*J)["units"];
    for (size_t I = 0; I < List.size(); ++I)
    {
        const Json& E = List[I];
        const std::string Path = FileName + ": units[" + std::to_string(I) + "]";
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
                             (E.contains("wilting_theta") ? " = " + E["wilting_theta"].dump() : std::string()) +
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
