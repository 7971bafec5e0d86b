// A scene near the largest coordinates the loader accepts (1e12) draws what the same scene at
// unit scale draws: without attenuation the lighting depends on directions only, so scaling the
// whole world changes nothing but rounding, for every algorithm and shadow method. Before the
// limit, a coordinate near a float's largest overflowed the BVH's centroid sums and the ray
// caster binned a triangle at int(NaN).
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "test_util.h"

namespace illum {
namespace {

// A sphere on a plane, two lights and an ambient term, every length (the shadow maps' bias too)
// multiplied by k; maps of 512 texels a side, plenty for 64 x 48 pixels.
SceneFile sceneAtScale(double k) {
    std::ostringstream json;
    auto point = [&](double x, double y, double z) -> std::ostream& {
        return json << '[' << x * k << ", " << y * k << ", " << z * k << ']';
    };
    json << std::setprecision(17) << R"({"image": {"width": 64, "height": 48}, "camera": {"eye": )";
    point(0.5, 1.5, 5) << R"(, "target": [0, 0, 0], "near": )" << 0.5 * k << R"(, "far": )"
                       << 50 * k << R"(},
      "materials": {"m": {"color": [0.8, 0.5, 0.3], "ks": 0.5, "shininess": 20}},
      "lights": [{"type": "ambient", "color": [0.1, 0.1, 0.1]},
                 {"type": "point", "position": )";
    point(2, 4, 3) << R"(, "shadow": {"resolution": 512, "bias": )" << 0.01 * k << R"(}},
                 {"type": "directional", "direction": [-1, -2, -0.5], "color": [0.5, 0.5, 0.5],
                  "shadow": {"resolution": 512, "bias": )"
                   << 0.01 * k << R"(}}],
      "objects": [{"sphere": {"segments": 24}, "material": "m", "scale": )"
                   << k << R"(},
                  {"plane": {"size": 8}, "material": "m", "translate": )";
    point(0, -1, 0) << R"(, "scale": )" << k << "}]}";
    return test::sceneFileFromJson(json.str());
}

int pixelsDiffering(const Image& a, const Image& b, float threshold) {
    int count = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (!(std::abs(a.pixels[i][c] - b.pixels[i][c]) <= threshold)) {
                ++count;
                break;
            }
    return count;
}

TEST(ExtremeScale, SceneAt1e10DrawsWhatTheUnitSceneDraws) {
    const SceneFile unit = sceneAtScale(1), huge = sceneAtScale(1e10);
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast}) {
        for (Shadows shadows : {Shadows::None, Shadows::Map, Shadows::Ray}) {
            SCOPED_TRACE(std::string(nameOf(kHsrNames, hsr)) + " " + nameOf(kShadowNames, shadows));
            RenderOptions options = unit.options;
            options.hsr = hsr;
            options.shadows = shadows;
            const Image expected = test::renderScene(unit.scene, options);
            const Image got = test::renderScene(huge.scene, options);
            // Silhouette pixels may round the other way: at most 1% of them, and no others.
            EXPECT_LE(pixelsDiffering(expected, got, 2.0f / 255),
                      int(expected.pixels.size()) / 100);
            EXPECT_EQ(pixelsDiffering(expected, got, 0.25f), 0);
        }
    }
}

// A face's normal is a cross product of two edges, whose squared length leaves a float's range
// at either end: flat shading lit only the ambient term at 1e10 and at 1e-10, and the path
// tracer, which takes the face's normal at every bounce, drew nothing at 1e10.
TEST(ExtremeScale, FlatShadingAndPathTracingTakeTheFacesNormalAtAnyScale) {
    const SceneFile unit = sceneAtScale(1);
    for (double k : {1e10, 1e-10}) {
        const SceneFile scaled = sceneAtScale(k);
        RenderOptions options = unit.options;
        options.width = 32;
        options.height = 24;
        options.shading = Shading::Flat;
        SCOPED_TRACE(k);
        EXPECT_EQ(pixelsDiffering(test::renderScene(unit.scene, options),
                                  test::renderScene(scaled.scene, options), 0.25f),
                  0);
    }
    RenderOptions options = unit.options;
    options.width = 32;
    options.height = 24;
    options.gi = Gi::Path;
    options.samples = 2;
    EXPECT_EQ(pixelsDiffering(test::renderScene(unit.scene, options),
                              test::renderScene(sceneAtScale(1e10).scene, options), 0.25f),
              0);
}

// A lamp (an emissive square) over a floor, every length times k: the path tracer draws points on
// the lamp by its triangles' areas and normals, whose float cross products left a float's range
// at 1e10, and the floor went unlit.
SceneFile lampAtScale(double k) {
    std::ostringstream json;
    json << std::setprecision(17) << R"({"image": {"width": 24, "height": 18},
      "camera": {"eye": [0, )"
         << 1.5 * k << ", " << 4 * k << R"(], "target": [0, 0, 0],
                 "near": )"
         << 0.1 * k << R"(, "far": )" << 50 * k << R"(},
      "materials": {"lamp": {"color": [0, 0, 0], "ke": [3, 3, 3]}, "m": {"color": [0.8, 0.8, 0.8]}},
      "objects": [{"plane": {"size": 4}, "material": "m", "scale": )"
         << k << R"(},
                  {"plane": {"size": 1}, "material": "lamp", "rotate": [180, 0, 0],
                   "translate": [0, )"
         << 1.5 * k << R"(, 0], "scale": )" << k << "}]}";
    return test::sceneFileFromJson(json.str());
}

TEST(ExtremeScale, PathTracingDrawsAnEmittersPointsAtAnyScale) {
    const SceneFile unit = lampAtScale(1);
    RenderOptions options = unit.options;
    options.gi = Gi::Path;
    options.samples = 2;
    EXPECT_EQ(pixelsDiffering(test::renderScene(unit.scene, options),
                              test::renderScene(lampAtScale(1e10).scene, options), 0.25f),
              0);
}

} // namespace
} // namespace illum
