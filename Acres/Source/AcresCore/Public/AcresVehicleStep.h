// AcresVehicleStep.h: one physics step of the four wheels of a vehicle, in the order the pawn runs it:
// PrepareWheel (load, sinkage, contact, lateral force) for each wheel, the driveline solve, SettleWheels.
//
// Two steps behind one interface, which give the same bits (test VehicleStep.ReferenceAndFastStepsAgree: a 64-bit
// hash of the whole state after every step, F21, the drawbar sweep, the Polaris, rain, a second pass in the ruts):
//   StepWheelsReference  the plain sequence of the spec's law calls: read it as the documentation of the step order;
//   StepWheels           the fast step: the load bisection's flexible-mode shortcut (z_f and N* of each wheel's
//                        soil and tyre), z_0 and p_gcr skipped above N*, the driveline solve's last shear trials
//                        handed to SettleWheels.
// The caches that carry z_f and N* from step to step are the stepper's own: the vehicle runtime keeps them in its
// private scratch (FAcresVehicleRuntime::StepWheelsAlone, and StepWheelsBatch for many vehicles, with their
// bisections interleaved); the core's private AcresVehicleStepFast.h defines them. The game pawn, the headless host
// (terramechanics drive) and the test stand (VehicleBench.h) all step their wheels through the runtime.
#pragma once

#include "AcresConfig.h"
#include "AcresVehicleModel.h"

#include <array>

namespace Acres
{
/// The four wheels of one vehicle: parameters from FVehicleParameters (constant after MakeVehicleWheels) and their
/// state. No cache: the fast step's are the stepper's (AcresVehicleStepFast.h).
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
void StepWheelsReference(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                         FWheelStepOutput& Out);
/// One step of the four wheels: prepare, solve the driveline (Maxxum or Polaris by the driveline kind), settle. The
/// fast step, the bits of StepWheelsReference, with fresh (empty) caches: slower than the runtime's step, whose
/// caches last from step to step (FAcresVehicleRuntime::StepWheelsAlone); for a caller that steps a bare
/// FVehicleWheels.
void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out);

/// Which of the two steps a caller runs (terramechanics drive --step reference|fast).
enum class EStepPath
{
    Fast,       ///< the fast step (the runtime's, with its caches; its StepWheelsBatch)
    Reference,  ///< StepWheelsReference
};
} // namespace Acres
