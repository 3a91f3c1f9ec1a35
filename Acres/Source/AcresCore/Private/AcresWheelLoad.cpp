// AcresWheelLoad.cpp: the load and sinkage of a wheel solved together (WheelLoadBisection) and the prepared wheel at
// that load: contact, lateral force, friction circle (PrepareWheel). See AcresVehicleModel.h.
#include "AcresVehicleModel.h"
#include "AcresVehicleModelFast.h"
#include "AcresVehicleModelInternal.h"

#include "AcresSimModel.h"
#include "AcresSoilModel.h"

#include <algorithm>
#include <cmath>

namespace Acres
{
double WheelDepthAtLoad(const FGroundSample& Ground, const FTyreParams& Tyre, double LoadN, double SlipLag)
{
    switch (Ground.Model)
    {
    case EGroundModel::SoilLibrary:
        return std::max(Ground.RutDepthM,
                        TyreSinkage(Ground.Soil, Tyre, LoadN, SlipLag, Ground.MaxSinkageM).SlipSinkageM);
    case EGroundModel::LegacySoil:
        if (!Ground.Legacy || !(LoadN > 0.0))
            return Ground.RutDepthM;
        return std::max(Ground.RutDepthM,
                        SoilContact(*Ground.Legacy, Ground.Theta, LoadN, Tyre.RadiusM, Tyre.WidthM, Ground.RutDepthM,
                                    Ground.MaxSinkageM)
                            .SinkageM);
    case EGroundModel::Hard: break;
    }
    return 0.0;
}

double WheelLoadBisection(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                          double SlipLag)
{
    // The residual of the load: what the suspension gives at the compression less the wheel depth z_w(N), minus N.
    auto Residual = [&](double N) {
        const double Depth = WheelDepthAtLoad(Ground, Wheel.Tyre, N, SlipLag);
        return SuspensionLoad(Wheel.Suspension, Motion.CompressionM - Depth, Motion.CompressionRateMS) - N;
    };
    if (!(Residual(0.0) > 0.0))
        return 0.0; // the spring is not compressed at zero load: off the ground
    double Lo = 0.0, Hi = PrepareLoadRange * Wheel.StaticLoadN;
    for (int I = 0; I < PrepareBisectionSteps; ++I)
    {
        const double Mid = 0.5 * (Lo + Hi);
        (Residual(Mid) > 0.0 ? Lo : Hi) = Mid;
    }
    return 0.5 * (Lo + Hi);
}

FPreparedWheel PrepareWheel(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                            FWheelState& State, double DtS)
{
    // Load and sinkage together: bisection of 0 .. 6 N_0 in 18 steps for SuspensionLoad(c - z_w(N)) = N.
    const double N = WheelLoadBisection(Wheel, Ground, Motion, State.SlipLag);
    return PrepareWheelWithLoad(Wheel, Ground, Motion, State, DtS, N);
}

namespace
{
// PrepareWheelWithLoad into a prepared wheel that holds its defaults.
void FillPreparedWheel(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                       FWheelState& State, double DtS, double N, const FTyreSinkage& Sinkage, FPreparedWheel& P)
{
    P.Model = Ground.Model;
    P.RadiusM = Wheel.Tyre.RadiusM;
    P.StaticLoadN = Wheel.StaticLoadN;
    P.InertiaKgM2 = Wheel.InertiaKgM2;
    P.VxMS = Motion.VxMS;
    P.SlipStiffness = Wheel.HardSlipStiffness;
    P.Law = Ground.Model == EGroundModel::Hard ? EContactLaw::Hard : EContactLaw::Soil;
    P.bSteadySlip = Ground.bSteadySlip || Ground.Model == EGroundModel::LegacySoil;

    if (!(N > 0.0))
    {
        State.LateralForceN = 0.0;
        return; // off the ground
    }
    P.bContact = true;
    P.LoadN = N;
    const FTyreDeflection Hard = TyreDeflection(Wheel.Tyre, N);
    P.HardDeflectionM = Hard.DeflectionM;

    switch (Ground.Model)
    {
    case EGroundModel::SoilLibrary:
    {
        // TyreOnSoil at the sinkage of this load (TyreSinkage, or FlexibleTyreSinkage where the mode is known).
        TyreContactAtSinkage(Ground.Soil, Wheel.Tyre, N, Ground.RutDepthM, Sinkage, P.Contact);
        P.WheelDepthM = P.Contact.WheelDepthM;
        P.GripForceN = P.Contact.ShearCapacityN;
        P.ResistanceN = P.Contact.ResistanceN();
        P.RollingCoefficient = Hard.RollingCoefficient; // k_h delta_h / max(0.05, b a_r), or 0.01 at p_i = 0
        P.ContactLengthM = P.Contact.ContactLengthM;
        P.RelaxationLengthM = P.Contact.RelaxationLengthM;
        P.ShearModulusM = P.Contact.ShearModulusM;
        break;
    }
    case EGroundModel::LegacySoil:
        if (Ground.Legacy)
        {
            P.Legacy = SoilContact(*Ground.Legacy, Ground.Theta, N, Wheel.Tyre.RadiusM, Wheel.Tyre.WidthM, Ground.RutDepthM,
                                   Ground.MaxSinkageM);
            P.WheelDepthM = std::max(Ground.RutDepthM, P.Legacy.SinkageM);
            P.GripForceN = P.Legacy.ShearCapacityN;
            P.RollingCoefficient = P.Legacy.RollingCoefficient; // the soil resistance is in f (legacy)
            P.ContactLengthM = P.Legacy.ContactLengthM;
            P.RelaxationLengthM = RelaxationLengthOf(P.Legacy.ContactLengthM);
            P.ShearModulusM = Ground.Legacy->JanosiKM;
        }
        break;
    case EGroundModel::Hard:
        P.GripForceN = Ground.Friction * N;
        P.RollingCoefficient = Ground.Rolling;
        P.ContactLengthM = std::max(0.05, Hard.ContactLengthM);
        P.RelaxationLengthM = RelaxationLengthOf(P.ContactLengthM);
        break;
    }

    // Lateral force: target, relaxation over L_r, then the friction circle with lateral priority.
    const double Alpha = SlipAngle(Motion.VyMS, Motion.VxMS);
    const double Target = ContactLaws::LateralForceTarget(Wheel.CorneringStiffnessPerLoad, N, Alpha, P.GripForceN);
    const double Relaxed =
        ContactLaws::RelaxLateralForce(State.LateralForceN, Target, Motion.VxMS, Wheel.LateralRelaxationM, DtS);
    State.LateralForceN = std::clamp(Relaxed, -P.GripForceN, P.GripForceN);
    P.LateralForceN = State.LateralForceN;
    P.LimitN = ContactLaws::FrictionCircleLimit(P.GripForceN, P.LateralForceN);
    P.WaterDragN = ContactLaws::WaterDrag({Motion.VxMS, Motion.VyMS}, Wheel.Tyre.WidthM, Wheel.Tyre.RadiusM,
                                          Ground.WaterDepthM, Wheel.WaterDragCd);
}
} // namespace

FPreparedWheel PrepareWheelWithLoad(const FWheelParams& Wheel, const FGroundSample& Ground,
                                    const FWheelKinematics& Motion, FWheelState& State, double DtS, double N)
{
    FPreparedWheel P;
    const FTyreSinkage Sinkage = Ground.Model == EGroundModel::SoilLibrary && N > 0.0
                                     ? TyreSinkage(Ground.Soil, Wheel.Tyre, N, State.SlipLag, Ground.MaxSinkageM)
                                     : FTyreSinkage{};
    FillPreparedWheel(Wheel, Ground, Motion, State, DtS, N, Sinkage, P);
    return P;
}

void PrepareWheelAtSinkage(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                           FWheelState& State, double DtS, double N, const FTyreSinkage& Sinkage, FPreparedWheel& P)
{
    P = FPreparedWheel{};
    FillPreparedWheel(Wheel, Ground, Motion, State, DtS, N, Sinkage, P);
}

FPreparedWheel PrepareUtvWheel(const FWheelParams& Wheel, const FGroundSample& Ground, const FWheelKinematics& Motion,
                               FWheelState& State, double DtS)
{
    return PrepareWheel(Wheel, Ground, Motion, State, DtS);
}
} // namespace Acres
