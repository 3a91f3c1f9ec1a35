// Issue 25, "a test per law that checks the law": every named law function has a direct test, named here, whose
// body calls the law by name. The table is the audit of Docs/Testing.md, "Every law and its direct test" (what each
// test checks and where its number comes from is there). The test also parses the law headers and fails for a
// function declared at namespace scope that is neither in the table nor in the commented list of non-laws, so a new
// law cannot land without its row.
#include "TestSupport.h"

#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace
{
struct FLawTest
{
    const char* Law;  ///< the function's name as the test calls it (a member by its own name: Advance)
    const char* File; ///< under Tools/Terramechanics/Tests
    const char* Test; ///< Suite.Name
};

// clang-format off
const FLawTest LawTests[] = {
    // ---- Soil library (AcresSoilModel.h; spec, "Soil Library", "Surface under a Wheel") ----
    {"SoilLibrary", "AcresSoilModelTests.cpp", "SoilLibrary.SevenClassesInTableOrder"},
    {"SoilClassAt", "AcresSoilModelTests.cpp", "SoilLibrary.SevenClassesInTableOrder"},
    {"FindSoilClass", "AcresSoilModelTests.cpp", "SoilLibrary.SevenClassesInTableOrder"},
    {"SoilLibraryIndexOf", "AcresSoilModelTests.cpp", "SoilLibrary.IndexOfFindsOnlyTheTablesOwnEntries"},
    {"SoilClassFromTexture", "AcresSoilModelTests.cpp", "SoilLibrary.TextureGroups"},
    {"SoilTextureFromWiltingPoint", "AcresSoilModelTests.cpp", "SoilLibrary.TextureGroups"},
    {"ParseSoilTexture", "AcresSoilModelTests.cpp", "SoilLibrary.TextureGroups"},
    // ---- Published laws of the soil state (spec, "Soil State") ----
    {"VanGenuchtenSuctionPa", "AcresSoilModelTests.cpp", "SoilLaws.VanGenuchtenRoundTrip"},
    {"VanGenuchtenSaturation", "AcresSoilModelTests.cpp", "SoilLaws.VanGenuchtenRoundTrip"},
    {"MualemConductivityMS", "AcresSoilModelTests.cpp", "SoilLaws.MualemConductivity"},
    {"LuLikosSuctionStressPa", "AcresSoilModelTests.cpp", "SoilLaws.LuLikosAndWrothWood"},
    {"WrothWoodUndrainedStrengthPa", "AcresSoilModelTests.cpp", "SoilLaws.LuLikosAndWrothWood"},
    {"BearingFactors", "AcresSoilModelTests.cpp", "SoilLaws.BearingFactorsOfVesic"},
    {"BearingCapacityPa", "AcresSoilModelTests.cpp", "SoilLaws.BearingFactorsOfVesic"},
    {"AyersPerumpralConeIndexPa", "AcresSoilModelTests.cpp", "SoilLaws.ConeIndexReference"},
    {"AyersPerumpralConeIndexPa", "AcresSoilModelTests.cpp", "SoilLaws.ConeIndexWaterTermAndShapeExponent"},
    {"SoilStateAt", "AcresSoilModelTests.cpp", "SoilState.WorkedExampleSoil"},
    {"SoilStateAt", "AcresSoilModelTests.cpp", "SoilState.DensityPositionAndClamps"},
    {"SoilStateAt", "AcresSoilModelTests.cpp", "SoilState.FloorsAndCapsWhereTheyAct"},
    {"SoilShearStrengthPa", "AcresSoilModelTests.cpp", "SoilLaws.ShearStrengthIsTheRepresentativePairAtOneHundredKilopascals"},
    {"SoilThetaAtSuction", "AcresSoilModelTests.cpp", "SoilState.FieldCapacityAndWiltingPoint"},
    {"SaturatedThetaAtDensity", "AcresSoilModelTests.cpp", "SoilLaws.EffectiveSaturationAndRelaxationLengthWithTheirClamps"},
    {"EffectiveSaturation", "AcresSoilModelTests.cpp", "SoilLaws.EffectiveSaturationAndRelaxationLengthWithTheirClamps"},
    {"RelaxationLengthOf", "AcresSoilModelTests.cpp", "SoilLaws.EffectiveSaturationAndRelaxationLengthWithTheirClamps"},
    {"ThetaAtSaturation", "AcresSoilModelTests.cpp", "SoilLaws.ThetaAtSaturationGivesTheExampleStatesWaterContents"},
    {"FieldCapacityTheta", "AcresSoilModelTests.cpp", "SoilState.FieldCapacityAndWiltingPoint"},
    {"FieldCapacityThetaAt", "AcresSoilModelTests.cpp", "SoilState.FieldCapacityAndWiltingPoint"},
    {"WiltingTheta", "AcresSoilModelTests.cpp", "SoilState.FieldCapacityAndWiltingPoint"},
    // ---- Ruts and Compaction ----
    {"DensityFromCompaction", "AcresSoilModelTests.cpp", "SoilDensity.CompactionAndRuts"},
    {"CompactedDensity", "AcresSoilModelTests.cpp", "SoilDensity.CompactionAndRuts"},
    {"CompactedDensity", "AcresSoilModelTests.cpp", "SecondPass.RutOnWetSiltLoam"},
    {"RutOfOnePass", "AcresRutMapTests.cpp", "RutRule.NeverShallowerAndNoDeeperThanTheDeepestPass"},
    {"RutAfterPass", "AcresRutMapTests.cpp", "RutRule.NeverShallowerAndNoDeeperThanTheDeepestPass"},
    {"DeepestRutM", "AcresRutMapTests.cpp", "RutRule.NeverShallowerAndNoDeeperThanTheDeepestPass"},
    {"Press", "AcresRutMapTests.cpp", "Ruts.RuleCapAndCells"},
    {"Wheel", "AcresFarmRuntimeTests.cpp", "Tillage.RemovesRutsAndMarksCells"},
    {"Till", "AcresFarmRuntimeTests.cpp", "Tillage.RemovesRutsAndMarksCells"},
    // ---- Tyre on Hard Ground, Tyre on Soil ----
    {"TyreDeflection", "AcresSoilModelTests.cpp", "TyreDeflection.MaxxumRatesAndRearDeflection"},
    {"RollingResistanceTorqueNm", "AcresSoilModelTests.cpp", "TyreDeflection.MaxxumRatesAndRearDeflection"},
    {"BekkerModulusPaM", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.BekkerSinkageAndPressureLaws"},
    {"BekkerRigidSinkageM", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.BekkerSinkageAndPressureLaws"},
    {"BekkerPressurePa", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.BekkerSinkageAndPressureLaws"},
    {"FlexibleSinkageM", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.BekkerSinkageAndPressureLaws"},
    {"FlexibleThresholdLoadN", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.BekkerSinkageAndPressureLaws"},
    {"FlexibleFlatLengthM", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.FlatLengthDeflectionAndContactGeometry"},
    {"FlexibleDeflectionM", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.FlatLengthDeflectionAndContactGeometry"},
    {"ContactGeometry", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.FlatLengthDeflectionAndContactGeometry"},
    {"LyaskoSlipSinkageM", "AcresSoilModelTests.cpp", "SlipSinkage.LyaskoLimitsAndZMax"},
    {"TyreSinkage", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.TyreSinkageModesAndTheContactAtASinkage"},
    {"TyreContactAtSinkage", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.TyreSinkageModesAndTheContactAtASinkage"},
    {"BekkerCompactionWorkN", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.CompactionAndBulldozingResistance"},
    {"CompactionResistanceN", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.CompactionAndBulldozingResistance"},
    {"BulldozingResistanceN", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.CompactionAndBulldozingResistance"},
    {"LugEmbedding", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.LugsGrousersInterfaceAndShearCapacity"},
    {"GrouserSoilCapacityN", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.LugsGrousersInterfaceAndShearCapacity"},
    {"InterfaceCapacityN", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.LugsGrousersInterfaceAndShearCapacity"},
    {"InterfaceShare", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.LugsGrousersInterfaceAndShearCapacity"},
    {"ShearCapacityN", "AcresSoilModelTests.cpp", "TyreOnSoilLaws.LugsGrousersInterfaceAndShearCapacity"},
    {"TyreOnSoil", "AcresSoilModelTests.cpp", "WorkedExample.RearTyreOnF21"},
    {"TyreOnSoil", "AcresSoilModelTests.cpp", "SecondPass.RutOnWetSiltLoam"},
    {"BrixiusTraction", "AcresSoilModelTests.cpp", "WorkedExample.BrixiusReference"},
    // ---- Hard Surfaces ----
    {"HardSurfaceFriction", "AcresSoilModelTests.cpp", "HardSurface.FrictionTable"},
    {"LegacyHardWetFactor", "AcresSoilModelTests.cpp", "HardSurface.FrictionTable"},
    {"HardSurfaceForce", "AcresSoilModelTests.cpp", "HardSurface.CurveReaches95PercentAt20PercentSlip"},
    {"HardSurfaceForceAtGripAndSlope", "AcresContactLawsTests.cpp", "VehicleModel.AndSlopeFormsAreTheLaws"},
    {"HardSurfaceForceAtGrip", "AcresContactLawsTests.cpp", "LawValues.ShearDisplacementJanosiHardAndTyreForceAtHandValues"},
    // ---- Longitudinal Force, Lateral Force, Standing Water, Legacy (AcresVehicleModel.h, AcresSimModel.h) ----
    {"SlipAndSlope", "AcresSimModelTests.cpp", "SimModel.SlipSlopeByHand"},
    {"SlipAndSlope", "AcresContactLawsTests.cpp", "VehicleModel.AndSlopeFormsAreTheLaws"},
    {"Slip", "AcresSimModelTests.cpp", "SlipLaws.SlipAndSlipAngleAtHandValues"},
    {"SlipAngle", "AcresSimModelTests.cpp", "SimModel.SlipAngleHasTheSpeedFloor"},
    {"ShearDisplacementAndSlope", "AcresContactLawsTests.cpp", "VehicleModel.AndSlopeFormsAreTheLaws"},
    {"ShearDisplacement", "AcresContactLawsTests.cpp", "LawValues.ShearDisplacementJanosiHardAndTyreForceAtHandValues"},
    {"JanosiForceAndSlope", "AcresContactLawsTests.cpp", "VehicleModel.AndSlopeFormsAreTheLaws"},
    {"JanosiForce", "AcresContactLawsTests.cpp", "LawValues.ShearDisplacementJanosiHardAndTyreForceAtHandValues"},
    {"TyreForceAndSlope", "AcresContactLawsTests.cpp", "VehicleModel.TyreForceAndSlopeHasTheFiniteDifferenceSlope"},
    {"TyreForce", "AcresContactLawsTests.cpp", "LawValues.ShearDisplacementJanosiHardAndTyreForceAtHandValues"},
    {"EffectiveResistance", "AcresContactLawsTests.cpp", "LawValues.ResistanceLagAndLateralRelaxationWithTheirFloorsActing"},
    {"LagSlip", "AcresContactLawsTests.cpp", "LawValues.ResistanceLagAndLateralRelaxationWithTheirFloorsActing"},
    {"LateralForceTarget", "AcresContactLawsTests.cpp", "Lateral.TargetRelaxationAndFrictionCircle"},
    {"RelaxLateralForce", "AcresContactLawsTests.cpp", "LawValues.ResistanceLagAndLateralRelaxationWithTheirFloorsActing"},
    {"FrictionCircleLimit", "AcresContactLawsTests.cpp", "Lateral.TargetRelaxationAndFrictionCircle"},
    {"WaterDrag", "AcresContactLawsTests.cpp", "WaterDragLaw.QuadraticDragOnTheWetFace"},
    {"SoilContact", "AcresContactLawsTests.cpp", "LegacySoil.FixedFootprintAndRollingCoefficient"},
    {"Longitudinal", "AcresContactLawsTests.cpp", "LegacySoil.FixedFootprintAndRollingCoefficient"},
    // ---- Load and sinkage together, PrepareWheel (AcresWheelLoad.cpp) ----
    {"SuspensionLoad", "AcresWheelLoadTests.cpp", "WheelLoad.SuspensionLoadAndPrepareWheelsLateralForceAtHandValues"},
    {"WheelDepthAtLoad", "AcresWheelLoadTests.cpp", "WheelLoad.BisectionFindsTheLoadTheSpringCarriesOverTheSinkage"},
    {"WheelLoadBisection", "AcresWheelLoadTests.cpp", "WheelLoad.BisectionFindsTheLoadTheSpringCarriesOverTheSinkage"},
    {"PrepareWheel", "AcresWheelLoadTests.cpp", "WheelLoad.SuspensionLoadAndPrepareWheelsLateralForceAtHandValues"},
    {"PrepareWheelWithLoad", "AcresWheelLoadTests.cpp", "WheelLoad.BisectionFindsTheLoadTheSpringCarriesOverTheSinkage"},
    {"PrepareUtvWheel", "AcresWheelLoadTests.cpp", "WheelLoad.SuspensionLoadAndPrepareWheelsLateralForceAtHandValues"},
    // ---- The drivelines and the settling (AcresDriveline.cpp, AcresSettling.cpp) ----
    {"ShearForceAtSpeed", "AcresDrivelineTests.cpp", "VehicleModel.ShearForceAndSlopeIsTheShearForceAtSpeed"},
    {"ShearForceAndSlope", "AcresDrivelineTests.cpp", "VehicleModel.ShearForceAndSlopeIsTheShearForceAtSpeed"},
    {"ShearForceAndSlope", "AcresDrivelineTests.cpp", "VehicleModel.ShearForceAndSlopeHasTheFiniteDifferenceSlope"},
    {"WheelSpeedForTorque", "AcresDrivelineTests.cpp", "Driveline.WheelSpeedForTorqueIsTheBackwardEulerStepAndTheBrakeHolds"},
    {"SolveDriveline", "AcresDrivelineTests.cpp", "Driveline.LockedClutchDeliversTheEfficiencyShareOfTheEngineTorque"},
    {"SolveDriveline", "AcresDrivelineTests.cpp", "Driveline.BrakesTakeOneAndAHalfTimesTheLoadTimesTheRadius"},
    {"SolveDriveline", "AcresDrivelineTests.cpp", "Driveline.PowershiftTorqueIsTheInterpolatedCurveUnderTheDroopGovernor"},
    {"SolveDriveline", "AcresDrivelineTests.cpp", "Driveline.EngagedFrontDriveRunsItsLeadAheadOfTheRear"},
    {"SolveUtvDriveline", "AcresDrivelineTests.cpp", "Driveline.CvtBrakesAreLinePressureTimesTheGainPerWheel"},
    {"SolveUtvDriveline", "AcresDrivelineTests.cpp", "Driveline.CvtDeliversConstantPowerUnderItsTorqueLimitAndFadesAtTheTopSpeed"},
    {"SettleWheels", "AcresSettlingTests.cpp", "Settling.SettleWheelsAppliesTheShearStepTheForceTheResistanceAndTheSlipLag"},
    {"StandstillHold", "AcresSettlingTests.cpp", "LawValues.StandstillHoldRefusesWhereTheTyresWouldSlide"},
    // ---- Surface under a Wheel (AcresSurfaceMap.h) ----
    {"SurfaceClassName", "AcresSurfaceMapTests.cpp", "SurfaceMap.ClassTableNamesPrioritiesAndTemplates"},
    {"ParseSurfaceClass", "AcresSurfaceMapTests.cpp", "SurfaceMap.ClassTableNamesPrioritiesAndTemplates"},
    {"SurfaceClassPriority", "AcresSurfaceMapTests.cpp", "SurfaceMap.ClassTableNamesPrioritiesAndTemplates"},
    {"TemplateForSurfaceClass", "AcresSurfaceMapTests.cpp", "SurfaceMap.ClassTableNamesPrioritiesAndTemplates"},
    {"PointInPolygon", "AcresSurfaceMapTests.cpp", "SurfaceMap.ConcavePolygonsEdgesAndVertices"},
    {"ClassAt", "AcresSurfaceMapTests.cpp", "SurfaceMap.PriorityTiesAndNoPolygon"},
    {"SurfaceChoiceForKey", "AcresSurfaceMapTests.cpp", "SampleSurface.UserOverMappedOverMapAndTheTemplateTable"},
    {"SurfaceChoiceForName", "AcresSurfaceMapTests.cpp", "SampleSurface.UserOverMappedOverMapAndTheTemplateTable"},
    {"SampleSurface", "AcresSurfaceMapTests.cpp", "SampleSurface.UserOverMappedOverMapAndTheTemplateTable"},
    {"MappedTemplates", "AcresSurfaceMapTests.cpp", "SampleSurface.MappedTemplatesAreTheTemplatesOfTheClassTable"},
    {"SoilLibraryClassAt", "AcresSurfaceMapTests.cpp", "SoilLibraryClassAt.EveryRowOfTheRuleTable"},
    {"SoilTextureAt", "AcresSurfaceMapTests.cpp", "SoilTextureAt.IsTheTextureOfTheRuleThatChoseTheClass"},
    {"UndisturbedDensityKgM3", "AcresWheelGroundTests.cpp", "DensityChain.TilledCompactionConfiguredFirm"},
    // ---- Soil Water (this project's design, Docs/SoilWater.md: the laws are inside Advance and Sample) ----
    {"Sample", "AcresFarmRuntimeTests.cpp", "FarmSample.BilinearBlendOfTheFourNearestCells"},
    {"Sample", "AcresFarmRuntimeTests.cpp", "FarmSample.WetnessOnSoilAndOnHardSurfaces"},
    {"Advance", "AcresFarmRuntimeTests.cpp", "SoilWater.RainInfiltrationPondingDrainageEvaporation"},
    {"Advance", "AcresFarmRuntimeTests.cpp", "SoilWater.InfiltrationAtItsCapacityAndTheCompactionFactor"},
    {"Advance", "AcresFarmRuntimeTests.cpp", "SoilWater.DrainageEvaporationRainFilmAndRunoffAtHandValues"},
    // ---- Shared math (AcresSimModel.h) ----
    {"Smoothstep", "AcresSimModelTests.cpp", "SimModel.SmoothstepAndTheAngleUnits"},
    {"DegToRad", "AcresSimModelTests.cpp", "SimModel.SmoothstepAndTheAngleUnits"},
    {"RadToDeg", "AcresSimModelTests.cpp", "SimModel.SmoothstepAndTheAngleUnits"},
    {"SaturatingTanh", "DriveHostTests.cpp", "Optimisations.SaturatingTanhIsTanh"},
    {"FloorToInt", "DriveHostTests.cpp", "Optimisations.FootprintCellsAreFloorToInt"},
};
// clang-format on

// Functions of the law headers that are not laws: checkers of input, formatting, hashing, cache hints, an index helper.
const std::set<std::string> NotLaws = {
    "SoilClassIdList", // formatting: the identifiers for an error message
    "CheckTyre",       // checkers: a message naming a bad input (TyreBadInput.ClearErrors)
    "CheckLoad",
    "CheckSoilInputs", // (SoilState.BadInputHasDocumentedBehaviour)
    "Fnv1a",           // hashing of saves and goldens, not a law
    "HashDouble",
    "PrefetchBytes",   // a cache hint, no effect on any result
    "IsFrontWheel",    // the wheel order FL, FR, RL, RR
};

const char* const LawHeaders[] = {"AcresSoilModel.h", "AcresVehicleModel.h", "AcresSurfaceMap.h",
                                  "AcresRutMap.h",    "AcresFarmRuntime.h",  "AcresSimModel.h"};

std::string ReadFile(const std::string& Path)
{
    std::ifstream In(Path);
    std::stringstream S;
    S << In.rdbuf();
    return S.str();
}

// The body of TEST(Suite, Name) or TEST_F(Suite, Name): from its line to the next TEST at the start of a line.
bool BodyOfTest(const std::string& Source, const std::string& SuiteDotName, std::string& Body)
{
    const size_t Dot = SuiteDotName.find('.');
    const std::string Suite = SuiteDotName.substr(0, Dot), Name = SuiteDotName.substr(Dot + 1);
    const std::regex Head("(^|\\n)TEST(_F)?\\(\\s*" + Suite + "\\s*,\\s*" + Name + "\\s*\\)");
    std::smatch M;
    if (!std::regex_search(Source, M, Head))
        return false;
    const size_t Start = M.position(0) + M.length(0);
    size_t End = Source.find("\nTEST", Start);
    Body = Source.substr(Start, End == std::string::npos ? std::string::npos : End - Start);
    return true;
}

// The names of the functions declared at namespace scope in a header: lines "Type Name(" at brace depth 1 (inside
// namespace Acres), outside comments and preprocessor lines.
std::set<std::string> DeclaredFunctions(const std::string& Header)
{
    std::set<std::string> Out;
    std::istringstream In(Header);
    std::string Line;
    int Depth = 0;
    const std::regex Decl("^\\s*(?:(?:inline|constexpr|static)\\s+)*[A-Za-z_][\\w:<>,&*\\s]*[\\w>&*]\\s+([A-Z]\\w*)\\s*\\(");
    while (std::getline(In, Line))
    {
        const size_t Comment = Line.find("//");
        const std::string Code = Comment == std::string::npos ? Line : Line.substr(0, Comment);
        const size_t First = Code.find_first_not_of(" \t");
        if (First == std::string::npos || Code[First] == '#')
            continue;
        std::smatch M;
        if (Depth == 1 && Code.find('(') != std::string::npos && Code.compare(First, 7, "return ") != 0 &&
            std::regex_search(Code, M, Decl))
            Out.insert(M[1]);
        for (char C : Code)
            Depth += C == '{' ? 1 : (C == '}' ? -1 : 0);
    }
    return Out;
}
} // namespace

TEST(LawCoverage, EveryNamedLawHasADirectTest)
{
    std::map<std::string, std::string> Sources;
    std::set<std::string> InTable;
    for (const FLawTest& Row : LawTests)
    {
        InTable.insert(Row.Law);
        std::string& Source = Sources[Row.File];
        if (Source.empty())
            Source = ReadFile(Acres::Tests::RepoPath(std::string("Tools/Terramechanics/Tests/") + Row.File));
        ASSERT_FALSE(Source.empty()) << Row.File << " cannot be read";
        std::string Body;
        if (!BodyOfTest(Source, Row.Test, Body))
        {
            ADD_FAILURE() << "law " << Row.Law << ": its test " << Row.Test << " does not exist in " << Row.File;
            continue;
        }
        const std::regex Call("\\b" + std::string(Row.Law) + "\\s*\\(");
        EXPECT_TRUE(std::regex_search(Body, Call))
            << "law " << Row.Law << ": the body of " << Row.Test << " (" << Row.File << ") does not call " << Row.Law
            << "(";
    }
    int Declared = 0;
    for (const char* H : LawHeaders)
    {
        const std::string Header = ReadFile(Acres::Tests::RepoPath(std::string("Acres/Source/AcresCore/Public/") + H));
        ASSERT_FALSE(Header.empty()) << H;
        for (const std::string& Name : DeclaredFunctions(Header))
        {
            ++Declared;
            EXPECT_TRUE(InTable.count(Name) || NotLaws.count(Name))
                << Name << " is declared in " << H << " but has no row in LawCoverageTests.cpp (a law needs its direct "
                << "test; a non-law goes into NotLaws with its reason)";
        }
    }
    EXPECT_GT(Declared, 90); // the parser found the headers' functions
}
