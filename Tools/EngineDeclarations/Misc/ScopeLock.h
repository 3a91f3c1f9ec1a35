// Misc/ScopeLock.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "HAL/CriticalSection.h"

class FScopeLock
{
public:
    explicit FScopeLock(FCriticalSection* InSynchObject);
    ~FScopeLock();
};
