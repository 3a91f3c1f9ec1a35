// Components/PrimitiveComponent.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

struct FBodyInstance;

class UActorComponent : public UObject
{
};
class USceneComponent : public UActorComponent
{
public:
    const FTransform& GetComponentTransform() const;
};
class UPrimitiveComponent : public USceneComponent
{
public:
    virtual void SetSimulatePhysics(bool bSimulate);
    virtual FBodyInstance* GetBodyInstance(FName BoneName = NAME_None, bool bGetWelded = true,
                                           int32 Index = INDEX_NONE) const;
    virtual void SetMassOverrideInKg(FName BoneName = NAME_None, float MassInKg = 1.f, bool bOverrideMass = true);
    void SetCenterOfMass(FVector CenterOfMassOffset, FName BoneName = NAME_None); ///< [cm] offset from the computed
    FVector GetCenterOfMass(FName BoneName = NAME_None) const;                   ///< [cm] world
};
