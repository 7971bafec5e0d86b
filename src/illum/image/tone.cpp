#include "image/tone.h"

#include <algorithm>
#include <cmath>

namespace illum {

float largestChannel(const Image& image) {
    float largest = 0;
    for (const Colour& c : image.pixels)
        largest = std::max({largest, c.r, c.g, c.b});
    return largest;
}

float normalizeScale(float largest) {
    return largest > 0 ? 1 / largest : 1.0f;
}

void scaleAndClamp(Colour* pixels, std::size_t count, float scale) {
    for (std::size_t i = 0; i < count; ++i)
        pixels[i] = glm::clamp(pixels[i] * scale, 0.0f, 1.0f);
}

void applyTone(Image& image, Tone tone) {
    float scale = tone == Tone::Normalize ? normalizeScale(largestChannel(image)) : 1.0f;
    scaleAndClamp(image.pixels.data(), image.pixels.size(), scale);
}

void filterAndTone(Image& image, Colour filter, Tone tone) {
    float scale = 1;
    if (tone == Tone::Normalize) {
        float largest = 0;
        for (const Colour& c : image.pixels) {
            const Colour seen = c * filter;
            largest = std::max({largest, seen.r, seen.g, seen.b});
        }
        scale = normalizeScale(largest);
    }
    for (Colour& c : image.pixels)
        c = filteredAndToned(c, filter, scale);
}

float srgbFromLinear(float x) {
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1 / 2.4f) - 0.055f;
}

} // namespace illum
