// AcresFastStorage.h: the object in a public holder's fixed bytes (FVehicleStepScratch, FRutCursor): a
// fast path's cache whose type only the core's private headers define. The holder is alignas(8) unsigned char
// Bytes[sizeof(T)], its constructor makes the T (out of line, where T is known), and a copy copies the bytes (T is
// trivially copyable), so the holder stays a plain value of the same size and bits.
#pragma once

#include <cstddef>
#include <new>
#include <type_traits>

namespace Acres
{
template <class T, size_t Size>
T& StoredAs(unsigned char (&Bytes)[Size])
{
    static_assert(sizeof(T) == Size && alignof(T) <= 8 && std::is_trivially_copyable_v<T>);
    return *std::launder(reinterpret_cast<T*>(Bytes));
}
template <class T, size_t Size>
const T& StoredAs(const unsigned char (&Bytes)[Size])
{
    static_assert(sizeof(T) == Size && alignof(T) <= 8 && std::is_trivially_copyable_v<T>);
    return *std::launder(reinterpret_cast<const T*>(Bytes));
}
/// Makes a fresh T in a holder's bytes (its constructor).
template <class T, size_t Size>
void MakeStored(unsigned char (&Bytes)[Size])
{
    static_assert(sizeof(T) == Size && alignof(T) <= 8 && std::is_trivially_copyable_v<T>);
    ::new (static_cast<void*>(Bytes)) T{};
}
} // namespace Acres
