// Components/PrimitiveComponent.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

struct FBodyInstance;

class UActorComponent : public UObject
{
};
class USceneComponent : public UActorComponent
{
};
class UPrimitiveComponent : public USceneComponent
{
public:
    virtual void SetSimulatePhysics(bool bSimulate);
    virtual FBodyInstance* GetBodyInstance(FName BoneName = NAME_None, bool bGetWelded = true,
                                           int32 Index = INDEX_NONE) const;
};
