// Components/InputComponent.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

#include "Components/PrimitiveComponent.h"

struct FKey
{
    FKey(const TCHAR* InName);
};
struct EKeys
{
    static const FKey Zero, One, Two, Three, Four, Five, Six, E, Q;
};
enum EInputEvent { IE_Pressed = 0, IE_Released = 1, IE_Repeat = 2 };
struct FInputKeyBinding;
struct FInputAxisBinding;

class UInputComponent : public UActorComponent
{
public:
    /// Calls Object->Func() when Key sees KeyEvent.
    template <class UserClass>
    FInputKeyBinding& BindKey(const FKey Key, const EInputEvent KeyEvent, UserClass* Object, void (UserClass::*Func)());
    /// Calls Object->Func(Value) every frame with the axis mapping's value.
    template <class UserClass>
    FInputAxisBinding& BindAxis(const FName AxisName, UserClass* Object, void (UserClass::*Func)(float));
};
