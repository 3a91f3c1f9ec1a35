// Issue 17, defect 3: rain must not leave ruts that deepen in steps at the 4 m water cells. The Maxxum drives the f21
// route in rain through the headless host (the game's order: the ground of each wheel, the wheel step, the ruts, the
// farm's water every second); the water content under each wheel must be continuous from step to step, and the rut
// along the track must have no step where a water cell ends.
#include "AcreMap.h"
#include "DriveHost.h"
#include "TestSupport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>
#include <vector>

using namespace Acres;
using namespace Acres::Host;

namespace
{
const FVehicleConfig& Tractor() { return Acres::Tests::ShippedTractor(); }

const FMapFiles& Acre() { return Acres::Tests::ShippedAcre(); }

struct FRainDrive
{
    double MaxThetaStep[WheelCount] = {};       ///< [m^3/m^3] the largest change between two consecutive steps
    double MaxThetaStepX[WheelCount] = {};      ///< [m] where it happened
    double SteadyMaxThetaStep[WheelCount] = {}; ///< the same from 20 m after the start to 20 m before the end
    double MaxWaterStepM[WheelCount] = {};      ///< [m] the largest change of the standing water between two steps
    double MaxWaterStepX[WheelCount] = {};      ///< [m] where it happened
    double MaxWetnessStep[WheelCount] = {};     ///< [-] the largest change of the surface wetness between two steps
    double MaxWetnessStepX[WheelCount] = {};    ///< [m] where it happened
    double MaxWaterM = 0.0, MaxWetness = 0.0;   ///< the largest values under any wheel (the drive meets water)
    double MeanTheta[WheelCount] = {};
    std::vector<double> TrackX, TrackRutM;      ///< the rut along the left rear track after the drive (0.25 m cells)
};

// The f21 scenario as `drive --rain-mm-h RAIN` runs it: the farm of the map, F21 at the tutorial's water content,
// the water model every second with the rain.
FRainDrive DriveInRain(double RainMmH)
{
    const FScenario S = *FindScenario("f21");
    FAcresFarmRuntime Farm;
    std::string Error;
    const FSoilSelectionContext Soil = MakeSoilSelection(Tractor(), Acre(), FGroundOptions{});
    EXPECT_TRUE(MakeFarm(Tractor(), Acre(), Soil, Farm, Error)) << Error;
    Farm.SetTheta(S.FieldMinX, S.FieldMinY, S.FieldMaxX, S.FieldMaxY, S.Theta);
    FHostOptions O;
    O.Weather.RainMmH = RainMmH;
    auto H = std::make_unique<FDriveHost>(Tractor(), Acre(), &Farm, O, S.StartX, S.StartY, 0.0);
    FRainDrive R;
    double Last[WheelCount] = {}, LastWater[WheelCount] = {}, LastWetness[WheelCount] = {};
    int N = 0;
    const FDriveSetup Driver = MakeDriveSetup(Tractor(), S.Route);
    FRouteFollowerState Follow;
    double TrackY = 0.0;
    while (H->TimeS < 90.0)
    {
        const FRouteFollowerOutput D = UpdateDriver(Driver, *H, Follow);
        if (Follow.Status == ERouteStatus::Done)
            break;
        H->Step(D.Controls, D.SteerRad);
        for (int I = 0; I < WheelCount; ++I)
        {
            const double Theta = H->Runtime().Ground(I).Sample.Theta;
            EXPECT_TRUE(std::isfinite(Theta));
            const double Change = N > 0 ? std::abs(Theta - Last[I]) : 0.0;
            if (Change > R.MaxThetaStep[I])
                R.MaxThetaStep[I] = Change, R.MaxThetaStepX[I] = H->Runtime().ContactPoint(I).X;
            const double X = H->Runtime().ContactPoint(I).X;
            if (X > S.StartX + 20.0 && X < S.StartX + 120.0)
                R.SteadyMaxThetaStep[I] = std::max(R.SteadyMaxThetaStep[I], Change);
            Last[I] = Theta;
            // The standing water and the wetness the wheel meets (the soil state's wetness: the one its friction takes).
            const FGroundSample& Sample = H->Runtime().Ground(I).Sample;
            const double Water = Sample.WaterDepthM, Wet = Sample.Soil.Wetness;
            EXPECT_TRUE(std::isfinite(Water) && std::isfinite(Wet));
            if (N > 0 && std::abs(Water - LastWater[I]) > R.MaxWaterStepM[I])
                R.MaxWaterStepM[I] = std::abs(Water - LastWater[I]), R.MaxWaterStepX[I] = X;
            if (N > 0 && std::abs(Wet - LastWetness[I]) > R.MaxWetnessStep[I])
                R.MaxWetnessStep[I] = std::abs(Wet - LastWetness[I]), R.MaxWetnessStepX[I] = X;
            LastWater[I] = Water, LastWetness[I] = Wet;
            R.MaxWaterM = std::max(R.MaxWaterM, Water), R.MaxWetness = std::max(R.MaxWetness, Wet);
            R.MeanTheta[I] += Theta;
        }
        TrackY = H->Runtime().ContactPoint(RL).Y;
        ++N;
    }
    for (double& M : R.MeanTheta)
        M /= std::max(1, N);
    // The rut along the left rear track over the steady part of the route (from 20 m after the start to 20 m before
    // the end), at the centres of the 0.25 m rut cells.
    const double X0 = std::ceil((S.StartX + 20.0) / WaterCellM) * WaterCellM;
    const double X1 = std::floor((S.StartX + 120.0) / WaterCellM) * WaterCellM;
    const double Y = (std::floor(TrackY / RutCellM) + 0.5) * RutCellM;
    for (double X = X0 + 0.5 * RutCellM; X < X1; X += RutCellM)
    {
        R.TrackX.push_back(X);
        R.TrackRutM.push_back(Farm.Ruts().DepthAt(X, Y));
    }
    return R;
}

// The largest change of the rut between neighbouring cells across a 4 m edge, and within the cells.
void RutSteps(const FRainDrive& R, double& AtEdgesM, double& WithinM)
{
    AtEdgesM = WithinM = 0.0;
    for (size_t K = 1; K < R.TrackX.size(); ++K)
    {
        const double Edge = std::floor(R.TrackX[K] / WaterCellM) * WaterCellM;
        const bool bAcrossEdge = R.TrackX[K - 1] < Edge;
        double& Max = bAcrossEdge ? AtEdgesM : WithinM;
        Max = std::max(Max, std::abs(R.TrackRutM[K] - R.TrackRutM[K - 1]));
    }
}
} // namespace

TEST(RainContinuity, ThetaWaterAndWetnessUnderEachWheelAreContinuousAndTheRutHasNoStepAtTheCellEdges)
{
    static const char* Names[WheelCount] = {"FL", "FR", "RL", "RR"};
    for (const double Rain : {50.0, 20.0})
    {
        const FRainDrive R = DriveInRain(Rain);
        for (int I = 0; I < WheelCount; ++I)
        {
            std::printf("  rain %.0f mm/h, %s: mean theta %.4f, largest change in one step %.5f at x %.2f m, %.5f on the "
                        "steady part\n", Rain, Names[I], R.MeanTheta[I], R.MaxThetaStep[I], R.MaxThetaStepX[I],
                        R.SteadyMaxThetaStep[I]);
            std::printf("    standing water: largest change %.3f mm at x %.2f m; wetness: %.4f at x %.2f m\n",
                        R.MaxWaterStepM[I] * 1000.0, R.MaxWaterStepX[I], R.MaxWetnessStep[I], R.MaxWetnessStepX[I]);
            // Issue 17: at most 0.005 everywhere, the rut's start included (a rear wheel entering the front wheel's
            // rut of the standing start: 0.0057 when the track's water was that of one rut cell).
            EXPECT_LE(R.MaxThetaStep[I], 0.005) << Rain << " mm/h, " << Names[I] << " at x " << R.MaxThetaStepX[I];
            EXPECT_LE(R.SteadyMaxThetaStep[I], 0.005) << Rain << " mm/h, " << Names[I];
            // Issue 23: the standing water and the wetness are as continuous (they jumped 0.48 -> 7.22 mm and
            // 0.50 -> 1.00 at x = 100 m, a 4 m cell edge, before they were blended over the cells).
            EXPECT_LE(R.MaxWaterStepM[I], 0.0005) << Rain << " mm/h, " << Names[I] << " at x " << R.MaxWaterStepX[I];
            EXPECT_LE(R.MaxWetnessStep[I], 0.05) << Rain << " mm/h, " << Names[I] << " at x " << R.MaxWetnessStepX[I];
        }
        double AtEdges = 0.0, Within = 0.0;
        RutSteps(R, AtEdges, Within);
        const double Deepest = *std::max_element(R.TrackRutM.begin(), R.TrackRutM.end());
        std::printf("  rain %.0f mm/h: rut along the track up to %.2f cm; largest step between cells %.3f mm at the 4 m "
                    "edges, %.3f mm within the cells\n",
                    Rain, Deepest * 100.0, AtEdges * 1000.0, Within * 1000.0);
        ASSERT_GT(R.TrackX.size(), 300u);
        EXPECT_GT(R.MaxWaterM, 0.0005) << Rain << " mm/h"; // the drive meets standing water (the test can fail)
        EXPECT_GT(R.MaxWetness, 0.5) << Rain << " mm/h";
        EXPECT_GT(Deepest, 0.005); // the track has a rut
        // No step at the edges: a change there no larger than 0.5 mm and than the largest change within the cells.
        EXPECT_LE(AtEdges, 0.0005) << Rain << " mm/h";
        EXPECT_LE(AtEdges, std::max(Within, 1e-5)) << Rain << " mm/h";
    }
}
