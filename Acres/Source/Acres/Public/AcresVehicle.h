// AcresVehicle.h: the vehicle pawn. Glue between the engine and the engine-free core: each physics step is the core's
// StepEngineVehicle (AcresEngineAdapter.h, the Bullet host's too) on the Chaos body, whose engine calls (read the pose,
// add a force and a torque, zero the velocity) the pawn implements with the conversions of AcresEngineBoundary.h; the
// runtime (FAcresVehicleRuntime: ground, wheels, standstill hold, forces, ruts, the farm's water) does the rest. The
// mass properties come from the config (VehicleMassProperties). It decides nothing itself. The engine calls it makes: Docs/Engine.md. CI compiles it against the
// declaration-only stand-ins of Tools/EngineDeclarations (the target AcresPawnSyntax).
#pragma once

#include "CoreMinimal.h"
#include "GameFramework/Pawn.h"
#include "HAL/CriticalSection.h"
#include "Templates/UniquePtr.h"

#include "AcresConfig.h"
#include "AcresFarmRuntime.h"
#include "AcresSessionLog.h"
#include "AcresVehicleRuntime.h"
#include "AcresVehicleSnapshot.h"
#include "AcresWheelGround.h"

#include <array>
#include <string>

#include "AcresVehicle.generated.h"

class UStaticMeshComponent;

UCLASS()
class ACRES_API AAcresVehiclePawn : public APawn
{
    GENERATED_BODY()

public:
    AAcresVehiclePawn();

    virtual void BeginPlay() override;
    virtual void Tick(float DeltaSeconds) override;
    virtual void SetupPlayerInputComponent(UInputComponent* Input) override;
    /// The physics step (bAsyncPhysicsTickEnabled; the project's fixed step of 1/120 s, Docs/Engine.md).
    virtual void AsyncPhysicsTickActor(float DeltaTime, float SimTime) override;

    /// The vehicle configuration, relative to the project's Content folder or absolute. -VehicleConfig= overrides it.
    UPROPERTY(EditAnywhere, BlueprintReadOnly, Category = "Acres")
    FString ConfigPath = TEXT("Simulation/tractor.json");
    /// The map folder (surface_polygons.json, soil_units.u8, soils.json), relative to Content or absolute.
    UPROPERTY(EditAnywhere, BlueprintReadOnly, Category = "Acres")
    FString MapFolder = TEXT("Simulation/ACRE");
    /// The front wheels' steering lock at full steering input [deg] (input mapping; the route follower's is 34 deg).
    UPROPERTY(EditAnywhere, BlueprintReadWrite, Category = "Acres")
    float MaxSteerAngleDeg = 34.0f;
    /// One on-screen line per wheel: surface, soil class, theta, cone index, sinkage, slip.
    UPROPERTY(EditAnywhere, BlueprintReadWrite, Category = "Acres")
    bool bShowWheelDebug = true;
    /// The session log (Docs/Outputs.md, "Session log columns"), relative to the project's Saved folder or absolute;
    /// empty: none. Written on the game thread from the physics step's snapshots.
    UPROPERTY(EditAnywhere, BlueprintReadOnly, Category = "Acres")
    FString SessionLogPath = TEXT("Acres/session.csv");
    /// Session log rows per second per wheel (at most one per published physics step).
    UPROPERTY(EditAnywhere, BlueprintReadOnly, Category = "Acres")
    float SessionLogHz = 10.0f;
    /// The chassis: the simulated rigid body the wheel forces act on.
    UPROPERTY(VisibleAnywhere, BlueprintReadOnly, Category = "Acres")
    UStaticMeshComponent* Chassis = nullptr;

    /// The farm shared by the game's vehicles (owned and advanced by the game mode). Call before BeginPlay; without
    /// one the pawn builds its own farm of the map and steps its water.
    void SetFarm(Acres::FAcresFarmRuntime* InFarm) { SharedFarm = InFarm; }
    /// A reset of the game: the vehicle's own ruts are cleared (the farm keeps its ruts).
    void ResetRuts();

    /// The surface template at a contact point (spec, AAcresVehiclePawn::SampleSurface): the core's SampleSurface with
    /// the vehicle's surface choice. The physics step selects through the runtime (GroundUnderWheel), which calls it.
    /// These three are game-thread calls: they read only what the physics thread never writes (the map, the soil
    /// selection, the game thread's copy of the surface choice), and nothing before the vehicle loaded.
    Acres::FSurfaceSelection SampleSurface(const FVector& ContactPointCm) const;
    /// The soil class at a contact point (spec, SoilLibraryClassAt) and its texture group (SoilTextureAt).
    const Acres::FSoilClass* SoilLibraryClassAt(const FVector& ContactPointCm) const;
    TOptional<Acres::ESoilTexture> SoilTextureAt(const FVector& ContactPointCm) const;

private:
    void SelectSurfaceKey(int32 Key);       // keys 0 (mapped) to 6 (templates 0 .. 5)
    template <int32 Key>
    void OnSurfaceKey() { SelectSurfaceKey(Key); }
    void OnThrottle(float Value);
    void OnBrake(float Value);
    void OnSteer(float Value);
    void OnGearUp();
    void OnGearDown();
    FString ContentPath(const FString& Path) const;
    bool LoadVehicle();                     // config, map, farm, runtime; false (logged) on bad input
    void RefuseStart(const std::string& Error); // the error on screen and in the log; the vehicle does not start
    void TraceGround();                     // the ground height under each wheel, on the game thread
    void WriteSessionLog();                 // the snapshot's rows at SessionLogHz, on the game thread

    Acres::FVehicleConfig Config;
    Acres::FMapFiles Map;
    Acres::FAcresFarmRuntime* SharedFarm = nullptr;     // the game mode's; nullptr without one
    TUniquePtr<Acres::FAcresFarmRuntime> OwnFarm;        // the pawn's own farm when none is shared
    TUniquePtr<Acres::FAcresVehicleRuntime> Runtime;

    // Shared between the game thread (input, traces, debug lines) and the physics thread, under Lock.
    mutable FCriticalSection Lock;
    Acres::FDriveControls Controls;
    double SteerInput = 0.0;                            // [-1, 1]
    TOptional<Acres::FSurfaceChoice> PendingChoice;     // a key pressed since the last physics step
    std::array<double, Acres::WheelCount> GroundZM{};   // [m] core frame, from TraceGround
    bool bInertiaSet = false;                           // physics thread: the config's inertia is on the body
    Acres::FSurfaceChoice ShownChoice;                  // the game thread's copy of the surface choice (SampleSurface)

    // The thread rule (AcresVehicleSnapshot.h): the physics thread owns Runtime; the game thread reads Shown only.
    Acres::FVehicleSnapshotChannel Snapshot;            // published by the runtime at the end of each physics step
    Acres::FVehicleSnapshot Shown;                      // game thread: the latest snapshot read
    Acres::FAcresSessionLogFile SessionLog;             // game thread
    double NextLogS = 0.0;                              // [s] simulated time of the next session log row
};
