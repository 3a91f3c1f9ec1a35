// PhysicsEngine/BodyInstance.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "PhysicsProxy/SingleParticlePhysicsProxy.h"

struct FBodyInstance
{
    FPhysicsActorHandle& GetPhysicsActorHandle();
};
