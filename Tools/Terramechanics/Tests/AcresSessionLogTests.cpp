// Tests of the session log writer (AcresSessionLog.h): the header, a row's digits, the optional roll and pitch
// columns, no NaN or Inf ever printed, the file.
#include "AcresSessionLog.h"
#include "TestSupport.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>

using namespace Acres;

namespace
{
std::string ReadText(const std::string& Path)
{
    std::ifstream In(Path);
    return std::string(std::istreambuf_iterator<char>(In), {});
}
} // namespace

TEST(SessionLog, HeaderPreambleAndRow)
{
    FAcresSessionLog Log;
    EXPECT_EQ(Log.Header(), "time_s,wheel,x_m,y_m,surface_index,selection,soil_class,theta,se,density_kg_m3,"
                            "cone_index_pa,sinkage_m,rut_m,load_n,slip,fx_n,fy_n,speed_m_s\n");
    EXPECT_EQ(FAcresSessionLog::Preamble({"version: terramechanics 1", "command: drive"}),
              "# version: terramechanics 1\n# command: drive\n");
    FSessionLogRow R;
    R.TimeS = 1.0 / 120.0, R.Wheel = RL, R.XM = 61.5854, R.YM = 610.9146, R.SurfaceIndex = 3, R.Selection = 6;
    R.SoilClass = "silt_loam", R.Theta = 0.224204, R.Se = 0.43284, R.DensityKgM3 = 1450.04, R.ConeIndexPa = 2263869.4;
    R.SinkageM = 0.0108149, R.RutM = 0.0, R.LoadN = 9864.84, R.Slip = 1.0, R.FxN = 1605.55, R.FyN = -0.04;
    R.SpeedMS = 0.01071;
    // The digits of Docs/Outputs.md's columns (the drive's since the first session log).
    EXPECT_EQ(Log.Row(R), "0.0083,RL,61.585,610.915,3,6,silt_loam,0.22420,0.4328,1450.0,2263869,0.010815,0.000000,"
                          "9864.8,1.00000,1605.5,-0.0,0.0107\n");
    EXPECT_EQ(Log.NonFiniteCells(), 0u);
}

TEST(SessionLog, RollAndPitchColumnsWhenAsked)
{
    FAcresSessionLog Log(true);
    EXPECT_NE(Log.Header().find(",speed_m_s,roll_deg,pitch_deg\n"), std::string::npos);
    FSessionLogRow R;
    R.RollRad = 0.1, R.PitchRad = -Pi / 180.0;
    const std::string Row = Log.Row(R);
    EXPECT_NE(Row.find(",5.730,-1.000\n"), std::string::npos) << Row; // 0.1 rad = 5.7296 deg
    EXPECT_EQ(FAcresSessionLog().Row(R).find("5.730"), std::string::npos); // off by default
}

TEST(SessionLog, NonFiniteValuesAreEmptyCellsNeverNanOrInf)
{
    FAcresSessionLog Log;
    FSessionLogRow R;
    R.Theta = std::nan(""), R.LoadN = HUGE_VAL, R.FxN = -HUGE_VAL;
    const std::string Row = Log.Row(R);
    EXPECT_EQ(Row.find("nan"), std::string::npos) << Row;
    EXPECT_EQ(Row.find("inf"), std::string::npos) << Row;
    EXPECT_EQ(Log.NonFiniteCells(), 3u);
    // Still 18 cells: the empty ones keep the columns in place.
    EXPECT_EQ(std::count(Row.begin(), Row.end(), ','), 17) << Row;
}

TEST(SessionLog, FileWritesPreambleHeaderAndRows)
{
    Acres::Tests::FTempDir Dir("acres-session-log");
    FAcresSessionLogFile File;
    std::string Error;
    ASSERT_TRUE(File.Open(Dir / "sub/session.csv", {"version: test"}, false, Error)) << Error;
    std::array<FSessionLogRow, WheelCount> Rows{};
    for (int I = 0; I < WheelCount; ++I)
        Rows[I].Wheel = I;
    EXPECT_TRUE(File.Write(Rows));
    EXPECT_TRUE(File.Close());
    const std::string Text = ReadText(Dir / "sub/session.csv");
    EXPECT_EQ(Text.rfind("# version: test\ntime_s,wheel,", 0), 0u) << Text;
    EXPECT_EQ(std::count(Text.begin(), Text.end(), '\n'), 6);
    FAcresSessionLogFile Bad;
    EXPECT_FALSE(Bad.Open(Dir.Path.string(), {}, false, Error)); // a folder
    EXPECT_NE(Error.find(Dir.Path.string()), std::string::npos) << Error;
}

