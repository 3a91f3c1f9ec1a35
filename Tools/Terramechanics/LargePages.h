// LargePages.h: the headless host's memory for the vehicles' states, in 2 MiB pages where the OS offers them. A fleet
// of 1,000 reads 7.8 MB of host state in every step, one vehicle after the other: in 4 KiB pages that is 1,900 pages,
// which with the ground the wheels stand on is more than the TLB holds, so reads would wait for page walks
// (Docs/Performance.md, "Large pages"). Only where the memory lies changes; no result depends on it. The game's pawn
// has the engine's allocator instead.
#pragma once

#include <cstddef>
#include <memory_resource>

namespace Acres::Host
{
inline constexpr size_t LargePageBytes = size_t{2} << 20; ///< [B] a transparent huge page on x86-64 Linux
/// Requests from this size on go whole into large pages; smaller ones come from pools carved out of them.
inline constexpr size_t LargePageMinBytes = size_t{1} << 20;

/// Built with AddressSanitizer: LargePageMemory then allocates each block on its own, so that an overrun is caught.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool bAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool bAddressSanitizer = true;
#else
inline constexpr bool bAddressSanitizer = false;
#endif
#else
inline constexpr bool bAddressSanitizer = false;
#endif

/// At least Bytes, rounded up to whole large pages and aligned to one: on Linux a fresh mapping advised for
/// transparent huge pages before its first touch (where the kernel refuses, plain pages); elsewhere aligned memory.
/// Throws std::bad_alloc. Freed by FreeLargePages with the same Bytes.
void* AllocateLargePages(size_t Bytes);
void FreeLargePages(void* Data, size_t Bytes) noexcept;

/// The host's large-page memory: pools of blocks up to 8 KiB (a host is 7.8 KB) whose chunks grow into large pages,
/// larger requests in large pages of their own (std::pmr::synchronized_pool_resource over AllocateLargePages).
/// Thread-safe; never destroyed, so a static object may free into it at exit. Under AddressSanitizer every block
/// is allocated on its own, so that an overrun is caught.
std::pmr::memory_resource& LargePageMemory();
} // namespace Acres::Host
