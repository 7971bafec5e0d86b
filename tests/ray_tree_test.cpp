// The ray tree a camera sample can spawn (shade/ray_tree): its size where it is known in closed
// form, and render() warning of a material whose k_r + k_t exceed 1 at a depth where the tree
// could grow without end (a scene of two lines).
#include <gtest/gtest.h>

#include "illum.h"
#include "shade/ray_tree.h"
#include "test_util.h"

namespace illum {
namespace {

Material tracing(float kr, float kt, bool fresnel = false) {
    Material m;
    m.reflectivity = Colour(kr);
    m.transparency = Colour(kt);
    m.fresnel = fresnel;
    return m;
}

// k_r = k_t = 1/2: every sequence of d lobes weighs 2^-d, traced while at least 1/256, so
// d <= 8 and the tree holds 2 + 4 + ... + 256 = 510 rays at any max_depth from 8; a mirror of
// k_r 1 one ray a level; 0.9 + 0.9 at max_depth 5 all 2 + ... + 32 = 62, at 64 2^53 or so.
TEST(RayTree, SizeIsTheCountOfSequencesAboveTheLeastWeight) {
    EXPECT_EQ(rayTreeSize(tracing(0.5f, 0.5f), 64), 510);
    EXPECT_EQ(rayTreeSize(tracing(0.5f, 0.5f), 3), 14);
    EXPECT_EQ(rayTreeSize(tracing(1, 0), 64), 64);
    EXPECT_NEAR(rayTreeSize(tracing(0.9f, 0.9f), 5), 62, 1e-9);
    EXPECT_GT(rayTreeSize(tracing(0.9f, 0.9f), 64), 1e15);
    EXPECT_EQ(rayTreeSize(tracing(0, 0), 64), 0);
    // Fresnel glass: F + k_t (1 - F) <= 1, so at most 256 rays a level.
    EXPECT_LE(rayTreeSize(tracing(0, 1, true), 64), 256 * 64);
    // ... whatever its reflectivity, which the shader ignores there (lighting.cpp interfaceAt).
    Material glass = tracing(0, 1, true), mirroredGlass = tracing(0.9f, 1, true);
    glass.translucency = mirroredGlass.translucency = Colour(0.5f);
    EXPECT_EQ(rayTreeSize(mirroredGlass, 64), rayTreeSize(glass, 64));
}

// The count is a bound, not a prediction: inside one cube of k_r + k_t = 1.8 a ray splits into
// one that stays and one that leaves, so the render takes milliseconds though the bound is
// 9e15. It is warned of, naming the material and its numbers; under --gi path, not.
TEST(RayTree, ATreeThatCouldGrowWithoutEndIsWarnedOf) {
    const std::string scene = R"({"image": {"width": 8, "height": 6},
      "camera": {"eye": [0, 0, 0], "target": [0, 0, -1]}, "render": {"max_depth": )";
    const std::string rest = R"(},
      "materials": {"g": {"reflectivity": 0.9, "transparency": 0.9, "ior": 1}},
      "objects": [{"cube": {"size": 1}, "translate": [0, 0, -3], "material": "g"}]})";
    SceneFile deep = test::sceneFileFromJson(scene + "64" + rest);
    Stats stats;
    render(deep.scene, deep.options, stats);
    const std::vector<std::string> warnings = rayTreeWarnings(deep.scene, deep.options);
    ASSERT_EQ(warnings.size(), 1u);
    const std::string& warning = warnings[0];
    EXPECT_NE(warning.find("material \"g\": a camera sample could spawn up to 9.01e+15"),
              std::string::npos)
        << warning;
    EXPECT_NE(warning.find("reflectivity 0.9, transparency 0.9"), std::string::npos);
    EXPECT_NE(warning.find("max_depth 64"), std::string::npos);
    const SceneFile shallow = test::sceneFileFromJson(scene + "5" + rest);
    EXPECT_TRUE(rayTreeWarnings(shallow.scene, shallow.options).empty());
    deep.options.gi = Gi::Path; // one ray a bounce, whatever the coefficients
    EXPECT_TRUE(rayTreeWarnings(deep.scene, deep.options).empty());
}

} // namespace
} // namespace illum
