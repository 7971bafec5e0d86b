#include "image/picture.h"

#include "core/huge_pages.h"

namespace illum {

Picture::Picture(int w, int h, Display d) {
    reshape(w, h, d);
}

void Picture::reshape(int w, int h, Display d) {
    const std::size_t count = std::size_t(w) * h;
    if (count > pixels.capacity()) {
        decltype(pixels) fresh;
        fresh.reserve(count); // allocated, not yet touched
        adviseHugePages(fresh.data(), count * sizeof(Rgb8));
        pixels.swap(fresh);
    }
    pixels.resize(count); // nothing written (UnsetAllocator)
    width = w;
    height = h;
    display = d;
}

void encodeInto(const Image& toned, Display display, Picture& into) {
    into.reshape(toned.width, toned.height, display);
    for (std::size_t i = 0; i < toned.pixels.size(); ++i)
        into.pixels[i] = encoded(toned.pixels[i], display);
}

} // namespace illum
