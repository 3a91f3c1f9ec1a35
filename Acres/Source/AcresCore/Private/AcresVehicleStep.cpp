#include "AcresVehicleStep.h"

#include <cmath>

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

void StepWheels(const FVehicleParameters& Vehicle, FVehicleWheels& Wheels, const FWheelStepInput& In,
                FWheelStepOutput& Out)
{
    for (int I = 0; I < WheelCount; ++I)
        Out.Prepared[I] = PrepareWheel(Wheels.Params[I], In.Ground[I], In.Motion[I], Wheels.States[I], In.DtS);
    if (In.bPrescribedSpeeds)
        for (int I = 0; I < WheelCount; ++I)
            Wheels.States[I].SpeedRadS = In.PrescribedSpeedRadS[I];
    else if (Vehicle.Driveline.Kind == EDrivelineKind::Cvt)
        SolveUtvDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS);
    else
        SolveDriveline(Vehicle.Driveline, In.Controls, Out.Prepared, Wheels.States, Wheels.Driveline, In.DtS);
    SettleWheels(Out.Prepared, Wheels.States, Out.Forces, In.DtS);
}
} // namespace Acres
