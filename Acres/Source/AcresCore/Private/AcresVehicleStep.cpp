// AcresVehicleStep.cpp: the reference step, the fast step and its batch. See AcresVehicleStep.h.
#include "AcresVehicleStep.h"
#include "AcresVehicleStepFast.h"

#include <cmath>
#include <vector>
#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define ACRES_BISECTION_SSE2 1
#else
#define ACRES_BISECTION_SSE2 0
#endif

namespace Acres
{
FVehicleWheels MakeVehicleWheels(const FVehicleParameters& V)
{
    FVehicleWheels W;
    for (int I = 0; I < WheelCount; ++I)
    {
        const bool bFront = IsFrontWheel(I);
        const FAxleParameters& Axle = bFront ? V.Front : V.Rear;
        FWheelParams& P = W.Params[I];
        P.Tyre = Axle.Tyre;
        P.StaticLoadN = V.StaticWheelLoadN(bFront);
        P.InertiaKgM2 = Axle.WheelInertiaKgM2;
        P.CorneringStiffnessPerLoad = V.CorneringStiffnessPerLoad;
        P.LateralRelaxationM = V.LateralRelaxationM;
        P.HardSlipStiffness = V.HardSlipStiffness;
        P.WaterDragCd = V.WaterDragCd;
        // The tyre's vertical rate from the membrane model (or the fixed rate at p_i = 0), in series with the axle.
        const double Kt = TyreDeflection(Axle.Tyre, P.StaticLoadN).VerticalRateNM;
        const double Ks = Axle.SuspensionRateNM;
        const double K = Ks > 0.0 ? Ks * Kt / (Ks + Kt) : Kt;
        P.Suspension.RateNM = K;
        P.Suspension.DampingNsM = 2.0 * Axle.DampingRatio * std::sqrt(K * P.StaticLoadN / GravityMS2);
        P.Suspension.BumpStopM = 3.0 * P.StaticLoadN / K;
        P.Suspension.BumpStopRateNM = 10.0 * K;
        W.States[I] = FWheelState{};
    }
    W.Driveline.EngineSpeedRadS = V.Driveline.IdleSpeedRadS;
    return W;
}

double StaticCompressionM(const FWheelParams& Wheel) { return Wheel.StaticLoadN / Wheel.Suspension.RateNM; }

void FSinkageCache::Fill(const FSoilState& S, const FTyreParams& T)
{
    const double K = BekkerModulusPaM(S.BekkerKc, S.BekkerKphi, T.WidthM);
    const double Zf = FlexibleSinkageM(T.GroundPressurePa(), K, S.BekkerN);
    const double Star = FlexibleThresholdLoadN(Zf, S.BekkerKc, S.BekkerKphi, S.BekkerN, T.WidthM, T.RadiusM);
    *this = {S.BekkerKc, S.BekkerKphi, S.BekkerN, T.GroundPressurePa(), T.WidthM, T.RadiusM, Zf, Star * (1.0 + 1e-9)};
}

// ---- The fast step's load bisection ----------------------------------------------------------------------------

namespace
{
// The bisection of one wheel, split so that a batch can interleave the 18 steps of many wheels.
struct FLoadSearch
{
    const FWheelParams* Wheel;
    const FGroundSample* Ground;
    const FWheelKinematics* Motion;
    double SlipLag;
    double FlatDepth = 0.0, Threshold = INFINITY;
    double FlatLoad = 0.0; // SuspensionLoad at the constant depth: the same for every trial load above N*
    double Lo = 0.0, Hi = 0.0;
    bool bOnGround = false;

    double Residual(double N) const
    {
        if (N > Threshold)
            return FlatLoad - N;
        const double Depth = WheelDepthAtLoad(*Ground, Wheel->Tyre, N, SlipLag);
        return SuspensionLoad(Wheel->Suspension, Motion->CompressionM - Depth, Motion->CompressionRateMS) - N;
    }

    void Start(FSinkageCache& Cache)
    {
        // The flexible mode's sinkage does not depend on the load: above the load N* where p_gcr(N*) = p_g the
        // wheel depth is a constant, found once (FlexibleThresholdLoadN). Trial loads clearly above N* (by 1e-9) take
        // the constant; the others, and the band around N*, take the full TyreSinkage, so the bisection makes the
        // same decisions as the plain one (WheelLoadBisection), bit for bit.
        const FTyreParams& T = Wheel->Tyre;
        if (Ground->Model == EGroundModel::SoilLibrary && T.InflationPa > 0.0)
        {
            if (!Cache.Matches(Ground->Soil, T))
                Cache.Fill(Ground->Soil, T);
            Threshold = Cache.ThresholdN;
            // z_w above N*: the flexible mode's z_j, which does not depend on the load (any load > 0 gives it).
            FlatDepth = std::max(Ground->RutDepthM,
                                 FlexibleTyreSinkage(T, 1.0, SlipLag, Ground->MaxSinkageM, Cache.FlatSinkageM)
                                     .SlipSinkageM);
            FlatLoad = SuspensionLoad(Wheel->Suspension, Motion->CompressionM - FlatDepth, Motion->CompressionRateMS);
        }
        bOnGround = Residual(0.0) > 0.0;
        Lo = 0.0;
        Hi = PrepareLoadRange * Wheel->StaticLoadN;
    }

    void Step()
    {
        const double Mid = 0.5 * (Lo + Hi);
        (Residual(Mid) > 0.0 ? Lo : Hi) = Mid;
    }
    /// Every later trial lies above N*: Residual is FlatLoad - N there, so a step is Mid < FlatLoad.
    bool InFlatPart() const { return Lo > Threshold; }

    double Load() const { return bOnGround ? 0.5 * (Lo + Hi) : 0.0; }
};

// Steps of the flat part: the decision of Step, FlatLoad - Mid > 0, is Mid < FlatLoad (also for NaN: both false).
void FlatSteps(FLoadSearch& S, int Count)
{
    for (int K = 0; K < Count; ++K)
    {
        const double Mid = 0.5 * (S.Lo + S.Hi);
        (Mid < S.FlatLoad ? S.Lo : S.Hi) = Mid;
    }
}

// The same for two wheels at once, in the lanes of SSE2 registers (the same operations, so the same bits).
void FlatSteps(FLoadSearch& A, FLoadSearch& B, int Count)
{
#if ACRES_BISECTION_SSE2
    __m128d Lo = _mm_set_pd(B.Lo, A.Lo), Hi = _mm_set_pd(B.Hi, A.Hi);
    const __m128d Flat = _mm_set_pd(B.FlatLoad, A.FlatLoad), Half = _mm_set1_pd(0.5);
    for (int K = 0; K < Count; ++K)
    {
        const __m128d Mid = _mm_mul_pd(Half, _mm_add_pd(Lo, Hi));
        const __m128d Below = _mm_cmplt_pd(Mid, Flat); // all ones where Mid < FlatLoad: Lo = Mid, else Hi = Mid
        Lo = _mm_or_pd(_mm_and_pd(Below, Mid), _mm_andnot_pd(Below, Lo));
        Hi = _mm_or_pd(_mm_andnot_pd(Below, Mid), _mm_and_pd(Below, Hi));
    }
    A.Lo = _mm_cvtsd_f64(Lo), B.Lo = _mm_cvtsd_f64(_mm_unpackhi_pd(Lo, Lo));
    A.Hi = _mm_cvtsd_f64(Hi), B.Hi = _mm_cvtsd_f64(_mm_unpackhi_pd(Hi, Hi));
#else
    FlatSteps(A, Count);
    FlatSteps(B, Count);
#endif
}
} // namespace

double WheelLoadBisectionFast(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                              double SlipLag, FSinkageCache& Cache)
{
    FLoadSearch S{&Wheel, &Ground, &Motion, SlipLag};
    S.Start(Cache);
    if (!S.bOnGround)
        return 0.0;
    for (int I = 0; I < PrepareBisectionSteps; ++I)
        S.Step();
    return S.Load();
}

void WheelLoadBisectionBatch(std::span<const FWheelParams* const> Wheels, std::span<const FGroundSample* const> Grounds,
                             std::span<const FWheelKinematics* const> Motions, std::span<const double> SlipLags,
                             std::span<FSinkageCache* const> Caches, std::span<double> LoadsN)
{
    // The 18 steps of every wheel, interleaved: the steps of different wheels are independent, so their latencies
    // overlap. A wheel whose interval lies above N* leaves the rounds: its remaining steps compare with FlatLoad
    // alone, two wheels at a time (FlatSteps). Each wheel makes exactly the decisions of WheelLoadBisection (test
    // Batch.BatchBisectionIsTheReferenceBisection).
    constexpr size_t Block = 64;
    FLoadSearch Search[Block] = {};
    int Taken[Block] = {};
    size_t Active[Block] = {}; // the wheels still in the full rounds
    for (size_t First = 0; First < Wheels.size(); First += Block)
    {
        const size_t Count = std::min(Block, Wheels.size() - First);
        size_t ActiveCount = 0;
        for (size_t I = 0; I < Count; ++I)
        {
            const size_t W = First + I;
            Search[I] = FLoadSearch{Wheels[W], Grounds[W], Motions[W], SlipLags[W]};
            Search[I].Start(*Caches[W]);
            Taken[I] = Search[I].bOnGround ? 0 : PrepareBisectionSteps;
            if (Search[I].bOnGround)
                Active[ActiveCount++] = I;
        }
        for (int Step = 0; Step < PrepareBisectionSteps && ActiveCount > 0; ++Step)
        {
            size_t Kept = 0;
            for (size_t K = 0; K < ActiveCount; ++K)
            {
                const size_t I = Active[K];
                if (Search[I].InFlatPart())
                    continue; // leaves the rounds after Step steps
                Search[I].Step();
                Taken[I] = Step + 1;
                Active[Kept++] = I;
            }
            ActiveCount = Kept;
        }
        // The flat parts, paired: the steps both still take together, the rest alone.
        size_t Waiting = Block; // a wheel with flat steps left and no partner yet
        for (size_t I = 0; I < Count; ++I)
        {
            if (Taken[I] == PrepareBisectionSteps)
                continue;
            if (Waiting == Block)
            {
                Waiting = I;
                continue;
            }
            const int Both = PrepareBisectionSteps - std::max(Taken[I], Taken[Waiting]);
            FlatSteps(Search[Waiting], Search[I], Both);
            FlatSteps(Search[Waiting], PrepareBisectionSteps - Taken[Waiting] - Both);
            FlatSteps(Search[I], PrepareBisectionSteps - Taken[I] - Both);
            Waiting = Block;
        }
        if (Waiting != Block)
            FlatSteps(Search[Waiting], PrepareBisectionSteps - Taken[Waiting]);
        for (size_t I = 0; I < Count; ++I)
            LoadsN[First + I] = Search[I].Load();
    }
}


FTyreSinkage FastTyreSinkage(const FGroundSample& Ground, const FTyreParams& Tyre, double LoadN, double SlipLag,
                             const FSinkageCache& Cache)
{
    // Above N* (with its margin) p_gcr > p_g by far more than its rounding: the mode is flexible, and z_0 and p_gcr
    // decide nothing (test VehicleStep.KnownFlexibleModeIsTyreSinkage).
    if (Tyre.InflationPa > 0.0 && LoadN > Cache.ThresholdN && Cache.Matches(Ground.Soil, Tyre))
        return FlexibleTyreSinkage(Tyre, LoadN, SlipLag, Ground.MaxSinkageM, Cache.FlatSinkageM);
    return TyreSinkage(Ground.Soil, Tyre, LoadN, SlipLag, Ground.MaxSinkageM);
}

// ---- The two steps ---------------------------------------------------------------------------------------------

namespace
{
// The end-of-step wheel speeds: prescribed (the test stand's set-slip mode), or the vehicle's driveline solve; with
// Solved, the solve also hands back its last shear trials.
void SolveSpeeds(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                 const FWheelStepOutput& Out, FSolvedShear* Solved)
{
    if (In.bPrescribedSpeeds)
    {
        // The driven wheels at their set speeds; undriven fronts (2WD) roll free, at zero axle torque.
        for (int I = 0; I < WheelCount; ++I)
            Wheels.States[I].SpeedRadS =
                IsFrontWheel(I) && !Vehicle.Driveline.bFrontDriveEngaged
                    ? WheelSpeedForTorque(Out.Prepared[I], Wheels.States[I], 0.0, 0.0, In.DtS)
                    : In.PrescribedSpeedRadS[I];
        return;
    }
    const bool bCvt = Vehicle.Driveline.Kind == EDrivelineKind::Cvt;
    if (Solved && bCvt)
        SolveUtvDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS, *Solved);
    else if (Solved)
        SolveDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS, *Solved);
    else if (bCvt)
        SolveUtvDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS);
    else
        SolveDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS);
}

// The fast step's driveline and settling of one vehicle whose wheels are prepared: the solve hands its last shear
// trials to SettleWheels. Solved is a local of this step, so it only ever holds trials of these prepared wheels,
// these states and this step.
void FinishStep(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out)
{
    FSolvedShear Solved;
    SolveSpeeds(Vehicle, Wheels, In, Out, &Solved);
    SettleWheels(Out.Prepared, Wheels.States, Solved, Out.Forces, In.DtS); // prescribed: nothing known, all computed
}

// The fast step's PrepareWheel after its bisection: the contact at the fast sinkage, in place.
void PrepareFast(const FWheelParams& Params, const FGroundSample& Ground, const FWheelKinematics& Motion,
                 FWheelState& State, const FSinkageCache& Cache, double DtS, double LoadN, FPreparedWheel& Out)
{
    const FTyreSinkage Sinkage = Ground.Model == EGroundModel::SoilLibrary && LoadN > 0.0
                                     ? FastTyreSinkage(Ground, Params.Tyre, LoadN, State.SlipLag, Cache)
                                     : FTyreSinkage{};
    PrepareWheelAtSinkage(Params, Ground, Motion, State, DtS, LoadN, Sinkage, Out);
}
} // namespace

void StepWheelsReference(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                         FWheelStepOutput& Out)
{
    // 1. Each wheel (PrepareWheel; the Polaris calls it as PrepareUtvWheel): the load and the sinkage together, 18
    //    bisection steps of 0 .. 6 N_0 for SuspensionLoad(c - z_w(N), c') = N with z_w from TyreSinkage; the contact
    //    on its ground at that load (TyreOnSoil, SoilContact or TyreDeflection and the hard friction); the lateral
    //    force relaxed towards its target (LateralForceTarget, RelaxLateralForce); the friction circle
    //    (FrictionCircleLimit); the water drag (WaterDrag).
    const bool bCvt = Vehicle.Driveline.Kind == EDrivelineKind::Cvt;
    for (int I = 0; I < WheelCount; ++I)
        Out.Prepared[I] = bCvt ? PrepareUtvWheel(Wheels.Params[I], *In.Ground[I], In.Motion[I], Wheels.States[I], In.DtS)
                               : PrepareWheel(Wheels.Params[I], *In.Ground[I], In.Motion[I], Wheels.States[I], In.DtS);
    // 2. The end-of-step wheel speeds (SolveDriveline for the Maxxum, SolveUtvDriveline for the Polaris): for each
    //    trial speed, j+ by backward Euler (ShearDisplacement) and the force (TyreForce); or the stand's speeds.
    SolveSpeeds(Vehicle, Wheels, In, Out, nullptr);
    // 3. Each wheel at its speed (SettleWheels): j+, F_s after the friction circle, R_eff (EffectiveResistance),
    //    F_x = F_s - R_eff, the rolling-resistance torque and the lagged slip (LagSlip).
    SettleWheels(Out.Prepared, Wheels.States, Out.Forces, In.DtS);
}

void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out, FVehicleStepCaches& Caches)
{
    // StepWheelsReference's order, with the stepper's caches.
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWheelParams& P = Wheels.Params[I];
        FWheelState& S = Wheels.States[I];
        FSinkageCache& Cache = Caches.Sinkage[I];
        const double N = WheelLoadBisectionFast(P, *In.Ground[I], In.Motion[I], S.SlipLag, Cache);
        PrepareFast(P, *In.Ground[I], In.Motion[I], S, Cache, In.DtS, N, Out.Prepared[I]);
    }
    FinishStep(Vehicle, Wheels, In, Out);
}

void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out)
{
    FVehicleStepCaches Fresh; // empty: filled for this step's soils and tyres, then dropped
    StepWheels(Vehicle, Wheels, In, Out, Fresh);
}

void StepWheelsBatch(std::span<const FWheelBatchItem> Items)
{
    // Structure of arrays for the bisections: pointers to every wheel's inputs and state.
    static thread_local std::vector<const FWheelParams*> Params;
    static thread_local std::vector<const FGroundSample*> Grounds;
    static thread_local std::vector<const FWheelKinematics*> Motions;
    static thread_local std::vector<double> SlipLags;
    static thread_local std::vector<FSinkageCache*> Caches;
    static thread_local std::vector<double> Loads;
    const size_t Count = Items.size() * WheelCount;
    Params.resize(Count), Grounds.resize(Count), Motions.resize(Count), SlipLags.resize(Count), Caches.resize(Count);
    Loads.resize(Count);
    for (size_t V = 0; V < Items.size(); ++V)
        for (int I = 0; I < WheelCount; ++I)
        {
            const size_t W = V * WheelCount + I;
            Params[W] = &Items[V].Wheels->Params[I];
            Grounds[W] = Items[V].Input->Ground[I];
            Motions[W] = &Items[V].Input->Motion[I];
            SlipLags[W] = Items[V].Wheels->States[I].SlipLag;
            Caches[W] = &Items[V].Caches->Sinkage[I];
        }
    WheelLoadBisectionBatch(Params, Grounds, Motions, SlipLags, Caches, Loads);
    // A batch of a few vehicles (the fleet's blocks of 16) is still in the cache from their BeginStep; a long one is
    // not, and fetches the next vehicle's wheels and output while this one steps (a hint: the bits do not change).
    const bool bPrefetch = Items.size() > 32;
    for (size_t V = 0; V < Items.size(); ++V)
    {
        const FWheelBatchItem& B = Items[V];
        if (bPrefetch && V + 1 < Items.size())
        {
            PrefetchBytes(Items[V + 1].Wheels, sizeof(FVehicleWheels));
            PrefetchBytes(Items[V + 1].Caches, sizeof(FVehicleStepCaches));
            PrefetchBytes(Items[V + 1].Output, sizeof(FWheelStepOutput));
        }
        for (int I = 0; I < WheelCount; ++I)
            PrepareFast(B.Wheels->Params[I], *B.Input->Ground[I], B.Input->Motion[I], B.Wheels->States[I],
                        B.Caches->Sinkage[I], B.Input->DtS, Loads[V * WheelCount + I], B.Output->Prepared[I]);
        FinishStep(*B.Vehicle, *B.Wheels, *B.Input, *B.Output);
    }
}
} // namespace Acres
