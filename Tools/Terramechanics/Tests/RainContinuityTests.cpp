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
    double Last[WheelCount] = {};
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
            const double Theta = H->LastGround[I].Sample.Theta;
            EXPECT_TRUE(std::isfinite(Theta));
            const double Change = N > 0 ? std::abs(Theta - Last[I]) : 0.0;
            if (Change > R.MaxThetaStep[I])
                R.MaxThetaStep[I] = Change, R.MaxThetaStepX[I] = H->ContactPoints[I].X;
            const double X = H->ContactPoints[I].X;
            if (X > S.StartX + 20.0 && X < S.StartX + 120.0)
                R.SteadyMaxThetaStep[I] = std::max(R.SteadyMaxThetaStep[I], Change);
            Last[I] = Theta;
            R.MeanTheta[I] += Theta;
        }
        TrackY = H->ContactPoints[RL].Y;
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

TEST(RainContinuity, ThetaUnderEachWheelIsContinuousAndTheRutHasNoStepAtTheCellEdges)
{
    static const char* Names[WheelCount] = {"FL", "FR", "RL", "RR"};
    const FScenario S0 = *FindScenario("f21");
    for (const double Rain : {50.0, 20.0})
    {
        const FRainDrive R = DriveInRain(Rain);
        for (int I = 0; I < WheelCount; ++I)
        {
            std::printf("  rain %.0f mm/h, %s: mean theta %.4f, largest change in one step %.5f at x %.2f m, %.5f on the "
                        "steady part\n", Rain, Names[I], R.MeanTheta[I], R.MaxThetaStep[I], R.MaxThetaStepX[I],
                        R.SteadyMaxThetaStep[I]);
            EXPECT_LE(R.SteadyMaxThetaStep[I], 0.005) << Rain << " mm/h, " << Names[I];
            // Over the whole drive the one larger change (0.0056 at 50 mm/h) is where a rear wheel enters the front
            // wheel's rut at the front wheel's standing start: the rut itself begins there (0 to 7 mm in one step),
            // a real edge of the ground and not the 4 m cells (which made steps of 0.05 before the fix).
            if (R.MaxThetaStep[I] > 0.005)
            {
                EXPECT_TRUE(I == RL || I == RR) << Names[I];
                EXPECT_LT(R.MaxThetaStepX[I], S0.StartX + 1.5) << Names[I]; // the front axle's start
                EXPECT_LE(R.MaxThetaStep[I], 0.01) << Names[I];
            }
        }
        double AtEdges = 0.0, Within = 0.0;
        RutSteps(R, AtEdges, Within);
        const double Deepest = *std::max_element(R.TrackRutM.begin(), R.TrackRutM.end());
        std::printf("  rain %.0f mm/h: rut along the track up to %.2f cm; largest step between cells %.3f mm at the 4 m "
                    "edges, %.3f mm within the cells\n",
                    Rain, Deepest * 100.0, AtEdges * 1000.0, Within * 1000.0);
        ASSERT_GT(R.TrackX.size(), 300u);
        EXPECT_GT(Deepest, 0.005); // the track has a rut
        // No step at the edges: a change there no larger than 0.5 mm and than the largest change within the cells.
        EXPECT_LE(AtEdges, 0.0005) << Rain << " mm/h";
        EXPECT_LE(AtEdges, std::max(Within, 1e-5)) << Rain << " mm/h";
    }
}
