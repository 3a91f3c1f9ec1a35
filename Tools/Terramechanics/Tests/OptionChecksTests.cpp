// OptionChecksTests.cpp: the checks at the door (OptionChecks.h). Issue 23: the spec's clamps (S_e in 0.001 .. 1,
// the density in 0.7 rho_l .. rho_m) define a state for water contents and densities outside the class's range, so
// these are answered with the clamped value and a note; only a non-finite value, a water content outside 0 .. 1 or
// a non-positive density is refused, and every range is printed with the digits that show why.
#include "OptionChecks.h"

#include "Commands/Commands.h"
#include "TestSupport.h"

#include <functional>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <string>

using namespace Acres;
using namespace Acres::Cli;

namespace
{
const FSoilClass& SiltLoam() { return *FindSoilClass("silt_loam"); }

std::string RefusalOf(const std::function<void()>& F)
{
    try
    {
        F();
    }
    catch (const FUsageError& E)
    {
        return E.what();
    }
    return "";
}
} // namespace

TEST(OptionChecks, WaterContentsOutsideTheClassRangeAreClampedWithANote)
{
    const FSoilClass& C = SiltLoam();
    // theta_s at 1.45 Mg/m^3: 0.95 (1 - 1.45/2.65) = 0.430188679 (spec, Soil State).
    const double ThetaS = SaturatedThetaAtDensity(C, 1450.0);
    ASSERT_NEAR(ThetaS, 0.430188679, 1e-9);
    testing::internal::CaptureStderr();
    const FSoilClamps Above = CheckTheta("--theta", 0.430189, C, 1450.0);
    const std::string Note = testing::internal::GetCapturedStderr();
    EXPECT_TRUE(Above.bSe);
    EXPECT_FALSE(Above.bDensity);
    // The bound is printed with the digits that show the value lies above it (0.4302 would seem to contain it).
    EXPECT_NE(Note.find("0.4301887"), std::string::npos) << Note;
    EXPECT_NE(Note.find("clamps S_e to 1"), std::string::npos) << Note;
    // Inside: no note, nothing clamped; at theta_s itself S_e = 1 exactly, no clamp acts.
    testing::internal::CaptureStderr();
    EXPECT_FALSE(CheckTheta("--theta", 0.25, C, 1450.0).bSe);
    EXPECT_FALSE(CheckTheta("--theta", ThetaS, C, 1450.0).bSe);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    // Below theta_r + 0.001 (theta_s - theta_r): S_e is held at 0.001 (0.067 is theta_r of silt loam).
    testing::internal::CaptureStderr();
    EXPECT_TRUE(CheckTheta("--theta", 0.067, C, 1450.0).bSe);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("clamps S_e to 0.001"), std::string::npos);
    EXPECT_FALSE(CheckTheta("--theta", 0.067 + 0.0011 * (ThetaS - 0.067), C, 1450.0).bSe);
    // The state is that of the clamped S_e: 0.45 and theta_s give the same strength.
    EXPECT_EQ(SoilStateAt(C, 0.45, 1450.0).EffectiveSaturation, 1.0);
    EXPECT_EQ(SoilStateAt(C, 0.45, 1450.0).CohesionWithSuctionPa, SoilStateAt(C, ThetaS, 1450.0).CohesionWithSuctionPa);
    // Refused: not finite, negative, above 1.
    EXPECT_NE(RefusalOf([&] { CheckTheta("--theta", -0.01, C, 1450.0); }).find("0 .. 1"), std::string::npos);
    EXPECT_NE(RefusalOf([&] { CheckTheta("--theta", 1.0000001, C, 1450.0); }).find("= 1.0000001:"), std::string::npos);
    EXPECT_NE(RefusalOf([&] { CheckTheta("--theta", NAN, C, 1450.0); }).find("not a number"), std::string::npos);
}

TEST(OptionChecks, DensitiesOutsideTheClampAreClampedWithANote)
{
    const FSoilClass& C = SiltLoam(); // rho_l 1.15, rho_m 1.75 Mg/m^3: the clamp 0.805 .. 1.75
    testing::internal::CaptureStderr();
    EXPECT_FALSE(CheckDensity("--density", 805.0, C));
    EXPECT_FALSE(CheckDensity("--density", 1750.0, C));
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    testing::internal::CaptureStderr();
    EXPECT_TRUE(CheckDensity("--density", 804.9, C));
    const std::string Low = testing::internal::GetCapturedStderr();
    EXPECT_NE(Low.find("0.805 .. 1.75"), std::string::npos) << Low;
    EXPECT_NE(Low.find("below"), std::string::npos) << Low;
    testing::internal::CaptureStderr();
    EXPECT_TRUE(CheckDensity("--density", 1750.01, C));
    const std::string High = testing::internal::GetCapturedStderr();
    EXPECT_NE(High.find("= 1.75001 Mg/m^3 is above"), std::string::npos) << High;
    EXPECT_NE(High.find("0.805 .. 1.75 Mg/m^3"), std::string::npos) << High;
    // The state is that of the clamped density (CLARIFICATIONS item 6 of the spec's readings).
    EXPECT_EQ(SoilStateAt(C, 0.2, 3000.0).DensityKgM3, 1750.0);
    EXPECT_EQ(SoilStateAt(C, 0.2, 500.0).DensityKgM3, 805.0);
    // Refused: not positive, not finite.
    EXPECT_NE(RefusalOf([&] { CheckDensity("--density", 0.0, C); }).find("above 0"), std::string::npos);
    EXPECT_NE(RefusalOf([&] { CheckDensity("--density", INFINITY, C); }).find("infinite"), std::string::npos);
    // A range of CheckOption shows the digits that tell the value from its bound.
    EXPECT_NE(RefusalOf([] { CheckOption("--x", 1.0000001, 0.0, 1.0, ""); }).find("= 1.0000001: must be a finite number in 0 .. 1"),
              std::string::npos);
}

TEST(OptionChecks, SoilStateAnswersAClampedStateAndSaysSo)
{
    FSoilClamps Clamps;
    testing::internal::CaptureStderr();
    const FSoilState S = CheckedSoilState(SiltLoam(), 0.45, std::nullopt, 1.45, 0.0, 0.0, &Clamps);
    testing::internal::GetCapturedStderr();
    EXPECT_TRUE(Clamps.bSe);
    EXPECT_EQ(S.EffectiveSaturation, 1.0);
    testing::internal::CaptureStderr();
    CheckedSoilState(SiltLoam(), std::nullopt, 0.5, 0.6, 0.0, 0.0, &Clamps);
    testing::internal::GetCapturedStderr();
    EXPECT_TRUE(Clamps.bDensity);
    EXPECT_FALSE(Clamps.bSe);
    CheckedSoilState(SiltLoam(), 0.25, std::nullopt, std::nullopt, 0.0, 0.0, &Clamps);
    EXPECT_FALSE(Clamps.bSe || Clamps.bDensity);
}

#ifdef TERRAMECHANICS_BIN
TEST(OptionChecks, TheCommandsAnswerWaterContentsAboveSaturation)
{
    using namespace Acres::Tests;
    // The command: accepted, S_e 1, "se_clamped": true, a note on stderr.
    const FToolRun R =
        RunToolInProcess("soil-state --class silt_loam --theta 0.45 --json", "", EStderr::Discard);
    ASSERT_EQ(R.Status, 0) << R.Out;
    const nlohmann::json J = nlohmann::json::parse(R.Out);
    EXPECT_EQ(J["se_clamped"], true);
    EXPECT_EQ(J["density_clamped"], false);
    EXPECT_EQ(J["se"], 1.0);
    const FToolRun Note = RunTerramechanics("soil-state --class silt_loam --theta 0.430189 --density 1.45 --json");
    EXPECT_EQ(Note.Status, 0) << Note.Out;
    EXPECT_NE(Note.Out.find("note: --theta = 0.430189 is above"), std::string::npos) << Note.Out;
    // tyre answers too, with the same note.
    const FToolRun Tyre = RunTerramechanics("tyre --vehicle maxxum --axle rear --class silt_loam --theta 0.45 --load-n 20000 --json");
    EXPECT_EQ(Tyre.Status, 0) << Tyre.Out;
    EXPECT_NE(Tyre.Out.find("clamps S_e to 1"), std::string::npos) << Tyre.Out;
    // ... and says so in its JSON, as drawbar does; at a water content inside the range neither is clamped.
    for (const std::string Command : {"tyre --vehicle maxxum --axle rear --class silt_loam --load-n 20000 --json",
                                      "drawbar --class silt_loam --slips 0.1 --no-plot --csv d.csv --json"})
    {
        const std::string Dir = TestOutDir("clamps-json");
        const auto Answer = [&](const std::string& Theta) {
            const FToolRun Run = RunToolInProcess(Command + " --theta " + Theta, Dir, EStderr::Discard);
            EXPECT_EQ(Run.Status, 0) << Command << "\n" << Run.Out;
            return nlohmann::json::parse(Run.Out, nullptr, false);
        };
        const nlohmann::json Wet = Answer("0.45"), Moist = Answer("0.30");
        EXPECT_EQ(Wet.value("se_clamped", false), true) << Command;
        EXPECT_EQ(Moist.value("se_clamped", true), false) << Command;
        EXPECT_EQ(Wet.value("density_clamped", true), false) << Command;
    }
    // Refused: above 1.
    EXPECT_EQ(RunTerramechanics("soil-state --class silt_loam --theta 1.2").Status, 2);
}
#endif
