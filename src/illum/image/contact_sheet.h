// Contact sheets: images side by side, each with a caption under it.
// In: toned images and their captions. Out: one image for the user to read.
#pragma once

#include <string>
#include <vector>

#include "image/image.h"
#include "image/text.h"

namespace illum {

struct Captioned {
    Image image;                    // toned, values in [0, 1]
    std::vector<std::string> lines; // caption, first line larger
};

/// A caption line as drawn: `text`, or its start and "...", at `height` pixels.
struct CaptionLine {
    std::string text;
    int height;
};

/// `text` made to fit `width` pixels, so that no caption reaches into the next cell: at
/// `height` if it fits, else at the largest smaller height down to kSmallestCaption that does,
/// else cut short (with "...") at that height.
CaptionLine fitCaption(const Font& font, const std::string& text, int height, int width);
inline constexpr int kSmallestCaption = 8; // pixels: DejaVu Sans is still legible

/// Lays the images out in rows of `columns`, all cells the size of the largest image (and at
/// least kCaptionWidth wide, so that small images keep readable captions); each caption line
/// fits its cell (fitCaption).
Image contactSheet(const std::vector<Captioned>& cells, int columns, const Font& font);
inline constexpr int kCaptionWidth = 160; // pixels

} // namespace illum
