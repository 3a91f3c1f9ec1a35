// Misc/CommandLine.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

struct FCommandLine
{
    static const TCHAR* Get();
};
