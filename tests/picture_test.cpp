// The 8-bit picture (image/picture.h, renderPicture): where the z-buffer's tiles write the codes
// themselves, the picture and its PNG must be the bytes of render()'s image encoded after.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.h"

namespace illum {
namespace {

// Gallery scenes, small: the eye's filter and a colour-vision deficiency on an sRGB display
// (30); on a linear display, textured cut-outs, which the tile loop shades one sample at a time
// and sees through (29); each at one sample a pixel and at four.
TEST(Picture, TheTilesCodesAreRendersImageEncoded) {
    for (const char* name : {"30-eye-filter-and-vision.json", "29-cut-out-alpha.json"}) {
        SceneFile file = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/" + name);
        RenderOptions& options = file.options;
        options.hsr = Hsr::ZBuffer;
        options.tone = Tone::Clamp;
        Picture picture; // one, rendered into again at each size, as a caller's frame
        for (const auto [width, height, samples] : {std::array{48, 30, 1}, std::array{24, 15, 4}}) {
            options.width = width;
            options.height = height;
            options.samples = samples;
            Stats stats;
            const Image image = render(file.scene, options, stats);
            Picture expected;
            encodeInto(image, options.display, expected);
            renderPicture(file.scene, options, picture, stats);
            ASSERT_EQ(picture.width, width);
            ASSERT_EQ(picture.height, height);
            EXPECT_EQ(picture.display, options.display);
            EXPECT_TRUE(picture.pixels == expected.pixels) << name << " at " << samples;

            // The PNG renderToFile writes: writePng() of render()'s image (once a scene: a file
            // written and renamed costs more than these renders).
            if (samples > 1)
                continue;
            test::TempDir dir;
            writePng(image, (dir / "floats.png").string(), options.display);
            renderToFile(file.scene, options, (dir / "codes.png").string(), stats);
            EXPECT_EQ(test::readFile(dir / "codes.png"), test::readFile(dir / "floats.png"))
                << name << " at " << samples;
        }
    }
}

// A toned value's code is std::lround(255 x), x clamped to [0, 1] (NaN: 0): at every half
// code, where rounding turns, and the floats either side.
TEST(Picture, EncodeIsLround255TimesTheClampedValue) {
    for (int code = 0; code < 256; ++code) {
        const float half = (float(code) + 0.5f) / 255;
        for (float x : {std::nextafter(half, 0.0f), half, std::nextafter(half, 1.0f)})
            EXPECT_EQ(encode(x, Display::Linear), std::lround(255 * std::min(x, 1.0f))) << x;
    }
    EXPECT_EQ(encode(2.0f, Display::Linear), 255);
    EXPECT_EQ(encode(-1.0f, Display::Srgb), 0);
    EXPECT_EQ(encode(std::nanf(""), Display::Linear), 0);
}

} // namespace
} // namespace illum
