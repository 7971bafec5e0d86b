#include "core/huge_pages.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace illum {

namespace {

constexpr std::size_t kHugePage = std::size_t(1) << 21;

// A block this large is worth its own huge pages; below, the rounding would waste too much.
bool large(std::size_t bytes) {
    return bytes >= 4 * kHugePage;
}

} // namespace

void* allocateLarge(std::size_t bytes) {
    if (!large(bytes))
        return ::operator new(bytes);
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p)
        throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    madvise(p, rounded, MADV_HUGEPAGE); // a hint: where refused, the pages stay 4 KiB
#endif
    return p;
}

void freeLarge(void* p, std::size_t bytes) noexcept {
    if (!large(bytes))
        ::operator delete(p);
    else
        std::free(p);
}

} // namespace illum
