// AcresVehicleModelFast.h: the fast step's forms of PrepareWheel, the driveline solves and SettleWheels (in place, and
// handing the solve's last shear trials to SettleWheels). Not part of the core's public API (the laws are
// AcresVehicleModel.h): AcresVehicleStep.cpp calls them, and the tests check them against the plain forms bit for bit.
#pragma once

#include "AcresVehicleModel.h"

#include <array>
#include <span>

namespace Acres
{
/// PrepareWheelWithLoad at a soil sinkage already found at this load (TyreSinkage at LoadN and State.SlipLag, or
/// FlexibleTyreSinkage where the mode is known; used only on the soil library), written in place: the fast step's
/// form, without a copy of the prepared wheel.
void PrepareWheelAtSinkage(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                           FWheelState& State, double DtS, double LoadN, const FTyreSinkage& Sinkage,
                           FPreparedWheel& Out);

/// What the driveline solve found for each wheel at the speed it returned: F_s and j+ of its last trial there
/// (bKnown false where the last trial was at another speed, or none was made). An output of one solve for its own
/// prepared wheels, states and step, which SettleWheels of the same step may take instead of a fifth evaluation: the
/// same inputs, so the same bits (test VehicleModel.SettleWithTheSolvesShearIsSettle).
struct FSolvedShear
{
    struct FWheel
    {
        bool bKnown = false;
        double SpeedRadS = 0.0;         ///< [rad/s] the trial speed
        double ForceN = 0.0;            ///< [N] F_s at it
        double ShearDisplacementM = 0.0;///< [m] j+ at it
    };
    std::array<FWheel, 4> Wheels{}; ///< FL, FR, RL, RR
};

/// SolveDriveline, also handing back the shear force of each wheel's last trial (the same speeds).
void SolveDriveline(const FDrivelineParameters& Params, const FDriveControls& Controls,
                    std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                    FDrivelineState& Driveline, double DtS, FSolvedShear& Solved);
/// SolveUtvDriveline, the same.
void SolveUtvDriveline(const FDrivelineParameters& Params, const FDriveControls& Controls,
                       std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                       FDrivelineState& Driveline, double DtS, FSolvedShear& Solved);
/// SettleWheels, taking F_s and j+ from the driveline solve of this step where it knows them at the solved speed.
void SettleWheels(std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                  const FSolvedShear& Solved, std::span<FWheelForces, WheelCount> Forces, double DtS);
} // namespace Acres
