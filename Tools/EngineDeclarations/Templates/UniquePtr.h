// Templates/UniquePtr.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

template <typename T>
class TUniquePtr
{
public:
    TUniquePtr();
    TUniquePtr(TUniquePtr&& Other);
    TUniquePtr& operator=(TUniquePtr&& Other);
    ~TUniquePtr();
    T* Get() const;
    void Reset(T* NewPtr = nullptr);
    T* operator->() const;
    T& operator*() const;
    explicit operator bool() const;
};
template <typename T, typename... TArgs>
TUniquePtr<T> MakeUnique(TArgs&&... Args);
