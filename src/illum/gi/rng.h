// The path tracer's random numbers: counter-based, a pure function of (pixel, sample, bounce,
// dimension), so the same bytes come out on any thread count, in any tile order, and a render
// stopped after k samples per pixel equals one asked for k.
// In: those four integers. Out: numbers in [0, 1).
#pragma once

#include <cstdint>

namespace illum {

/// Steele, Lea & Flood 2014, SplitMix64's finaliser (Stafford's "mix13"): every input bit
/// changes about half the output.
inline std::uint64_t mix64(std::uint64_t x) {
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// One path's numbers: SplitMix64's stream for the key mix64(pixel, sample), read at the
/// position (bounce, dimension) rather than in order, so any number can be asked for alone.
class PathRng {
public:
    PathRng(std::uint32_t pixel, std::uint32_t sample)
        : m_key(mix64((std::uint64_t(pixel) << 32) | sample)) {}

    /// 64 well-mixed bits for `dimension` at `bounce`.
    std::uint64_t bits(int bounce, std::uint32_t dimension) const {
        const std::uint64_t position = (std::uint64_t(std::uint32_t(bounce)) << 32) | dimension;
        return mix64(m_key + 0x9e3779b97f4a7c15ull * (position + 1));
    }
    /// A number in [0, 1) for `dimension` at `bounce`: the top 24 bits.
    float uniform(int bounce, std::uint32_t dimension) const {
        return float(bits(bounce, dimension) >> 40) / 16777216.0f;
    }
    /// A number in [0, 1) for `dimension` at `bounce` in double: the top 53 bits.
    double uniformDouble(int bounce, std::uint32_t dimension) const {
        return double(bits(bounce, dimension) >> 11) / 9007199254740992.0;
    }

private:
    std::uint64_t m_key;
};

} // namespace illum
