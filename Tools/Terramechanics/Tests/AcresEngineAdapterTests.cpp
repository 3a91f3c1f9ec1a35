// Tests of the engine adapter (AcresEngineAdapter.h), the step the pawn and the Bullet host share: with a test double
// of an engine body that records the calls, the torques are (P - C) x F, the forces and torques sum to the runtime's
// resultant turned into the world frame, gravity along the chassis reaches the standstill hold, a braked body at rest
// is zeroed; the mass properties of the configuration; the Euler angles of a rotation; the wheels' traces.
#include "AcresEngineAdapter.h"
#include "AcresSimModel.h"
#include "FixedGround.h"
#include "TestSupport.h"

#include <cmath>
#include <gtest/gtest.h>
#include <vector>

using namespace Acres;

namespace
{
const FVehicleConfig& Tractor() { return Acres::Tests::ShippedTractor(); }


/// The engine's body: a pose given, every call recorded.
class FRecordingBody : public IAcresEngineBody
{
public:
    FEngineBodyPose Pose;
    std::vector<FCoreVector> Forces, Torques;
    int Zeroed = 0;
    FEngineBodyPose ReadPose() const override { return Pose; }
    void AddForceAtCentreOfMass(const FCoreVector& F) override { Forces.push_back(F); }
    void AddTorque(const FCoreVector& T) override { Torques.push_back(T); }
    void ZeroVelocity() override { ++Zeroed; }
};

// World = R_z(yaw) R_y(pitch) R_x(roll) body, written out as a matrix (independent of the runtime's rotation code).
void Rotation(double Y, double P, double R, double M[3][3])
{
    const double Cy = std::cos(Y), Sy = std::sin(Y), Cp = std::cos(P), Sp = std::sin(P), Cr = std::cos(R),
                 Sr = std::sin(R);
    const double Rows[3][3] = {{Cy * Cp, Cy * Sp * Sr - Sy * Cr, Cy * Sp * Cr + Sy * Sr},
                               {Sy * Cp, Sy * Sp * Sr + Cy * Cr, Sy * Sp * Cr - Cy * Sr},
                               {-Sp, Cp * Sr, Cp * Cr}};
    for (int I = 0; I < 3; ++I)
        for (int J = 0; J < 3; ++J)
            M[I][J] = Rows[I][J];
}

FCoreVector Times(const double M[3][3], const FCoreVector& V)
{
    return {M[0][0] * V.X + M[0][1] * V.Y + M[0][2] * V.Z, M[1][0] * V.X + M[1][1] * V.Y + M[1][2] * V.Z,
            M[2][0] * V.X + M[2][1] * V.Y + M[2][2] * V.Z};
}

// A body at its static height over flat ground at z = 0.3 m, yawed, pitched and rolled a little, moving.
FEngineBodyPose MovingPose()
{
    FEngineBodyPose P;
    P.CentreOfMassM = {12.0, -3.0, 0.3 + Tractor().Vehicle.CgHeightM};
    P.YawRad = 0.6, P.PitchRad = 0.03, P.RollRad = -0.02;
    P.VelocityMS = {2.0 * std::cos(0.6), 2.0 * std::sin(0.6), 0.01};
    P.AngularVelocityRadS = {0.01, -0.02, 0.1};
    return P;
}
const std::array<double, WheelCount> Ground03 = {0.3, 0.3, 0.3, 0.3};
} // namespace

TEST(EngineAdapter, EachTorqueIsTheArmCrossTheForceAndTheSumsAreTheResultantInTheWorld)
{
    // Invariant: the engine gets F_i at the centre of mass and (P_i - C) x F_i; their sums are R F_body and
    // R M_body of the runtime's resultant (a rotation keeps cross products), to rounding (1e-9 relative).
    Acres::Tests::FFixedGround Ground = Acres::Tests::HardGround();
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    FRecordingBody Body;
    Body.Pose = MovingPose();
    FVehicleStepCommand Command;
    Command.Controls.Throttle = 0.6;
    Command.Controls.Gear = 3;
    Command.SteerRad = 0.1;
    const FEngineStepResult R = StepEngineVehicle(Runtime, Body, Ground03, Command);
    ASSERT_EQ(Body.Forces.size(), static_cast<size_t>(WheelCount));
    ASSERT_EQ(Body.Torques.size(), static_cast<size_t>(WheelCount));
    EXPECT_EQ(Body.Zeroed, 0);
    const FCoreVector C = Body.Pose.CentreOfMassM;
    FCoreVector SumF, SumT;
    for (int I = 0; I < WheelCount; ++I)
    {
        const FWorldForce W = Runtime.WorldForce(I);
        const FCoreVector A{W.PointM.X - C.X, W.PointM.Y - C.Y, W.PointM.Z - C.Z};
        const FCoreVector& F = Body.Forces[static_cast<size_t>(I)];
        const FCoreVector& T = Body.Torques[static_cast<size_t>(I)];
        EXPECT_DOUBLE_EQ(F.X, W.ForceN.X);
        EXPECT_DOUBLE_EQ(F.Z, W.ForceN.Z);
        EXPECT_NEAR(T.X, A.Y * F.Z - A.Z * F.Y, 1e-9 * std::abs(F.Z));
        EXPECT_NEAR(T.Y, A.Z * F.X - A.X * F.Z, 1e-9 * std::abs(F.Z));
        EXPECT_NEAR(T.Z, A.X * F.Y - A.Y * F.X, 1e-9 * std::abs(F.Z));
        SumF = {SumF.X + F.X, SumF.Y + F.Y, SumF.Z + F.Z};
        SumT = {SumT.X + T.X, SumT.Y + T.Y, SumT.Z + T.Z};
    }
    double M[3][3];
    Rotation(Body.Pose.YawRad, Body.Pose.PitchRad, Body.Pose.RollRad, M);
    const FCoreVector WantF = Times(M, Runtime.Resultant().ForceN), WantT = Times(M, Runtime.Resultant().MomentNm);
    const double Scale = std::abs(Runtime.Resultant().ForceN.Z);
    EXPECT_GT(Scale, 0.5 * Tractor().Vehicle.WeightN()); // the wheels carry the body (springs and dampers)
    for (auto [Got, Want] : {std::pair{SumF.X, WantF.X}, {SumF.Y, WantF.Y}, {SumF.Z, WantF.Z}, {SumT.X, WantT.X},
                             {SumT.Y, WantT.Y}, {SumT.Z, WantT.Z}})
        EXPECT_NEAR(Got, Want, 1e-9 * Scale);
    EXPECT_NEAR(R.ForceN.Z, WantF.Z, 1e-9 * Scale);
    // The state given to the runtime is BodyStateFromWorld of the pose: heave 0 at the static height.
    EXPECT_NEAR(R.State.HeaveM, 0.0, 1e-12);
    EXPECT_NEAR(R.State.VelocityMS.X, 2.0 * std::cos(0.03), 1e-3);
}

TEST(EngineAdapter, ABrakedBodyAtRestIsZeroedAndItsHoldCancelsGravityAlongTheChassis)
{
    // A braked, still body pitched 0.1 rad nose down: the standstill hold's tyre forces along the chassis cancel
    // m g sin(0.1) (the gravity the engine applies), so the body-frame resultant along x is -m g sin(0.1), and the
    // engine is told to zero the velocity. Moving at 1 m/s it is not.
    Acres::Tests::FFixedGround Ground = Acres::Tests::HardGround();
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    FRecordingBody Body;
    Body.Pose.CentreOfMassM = {5.0, 5.0, 0.3 + Tractor().Vehicle.CgHeightM};
    Body.Pose.PitchRad = 0.1;
    FVehicleStepCommand Command;
    Command.Controls.Brake = 1.0;
    Command.Controls.Gear = -1;
    const FEngineStepResult R = StepEngineVehicle(Runtime, Body, Ground03, Command);
    EXPECT_TRUE(R.bAtRest);
    EXPECT_EQ(Body.Zeroed, 1);
    const double Gravity = Tractor().Vehicle.WeightN() * std::sin(0.1);
    EXPECT_NEAR(Runtime.Resultant().ForceN.X, -Gravity, 1e-6 * Gravity);

    FAcresVehicleRuntime Moving(Tractor(), Ground);
    FRecordingBody Body2;
    Body2.Pose = Body.Pose;
    Body2.Pose.VelocityMS = {1.0, 0.0, 0.0};
    EXPECT_FALSE(StepEngineVehicle(Moving, Body2, Ground03, Command).bAtRest);
    EXPECT_EQ(Body2.Zeroed, 0);
}

TEST(EngineAdapter, MassPropertiesOfTheConfiguration)
{
    // Chassis frame: the front axle's centre at ground level. Maxxum: m 5,820 kg, CG 1.5852 m behind the front axle
    // and 1.05 m high, pitch 7,700 kg m^2 (tractor.json); yaw m (L^2 + T_r^2) / 12 x 1.6 with L 2.642, T 1.83 m:
    // 8,015.35 kg m^2; roll m (T^2 + (2 h)^2) / 12: 3,763.07 kg m^2.
    const FVehicleMassProperties P = VehicleMassProperties(Tractor().Vehicle);
    EXPECT_DOUBLE_EQ(P.MassKg, 5820.0);
    EXPECT_DOUBLE_EQ(P.CentreOfMassM.X, -1.5852);
    EXPECT_DOUBLE_EQ(P.CentreOfMassM.Y, 0.0);
    EXPECT_DOUBLE_EQ(P.CentreOfMassM.Z, 1.05);
    EXPECT_DOUBLE_EQ(P.PitchInertiaKgM2, 7700.0);
    EXPECT_NEAR(P.YawInertiaKgM2, 8015.35, 0.005);
    EXPECT_NEAR(P.RollInertiaKgM2, 3763.07, 0.005);
    // The centre of mass in the chassis frame is where the runtime's wheel offsets put it: the front axle is at
    // x = 0, the rear at -L.
    const FVehicleParameters& V = Tractor().Vehicle;
    EXPECT_NEAR(P.CentreOfMassM.X + V.WheelForwardOfCgM(FL), 0.0, 1e-12);
    EXPECT_NEAR(P.CentreOfMassM.X + V.WheelForwardOfCgM(RL), -V.WheelbaseM, 1e-12);
}

TEST(EngineAdapter, EulerAnglesOfARotationRoundTrip)
{
    for (const auto& [Y, P, R] : {std::tuple{0.0, 0.0, 0.0}, {0.7, 0.1, -0.2}, {-2.9, -0.4, 0.3}, {3.0, 0.05, 1.2}})
    {
        double M[3][3], Yaw, Pitch, Roll;
        Rotation(Y, P, R, M);
        EulerFromRotation(M, Yaw, Pitch, Roll);
        EXPECT_NEAR(Yaw, Y, 1e-12);
        EXPECT_NEAR(Pitch, P, 1e-12);
        EXPECT_NEAR(Roll, R, 1e-12);
    }
}

TEST(EngineAdapter, TheWheelsAreTracedUnderTheirContactPoints)
{
    // A ground z = 0.1 x + 0.2 y: each trace is made at the runtime's contact point in plan and returns its height;
    // a miss gives the ray's end (5 m below the centre of mass).
    class FPlane : public IAcresEngineGround
    {
    public:
        bool bMiss = false;
        std::optional<double> TraceDownZM(double X, double Y, double Top, double Bottom) const override
        {
            EXPECT_GT(Top, Bottom);
            if (bMiss)
                return std::nullopt;
            return 0.1 * X + 0.2 * Y;
        }
    } Plane;
    Acres::Tests::FFixedGround Ground = Acres::Tests::HardGround();
    FAcresVehicleRuntime Runtime(Tractor(), Ground);
    const FEngineBodyPose Pose = MovingPose();
    const std::array<double, WheelCount> Z = TraceWheelGround(Tractor().Vehicle, Pose, Plane);
    FRecordingBody Body;
    Body.Pose = Pose;
    StepEngineVehicle(Runtime, Body, Z, FVehicleStepCommand{});
    for (int I = 0; I < WheelCount; ++I)
        EXPECT_NEAR(Z[I], 0.1 * Runtime.ContactPoint(I).X + 0.2 * Runtime.ContactPoint(I).Y, 1e-12);
    Plane.bMiss = true;
    EXPECT_DOUBLE_EQ(TraceWheelGround(Tractor().Vehicle, Pose, Plane)[0], Pose.CentreOfMassM.Z - 5.0);
}

TEST(EngineAdapter, TheTorqueInEngineUnitsIsTheEnginesCrossProduct)
{
    // The pawn used to take FVector::CrossProduct(Point - C, Force) in engine units: TorqueToEngine(r x F) must be
    // exactly that (the standard formula on the converted vectors), for arms and forces along every axis.
    const FCoreVector Arms[] = {{1.2, 0.0, 0.0}, {0.0, -0.9, 0.0}, {0.0, 0.0, -1.05}, {1.3, 0.9, -1.1}};
    const FCoreVector Forces[] = {{500.0, 0.0, 0.0}, {0.0, 300.0, 0.0}, {0.0, 0.0, 14000.0}, {-200.0, 150.0, 9000.0}};
    const auto CrossOf = [](double Ax, double Ay, double Az, double Bx, double By, double Bz) {
        return FCoreVector{Ay * Bz - Az * By, Az * Bx - Ax * Bz, Ax * By - Ay * Bx};
    };
    for (const FCoreVector& R : Arms)
        for (const FCoreVector& F : Forces)
        {
            const FEngineVector Re = ToEngine(R), Fe = ForceToEngine(F);
            const FCoreVector Want = CrossOf(Re.X, Re.Y, Re.Z, Fe.X, Fe.Y, Fe.Z);
            const FCoreVector Tc = CrossOf(R.X, R.Y, R.Z, F.X, F.Y, F.Z);
            const FEngineVector Got = TorqueToEngine(Tc);
            EXPECT_NEAR(Got.X, Want.X, 1e-9 * (1.0 + std::abs(Want.X)));
            EXPECT_NEAR(Got.Y, Want.Y, 1e-9 * (1.0 + std::abs(Want.Y)));
            EXPECT_NEAR(Got.Z, Want.Z, 1e-9 * (1.0 + std::abs(Want.Z)));
        }
    // Inertia: kg m^2 -> kg cm^2 (x 10^4), and its inverse.
    const FEngineVector I = InertiaToEngine({3763.07, 7700.0, 8015.35});
    EXPECT_DOUBLE_EQ(I.Y, 7.7e7);
    EXPECT_DOUBLE_EQ(InverseInertia(I).Y, 1.0 / 7.7e7);
}
