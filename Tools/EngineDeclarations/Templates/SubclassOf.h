// Templates/SubclassOf.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

template <class T>
class TSubclassOf
{
public:
    TSubclassOf();
    TSubclassOf(UClass* From);
    operator UClass*() const;
};
