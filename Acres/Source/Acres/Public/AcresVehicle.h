// AcresVehicle.h: the vehicle pawn. Glue between the engine and the engine-free core: it reads the wheel contacts
// from the engine, asks the core for the ground (SampleSurface, SoilLibraryClassAt), steps the wheels (StepWheels)
// and writes the forces back. It decides nothing itself. Not compiled in this repository (no engine here).
#pragma once

#include "CoreMinimal.h"
#include "GameFramework/Pawn.h"

#include "AcresConfig.h"
#include "AcresFarmRuntime.h"
#include "AcresVehicleStep.h"
#include "AcresWheelGround.h"

#include "AcresVehicle.generated.h"

UCLASS()
class ACRES_API AAcresVehiclePawn : public APawn
{
    GENERATED_BODY()

public:
    AAcresVehiclePawn();

    virtual void BeginPlay() override;
    virtual void Tick(float DeltaSeconds) override;
    virtual void SetupPlayerInputComponent(UInputComponent* Input) override;

    /// The surface template of a wheel at a contact point (spec, SampleSurface): a call into the core.
    Acres::FSurfaceSelection SampleSurface(const FVector& ContactPointCm) const;
    /// The soil class at a contact point (spec, SoilLibraryClassAt) and its texture group (SoilTextureAt).
    const Acres::FSoilClass* SoilLibraryClassAt(const FVector& ContactPointCm) const;
    TOptional<Acres::ESoilTexture> SoilTextureAt(const FVector& ContactPointCm) const;

    /// The physics step at 120 Hz (substepped by the engine).
    void AsyncPhysicsStep(float DtSeconds);

private:
    void SelectSurfaceKey(int32 Key);   // keys 0 (mapped) to 6

    Acres::FVehicleConfig Config;
    Acres::FMapFiles Map;
    Acres::FAcresFarmRuntime* Farm = nullptr;   // owned by the game mode; nullptr without a farm
    Acres::FRutMap OwnRuts;                     // the vehicle's ruts without a farm; cleared on reset
    Acres::FGroundContext Ground;
    Acres::FVehicleWheels Wheels;
    Acres::FWheelStepOutput Last;
    std::array<Acres::FWheelGround, Acres::WheelCount> WheelGround;
    std::array<Acres::FSoilInputs, Acres::WheelCount> SoilInputs;
    Acres::FDriveControls Controls;
    TArray<FVector> WheelContactCm;             // from the engine's wheel traces
};
