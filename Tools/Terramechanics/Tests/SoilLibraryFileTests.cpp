// Tests of the tool's soil library copy (SoilLibraryFile): the shipped soil_library.json against AcresSoilModel's
// table, and the comparison that finds a changed value.
#include "AcresFileIO.h"
#include "AcresSoilModel.h"
#include "SoilLibraryFile.h"
#include "TestSupport.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace Acres;

namespace
{
// Half a unit of the last digit of a value printed with Decimals decimals.
double Printed(int Decimals) { return 0.5 * std::pow(10.0, -Decimals) + 1e-12; }

const FSoilClass& Class(const char* Id) { return *FindSoilClass(Id); }
} // namespace

TEST(SoilLibraryCopy, ShippedCopyAgreesWithSourceTable)
{
    std::string Error;
    const std::string Path = Tests::RepoPath("Content/Simulation/soil_library.json");
    const auto Text = ReadWholeFile(Path, Error);
    ASSERT_TRUE(Text.has_value()) << Error;
    const auto Diffs = Tools::CompareSoilLibrary(*Text, "soil_library.json");
    for (const std::string& D : Diffs)
        ADD_FAILURE() << D << "\n(re-export: Tools/Terramechanics/physics_tests --export-soils " << Path << ")";
}

TEST(SoilLibraryCopy, ComparisonFindsAChangedValue)
{
    nlohmann::json J = Tools::SoilLibraryJson();
    EXPECT_TRUE(Tools::CompareSoilLibrary(J.dump(), "x.json").empty());
    J["classes"][4]["bekker_kc"] = 21000.0;
    J["classes"][0].erase("vg_n");
    const auto Diffs = Tools::CompareSoilLibrary(J.dump(), "x.json");
    ASSERT_EQ(Diffs.size(), 2u);
    EXPECT_NE(Diffs[0].find("classes[0].vg_n: missing"), std::string::npos) << Diffs[0];
    EXPECT_NE(Diffs[1].find("classes[4].bekker_kc = 21000"), std::string::npos) << Diffs[1];
    EXPECT_EQ(Tools::CompareSoilLibrary("{ not json", "x.json").size(), 1u);
}

TEST(SoilLibraryCopy, HasEveryKeyOfASoilClass)
{
    const nlohmann::json J = Tools::SoilClassJson(Class("silt_loam"));
    for (const char* Key :
         {"id", "sand_pct", "clay_pct", "theta_residual", "theta_saturated", "vg_alpha_per_m", "vg_n", "loose_density",
          "firm_density", "max_density", "liquid_limit", "plastic_limit", "loose_cohesion_pa", "firm_cohesion_pa",
          "loose_friction_deg", "firm_friction_deg", "bekker_n", "bekker_kc", "bekker_kphi", "reference_density",
          "reference_saturation", "loose_janosi_m", "firm_janosi_m", "rubber_friction_dry", "rubber_friction_wet",
          "rubber_adhesion_pa", "metal_friction_dry_deg", "metal_friction_wet_deg", "metal_adhesion_pa",
          "cone_index_pa", "cone_width", "cone_peak", "cone_density_exponent", "bulldozing_share", "structure_factor",
          "conductivity_mm_h", "field_capacity_theta", "wilting_theta", "states"})
        EXPECT_TRUE(J.contains(Key)) << Key;
    // The default column of the spec's key table.
    EXPECT_EQ(J["bekker_kc"], 20000.0);
    EXPECT_EQ(J["bekker_kphi"], 4000000.0);
    EXPECT_EQ(J["conductivity_mm_h"], 6.5);
    EXPECT_EQ(J["loose_density"], 1.15);
    EXPECT_NEAR(J["field_capacity_theta"].get<double>(), 0.2301, Printed(4));
    ASSERT_EQ(J["states"].size(), 4u);
    EXPECT_NEAR(J["states"][1]["se"].get<double>(), 0.5, 1e-12);
}

TEST(SoilLibraryCopy, ExportSoilsCreatesTheFolderOfItsPath)
{
    // Issue 23: the spec's `physics_tests --export-soils Acres/Content/Simulation/soil_library.json` names the staged
    // plugin's folder, which may not exist yet: the command creates it and writes the copy.
    const std::filesystem::path Dir = std::filesystem::path(Tests::TestOutDir("export-soils")) / "Acres/Content/Simulation";
    const std::filesystem::path Self = std::filesystem::read_symlink("/proc/self/exe");
    const Tests::FToolRun R = Tests::RunProcess({Self.string(), "--export-soils", (Dir / "soil_library.json").string()});
    ASSERT_EQ(R.Status, 0) << R.Out;
    std::string Error;
    const std::optional<std::string> Text = ReadWholeFile((Dir / "soil_library.json").string(), Error);
    ASSERT_TRUE(Text.has_value()) << Error;
    EXPECT_EQ(*Text, Tools::SoilLibraryText());
}
