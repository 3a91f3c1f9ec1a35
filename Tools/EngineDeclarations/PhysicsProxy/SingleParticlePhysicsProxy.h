// PhysicsProxy/SingleParticlePhysicsProxy.h (stand-in, declarations only; see CoreMinimal.h): the Chaos physics-thread
// view of a rigid body, as AsyncPhysicsTickActor reads and drives it.
#pragma once

#include "CoreMinimal.h"

namespace Chaos
{
using FVec3 = FVector;      // UE5: TVector<FReal, 3>, FReal = double
using FRotation3 = FQuat;   // UE5: TRotation<FReal, 3>, a quaternion
struct FVec3f               // UE5: TVec3<FRealSingle>, the inertia's type
{
    FVec3f(float InX, float InY, float InZ);
};

class FRigidBodyHandle_Internal
{
public:
    const FVec3& X() const;             ///< [cm] the particle's position (the actor's origin)
    const FRotation3& R() const;        ///< its rotation
    const FVec3& V() const;             ///< [cm/s] linear velocity, world
    const FVec3& W() const;             ///< [rad/s] angular velocity, world
    const FVec3& CenterOfMass() const;  ///< [cm] in the body's frame
    void AddForce(const FVec3& Force, bool bInvalidate = true);   ///< [kg cm/s^2] at the centre of mass
    void AddTorque(const FVec3& Torque, bool bInvalidate = true); ///< [kg cm^2/s^2]
    void SetV(const FVec3& V, bool bInvalidate = true);
    void SetW(const FVec3& W, bool bInvalidate = true);
    void SetI(const FVec3f& InI);       ///< [kg cm^2] principal moments, in the mass frame
    void SetInvI(const FVec3f& InInvI);
};

class FSingleParticlePhysicsProxy
{
public:
    FRigidBodyHandle_Internal* GetPhysicsThreadAPI();
};
} // namespace Chaos

using FPhysicsActorHandle = Chaos::FSingleParticlePhysicsProxy*;
