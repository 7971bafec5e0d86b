// Cut-out alpha: where a material's alpha map is below 1/2 there is no surface, under every
// visibility algorithm, for secondary rays, and for shadow rays and shadow maps alike.
#include <gtest/gtest.h>

#include "raster/tile_renderer.h"
#include "scene/cut_out.h"
#include "test_util.h"

namespace illum {
namespace {

// A 2 x 2 checker alpha map (white: solid; black: a hole) on a green square of side 2 at y = 1,
// over a red floor at y = 0, seen straight down by ambient light alone. As in the colour-map
// test of surface_shader_test, the first colour (here solid) lies at the top right and bottom
// left of the picture, the second (the holes) at the top left and bottom right. `pane` adds a
// pane of ior 1 that passes everything (k_t = 1, nothing else) between the eye and the square,
// so the square and the floor are seen only by refracted rays.
SceneFile cutOutSquare(Hsr hsr, bool pane, const std::string& filter = "trilinear") {
    const std::string paneObject =
        pane ? R"(, {"plane": {"size": 4}, "translate": [0, 3, 0], "material": "pane"})" : "";
    SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 32, "height": 32},
      "camera": {"eye": [0, 10, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 10},
      "textures": {"holes": {"checker": {"colors": [[1, 1, 1], [0, 0, 0]], "squares": 2},
                             "filter": ")" + filter +
                                             R"("}},
      "materials": {"square": {"color": [0, 1, 0], "ka": 1, "kd": 0, "alpha_map": "holes"},
                    "floor": {"color": [1, 0, 0], "ka": 1, "kd": 0},
                    "pane": {"ka": 0, "kd": 0, "transparency": 1, "ior": 1}},
      "lights": [{"type": "ambient"}],
      "objects": [{"plane": {"size": 2}, "translate": [0, 1, 0], "material": "square"},
                  {"plane": {"size": 8}, "material": "floor"})" +
                                             paneObject + R"(]
    })");
    file.options.hsr = hsr;
    return file;
}

void expectHoles(const Image& image) {
    const Colour green(0, 1, 0), red(1, 0, 0);
    EXPECT_EQ(image.at(24, 8), green); // solid
    EXPECT_EQ(image.at(8, 24), green);
    EXPECT_EQ(image.at(8, 8), red); // holes: the floor behind
    EXPECT_EQ(image.at(24, 24), red);
}

class CutOut : public ::testing::TestWithParam<Hsr> {};

TEST_P(CutOut, HolesShowWhatIsBehind) {
    for (const char* filter : {"nearest", "bilinear", "trilinear", "anisotropic"}) {
        SCOPED_TRACE(filter);
        const Image image = test::renderScene(cutOutSquare(GetParam(), false, filter));
        expectHoles(image);
        // The same picture as the z-buffer's, but where a hole's edge crosses a sample.
        const Image reference = test::renderScene(cutOutSquare(Hsr::ZBuffer, false, filter));
        int differing = 0;
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x)
                differing += image.at(x, y) != reference.at(x, y);
        EXPECT_LE(differing, 2);
    }
}

TEST_P(CutOut, SecondaryRaysPassThroughTheHoles) {
    expectHoles(test::renderScene(cutOutSquare(GetParam(), true)));
}

// The square at y = 1 under a light straight overhead casts its shadow on the floor at y = 0, the
// holes' squares lit, the solid ones dark; the camera looks in under it from the side. Shadow
// rays and shadow maps both, under every algorithm.
TEST_P(CutOut, ShadowsHaveTheHoles) {
    for (const char* shadows : {"ray", "map"}) {
        SCOPED_TRACE(shadows);
        SceneFile file = test::sceneFileFromJson(R"({
          "image": {"width": 160, "height": 120},
          "camera": {"eye": [0, 0.5, 6], "target": [0, 0.2, 0], "fov": 40},
          "render": {"shadows": ")" + std::string(shadows) +
                                                 R"("},
          "textures": {"holes": {"checker": {"colors": [[1, 1, 1], [0, 0, 0]], "squares": 2}}},
          "materials": {"square": {"alpha_map": "holes"},
                        "floor": {"color": [0.8, 0.8, 0.8], "ka": 0.1, "kd": 1}},
          "lights": [{"type": "ambient"}, {"type": "directional", "direction": [0, -1, 0]}],
          "objects": [{"plane": {"size": 2}, "translate": [0, 1, 0], "material": "square"},
                      {"plane": {"size": 8}, "material": "floor"}]
        })");
        file.options.hsr = GetParam();
        const Image image = test::renderScene(file);
        const Matrix4 clip = clipFromWorld(file.scene, file.options);
        auto floorAt = [&](float x, float z) {
            const glm::vec2 p = test::toScreen(clip * Point4(x, 0, z, 1), 160, 120);
            return image.at(int(p.x), int(p.y)).g;
        };
        // Under the first colour (solid: u, v < 1/2 is -x, +z; and +x, -z) the floor is in
        // shadow, ambient alone (0.1 x 0.8); under the holes lit, 0.08 + 0.8.
        EXPECT_NEAR(floorAt(-0.5f, 0.5f), 0.08f, 0.01f);
        EXPECT_NEAR(floorAt(0.5f, -0.5f), 0.08f, 0.01f);
        EXPECT_NEAR(floorAt(-0.5f, -0.5f), 0.88f, 0.01f);
        EXPECT_NEAR(floorAt(0.5f, 0.5f), 0.88f, 0.01f);
        // Beside the square the floor is lit, and the square itself (its solid squares) is seen.
        EXPECT_NEAR(floorAt(2.5f, 0.5f), 0.88f, 0.01f);
    }
}

std::string hsrName(const ::testing::TestParamInfo<Hsr>& param) {
    std::string name = nameOf(kHsrNames, param.param);
    std::erase(name, '-');
    return name;
}

INSTANTIATE_TEST_SUITE_P(Hsr, CutOut,
                         ::testing::Values(Hsr::ZBuffer, Hsr::Painter, Hsr::PainterNaive,
                                           Hsr::Scanline, Hsr::Raycast),
                         hsrName);

// The rule itself: the alpha channel where the image has one, else its first channel; below 1/2
// a hole; a mesh whose material has no alpha map has none.
TEST(CutOuts, AHoleIsAlphaBelowOneHalf) {
    const Scene scene = test::sceneFromJson(R"({
      "camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1]},
      "textures": {"holes": {"checker": {"colors": [[0.6, 0, 0], [0.4, 1, 1]], "squares": 2},
                             "filter": "nearest"}},
      "materials": {"cut": {"alpha_map": "holes"}},
      "objects": [{"plane": {"size": 2}, "material": "cut"}, {"plane": {"size": 2}}]
    })");
    const CutOuts cutOuts(scene);
    ASSERT_TRUE(cutOuts.any());
    ASSERT_TRUE(cutOuts.cutsOut(0));
    ASSERT_FALSE(cutOuts.cutsOut(1));
    // Find, on the first mesh, points whose uv lie in the first square and in the second.
    const Mesh& mesh = scene.meshes[0];
    int solid = 0, holes = 0;
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f)
        for (glm::vec3 bary : {glm::vec3(0.6f, 0.2f, 0.2f), glm::vec3(0.2f, 0.6f, 0.2f),
                               glm::vec3(0.2f, 0.2f, 0.6f)}) {
            const TexCoord uv = uvAt(mesh, f, bary);
            const bool first = (uv.x < 0.5f) == (uv.y < 0.5f);
            EXPECT_EQ(cutOuts.hole(0, f, bary), !first) << uv.x << ", " << uv.y;
            EXPECT_FALSE(cutOuts.hole(1, f, bary));
            (first ? solid : holes) += 1;
        }
    EXPECT_GT(solid, 0);
    EXPECT_GT(holes, 0);
}

} // namespace
} // namespace illum
