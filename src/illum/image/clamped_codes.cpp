// Compiled once per instruction set (cmake/isa.cmake): ILLUM_ISA_NAMESPACE is its namespace.
#include "image/clamped_codes.h"

#include <experimental/simd>

namespace illum::ILLUM_ISA_NAMESPACE {

namespace {

namespace stdx = std::experimental;
using Floats = stdx::native_simd<float>;
using Ints = stdx::rebind_simd_t<std::int32_t, Floats>;
using Bytes = stdx::rebind_simd_t<std::uint8_t, Floats>;
constexpr int kWidth = int(Floats::size());
// The channels of one step: whole pixels in whole registers (8 pixels; 24 is 6 SSE2 registers,
// 3 AVX2 ones), so that the filter's pattern is the same at every step.
constexpr int kStep = kCodesStep;
static_assert(kStep % kWidth == 0 && kStep % 3 == 0);

// The codes of kStep channels, `filter` the filter of each. Channel by channel, what
// filteredAndToned(x, f, 1) then encode(., Display::Linear) do: v = x f (times the tone's scale,
// 1, which is exact); clamp's max then min, as `v < 0 ? 0 : v` and `1 < v ? 1 : v`; encode's own
// clamp, which takes NaN to 0 (v > 0 is false for it); round(255 x) half away from zero.
// encode() truncates double(255 x) + 0.5; with 255 x = w + r, w its whole part (float's
// truncation gives it) and r the rest (exact in float: 255 x and w are within a factor 2 of each
// other, or w is 0), that is w + (r >= 1/2).
void stepCodes(const float* linear, const float* filter, std::uint8_t* codes) {
    for (int j = 0; j < kStep; j += kWidth) {
        const Floats v =
            Floats(linear + j, stdx::element_aligned) * Floats(filter + j, stdx::element_aligned);
        Floats x = v;
        stdx::where(x < 0.0f, x) = 0.0f;
        stdx::where(1.0f < x, x) = 1.0f;
        stdx::where(!(x > 0.0f), x) = 0.0f;
        stdx::where(!(x < 1.0f), x) = 1.0f;
        const Floats scaled = 255.0f * x;
        const Ints whole = stdx::static_simd_cast<Ints>(scaled);
        Floats code = stdx::static_simd_cast<Floats>(whole);
        stdx::where(scaled - code >= 0.5f, code) += 1.0f;
        stdx::static_simd_cast<Bytes>(stdx::static_simd_cast<Ints>(code))
            .copy_to(codes + j, stdx::element_aligned);
    }
}

} // namespace

void clampedCodes(const float* linear, std::size_t count, const float* filter,
                  std::uint8_t* codes) {
    std::size_t i = 0;
    for (; i + kStep <= count; i += kStep)
        stepCodes(linear + i, filter, codes + i);
    if (i == count)
        return;
    // The last channels, through the same step: padded with zeros, their codes dropped.
    float last[kStep] = {};
    std::uint8_t lastCodes[kStep];
    const std::size_t left = count - i;
    for (std::size_t j = 0; j < left; ++j)
        last[j] = linear[i + j];
    stepCodes(last, filter, lastCodes);
    for (std::size_t j = 0; j < left; ++j)
        codes[i + j] = lastCodes[j];
}

} // namespace illum::ILLUM_ISA_NAMESPACE
