// Where secondary rays start (ray/ray_offset.h): off the surface they leave by its own float
// error, not by the scene's size. At 1e-4 of the scene's diagonal a floor 10,000 wide lifted
// every ray 1.4 units off it, over a ball of radius 0.7: its shadow, under shadow rays and the
// path tracer, and its reflection in a mirror floor were gone.
#include <gtest/gtest.h>

#include <string>

#include "core/colour.h"
#include "ray/ray_offset.h"
#include "test_util.h"

namespace illum {
namespace {

// A ball of radius 0.7 standing on a floor `size` wide, lit from the left, so that the eye sees
// its shadow on the right and its lit side (and that side's reflection in a mirror floor).
SceneFile ballOnFloor(const std::string& size, const std::string& floor = "{}") {
    return test::sceneFileFromJson(R"({"image": {"width": 48, "height": 36},
      "camera": {"eye": [0, 3, 6], "target": [0, 0, 0]},
      "materials": {"floor": )" + floor +
                                   R"(},
      "lights": [{"type": "ambient", "color": [0.2, 0.2, 0.2]},
                 {"type": "directional", "direction": [1, -0.8, 0.3]}],
      "objects": [{"plane": {"size": )" +
                                   size + R"(}, "material": "floor"},
                  {"sphere": {"radius": 0.7}, "translate": [0, 0.7, 0]}]})");
}

Image rendered(const SceneFile& file, Shadows shadows, Gi gi = Gi::None) {
    RenderOptions options = file.options;
    options.shadows = shadows;
    options.gi = gi;
    options.samples = gi == Gi::Path ? 4 : options.samples;
    return test::renderScene(file.scene, options);
}

// Over the pixels where `reference` (the small floor's picture) sees something, its edges left
// out (partly the sky in the one, wholly floor in the other): how many of `picture` are dark,
// and how many differ from `reference`.
struct Counts {
    int dark = 0, differing = 0;
};
Counts countsOver(const Image& reference, const Image& picture, Colour background) {
    auto sky = [&](int x, int y) {
        return x < 0 || y < 0 || x >= reference.width || y >= reference.height ||
               reference.at(x, y) == background;
    };
    Counts counts;
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            if (sky(x, y) || sky(x - 1, y) || sky(x + 1, y) || sky(x, y - 1) || sky(x, y + 1))
                continue;
            counts.dark += largestChannel(picture.at(x, y)) < 0.1f;
            counts.differing +=
                largestChannel(glm::abs(reference.at(x, y) - picture.at(x, y))) > 0.02f;
        }
    return counts;
}

// A flat mesh's offset is its own float error; a smooth one's keeps 1e-4 of the scene's diagonal.
TEST(RayOffset, IsAFlatMeshsOwnScaleNotTheScenes) {
    const Scene scene = ballOnFloor("10000").scene;
    const std::vector<float> offsets = rayOffsets(scene);
    ASSERT_EQ(offsets.size(), 2u);
    EXPECT_EQ(offsets[0], 5000 * kRayOffsetShare); // the floor's corners at +-5000
    const Bounds box = scene.bounds();
    EXPECT_EQ(offsets[1], kSmoothRayOffsetShare * glm::length(box.hi - box.lo)); // the ball
}

// Measured at 1e-4 of the scene's diagonal: 48 pixels of the shadow and about 10 of the
// reflection differed; now none.
TEST(RayOffset, AShadowAndAReflectionDoNotDependOnHowFarTheFloorReaches) {
    const SceneFile plain = ballOnFloor("10");
    const Colour background = plain.options.background;
    const Image shadowed = rendered(plain, Shadows::Ray);
    EXPECT_GT(countsOver(shadowed, shadowed, background).dark, 60) << "a shadow is seen";
    EXPECT_LE(
        countsOver(shadowed, rendered(ballOnFloor("10000"), Shadows::Ray), background).differing,
        2);
    const std::string mirror = R"({"reflectivity": 1, "kd": 0})";
    EXPECT_LE(countsOver(rendered(ballOnFloor("10", mirror), Shadows::None),
                         rendered(ballOnFloor("10000", mirror), Shadows::None), background)
                  .differing,
              2);
}

// Noise and the larger floor's light sent back into the shadow make the pictures differ, not the
// shadow: measured 95 dark pixels on the small floor, 92 on the large (at 1e-4 of the diagonal,
// 50).
// The shadow rays' picture tells where the small floor is seen, as the noise has black pixels.
TEST(RayOffset, APathTracedShadowDoesNotDependOnHowFarTheFloorReaches) {
    const SceneFile small = ballOnFloor("10");
    const Colour background = small.options.background;
    const Image seen = rendered(small, Shadows::Ray);
    const int dark = countsOver(seen, rendered(small, Shadows::None, Gi::Path), background).dark;
    EXPECT_GT(dark, 60);
    EXPECT_GT(
        countsOver(seen, rendered(ballOnFloor("10000"), Shadows::None, Gi::Path), background).dark,
        dark * 4 / 5);
}

} // namespace
} // namespace illum
