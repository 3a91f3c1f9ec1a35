// Engine/World.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

class AActor;
class APawn;
enum class ESpawnActorCollisionHandlingMethod : uint8 { Undefined, AlwaysSpawn };

enum ECollisionChannel : int { ECC_WorldStatic = 0, ECC_WorldDynamic = 1, ECC_Visibility = 2 };

struct FHitResult
{
    FVector ImpactPoint; ///< [cm] world
};
struct FCollisionQueryParams
{
    FCollisionQueryParams(FName InTraceTag, bool bInTraceComplex = false, const AActor* InIgnoreActor = nullptr);
};
struct FCollisionResponseParams
{
    FCollisionResponseParams();
    static const FCollisionResponseParams DefaultResponseParam;
};

class UWorld : public UObject
{
public:
    bool LineTraceSingleByChannel(FHitResult& OutHit, const FVector& Start, const FVector& End,
                                  ECollisionChannel TraceChannel,
                                  const FCollisionQueryParams& Params = FCollisionQueryParams(FName()),
                                  const FCollisionResponseParams& ResponseParam =
                                      FCollisionResponseParams::DefaultResponseParam) const;
    /// An actor spawned without BeginPlay until AActor::FinishSpawning.
    template <class T>
    T* SpawnActorDeferred(UClass* Class, const FTransform& Transform, AActor* Owner = nullptr,
                          APawn* Instigator = nullptr,
                          ESpawnActorCollisionHandlingMethod CollisionHandlingOverride =
                              ESpawnActorCollisionHandlingMethod::Undefined);
};
