// HAL/CriticalSection.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

class FCriticalSection
{
public:
    FCriticalSection();
    ~FCriticalSection();
    void Lock();
    void Unlock();
};
