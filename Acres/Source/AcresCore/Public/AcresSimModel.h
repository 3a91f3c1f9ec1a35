// AcresSimModel.h: constants and small math shared by every engine-free model of Acres.
//
// Core frame: x forward, y left, z up, SI units (m, s, kg, N, Pa, rad) unless a name says otherwise.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

/// Forces a small function inline where the call itself would cost as much as its body (the hot loops of a step).
#if defined(__GNUC__) || defined(__clang__)
#define ACRES_INLINE __attribute__((always_inline))
#else
#define ACRES_INLINE
#endif

namespace Acres
{
inline constexpr double Pi = 3.14159265358979323846;
inline constexpr double GravityMS2 = 9.80665;            ///< [m/s^2] standard gravity
inline constexpr double WaterDensityKgM3 = 1000.0;       ///< [kg/m^3] rho_w
inline constexpr double WaterUnitWeightNM3 = 9806.65;    ///< [N/m^3] rho_w g, as the spec prints it
inline constexpr double SlipSpeedFloorMS = 0.2;          ///< [m/s] floor of Slip, the slip angle and the shear relaxation
inline constexpr double DefaultStepS = 1.0 / 120.0;      ///< [s] the physics step of the game

inline constexpr double DegToRad(double Deg) { return Deg * (Pi / 180.0); }
inline constexpr double RadToDeg(double Rad) { return Rad * (180.0 / Pi); }

/// Hermite smoothstep t^2 (3 - 2t) of t clamped to 0..1 (spec, "Undrained Strength of Wet Fines").
inline double Smoothstep(double T)
{
    const double U = std::clamp(T, 0.0, 1.0);
    return U * U * (3.0 - 2.0 * U);
}

/// FNV-1a, 64 bit: the checksum of a saved farm state, the farm's layout hash and the state hashes of the tests.
/// The offset basis lacks the last digit of the published one (14695981039346656037): an early typo. Any non-zero
/// basis hashes as well, and the saved farm states, their checksums and the goldens were all made with this one, so
/// it stays; a hash compared with another FNV-1a implementation will differ (found 2026-12-19, Docs/Testing.md).
inline constexpr uint64_t FnvOffsetBasis = 1469598103934665603ull;
inline uint64_t Fnv1a(const void* Data, size_t Size, uint64_t Hash = FnvOffsetBasis)
{
    const auto* Bytes = static_cast<const unsigned char*>(Data);
    for (size_t I = 0; I < Size; ++I)
        Hash = (Hash ^ Bytes[I]) * 1099511628211ull;
    return Hash;
}
/// Mixes the bytes of a double (in memory order) into an FNV-1a hash.
inline uint64_t HashDouble(uint64_t Hash, double Value) { return Fnv1a(&Value, sizeof Value, Hash); }

/// Asks the cache for the lines of [Data, Data + Size) ahead of their use (a hint; no effect on any result). A loop
/// over many vehicles fetches the next vehicle's state while it steps this one, instead of stalling on each line.
inline void PrefetchBytes(const void* Data, size_t Size)
{
#if defined(__GNUC__) || defined(__clang__)
    // Every 64-byte line the range touches: one every 64 bytes from the first, and the line of the last byte (a
    // range that does not start on a line). With a small constant size the loop unrolls to the prefetches alone; a
    // vehicle's state (115 lines) is fetched a line per turn, spread out (Docs/Performance.md, "Tried and not kept").
    const char* P = static_cast<const char*>(Data);
    for (size_t Offset = 0; Offset < Size; Offset += 64)
        __builtin_prefetch(P + Offset, 1, 3);
    if (Size > 0)
        __builtin_prefetch(P + Size - 1, 1, 3);
#else
    (void)Data, (void)Size;
#endif
}

/// The cosine and sine of an angle.
struct FSinCos
{
    double Cos = 1.0, Sin = 0.0;
    static FSinCos Of(double AngleRad) { return {std::cos(AngleRad), std::sin(AngleRad)}; }
};
/// std::tanh(x) without the call where it is +-1 exactly: tanh x = 1 - 2 / (e^(2x) + 1), and 2 / (e^39 + 1) = 2.3e-17
/// is below half an ulp of 1 (5.6e-17), so |x| >= 19.5 rounds to +-1 (glibc computes that expression up to 22 and
/// returns 1 beyond). The rolling torque's smoothing tanh(w r / 0.1) is there at every speed over 1.95 m/s. The same
/// bits as std::tanh for every x (test Optimisations.SaturatingTanhIsTanh); NaN goes to std::tanh.
inline double SaturatingTanh(double X) { return std::abs(X) >= 19.5 ? std::copysign(1.0, X) : std::tanh(X); }

/// floor(x) as an integer for finite |x| < 2^62, without a call into libm (the cell look-ups of every step).
inline int64_t FloorToInt(double X)
{
    const int64_t I = static_cast<int64_t>(X);
    return I - (X < static_cast<double>(I) ? 1 : 0);
}

/// A value and its slope d(value)/dx along a variable the caller names: the XAndSlope form of a law X, which the
/// driveline solve's Newton steps need. Value is X's bits (each pair is tested against each other).
struct FValueSlope
{
    double Value = 0.0;
    double Slope = 0.0;
};

/// Longitudinal slip s = (w r - v_x) / max(0.2, |w r|, |v_x|) (spec, "Longitudinal Force").
/// TreadSpeedMS is w r. Positive when driving, negative when braking; the floor keeps it finite at standstill.
/// Slip and its slope ds/dx for a tread speed w r with d(w r)/dx = TreadSpeedSlope (the radius for x = w): the law's
/// one definition; Slip is its value.
FValueSlope SlipAndSlope(double TreadSpeedMS, double VxMS, double TreadSpeedSlope);
inline double Slip(double TreadSpeedMS, double VxMS) { return SlipAndSlope(TreadSpeedMS, VxMS, 0.0).Value; }

/// Slip angle alpha = atan2(v_y, max(0.2, |v_x|)) [rad] (spec, "Lateral Force and Combined Slip").
double SlipAngle(double VyMS, double VxMS);
} // namespace Acres
