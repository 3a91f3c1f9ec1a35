#include "BulletHost.h"

#include "AcresSimModel.h"

#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fmt/core.h>
#include <fstream>

namespace Acres::BulletHost
{
namespace
{
constexpr int ChassisGroup = 1 << 6; // collides with nothing: the wheels' forces carry it
constexpr int TerrainGroup = 1 << 7;
constexpr double TerrainCellM = 8.0;  // flat and tilted: planes, exact at any cell
constexpr int MaxGridPoints = 4097;

bool ParseNumber(const std::string& Text, double& Out)
{
    char* End = nullptr;
    Out = std::strtod(Text.c_str(), &End);
    return !Text.empty() && End != Text.c_str() && *End == '\0' && std::isfinite(Out);
}

btVector3 Bt(const FCoreVector& V) { return {V.X, V.Y, V.Z}; }
FCoreVector Core(const btVector3& V) { return {V.x(), V.y(), V.z()}; }
} // namespace

bool ParseTerrain(const std::string& Text, FTerrainSpec& Out, std::string& Error)
{
    Out = FTerrainSpec{};
    const std::string Valid = "valid: flat, tilted:PITCH_PCT,ROLL_PCT, heightmap:FILE.u16";
    if (Text == "flat")
        return true;
    if (Text.rfind("tilted:", 0) == 0)
    {
        const std::string Rest = Text.substr(7);
        const size_t Comma = Rest.find(',');
        double P = 0, R = 0;
        if (Comma == std::string::npos || !ParseNumber(Rest.substr(0, Comma), P) ||
            !ParseNumber(Rest.substr(Comma + 1), R) || std::abs(P) > MaxTiltPct || std::abs(R) > MaxTiltPct)
        {
            Error = fmt::format("--terrain {}: tilted:PITCH_PCT,ROLL_PCT takes two grades in -{:g} .. {:g} % (e.g. "
                                "tilted:10,0 rises 10 % to +x)",
                                Text, MaxTiltPct, MaxTiltPct);
            return false;
        }
        Out.Kind = FTerrainSpec::EKind::Tilted, Out.PitchPct = P, Out.RollPct = R;
        return true;
    }
    if (Text.rfind("heightmap:", 0) == 0 && Text.size() > 10)
    {
        Out.Kind = FTerrainSpec::EKind::Heightmap, Out.File = Text.substr(10);
        return true;
    }
    Error = "--terrain " + Text + ": " + Valid;
    return false;
}

bool LoadU16Heightmap(const std::string& Path, FHeightGrid& Out, std::string& Error)
{
    const std::string Where = "--terrain heightmap:" + Path + ": ";
    std::error_code Ec;
    if (!std::filesystem::is_regular_file(Path, Ec))
    {
        Error = Where + "not a regular file";
        return false;
    }
    const uintmax_t Bytes = std::filesystem::file_size(Path, Ec);
    constexpr uintmax_t Header = 24;
    if (Ec || Bytes < Header || Bytes > Header + 2ull * MaxGridPoints * MaxGridPoints)
    {
        Error = Where + "not a .u16 heightmap (24-byte header and at most 4097 x 4097 heights; Docs/Engine.md)";
        return false;
    }
    std::ifstream In(Path, std::ios::binary);
    std::vector<unsigned char> Data(static_cast<size_t>(Bytes));
    In.read(reinterpret_cast<char*>(Data.data()), static_cast<std::streamsize>(Data.size()));
    if (!In || std::memcmp(Data.data(), U16Magic, 4) != 0)
    {
        Error = Where + "no AU16 header (Docs/Engine.md, \"Heightmaps\")";
        return false;
    }
    const auto U16 = [&](size_t At) { return static_cast<int>(Data[At] | (Data[At + 1] << 8)); };
    const auto F32 = [&](size_t At) {
        const uint32_t Bits = static_cast<uint32_t>(Data[At]) | static_cast<uint32_t>(Data[At + 1]) << 8 |
                              static_cast<uint32_t>(Data[At + 2]) << 16 | static_cast<uint32_t>(Data[At + 3]) << 24;
        float F;
        std::memcpy(&F, &Bits, 4);
        return static_cast<double>(F);
    };
    const int W = U16(4), H = U16(6);
    const double Cell = F32(8), Scale = F32(12), Ox = F32(16), Oy = F32(20);
    if (W < 2 || H < 2 || W > MaxGridPoints || H > MaxGridPoints)
        Error = fmt::format("{}width {} and height {}: each must be 2 .. {} points", Where, W, H, MaxGridPoints);
    else if (!(Cell >= 0.05 && Cell <= 100.0))
        Error = fmt::format("{}cell {:g} m: must be 0.05 .. 100 m", Where, Cell);
    else if (!(Scale >= 1e-6 && Scale <= 0.01))
        Error = fmt::format("{}height scale {:g} m: must be 1e-06 .. 0.01 m per unit", Where, Scale);
    else if (!(std::abs(Ox) <= 1e6 && std::abs(Oy) <= 1e6))
        Error = fmt::format("{}origin ({:g}, {:g}): each must be within -1e6 .. 1e6 m", Where, Ox, Oy);
    else if (Bytes != Header + 2ull * static_cast<uintmax_t>(W) * static_cast<uintmax_t>(H))
        Error = fmt::format("{}{} bytes: a {} x {} heightmap has {}", Where, Bytes, W, H, Header + 2ull * W * H);
    if (!Error.empty())
        return false;
    Out = FHeightGrid{W, H, Cell, Ox, Oy, {}};
    Out.Z.resize(static_cast<size_t>(W) * static_cast<size_t>(H));
    for (size_t K = 0; K < Out.Z.size(); ++K)
        Out.Z[K] = U16(Header + 2 * K) * Scale;
    return true;
}

bool SaveU16Heightmap(const std::string& Path, const FHeightGrid& G, double Scale, std::string& Error)
{
    std::vector<unsigned char> Data(24 + 2 * G.Z.size());
    std::memcpy(Data.data(), U16Magic, 4);
    const auto PutU16 = [&](size_t At, int V) {
        Data[At] = static_cast<unsigned char>(V & 0xff), Data[At + 1] = static_cast<unsigned char>((V >> 8) & 0xff);
    };
    const auto PutF32 = [&](size_t At, double V) {
        const float F = static_cast<float>(V);
        uint32_t Bits;
        std::memcpy(&Bits, &F, 4);
        for (int B = 0; B < 4; ++B)
            Data[At + static_cast<size_t>(B)] = static_cast<unsigned char>((Bits >> (8 * B)) & 0xff);
    };
    PutU16(4, G.Width), PutU16(6, G.Height);
    PutF32(8, G.CellM), PutF32(12, Scale), PutF32(16, G.OriginXM), PutF32(20, G.OriginYM);
    for (size_t K = 0; K < G.Z.size(); ++K)
        PutU16(24 + 2 * K, static_cast<int>(std::clamp(std::lround(G.Z[K] / Scale), 0L, 65535L)));
    std::ofstream Out(Path, std::ios::binary);
    Out.write(reinterpret_cast<const char*>(Data.data()), static_cast<std::streamsize>(Data.size()));
    if (!Out)
        Error = "cannot write " + Path;
    return static_cast<bool>(Out);
}

bool MakeTerrainGrid(const FTerrainSpec& Spec, double MinX, double MinY, double MaxX, double MaxY, FHeightGrid& Out,
                     std::string& Error)
{
    if (Spec.Kind == FTerrainSpec::EKind::Heightmap)
        return LoadU16Heightmap(Spec.File, Out, Error);
    Out = FHeightGrid{};
    Out.CellM = TerrainCellM;
    Out.OriginXM = MinX - TerrainCellM, Out.OriginYM = MinY - TerrainCellM;
    Out.Width = std::min(MaxGridPoints, static_cast<int>(std::ceil((MaxX - MinX) / TerrainCellM)) + 3);
    Out.Height = std::min(MaxGridPoints, static_cast<int>(std::ceil((MaxY - MinY) / TerrainCellM)) + 3);
    const double Sx = Spec.PitchPct / 100.0, Sy = Spec.RollPct / 100.0;
    for (int J = 0; J < Out.Height; ++J)
        for (int I = 0; I < Out.Width; ++I)
            Out.Z.push_back(Sx * (Out.OriginXM + I * Out.CellM) + Sy * (Out.OriginYM + J * Out.CellM));
    return true;
}

struct FBulletWorld
{
    btDefaultCollisionConfiguration Collision;
    btCollisionDispatcher Dispatcher{&Collision};
    btDbvtBroadphase Broadphase;
    btSequentialImpulseConstraintSolver Solver;
    btDiscreteDynamicsWorld World{&Dispatcher, &Broadphase, &Solver, &Collision};
    std::vector<btScalar> Heights; // Bullet reads the heightfield in place
    std::unique_ptr<btHeightfieldTerrainShape> TerrainShape;
    btCollisionObject Terrain;
    btSphereShape ChassisShape{0.5}; // never collides (ChassisGroup, mask 0, no contact response)
    std::unique_ptr<btDefaultMotionState> Motion;
    std::unique_ptr<btRigidBody> Chassis;
};

FBulletHost::FBulletHost(const FVehicleConfig& Config, const FMapFiles& Map, FAcresFarmRuntime* Farm,
                         const Host::FHostOptions& O, const FHeightGrid& Ground, double X, double Y, double YawRad)
    : Vehicle(Config, Map, Farm,
              FRuntimeOptions{FGroundOptions{O.Choice, O.OptionClass, O.OptionTexture}, O.FarmStepS, O.bAdvanceFarm,
                              O.Weather}),
      Options(O), World(std::make_unique<FBulletWorld>())
{
    Vehicle.SetStepPath(O.Step);
    FBulletWorld& B = *World;
    B.World.setGravity({0.0, 0.0, -GravityMS2});
    // The ground: the heightfield, centred on its box (Bullet's convention), cells scaled to metres.
    double MinZ = Ground.Z.front(), MaxZ = Ground.Z.front();
    for (double Z : Ground.Z)
        MinZ = std::min(MinZ, Z), MaxZ = std::max(MaxZ, Z);
    MaxZ = std::max(MaxZ, MinZ + 1e-3);
    B.Heights.assign(Ground.Z.begin(), Ground.Z.end());
    B.TerrainShape = std::make_unique<btHeightfieldTerrainShape>(Ground.Width, Ground.Height, B.Heights.data(), MinZ,
                                                                 MaxZ, 2, false);
    B.TerrainShape->setLocalScaling({Ground.CellM, Ground.CellM, 1.0});
    btTransform T;
    T.setIdentity();
    T.setOrigin({Ground.OriginXM + 0.5 * (Ground.Width - 1) * Ground.CellM,
                 Ground.OriginYM + 0.5 * (Ground.Height - 1) * Ground.CellM, 0.5 * (MinZ + MaxZ)});
    B.Terrain.setCollisionShape(B.TerrainShape.get());
    B.Terrain.setWorldTransform(T);
    B.World.addCollisionObject(&B.Terrain, TerrainGroup, btBroadphaseProxy::AllFilter & ~ChassisGroup);

    // The start: the ground under the wheels gives the pitch and the roll; the CG at its height above their mean.
    const FVehicleParameters& Vp = Config.Vehicle;
    FEngineBodyPose Start;
    Start.CentreOfMassM = {X, Y, MaxZ};
    Start.YawRad = YawRad;
    // From above the highest ground to below the lowest (no chassis yet: the rays see the ground alone).
    const std::array<double, WheelCount> G = TraceWheelGround(Vp, Start, *this, 1.0, MaxZ - MinZ + 1.0);
    const double Pitch = std::atan((0.5 * (G[RL] + G[RR]) - 0.5 * (G[FL] + G[FR])) / Vp.WheelbaseM); // + nose down
    const double Roll = std::atan((0.5 * (G[FL] + G[RL]) - 0.5 * (G[FR] + G[RR])) /
                                  (0.5 * (Vp.Front.TrackM + Vp.Rear.TrackM))); // + left side up
    btMatrix3x3 R;
    R.setEulerZYX(Roll, Pitch, YawRad); // R_z(yaw) R_y(pitch) R_x(roll)
    const double Mean = 0.25 * (G[0] + G[1] + G[2] + G[3]);
    btTransform Pose(R, {X, Y, Mean + Vp.CgHeightM});

    const FVehicleMassProperties Mass = VehicleMassProperties(Vp);
    B.Motion = std::make_unique<btDefaultMotionState>(Pose);
    btRigidBody::btRigidBodyConstructionInfo Info(
        Mass.MassKg, B.Motion.get(), &B.ChassisShape,
        {Mass.RollInertiaKgM2, Mass.PitchInertiaKgM2, Mass.YawInertiaKgM2});
    Info.m_linearDamping = Info.m_angularDamping = 0.0;
    Info.m_friction = 0.0;
    B.Chassis = std::make_unique<btRigidBody>(Info);
    B.Chassis->setCollisionFlags(B.Chassis->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    B.Chassis->setActivationState(DISABLE_DEACTIVATION);
    B.World.addRigidBody(B.Chassis.get(), ChassisGroup, 0);
}

FBulletHost::~FBulletHost()
{
    World->World.removeRigidBody(World->Chassis.get());
    World->World.removeCollisionObject(&World->Terrain);
}

FEngineBodyPose FBulletHost::ReadPose() const
{
    const btRigidBody& C = *World->Chassis;
    FEngineBodyPose P;
    P.CentreOfMassM = Core(C.getCenterOfMassPosition());
    const btMatrix3x3& R = C.getCenterOfMassTransform().getBasis();
    const double M[3][3] = {{R[0][0], R[0][1], R[0][2]}, {R[1][0], R[1][1], R[1][2]}, {R[2][0], R[2][1], R[2][2]}};
    EulerFromRotation(M, P.YawRad, P.PitchRad, P.RollRad);
    P.VelocityMS = Core(C.getLinearVelocity());
    P.AngularVelocityRadS = Core(C.getAngularVelocity());
    return P;
}

void FBulletHost::AddForceAtCentreOfMass(const FCoreVector& F) { World->Chassis->applyCentralForce(Bt(F)); }
void FBulletHost::AddTorque(const FCoreVector& T) { World->Chassis->applyTorque(Bt(T)); }
void FBulletHost::ZeroVelocity()
{
    World->Chassis->setLinearVelocity({0, 0, 0});
    World->Chassis->setAngularVelocity({0, 0, 0});
}

std::optional<double> FBulletHost::TraceDownZM(double X, double Y, double TopZ, double BottomZ) const
{
    const btVector3 From(X, Y, TopZ), To(X, Y, BottomZ);
    btCollisionWorld::ClosestRayResultCallback Hit(From, To);
    Hit.m_collisionFilterGroup = btBroadphaseProxy::AllFilter & ~ChassisGroup;
    Hit.m_collisionFilterMask = TerrainGroup;
    World->World.rayTest(From, To, Hit);
    if (!Hit.hasHit())
        return std::nullopt;
    return Hit.m_hitPointWorld.z();
}

void FBulletHost::Step(const FDriveControls& Controls, double SteerRad, double DrawbarN)
{
    const FVehicleParameters& Vp = Vehicle.VehicleConfig().Vehicle;
    const FEngineBodyPose Pose = ReadPose();
    FVehicleStepCommand Command;
    Command.Controls = Controls;
    Command.SteerRad = SteerRad;
    Command.DtS = Options.DtS;
    Command.ExternalForwardN = -DrawbarN;
    LastStep = StepEngineVehicle(Vehicle, *this, TraceWheelGround(Vp, Pose, *this), Command);
    if (DrawbarN != 0.0)
    {
        // The implement's pull, backwards along the chassis x axis at the hitch pin.
        const btMatrix3x3& R = World->Chassis->getCenterOfMassTransform().getBasis();
        const btVector3 Hitch = R * btVector3(Vp.WheelForwardOfCgM(RL) - Vp.HitchBehindRearAxleM, 0.0,
                                              Vp.HitchHeightM - Vp.CgHeightM);
        const btVector3 Pull = R.getColumn(0) * -DrawbarN;
        World->Chassis->applyCentralForce(Pull);
        World->Chassis->applyTorque(Hitch.cross(Pull));
    }
    World->World.stepSimulation(Options.DtS, 0); // one step of exactly dt (no substeps, no interpolation)
    TimeS += Options.DtS;
}

Host::FDrivenPose FBulletHost::Pose() const
{
    const FEngineBodyPose P = ReadPose();
    // The forward speed along the heading in plan (the follower's), of the centre of mass.
    const double U = P.VelocityMS.X * std::cos(P.YawRad) + P.VelocityMS.Y * std::sin(P.YawRad);
    return {P.CentreOfMassM.X, P.CentreOfMassM.Y, P.YawRad, U, TimeS};
}

uint64_t FBulletHost::WholeStateHash(bool bWithFarm) const
{
    uint64_t H = FnvOffsetBasis;
    const btRigidBody& C = *World->Chassis;
    const btTransform& T = C.getCenterOfMassTransform();
    for (int I = 0; I < 3; ++I)
        H = HashDouble(H, T.getOrigin()[I]);
    for (int I = 0; I < 3; ++I)
        for (int J = 0; J < 3; ++J)
            H = HashDouble(H, T.getBasis()[I][J]);
    for (int I = 0; I < 3; ++I)
        H = HashDouble(HashDouble(H, C.getLinearVelocity()[I]), C.getAngularVelocity()[I]);
    H = HashDouble(H, TimeS);
    return Vehicle.StateHash(H, bWithFarm); // the runtime's whole state after the body's
}
} // namespace Acres::BulletHost
