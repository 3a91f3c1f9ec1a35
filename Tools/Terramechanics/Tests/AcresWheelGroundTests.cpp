// Tests of AcresWheelGround: the map loader, the ground context, the ground under a wheel (surface, class, density
// chain) and the footprint of a wheel.
#include "AcresConfig.h"
#include "AcresFarmRuntime.h"
#include "AcresFileIO.h"
#include "AcresRutMap.h"
#include "AcresSurfaceMap.h"
#include "AcresWheelGround.h"
#include "TestSupport.h"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace Acres;

namespace
{
std::string TempDir(const std::string& Name)
{
    const std::filesystem::path P = std::filesystem::temp_directory_path() / ("acres-test-" + Name + "-" +
                                                                              std::to_string(::getpid()));
    std::filesystem::remove_all(P);
    std::filesystem::create_directories(P);
    return P.string();
}

const FMapFiles& Acre() { return Tests::ShippedAcre(); }
const FVehicleConfig& Tractor() { return Tests::ShippedTractor(); }
} // namespace

TEST(SurfaceMap, SurveyGridWithoutThePolygonFileAndRoadMaskElsewhere)
{
    // Without surface_polygons.json the survey grid gives the class.
    const std::string Dir = TempDir("survey");
    for (const char* F : {"surfaces.u8", "soil_units.u8", "soils.json"})
        std::filesystem::copy_file(Tests::RepoPath("Content/Simulation/ACRE/") + F, Dir + "/" + F);
    FMapFiles M;
    std::vector<std::string> E;
    ASSERT_TRUE(LoadMapFiles(Dir, M, E));
    EXPECT_FALSE(M.bHasPolygons);
    EXPECT_TRUE(M.bHasSurvey);
    const FSurfaceSource S = M.Source();
    EXPECT_EQ(S.ClassAt(1210.0, 600.0), ESurfaceClass::Asphalt); // the north-south county road
    EXPECT_EQ(S.ClassAt(200.0, 600.0), ESurfaceClass::Field);
    EXPECT_EQ(SampleSurface(Tractor(), {}, S, 1210.0, 600.0).Template->Name, "asphalt");
    // Another map: a road mask selects gravel or dry_soil.
    const std::string Other = TempDir("other");
    FU8Grid Mask;
    Mask.Reset(10, 10, 1.0, 0.0, 0.0, 0);
    Mask.At(3, 3) = 1;
    std::string Error;
    ASSERT_TRUE(WriteFileAtomic(Other + "/road_mask.u8", Mask.Serialize(), Error));
    FMapFiles O;
    ASSERT_TRUE(LoadMapFiles(Other, O, E));
    EXPECT_TRUE(O.Source().bRoadMaskMap());
    EXPECT_EQ(SampleSurface(Tractor(), {}, O.Source(), 3.5, 3.5).Template->Name, "gravel");
    EXPECT_EQ(SampleSurface(Tractor(), {}, O.Source(), 5.5, 3.5).Template->Name, "dry_soil");
    std::filesystem::remove_all(Dir);
    std::filesystem::remove_all(Other);
}

TEST(DensityChain, TilledCompactionConfiguredFirm)
{
    const FSoilClass& C = *FindSoilClass("silt_loam");
    EXPECT_DOUBLE_EQ(UndisturbedDensityKgM3(C, true, 0.6, 1500.0), 1150.0);       // 1. loose when tilled
    EXPECT_NEAR(UndisturbedDensityKgM3(C, false, 0.6, 1500.0), 1630.0, 1e-9);     // 2. traffic compaction
    EXPECT_DOUBLE_EQ(UndisturbedDensityKgM3(C, false, 0.0, 1500.0), 1500.0);      // 3. soil.density_mg_m3
    EXPECT_DOUBLE_EQ(UndisturbedDensityKgM3(C, false, 0.0, 0.0), 1450.0);         // 4. firm
    // On the map: a grass lane (sod_lane, t_c 0.6, c_R 3 kPa) versus the field.
    const FGroundContext G = MakeGroundContext(Tractor(), Acre(), nullptr, nullptr, FGroundOptions{});
    EXPECT_EQ(G.Soil.Map, &Acre().Polygons);
    EXPECT_EQ(G.Soil.Units, &Acre().SoilUnits);
    EXPECT_FALSE(G.bLegacy); // soil.class "auto"
    EXPECT_EQ(G.Templates, MappedTemplates(Tractor()));
    // Without a farm the vehicle's own ruts are read; with one, the farm's.
    FRutMap Own;
    EXPECT_EQ(MakeGroundContext(Tractor(), Acre(), nullptr, &Own, FGroundOptions{}).VehicleRuts, &Own);
    FAcresFarmRuntime Farm;
    EXPECT_EQ(MakeGroundContext(Tractor(), Acre(), &Farm, &Own, FGroundOptions{}).VehicleRuts, nullptr);
    const FWheelGround Lane = GroundUnderWheel(G, 813.0, 615.0, 813.0, 615.0, 0.35); // the lane beside dirt track k=2
    ASSERT_EQ(Lane.Surface.Template->Name, "sod_lane");
    EXPECT_NEAR(Lane.UndisturbedDensityKgM3, DensityFromCompaction(*Lane.Class, 0.6), 1e-9);
    EXPECT_DOUBLE_EQ(Lane.Sample.Soil.RootCohesionPa, 3000.0);
    const FWheelGround Field = GroundUnderWheel(G, 200.0, 600.0, 200.0, 600.0, 0.35);
    EXPECT_EQ(Field.Surface.Template->Name, "dry_soil");
    EXPECT_DOUBLE_EQ(Field.UndisturbedDensityKgM3, Field.Class->FirmDensityKgM3);
}

TEST(WheelGround, LegacySoilOnlyWithoutAClassAndWithoutAnOption)
{
    FSoilConfig Soil;
    Soil.bHasClass = false;
    EXPECT_TRUE(UsesLegacySoil(Soil, ""));
    EXPECT_FALSE(UsesLegacySoil(Soil, "sand")); // -VehicleSoilClass= selects the soil library
    Soil.bHasClass = true;
    EXPECT_FALSE(UsesLegacySoil(Soil, ""));
    EXPECT_FALSE(UsesLegacySoil(Soil, "sand"));
}

TEST(WheelGround, FootprintReadsTheRutAheadOfTheContactAndMirrorsInReverse)
{
    // Docs/Ruts.md: from the rear of the flat part plus the step's travel to the front of the contact; the rut is
    // read 0.375 m ahead of the leading edge, more than a cell diagonal (0.354 m), so a wheel never reads its own rut.
    FPreparedWheel W;
    W.Contact.FlatLengthM = 0.26;
    W.ContactLengthM = 0.32;
    W.VxMS = 2.0;
    const FFootprint F = WheelFootprint(W, 2.0 / 120.0);
    EXPECT_NEAR(F.BackM, 0.13 + 2.0 / 120.0, 1e-15);
    EXPECT_NEAR(F.AheadM, 0.19, 1e-15);
    EXPECT_NEAR(F.RutReadM, 0.19 + 0.375, 1e-15);
    EXPECT_GT(F.RutReadM - F.AheadM, std::sqrt(2.0) * RutCellM);
    // Reversing: the same footprint turned round, the rut read behind.
    W.VxMS = -2.0;
    const FFootprint R = WheelFootprint(W, -2.0 / 120.0);
    EXPECT_NEAR(R.BackM, 0.19 + 2.0 / 120.0, 1e-15);
    EXPECT_NEAR(R.AheadM, 0.13, 1e-15);
    EXPECT_NEAR(R.RutReadM, -(0.13 + 0.375), 1e-15);
    // A contact shorter than half its flat: nothing ahead of the point.
    W.VxMS = 1.0;
    W.ContactLengthM = 0.1;
    EXPECT_DOUBLE_EQ(WheelFootprint(W, 0.0).AheadM, 0.0);
    // The read point is along the heading.
    const FPoint2 East = RutReadPoint(10.0, 20.0, 0.0, F);
    EXPECT_NEAR(East.X, 10.0 + F.RutReadM, 1e-12);
    EXPECT_NEAR(East.Y, 20.0, 1e-12);
    const FPoint2 North = RutReadPoint(10.0, 20.0, Pi / 2.0, F);
    EXPECT_NEAR(North.X, 10.0, 1e-12);
    EXPECT_NEAR(North.Y, 20.0 + F.RutReadM, 1e-12);
}

TEST(WheelGround, GroundOverTheWholeMapIsFiniteAndHasATemplate)
{
    // Every 10 m over ACRE (2420 m square) and 20 m beyond its edges: a template, a class on soil, and finite numbers (no NaN).
    const FGroundContext G = MakeGroundContext(Tractor(), Acre(), nullptr, nullptr, FGroundOptions{});
    int Soil = 0, Hard = 0;
    for (double X = -20.0; X < 2440.0; X += 10.0)
        for (double Y = -20.0; Y < 2440.0; Y += 10.0)
        {
            const FWheelGround W = GroundUnderWheel(G, X, Y, X, Y, 0.35);
            ASSERT_NE(W.Surface.Template, nullptr) << X << " " << Y;
            const FGroundSample& S = W.Sample;
            ASSERT_TRUE(std::isfinite(S.Theta) && std::isfinite(S.Friction) && std::isfinite(S.Rolling) &&
                        std::isfinite(S.RutDepthM) && std::isfinite(S.WaterDepthM))
                << X << " " << Y;
            if (S.Model == EGroundModel::SoilLibrary)
            {
                ASSERT_NE(W.Class, nullptr) << X << " " << Y;
                ASSERT_TRUE(std::isfinite(S.Soil.ConeIndexPa) && S.Soil.ConeIndexPa > 0.0) << X << " " << Y;
                ASSERT_GE(W.UndisturbedDensityKgM3, W.Class->LooseDensityKgM3) << X << " " << Y;
                ASSERT_LE(W.UndisturbedDensityKgM3, W.Class->MaxDensityKgM3) << X << " " << Y;
                ++Soil;
            }
            else
                ++Hard;
        }
    EXPECT_GT(Soil, 0);
    EXPECT_GT(Hard, 0);
}
