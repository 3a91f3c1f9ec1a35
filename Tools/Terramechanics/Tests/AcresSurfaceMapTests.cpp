// Tests of AcresSurfaceMap: polygons and their buckets, the u8 grids, SampleSurface and SoilLibraryClassAt. The
// parsers of the map files: AcresMapConfigTests.cpp; the map loader and the ground under a wheel:
// AcresWheelGroundTests.cpp.
#include "AcreMap.h"
#include "AcresConfig.h"
#include "AcresSurfaceMap.h"
#include "AcresWheelGround.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <random>

using namespace Acres;

namespace
{
FSurfacePolygon Poly(const char* Id, ESurfaceClass C, std::vector<FPoint2> Points, int Priority = -1)
{
    FSurfacePolygon P;
    P.Id = Id;
    P.Class = C;
    P.Priority = Priority >= 0 ? Priority : SurfaceClassPriority(C);
    P.Points = std::move(Points);
    return P;
}

const FMapFiles& Acre()
{
    static FMapFiles M = [] {
        FMapFiles F;
        std::vector<std::string> Errors;
        EXPECT_TRUE(LoadMapFiles(Tests::RepoPath("Content/Simulation/ACRE"), F, Errors)) << Errors.size();
        return F;
    }();
    return M;
}

const FVehicleConfig& Tractor() { return Acres::Tests::ShippedTractor(); }

} // namespace

// ---- Polygons --------------------------------------------------------------------------------------------------

TEST(SurfaceMap, PriorityTiesAndNoPolygon)
{
    FSurfaceMap M;
    M.Build({Poly("grass", ESurfaceClass::Grass, {{0, 0}, {10, 0}, {10, 10}, {0, 10}}),
             Poly("road", ESurfaceClass::Asphalt, {{4, -5}, {6, -5}, {6, 15}, {4, 15}}),
             Poly("lane_a", ESurfaceClass::GrassLane, {{20, 0}, {30, 0}, {30, 10}, {20, 10}}),
             Poly("dirt_as_lane", ESurfaceClass::Dirt, {{25, 0}, {35, 0}, {35, 10}, {25, 10}}, 20)});
    EXPECT_EQ(M.ClassAt(5, 5), ESurfaceClass::Asphalt);   // 60 over 10
    EXPECT_EQ(M.ClassAt(2, 5), ESurfaceClass::Grass);
    EXPECT_EQ(M.ClassAt(27, 5), ESurfaceClass::Dirt);     // equal priority 20: the later polygon in the file
    EXPECT_EQ(M.ClassAt(22, 5), ESurfaceClass::GrassLane);
    EXPECT_EQ(M.ClassAt(15, 5), ESurfaceClass::Field);    // in no polygon: field soil
    EXPECT_EQ(M.ClassAt(-100, 5), ESurfaceClass::Field);  // outside every bucket
    EXPECT_EQ(M.ClassAt(NAN, 5), ESurfaceClass::Field);
    EXPECT_EQ(M.HitAt(5, 5).Polygon, 1);
}

TEST(SurfaceMap, ConcavePolygonsEdgesAndVertices)
{
    // An L: the notch (7, 7) is outside; the arms are inside; edges and vertices belong to the polygon.
    const std::vector<FPoint2> L = {{0, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}};
    EXPECT_TRUE(PointInPolygon(L, 2, 8));
    EXPECT_TRUE(PointInPolygon(L, 8, 2));
    EXPECT_FALSE(PointInPolygon(L, 7, 7));
    EXPECT_TRUE(PointInPolygon(L, 10, 2));  // on an edge
    EXPECT_TRUE(PointInPolygon(L, 4, 7));   // on the inner edge
    EXPECT_TRUE(PointInPolygon(L, 4, 4));   // the reflex vertex
    EXPECT_TRUE(PointInPolygon(L, 0, 0));   // a vertex
    EXPECT_FALSE(PointInPolygon(L, 10.0001, 2));
    EXPECT_FALSE(PointInPolygon(L, 5, 4.0001));
    FSurfaceMap M;
    M.Build({Poly("L", ESurfaceClass::Gravel, L)});
    EXPECT_EQ(M.ClassAt(7, 7), ESurfaceClass::Field);
    EXPECT_EQ(M.ClassAt(4, 7), ESurfaceClass::Gravel);
}

TEST(SurfaceMap, BucketBordersAgreeWithBruteForce)
{
    // Edges on the 2 m bucket borders, and 20000 random points on the ACRE map against a brute-force search.
    FSurfaceMap Small;
    Small.Build({Poly("a", ESurfaceClass::Concrete, {{2, 2}, {4, 2}, {4, 4}, {2, 4}})});
    for (double X : {2.0, 3.0, 4.0})
        for (double Y : {2.0, 4.0})
            EXPECT_EQ(Small.ClassAt(X, Y), ESurfaceClass::Concrete) << X << " " << Y;
    EXPECT_EQ(Small.ClassAt(4.000001, 3), ESurfaceClass::Field);
    const FSurfaceMap& M = Acre().Polygons;
    std::mt19937_64 Rng(21);
    std::uniform_real_distribution<double> D(-5.0, AcreMap::MapSizeM + 5.0);
    int Roads = 0;
    for (int I = 0; I < 20000; ++I)
    {
        // Half the points snapped to the bucket grid.
        double X = D(Rng), Y = D(Rng);
        if (I % 2)
            X = std::round(X / 2.0) * 2.0, Y = std::round(Y / 2.0) * 2.0;
        ESurfaceClass Brute = ESurfaceClass::Field;
        int BestPriority = -1, BestIndex = -1;
        for (size_t K = 0; K < M.Polygons().size(); ++K)
        {
            const FSurfacePolygon& P = M.Polygons()[K];
            if (PointInPolygon(P.Points, X, Y) &&
                (P.Priority > BestPriority || (P.Priority == BestPriority && static_cast<int>(K) > BestIndex)))
                BestPriority = P.Priority, BestIndex = static_cast<int>(K), Brute = P.Class;
        }
        ASSERT_EQ(M.ClassAt(X, Y), Brute) << X << " " << Y;
        Roads += Brute == ESurfaceClass::Asphalt;
    }
    EXPECT_GT(Roads, 10);
}

TEST(SurfaceMap, GridFormatAndBadGrids)
{
    FU8Grid G;
    G.Reset(3, 2, 4.0, 100.0, 200.0, 7);
    G.At(2, 1) = 9;
    FU8Grid Back;
    std::string Error;
    ASSERT_TRUE(Back.Parse(G.Serialize(), "g.u8", Error)) << Error;
    EXPECT_EQ(Back.ValueAt(100.0 + 8.5, 200.0 + 4.5), 9);
    EXPECT_EQ(Back.ValueAt(100.5, 200.5), 7);
    EXPECT_FALSE(Back.ValueAt(99.9, 200.5).has_value());
    EXPECT_FALSE(Back.ValueAt(112.0, 200.5).has_value());
    const std::string Bytes = G.Serialize();
    EXPECT_FALSE(Back.Parse(Bytes.substr(0, Bytes.size() - 1), "g.u8", Error));
    EXPECT_NE(Error.find("g.u8: 69 bytes: a 3 x 2 grid has 70 (truncated or padded)"), std::string::npos) << Error;
    EXPECT_FALSE(Back.Parse("not a grid at all, not a grid at all, not a grid at all, not a grid!", "x.u8", Error));
    EXPECT_NE(Error.find("x.u8: not an ACRESU8 grid"), std::string::npos);
    EXPECT_FALSE(Back.Load("/nonexistent/surfaces.u8", Error));
    EXPECT_NE(Error.find("/nonexistent/surfaces.u8: cannot open"), std::string::npos);
}

// ---- SampleSurface ------------------------------------------------------------------------------------------------

TEST(SampleSurface, UserOverMappedOverMapAndTheTemplateTable)
{
    const FSurfaceSource S = Acre().Source();
    const FVehicleConfig& C = Tractor();
    // Map classes to templates (spec): field dry_soil, asphalt, concrete, gravel, dirt dirt_track, grass_lane
    // sod_lane, grass sod.
    for (int K = 0; K < SurfaceClassCount; ++K)
    {
        const auto Class = static_cast<ESurfaceClass>(K);
        EXPECT_NE(C.FindSurface(TemplateForSurfaceClass(Class)), nullptr) << SurfaceClassName(Class);
    }
    EXPECT_STREQ(TemplateForSurfaceClass(ESurfaceClass::Dirt), "dirt_track");
    EXPECT_STREQ(TemplateForSurfaceClass(ESurfaceClass::GrassLane), "sod_lane");
    EXPECT_STREQ(TemplateForSurfaceClass(ESurfaceClass::Grass), "sod");
    EXPECT_STREQ(TemplateForSurfaceClass(ESurfaceClass::Field), "dry_soil");
    // Mapped: the road's class; key 3 (gravel, index 2) wins over the map; key 0 maps again.
    const FSurfaceSelection Road = SampleSurface(C, *SurfaceChoiceForKey(0), S, 1210.0, 600.0);
    EXPECT_TRUE(Road.bMapped);
    EXPECT_EQ(Road.Template->Name, "asphalt");
    EXPECT_EQ(Road.SelectionIndex(), MappedSurfaceIndex);
    const FSurfaceSelection Key3 = SampleSurface(C, *SurfaceChoiceForKey(3), S, 1210.0, 600.0);
    EXPECT_FALSE(Key3.bMapped);
    EXPECT_EQ(Key3.Template->Name, "gravel");
    EXPECT_EQ(Key3.SelectionIndex(), 2);
    EXPECT_EQ(SampleSurface(C, *SurfaceChoiceForKey(6), S, 200.0, 600.0).Template->Name, "mud");
    EXPECT_FALSE(SurfaceChoiceForKey(7).has_value());
    EXPECT_FALSE(SurfaceChoiceForKey(-1).has_value());
    // -VehicleSurface=: a template name or mapped; an unknown name lists the valid ones.
    std::string Error;
    EXPECT_EQ(SurfaceChoiceForName(C, "sod", Error)->TemplateIndex, 8);
    EXPECT_TRUE(SurfaceChoiceForName(C, "mapped", Error)->bMapped());
    EXPECT_FALSE(SurfaceChoiceForName(C, "ice", Error).has_value());
    EXPECT_NE(Error.find("-VehicleSurface=ice: unknown surface template; valid: mapped, asphalt, concrete, gravel"),
              std::string::npos)
        << Error;
}

// ---- Soil class at a point ----------------------------------------------------------------------------------------

namespace
{
/// The soil selection on the ACRE map with an automatic soil and an empty fields menu, and the centre of F21.
struct FF21Selection
{
    FSoilConfig Auto;
    std::map<std::string, FFieldSoilSetting> Menu;
    FSoilSelectionContext Ctx;
    double X = 0.0, Y = 0.0;
    FF21Selection()
    {
        const FMapFiles& M = Acre();
        Ctx.Soil = &Auto;
        Ctx.Map = &M.Polygons;
        Ctx.Units = &M.SoilUnits;
        Ctx.Fields = &Menu;
        const AcreMap::FBox F21 = AcreMap::FieldBox(2, 1);
        X = 0.5 * (F21.MinX + F21.MaxX), Y = 0.5 * (F21.MinY + F21.MaxY);
    }
    FF21Selection(const FF21Selection&) = delete; // Ctx points into this object
};
} // namespace

TEST(SoilLibraryClassAt, EveryRowOfTheRuleTable)
{
    FF21Selection S;
    FSoilSelectionContext& Ctx = S.Ctx;
    FSoilConfig& Auto = S.Auto;
    std::map<std::string, FFieldSoilSetting>& Menu = S.Menu;
    const double X = S.X, Y = S.Y;
    // The soil unit: F21 is Raub silt loam (wilting point 0.14, medium) -> silt_loam.
    FSoilClassAt R = SoilLibraryClassAt(Ctx, X, Y);
    EXPECT_STREQ(R.Class->Id, "silt_loam");
    EXPECT_EQ(R.Rule, ESoilRule::SoilUnit);
    // Fine and coarse units by their wilting points (0.19 or more; 0.10 or less).
    FSoilUnits Units;
    Units.Units = {{0, "fine", 0.19}, {1, "coarse", 0.10}, {2, "medium", 0.15}};
    Units.Grid.Reset(3, 1, 10.0, 0.0, 0.0, 0);
    Units.Grid.At(1, 0) = 1;
    Units.Grid.At(2, 0) = 2;
    FSoilSelectionContext U;
    U.Soil = &Auto;
    U.Units = &Units;
    EXPECT_STREQ(SoilLibraryClassAt(U, 5, 5).Class->Id, "silty_clay_loam");
    EXPECT_STREQ(SoilLibraryClassAt(U, 15, 5).Class->Id, "sandy_loam");
    EXPECT_STREQ(SoilLibraryClassAt(U, 25, 5).Class->Id, "silt_loam");
    // Outside the soil grid: silt_loam.
    const FSoilClassAt Out = SoilLibraryClassAt(U, 500, 5);
    EXPECT_STREQ(Out.Class->Id, "silt_loam");
    EXPECT_EQ(Out.Rule, ESoilRule::OutsideGrid);
    // A custom soil from the menu: the group of its wilting point.
    Menu["F21"].CustomWiltingTheta = 0.25;
    R = SoilLibraryClassAt(Ctx, X, Y);
    EXPECT_STREQ(R.Class->Id, "silty_clay_loam");
    EXPECT_EQ(R.Rule, ESoilRule::CustomSoil);
    // -VehicleSoilTexture= comes before the custom soil.
    Ctx.OptionTexture = ESoilTexture::Coarse;
    R = SoilLibraryClassAt(Ctx, X, Y);
    EXPECT_STREQ(R.Class->Id, "sandy_loam");
    EXPECT_EQ(R.Rule, ESoilRule::OptionTexture);
    EXPECT_EQ(SoilTextureAt(Ctx, X, Y), ESoilTexture::Coarse);
    // A texture preset of the field comes first.
    Menu["F21"].PresetClassId = "clay";
    R = SoilLibraryClassAt(Ctx, X, Y);
    EXPECT_STREQ(R.Class->Id, "clay");
    EXPECT_EQ(R.Rule, ESoilRule::FieldPreset);
    // soil.class as a class id: all wheels use it, but the preset of a field has priority.
    FSoilConfig Fixed;
    Fixed.ClassId = "loam";
    Ctx.Soil = &Fixed;
    EXPECT_STREQ(SoilLibraryClassAt(Ctx, X, Y).Class->Id, "clay");
    EXPECT_STREQ(SoilLibraryClassAt(Ctx, 1000, 1000).Class->Id, "loam");
    EXPECT_EQ(SoilLibraryClassAt(Ctx, 1000, 1000).Rule, ESoilRule::ConfiguredClass);
    // -VehicleSoilClass= overrides soil.class.
    Ctx.OptionClass = "sand";
    EXPECT_STREQ(SoilLibraryClassAt(Ctx, 1000, 1000).Class->Id, "sand");
}

TEST(SoilTextureAt, IsTheTextureOfTheRuleThatChoseTheClass)
{
    // Issue 25: SoilTextureAt read the option, the custom soil and the soil unit by itself, and so named a group
    // that the chosen class is not in: coarse on a field whose preset is clay, medium under a configured sand.
    FF21Selection S;
    FSoilSelectionContext& Ctx = S.Ctx;
    FSoilConfig& Auto = S.Auto;
    std::map<std::string, FFieldSoilSetting>& Menu = S.Menu;
    const double X = S.X, Y = S.Y;
    EXPECT_EQ(SoilTextureAt(Ctx, X, Y), ESoilTexture::Medium); // the soil unit (Raub silt loam)
    Ctx.OptionTexture = ESoilTexture::Coarse;
    EXPECT_EQ(SoilTextureAt(Ctx, X, Y), ESoilTexture::Coarse); // the option
    Menu["F21"].PresetClassId = "clay";                        // a preset class id before the option: no group
    EXPECT_STREQ(SoilLibraryClassAt(Ctx, X, Y).Class->Id, "clay");
    EXPECT_EQ(SoilTextureAt(Ctx, X, Y), std::nullopt);
    Menu["F21"].PresetClassId = "fine";                        // a preset group name: that group
    EXPECT_EQ(SoilTextureAt(Ctx, X, Y), ESoilTexture::Fine);
    Menu.clear();
    Ctx.OptionTexture.reset();
    FSoilConfig Sand;
    Sand.ClassId = "sand";                                     // a configured class before the soil unit
    Ctx.Soil = &Sand;
    EXPECT_STREQ(SoilLibraryClassAt(Ctx, X, Y).Class->Id, "sand");
    EXPECT_EQ(SoilTextureAt(Ctx, X, Y), std::nullopt);
    // At every point of a row across the farm the two agree: the texture, when there is one, is the class's group.
    Ctx.Soil = &Auto;
    for (double Px = 0.0; Px <= 2000.0; Px += 50.0)
    {
        const FSoilClassAt R = SoilLibraryClassAt(Ctx, Px, Y);
        const std::optional<ESoilTexture> T = SoilTextureAt(Ctx, Px, Y);
        EXPECT_EQ(T, R.Texture) << Px;
        if (T)
        {
            EXPECT_EQ(&SoilClassFromTexture(*T), R.Class) << Px;
        }
    }
}

// Issue 25: the spec's class table row by row (spec, "Surface under a Wheel": map class, priority, template).
TEST(SurfaceMap, ClassTableNamesPrioritiesAndTemplates)
{
    struct FRow
    {
        const char* Name;
        ESurfaceClass Class;
        int Priority;
        const char* Template;
    };
    const FRow Rows[] = {{"field", ESurfaceClass::Field, 0, "dry_soil"},       {"asphalt", ESurfaceClass::Asphalt, 60, "asphalt"},
                         {"concrete", ESurfaceClass::Concrete, 55, "concrete"}, {"gravel", ESurfaceClass::Gravel, 40, "gravel"},
                         {"dirt", ESurfaceClass::Dirt, 30, "dirt_track"},       {"grass_lane", ESurfaceClass::GrassLane, 20, "sod_lane"},
                         {"grass", ESurfaceClass::Grass, 10, "sod"}};
    for (const FRow& R : Rows)
    {
        ASSERT_TRUE(ParseSurfaceClass(R.Name).has_value()) << R.Name;
        EXPECT_EQ(*ParseSurfaceClass(R.Name), R.Class) << R.Name;
        EXPECT_STREQ(SurfaceClassName(R.Class), R.Name);
        EXPECT_EQ(SurfaceClassPriority(R.Class), R.Priority) << R.Name;
        EXPECT_STREQ(TemplateForSurfaceClass(R.Class), R.Template) << R.Name;
    }
    EXPECT_FALSE(ParseSurfaceClass("mud").has_value());
    EXPECT_FALSE(ParseSurfaceClass("Asphalt").has_value());
    EXPECT_FALSE(ParseSurfaceClass("").has_value());
}

// Issue 25: MappedTemplates is the spec's class table over the shipped templates ("Surface under a Wheel": the map
// class's template, and the two keys of the three soil templates: dirt_track t_c 0.7; sod_lane 0.6, 3 kPa; sod 0.2,
// 6 kPa; the hard templates' friction and rolling of "Block surfaces"); a missing template falls back to dry_soil.
TEST(SampleSurface, MappedTemplatesAreTheTemplatesOfTheClassTable)
{
    const FClassTemplates T = MappedTemplates(Tractor());
    auto Of = [&](ESurfaceClass C) { return T[static_cast<int>(C)]; };
    for (int K = 0; K < SurfaceClassCount; ++K)
    {
        ASSERT_NE(T[K], nullptr) << K;
        EXPECT_EQ(T[K]->Name, TemplateForSurfaceClass(static_cast<ESurfaceClass>(K)));
    }
    EXPECT_TRUE(Of(ESurfaceClass::Field)->bDeformable);
    EXPECT_DOUBLE_EQ(Of(ESurfaceClass::Dirt)->TrafficCompaction, 0.7);
    EXPECT_DOUBLE_EQ(Of(ESurfaceClass::Dirt)->RootCohesionPa, 0.0);
    EXPECT_DOUBLE_EQ(Of(ESurfaceClass::GrassLane)->TrafficCompaction, 0.6);
    EXPECT_DOUBLE_EQ(Of(ESurfaceClass::GrassLane)->RootCohesionPa, 3000.0);
    EXPECT_DOUBLE_EQ(Of(ESurfaceClass::Grass)->TrafficCompaction, 0.2);
    EXPECT_DOUBLE_EQ(Of(ESurfaceClass::Grass)->RootCohesionPa, 6000.0);
    const struct { ESurfaceClass Class; double Friction, Rolling; } Hard[] = {
        {ESurfaceClass::Asphalt, 0.9, 0.015}, {ESurfaceClass::Concrete, 0.85, 0.012}, {ESurfaceClass::Gravel, 0.65, 0.035}};
    for (const auto& H : Hard)
    {
        EXPECT_FALSE(Of(H.Class)->bDeformable) << SurfaceClassName(H.Class);
        EXPECT_DOUBLE_EQ(Of(H.Class)->Friction, H.Friction) << SurfaceClassName(H.Class);
        EXPECT_DOUBLE_EQ(Of(H.Class)->Rolling, H.Rolling) << SurfaceClassName(H.Class);
    }
    // Without sod and gravel, those classes take dry_soil.
    FVehicleConfig Fewer = Tractor();
    std::erase_if(Fewer.Surfaces, [](const FSurfaceTemplate& S) { return S.Name == "sod" || S.Name == "gravel"; });
    const FClassTemplates F = MappedTemplates(Fewer);
    EXPECT_EQ(F[static_cast<int>(ESurfaceClass::Grass)]->Name, "dry_soil");
    EXPECT_EQ(F[static_cast<int>(ESurfaceClass::Gravel)]->Name, "dry_soil");
    EXPECT_EQ(F[static_cast<int>(ESurfaceClass::GrassLane)]->Name, "sod_lane");
}
