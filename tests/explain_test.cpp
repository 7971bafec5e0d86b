// illum explain: at 100 random pixels (a fixed seed) of small scenes, under every algorithm and
// shading mode, the explained 8-bit value is the rendered pixel's, and the explained terms sum
// to the pixel's light; Gouraud's corner weights are the barycentrics.
#include <gtest/gtest.h>

#include <random>

#include "render_passes.h"
#include "report/explain.h"
#include "test_util.h"

namespace illum {
namespace {

// Two lights, one of them a spot with a soft edge, shadows, fog, a mirror, and the background.
const char* kScene = R"({
  "image": { "width": 48, "height": 40, "background": [0.1, 0.2, 0.3], "display": "srgb" },
  "camera": { "eye": [0, 1.5, 4], "target": [0, 0.4, 0], "fov": 50 },
  "render": { "samples": 2, "shadows": "ray", "max_depth": 2, "tone": "normalize" },
  "fog": { "color": [0.5, 0.5, 0.6], "z_front": 3, "z_back": 8, "s_front": 1, "s_back": 0.4 },
  "materials": {
    "floor":  { "color": [0.8, 0.7, 0.6], "ka": 0.2, "kd": 0.7, "ks": 0.3, "shininess": 20 },
    "mirror": { "color": [0.3, 0.3, 0.3], "ka": 0.1, "kd": 0.3, "ks": 0.6, "shininess": 50,
                "reflectivity": 0.5 }
  },
  "lights": [
    { "type": "ambient", "color": [0.2, 0.2, 0.2] },
    { "type": "point", "position": [-2, 4, 3], "color": [0.8, 0.8, 0.8],
      "attenuation": [1, 0.05, 0.01] },
    { "type": "spot", "position": [1, 3, 0], "direction": [0, -1, 0], "color": [0.7, 0.6, 0.5],
      "angle": 35, "penumbra": 8 }
  ],
  "objects": [
    { "plane": { "size": 5 }, "material": "floor" },
    { "sphere": { "radius": 0.5, "segments": 12 }, "material": "mirror", "translate": [-0.6, 0.5, 0] },
    { "cube": { "size": 0.6 }, "material": "floor", "translate": [0.8, 0.3, -0.4] }
  ]
})";

class ExplainedAlgorithm : public testing::TestWithParam<Hsr> {};

TEST_P(ExplainedAlgorithm, TheExplainedByteIsTheRenderedOneUnderEveryMode) {
    SceneFile file = test::sceneFileFromJson(kScene);
    std::mt19937 random(20261215);
    std::vector<std::pair<int, int>> pixels;
    for (int i = 0; i < 100; ++i)
        pixels.push_back({int(random() % 48), int(random() % 40)});
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong}) {
        RenderOptions options = file.options;
        options.hsr = GetParam();
        options.shading = shading;
        SCOPED_TRACE(nameOf(kShadingNames, shading));
        Stats stats;
        const Image rendered = render(file.scene, options, stats);
        const Explanation e = explain(file.scene, options, pixels, stats);
        ASSERT_EQ(e.pixels.size(), pixels.size());
        for (const PixelExplanation& p : e.pixels) {
            const Colour c = rendered.at(p.x, p.y);
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(p.bytes[k], encode(c[k], Display::Srgb)) << p.x << ", " << p.y;
            const Colour d = glm::abs(p.termSum - p.light);
            EXPECT_LE(std::max({d.r, d.g, d.b}), 1e-5f) << p.x << ", " << p.y;
            for (const SampleExplanation& s : p.samples) {
                if (!s.hit || s.points.empty())
                    continue;
                if (shading == Shading::Gouraud) {
                    ASSERT_EQ(s.points.size(), 3u);
                    for (int k = 0; k < 3; ++k)
                        EXPECT_EQ(s.points[std::size_t(k)].weight, s.bary[k]);
                } else {
                    ASSERT_EQ(s.points.size(), 1u);
                }
                // Each lit point's terms: its lights' diffuse and specular plus ke and ambient.
                for (const LitPointExplanation& point : s.points)
                    for (const LightExplanation& l : point.lights)
                        EXPECT_GE(l.cosine, 0.0f);
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Explain, ExplainedAlgorithm,
                         testing::Values(Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast),
                         [](const auto& p) { return nameOf(kHsrNames, p.param); });

TEST(Explain, APhongPixelByHand) {
    // A plane facing the eye, lit head on by a directional light: N.L = 1, so the colour is
    // ka Ia Od + kd Ip Od, which clamp tones as it is.
    SceneFile file = test::sceneFileFromJson(R"({
      "image": { "width": 8, "height": 8 },
      "camera": { "eye": [0, 0, 4], "target": [0, 0, 0], "fov": 30 },
      "materials": { "m": { "color": [0.5, 0.25, 1], "ka": 0.2, "kd": 0.6, "ks": 0 } },
      "lights": [ { "type": "ambient", "color": [1, 1, 1] },
                  { "type": "directional", "direction": [0, 0, -1], "color": [1, 1, 1] } ],
      "objects": [ { "plane": { "size": 10 }, "material": "m", "rotate": [90, 0, 0] } ]
    })");
    Stats stats;
    const Explanation e = explain(file.scene, file.options, {{4, 4}}, stats);
    const SampleExplanation& s = e.pixels[0].samples[0];
    ASSERT_TRUE(s.hit);
    ASSERT_EQ(s.points.size(), 1u);
    const LitPointExplanation& point = s.points[0];
    ASSERT_EQ(point.lights.size(), 1u);
    EXPECT_EQ(point.lights[0].light, 1u);
    EXPECT_NEAR(point.lights[0].cosine, 1.0f, 1e-6f);
    EXPECT_NEAR(point.ambient.r, 0.1f, 1e-6f);
    EXPECT_NEAR(point.lights[0].diffuse.r, 0.3f, 1e-6f);
    EXPECT_EQ(e.pixels[0].bytes[0], 102); // round(255 * 0.4)
    EXPECT_NE(explanationText(file.scene, e).find("8-bit (linear display): 102,"),
              std::string::npos);
    EXPECT_NE(explanationJson(file.scene, e).find("\"rgb8\""), std::string::npos);
    EXPECT_THROW(explain(file.scene, file.options, {{8, 0}}, stats), UsageError);
}

TEST(Explain, AnAreaLightsSIsTheShadowPassWithoutShadowsAndWithRays) {
    // A rectangle light of 4 points over a floor, a card between them: S is the mean of the
    // points' answers, 1 where nothing is asked, as the shadow pass holds it. (Soft shadow
    // maps shade the light as a whole, a path of their own.)
    SceneFile file = test::sceneFileFromJson(R"({
      "image": { "width": 12, "height": 10 },
      "camera": { "eye": [0, 3, 3], "target": [0, 0, 0], "fov": 50 },
      "materials": { "m": { "color": [0.8, 0.8, 0.8], "kd": 0.8, "ks": 0 } },
      "lights": [ { "type": "area", "position": [0, 2, 0], "u": [0.6, 0, 0], "v": [0, 0, 0.6],
                    "color": [4, 4, 4], "samples": 4 } ],
      "objects": [ { "plane": { "size": 4 }, "material": "m" },
                   { "plane": { "size": 0.5 }, "material": "m", "translate": [0.2, 1, 0] } ]
    })");
    for (Shadows shadows : {Shadows::None, Shadows::Ray}) {
        SCOPED_TRACE(nameOf(kShadowNames, shadows));
        RenderOptions options = file.options;
        options.shadows = shadows;
        options.passes = {{PassKind::Shadow, 0}};
        Stats stats;
        const Image pass = renderPasses(file.scene, options, stats).passes.at(0).image;
        std::vector<std::pair<int, int>> pixels;
        for (int y = 0; y < 10; ++y)
            for (int x = 0; x < 12; ++x)
                pixels.push_back({x, y});
        int partly = 0;
        for (const PixelExplanation& p : explain(file.scene, options, pixels, stats).pixels) {
            const SampleExplanation& s = p.samples.at(0);
            if (!s.hit || s.points.empty() || s.points[0].lights.empty())
                continue;
            const float S = s.points[0].lights[0].visibility.r;
            EXPECT_FLOAT_EQ(S, pass.at(p.x, p.y).r) << p.x << ", " << p.y;
            partly += S > 0 && S < 1;
        }
        EXPECT_EQ(partly > 0, shadows == Shadows::Ray);
    }
}

} // namespace
} // namespace illum
