// Tests of AcresMapConfig: the parsers of surface_polygons.json and soils.json, their checks and their messages.
#include "AcresSurfaceMap.h"

#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace Acres;

namespace
{
bool HasError(const std::vector<std::string>& Errors, const std::string& Text)
{
    for (const std::string& E : Errors)
        if (E.find(Text) != std::string::npos)
            return true;
    return false;
}
} // namespace

TEST(SurfaceMap, MalformedFilesGiveClearErrors)
{
    FSurfaceMap M;
    std::vector<std::string> E;
    EXPECT_FALSE(M.Parse("{ \"polygons\": [ ", "surface_polygons.json", E));
    EXPECT_TRUE(HasError(E, "surface_polygons.json: not valid JSON"));
    E.clear();
    EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "asphalt", "points": [[0,0],[1,0]]}]})", "map.json", E));
    EXPECT_TRUE(HasError(E, "map.json: polygons[0].points (2 points): must be a list of 3 .. 1024 [x, y] points in metres")) << E[0];
    E.clear();
    EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "lava", "points": [[0,0],[1,0],[1,1]]}]})", "map.json", E));
    EXPECT_TRUE(HasError(E, "map.json: polygons[0].class = \"lava\": must be one of field, asphalt")) << E[0];
    E.clear();
    EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "gravel", "points": [[0,0],[1,1],[2,2]]}]})", "map.json", E));
    EXPECT_TRUE(HasError(E, "polygons[0].points: the polygon has no area (malformed)"));
    E.clear();
    EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "gravel", "points": [[0,0],[1,"a"],[2,2]]}]})", "map.json", E));
    EXPECT_TRUE(HasError(E, "polygons[0].points[1] = [1,\"a\"]: must be [x, y], finite, within 10000 km"));
    E.clear();
    EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "gravel", "priority": -3, "points": [[0,0],[1,0],[1,1]]}]})", "m.json", E));
    EXPECT_TRUE(HasError(E, "polygons[0].priority = -3: must be an integer in 0 .. 1000"));
    E.clear();
    EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "gravel", "colour": 1, "points": [[0,0],[1,0],[1,1]]}]})", "m.json", E));
    EXPECT_TRUE(HasError(E, "polygons[0].colour: unknown key"));
    // A map far larger than a farm, or polygons whose boxes overlap without end, would take gigabytes of buckets
    // (the fuzzer's out-of-memory input): an error that names the file and the limit, and no allocation.
    E.clear();
    EXPECT_FALSE(M.Parse(R"({"polygons": [{"class": "grass", "points": [[0,0],[9e6,0],[9e6,9e6]]}]})", "big.json", E));
    EXPECT_TRUE(HasError(E, "big.json: polygons: the polygons span 9000000 m x 9000000 m: the map must fit in "
                            "4,194,304 buckets of 2 m")) << (E.empty() ? "" : E[0]);
    E.clear();
    std::string Many = R"({"polygons": [)";
    for (int I = 0; I < 20; ++I)
        Many += std::string(I ? "," : "") + R"({"class": "grass", "points": [[0,0],[4000,0],[4000,4000],[0,4000]]})";
    EXPECT_FALSE(M.Parse(Many + "]}", "overlap.json", E));
    EXPECT_TRUE(HasError(E, "overlap.json: polygons: the polygons' boxes cover 80080020 buckets of 2 m in all "
                            "(overlaps counted): at most 16,777,216")) << (E.empty() ? "" : E[0]);
    // A missing file names itself.
    E.clear();
    EXPECT_FALSE(M.Load("/nonexistent/surface_polygons.json", E));
    EXPECT_TRUE(HasError(E, "/nonexistent/surface_polygons.json: cannot open"));
}

TEST(MapConfig, PolygonsOfEitherWindingAndTheirDefaultPriority)
{
    // A square wound counter-clockwise and the same square clockwise select the same class; a polygon without a
    // priority takes its class's.
    const std::string Ccw = R"({"format": "acres-surface-polygons", "version": 1, "polygons": [
        {"id": "road", "class": "asphalt", "points": [[0,0],[10,0],[10,10],[0,10]]},
        {"id": "F1", "class": "field", "priority": 7, "points": [[20,0],[30,0],[30,10]]}]})";
    const std::string Cw = R"({"polygons": [
        {"id": "road", "class": "asphalt", "points": [[0,10],[10,10],[10,0],[0,0]]},
        {"id": "F1", "class": "field", "priority": 7, "points": [[30,10],[30,0],[20,0]]}]})";
    for (const std::string* Text : {&Ccw, &Cw})
    {
        FSurfaceMap M;
        std::vector<std::string> E;
        ASSERT_TRUE(M.Parse(*Text, "map.json", E)) << (E.empty() ? "" : E[0]);
        ASSERT_EQ(M.Polygons().size(), 2u);
        EXPECT_EQ(M.Polygons()[0].Id, "road");
        EXPECT_EQ(M.Polygons()[0].Priority, SurfaceClassPriority(ESurfaceClass::Asphalt));
        EXPECT_EQ(M.Polygons()[1].Priority, 7);
        EXPECT_EQ(M.ClassAt(5, 5), ESurfaceClass::Asphalt);
        EXPECT_EQ(M.ClassAt(29, 1), ESurfaceClass::Field);
        EXPECT_EQ(M.ClassAt(21, 9), ESurfaceClass::Field); // outside the triangle: field soil of no polygon
        EXPECT_EQ(M.HitAt(21, 9).Polygon, -1);
        ASSERT_NE(M.FieldAt(29, 1), nullptr);
        EXPECT_EQ(*M.FieldAt(29, 1), "F1");
    }
    // Another format name is refused.
    FSurfaceMap M;
    std::vector<std::string> E;
    EXPECT_FALSE(M.Parse(R"({"format": "acres-soils", "polygons": []})", "map.json", E));
    EXPECT_FALSE(E.empty());
}

TEST(MapConfig, SoilUnitsAndTheirChecks)
{
    FSoilUnits U;
    std::vector<std::string> E;
    ASSERT_TRUE(U.Parse(R"({"format": "acres-soils", "version": 1, "units": [
        {"id": 0, "name": "Drummer silty clay loam", "wilting_theta": 0.22},
        {"id": 254, "wilting_theta": 0.08}]})", "soils.json", E)) << (E.empty() ? "" : E[0]);
    ASSERT_EQ(U.Units.size(), 2u);
    EXPECT_EQ(U.Units[0].Name, "Drummer silty clay loam");
    EXPECT_DOUBLE_EQ(U.Units[0].WiltingTheta, 0.22);
    EXPECT_EQ(U.Units[1].Id, 254);
    // 255 is the grid's "outside the survey"; wilting points are 0 .. 0.6; ids are unique; the format is required.
    auto Refused = [](const std::string& Units, const std::string& Message) {
        FSoilUnits V;
        std::vector<std::string> Errors;
        const bool bParsed = V.Parse(R"({"format": "acres-soils", "units": [)" + Units + "]}", "soils.json", Errors);
        return !bParsed && HasError(Errors, Message);
    };
    EXPECT_TRUE(Refused(R"({"id": 255, "wilting_theta": 0.1})", "soils.json: units[0].id: must be an integer in 0 .. 254"));
    EXPECT_TRUE(Refused(R"({"id": 1, "wilting_theta": 0.7})", "units[0].wilting_theta = 0.7: must be a number in 0 .. 0.6"));
    EXPECT_TRUE(Refused(R"({"id": 1, "wilting_theta": 0.1}, {"id": 1, "wilting_theta": 0.2})",
                        "units[1].id = 1: a second unit with this id"));
    EXPECT_TRUE(Refused(R"({"id": 1, "wilting_theta": 0.1, "colour": 3})", "units[0].colour: unknown key"));
    E.clear();
    EXPECT_FALSE(U.Parse(R"({"units": []})", "soils.json", E));
    EXPECT_FALSE(E.empty());
}
