// GoldenHashes.h: regression goldens (values captured from the program, not evidence that the model is right): the
// state hashes of the F21 scenario (20 s of the game host with the farm) and of the drawbar sweep
// on firm loam, per toolchain. A change of the model or of its arithmetic changes them: update them in the same
// commit, with the reason. The toolchain key is COMPILER-VERSION-BUILDTYPE[-asan], from CMake. Last change: the
// drawbar sweep settles until converged (issue 16) instead of a fixed 8 s, and the stand takes its forces and
// moments from FAcresVehicleRuntime (r x F summed in 3D: the same physics, other rounding); then (2026-12-19) the
// converged run starts at the static sinkage and balances its chassis for 0.5 s (VehicleBench StaticStartS); then
// (issue 25) the F21 scenario is driven by the core's route follower (AcresRouteFollower), not the host's old
// FollowRoute: the same physics, other controls.
#pragma once

#include <cstdint>
#include <string_view>

namespace Acres::Tests
{
struct FGoldenHashes
{
    std::string_view Toolchain;
    uint64_t F21;
    uint64_t Drawbar;
};

inline constexpr FGoldenHashes GoldenHashes[] = {
    {"GNU-12.2.0-RelWithDebInfo", 0x0e32eddaf6dd64bfull, 0x561e4fd84a1d2756ull},
    {"GNU-12.2.0-RelWithDebInfo-asan", 0x0e32eddaf6dd64bfull, 0x561e4fd84a1d2756ull},
    {"Clang-14.0.6-RelWithDebInfo-asan", 0x0e32eddaf6dd64bfull, 0x561e4fd84a1d2756ull}, // the sanitize preset: the same bits
};

inline const FGoldenHashes* GoldenHashesFor(std::string_view Toolchain)
{
    for (const FGoldenHashes& G : GoldenHashes)
        if (G.Toolchain == Toolchain)
            return &G;
    return nullptr;
}
} // namespace Acres::Tests
