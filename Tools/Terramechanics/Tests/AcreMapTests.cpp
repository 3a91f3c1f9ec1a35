// Tests of the ACRE stand-in (Tools/AcreMap): the shipped map files are the generator's output.
#include "AcreMap.h"
#include "AcresFileIO.h"
#include "AcresSurfaceMap.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <set>
#include <utility>

using namespace Acres;

namespace
{
const FMapFiles& Acre() { return Tests::ShippedAcre(); }
} // namespace

TEST(AcreMap, ShippedContentIsTheGeneratorOutput)
{
    const AcreMap::FContent C = AcreMap::Generate();
    std::string Error;
    for (const auto& [Name, Bytes] : {std::pair{"surface_polygons.json", &C.SurfacePolygonsJson},
                                      std::pair{"surfaces.u8", &C.SurfacesU8}, std::pair{"soil_units.u8", &C.SoilUnitsU8},
                                      std::pair{"soils.json", &C.SoilsJson}})
    {
        const auto Shipped = ReadWholeFile(Tests::RepoPath("Content/Simulation/ACRE/") + Name, Error);
        ASSERT_TRUE(Shipped.has_value()) << Error;
        EXPECT_TRUE(*Shipped == *Bytes) << Name << " differs from Tools/AcreMap; re-run build/Tools/AcreMap/acre_map_generator";
    }
    EXPECT_EQ(Acre().Polygons.Polygons().size(), 521u); // as the surveyed file of the spec
    // Every map class is present.
    std::set<ESurfaceClass> Seen;
    for (const FSurfacePolygon& P : Acre().Polygons.Polygons())
        Seen.insert(P.Class);
    EXPECT_EQ(Seen.size(), static_cast<size_t>(SurfaceClassCount));
    EXPECT_LT(Acre().Polygons.MemoryBytes(), 40u << 20);
    FSurfaceMap Rebuilt;
    EXPECT_TRUE(Rebuilt.Build(Acre().Polygons.Polygons())); // well inside the limits
}
