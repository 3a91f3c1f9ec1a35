#include "AcresEngineAdapter.h"

#include "AcresSimModel.h"

#include <algorithm>
#include <cmath>

namespace Acres
{
FVehicleMassProperties VehicleMassProperties(const FVehicleParameters& Vp)
{
    FVehicleMassProperties P;
    P.MassKg = Vp.MassKg;
    P.CentreOfMassM = {-Vp.CgBehindFrontAxleM, 0.0, Vp.CgHeightM};
    // Roll: this project's estimate (the configs give none), a uniform box as wide as the mean track and twice the
    // CG height tall: m (T^2 + (2 h_cg)^2) / 12 (Docs/Engine.md, "Mass properties").
    const double Track = 0.5 * (Vp.Front.TrackM + Vp.Rear.TrackM), Tall = 2.0 * Vp.CgHeightM;
    P.RollInertiaKgM2 = Vp.MassKg * (Track * Track + Tall * Tall) / 12.0;
    P.PitchInertiaKgM2 = Vp.PitchInertiaKgM2;
    // Yaw: a box of the wheelbase by the rear track, times 1.6 for the mass beyond the axles (the headless host's).
    P.YawInertiaKgM2 = Vp.MassKg * (Vp.WheelbaseM * Vp.WheelbaseM + Vp.Rear.TrackM * Vp.Rear.TrackM) / 12.0 * 1.6;
    return P;
}

void EulerFromRotation(const double M[3][3], double& YawRad, double& PitchRad, double& RollRad)
{
    // R_z(y) R_y(p) R_x(r): M[2][0] = -sin p, M[2][1] = cos p sin r, M[2][2] = cos p cos r, M[1][0] = sin y cos p,
    // M[0][0] = cos y cos p (a vehicle never stands on its nose: |p| < 90 deg).
    PitchRad = std::asin(std::clamp(-M[2][0], -1.0, 1.0));
    RollRad = std::atan2(M[2][1], M[2][2]);
    YawRad = std::atan2(M[1][0], M[0][0]);
}

std::array<double, WheelCount> TraceWheelGround(const FVehicleParameters& Vp, const FEngineBodyPose& Pose,
                                                const IAcresEngineGround& Ground, double AboveM, double BelowM)
{
    const double Cy = std::cos(Pose.YawRad), Sy = std::sin(Pose.YawRad);
    const double Top = Pose.CentreOfMassM.Z + AboveM, Bottom = Pose.CentreOfMassM.Z - BelowM;
    std::array<double, WheelCount> Z{};
    for (int I = 0; I < WheelCount; ++I)
    {
        const double Xi = Vp.WheelForwardOfCgM(I), Yi = Vp.WheelLeftOfCgM(I);
        const double X = Pose.CentreOfMassM.X + Xi * Cy - Yi * Sy, Y = Pose.CentreOfMassM.Y + Xi * Sy + Yi * Cy;
        Z[I] = Ground.TraceDownZM(X, Y, Top, Bottom).value_or(Bottom);
    }
    return Z;
}

namespace
{
FCoreVector AdapterCross(const FCoreVector& A, const FCoreVector& B)
{
    return {A.Y * B.Z - A.Z * B.Y, A.Z * B.X - A.X * B.Z, A.X * B.Y - A.Y * B.X};
}
} // namespace

FEngineStepResult StepEngineVehicle(FAcresVehicleRuntime& Runtime, IAcresEngineBody& Body,
                                    const std::array<double, WheelCount>& GroundZM, FVehicleStepCommand Command)
{
    const FVehicleParameters& Vp = Runtime.VehicleConfig().Vehicle;
    const FEngineBodyPose Pose = Body.ReadPose();
    FEngineStepResult R;
    R.State = BodyStateFromWorld(Vp, Pose.CentreOfMassM, Pose.YawRad, Pose.PitchRad, Pose.RollRad, Pose.VelocityMS,
                                 Pose.AngularVelocityRadS, GroundZM);
    // Gravity along the chassis x axis, x_body = (cos p cos y, cos p sin y, -sin p): m g sin p (+ nose down pulls
    // forward). The engine applies gravity; the standstill hold must know it to cancel it.
    Command.ExternalForwardN += Vp.MassKg * GravityMS2 * std::sin(Pose.PitchRad);
    Runtime.StepVehicle(R.State, Command);
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWorldForce F = Runtime.WorldForce(I);
        const FCoreVector Arm{F.PointM.X - Pose.CentreOfMassM.X, F.PointM.Y - Pose.CentreOfMassM.Y,
                              F.PointM.Z - Pose.CentreOfMassM.Z};
        const FCoreVector Torque = AdapterCross(Arm, F.ForceN);
        Body.AddForceAtCentreOfMass(F.ForceN);
        Body.AddTorque(Torque);
        R.ForceN = {R.ForceN.X + F.ForceN.X, R.ForceN.Y + F.ForceN.Y, R.ForceN.Z + F.ForceN.Z};
        R.TorqueNm = {R.TorqueNm.X + Torque.X, R.TorqueNm.Y + Torque.Y, R.TorqueNm.Z + Torque.Z};
    }
    // Braked and held below the hold speed: the core says the body is at rest.
    bool bOnGround = false;
    for (int I = 0; I < WheelCount; ++I)
        bOnGround = bOnGround || Runtime.StepOutput().Prepared[I].bContact;
    if (bOnGround && Runtime.AtRest(R.State.VelocityMS.X, R.State.VelocityMS.Y))
    {
        Body.ZeroVelocity();
        R.bAtRest = true;
    }
    return R;
}
} // namespace Acres
