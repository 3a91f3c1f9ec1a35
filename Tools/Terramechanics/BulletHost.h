// BulletHost.h: the pawn's path through a real rigid-body engine (terramechanics drive --engine bullet). The chassis
// is a Bullet btRigidBody with the configuration's mass, centre of mass and inertia (VehicleMassProperties), the
// ground a btHeightfieldTerrainShape, each wheel's ground a rayTest down from above its hub; every physics step is the
// core's StepEngineVehicle (AcresEngineAdapter.h), the one the Unreal pawn runs on Chaos. This host implements only
// Bullet's calls. Docs/Engine.md, "The Bullet host".
#pragma once

#include "AcresEngineAdapter.h"
#include "DriveHost.h"

#include <memory>
#include <string>
#include <vector>

namespace Acres::BulletHost
{
/// --terrain: flat (z = 0), tilted:PITCH_PCT,ROLL_PCT (z = x PITCH/100 + y ROLL/100: the grade rises to +x, the side
/// slope to +y), or heightmap:FILE.u16 (Docs/Engine.md, "Heightmaps").
struct FTerrainSpec
{
    enum class EKind { Flat, Tilted, Heightmap } Kind = EKind::Flat;
    double PitchPct = 0.0, RollPct = 0.0;
    std::string File;
};
/// Parses --terrain TEXT; false with a message naming the option and the allowed values.
bool ParseTerrain(const std::string& Text, FTerrainSpec& Out, std::string& Error);
inline constexpr double MaxTiltPct = 60.0;     ///< [%] |PITCH_PCT|, |ROLL_PCT| (31 deg)

/// A grid of heights: Z[J * Width + I] at (OriginX + I CellM, OriginY + J CellM).
struct FHeightGrid
{
    int Width = 0, Height = 0;
    double CellM = 1.0, OriginXM = 0.0, OriginYM = 0.0;
    std::vector<double> Z;
    double At(int I, int J) const { return Z[static_cast<size_t>(J) * static_cast<size_t>(Width) + static_cast<size_t>(I)]; }
};
/// The .u16 heightmap (Docs/Engine.md): "AU16", uint16 width, uint16 height (2 .. 4097 points each), float32 cell
/// [m] (0.05 .. 100), float32 height scale [m per unit] (1e-6 .. 0.01), float32 origin x and y [m] (|.| <= 1e6), then
/// width x height little-endian uint16, rows of constant y from the origin's row; z = value x scale.
inline constexpr char U16Magic[4] = {'A', 'U', '1', '6'};
bool LoadU16Heightmap(const std::string& Path, FHeightGrid& Out, std::string& Error);
/// Writes one (the tests' bump, a tool's map); false with the reason.
bool SaveU16Heightmap(const std::string& Path, const FHeightGrid& Grid, double HeightScaleM, std::string& Error);
/// The grid of a terrain: a heightmap's own; flat and tilted over the box (MinX .. MaxX, MinY .. MaxY) in 8 m cells.
bool MakeTerrainGrid(const FTerrainSpec& Spec, double MinX, double MinY, double MaxX, double MaxY, FHeightGrid& Out,
                     std::string& Error);

struct FBulletWorld; // Bullet's objects (BulletHost.cpp)

/// The vehicle on Bullet. The runtime (wheels, ground, ruts into Farm, the farm's water) is the core's.
class FBulletHost final : public Host::IDrivenVehicle, public IAcresEngineBody, public IAcresEngineGround
{
public:
    /// Starts at rest on the ground under (X, Y) with heading YawRad, pitched and rolled as the ground under the
    /// wheels. Config, Map, Farm and Ground must outlive the host.
    FBulletHost(const FVehicleConfig& Config, const FMapFiles& Map, FAcresFarmRuntime* Farm,
                const Host::FHostOptions& Options, const FHeightGrid& Ground, double X, double Y, double YawRad);
    ~FBulletHost() override;

    void Step(const FDriveControls& Controls, double SteerRad, double DrawbarN = 0.0);

    // Host::IDrivenVehicle
    Host::FDrivenPose Pose() const override;
    double StepS() const override { return Options.DtS; }
    const FAcresVehicleRuntime& Runtime() const override { return Vehicle; }
    void DriveStep(const FDriveControls& C, double SteerRad, double DrawbarN) override { Step(C, SteerRad, DrawbarN); }
    uint64_t DriveStateHash() const override { return WholeStateHash(); }
    // IAcresEngineBody and IAcresEngineGround: Bullet's calls only.
    FEngineBodyPose ReadPose() const override;
    void AddForceAtCentreOfMass(const FCoreVector& ForceN) override;
    void AddTorque(const FCoreVector& TorqueNm) override;
    void ZeroVelocity() override;
    std::optional<double> TraceDownZM(double XM, double YM, double TopZM, double BottomZM) const override;

    /// The pose, velocities, wheel states, driveline, ruts (and the farm): the drive's state hash.
    uint64_t WholeStateHash(bool bWithFarm = true) const;
    FAcresVehicleRuntime Vehicle;
    FEngineStepResult LastStep;         ///< of the last Step
    double TimeS = 0.0;

private:
    Host::FHostOptions Options;
    std::unique_ptr<FBulletWorld> World;
};
} // namespace Acres::BulletHost
