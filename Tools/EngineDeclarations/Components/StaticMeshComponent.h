// Components/StaticMeshComponent.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "Components/PrimitiveComponent.h"

class UMeshComponent : public UPrimitiveComponent
{
};
class UStaticMeshComponent : public UMeshComponent
{
};
