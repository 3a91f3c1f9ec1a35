// GameFramework/Pawn.h (stand-in, declarations only; see CoreMinimal.h): AActor and APawn as the pawn uses them.
#pragma once

#include "Components/PrimitiveComponent.h"

class UInputComponent;
class UWorld;

struct FActorTickFunction
{
    uint8 bCanEverTick : 1;
};

class AActor : public UObject
{
public:
    virtual void BeginPlay();
    virtual void Tick(float DeltaSeconds);
    /// Called every physics step when bAsyncPhysicsTickEnabled (UE 5.1 and later).
    virtual void AsyncPhysicsTickActor(float DeltaTime, float SimTime);
    void SetActorTickEnabled(bool bEnabled);
    /// Ends a deferred spawn (UWorld::SpawnActorDeferred): runs the construction scripts and BeginPlay.
    void FinishSpawning(const FTransform& Transform, bool bIsDefaultTransform = false);
    FVector GetActorLocation() const;
    virtual UWorld* GetWorld() const;

    FActorTickFunction PrimaryActorTick;
    uint8 bAsyncPhysicsTickEnabled : 1;
    USceneComponent* RootComponent;
};

class APawn : public AActor
{
public:
    virtual void SetupPlayerInputComponent(UInputComponent* PlayerInputComponent);
};
