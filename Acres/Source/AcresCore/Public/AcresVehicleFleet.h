// AcresVehicleFleet.h: many vehicles stepped in order, the way a game steps its fleet (the headless host's fleet,
// the benchmarks, a game mode with many pawns). Each vehicle is a runtime (AcresVehicleRuntime.h) inside its owner's
// object (the host with its rigid body, a pawn); the owner's Begin turns its body into the runtime's Begin, its
// Finish runs the runtime's Finish and moves the body.
//
// While one vehicle steps, the owner's object of the vehicle after next and the ground of the next one (its surface
// bucket, farm cells and rut chunks) are fetched into the cache (PrefetchBytes, PrefetchGround): at 1,000 vehicles
// the fleet and the ground it stands on no longer fit the cache. The order, and so the results, are those of stepping
// each vehicle in turn, bit for bit.
#pragma once

#include "AcresVehicleRuntime.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace Acres
{
class FAcresVehicleFleet
{
public:
    /// Adds a vehicle: its runtime, and the bytes of the object that holds it (prefetched two vehicles ahead;
    /// nullptr, 0: only the runtime's). Both must outlive the fleet's steps.
    void Add(FAcresVehicleRuntime& Runtime, const void* OwnerBytes = nullptr, size_t OwnerSize = 0)
    {
        Vehicles.push_back({&Runtime, OwnerBytes ? OwnerBytes : &Runtime,
                            OwnerBytes ? OwnerSize : sizeof(FAcresVehicleRuntime)});
        Batch.reserve(Vehicles.size());
    }
    size_t Size() const { return Vehicles.size(); }
    FAcresVehicleRuntime& operator[](size_t I) { return *Vehicles[I].Runtime; }
    const FAcresVehicleRuntime& operator[](size_t I) const { return *Vehicles[I].Runtime; }

    /// One step of every vehicle in turn: BeginVehicle(I) (which calls the runtime's Begin), the runtime's wheels
    /// alone, FinishVehicle(I) (which calls its Finish).
    template <class FBegin, class FFinish> void Step(FBegin&& BeginVehicle, FFinish&& FinishVehicle)
    {
        for (size_t I = 0; I < Vehicles.size(); ++I)
        {
            Prefetch(I);
            BeginVehicle(I);
            Vehicles[I].Runtime->StepWheelsAlone();
            FinishVehicle(I);
        }
    }
    /// The same with the wheels in batches of StepWheelsBatch: for each block of BlockVehicles, BeginVehicle of
    /// each, the batch, FinishVehicle of each. A block's owners (16 x 7.8 KB for the host) stay in the cache from
    /// Begin to Finish. Vehicles of one block do not see each other's ruts of this step (those of earlier blocks they
    /// do); vehicles apart give the bits of Step.
    template <class FBegin, class FFinish>
    void StepBatched(FBegin&& BeginVehicle, FFinish&& FinishVehicle, size_t BlockVehicles = 16)
    {
        const size_t Block = std::max<size_t>(1, BlockVehicles);
        for (size_t First = 0; First < Vehicles.size(); First += Block)
        {
            const size_t End = std::min(Vehicles.size(), First + Block);
            Batch.clear();
            for (size_t I = First; I < End; ++I)
            {
                Prefetch(I);
                BeginVehicle(I);
                Batch.push_back(Vehicles[I].Runtime);
            }
            FAcresVehicleRuntime::StepWheelsBatch(Batch);
            for (size_t I = First; I < End; ++I)
                FinishVehicle(I); // the block's owners and rut chunks are in the cache since Begin
        }
    }

private:
    struct FVehicle
    {
        FAcresVehicleRuntime* Runtime;
        const void* OwnerBytes;
        size_t OwnerSize;
    };
    void Prefetch(size_t I) const
    {
        // Two deep: the owner of the vehicle after next, and the ground of the next one (its state is in the cache).
        if (I + 2 < Vehicles.size())
            PrefetchBytes(Vehicles[I + 2].OwnerBytes, Vehicles[I + 2].OwnerSize);
        if (I + 1 < Vehicles.size())
            Vehicles[I + 1].Runtime->PrefetchGround();
    }
    std::vector<FVehicle> Vehicles;
    std::vector<FAcresVehicleRuntime*> Batch;
};
} // namespace Acres
