#include "LargePages.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace Acres::Host
{
namespace
{
size_t WholeLargePages(size_t Bytes)
{
    return std::max<size_t>(1, (Bytes + LargePageBytes - 1) / LargePageBytes) * LargePageBytes;
}
} // namespace

void* AllocateLargePages(size_t Bytes)
{
    if (Bytes > static_cast<size_t>(-1) - 2 * LargePageBytes)
        throw std::bad_alloc();
    const size_t Size = WholeLargePages(Bytes);
#if defined(__linux__)
    // A fresh mapping, not memory the heap used before: pages already touched stay small whatever madvise says. One
    // large page more than needed, then the ends cut off so that what is left starts on a large page.
    const size_t Mapped = Size + LargePageBytes;
    void* Raw = mmap(nullptr, Mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (Raw == MAP_FAILED)
        throw std::bad_alloc();
    const auto Start = reinterpret_cast<uintptr_t>(Raw);
    const uintptr_t Aligned = (Start + LargePageBytes - 1) & ~(uintptr_t{LargePageBytes} - 1);
    if (Aligned > Start)
        munmap(Raw, Aligned - Start);
    if (const size_t Tail = Start + Mapped - (Aligned + Size); Tail > 0)
        munmap(reinterpret_cast<void*>(Aligned + Size), Tail);
    // Before the first touch, so the pages fault in large; a kernel without THP refuses, which changes nothing.
    (void)madvise(reinterpret_cast<void*>(Aligned), Size, MADV_HUGEPAGE);
    return reinterpret_cast<void*>(Aligned);
#else
    void* Data = std::aligned_alloc(LargePageBytes, Size);
    if (!Data)
        throw std::bad_alloc();
    return Data;
#endif
}

void FreeLargePages(void* Data, size_t Bytes) noexcept
{
#if defined(__linux__)
    if (Data)
        munmap(Data, WholeLargePages(Bytes));
#else
    (void)Bytes;
    std::free(Data);
#endif
}

namespace
{
/// Large requests into large pages of their own, small ones (the pools' first chunks) to operator new.
class FLargePageResource final : public std::pmr::memory_resource
{
    void* do_allocate(size_t Bytes, size_t Alignment) override
    {
        if (Bytes >= LargePageMinBytes)
            return AllocateLargePages(Bytes);
        return ::operator new(Bytes, std::align_val_t{Alignment});
    }
    void do_deallocate(void* Data, size_t Bytes, size_t Alignment) override
    {
        if (Bytes >= LargePageMinBytes)
            FreeLargePages(Data, Bytes);
        else
            ::operator delete(Data, std::align_val_t{Alignment}); // unsized: clang 14 has no sized delete by default
    }
    bool do_is_equal(const std::pmr::memory_resource& Other) const noexcept override { return this == &Other; }
};
} // namespace

std::pmr::memory_resource& LargePageMemory()
{
    // Leaked on purpose: static containers destroyed after it would free into a destroyed pool.
    static FLargePageResource* const Upstream = new FLargePageResource;
    if constexpr (bAddressSanitizer)
        return *Upstream;
    static std::pmr::synchronized_pool_resource* const Pool =
        new std::pmr::synchronized_pool_resource(std::pmr::pool_options{4096, 8192}, Upstream);
    return *Pool;
}
} // namespace Acres::Host
