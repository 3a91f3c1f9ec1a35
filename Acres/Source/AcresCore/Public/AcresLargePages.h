// AcresLargePages.h: memory for what a fleet reads all over the map each step (the farm's per-cell grids, the
// vehicles' hosts), in 2 MiB pages where the OS offers them. 1,000 vehicles read five grid cells each in as many
// 4 KiB pages and 7 KB of state in two more, more pages than the TLB holds, so each read would first walk the page
// table (Docs/Performance.md, "Large pages"). Only where the memory lies changes; no result depends on it.
#pragma once

#include <cstddef>
#include <memory_resource>
#include <new>
#include <vector>

namespace Acres
{
inline constexpr size_t LargePageBytes = size_t{2} << 20; ///< [B] a transparent huge page on x86-64 Linux
/// Requests from this size on go whole into large pages; smaller ones come from pools carved out of them.
inline constexpr size_t LargePageMinBytes = size_t{1} << 20;

/// At least Bytes, rounded up to whole large pages and aligned to one, advised for transparent huge pages on Linux
/// (madvise before the first touch; elsewhere, or where the kernel refuses, plain aligned memory). Throws
/// std::bad_alloc. Freed by FreeLargePages.
void* AllocateLargePages(size_t Bytes);
void FreeLargePages(void* Data) noexcept;

/// The process's large-page memory: pools of blocks up to 8 KiB (a vehicle's host) whose chunks grow
/// into large pages, and larger requests in large pages of their own (std::pmr::synchronized_pool_resource over
/// AllocateLargePages). Thread-safe; never destroyed, so a static container may free into it at exit.
std::pmr::memory_resource& LargePageMemory();

/// A stateless standard allocator on LargePageMemory (all instances equal, so containers copy and move as usual).
template <class T>
struct TLargePageAllocator
{
    using value_type = T;
    TLargePageAllocator() noexcept = default;
    template <class U>
    TLargePageAllocator(const TLargePageAllocator<U>&) noexcept
    {
    }
    T* allocate(size_t Count)
    {
        if (Count > static_cast<size_t>(-1) / sizeof(T))
            throw std::bad_array_new_length();
        return static_cast<T*>(LargePageMemory().allocate(Count * sizeof(T), alignof(T)));
    }
    void deallocate(T* Data, size_t Count) noexcept { LargePageMemory().deallocate(Data, Count * sizeof(T), alignof(T)); }
    template <class U>
    bool operator==(const TLargePageAllocator<U>&) const noexcept
    {
        return true;
    }
};
template <class T>
using TLargePageVector = std::vector<T, TLargePageAllocator<T>>;
} // namespace Acres
