// Hashing for the samplers: a few well-mixed bits from a pixel, a sample, a vertex, never from
// the thread, so distribution effects come out the same on any thread count.
// In: integers. Out: integers whose bits look random, and numbers in [0, 1) from them.
#pragma once

#include <cstdint>

namespace illum {

/// A 32-bit finaliser (Wellons's "lowbias32"): every input bit changes about half the output.
inline std::uint32_t hashMix(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

/// The top 24 bits of `x` as a number in [0, 1).
inline float unitFloat(std::uint32_t x) {
    return float(x >> 8) / 16777216.0f;
}

} // namespace illum
