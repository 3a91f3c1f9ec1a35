// AcresVehicleStep.h: one physics step of the four wheels of a vehicle, in the order the pawn runs it:
// PrepareWheel (load, sinkage, contact, lateral force) for each wheel, the driveline solve, SettleWheels.
// The game pawn, the headless host (terramechanics drive) and the test stand (VehicleBench.h) all call StepWheels.
#pragma once

#include "AcresConfig.h"
#include "AcresVehicleModel.h"

#include <array>
#include <span>

namespace Acres
{
/// The four wheels of one vehicle: parameters from FVehicleParameters, and their state.
struct FVehicleWheels
{
    std::array<FWheelParams, WheelCount> Params;
    std::array<FWheelState, WheelCount> States;
    FDrivelineState Driveline;
};

/// The wheel parameters of a vehicle: tyres, static loads, the series rate of suspension and tyre with its damping
/// (d = 2 zeta sqrt(k m), m = N_0 / g) and a bump stop at three times the static compression.
FVehicleWheels MakeVehicleWheels(const FVehicleParameters& Vehicle);
/// Static compression of a wheel's spring on hard ground [m] (N_0 / k).
double StaticCompressionM(const FWheelParams& Wheel);

struct FWheelStepInput
{
    std::array<const FGroundSample*, WheelCount> Ground{}; ///< the ground of each wheel (owned by the caller)
    std::array<FWheelKinematics, WheelCount> Motion;
    FDriveControls Controls;
    double DtS = DefaultStepS;
    /// Kinematic wheel speeds (the test stand's set-slip mode): the driveline solve is skipped.
    bool bPrescribedSpeeds = false;
    std::array<double, WheelCount> PrescribedSpeedRadS{};
};

struct FWheelStepOutput
{
    std::array<FPreparedWheel, WheelCount> Prepared;
    std::array<FWheelForces, WheelCount> Forces;
};

/// One step of the four wheels: prepare, solve the driveline (Maxxum or Polaris by the driveline kind), settle.
void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out);

/// One vehicle of a batch.
struct FWheelBatchItem
{
    const FVehicleParameters* Vehicle;
    FVehicleWheels* Wheels;
    const FWheelStepInput* Input;
    FWheelStepOutput* Output;
};
/// StepWheels for many vehicles: the load bisections of all wheels interleaved (structure of arrays), then each
/// wheel's contact, each vehicle's driveline and settling. The results are those of StepWheels, bit for bit.
void StepWheelsBatch(std::span<const FWheelBatchItem> Items);
} // namespace Acres
