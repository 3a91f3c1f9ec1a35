#include "LargePages.h"

#include <algorithm>
#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace Acres::Host
{
void* AllocateLargePages(size_t Bytes)
{
    if (Bytes > static_cast<size_t>(-1) - LargePageBytes)
        throw std::bad_alloc();
    const size_t Size = std::max<size_t>(1, (Bytes + LargePageBytes - 1) / LargePageBytes) * LargePageBytes;
    void* Data = std::aligned_alloc(LargePageBytes, Size);
    if (!Data)
        throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
    // Before the first touch, so the pages fault in large; a kernel without THP refuses, which changes nothing.
    (void)madvise(Data, Size, MADV_HUGEPAGE);
#endif
    return Data;
}

void FreeLargePages(void* Data) noexcept { std::free(Data); }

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
            FreeLargePages(Data);
        else
            ::operator delete(Data, Bytes, std::align_val_t{Alignment});
    }
    bool do_is_equal(const std::pmr::memory_resource& Other) const noexcept override { return this == &Other; }
};
#if defined(__SANITIZE_ADDRESS__)
constexpr bool bPooled = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool bPooled = false;
#else
constexpr bool bPooled = true;
#endif
#else
constexpr bool bPooled = true;
#endif
} // namespace

std::pmr::memory_resource& LargePageMemory()
{
    // Leaked on purpose: static containers destroyed after it would free into a destroyed pool.
    static FLargePageResource* const Upstream = new FLargePageResource;
    if constexpr (!bPooled)
        return *Upstream;
    static std::pmr::synchronized_pool_resource* const Pool =
        new std::pmr::synchronized_pool_resource(std::pmr::pool_options{4096, 8192}, Upstream);
    return *Pool;
}
} // namespace Acres::Host
