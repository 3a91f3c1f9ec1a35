// Issue 17: the two menu rows of SoilLibraryClassAt ("the field has a texture preset from the menu", "the field has a
// custom soil from the menu") reached from the configuration (block fields of tractor.json) and from the command line
// of drive, end to end: a wheel on that field gets that class, and so does the farm's water cell below it.
#include "AcreMap.h"
#include "DriveHost.h"
#include "TestSupport.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <sys/wait.h>

using namespace Acres;
using namespace Acres::Host;

using Acres::Tests::HasError;

namespace
{
std::string ShippedText()
{
    std::ifstream In(Tests::RepoPath("Content/Simulation/tractor.json"));
    return std::string(std::istreambuf_iterator<char>(In), {});
}

FConfigResult WithFields(const nlohmann::json& Fields)
{
    nlohmann::ordered_json J = nlohmann::ordered_json::parse(ShippedText());
    J["fields"] = Fields;
    return ParseVehicleConfig(J.dump(), "tractor.json");
}

const FMapFiles& Acre() { return Acres::Tests::ShippedAcre(); }

// The class a wheel gets at the centre of F21, and the class of the farm's water cell there.
struct FClassOnF21
{
    std::string Wheel, Farm, DrivenWheel;
    ESoilRule Rule = ESoilRule::OutsideGrid;
};
FClassOnF21 ClassOnF21(const FVehicleConfig& Config)
{
    const AcreMap::FBox F21 = AcreMap::FieldBox(2, 1);
    const double X = 0.5 * (F21.MinX + F21.MaxX), Y = 0.5 * (F21.MinY + F21.MaxY);
    FClassOnF21 R;
    FAcresFarmRuntime Farm;
    std::string Error;
    EXPECT_TRUE(MakeFarm(Config, Acre(), MakeSoilSelection(Config, Acre(), FGroundOptions{}), Farm, Error)) << Error;
    const FGroundContext Ctx = MakeGroundContext(Config, Acre(), &Farm, nullptr, FGroundOptions{});
    const FWheelGround G = GroundUnderWheel(Ctx, X, Y, X, Y, Config.MaxSinkageM());
    R.Wheel = G.Class ? G.Class->Id : "";
    R.Rule = G.Rule;
    const auto C = static_cast<uint32_t>((X - Farm.OriginXM()) / WaterCellM);
    const auto Row = static_cast<uint32_t>((Y - Farm.OriginYM()) / WaterCellM);
    R.Farm = Farm.CellClass(C, Row) ? Farm.CellClass(C, Row)->Id : "";
    // The host drives onto the field for two seconds: its left rear wheel.
    const FScenario S = *FindScenario("f21");
    auto H = std::make_unique<FDriveHost>(Config, Acre(), &Farm, FHostOptions{}, S.StartX, S.StartY, 0.0);
    const FDriveSetup Driver = MakeDriveSetup(Config, S.Route);
    FRouteFollowerState Follow;
    while (H->TimeS < 2.0)
    {
        const FRouteFollowerOutput D = UpdateDriver(Driver, *H, Follow);
        H->Step(D.Controls, D.SteerRad);
    }
    R.DrivenWheel = H->Runtime().Ground(RL).Class ? H->Runtime().Ground(RL).Class->Id : "";
    return R;
}

using FRun = Acres::Tests::FToolRun;
FRun RunTool(const std::string& Args) { return Acres::Tests::RunTerramechanics(Args); }

// The soil_class column of a session log's rows of one wheel.
std::set<std::string> LoggedClasses(const std::string& Csv, const std::string& Wheel)
{
    std::ifstream In(Csv);
    std::string Line;
    Acres::Tests::ReadCsvHeader(In, Line);
    std::set<std::string> Out;
    while (std::getline(In, Line))
    {
        std::vector<std::string> Cells;
        size_t Start = 0;
        for (size_t Comma = Line.find(','); Comma != std::string::npos; Comma = Line.find(',', Start))
            Cells.push_back(Line.substr(Start, Comma - Start)), Start = Comma + 1;
        Cells.push_back(Line.substr(Start));
        if (Cells.size() > 6 && Cells[1] == Wheel)
            Out.insert(Cells[6]); // time_s,wheel,x_m,y_m,surface_index,selection,soil_class
    }
    return Out;
}
} // namespace

TEST(MenuSoil, BlockFieldsIsReadAndWrittenBack)
{
    const FConfigResult R = WithFields({{"F21", {{"texture_preset", "clay"}}},
                                        {"F12", {{"custom_soil_wilting_theta", 0.21}}},
                                        {"F13", {{"texture_preset", "coarse"}}}});
    ASSERT_TRUE(R.Config) << R.ErrorText();
    const FFieldSoilSettings& F = R.Config->FieldSoils;
    ASSERT_EQ(F.size(), 3u);
    EXPECT_EQ(F.at("F21").PresetClassId, "clay");
    EXPECT_FALSE(F.at("F21").CustomWiltingTheta);
    EXPECT_DOUBLE_EQ(*F.at("F12").CustomWiltingTheta, 0.21);
    EXPECT_EQ(F.at("F13").PresetClassId, "coarse");
    // Written back and read again: the same settings; without settings the block is not written (the shipped file).
    const FConfigResult Again = ParseVehicleConfig(VehicleConfigJson(*R.Config, false), "tractor.json");
    ASSERT_TRUE(Again.Config) << Again.ErrorText();
    EXPECT_EQ(Again.Config->FieldSoils.at("F21").PresetClassId, "clay");
    EXPECT_DOUBLE_EQ(*Again.Config->FieldSoils.at("F12").CustomWiltingTheta, 0.21);
    EXPECT_EQ(VehicleConfigJson(DefaultMaxxumConfig(), false).find("\"fields\""), std::string::npos);
    // The Polaris shares the block of tractor.json.
    const FConfigResult Polaris =
        LoadVehicleConfig(Tests::RepoPath("Content/Simulation/polaris.json"), &*R.Config);
    ASSERT_TRUE(Polaris.Config) << Polaris.ErrorText();
    EXPECT_EQ(Polaris.Config->FieldSoils.at("F21").PresetClassId, "clay");
}

TEST(MenuSoil, BadSettingsAreRefusedWithTheirPath)
{
    const FConfigResult Peat = WithFields({{"F21", {{"texture_preset", "peat"}}}});
    EXPECT_FALSE(Peat.Config);
    EXPECT_TRUE(HasError(Peat, "tractor.json: fields.F21.texture_preset = \"peat\": must be a soil class")) << Peat.ErrorText();
    const FConfigResult High = WithFields({{"F21", {{"custom_soil_wilting_theta", 0.6}}}});
    EXPECT_TRUE(HasError(High, "tractor.json: fields.F21.custom_soil_wilting_theta = 0.6: must be a number in 0 .. 0.45 m^3/m^3"))
        << High.ErrorText();
    const FConfigResult Text = WithFields({{"F21", {{"custom_soil_wilting_theta", "dry"}}}});
    EXPECT_TRUE(HasError(Text, "tractor.json: fields.F21.custom_soil_wilting_theta = \"dry\": must be a number"))
        << Text.ErrorText();
    const FConfigResult Both = WithFields({{"F21", {{"texture_preset", "clay"}, {"custom_soil_wilting_theta", 0.2}}}});
    EXPECT_TRUE(HasError(Both, "tractor.json: fields.F21: texture_preset and custom_soil_wilting_theta both set")) << Both.ErrorText();
    const FConfigResult Neither = WithFields({{"F21", nlohmann::json::object()}});
    EXPECT_TRUE(HasError(Neither, "tractor.json: fields.F21: needs texture_preset or custom_soil_wilting_theta"))
        << Neither.ErrorText();
    const FConfigResult Unknown = WithFields({{"F21", {{"texture", "clay"}}}});
    EXPECT_TRUE(HasError(Unknown, "tractor.json: fields.F21.texture: unknown key")) << Unknown.ErrorText();
    const FConfigResult NotObject = WithFields({{"F21", "clay"}});
    EXPECT_TRUE(HasError(NotObject, "tractor.json: fields.F21: must be an object")) << NotObject.ErrorText();
    const FConfigResult Array = WithFields(nlohmann::json::array());
    EXPECT_TRUE(HasError(Array, "tractor.json: fields: must be an object of field ids")) << Array.ErrorText();
    // polaris.json must not carry its own block.
    FVehicleConfig PolarisOnly;
    PolarisOnly.Vehicle = DefaultPolarisParameters();
    nlohmann::ordered_json P = nlohmann::ordered_json::parse(VehicleConfigJson(PolarisOnly, true));
    P["fields"] = {{"F21", {{"texture_preset", "clay"}}}};
    const FVehicleConfig Base = DefaultMaxxumConfig();
    const FConfigResult PolarisOwn = ParseVehicleConfig(P.dump(), "polaris.json", &Base);
    EXPECT_TRUE(HasError(PolarisOwn, "polaris.json: fields: unknown block (the Polaris shares")) << PolarisOwn.ErrorText();
    // A field id that is no field of the map.
    FVehicleConfig Moon = *WithFields({{"F99", {{"texture_preset", "clay"}}}}).Config;
    const std::vector<std::string> OnMap = CheckFieldSoilsOnMap(Moon, Acre());
    ASSERT_EQ(OnMap.size(), 1u);
    EXPECT_NE(OnMap[0].find("tractor.json: fields.F99: no field of that id on the map (fields: F11"), std::string::npos)
        << OnMap[0];
}

TEST(MenuSoil, TexturePresetOfAFieldGivesItsClassEndToEnd)
{
    // Without a setting F21 is Raub silt loam (its soil unit).
    const FClassOnF21 Plain = ClassOnF21(*WithFields(nlohmann::json::object()).Config);
    EXPECT_EQ(Plain.Wheel, "silt_loam");
    EXPECT_EQ(Plain.Rule, ESoilRule::SoilUnit);
    // A preset by class id and by texture group; the preset beats a configured soil.class (spec: "a texture preset of
    // a field has priority").
    FVehicleConfig Clay = *WithFields({{"F21", {{"texture_preset", "clay"}}}}).Config;
    FClassOnF21 R = ClassOnF21(Clay);
    EXPECT_EQ(R.Wheel, "clay");
    EXPECT_EQ(R.Rule, ESoilRule::FieldPreset);
    EXPECT_EQ(R.Farm, "clay");
    EXPECT_EQ(R.DrivenWheel, "clay");
    Clay.Soil.ClassId = "loam";
    EXPECT_EQ(ClassOnF21(Clay).Wheel, "clay");
    R = ClassOnF21(*WithFields({{"F21", {{"texture_preset", "coarse"}}}}).Config);
    EXPECT_EQ(R.Wheel, "sandy_loam");
    EXPECT_EQ(R.DrivenWheel, "sandy_loam");
}

TEST(MenuSoil, CustomSoilOfAFieldGivesTheClassOfItsWiltingPointEndToEnd)
{
    // Fine (0.19 or more) -> silty_clay_loam; coarse (0.10 or less) -> sandy_loam.
    FClassOnF21 R = ClassOnF21(*WithFields({{"F21", {{"custom_soil_wilting_theta", 0.21}}}}).Config);
    EXPECT_EQ(R.Wheel, "silty_clay_loam");
    EXPECT_EQ(R.Rule, ESoilRule::CustomSoil);
    EXPECT_EQ(R.Farm, "silty_clay_loam");
    EXPECT_EQ(R.DrivenWheel, "silty_clay_loam");
    R = ClassOnF21(*WithFields({{"F21", {{"custom_soil_wilting_theta", 0.08}}}}).Config);
    EXPECT_EQ(R.Wheel, "sandy_loam");
    EXPECT_EQ(R.DrivenWheel, "sandy_loam");
    // -VehicleSoilTexture= comes before the custom soil in the spec's table; soil.class as a class id too.
    FVehicleConfig Fine = *WithFields({{"F21", {{"custom_soil_wilting_theta", 0.21}}}}).Config;
    Fine.Soil.ClassId = "loam";
    EXPECT_EQ(ClassOnF21(Fine).Wheel, "loam");
}

TEST(MenuSoil, DriveCommandLineSetsBothRows)
{
    const std::string Dir = Acres::Tests::TestOutDir("MenuSoilTests");
    std::filesystem::create_directories(Dir);
    const std::string Quiet = " --max-time 2 --log " + Dir + "/menu.csv --rut-map " + Dir + "/menu.png";
    FRun R = RunTool("drive --field-texture-preset F21=clay" + Quiet);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(LoggedClasses(Dir + "/menu.csv", "RL"), std::set<std::string>{"clay"});
    R = RunTool("drive --field-custom-soil F21=0.21" + Quiet);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(LoggedClasses(Dir + "/menu.csv", "RL"), std::set<std::string>{"silty_clay_loam"});
    // The block of a configuration file works the same way.
    nlohmann::ordered_json J = nlohmann::ordered_json::parse(ShippedText());
    J["fields"] = {{"F21", {{"texture_preset", "sandy_loam"}}}};
    std::ofstream(Dir + "/menu.json") << J.dump(2);
    R = RunTool("-VehicleConfig=" + Dir + "/menu.json drive" + Quiet);
    ASSERT_EQ(R.Status, 0) << R.Out;
    EXPECT_EQ(LoggedClasses(Dir + "/menu.csv", "RL"), std::set<std::string>{"sandy_loam"});
    // Bad settings stop with status 2 and say why.
    R = RunTool("drive --field-texture-preset F21=peat" + Quiet);
    EXPECT_EQ(R.Status, 2);
    EXPECT_NE(R.Out.find("must be a soil class"), std::string::npos) << R.Out;
    R = RunTool("drive --field-texture-preset F99=clay" + Quiet);
    EXPECT_EQ(R.Status, 2);
    EXPECT_NE(R.Out.find("fields.F99: no field of that id on the map"), std::string::npos) << R.Out;
    R = RunTool("drive --field-custom-soil F21=wet" + Quiet);
    EXPECT_EQ(R.Status, 2);
    EXPECT_NE(R.Out.find("must be a number"), std::string::npos) << R.Out;
    R = RunTool("drive --field-custom-soil F21" + Quiet);
    EXPECT_EQ(R.Status, 2);
    EXPECT_NE(R.Out.find("FIELD=VALUE"), std::string::npos) << R.Out;
    R = RunTool("drive --field-texture-preset F21=clay --field-custom-soil F21=0.2" + Quiet);
    EXPECT_EQ(R.Status, 2);
    EXPECT_NE(R.Out.find("both set"), std::string::npos) << R.Out;
}
