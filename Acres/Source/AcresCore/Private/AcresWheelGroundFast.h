// AcresWheelGroundFast.h: the ground under a wheel step after step, with the wheel's ground scratch (FSoilInputs: the
// soil state's inputs, the rut hints, the look-up cursor), and its prefetch. Not part of the core's public API, whose
// ground is the fresh GroundUnderWheel: the vehicle runtime calls these (its FRuntimeScratch holds each wheel's
// FSoilInputs), and the tests check them against GroundUnderWheel bit for bit.
#pragma once

#include "AcresRutMapFast.h"
#include "AcresWheelGround.h"

#include <cmath>
#include <cstdint>

namespace Acres
{
/// A wheel's ground scratch, which the stepper keeps beside the wheel's FWheelGround (never state: a fresh one gives
/// the same ground): the inputs of the soil state the FWheelGround holds (UpdateGroundUnderWheel runs SoilStateAt
/// again only when one of them changed in any bit, so the state is exactly the one a fresh call would give), the
/// wheel's rut hints, and the cursor of its look-ups (the cells they read, for the next step's prefetch).
struct FSoilInputs
{
    const FSoilClass* Class = nullptr;
    double Theta = NAN, DensityKgM3 = NAN, Wetness = NAN, RootCohesionPa = NAN;
    FRutMapFastAccess::FHint ReadRuts, ContactRuts; ///< the wheel's last rut chunks (the read point, the contact)
    /// The cursor: where the last look-ups read, -1 for none: the polygon bucket, the soil-unit cell, the farm's
    /// water cell (the look-ups write them; their results carry no index).
    int64_t SurfaceBucket = -1, UnitCell = -1, FarmCell = -1;
};

/// Asks the cache for what the wheel's last UpdateGroundUnderWheel read, which the next one reads again unless the
/// wheel moved to another cell: the surface bucket, the soil-unit cell, the farm's cells, the rut cell at the contact.
/// A loop over many vehicles calls it for the next vehicle while it steps this one (a hint; no effect on any result).
void PrefetchGroundUnderWheel(const FGroundContext& Context, const FSoilInputs& Inputs);

/// GroundUnderWheel in place: the wheel's FWheelGround of the last step is updated, its soil state only when its
/// inputs changed (the runtime's per-step path). The same ground as GroundUnderWheel, bit for bit.
void UpdateGroundUnderWheel(const FGroundContext& Context, double X, double Y, double RutX, double RutY,
                            double MaxSinkageM, FSoilInputs& Inputs, FWheelGround& InOut);
} // namespace Acres
