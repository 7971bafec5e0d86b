// Tone: from unbounded linear colour to [0, 1], then to 8-bit codes.
// In: the rendered image. Out: the same image clamped or normalised; bytes for the PNG.
#pragma once

#include <cstdint>

#include "image/image.h"

namespace illum {

enum class Tone { Clamp, Normalize };
enum class Display { Linear, Srgb };

/// The largest channel value of any pixel, background included.
float largestChannel(const Image& image);

/// clamp: x -> clamp(x, 0, 1). normalize: x -> clamp(x / largest, 0, 1), largest from the whole
/// image.
void applyTone(Image& image, Tone tone);

/// The eye's filter, then tone, in one pass over the pixels (two for normalize, whose largest
/// value is the filtered image's): x -> clamp(x * filter * scale, 0, 1), each pixel's bits what
/// applyEyeFilter() followed by applyTone() give.
void filterAndTone(Image& image, Colour filter, Tone tone);

/// clamp(x * filter * scale, 0, 1), channel by channel: filterAndTone()'s arithmetic for one
/// pixel (glm::clamp's max then min, written out per channel so that a loop over pixels
/// vectorises).
inline Colour filteredAndToned(Colour c, Colour filter, float scale) {
    auto toned = [scale](float x, float f) {
        const float v = x * f * scale;
        const float low = v < 0.0f ? 0.0f : v;
        return 1.0f < low ? 1.0f : low;
    };
    return Colour(toned(c.r, filter.r), toned(c.g, filter.g), toned(c.b, filter.b));
}

/// The factor normalize divides by: 1 / largest, or 1 if nothing is positive.
float normalizeScale(float largest);
/// x -> clamp(x * scale, 0, 1) for `count` pixels: tone for a row that streams out.
void scaleAndClamp(Colour* pixels, std::size_t count, float scale);

/// IEC 61966-2-1 sRGB transfer function: 12.92 x below 0.0031308, else 1.055 x^(1/2.4) - 0.055.
float srgbFromLinear(float x);

/// The 8-bit code of a toned value: round(255 x), after the sRGB curve where display is Srgb;
/// NaN is 0. (Inline: a picture's every channel is one.)
inline std::uint8_t encode(float value, Display display) {
    float x = value > 0.0f ? value : 0.0f; // NaN too
    x = x < 1.0f ? x : 1.0f;
    if (display == Display::Srgb)
        x = srgbFromLinear(x);
    // std::lround's half away from zero: 255 x has 24 significant bits and is below 256, so
    // 255 x + 0.5 is exact in double, and truncating it rounds.
    return std::uint8_t(double(255 * x) + 0.5);
}

} // namespace illum
