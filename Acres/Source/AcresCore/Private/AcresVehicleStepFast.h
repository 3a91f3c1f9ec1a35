// AcresVehicleStepFast.h: the fast step with its caches (FVehicleStepCaches, which the stepper owns: the vehicle
// runtime's private scratch), its batch over many vehicles, and its internal kernels. Not part of the core's public
// API: the runtime calls the step and the batch, and the tests and the model fuzzer check the kernels against the
// plain laws (WheelLoadBisection, TyreSinkage) bit for bit.
#pragma once

#include "AcresSoilModelFast.h"
#include "AcresVehicleModelFast.h"
#include "AcresVehicleStep.h"

#include <array>
#include <cmath>
#include <span>

namespace Acres
{
/// z_f = FlexibleSinkageM(p_g, k, n) and N* = FlexibleThresholdLoadN (times 1 + 1e-9, a margin far beyond its
/// rounding) of the soil and the tyre a wheel stood on last, kept while the moduli and the tyre keep their bits:
/// the fast step's load bisection answers every trial load above N* with the constant flexible depth.
struct FSinkageCache
{
    double Kc = NAN, Kphi = NAN, N = NAN, GroundPressurePa = NAN, WidthM = NAN, RadiusM = NAN; ///< the keys
    double FlatSinkageM = 0.0;      ///< [m] z_f
    double ThresholdN = INFINITY;   ///< [N] N* (1 + 1e-9)
    /// The cache holds this soil's and tyre's values (NaN keys, before the first fill, never match).
    bool Matches(const FSoilState& S, const FTyreParams& T) const
    {
        return Kc == S.BekkerKc && Kphi == S.BekkerKphi && N == S.BekkerN && GroundPressurePa == T.GroundPressurePa() &&
               WidthM == T.WidthM && RadiusM == T.RadiusM;
    }
    /// z_f and N* of this soil and tyre, from the laws.
    void Fill(const FSoilState& S, const FTyreParams& T);
};

/// The fast step's caches of one vehicle (each wheel's flexible-mode sinkage and threshold load): never state (a save,
/// a replay or a hash ignores them, and fresh ones give the same bits), owned by whoever steps the vehicle.
struct FVehicleStepCaches
{
    std::array<FSinkageCache, WheelCount> Sinkage;
};

/// The fast step with the stepper's caches: the bits of StepWheelsReference (the public StepWheels is this with
/// fresh caches).
void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out, FVehicleStepCaches& Caches);

/// One vehicle of a batch.
struct FWheelBatchItem
{
    const FVehicleParameters* Vehicle;
    FVehicleWheels* Wheels;
    const FWheelStepInput* Input;
    FWheelStepOutput* Output;
    FVehicleStepCaches* Caches;
};
/// The fast step for many vehicles: the load bisections of all wheels interleaved (structure of arrays), then each
/// wheel's contact, each vehicle's driveline and settling. The results are those of StepWheels, bit for bit.
void StepWheelsBatch(std::span<const FWheelBatchItem> Items);

/// The fast step's load bisection: the decisions of WheelLoadBisection, bit for bit, with trial loads above the
/// cached N* answered by the constant flexible depth (the cache is filled for this soil and tyre first).
double WheelLoadBisectionFast(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                              double SlipLag, FSinkageCache& Cache);
/// The bisections of many wheels at once, their 18 steps interleaved; each load is that of WheelLoadBisection.
void WheelLoadBisectionBatch(std::span<const FWheelParams* const> Wheels, std::span<const FGroundSample* const> Grounds,
                             std::span<const FWheelKinematics* const> Motions, std::span<const double> SlipLags,
                             std::span<FSinkageCache* const> Caches, std::span<double> LoadsN);
/// The soil sinkage of the fast step at a bisected load: FlexibleTyreSinkage above the cache's N* (the mode is known),
/// else TyreSinkage; the same bits as TyreSinkage but z_0 and p_gcr, which decide nothing there.
FTyreSinkage FastTyreSinkage(const FGroundSample& Ground, const FTyreParams& Tyre, double LoadN, double SlipLag,
                             const FSinkageCache& Cache);
} // namespace Acres
