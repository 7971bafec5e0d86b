// The image: linear float RGB, row 0 at the top, as every visibility algorithm produces it.
// In: colours from the renderers. Out: pixels for tone mapping and PNG encoding.
#pragma once

#include <vector>

#include "core/types.h"
#include "core/unset_allocator.h"

namespace illum {

/// A width x height grid of linear RGB colours; pixel (x, y) has its centre at (x+0.5, y+0.5).
struct Image {
    int width = 0;
    int height = 0;
    std::vector<Colour, UnsetAllocator<Colour>> pixels;

    Image() = default;
    /// Every pixel `fill`. A large image's memory is asked for in huge pages where the system
    /// offers them (core/huge_pages.h), so that its first touch costs a few page faults, not
    /// thousands.
    Image(int w, int h, Colour fill = Colour(0));
    /// Every pixel unset, for a renderer that writes each one before anything reads it (the tile
    /// renderer: its tiles cover the image, each pixel in one tile), so that the memory is not
    /// written twice. Huge pages as above.
    static Image unset(int w, int h);
    Colour& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
    const Colour& at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
};

} // namespace illum
