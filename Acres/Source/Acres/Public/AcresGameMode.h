// AcresGameMode.h: the minimal game mode of the Acres plugin (Docs/Engine.md, "Install"). It owns the farm shared by
// the game's vehicles, steps its water every second of game time, hands the farm to each vehicle pawn with SetFarm
// before the pawn's BeginPlay (the placed ones in StartPlay, the spawned default pawn by a deferred spawn), and makes
// AAcresVehiclePawn the default pawn. Glue only: the farm is the core's (MakeVehicleFarm, FAcresFarmRuntime::Advance).
// Thread rule (Docs/Engine.md, "Threads"): the physics thread owns the farm, as it owns each pawn's runtime. The
// pawns press their ruts into it and read it in their physics steps, so the game mode steps the water in its own
// physics step (AsyncPhysicsTickActor, on the same thread, one callback after another), never on the game thread.
#pragma once

#include "CoreMinimal.h"
#include "GameFramework/GameModeBase.h"
#include "Templates/UniquePtr.h"

#include "AcresConfig.h"
#include "AcresFarmRuntime.h"
#include "AcresWheelGround.h"

#include "AcresGameMode.generated.h"

UCLASS()
class ACRES_API AAcresGameMode : public AGameModeBase
{
    GENERATED_BODY()

public:
    AAcresGameMode();

    /// Builds the farm, then hands it to every vehicle pawn of the level before their BeginPlay.
    virtual void StartPlay() override;
    /// Advances the farm's water model every FarmStepS of simulated time (the physics thread).
    virtual void AsyncPhysicsTickActor(float DeltaTime, float SimTime) override;
    /// The default pawn, spawned deferred so that SetFarm comes before its BeginPlay.
    virtual APawn* SpawnDefaultPawnAtTransform_Implementation(AController* NewPlayer,
                                                               const FTransform& SpawnTransform) override;

    /// The configuration whose soil block and fields menu the farm uses (the pawns' own: relative to Content).
    UPROPERTY(EditAnywhere, BlueprintReadOnly, Category = "Acres")
    FString ConfigPath = TEXT("Simulation/tractor.json");
    /// The map folder, relative to Content or absolute.
    UPROPERTY(EditAnywhere, BlueprintReadOnly, Category = "Acres")
    FString MapFolder = TEXT("Simulation/ACRE");
    /// [s] the farm's water step (the runtime's default, FRuntimeOptions::FarmStepS).
    UPROPERTY(EditAnywhere, BlueprintReadOnly, Category = "Acres")
    float FarmStepS = 1.0f;

    Acres::FAcresFarmRuntime* Farm() const { return OwnedFarm.Get(); }

private:
    bool BuildFarm();
    Acres::FVehicleConfig Config;
    Acres::FMapFiles Map;
    TUniquePtr<Acres::FAcresFarmRuntime> OwnedFarm;
    double FarmClockS = 0.0;
};
