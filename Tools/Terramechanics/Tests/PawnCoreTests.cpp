// The core's side of the pawn (issue 22, point 5): the loader recognises the vehicle from its file, the farm with
// the fields menu (MakeVehicleFarm), the refusal of an unknown engine option (ResolveEngineGroundOptions), and
// BodyStateFromWorld and the engine boundary: each axis and sign, a rolled and a pitched body. (The session log's
// tests: AcresSessionLogTests.cpp; the snapshot's: SnapshotThreadTests.cpp.)
#include "AcresEngineBoundary.h"
#include "AcresSessionLog.h"
#include "AcresVehicleRuntime.h"
#include "DriveHost.h"
#include "TestSupport.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>

using namespace Acres;
using Acres::Tests::HasError;
using Acres::Tests::RepoPath;

namespace
{
void WriteText(const std::string& Path, const std::string& Text) { std::ofstream(Path) << Text; }
std::string ReadText(const std::string& Path)
{
    std::ifstream In(Path);
    return std::string(std::istreambuf_iterator<char>(In), {});
}
} // namespace

// ---- The loader recognises the vehicle from the file ----

TEST(PawnConfig, BothShippedFilesLoadAlone)
{
    const FConfigResult Tractor = LoadVehicleConfig(RepoPath("Content/Simulation/tractor.json"));
    ASSERT_TRUE(Tractor.Config) << Tractor.ErrorText();
    EXPECT_EQ(Tractor.Config->Vehicle.Name, "maxxum");
    const FConfigResult Polaris = LoadVehicleConfig(RepoPath("Content/Simulation/polaris.json"));
    ASSERT_TRUE(Polaris.Config) << Polaris.ErrorText();
    EXPECT_EQ(Polaris.Config->Vehicle.Name, "polaris");
    EXPECT_EQ(Polaris.Config->Vehicle.Driveline.Kind, EDrivelineKind::Cvt);
    EXPECT_DOUBLE_EQ(Polaris.Config->Vehicle.MaxSinkageM, 0.2); // spec, "Shared Use by the Polaris"
    // The soil, the surfaces and the fields are the tractor.json's beside it.
    EXPECT_EQ(Polaris.Config->Surfaces.size(), Tractor.Config->Surfaces.size());
    EXPECT_EQ(Polaris.Config->Soil.ClassId, Tractor.Config->Soil.ClassId);
    EXPECT_EQ(Polaris.Config->FieldSoils.size(), Tractor.Config->FieldSoils.size());
    // The same as the tools' explicit way (--vehicle polaris).
    const FConfigResult Shared = LoadVehicleConfig(RepoPath("Content/Simulation/polaris.json"), &*Tractor.Config);
    ASSERT_TRUE(Shared.Config);
    EXPECT_EQ(VehicleConfigJson(*Shared.Config, false), VehicleConfigJson(*Polaris.Config, false));
}

TEST(PawnConfig, AVehicleFileTakesTheTractorJsonBesideIt)
{
    Acres::Tests::FTempDir Dir("acres-pawn-config");
    WriteText(Dir / "polaris.json", ReadText(RepoPath("Content/Simulation/polaris.json")));
    // Alone: refused as before, naming the file and the block.
    FConfigResult R = LoadVehicleConfig(Dir / "polaris.json");
    EXPECT_FALSE(R.Config);
    EXPECT_TRUE(HasError(R, Dir / "polaris.json" + ": soil: missing block")) << R.ErrorText();
    // With a tractor.json beside it whose fields menu differs: that one's menu.
    std::string Tractor = ReadText(RepoPath("Content/Simulation/tractor.json"));
    WriteText(Dir / "tractor.json", Tractor);
    R = LoadVehicleConfig(Dir / "polaris.json");
    ASSERT_TRUE(R.Config) << R.ErrorText();
    EXPECT_EQ(R.Config->Vehicle.Name, "polaris");
    // A bad tractor.json beside it: its errors, and which vehicle file asked for it.
    WriteText(Dir / "tractor.json", "{\"vehicle\": {}, \"driveline\": {}, \"soil\": {}, \"surfaces\": []}");
    R = LoadVehicleConfig(Dir / "polaris.json");
    EXPECT_FALSE(R.Config);
    EXPECT_TRUE(HasError(R, Dir / "tractor.json" + ": surfaces: missing block")) << R.ErrorText();
    EXPECT_TRUE(HasError(R, Dir / "polaris.json" + ": a vehicle file")) << R.ErrorText();
}

TEST(PawnConfig, AFileThatIsNeitherIsRefusedNamingTheFileAndTheKey)
{
    Acres::Tests::FTempDir Dir("acres-pawn-neither");
    WriteText(Dir / "tractor.json", ReadText(RepoPath("Content/Simulation/tractor.json")));
    WriteText(Dir / "rig.json", "{\"chassis\": {\"mass_kg\": 900}}");
    FConfigResult R = LoadVehicleConfig(Dir / "rig.json");
    EXPECT_FALSE(R.Config);
    EXPECT_TRUE(HasError(R, Dir / "rig.json" + ": chassis: unknown block")) << R.ErrorText();
    EXPECT_TRUE(HasError(R, Dir / "rig.json" + ": vehicle: missing block")) << R.ErrorText();
    // A tractor.json without its surfaces: the existing refusal.
    WriteText(Dir / "half.json", "{\"vehicle\": {}, \"driveline\": {\"kind\": \"cvt\"}, \"soil\": {}}");
    R = LoadVehicleConfig(Dir / "half.json");
    EXPECT_FALSE(R.Config);
    EXPECT_TRUE(HasError(R, Dir / "half.json" + ": surfaces: missing block")) << R.ErrorText();
}

TEST(PawnConfig, DriveLoadsThePolarisFromItsFileAlone)
{
    const auto Run = Acres::Tests::RunTerramechanics(
        "drive -VehicleConfig=Content/Simulation/polaris.json --max-time 0.5 --no-log --no-rut-map --json");
    EXPECT_EQ(Run.Status, 0) << Run.Out;
    const bool bPolaris = Run.Out.find("\"vehicle\": \"polaris\"") != std::string::npos ||
                          Run.Out.find("\"vehicle\":\"polaris\"") != std::string::npos;
    EXPECT_TRUE(bPolaris) << Run.Out;
    // --vehicle maxxum with the Polaris's file: refused, not driven as the other vehicle.
    const auto Both = Acres::Tests::RunTerramechanics(
        "drive --vehicle maxxum -VehicleConfig=Content/Simulation/polaris.json --max-time 0.5 --no-log --no-rut-map");
    EXPECT_EQ(Both.Status, 2) << Both.Out;
    EXPECT_NE(Both.Out.find("--vehicle maxxum and -VehicleConfig=Content/Simulation/polaris.json"), std::string::npos)
        << Both.Out;
}

// ---- The farm with the fields menu; the engine options ----

TEST(PawnFarm, TheFieldsMenuPresetIsTheFarmCellsClass)
{
    FVehicleConfig Config = Acres::Tests::ShippedTractor();
    Config.FieldSoils["F21"].PresetClassId = "clay";
    Config.FieldSoils["F21"].CustomWiltingTheta.reset();
    const FMapFiles& Map = Acres::Tests::ShippedAcre();
    FAcresFarmRuntime Farm, Plain;
    std::string Error;
    ASSERT_TRUE(MakeVehicleFarm(Config, Map, {}, Farm, Error)) << Error;
    ASSERT_TRUE(MakeVehicleFarm(Acres::Tests::ShippedTractor(), Map, {}, Plain, Error)) << Error;
    const Host::FScenario F21 = *Host::FindScenario("f21");
    const double X = 0.5 * (F21.FieldMinX + F21.FieldMaxX), Y = 0.5 * (F21.FieldMinY + F21.FieldMaxY);
    const auto C = static_cast<uint32_t>((X - Farm.OriginXM()) / WaterCellM);
    const auto R = static_cast<uint32_t>((Y - Farm.OriginYM()) / WaterCellM);
    ASSERT_NE(Farm.CellClass(C, R), nullptr);
    EXPECT_STREQ(Farm.CellClass(C, R)->Id, "clay");
    ASSERT_NE(Plain.CellClass(C, R), nullptr);
    EXPECT_STRNE(Plain.CellClass(C, R)->Id, "clay"); // the shipped menu leaves F21 to its soil unit
}

TEST(PawnOptions, AnUnknownOptionIsRefusedNamingItAndTheAcceptedNames)
{
    const FVehicleConfig& Config = Acres::Tests::ShippedTractor();
    FGroundOptions Out;
    std::string Error;
    FEngineGroundOptions Given;
    Given.SoilClass = "peat";
    EXPECT_FALSE(ResolveEngineGroundOptions(Config, Given, Out, Error));
    EXPECT_EQ(Error, "-VehicleSoilClass=peat: valid: auto, " + SoilClassIdList());
    EXPECT_TRUE(Out.OptionClass.empty());
    Given = {};
    Given.Surface = "ice";
    EXPECT_FALSE(ResolveEngineGroundOptions(Config, Given, Out, Error));
    EXPECT_EQ(Error.rfind("-VehicleSurface=ice: unknown surface template; valid: mapped, asphalt, concrete", 0), 0u)
        << Error;
    Given = {};
    Given.SoilTexture = "gritty";
    EXPECT_FALSE(ResolveEngineGroundOptions(Config, Given, Out, Error));
    EXPECT_EQ(Error, "-VehicleSoilTexture=gritty: valid: fine, medium, coarse");
    // Accepted names take effect.
    Given.SoilClass = "clay", Given.Surface = "mud", Given.SoilTexture = "coarse";
    ASSERT_TRUE(ResolveEngineGroundOptions(Config, Given, Out, Error)) << Error;
    EXPECT_EQ(Out.OptionClass, "clay");
    EXPECT_EQ(Out.Choice.TemplateIndex, Config.FindSurface("mud")->Index);
    EXPECT_EQ(Out.OptionTexture, ESoilTexture::Coarse);
}

// ---- BodyStateFromWorld ----

namespace
{
FVehicleBodyState Body(double Yaw, double Pitch, double Roll, const FCoreVector& V, const FCoreVector& W = {})
{
    return BodyStateFromWorld(DefaultMaxxumConfig().Vehicle, {1.0, 2.0, 3.0}, Yaw, Pitch, Roll, V, W, {});
}
void ExpectVector(const FCoreVector& A, double X, double Y, double Z, const char* What)
{
    EXPECT_NEAR(A.X, X, 1e-12) << What;
    EXPECT_NEAR(A.Y, Y, 1e-12) << What;
    EXPECT_NEAR(A.Z, Z, 1e-12) << What;
}
void ExpectEngine(const FEngineVector& A, double X, double Y, double Z, const char* What)
{
    EXPECT_NEAR(A.X, X, 1e-12) << What;
    EXPECT_NEAR(A.Y, Y, 1e-12) << What;
    EXPECT_NEAR(A.Z, Z, 1e-12) << What;
}
} // namespace

TEST(BodyStateFromWorld, EachAxisAndSignUnrotated)
{
    for (double S : {1.0, -1.0})
    {
        ExpectVector(Body(0, 0, 0, {S, 0, 0}).VelocityMS, S, 0, 0, "x");
        ExpectVector(Body(0, 0, 0, {0, S, 0}).VelocityMS, 0, S, 0, "y");
        ExpectVector(Body(0, 0, 0, {0, 0, S}).VelocityMS, 0, 0, S, "z");
        ExpectVector(Body(0, 0, 0, {}, {S, 0, 0}).AngularVelocityRadS, S, 0, 0, "wx");
        ExpectVector(Body(0, 0, 0, {}, {0, S, 0}).AngularVelocityRadS, 0, S, 0, "wy");
        ExpectVector(Body(0, 0, 0, {}, {0, 0, S}).AngularVelocityRadS, 0, 0, S, "wz");
    }
}

TEST(BodyStateFromWorld, YawedBody)
{
    // Heading +y (yaw +90 deg, counter-clockwise): world +x is the body's right (-y), world +y its forward.
    for (double S : {1.0, -1.0})
    {
        ExpectVector(Body(S * Pi / 2, 0, 0, {1, 0, 0}).VelocityMS, 0, -S, 0, "yaw: world x");
        ExpectVector(Body(S * Pi / 2, 0, 0, {0, 1, 0}).VelocityMS, S, 0, 0, "yaw: world y");
        ExpectVector(Body(S * Pi / 2, 0, 0, {0, 0, 1}).VelocityMS, 0, 0, 1, "yaw: world z");
    }
}

TEST(BodyStateFromWorld, PitchedBody)
{
    // Pitch + is nose down: the body's x axis is (cos, 0, -sin) in the world, and the world's up leans back in the
    // body, (-sin, 0, cos). A nose-up body (pitch < 0) the other way.
    const double P = 0.2;
    for (double S : {1.0, -1.0})
    {
        ExpectVector(Body(0, S * P, 0, {std::cos(P), 0, -S * std::sin(P)}).VelocityMS, 1, 0, 0, "pitch: nose");
        ExpectVector(Body(0, S * P, 0, {0, 0, 1}).VelocityMS, -S * std::sin(P), 0, std::cos(P), "pitch: up");
        ExpectVector(Body(0, S * P, 0, {0, 1, 0}).VelocityMS, 0, 1, 0, "pitch: y stays");
    }
    // The engine's nose up (FRotator::Pitch + 10 deg) through the boundary: the body's x rises in the world.
    const double Up = PitchToCore(10.0);
    ExpectVector(Body(0, Up, 0, {std::cos(Up), 0, -std::sin(Up)}).VelocityMS, 1, 0, 0, "engine nose up");
    EXPECT_GT(-std::sin(Up), 0.0);
}

TEST(BodyStateFromWorld, RolledBody)
{
    // Roll + is left side up: the body's y axis (left) is (0, cos, sin) in the world; the world's up is
    // (0, sin, cos) in the body, so gravity pulls to the body's right (-y), down the slope.
    const double R = 0.25;
    for (double S : {1.0, -1.0})
    {
        ExpectVector(Body(0, 0, S * R, {0, std::cos(R), S * std::sin(R)}).VelocityMS, 0, 1, 0, "roll: left");
        ExpectVector(Body(0, 0, S * R, {0, 0, 1}).VelocityMS, 0, S * std::sin(R), std::cos(R), "roll: up");
        ExpectVector(Body(0, 0, S * R, {1, 0, 0}).VelocityMS, 1, 0, 0, "roll: x stays");
        ExpectVector(Body(0, 0, S * R, {}, {0, 0, 1}).AngularVelocityRadS, 0, S * std::sin(R), std::cos(R),
                     "roll: yaw rate");
    }
    // The engine's right side down (FRotator::Roll + 10 deg) is the core's left side up.
    const double Right = RollToCore(10.0);
    EXPECT_GT(Body(0, 0, Right, {0, 0, 1}).VelocityMS.Y, 0.0);
}

TEST(BodyStateFromWorld, RotationIsRzRyRxAndHeaveFromTheWheelsGround)
{
    // v_body = R^T v_world with R = R_z(yaw) R_y(pitch) R_x(roll), against the matrix written out.
    const double Y = 0.7, P = -0.3, Rl = 0.4;
    const double Cy = std::cos(Y), Sy = std::sin(Y), Cp = std::cos(P), Sp = std::sin(P), Cr = std::cos(Rl),
                 Sr = std::sin(Rl);
    const double M[3][3] = {{Cy * Cp, Cy * Sp * Sr - Sy * Cr, Cy * Sp * Cr + Sy * Sr},
                            {Sy * Cp, Sy * Sp * Sr + Cy * Cr, Sy * Sp * Cr - Cy * Sr},
                            {-Sp, Cp * Sr, Cp * Cr}};
    const FCoreVector Vb{1.5, -0.4, 0.2};
    const FCoreVector Vw{M[0][0] * Vb.X + M[0][1] * Vb.Y + M[0][2] * Vb.Z,
                         M[1][0] * Vb.X + M[1][1] * Vb.Y + M[1][2] * Vb.Z,
                         M[2][0] * Vb.X + M[2][1] * Vb.Y + M[2][2] * Vb.Z};
    ExpectVector(Body(Y, P, Rl, Vw).VelocityMS, Vb.X, Vb.Y, Vb.Z, "R^T");
    // Heave: z_cg - mean(z_g) - h_cg; each wheel's rise above that mean.
    const FVehicleParameters V = DefaultMaxxumConfig().Vehicle;
    const FVehicleBodyState B = BodyStateFromWorld(V, {5.0, 6.0, 10.0 + V.CgHeightM + 0.03}, 0, 0, 0, {}, {},
                                                   {10.1, 10.1, 9.9, 9.9});
    EXPECT_NEAR(B.HeaveM, 0.03, 1e-12);
    EXPECT_NEAR(B.GroundRiseM[FL], 0.1, 1e-12);
    EXPECT_NEAR(B.GroundRiseM[RR], -0.1, 1e-12);
    EXPECT_DOUBLE_EQ(B.XM, 5.0);
    EXPECT_DOUBLE_EQ(B.YM, 6.0);
}

// ---- AcresEngineBoundary: each function, each axis and sign ----

TEST(EngineBoundary, EachAxisAndSign)
{
    for (double S : {1.0, -1.0})
    {
        ExpectVector(ToCore({S * 100, 0, 0}), S, 0, 0, "ToCore x");
        ExpectVector(ToCore({0, S * 100, 0}), 0, -S, 0, "ToCore y: engine right is core -left");
        ExpectVector(ToCore({0, 0, S * 100}), 0, 0, S, "ToCore z");
        const FEngineVector Ex = ToEngine({S, 0, 0}), Ey = ToEngine({0, S, 0}), Ez = ToEngine({0, 0, S});
        ExpectEngine(Ex, S * 100, 0, 0, "ToEngine x");
        ExpectEngine(Ey, 0, -S * 100, 0, "ToEngine y");
        ExpectEngine(Ez, 0, 0, S * 100, "ToEngine z");
        // 1 N = 100 kg cm/s^2, the y axis flipped.
        ExpectEngine(ForceToEngine({S, 0, 0}), S * 100, 0, 0, "ForceToEngine x");
        ExpectEngine(ForceToEngine({0, S, 0}), 0, -S * 100, 0, "ForceToEngine y");
        ExpectEngine(ForceToEngine({0, 0, S}), 0, 0, S * 100, "ForceToEngine z");
        EXPECT_NEAR(YawToCore(S * 30.0), -S * Pi / 6, 1e-15);   // engine clockwise
        EXPECT_NEAR(YawToEngine(S * Pi / 6), -S * 30.0, 1e-12);
        EXPECT_NEAR(PitchToCore(S * 30.0), -S * Pi / 6, 1e-15); // engine nose up is core -
        EXPECT_NEAR(RollToCore(S * 30.0), S * Pi / 6, 1e-15);   // right side down is left side up
        ExpectVector(AngularVelocityToCore(S, 0, 0), -S, 0, 0, "w x");
        ExpectVector(AngularVelocityToCore(0, S, 0), 0, S, 0, "w y");
        ExpectVector(AngularVelocityToCore(0, 0, S), 0, 0, -S, "w z");
    }
}
