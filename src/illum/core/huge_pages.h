// Memory for the large arrays that are filled once and then read at random (the BVH's nodes,
// packs and build references): in 2 MiB pages where Linux grants them (transparent huge pages,
// asked for with madvise), so that filling them takes a page fault per 2 MiB instead of per
// 4 KiB, and reading them misses the TLB far less. Elsewhere, or for small arrays, ordinary
// memory. In: a size. Out: memory that std::vector can use.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace illum {

/// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with huge pages,
/// before anything touches them (a framebuffer of 1920 x 1080 floats is 24 MiB: 12 faults rather
/// than 6,000). Only advice: where transparent huge pages are off, or on another system, nothing
/// changes but the fault count.
void adviseHugePages(void* data, std::size_t bytes);

/// At least `bytes` of memory aligned to a cache line (64 bytes), its whole 2 MiB pages in huge
/// pages where the kernel grants them. Never null (throws std::bad_alloc). Free it with
/// freeLarge.
void* allocateLarge(std::size_t bytes);
void freeLarge(void* p) noexcept;

/// An allocator for std::vector whose blocks come from allocateLarge.
template <class T> struct HugePageAllocator {
    static_assert(alignof(T) <= 64, "allocateLarge aligns to a cache line only");
    using value_type = T;
    HugePageAllocator() = default;
    template <class U> HugePageAllocator(const HugePageAllocator<U>&) {}
    T* allocate(std::size_t n) {
        if (n > std::size_t(-1) / sizeof(T))
            throw std::bad_array_new_length();
        return static_cast<T*>(allocateLarge(n * sizeof(T)));
    }
    void deallocate(T* p, std::size_t) noexcept { freeLarge(p); }
    template <class U> bool operator==(const HugePageAllocator<U>&) const { return true; }
};

/// A vector for large arrays.
template <class T> using LargeVector = std::vector<T, HugePageAllocator<T>>;

} // namespace illum
