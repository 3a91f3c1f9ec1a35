// libFuzzer target for the model: random finite inputs to SoilStateAt, TyreOnSoil and PrepareWheel. Every output
// must be finite and keep the invariants (cone index 20 kPa .. 6 MPa, beta_Q 0.02 .. 50, sinkage <= z_max, capacity
// >= 0, the friction circle, z_w >= z_rut).
#include "AcresSimModel.h"
#include "AcresSoilModel.h"
#include "AcresVehicleModel.h"
#include "AcresVehicleStep.h"
#include "AcresVehicleStepFast.h" // the fast kernels, checked against the laws

#include <cmath>
#include <cstdlib>
#include <fuzzer/FuzzedDataProvider.h>

using namespace Acres;

namespace
{
void Check(bool bCondition)
{
    if (!bCondition)
        std::abort();
}
bool Finite(double V) { return std::isfinite(V); }
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* Data, size_t Size)
{
    FuzzedDataProvider In(Data, Size);
    const FSoilClass& C = SoilClassAt(In.ConsumeIntegralInRange<int>(0, 6));
    const double Theta = In.ConsumeFloatingPointInRange<double>(-0.5, 1.5);
    const double Rho = In.ConsumeFloatingPointInRange<double>(100.0, 3000.0);
    const double Wet = In.ConsumeFloatingPointInRange<double>(-1.0, 2.0);
    const double Root = In.ConsumeFloatingPointInRange<double>(-1e4, 1e5);
    const FSoilState S = SoilStateAt(C, Theta, Rho, Wet, Root);
    for (double V : {S.EffectiveSaturation, S.CohesionPa, S.FrictionDeg, S.BekkerKc, S.BekkerKphi, S.ConeIndexPa,
                     S.RubberFriction, S.MetalAdhesionPa, S.UndrainedShare, S.BearingRatio})
        Check(Finite(V));
    Check(S.ConeIndexPa >= 20e3 && S.ConeIndexPa <= 6e6);
    Check(S.BearingRatio >= 0.02 && S.BearingRatio <= 50.0);

    FTyreParams T;
    T.RadiusM = In.ConsumeFloatingPointInRange<double>(0.05, 3.0);
    T.WidthM = In.ConsumeFloatingPointInRange<double>(0.05, 2.0);
    T.InflationPa = In.ConsumeFloatingPointInRange<double>(0.0, 1e6);
    T.CarcassPa = In.ConsumeFloatingPointInRange<double>(0.0, 5e5);
    T.AspectRatio = In.ConsumeFloatingPointInRange<double>(0.1, 2.0);
    T.LugHeightM = In.ConsumeFloatingPointInRange<double>(0.0, 0.2);
    T.LugAreaRatio = In.ConsumeFloatingPointInRange<double>(0.01, 1.0);
    T.TreadKM = In.ConsumeFloatingPointInRange<double>(0.0, 0.5);
    T.FixedRateNM = In.ConsumeFloatingPointInRange<double>(1e3, 1e8);
    if (CheckTyre(T))
        return 0;
    const double N = In.ConsumeFloatingPointInRange<double>(-1e3, 1e6);
    const double Lag = In.ConsumeFloatingPointInRange<double>(-1.0, 2.0);
    const double Rut = In.ConsumeFloatingPointInRange<double>(0.0, 0.35);
    const double ZMax = In.ConsumeFloatingPointInRange<double>(0.0, 2.0);
    const FTyreContact Ct = TyreOnSoil(S, T, N, Lag, Rut, ZMax);
    for (double V : {Ct.SinkageM, Ct.SlipSinkageM, Ct.WheelDepthM, Ct.ContactLengthM, Ct.PressurePa,
                     Ct.CompactionResistanceN, Ct.BulldozingResistanceN, Ct.ShearCapacityN, Ct.GripRatio})
        Check(Finite(V));
    Check(Ct.SlipSinkageM <= ZMax + 1e-12 && Ct.ShearCapacityN >= 0.0 && Ct.WheelDepthM >= Rut);

    FWheelParams W;
    W.Tyre = T;
    W.StaticLoadN = In.ConsumeFloatingPointInRange<double>(100.0, 1e5);
    W.Suspension.RateNM = In.ConsumeFloatingPointInRange<double>(1e3, 1e7);
    W.Suspension.DampingNsM = In.ConsumeFloatingPointInRange<double>(0.0, 1e5);
    W.Suspension.BumpStopM = In.ConsumeFloatingPointInRange<double>(0.01, 1.0);
    W.Suspension.BumpStopRateNM = 10.0 * W.Suspension.RateNM;
    FGroundSample G;
    G.Model = static_cast<EGroundModel>(In.ConsumeIntegralInRange<int>(0, 2));
    G.Soil = S;
    static const FLegacySoilParams Legacy;
    G.Legacy = &Legacy;
    G.Theta = Theta;
    G.RutDepthM = Rut;
    G.MaxSinkageM = ZMax;
    G.Friction = In.ConsumeFloatingPointInRange<double>(0.0, 1.5);
    FWheelKinematics K;
    K.CompressionM = In.ConsumeFloatingPointInRange<double>(-0.5, 1.0);
    K.CompressionRateMS = In.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
    K.VxMS = In.ConsumeFloatingPointInRange<double>(-40.0, 40.0);
    K.VyMS = In.ConsumeFloatingPointInRange<double>(-20.0, 20.0);
    FWheelState State;
    State.SlipLag = std::clamp(Lag, 0.0, 0.9);
    State.LateralForceN = In.ConsumeFloatingPointInRange<double>(-1e5, 1e5);
    const FPreparedWheel P = PrepareWheel(W, G, K, State, DefaultStepS);
    for (double V : {P.LoadN, P.GripForceN, P.LateralForceN, P.LimitN, P.RollingCoefficient, P.WheelDepthM})
        Check(Finite(V));
    Check(P.LoadN >= 0.0 && P.LoadN <= 6.0 * W.StaticLoadN);
    Check(P.LimitN <= P.GripForceN + 1e-9 * (1.0 + P.GripForceN) && std::abs(P.LateralForceN) <= P.GripForceN + 1e-9);
    // The fast step's bisection (the flexible-mode shortcut) on the same ground and motion: the same load, bit for bit.
    FSinkageCache Cache;
    Check(WheelLoadBisection(W, G, K, State.SlipLag) == WheelLoadBisectionFast(W, G, K, State.SlipLag, Cache));
    return 0;
}
