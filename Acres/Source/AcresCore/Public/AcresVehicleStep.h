// AcresVehicleStep.h: one physics step of the four wheels of a vehicle, in the order the pawn runs it:
// PrepareWheel (load, sinkage, contact, lateral force) for each wheel, the driveline solve, SettleWheels.
//
// Two steps behind one interface, which give the same bits (test VehicleStep.ReferenceAndFastStepsAgree: a 64-bit
// hash of the whole state after every step, F21, the drawbar sweep, the Polaris, rain, a second pass in the ruts):
//   StepWheelsReference  the plain sequence of the spec's law calls: read it as the documentation of the step order;
//   StepWheels           the fast step: the load bisection's flexible-mode shortcut (z_f and N* kept in the
//                        stepper's FVehicleStepScratch), z_0 and p_gcr skipped above N*, the driveline solve's last
//                        shear trials handed to SettleWheels; StepWheelsBatch interleaves many vehicles' bisections.
// The game pawn, the headless host (terramechanics drive) and the test stand (VehicleBench.h) all call StepWheels.
#pragma once

#include "AcresConfig.h"
#include "AcresVehicleModel.h"

#include <array>
#include <span>

namespace Acres
{
/// The fast step's caches of one vehicle (each wheel's flexible-mode sinkage and threshold load): never state (a save,
/// a replay or a hash ignores them, and a fresh scratch gives the same bits), owned by whoever steps the vehicle. Only
/// their bytes are here; the core's private AcresVehicleStepFast.h defines what they hold.
struct FVehicleStepScratch
{
    FVehicleStepScratch(); ///< empty caches
    alignas(8) unsigned char Bytes[WheelCount * 64]; ///< opaque outside the core's fast step
};

/// The four wheels of one vehicle: parameters from FVehicleParameters (constant after MakeVehicleWheels), their
/// state, and the stepper's scratch.
struct FVehicleWheels
{
    std::array<FWheelParams, WheelCount> Params;
    std::array<FWheelState, WheelCount> States;
    FDrivelineState Driveline;
    FVehicleStepScratch Scratch;    ///< not state: the caches of StepWheels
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
    /// Kinematic wheel speeds (the test stand's set-slip mode): the driveline solve is skipped. With
    /// front_drive_engaged false only the rears take theirs; the fronts roll free (zero axle torque).
    bool bPrescribedSpeeds = false;
    std::array<double, WheelCount> PrescribedSpeedRadS{};
};

struct FWheelStepOutput
{
    std::array<FPreparedWheel, WheelCount> Prepared;
    std::array<FWheelForces, WheelCount> Forces;
};

/// One step of the four wheels, the reference: the spec's functions in the spec's order, no cache, no shortcut.
/// Wheels.Scratch is neither read nor written.
void StepWheelsReference(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                         FWheelStepOutput& Out);
/// One step of the four wheels: prepare, solve the driveline (Maxxum or Polaris by the driveline kind), settle. The
/// fast step: the bits of StepWheelsReference, with the caches of Wheels.Scratch.
void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out);

/// Which of the two steps a caller runs (terramechanics drive --step reference|fast).
enum class EStepPath
{
    Fast,       ///< StepWheels (and StepWheelsBatch)
    Reference,  ///< StepWheelsReference
};
/// StepWheels or StepWheelsReference.
void StepWheels(EStepPath Path, const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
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
