// Texture lookups: the lecture's bilinear interpolation of the four nearest texels, wrapping,
// Williams' pyramid and its level of detail, and the checker's squares.
#include <gtest/gtest.h>

#include "texture/sampler.h"
#include "texture/texture.h"

namespace illum {
namespace {

// A 4 x 2 texture whose texels are all different: texel (x, y) holds (x, y, 10 x + y, 1).
Texture numbered() {
    std::vector<glm::vec4> texels;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            texels.emplace_back(x, y, 10 * x + y, 1);
    return Texture(4, 2, std::move(texels), 4, "numbered");
}

// The texture coordinate of texel (x, y)'s centre on a width x height level.
TexCoord centre(float x, float y, int width, int height) {
    return {(x + 0.5f) / float(width), 1 - (y + 0.5f) / float(height)};
}

void expectTexel(glm::vec4 actual, glm::vec4 expected) {
    for (int c = 0; c < 4; ++c)
        EXPECT_NEAR(actual[c], expected[c], 1e-5f) << "channel " << c;
}

TEST(Texture, BilinearAtATexelCentreIsTheTexelAndHalfwayTheMean) {
    const Texture t = numbered();
    for (TextureWrap wrap : {TextureWrap::Repeat, TextureWrap::Clamp, TextureWrap::Mirror})
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 4; ++x) {
                expectTexel(bilinear(t.level(0), wrap, centre(float(x), float(y), 4, 2)),
                            t.level(0).at(x, y));
                expectTexel(nearest(t.level(0), wrap, centre(float(x), float(y), 4, 2)),
                            t.level(0).at(x, y));
            }
    const TextureLevel& l = t.level(0);
    // Halfway between two neighbours along x, along y, and amid four.
    expectTexel(bilinear(l, TextureWrap::Clamp, centre(1.5f, 0, 4, 2)),
                (l.at(1, 0) + l.at(2, 0)) / 2.0f);
    expectTexel(bilinear(l, TextureWrap::Clamp, centre(2, 0.5f, 4, 2)),
                (l.at(2, 0) + l.at(2, 1)) / 2.0f);
    expectTexel(bilinear(l, TextureWrap::Clamp, centre(0.5f, 0.5f, 4, 2)),
                (l.at(0, 0) + l.at(1, 0) + l.at(0, 1) + l.at(1, 1)) / 4.0f);
    // A quarter of the way: the lecture's weights 3/4 and 1/4.
    expectTexel(bilinear(l, TextureWrap::Clamp, centre(1.25f, 0, 4, 2)),
                0.75f * l.at(1, 0) + 0.25f * l.at(2, 0));
}

TEST(Texture, WrapsRepeatClampAndMirror) {
    const Texture t = numbered();
    const TextureLevel& l = t.level(0);
    // Halfway between the last column and the one past it.
    const TexCoord edge = centre(3.5f, 0, 4, 2);
    expectTexel(bilinear(l, TextureWrap::Repeat, edge), (l.at(3, 0) + l.at(0, 0)) / 2.0f);
    expectTexel(bilinear(l, TextureWrap::Clamp, edge), l.at(3, 0));
    expectTexel(bilinear(l, TextureWrap::Mirror, edge), l.at(3, 0));
    // One period on: repeat starts again, mirror runs backwards.
    expectTexel(nearest(l, TextureWrap::Repeat, centre(5, 0, 4, 2)), l.at(1, 0));
    expectTexel(nearest(l, TextureWrap::Mirror, centre(5, 0, 4, 2)), l.at(2, 0));
    expectTexel(nearest(l, TextureWrap::Clamp, centre(5, 0, 4, 2)), l.at(3, 0));
    expectTexel(nearest(l, TextureWrap::Mirror, centre(-1, 0, 4, 2)), l.at(0, 0));
    expectTexel(nearest(l, TextureWrap::Repeat, centre(-1, 0, 4, 2)), l.at(3, 0));
    // Far out the fraction is kept: u = 1e4 + 1/8 is texel 0's centre again.
    expectTexel(nearest(l, TextureWrap::Repeat, {10000.125f, 0.75f}), l.at(0, 0));
}

// Each direction its own wrap (glTF's wrapS and wrapT): clamped along u and repeated along v,
// a point past both edges takes the last column and the row one period on.
TEST(Texture, WrapsEachDirectionByItsOwnRule) {
    const Texture t = numbered();
    const TextureLevel& l = t.level(0);
    const TextureWraps clampU(TextureWrap::Clamp, TextureWrap::Repeat);
    const TextureWraps clampV(TextureWrap::Repeat, TextureWrap::Clamp);
    // u past the right edge, v a period below row 1's centre (rows count down from the top).
    const TexCoord past = centre(5, 3, 4, 2);
    expectTexel(nearest(l, clampU, past), l.at(3, 1));
    expectTexel(nearest(l, clampV, past), l.at(1, 1));
    // Halfway between the last column and the next, halfway between row 1 and the row below.
    const TexCoord corner = centre(3.5f, 1.5f, 4, 2);
    expectTexel(bilinear(l, clampU, corner), (l.at(3, 1) + l.at(3, 0)) / 2.0f);
    expectTexel(bilinear(l, clampV, corner), (l.at(3, 1) + l.at(0, 1)) / 2.0f);
    expectTexel(bilinear(l, TextureWrap::Clamp, corner), l.at(3, 1));
}

TEST(Texture, PyramidLevelsAreBoxFilteredHalves) {
    const Texture t = numbered();
    ASSERT_EQ(t.levels(), 3); // 4 x 2, 2 x 1, 1 x 1
    EXPECT_EQ(t.level(1).width, 2);
    EXPECT_EQ(t.level(1).height, 1);
    const TextureLevel& l = t.level(0);
    expectTexel(t.level(1).at(1, 0), (l.at(2, 0) + l.at(3, 0) + l.at(2, 1) + l.at(3, 1)) / 4.0f);
    glm::vec4 mean(0);
    for (const glm::vec4& texel : l.texels)
        mean += texel / 8.0f;
    expectTexel(t.level(2).at(0, 0), mean);
    // An odd side folds its last texel in: 3 x 1 becomes one texel, the mean of all three.
    const Texture odd(3, 1, {glm::vec4(0), glm::vec4(3), glm::vec4(6)}, 1, "odd");
    ASSERT_EQ(odd.levels(), 2);
    expectTexel(odd.level(1).at(0, 0), glm::vec4(3));
}

TEST(Texture, MipLevelFromTheFootprint) {
    const Texture t = makeChecker(Colour(1), Colour(0), 8); // 512 x 512
    ASSERT_EQ(t.width(), 512);
    const float texel = 1.0f / 512;
    // Mapped 1:1 onto the screen: a pixel steps one texel, level 0.
    EXPECT_NEAR(mipLevel(t, {{texel, 0}, {0, texel}}), 0, 0.05f);
    // At half size a pixel steps two texels: level 1; at a quarter, 2; rotated by 30 degrees the
    // same.
    EXPECT_NEAR(mipLevel(t, {{2 * texel, 0}, {0, 2 * texel}}), 1, 0.05f);
    EXPECT_NEAR(mipLevel(t, {{4 * texel, 0}, {0, 4 * texel}}), 2, 0.05f);
    const float c = std::cos(0.5236f), s = std::sin(0.5236f);
    EXPECT_NEAR(mipLevel(t, {{2 * texel * c, 2 * texel * s}, {-2 * texel * s, 2 * texel * c}}), 1,
                0.05f);
    // Trilinear at level 1 exactly is level 1's bilinear lookup.
    const TexCoord uv = centre(10, 20, 256, 256);
    expectTexel(sampleTexture(t, {TextureFilter::Trilinear, TextureWrap::Repeat}, uv,
                              {{2 * texel, 0}, {0, 2 * texel}}),
                bilinear(t.level(1), TextureWrap::Repeat, uv));
}

TEST(Texture, CheckerSquaresStartWithTheFirstColourAtTheBottomLeft) {
    const Colour first(1, 0, 0), second(0, 0, 1);
    const Texture t = makeChecker(first, second, 4);
    EXPECT_EQ(t.width(), checkerSide(4));
    const TextureSampling sharp{TextureFilter::Nearest, TextureWrap::Repeat};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            const TexCoord uv((float(i) + 0.5f) / 4, (float(j) + 0.5f) / 4);
            EXPECT_EQ(Colour(sampleTexture(t, sharp, uv, {})), (i + j) % 2 == 0 ? first : second);
        }
    // Every level keeps the squares' mean once a level's texels span squares.
    const TextureLevel& last = t.level(t.levels() - 1);
    expectTexel(last.at(0, 0), glm::vec4((first + second) / 2.0f, 1));
}

} // namespace
} // namespace illum
