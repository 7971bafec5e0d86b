#include "image/clamped_codes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "image/picture.h"
#include "image/tone.h"

namespace illum {
namespace {

// Every variant this CPU runs gives, channel for channel, the codes of encoded(filteredAndToned):
// at each code's rounding half and its neighbours (under three filters, so each channel value is
// also met as a product), out of range, at the signed zeros, infinities and NaN; a count that is
// no whole number of steps takes the padded last step, and nothing is written past the count.
TEST(ClampedCodes, EachVariantGivesTheCodesOfEncodedFilteredAndToned) {
    std::vector<float> channels;
    for (int code = 0; code < 256; ++code) {
        const float half = (float(code) + 0.5f) / 255;
        for (float x : {std::nextafter(half, 0.0f), half, std::nextafter(half, 1.0f)})
            channels.push_back(x);
    }
    const float inf = std::numeric_limits<float>::infinity();
    for (float x : {-1.0f, -0.0f, 0.0f, 1e-30f, 1.0f, std::nextafter(1.0f, 2.0f), 2.0f, inf, -inf,
                    std::nanf("")})
        channels.push_back(x);
    while (channels.size() % 3 != 0 || channels.size() % 24 == 0) // whole pixels, a last step
        channels.push_back(0.25f);
    const std::size_t count = channels.size();
    ASSERT_NE(count % 24, 0u);
    for (Isa isa : {Isa::Baseline, Isa::Avx2}) {
        if (!cpuRuns(isa))
            continue;
        for (Colour filter : {Colour(1), Colour(0.5f, 1.0f, 0.25f), Colour(0.9f, 0.0f, 3.0f)}) {
            const CodesFilter f = codesFilter(filter.r, filter.g, filter.b);
            std::vector<std::uint8_t> codes(count + 1, 77);
            clampedCodesFor(isa)(channels.data(), count, f.channels, codes.data());
            for (std::size_t p = 0; p < count / 3; ++p) {
                const Colour linear(channels[3 * p], channels[3 * p + 1], channels[3 * p + 2]);
                const Rgb8 expected =
                    encoded(filteredAndToned(linear, filter, 1.0f), Display::Linear);
                EXPECT_EQ((Rgb8{codes[3 * p], codes[3 * p + 1], codes[3 * p + 2]}), expected)
                    << isaName(isa) << " pixel " << p;
            }
            EXPECT_EQ(codes[count], 77) << isaName(isa);
        }
    }
}

} // namespace
} // namespace illum
