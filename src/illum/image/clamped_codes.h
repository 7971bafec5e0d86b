// The 8-bit codes of linear channels seen through the eye's filter under clamp tone, for a linear
// display, SIMD lanes at a time: compiled once per instruction set (core/isa.h), so that the
// z-buffer's tiles finish their visible pixels eight channels at once under AVX2.
// In: linear channels (RGB RGB ...), the filter. Out: their codes, the bytes encoded() gives.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/isa.h"

namespace illum {

/// The channels a variant takes at a step: whole pixels (8) in whole registers of either set.
inline constexpr int kCodesStep = 24;

/// The filter of each channel of a step, r g b r g b ...: made once, for every step.
struct CodesFilter {
    float channels[kCodesStep];
};

/// The CodesFilter of filter (r, g, b).
inline CodesFilter codesFilter(float r, float g, float b) {
    CodesFilter f;
    for (int j = 0; j < kCodesStep; j += 3)
        f.channels[j] = r, f.channels[j + 1] = g, f.channels[j + 2] = b;
    return f;
}

/// codes[i] = encode(clamp(linear[i] * filter[i % kCodesStep], 0, 1), Display::Linear) for
/// i < count, `filter` a CodesFilter's channels: the channels of count / 3 pixels, each code the
/// bits encoded(filteredAndToned(...)) gives.
using ClampedCodes = void (*)(const float* linear, std::size_t count, const float* filter,
                              std::uint8_t* codes);

namespace baseline {
void clampedCodes(const float* linear, std::size_t count, const float* filter, std::uint8_t* codes);
}
namespace avx2 {
void clampedCodes(const float* linear, std::size_t count, const float* filter, std::uint8_t* codes);
}

/// The variant of clampedCodes for `isa` (the baseline where this CPU does not run it).
inline ClampedCodes clampedCodesFor(Isa isa) {
    return isa == Isa::Avx2 && cpuRuns(Isa::Avx2) ? avx2::clampedCodes : baseline::clampedCodes;
}

} // namespace illum
