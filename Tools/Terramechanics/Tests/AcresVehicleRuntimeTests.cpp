// Tests of the vehicle runtime (AcresVehicleRuntime.h): the kinematics of a moving, yawing, pitching and rolling body
// at each wheel, the force application points and the resultant, the rut pressing, the standstill hold, the water
// drag on a steered wheel (issue 17), the farm's water step.
#include "AcresVehicleFleet.h"
#include "AcresVehicleRuntime.h"
#include "DriveHost.h"
#include "FixedGround.h"
#include "TestSupport.h"

#include <array>
#include <cmath>
#include <memory>
#include <vector>
#include <gtest/gtest.h>

using namespace Acres;

namespace
{
const FVehicleConfig& Tractor() { return Acres::Tests::ShippedTractor(); }

using Acres::Tests::FFixedGround;
using Acres::Tests::HardGround;
using Acres::Tests::SoilGround;

FVehicleBodyState Moving(double ForwardMS, double LeftMS, double YawRateRadS)
{
    FVehicleBodyState B;
    B.XM = 10.0, B.YM = -4.0, B.YawRad = 0.7;
    B.VelocityMS = {ForwardMS, LeftMS, 0.0};
    B.AngularVelocityRadS = {0.0, 0.0, YawRateRadS};
    return B;
}

// The wheel-frame velocity (v_x along the wheel, v_y to its right) in the world frame.
FPoint2 WheelVelocityInWorld(const FWheelKinematics& K, double HeadingRad)
{
    const double Left = -K.VyMS;
    return {K.VxMS * std::cos(HeadingRad) - Left * std::sin(HeadingRad),
            K.VxMS * std::sin(HeadingRad) + Left * std::cos(HeadingRad)};
}
} // namespace

TEST(VehicleRuntime, ContactVelocitiesOfAYawingBodyAreThoseOfItsContactPoints)
{
    // Invariant: each wheel's v_x, v_y (wheel frame, steered fronts) turned into the world frame is the velocity of
    // the wheel's contact point, d/dt of the contact points the runtime reports, by a central difference of the pose
    // moved along its own velocity and yaw rate (error O(dt^2) ~ 1e-12 m/s at dt = 1e-6 s).
    FFixedGround Ground = HardGround();
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    const FVehicleBodyState Body = Moving(3.0, 0.4, 0.35);
    FVehicleStepCommand Command;
    Command.SteerRad = 0.25;
    Runtime.Begin(Body, Command);
    const auto Motion = Runtime.StepInput().Motion;
    const auto Moved = [&](double Dt) {
        FVehicleBodyState B = Body;
        const double Yaw = B.YawRad + 0.5 * Dt * B.AngularVelocityRadS.Z; // the midpoint heading of the move
        B.XM += Dt * (B.VelocityMS.X * std::cos(Yaw) - B.VelocityMS.Y * std::sin(Yaw));
        B.YM += Dt * (B.VelocityMS.X * std::sin(Yaw) + B.VelocityMS.Y * std::cos(Yaw));
        B.YawRad += Dt * B.AngularVelocityRadS.Z;
        FAcresVehicleRuntime R(Tractor(), Ground);
        R.Begin(B, Command);
        std::array<FPoint2, WheelCount> Points;
        for (int I = 0; I < WheelCount; ++I)
            Points[I] = R.ContactPoint(I);
        return Points;
    };
    const double H = 1e-6;
    const auto Ahead = Moved(H), Behind = Moved(-H);
    for (int I = 0; I < WheelCount; ++I)
    {
        const double Heading = Body.YawRad + (IsFrontWheel(I) ? Command.SteerRad : 0.0);
        const FPoint2 V = WheelVelocityInWorld(Motion[I], Heading);
        EXPECT_NEAR(V.X, (Ahead[I].X - Behind[I].X) / (2 * H), 1e-6) << I;
        EXPECT_NEAR(V.Y, (Ahead[I].Y - Behind[I].Y) / (2 * H), 1e-6) << I;
    }
    // The yaw rate alone: each contact moves at |r| |x_i, y_i| (about 4 m/s here), perpendicular to its arm.
    FAcresVehicleRuntime Spinning(Tractor(), Ground);
    Spinning.Begin(Moving(0.0, 0.0, 2.0), FVehicleStepCommand{});
    const FVehicleParameters& Vp = Tractor().Vehicle;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWheelKinematics& K = Spinning.StepInput().Motion[I];
        EXPECT_NEAR(std::hypot(K.VxMS, K.VyMS), 2.0 * std::hypot(Vp.WheelForwardOfCgM(I), Vp.WheelLeftOfCgM(I)), 1e-12);
        // In the body frame (no steering) v = (-r y_i, r x_i): v_x = -2 y_i, v_y (right) = -2 x_i.
        EXPECT_DOUBLE_EQ(K.VxMS, -2.0 * Vp.WheelLeftOfCgM(I)) << I;
        EXPECT_DOUBLE_EQ(K.VyMS, -2.0 * Vp.WheelForwardOfCgM(I)) << I;
    }
}

TEST(VehicleRuntime, PitchRollHeaveAndGroundRiseMoveTheSprings)
{
    // The compression of each spring: static - heave + x_i sin(pitch) - y_i sin(roll) + rise (pitch + nose down, roll
    // + left side up), and its rate from the mount's vertical velocity w + p y_i - q x_i.
    FFixedGround Ground = HardGround();
    FAcresVehicleRuntime Level(Tractor(), Ground), Tilted(Tractor(), Ground);
    Level.Begin(FVehicleBodyState{}, FVehicleStepCommand{});
    FVehicleBodyState B;
    B.HeaveM = 0.01, B.PitchRad = 0.02, B.RollRad = -0.03;
    B.VelocityMS = {0.0, 0.0, 0.1};
    B.AngularVelocityRadS = {0.2, -0.1, 0.0};
    B.GroundRiseM = {0.0, 0.005, 0.0, 0.0};
    Tilted.Begin(B, FVehicleStepCommand{});
    const FVehicleParameters& Vp = Tractor().Vehicle;
    for (int I = 0; I < WheelCount; ++I)
    {
        const double Xi = Vp.WheelForwardOfCgM(I), Yi = Vp.WheelLeftOfCgM(I);
        const double Expected = -0.01 + Xi * std::sin(0.02) - Yi * std::sin(-0.03) + B.GroundRiseM[I];
        EXPECT_NEAR(Tilted.StepInput().Motion[I].CompressionM - Level.StepInput().Motion[I].CompressionM, Expected,
                    1e-15)
            << I;
        const double Up = 0.1 + 0.2 * Yi * std::cos(-0.03) - (-0.1) * Xi * std::cos(0.02);
        EXPECT_NEAR(Tilted.StepInput().Motion[I].CompressionRateMS, -Up, 1e-15) << I;
    }
    EXPECT_GT(Level.StepInput().Motion[FL].CompressionM, 0.0); // at rest: the static compression N_0 / k
    EXPECT_DOUBLE_EQ(Level.StepInput().Motion[FL].CompressionM, StaticCompressionM(Level.Wheels().Params[FL]));
}

TEST(VehicleRuntime, ForcesActAtTheContactsAndTheResultantIsTheirSum)
{
    // Each wheel's force acts at (x_i, y_i, -(h_cg + heave + z_w)) from the centre of gravity; the resultant is the
    // sum of the forces and of r x F, computed here by the cross product; the world frame turns both by the pose.
    FFixedGround Ground = SoilGround();
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    FVehicleBodyState Body = Moving(2.0, 0.1, 0.2);
    Body.HeaveM = -0.004;
    Body.ZM = Tractor().Vehicle.CgHeightM + Body.HeaveM;
    FVehicleStepCommand Command;
    Command.SteerRad = -0.3;
    Command.Controls.Gear = 3;
    Command.Controls.Throttle = 0.7;
    for (int K = 0; K < 30; ++K)
        Runtime.StepVehicle(Body, Command);
    const FVehicleParameters& Vp = Tractor().Vehicle;
    FCoreVector Force, Moment;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWheelAppliedForce& A = Runtime.AppliedForce(I);
        const FPreparedWheel& P = Runtime.StepOutput().Prepared[I];
        ASSERT_TRUE(P.bContact);
        EXPECT_DOUBLE_EQ(A.PointM.X, Vp.WheelForwardOfCgM(I));
        EXPECT_DOUBLE_EQ(A.PointM.Y, Vp.WheelLeftOfCgM(I));
        EXPECT_NEAR(A.PointM.Z, -(Vp.CgHeightM + Body.HeaveM + P.WheelDepthM), 1e-15);
        EXPECT_GT(P.WheelDepthM, 0.001); // on soil: the point lies below the ground surface
        EXPECT_DOUBLE_EQ(A.ForceN.Z, P.LoadN);
        // The tyre force turned by the steering angle: its length is that of (F_x, F_y) of the wheel.
        const FWheelForces& Tyre = Runtime.StepOutput().Forces[I];
        EXPECT_NEAR(std::hypot(A.ForceN.X, A.ForceN.Y), std::hypot(Tyre.LongitudinalForceN, Tyre.LateralForceN), 1e-9);
        const FCoreVector R = A.PointM, F = A.ForceN;
        Force.X += F.X, Force.Y += F.Y, Force.Z += F.Z;
        Moment.X += R.Y * F.Z - R.Z * F.Y, Moment.Y += R.Z * F.X - R.X * F.Z, Moment.Z += R.X * F.Y - R.Y * F.X;
        // World frame at yaw 0.7 (no pitch, no roll): turned about z, the point from the centre of gravity.
        const FWorldForce Wf = Runtime.WorldForce(I);
        const double C = std::cos(Body.YawRad), S = std::sin(Body.YawRad);
        EXPECT_NEAR(Wf.ForceN.X, F.X * C - F.Y * S, 1e-9);
        EXPECT_NEAR(Wf.ForceN.Y, F.X * S + F.Y * C, 1e-9);
        EXPECT_NEAR(Wf.ForceN.Z, F.Z, 1e-9);
        EXPECT_NEAR(Wf.PointM.X, Body.XM + R.X * C - R.Y * S, 1e-12);
        EXPECT_NEAR(Wf.PointM.Y, Body.YM + R.X * S + R.Y * C, 1e-12);
        EXPECT_NEAR(Wf.PointM.Z, Body.ZM + R.Z, 1e-12);
        // The contact's plan position is the arm turned by the yaw.
        EXPECT_NEAR(Runtime.ContactPoint(I).X, Wf.PointM.X, 1e-12);
        EXPECT_NEAR(Runtime.ContactPoint(I).Y, Wf.PointM.Y, 1e-12);
    }
    const FBodyResultant& Sum = Runtime.Resultant();
    for (auto [A, B] : {std::pair{Sum.ForceN.X, Force.X}, {Sum.ForceN.Y, Force.Y}, {Sum.ForceN.Z, Force.Z},
                        {Sum.MomentNm.X, Moment.X}, {Sum.MomentNm.Y, Moment.Y}, {Sum.MomentNm.Z, Moment.Z}})
        EXPECT_NEAR(A, B, 1e-9 * (1.0 + std::abs(B)));
    // The body is held at its heave while the tyres sink for 30 steps, so the springs carry less than the weight;
    // every wheel still carries a load.
    for (int I = 0; I < WheelCount; ++I)
        EXPECT_GT(Runtime.AppliedForce(I).ForceN.Z, 0.0) << I;
}

TEST(VehicleRuntime, PitchedAndRolledWorldForcesKeepTheirLength)
{
    // The world frame of a pitched and rolled body: the rotation keeps each force's length and its arm's length.
    FFixedGround Ground = HardGround();
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    FVehicleBodyState Body = Moving(1.0, 0.0, 0.0);
    Body.PitchRad = 0.1, Body.RollRad = -0.2;
    Runtime.StepVehicle(Body, FVehicleStepCommand{});
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWorldForce W = Runtime.WorldForce(I);
        const FWheelAppliedForce& A = Runtime.AppliedForce(I);
        EXPECT_NEAR(std::hypot(W.ForceN.X, W.ForceN.Y, W.ForceN.Z), std::hypot(A.ForceN.X, A.ForceN.Y, A.ForceN.Z),
                    1e-9);
        EXPECT_NEAR(std::hypot(W.PointM.X - Body.XM, W.PointM.Y - Body.YM, W.PointM.Z - Body.ZM),
                    std::hypot(A.PointM.X, A.PointM.Y, A.PointM.Z), 1e-12);
    }
    // Nose down (pitch > 0): the front contacts lie lower in the world than the rear ones.
    EXPECT_LT(Runtime.WorldForce(FL).PointM.Z, Runtime.WorldForce(RL).PointM.Z);
}

TEST(VehicleRuntime, RutsArePressedIntoTheVehiclesOwnMapOnSoilOnly)
{
    // Driving at 1 m/s on loam: each wheel presses RutShare of its depth z_w under its contact (spec, "Ruts");
    // on a hard surface, and where the ground does not read ruts (keys 1 to 6), nothing is pressed.
    const auto Drive = [](FFixedGround& Ground, FAcresVehicleRuntime& Runtime) {
        FVehicleBodyState Body;
        Body.VelocityMS = {1.0, 0.0, 0.0};
        FVehicleStepCommand Command;
        for (int K = 0; K < 240; ++K)
        {
            Body.XM = K * Command.DtS;
            Runtime.StepVehicle(Body, Command);
        }
        (void)Ground;
    };
    FFixedGround Soil = SoilGround();
    FAcresVehicleRuntime OnSoil(Tractor(), Soil);
    Drive(Soil, OnSoil);
    ASSERT_GT(OnSoil.OwnRuts().ChunkCount(), 0u);
    for (int I : {FL, FR})
    {
        const double Depth = OnSoil.StepOutput().Prepared[I].WheelDepthM;
        EXPECT_GT(Depth, 0.002);
        // Behind the contact, where the flat part has passed: the rut of this wheel.
        const FPoint2 C = OnSoil.ContactPoint(I);
        EXPECT_NEAR(OnSoil.OwnRuts().DepthAt(C.X - 0.5, C.Y), RutShare * Depth, 2e-4) << I;
        EXPECT_DOUBLE_EQ(OnSoil.OwnRuts().DepthAt(C.X - 0.5, C.Y + 1.0), 0.0) << I; // beside the tyre (0.6 m wide)
    }
    OnSoil.ResetOwnRuts();
    EXPECT_EQ(OnSoil.OwnRuts().ChunkCount(), 0u);

    FFixedGround Hard = HardGround();
    Hard.bReadsRuts = true;
    FAcresVehicleRuntime OnHard(Tractor(), Hard);
    Drive(Hard, OnHard);
    EXPECT_EQ(OnHard.OwnRuts().ChunkCount(), 0u);
    FFixedGround Key = SoilGround();
    Key.bReadsRuts = false;
    FAcresVehicleRuntime OnKey(Tractor(), Key);
    Drive(Key, OnKey);
    EXPECT_EQ(OnKey.OwnRuts().ChunkCount(), 0u);
    EXPECT_EQ(Key.Calls, 240 * WheelCount); // the source gave every wheel's ground in every step
}

TEST(VehicleRuntime, StandstillHoldCancelsTheExternalForce)
{
    // A braked vehicle at rest with a pull of 8 kN at the hitch and 0.02 m/s of creep: the tyres along the chassis
    // give -(F_ext + m v / dt), shared by load (AcresVehicleModel.h, StandstillHold), and the contacts do not slide.
    FFixedGround Ground = SoilGround();
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    FVehicleStepCommand Command;
    Command.Controls.Brake = 1.0;
    FVehicleBodyState Body;
    for (int K = 0; K < 240; ++K) // settle on the springs, held
        Runtime.StepVehicle(Body, Command);
    Body.VelocityMS.X = 0.02;
    Command.ExternalForwardN = -8000.0;
    const double Before = Runtime.Wheels().States[RL].ShearDisplacementM;
    Runtime.StepVehicle(Body, Command);
    ASSERT_TRUE(Runtime.WasHeldLastStep());
    EXPECT_TRUE(Runtime.WheelsHeldByBrakes());
    const double Mass = Tractor().Vehicle.MassKg;
    const double Required = 8000.0 - Mass * 0.02 / Command.DtS;
    EXPECT_NEAR(Runtime.Resultant().ForceN.X, Required, 1e-6 * std::abs(Required));
    double LoadSum = 0.0;
    for (const FPreparedWheel& P : Runtime.StepOutput().Prepared)
        LoadSum += P.LoadN;
    for (int I = 0; I < WheelCount; ++I)
        EXPECT_NEAR(Runtime.AppliedForce(I).ForceN.X, Required * Runtime.StepOutput().Prepared[I].LoadN / LoadSum,
                    1e-6)
            << I;
    EXPECT_EQ(Runtime.Wheels().States[RL].ShearDisplacementM, Before);
    // Too fast to hold (0.2 m/s): the spec's forces act.
    Body.VelocityMS.X = 0.2;
    Runtime.StepVehicle(Body, Command);
    EXPECT_FALSE(Runtime.WasHeldLastStep());
    // Without the brake: no hold.
    Body.VelocityMS.X = 0.0;
    Command.Controls.Brake = 0.0;
    Runtime.StepVehicle(Body, Command);
    EXPECT_FALSE(Runtime.WasHeldLastStep());
    EXPECT_FALSE(Runtime.WheelsHeldByBrakes());
}

TEST(VehicleRuntime, WaterDragOnASteeredWheelIsTheWholeVector)
{
    // Issue 17, defect 2. Spec, "Standing Water": F_w = -1/2 rho_w C_d A_w |v_h| v_h on each wheel, with v_h the
    // velocity of the wheel's contact. A vehicle driving straight at 2 m/s through 0.3 m of water with its fronts
    // steered 0.4 rad: in the body frame the drag on every wheel lies along -x, A_w = b min(2 r, h_w), whatever the
    // steering. The old host and stand added the wheel-frame F_w,x along the body x: cos(0.4) = 0.92 of it on the
    // fronts, and neither the lateral part nor a moment.
    FFixedGround Ground = HardGround(0.3);
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    FVehicleStepCommand Command;
    Command.SteerRad = 0.4;
    Runtime.StepVehicle(Moving(2.0, 0.0, 0.0), Command);
    double DragY = 0.0, DragMz = 0.0;
    const FVehicleParameters& Vp = Tractor().Vehicle;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWheelParams& W = Runtime.Wheels().Params[I];
        const double Area = W.Tyre.WidthM * std::min(2.0 * W.Tyre.RadiusM, 0.3);
        const double Expected = -0.5 * WaterDensityKgM3 * W.WaterDragCd * Area * 2.0 * 2.0;
        EXPECT_NEAR(Runtime.AppliedForce(I).WaterDragN.X, Expected, 1e-9 * std::abs(Expected)) << I;
        EXPECT_NEAR(Runtime.AppliedForce(I).WaterDragN.Y, 0.0, 1e-9 * std::abs(Expected)) << I;
        EXPECT_LT(Expected, -100.0); // a real force: some 500 N per wheel
        // It reaches the wheel's force: the applied force is the tyre force turned by the steering plus the drag.
        const double Steer = I == FL || I == FR ? 0.4 : 0.0;
        const FWheelForces& Tyre = Runtime.StepOutput().Forces[I];
        const double Long = Tyre.LongitudinalForceN, Lat = Tyre.LateralForceN;
        const double TyreX = Long * std::cos(Steer) + Lat * std::sin(Steer);
        EXPECT_NEAR(Runtime.AppliedForce(I).ForceN.X, TyreX + Expected, 1e-9 * std::abs(Expected)) << I;
        DragY += Runtime.AppliedForce(I).WaterDragN.Y;
        DragMz += Vp.WheelForwardOfCgM(I) * Runtime.AppliedForce(I).WaterDragN.Y -
                  Vp.WheelLeftOfCgM(I) * Runtime.AppliedForce(I).WaterDragN.X;
    }
    // Straight ahead, left and right alike: the drag has no lateral sum and no yaw moment.
    EXPECT_NEAR(DragY, 0.0, 1e-9);
    EXPECT_NEAR(DragMz, 0.0, 1e-6);
    // On the steered fronts the wheel frame's F_w has a lateral part: the rotation back gives the body's -x.
    const FVec2 WheelFrame = Runtime.StepOutput().Prepared[FL].WaterDragN;
    EXPECT_GT(std::abs(WheelFrame.Y), 0.3 * std::abs(WheelFrame.X));
    EXPECT_NEAR(WheelFrame.X, Runtime.AppliedForce(FL).WaterDragN.X * std::cos(0.4), 1e-9 * std::abs(WheelFrame.X));

    // A yawing vehicle in water: the drag opposes each contact's motion, so its moment opposes the yaw rate, and the
    // resultant carries the lateral part and the moment.
    FAcresVehicleRuntime Yawing(Tractor(), Ground);
    Yawing.StepVehicle(Moving(1.0, 0.0, 0.5), Command);
    double Mz = 0.0, Fy = 0.0, TyreMz = 0.0, TyreFy = 0.0;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWheelAppliedForce& A = Yawing.AppliedForce(I);
        const double Xi = Vp.WheelForwardOfCgM(I), Yi = Vp.WheelLeftOfCgM(I);
        Mz += Xi * A.WaterDragN.Y - Yi * A.WaterDragN.X;
        Fy += A.WaterDragN.Y;
        TyreMz += Xi * (A.ForceN.Y - A.WaterDragN.Y) - Yi * (A.ForceN.X - A.WaterDragN.X);
        TyreFy += A.ForceN.Y - A.WaterDragN.Y;
    }
    EXPECT_LT(Mz, -50.0);
    EXPECT_NEAR(Yawing.Resultant().MomentNm.Z, TyreMz + Mz, 1e-9 * std::abs(TyreMz + Mz) + 1e-9);
    EXPECT_NEAR(Yawing.Resultant().ForceN.Y, TyreFy + Fy, 1e-9 * std::abs(TyreFy + Fy) + 1e-9);
    EXPECT_GT(std::abs(Fy), 10.0);
}

TEST(VehicleRuntime, BodyStateFromWorldTurnsWorldVectorsIntoTheBodyFrame)
{
    // The world velocity is R_z(yaw) R_y(pitch) R_x(roll) times the body velocity (Docs/UnitsAndFrames.md: x forward,
    // y left, z up; positive roll lowers the right side). Build the world vector from a body vector with the
    // rotation matrices written out, and read it back.
    const double Yaw = 0.7, Pitch = -0.2, Roll = 0.3;
    const FCoreVector Body{1.5, -0.4, 0.25};
    auto Rx = [](const FCoreVector& V, double A) {
        return FCoreVector{V.X, std::cos(A) * V.Y - std::sin(A) * V.Z, std::sin(A) * V.Y + std::cos(A) * V.Z};
    };
    auto Ry = [](const FCoreVector& V, double A) {
        return FCoreVector{std::cos(A) * V.X + std::sin(A) * V.Z, V.Y, -std::sin(A) * V.X + std::cos(A) * V.Z};
    };
    auto Rz = [](const FCoreVector& V, double A) {
        return FCoreVector{std::cos(A) * V.X - std::sin(A) * V.Y, std::sin(A) * V.X + std::cos(A) * V.Y, V.Z};
    };
    const FCoreVector World = Rz(Ry(Rx(Body, Roll), Pitch), Yaw);
    const std::array<double, WheelCount> Ground{0.10, 0.12, 0.08, 0.14};
    const FVehicleParameters& Vp = Tractor().Vehicle;
    const FVehicleBodyState B = BodyStateFromWorld(Vp, {10.0, 20.0, 1.5}, Yaw, Pitch, Roll, World, World, Ground);
    EXPECT_NEAR(B.VelocityMS.X, Body.X, 1e-12);
    EXPECT_NEAR(B.VelocityMS.Y, Body.Y, 1e-12);
    EXPECT_NEAR(B.VelocityMS.Z, Body.Z, 1e-12);
    EXPECT_NEAR(B.AngularVelocityRadS.Y, Body.Y, 1e-12);
    // Roll alone: the world's up (0, 0, 1) in a body rolled by +0.3 rad is (0, sin 0.3, cos 0.3).
    const FVehicleBodyState Rolled = BodyStateFromWorld(Vp, {}, 0.0, 0.0, 0.3, {0.0, 0.0, 1.0}, {}, Ground);
    EXPECT_NEAR(Rolled.VelocityMS.Y, std::sin(0.3), 1e-12);
    EXPECT_NEAR(Rolled.VelocityMS.Z, std::cos(0.3), 1e-12);
    // The heave and the ground rise are from the mean of the four ground heights, 0.11 m.
    EXPECT_NEAR(B.HeaveM, 1.5 - 0.11 - Vp.CgHeightM, 1e-12);
    EXPECT_NEAR(B.GroundRiseM[RR], 0.03, 1e-12);
}

TEST(VehicleRuntime, WaterDragTurnsTheSteeredHost)
{
    // The host on a flooded road, fronts steered 0.4 rad, no tyre grip asked (neutral, rolling): the drag's lateral
    // part and moment reach its rigid body. The same host without water: a different yaw rate after 1 s.
    FMapFiles Map;
    std::vector<std::string> Errors;
    LoadMapFiles(Tests::RepoPath("Content/Simulation/ACRE"), Map, Errors);
    auto Run = [&](double WaterDepthM) {
        FVehicleConfig Config = Tractor();
        Host::FHostOptions O;
        O.Choice = *SurfaceChoiceForKey(1);
        for (FSurfaceTemplate& T : Config.Surfaces)
            T.WaterDepthM = WaterDepthM;
        Host::FDriveHost H(Config, Map, nullptr, O, 100.0, 100.0, 0.0);
        H.U = 2.0;
        for (int I = 0; I < WheelCount; ++I)
            H.Runtime().SetWheelSpeed(I, 2.0 / H.Runtime().Wheels().Params[I].Tyre.RadiusM);
        for (int K = 0; K < 120; ++K)
            H.Step(FDriveControls{}, 0.4);
        return std::pair{H.R, H.U};
    };
    const auto [DryR, DryU] = Run(0.0);
    const auto [WetR, WetU] = Run(0.3);
    EXPECT_LT(WetU, DryU - 0.05); // the drag slows it
    EXPECT_NE(WetR, DryR);
}

TEST(VehicleRuntime, TheFarmsRutLimitIsTheDeepestRutOfTheLargerSinkageLimit)
{
    // MakeFarmOfMap's FFarmLayout::MaxRutDepthM is DeepestRutM(max(vehicle z_max, soil z_max)) (RutAfterPass's
    // invariant): a save with a rut of 0.65 x 0.45 = 0.2925 m loads when either limit is 0.5 m (bound 0.325 m) and is
    // refused when both are 0.1 m (bound 0.065 m).
    const FMapFiles& Map = Tests::ShippedAcre();
    const auto FarmWith = [&Map](double VehicleZmaxM, double SoilZmaxM) {
        FVehicleConfig C = Tests::ShippedTractor();
        C.Vehicle.MaxSinkageM = VehicleZmaxM;
        C.Soil.MaxSinkageM = SoilZmaxM;
        FAcresFarmRuntime Farm;
        std::string Error;
        EXPECT_TRUE(MakeFarmOfMap(C, Map, MakeSoilSelection(C, Map, FGroundOptions{}), Farm, Error)) << Error;
        return Farm;
    };
    FAcresFarmRuntime Deep = FarmWith(0.5, 0.5);
    Deep.Ruts().Press(100.0, 500.0, 0.45);
    ASSERT_NEAR(Deep.Ruts().DepthAt(100.0, 500.0), 0.2925, 1e-5);
    const std::string Save = Deep.Serialize();
    std::string Error;
    EXPECT_TRUE(FarmWith(0.5, 0.1).Deserialize(Save, "deep.frm", Error)) << Error; // the vehicle's limit
    EXPECT_TRUE(FarmWith(0.1, 0.5).Deserialize(Save, "deep.frm", Error)) << Error; // the soil's limit
    EXPECT_FALSE(FarmWith(0.1, 0.1).Deserialize(Save, "deep.frm", Error));
    EXPECT_NE(Error.find("made under another configuration"), std::string::npos) << Error;
}

TEST(VehicleRuntime, TheStateHashCoversTheFarmClock)
{
    // Two braked vehicles parked on hard ground, at the rest state of their wheels and driveline: one steps once
    // more. Only the farm clock (the time to the next water step) differs, and the runtime's state hash sees it.
    FFixedGround Ground = HardGround();
    FAcresVehicleRuntime A(Tractor(), Ground), B(Tractor(), Ground);
    FVehicleStepCommand Command;
    Command.Controls.Brake = 1.0;
    const FVehicleBodyState Body;
    for (int K = 0; K < 240; ++K)
    {
        A.StepVehicle(Body, Command);
        B.StepVehicle(Body, Command);
    }
    EXPECT_EQ(A.StateHash(), B.StateHash());
    B.StepVehicle(Body, Command);
    ASSERT_EQ(A.WheelStatesHash(), B.WheelStatesHash()); // the wheels at rest: the same bits
    ASSERT_EQ(A.Wheels().Driveline.EngineSpeedRadS, B.Wheels().Driveline.EngineSpeedRadS);
    ASSERT_EQ(A.Wheels().Driveline.AxleTorqueNm, B.Wheels().Driveline.AxleTorqueNm);
    ASSERT_EQ(A.Wheels().Driveline.bClutchLocked, B.Wheels().Driveline.bClutchLocked);
    ASSERT_EQ(A.OwnRuts().Hash(), B.OwnRuts().Hash());
    EXPECT_NE(A.StateHash(), B.StateHash());
    EXPECT_NE(A.StateHash(FnvOffsetBasis, true), B.StateHash(FnvOffsetBasis, true));
}

TEST(VehicleRuntime, TheFleetGivesTheBitsOfEachVehicleInTurn)
{
    // Three runtimes on soil stepped by the core's fleet (in order, and batched in blocks of 2) and three stepped
    // one by one (StepVehicle) with the same bodies and commands: the same state hash after every step (invariant:
    // vehicles apart, the fleet changes no result).
    FFixedGround Ground = SoilGround();
    std::vector<std::unique_ptr<FAcresVehicleRuntime>> Alone, InFleet, InBatch;
    FAcresVehicleFleet Fleet, Batched;
    for (int V = 0; V < 3; ++V)
    {
        Alone.push_back(std::make_unique<FAcresVehicleRuntime>(Tractor(), Ground));
        InFleet.push_back(std::make_unique<FAcresVehicleRuntime>(Tractor(), Ground));
        InBatch.push_back(std::make_unique<FAcresVehicleRuntime>(Tractor(), Ground));
        Fleet.Add(*InFleet.back());
        Batched.Add(*InBatch.back());
    }
    FVehicleStepCommand Command;
    Command.Controls.Gear = 3;
    Command.Controls.Throttle = 0.8;
    auto BodyOf = [](size_t V) { return Moving(1.0 + 0.5 * static_cast<double>(V), 0.0, 0.02); };
    for (int K = 0; K < 60; ++K)
    {
        for (size_t V = 0; V < 3; ++V)
            Alone[V]->StepVehicle(BodyOf(V), Command);
        Fleet.Step([&](size_t V) { Fleet[V].Begin(BodyOf(V), Command); }, [&](size_t V) { Fleet[V].Finish(); });
        Batched.StepBatched([&](size_t V) { Batched[V].Begin(BodyOf(V), Command); },
                            [&](size_t V) { Batched[V].Finish(); }, 2);
        for (size_t V = 0; V < 3; ++V)
        {
            ASSERT_EQ(Alone[V]->StateHash(), Fleet[V].StateHash()) << V << " step " << K;
            ASSERT_EQ(Alone[V]->StateHash(), Batched[V].StateHash()) << V << " step " << K;
        }
    }
    EXPECT_NE(Alone[0]->StateHash(), Alone[2]->StateHash()); // the vehicles differ
}
