#include "core/huge_pages.h"

#include <cstdint>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace illum {

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t(1) << 21;
constexpr std::uintptr_t kLine = 64; // every block starts a cache line

} // namespace

void adviseHugePages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const auto address = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (address + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t end = (address + bytes) & ~(kHugePage - 1);
    if (end > first)
        madvise(reinterpret_cast<void*>(first), end - first, MADV_HUGEPAGE);
#endif
}

// The block comes from the ordinary operator new (so that whoever counts the heap counts it),
// kLine more than asked, aligned up within it; the pointer operator new gave sits just before
// the aligned block. The whole 2 MiB pages inside it are marked for huge pages before anything
// touches them: the kernel then backs each with one page (or, where it cannot, with small ones).
void* allocateLarge(std::size_t bytes) {
    if (bytes > std::size_t(-1) - kLine)
        throw std::bad_alloc();
    auto* block = static_cast<unsigned char*>(::operator new(bytes + kLine));
    const auto address = (reinterpret_cast<std::uintptr_t>(block) + kLine) & ~(kLine - 1);
    auto* aligned = reinterpret_cast<unsigned char*>(address);
    std::memcpy(aligned - sizeof(void*), &block, sizeof(void*));
    adviseHugePages(aligned, bytes);
    return aligned;
}

void freeLarge(void* p) noexcept {
    if (!p)
        return;
    void* block;
    std::memcpy(&block, static_cast<unsigned char*>(p) - sizeof(void*), sizeof(void*));
    ::operator delete(block);
}

} // namespace illum
