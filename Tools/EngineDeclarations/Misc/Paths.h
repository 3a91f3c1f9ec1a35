// Misc/Paths.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

class FPaths
{
public:
    static FString ProjectContentDir();
    static FString ProjectSavedDir();
    static bool IsRelative(const FString& InPath);
};
