// GameFramework/GameModeBase.h (stand-in, declarations only; see CoreMinimal.h): AGameModeBase as AAcresGameMode
// uses it.
#pragma once

#include "GameFramework/Pawn.h"
#include "Templates/SubclassOf.h"

class AController;

class AGameModeBase : public AActor
{
public:
    virtual void StartPlay();
    /// BlueprintNativeEvent SpawnDefaultPawnAtTransform: the native body.
    virtual APawn* SpawnDefaultPawnAtTransform_Implementation(AController* NewPlayer, const FTransform& SpawnTransform);
    UClass* GetDefaultPawnClassForController(AController* InController);

    TSubclassOf<APawn> DefaultPawnClass;
};
