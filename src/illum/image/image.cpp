#include "image/image.h"

#include "core/huge_pages.h"

namespace illum {

Image::Image(int w, int h, Colour fill) : width(w), height(h) {
    const std::size_t count = std::size_t(w) * h;
    pixels.reserve(count); // allocated, not yet touched
    adviseHugePages(pixels.data(), count * sizeof(Colour));
    pixels.assign(count, fill);
}

} // namespace illum
