// The 8-bit codes of linear channels seen through the eye's filter under clamp tone, for a linear
// display, SIMD lanes at a time: compiled once per instruction set (core/isa.h), so that the
// z-buffer's tiles finish their visible pixels eight channels at once under AVX2.
// In: linear channels (RGB RGB ...), the filter. Out: their codes, the bytes encoded() gives.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/isa.h"

namespace illum {

/// codes[i] = encode(clamp(linear[i] * filter[i % 3], 0, 1), Display::Linear) for i < count:
/// the channels of count / 3 pixels, each code the bits encoded(filteredAndToned(...)) gives.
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
