// The picture: 8 bits a channel, row 0 at the top, each value a toned colour encoded for a
// display, as a PNG or a window's frame holds it.
// In: toned colours (or a renderer that writes the codes itself). Out: bytes for the PNG writer.
#pragma once

#include <cstdint>
#include <vector>

#include "core/unset_allocator.h"
#include "image/image.h"
#include "image/tone.h"

namespace illum {

/// One pixel's 8-bit codes, in the order a PNG row stores them.
struct Rgb8 {
    std::uint8_t r, g, b;
    friend bool operator==(Rgb8, Rgb8) = default;
};
static_assert(sizeof(Rgb8) == 3, "a picture's row is its pixels' bytes, 3 a pixel");

/// encode() of each channel of a toned colour.
inline Rgb8 encoded(Colour toned, Display display) {
    return {encode(toned.r, display), encode(toned.g, display), encode(toned.b, display)};
}

/// A width x height grid of 8-bit RGB codes for `display`. Rendering into the same picture again
/// (renderPicture) keeps its memory where it is large enough, as a window's frame is kept from
/// one frame to the next: its pages are faulted in once, not every frame.
struct Picture {
    int width = 0;
    int height = 0;
    Display display = Display::Linear;
    std::vector<Rgb8, UnsetAllocator<Rgb8>> pixels;

    Picture() = default;
    /// Every pixel unset: for a renderer that writes each one.
    Picture(int w, int h, Display d);
    /// Makes the picture w x h for `d`, its pixels unset; no allocation where the memory it holds
    /// is already large enough. Huge pages as Image's, where it allocates.
    void reshape(int w, int h, Display d);
    Rgb8& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
    const Rgb8& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
    /// Row y's bytes, R G B per pixel, as png_write_row takes them.
    const std::uint8_t* row(int y) const {
        return reinterpret_cast<const std::uint8_t*>(&at(0, y));
    }
};

/// `into` reshaped to the toned image's size for `display`, each pixel the image's encoded().
void encodeInto(const Image& toned, Display display, Picture& into);

} // namespace illum
