// EngineUtils.h (stand-in, declarations only; see CoreMinimal.h): TActorIterator.
#pragma once

#include "CoreMinimal.h"

class UWorld;

template <typename ActorType>
class TActorIterator
{
public:
    explicit TActorIterator(const UWorld* InWorld);
    explicit operator bool() const;
    ActorType* operator*() const;
    ActorType* operator->() const;
    TActorIterator& operator++();
};
