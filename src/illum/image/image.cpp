#include "image/image.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include <cstdint>

namespace illum {

namespace {

// Asks Linux to back the whole 2 MiB pages inside [data, data + bytes) with huge pages (a
// framebuffer of 1920 x 1080 floats is 24 MiB: 12 faults rather than 6,000). Only advice: where
// transparent huge pages are off, or on another system, nothing changes but the fault count.
void adviseHugePages([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
    if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

} // namespace

Image::Image(int w, int h, Colour fill) : width(w), height(h) {
    const std::size_t count = std::size_t(w) * h;
    pixels.reserve(count); // allocated, not yet touched
    adviseHugePages(pixels.data(), count * sizeof(Colour));
    pixels.assign(count, fill);
}

} // namespace illum
