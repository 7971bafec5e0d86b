// Coloured shadows: a shadow ray passes transparent occluders, keeping per channel the product
// of their k_t, and stops at an opaque one. Checked by hand: one pane of k_t = (1, 0.5, 0.25)
// between a light and a floor leaves the floor exactly that share of its unshadowed colour; two
// panes multiply; an opaque box behind them gives 0; the same under every light type, every
// point on an area light and every visibility algorithm; shadow maps stay opaque.
#include <gtest/gtest.h>

#include "image/compare.h"
#include "ray/ray_offset.h"
#include "shade/lighting.h"
#include "shadow/shadow_rays.h"
#include "test_util.h"

namespace illum {
namespace {

using test::renderScene;
using test::sceneFileFromJson;

// A white floor (kd = 1, nothing else) seen straight down from 8 above its centre; panes of
// glass (k_t only: no local light, no reflection) hang on the line from the floor's centre up
// toward (-1, 1, 0), where the light is: pane 1 at (-1, 1, 0), pane 2 at (-2, 2, 0), an opaque
// box (optional) at (-3, 3, 0). None of them is in the camera's view of the floor's centre.
std::string scene(const std::string& light, const std::string& shadows, bool second, bool box) {
    std::string objects = R"({"plane": {"size": 6}, "material": "floor"},
        {"plane": {"size": 1}, "material": "amber", "translate": [-1, 1, 0]})";
    if (second)
        objects += R"(, {"plane": {"size": 1}, "material": "teal", "translate": [-2, 2, 0]})";
    if (box)
        objects += R"(, {"cube": {"size": 1}, "material": "floor", "translate": [-3, 3, 0]})";
    return R"({"image": {"width": 40, "height": 40},
      "camera": {"eye": [0, 8, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 20},
      "render": {"shadows": ")" +
           shadows + R"(", "shading": "phong"},
      "materials": {"floor": {"color": [1, 1, 1], "ka": 0, "kd": 1},
                    "amber": {"ka": 0, "kd": 0, "transparency": [1, 0.5, 0.25]},
                    "teal":  {"ka": 0, "kd": 0, "transparency": [0.5, 1, 0.8]}},
      "lights": [)" +
           light + R"(],
      "objects": [)" +
           objects + "]}";
}

const std::string kDirectional = R"({"type": "directional", "direction": [1, -1, 0]})";
const std::string kPoint = R"({"type": "point", "position": [-5, 5, 0]})";
const std::string kSpot =
    R"({"type": "spot", "position": [-5, 5, 0], "direction": [1, -1, 0], "angle": 30})";
const std::string kArea = R"({"type": "area", "position": [-5, 5, 0], "radius": 0.3,
                              "direction": [1, -1, 0], "samples": 64, "color": [100, 100, 100]})";

// The floor's share of its unshadowed colour in the middle 10 x 10 pixels (the floor within
// 0.36 of its centre, whose rays to the light all cross the middle of each pane), per channel:
// the same in each of those pixels, returned from one, the others checked against it.
Colour share(const std::string& light, bool second, bool box, Hsr hsr = Hsr::ZBuffer) {
    SceneFile shadowed = sceneFileFromJson(scene(light, "ray", second, box));
    SceneFile open = sceneFileFromJson(scene(light, "none", second, box));
    shadowed.options.hsr = open.options.hsr = hsr;
    const Image a = renderScene(shadowed), b = renderScene(open);
    const Colour middle = a.at(20, 20) / b.at(20, 20);
    for (int y = 15; y < 25; ++y)
        for (int x = 15; x < 25; ++x) {
            EXPECT_GT(b.at(x, y).g, 0.01f) << "the floor is lit without shadows";
            test::expectNear(a.at(x, y) / b.at(x, y), middle, 1e-5f);
        }
    return middle;
}

TEST(TransparentShadows, OnePaneLeavesItsTransparency) {
    for (const std::string& light : {kDirectional, kPoint, kSpot, kArea}) {
        SCOPED_TRACE(light);
        test::expectNear(share(light, false, false), {1, 0.5f, 0.25f}, 1e-5f);
    }
}

TEST(TransparentShadows, TwoPanesMultiply) {
    for (const std::string& light : {kDirectional, kPoint, kSpot, kArea}) {
        SCOPED_TRACE(light);
        test::expectNear(share(light, true, false), {0.5f, 0.5f, 0.2f}, 1e-5f);
    }
}

TEST(TransparentShadows, AnOpaqueBoxBehindThePanesStillShadows) {
    for (const std::string& light : {kDirectional, kPoint, kSpot, kArea}) {
        SCOPED_TRACE(light);
        EXPECT_EQ(share(light, true, true), Colour(0));
    }
}

TEST(TransparentShadows, EveryAlgorithmAgreesWithTheZBuffer) {
    for (const auto& [name, hsr] : kHsrNames) {
        SCOPED_TRACE(name);
        test::expectNear(share(kDirectional, true, false, hsr), {0.5f, 0.5f, 0.2f}, 1e-5f);
        SceneFile file = sceneFileFromJson(scene(kArea, "ray", true, false));
        const Image reference = renderScene(file);
        file.options.hsr = hsr;
        const ImageDifference d = compareImages(reference, renderScene(file), 1.5f / 255);
        EXPECT_LT(d.differingPixels, 40 * 40 / 50) << "largest error " << d.largestError;
    }
}

TEST(TransparentShadows, ShadowMapsTakeGlassAsOpaque) {
    const SceneFile file = sceneFileFromJson(scene(kDirectional, "map", false, false));
    EXPECT_EQ(renderScene(file).at(20, 20), Colour(0));
}

// Straight to the query: a floor point under `count` panes of k_t = 1 stacked along the light.
Colour throughStack(int count) {
    std::string objects = R"({"plane": {"size": 1}, "material": "floor"})";
    for (int i = 0; i < count; ++i) {
        const std::string h = std::to_string(1 + 0.02 * i);
        objects += R"(, {"plane": {"size": 1}, "material": "clear", "translate": [-)" + h + ", " +
                   h + ", 0]}";
    }
    const Scene s =
        test::sceneFromJson(R"({"camera": {"eye": [0, 8, 0], "target": [0, 0, 0], "up": [0, 0, -1]},
      "materials": {"floor": {}, "clear": {"transparency": 1}},
      "lights": [{"type": "directional", "direction": [1, -1, 0]}], "objects": [)" +
                            objects + "]}");
    const Bvh bvh(s);
    const ShadowRays rays(s, bvh);
    const SurfacePoint point{{0, 0, 0}, {0, 1, 0}, true, 0, rayOffsets(s)[0]};
    return rays.visible(0, point, *incidence(s.lights[0], point.position));
}

TEST(TransparentShadows, ARayPassesAtMostTheBoundsSurfaces) {
    EXPECT_EQ(throughStack(0), Colour(1));
    EXPECT_EQ(throughStack(kMaxShadowSurfaces), Colour(1));
    EXPECT_EQ(throughStack(kMaxShadowSurfaces + 1), Colour(0));
}

TEST(TransparentShadows, FresnelKeepsWhatIsNotReflected) {
    Material glass;
    glass.transparency = Colour(1, 0.5f, 0.25f);
    glass.ior = 1.5f;
    test::expectNear(transmittance(glass, -1), glass.transparency);
    glass.fresnel = true;
    const float r0 = 0.04f; // ((1.5 - 1) / (1.5 + 1))^2 at normal incidence, from either side
    test::expectNear(transmittance(glass, 1), (1 - r0) * glass.transparency);
    test::expectNear(transmittance(glass, -1), (1 - r0) * glass.transparency);
    EXPECT_EQ(transmittance(glass, 0), Colour(0)); // grazing: all of it reflects
    Material opaque;
    EXPECT_EQ(transmittance(opaque, 1), Colour(0));
}

} // namespace
} // namespace illum
