// AcresVehicleSnapshot.h: the thread rule of a vehicle in an engine (Docs/Engine.md, "Threads"). The physics thread
// owns FAcresVehicleRuntime and its farm steps; the game thread never reads the runtime's step results. At the end
// of each step (Finish) the runtime publishes a snapshot into the attached channel: the contact points (the game
// thread's ground traces), the HUD lines and the session log rows. The game thread reads a copy of the latest.
// One mutex guards the one snapshot: a publish copies about 1 kB under it, a read as much.
#pragma once

#include "AcresSessionLog.h"
#include "AcresSimModel.h"

#include <array>
#include <cstdint>
#include <mutex>
#include <string>

namespace Acres
{
struct FVehicleSnapshot
{
    uint64_t Step = 0;                                  ///< steps published; 0: none yet
    double TimeS = 0.0;                                 ///< [s] simulated time at the end of the step
    std::array<FPoint2, WheelCount> ContactPoints{};    ///< [m] world plan position of each contact
    std::array<std::string, WheelCount> DebugLines;     ///< the HUD line of each wheel (FAcresVehicleRuntime::DebugLine)
    std::array<FSessionLogRow, WheelCount> LogRows;     ///< the session log row of each wheel
};

/// The latest snapshot, published by the physics thread and read by the game thread (thread-safe).
class FVehicleSnapshotChannel
{
public:
    void Publish(const FVehicleSnapshot& Snapshot)
    {
        std::lock_guard<std::mutex> Guard(Mutex);
        Latest = Snapshot;
    }
    /// A copy of the latest snapshot (Step 0 before the first step).
    FVehicleSnapshot Read() const
    {
        std::lock_guard<std::mutex> Guard(Mutex);
        return Latest;
    }
    /// The latest snapshot into Out when it is newer than step AfterStep; false (Out untouched) otherwise.
    bool ReadIfNewer(uint64_t AfterStep, FVehicleSnapshot& Out) const
    {
        std::lock_guard<std::mutex> Guard(Mutex);
        if (Latest.Step <= AfterStep)
            return false;
        Out = Latest;
        return true;
    }

private:
    mutable std::mutex Mutex;
    FVehicleSnapshot Latest;
};
} // namespace Acres
