// Misc/Parse.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

struct FParse
{
    /// Finds Match (e.g. "-VehicleConfig=") in Stream and reads the value after it.
    static bool Value(const TCHAR* Stream, const TCHAR* Match, FString& Value, bool bShouldStopOnSeparator = true);
};
