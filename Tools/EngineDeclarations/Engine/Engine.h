// Engine/Engine.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "CoreMinimal.h"

struct FVector2D
{
    double X, Y;
    FVector2D(double InX, double InY);
};

class UEngine : public UObject
{
public:
    /// Shows DebugMessage on screen for TimeToDisplay seconds; a message with the same Key replaces the last one.
    void AddOnScreenDebugMessage(uint64 Key, float TimeToDisplay, FColor DisplayColor, const FString& DebugMessage,
                                 bool bNewerOnTop = true, const FVector2D& TextScale = FVector2D(1.0, 1.0));
};
extern UEngine* GEngine;
