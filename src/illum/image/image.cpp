#include "image/image.h"

#include <algorithm>

#include "core/huge_pages.h"

namespace illum {

Image::Image(int w, int h, Colour fill) : Image(unset(w, h)) {
    std::fill(pixels.begin(), pixels.end(), fill);
}

Image Image::unset(int w, int h) {
    Image image;
    image.width = w;
    image.height = h;
    const std::size_t count = std::size_t(w) * h;
    image.pixels.reserve(count); // allocated, not yet touched
    adviseHugePages(image.pixels.data(), count * sizeof(Colour));
    image.pixels.resize(count); // nothing written (UnsetAllocator)
    return image;
}

} // namespace illum
