// Tests of AcresConfig: the shipped tractor.json and polaris.json, and every kind of bad input, through the real
// loader with inline fixtures.
#include "AcresConfig.h"
#include "AcresFileIO.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace Acres;

using Acres::Tests::HasError;

namespace
{
FVehicleConfig Shipped()
{
    const FConfigResult R = LoadVehicleConfig(Tests::RepoPath("Content/Simulation/tractor.json"));
    EXPECT_TRUE(R.Config.has_value()) << R.ErrorText();
    return R.Config.value_or(DefaultMaxxumConfig());
}

// The shipped file with one change, parsed.
FConfigResult WithChange(const std::function<void(nlohmann::ordered_json&)>& Change)
{
    nlohmann::ordered_json J = nlohmann::ordered_json::parse(VehicleConfigJson(DefaultMaxxumConfig(), false));
    Change(J);
    return ParseVehicleConfig(J.dump(), "tractor.json");
}

} // namespace

TEST(Config, ShippedTractorMatchesTheSpecDefaults)
{
    const FVehicleConfig C = Shipped();
    const FVehicleParameters& V = C.Vehicle;
    // Spec, "Tyre Keys in tractor.json".
    EXPECT_DOUBLE_EQ(V.Front.Tyre.RadiusM, 0.7066);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.RadiusM, 0.9051);
    EXPECT_DOUBLE_EQ(V.Front.Tyre.WidthM, 0.54);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.WidthM, 0.65);
    EXPECT_DOUBLE_EQ(V.Front.Tyre.InflationPa, 80e3);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.InflationPa, 80e3);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.CarcassPa, 20e3);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.AspectRatio, 0.65);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.Hysteresis, 0.25);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.LugHeightM, 0.04);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.LugAreaRatio, 0.25);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.TreadKM, 0.01);
    EXPECT_DOUBLE_EQ(V.CorneringStiffnessPerLoad, 5.0);
    EXPECT_DOUBLE_EQ(V.LateralRelaxationM, 0.6);
    EXPECT_DOUBLE_EQ(V.WaterDragCd, 1.1);
    EXPECT_DOUBLE_EQ(V.Front.Tyre.FixedRateNM, 250000.0);
    EXPECT_DOUBLE_EQ(V.Rear.Tyre.FixedRateNM, 400000.0);
    EXPECT_DOUBLE_EQ(V.HardSlipStiffness, 9.0);
    // The static rear tyre load of the spec: 17.12 kN.
    EXPECT_NEAR(V.StaticWheelLoadN(false) / 1e3, 17.12, 0.005);
    // The static loads balance the weight and its moment about the CG at the wheel positions (equilibrium).
    double SumN = 0.0, PitchNm = 0.0, RollNm = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        const double LoadN = V.StaticWheelLoadN(IsFrontWheel(I));
        SumN += LoadN;
        PitchNm += LoadN * V.WheelForwardOfCgM(I);
        RollNm += LoadN * V.WheelLeftOfCgM(I);
    }
    EXPECT_NEAR(SumN / V.WeightN(), 1.0, 1e-12);
    EXPECT_NEAR(PitchNm, 0.0, 1e-6 * V.WeightN());
    EXPECT_NEAR(RollNm, 0.0, 1e-6 * V.WeightN());
    EXPECT_NEAR(V.WheelForwardOfCgM(FL) - V.WheelForwardOfCgM(RR), V.WheelbaseM, 1e-12);
    // Spec, "Block soil in tractor.json".
    EXPECT_TRUE(C.Soil.bHasClass);
    EXPECT_EQ(C.Soil.ClassId, "auto");
    EXPECT_DOUBLE_EQ(C.Soil.DensityKgM3, 0.0);
    EXPECT_DOUBLE_EQ(C.Soil.CompactionLayerM, 0.3);
    EXPECT_DOUBLE_EQ(C.Soil.MaxSinkageM, 0.35);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.BekkerKc, 20000.0);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.BekkerKphi, 2000000.0);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.BekkerN, 1.1);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.SaturatedBekkerRatio, 0.4);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.CohesionPa, 3000.0);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.FrictionDeg, 28.0);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.JanosiKM, 0.025);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.ThetaResidual, 0.06);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.ThetaSaturated, 0.43);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.VgAlphaPerM, 2.0);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.VgN, 1.6);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.SuctionCapPa, 100000.0);
    EXPECT_DOUBLE_EQ(C.Soil.Legacy.TireDeflectionRatio, 0.2);
}

TEST(Config, ShippedSurfaceTemplates)
{
    // Spec, "The shipped templates have these values" (index, deformable, friction, rolling, theta, wetness, depth).
    struct FRow { const char* Name; int Index; bool bDeformable; double Friction, Rolling, Theta, Wetness, Depth, Tc, Root; };
    const FRow Rows[] = {{"asphalt", 0, false, 0.9, 0.015, 0.2, 0, 0, 0, 0},      {"concrete", 1, false, 0.85, 0.012, 0.2, 0, 0, 0, 0},
                         {"gravel", 2, false, 0.65, 0.035, 0.2, 0, 0, 0, 0},      {"dry_soil", 3, true, 0.7, 0.05, 0.12, 0, 0, 0, 0},
                         {"wet_soil", 4, true, 0.7, 0.05, 0.38, 0.85, 0, 0, 0},   {"mud", 5, true, 0.7, 0.05, 0.43, 1, 0.12, 0, 0},
                         {"sod_lane", 7, true, 0.7, 0.05, 0.2, 0, 0, 0.6, 3000},  {"sod", 8, true, 0.7, 0.05, 0.2, 0, 0, 0.2, 6000},
                         {"dirt_track", 9, true, 0.7, 0.05, 0.2, 0, 0, 0.7, 0}};
    const FVehicleConfig C = Shipped();
    ASSERT_EQ(C.Surfaces.size(), 9u);
    for (const FRow& R : Rows)
    {
        const FSurfaceTemplate* T = C.FindSurface(R.Name);
        ASSERT_NE(T, nullptr) << R.Name;
        EXPECT_EQ(T->Index, R.Index) << R.Name;
        EXPECT_EQ(T->bDeformable, R.bDeformable) << R.Name;
        EXPECT_DOUBLE_EQ(T->Friction, R.Friction) << R.Name;
        EXPECT_DOUBLE_EQ(T->Rolling, R.Rolling) << R.Name;
        EXPECT_DOUBLE_EQ(T->Theta, R.Theta) << R.Name;
        EXPECT_DOUBLE_EQ(T->Wetness, R.Wetness) << R.Name;
        EXPECT_DOUBLE_EQ(T->WaterDepthM, R.Depth) << R.Name;
        EXPECT_DOUBLE_EQ(T->TrafficCompaction, R.Tc) << R.Name;
        EXPECT_DOUBLE_EQ(T->RootCohesionPa, R.Root) << R.Name;
    }
    EXPECT_NEAR(C.FindSurface("asphalt")->WetToDryRatio, 0.706, 0.0005);
    EXPECT_NEAR(C.FindSurface("concrete")->WetToDryRatio, 0.941, 0.0005);
    EXPECT_DOUBLE_EQ(C.FindSurface("gravel")->WetToDryRatio, 0.85);
    EXPECT_EQ(C.SurfaceByIndex(MappedSurfaceIndex), nullptr);
}

TEST(Config, ShippedFilesAreTheBuiltInDefaults)
{
    // The shipped files and the defaults in the source are the same: re-writing gives the same text.
    FVehicleConfig Polaris = DefaultMaxxumConfig();
    Polaris.Vehicle = DefaultPolarisParameters();
    const FConfigResult P = LoadVehicleConfig(Tests::RepoPath("Content/Simulation/polaris.json"), &Polaris);
    ASSERT_TRUE(P.Config.has_value()) << P.ErrorText();
    EXPECT_EQ(VehicleConfigJson(*P.Config, true), VehicleConfigJson(Polaris, true));
    EXPECT_EQ(VehicleConfigJson(Shipped(), false), VehicleConfigJson(DefaultMaxxumConfig(), false));
    EXPECT_DOUBLE_EQ(P.Config->MaxSinkageM(), 0.2); // the Polaris sinkage limit of the spec
    EXPECT_EQ(P.Config->Vehicle.Driveline.Kind, EDrivelineKind::Cvt);
}

TEST(Config, ReferenceInDocsIsTheLoadersTable)
{
    // Docs/Config.md's key tables are ConfigKeyReference, the loader's own tables (issue 15, point 6): a key added,
    // renamed or given another range changes this text, and the doc must be regenerated with
    // physics_tests --export-config-reference Docs/Config.md.
    std::string Regenerated, Error;
    const std::optional<std::string> Text = ReadWholeFile(Tests::RepoPath("Docs/Config.md"), Error);
    ASSERT_TRUE(Text) << Error;
    const std::string& Doc = *Text;
    ASSERT_TRUE(Tests::ReplaceGeneratedSection(Doc, ConfigKeyReference(), Regenerated, Error)) << Error;
    EXPECT_EQ(Doc, Regenerated) << "Docs/Config.md is out of date: physics_tests --export-config-reference Docs/Config.md";
    // The table carries each key once, with the loader's range: two samples.
    const std::string Ref = ConfigKeyReference();
    EXPECT_NE(Ref.find("| `rear_inflation_kpa` | inflation p_i of the rear tyres; 0 selects the fixed-rate tyre | kPa | "),
              std::string::npos);
    EXPECT_NE(Ref.find("| `pitch_inertia_kg_m2` | "), std::string::npos);
}

TEST(Config, LegacySoilKeysBesideAClassAreAcceptedWithAWarning)
{
    // Issue 15: soil.bekker_kc had no effect with "class": "auto", and nothing said so.
    const FConfigResult R = WithChange([](auto& J) { J["soil"]["bekker_kc"] = 12345.0; });
    ASSERT_TRUE(R.Config.has_value()) << R.ErrorText();
    ASSERT_EQ(R.Warnings.size(), 1u);
    EXPECT_NE(R.Warnings[0].find("soil.bekker_kc = 12345 has no effect: with soil.class = \"auto\""), std::string::npos)
        << R.Warnings[0];
    EXPECT_TRUE(WithChange([](auto&) {}).Warnings.empty()); // the shipped values: nothing to say
    // Without a class the legacy model runs, and the key acts: no warning.
    EXPECT_TRUE(WithChange([](auto& J) { J["soil"].erase("class"); J["soil"]["bekker_kc"] = 12345.0; }).Warnings.empty());
}

TEST(Config, MissingSoilClassSelectsTheLegacyModel)
{
    const FConfigResult R = WithChange([](auto& J) { J["soil"].erase("class"); });
    ASSERT_TRUE(R.Config.has_value()) << R.ErrorText();
    EXPECT_FALSE(R.Config->Soil.bHasClass);
    const FConfigResult Silt = WithChange([](auto& J) { J["soil"]["class"] = "silt_loam"; });
    ASSERT_TRUE(Silt.Config.has_value());
    EXPECT_EQ(Silt.Config->Soil.ClassId, "silt_loam");
}

TEST(ConfigBadInput, MessagesNameFileKeyAndRange)
{
    const FConfigResult Neg = WithChange([](auto& J) { J["vehicle"]["rear_inflation_kpa"] = -5; });
    EXPECT_FALSE(Neg.Config.has_value());
    EXPECT_TRUE(HasError(Neg, "tractor.json: vehicle.rear_inflation_kpa = -5: must be in 0 .. 1000 kPa")) << Neg.ErrorText();

    const FConfigResult Root = WithChange([](auto& J) { J["surfaces"]["sod"]["root_cohesion_pa"] = 60000; });
    EXPECT_TRUE(HasError(Root, "tractor.json: surfaces.sod.root_cohesion_pa = 60000: must be in 0 .. 50000 Pa"))
        << Root.ErrorText();

    const FConfigResult Type = WithChange([](auto& J) { J["soil"]["max_sinkage_m"] = "deep"; });
    EXPECT_TRUE(HasError(Type, "tractor.json: soil.max_sinkage_m = \"deep\": must be a number in 0 .. 2 m")) << Type.ErrorText();

    const FConfigResult Unknown = WithChange([](auto& J) { J["vehicle"]["rear_inflaton_kpa"] = 80; });
    EXPECT_TRUE(HasError(Unknown, "tractor.json: vehicle.rear_inflaton_kpa: unknown key")) << Unknown.ErrorText();

    const FConfigResult Class = WithChange([](auto& J) { J["soil"]["class"] = "peat"; });
    EXPECT_TRUE(HasError(Class, "soil.class = \"peat\": must be \"auto\" or one of sand, loamy_sand")) << Class.ErrorText();

    const FConfigResult Missing = WithChange([](auto& J) { J["vehicle"].erase("mass_kg"); });
    EXPECT_TRUE(HasError(Missing, "tractor.json: vehicle.mass_kg: missing")) << Missing.ErrorText();

    const FConfigResult Hard = WithChange([](auto& J) { J["surfaces"]["asphalt"].erase("friction"); });
    EXPECT_TRUE(HasError(Hard, "surfaces.asphalt.friction: missing (required on a hard surface)")) << Hard.ErrorText();

    const FConfigResult Nan = WithChange([](auto& J) { J["vehicle"]["rear_radius_m"] = 0.0; });
    EXPECT_TRUE(HasError(Nan, "vehicle.rear_radius_m = 0: must be in 0.05 .. 3 m")) << Nan.ErrorText();

    const FConfigResult Gear = WithChange([](auto& J) { J["driveline"]["gear"] = 40; });
    EXPECT_TRUE(HasError(Gear, "driveline.gear = 40: must be an index in 0 .. 11")) << Gear.ErrorText();

    const FConfigResult Block = WithChange([](auto& J) { J["vehicles"] = nlohmann::ordered_json::object(); });
    EXPECT_TRUE(HasError(Block, "tractor.json: vehicles: unknown block")) << Block.ErrorText();
    // Every error is reported, not only the first.
    const FConfigResult Two = WithChange([](auto& J) {
        J["vehicle"]["mass_kg"] = -1;
        J["soil"]["compaction_layer_m"] = 9;
    });
    EXPECT_EQ(Two.Errors.size(), 2u) << Two.ErrorText();
}

TEST(ConfigBadInput, MalformedAndMissingFiles)
{
    const FConfigResult Broken = ParseVehicleConfig("{ \"vehicle\": { ", "tractor.json");
    ASSERT_EQ(Broken.Errors.size(), 1u);
    EXPECT_NE(Broken.Errors[0].find("tractor.json: not valid JSON"), std::string::npos);
    const FConfigResult Array = ParseVehicleConfig("[1, 2]", "tractor.json");
    EXPECT_FALSE(Array.Config.has_value());
    const FConfigResult NoFile = LoadVehicleConfig("/nonexistent/tractor.json");
    ASSERT_EQ(NoFile.Errors.size(), 1u);
    EXPECT_NE(NoFile.Errors[0].find("/nonexistent/tractor.json: cannot open"), std::string::npos);
    // polaris.json must not carry its own soil block.
    const FVehicleConfig Base = DefaultMaxxumConfig();
    const FConfigResult P = ParseVehicleConfig(VehicleConfigJson(Base, false), "polaris.json", &Base);
    EXPECT_TRUE(HasError(P, "polaris.json: soil: unknown block (the Polaris shares the soil block")) << P.ErrorText();
}

