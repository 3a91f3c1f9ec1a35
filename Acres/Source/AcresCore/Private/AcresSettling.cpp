// AcresSettling.cpp: the wheels after the driveline solve: their forces, shear displacement and slip lag at the
// solved speeds (SettleWheels), and the standstill hold of braked wheels. See AcresVehicleModel.h.
#include "AcresVehicleModel.h"
#include "AcresVehicleModelFast.h"

#include "AcresSimModel.h"

#include <bit>
#include <cmath>
#include <cstdint>

namespace Acres
{
namespace
{
void Settle(std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
            const FSolvedShear* Solved, std::span<FWheelForces, WheelCount> Forces, double DtS)
{
    for (int I = 0; I < WheelCount; ++I)
    {
        const FPreparedWheel& W = Wheels[I];
        FWheelState& S = States[I];
        FWheelForces& F = Forces[I];
        F = FWheelForces{};
        const double Tread = S.SpeedRadS * W.RadiusM;
        F.SlipValue = Slip(Tread, W.VxMS);
        if (!W.bContact)
        {
            S.ShearDisplacementM = 0.0; // no contact, no shear
            continue;
        }
        double J = 0.0;
        const FSolvedShear::FWheel* Trial = Solved ? &Solved->Wheels[I] : nullptr;
        if (Trial && Trial->bKnown && std::bit_cast<uint64_t>(Trial->SpeedRadS) == std::bit_cast<uint64_t>(S.SpeedRadS))
            F.ShearForceN = Trial->ForceN, J = Trial->ShearDisplacementM; // the solve's last trial, at this speed
        else
            F.ShearForceN = ShearForceAtSpeed(W, S, S.SpeedRadS, DtS, &J);
        F.SlipT = W.bSteadySlip ? F.SlipValue : J / W.RelaxationLengthM;
        F.EffectiveResistanceN = EffectiveResistance(W.ResistanceN, W.VxMS, W.StaticLoadN, DtS);
        F.LongitudinalForceN = F.ShearForceN - F.EffectiveResistanceN;
        F.LateralForceN = W.LateralForceN;
        F.RollingTorqueNm = W.RollingTorqueNm() * SaturatingTanh(Tread / 0.1);
        F.DriveTorqueNm = W.RadiusM * F.ShearForceN + F.RollingTorqueNm;
        S.ShearDisplacementM = J;
        S.SlipLag = LagSlip(S.SlipLag, F.SlipValue, W.ContactLengthM, W.VxMS, DtS);
    }
}
} // namespace

void SettleWheels(std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                  std::span<FWheelForces, WheelCount> Forces, double DtS)
{
    Settle(Wheels, States, nullptr, Forces, DtS);
}

void SettleWheels(std::span<const FPreparedWheel, WheelCount> Wheels, std::span<FWheelState, WheelCount> States,
                  const FSolvedShear& Solved, std::span<FWheelForces, WheelCount> Forces, double DtS)
{
    Settle(Wheels, States, &Solved, Forces, DtS);
}

FStandstillHold StandstillHold(std::span<const FPreparedWheel, WheelCount> Wheels,
                               std::span<const FWheelState, WheelCount> States, double ChassisSpeedMS,
                               double ExternalForceN, double MassKg, double DtS)
{
    FStandstillHold H;
    if (!(std::abs(ChassisSpeedMS) < StandstillHoldSpeedMS))
        return H;
    double LoadSum = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        if (!Wheels[I].bContact)
            continue;
        if (States[I].SpeedRadS != 0.0)
            return H; // a wheel turns: not held by the brakes
        LoadSum += Wheels[I].LoadN;
    }
    if (!(LoadSum > 0.0))
        return H;
    const double Required = -(ExternalForceN + MassKg * ChassisSpeedMS / DtS);
    for (int I = 0; I < WheelCount; ++I)
    {
        if (!Wheels[I].bContact)
            continue;
        const double Share = Required * Wheels[I].LoadN / LoadSum;
        if (std::abs(Share) > Wheels[I].LimitN)
            return FStandstillHold{}; // the brakes hold the wheels but the tyres slide
        H.LongitudinalForceN[I] = Share;
    }
    H.bHeld = true;
    return H;
}
} // namespace Acres
