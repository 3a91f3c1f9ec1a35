#include "AcresVehicleStep.h"

#include <cmath>
#include <vector>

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

namespace
{
// The driveline and the settling of one vehicle whose wheels are prepared.
void FinishStep(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out)
{
    if (In.bPrescribedSpeeds)
        for (int I = 0; I < WheelCount; ++I)
            Wheels.States[I].SpeedRadS = In.PrescribedSpeedRadS[I];
    else if (Vehicle.Driveline.Kind == EDrivelineKind::Cvt)
        SolveUtvDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS);
    else
        SolveDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS);
    SettleWheels(Out.Prepared, Wheels.States, Out.Forces, In.DtS);
}
} // namespace

void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out)
{
    // The Polaris prepares its wheels with PrepareUtvWheel (spec, "Shared Use by the Polaris").
    const auto Prepare = Vehicle.Driveline.Kind == EDrivelineKind::Cvt ? PrepareUtvWheel : PrepareWheel;
    for (int I = 0; I < WheelCount; ++I)
        Out.Prepared[I] = Prepare(Wheels.Params[I], *In.Ground[I], In.Motion[I], Wheels.States[I], In.DtS);
    FinishStep(Vehicle, Wheels, In, Out);
}

void StepWheelsBatch(std::span<const FWheelBatchItem> Items)
{
    // Structure of arrays for the bisections: pointers to every wheel's inputs and state.
    static thread_local std::vector<const FWheelParams*> Params;
    static thread_local std::vector<const FGroundSample*> Grounds;
    static thread_local std::vector<const FWheelKinematics*> Motions;
    static thread_local std::vector<FWheelState*> States;
    static thread_local std::vector<double> Loads;
    const size_t Count = Items.size() * WheelCount;
    Params.resize(Count), Grounds.resize(Count), Motions.resize(Count), States.resize(Count), Loads.resize(Count);
    for (size_t V = 0; V < Items.size(); ++V)
        for (int I = 0; I < WheelCount; ++I)
        {
            const size_t W = V * WheelCount + I;
            Params[W] = &Items[V].Wheels->Params[I];
            Grounds[W] = Items[V].Input->Ground[I];
            Motions[W] = &Items[V].Input->Motion[I];
            States[W] = &Items[V].Wheels->States[I];
        }
    WheelLoadBisectionBatch(Params, Grounds, Motions, States, Loads);
    // A batch of a few vehicles (the fleet's blocks of 16) is still in the cache from their BeginStep; a long one is
    // not, and fetches the next vehicle's wheels and output while this one steps (a hint: the bits do not change).
    const bool bPrefetch = Items.size() > 32;
    for (size_t V = 0; V < Items.size(); ++V)
    {
        const FWheelBatchItem& B = Items[V];
        if (bPrefetch && V + 1 < Items.size())
        {
            PrefetchBytes(Items[V + 1].Wheels, sizeof(FVehicleWheels));
            PrefetchBytes(Items[V + 1].Output, sizeof(FWheelStepOutput));
        }
        for (int I = 0; I < WheelCount; ++I)
            PrepareWheelWithLoad(B.Wheels->Params[I], *B.Input->Ground[I], B.Input->Motion[I], B.Wheels->States[I],
                                 B.Input->DtS, Loads[V * WheelCount + I], B.Output->Prepared[I]);
        FinishStep(*B.Vehicle, *B.Wheels, *B.Input, *B.Output);
    }
}
} // namespace Acres
