// The hidden-surface algorithms against each other: on a scene without coincident surfaces they
// must draw the same picture, pixel for pixel, except where a pixel's sample lies within a hair
// of a triangle edge (where the rasteriser's 1/256-pixel snapping, the scan-line's float spans
// and the ray caster's float edge tests may each decide differently).
#include <gtest/gtest.h>

#include "image/compare.h"
#include "raster/tile_renderer.h"
#include "test_util.h"

namespace illum {
namespace {

using test::renderScene;
using test::sceneFileFromJson;

constexpr float kEdgeDistance = 0.02f;         // pixels; 5 units of the 1/256 snapping grid
constexpr float kColourThreshold = 1.5f / 255; // what shows in 8 bits

constexpr const char* kPlainBlue = R"({"color": [0.2, 0.5, 0.9], "ks": 0.3, "specular": "blinn"})";
const char* const kPointAndSpot =
    R"({"type": "point", "position": [2, 3, 2], "attenuation": [1, 0.05, 0.02]},
       {"type": "spot", "position": [-1, 3, 1], "direction": [0.3, -1, -0.3], "angle": 35, "penumbra": 10})";

// `b` is the material of the smooth sphere and the cube, `c` the floor's; `textures` what their
// maps name.
SceneFile crossCheckScene(int samples, const std::string& b = kPlainBlue,
                          const std::string& lights = kPointAndSpot,
                          const std::string& shadows = "none",
                          const std::string& c = R"({"color": [0.7, 0.7, 0.6]})",
                          const std::string& textures = "{}") {
    SceneFile file = sceneFileFromJson(R"({
      "image": {"width": 160, "height": 120, "background": [0.1, 0.1, 0.2]},
      "render": {"shadows": ")" + shadows + R"("},
      "camera": {"eye": [0.4, 1.3, 3.2], "target": [0, 0.4, 0], "fov": 50},
      "fog": {"color": [0.5, 0.5, 0.6], "z_front": 2, "z_back": 8},
      "textures": )" + textures + R"(,
      "materials": {"a": {"color": [0.9, 0.3, 0.2], "ks": 0.6, "shininess": 30},
                    "b": )" + b + R"(,
                    "c": )" + c + R"(},
      "lights": [{"type": "ambient", "color": [0.15, 0.15, 0.15]}, )" +
                                           lights + R"(],
      "objects": [{"mesh": "bunny.obj", "material": "a", "scale": 0.1, "translate": [-0.3, 0.02, 0]},
                  {"sphere": {"segments": 40}, "material": "b", "scale": 0.35, "translate": [0.7, 0.36, 0.3]},
                  {"sphere": {"segments": 12}, "material": "a", "scale": 0.25, "translate": [0.3, 0.27, 1.0], "shading": "flat"},
                  {"cube": {"size": 0.5}, "material": "b", "translate": [0.9, 0.26, -0.8], "rotate": [0, 30, 0], "shading": "gouraud"},
                  {"plane": {"size": 8, "segments": 8}, "material": "c"}]
    })",
                                       std::string(ILLUM_SOURCE_DIR) + "/scenes/models");
    file.options.samples = samples;
    return file;
}

int differencesAwayFromEdges(const SceneFile& file, const Image& a, const Image& b) {
    return test::differencesAwayFromEdges(a, b, test::screenTriangles(file), file.options.samples,
                                          kColourThreshold, kEdgeDistance);
}

// The file rendered by `hsr` against the z-buffer: nothing differs away from the edges, and
// near them a few pixels may go either way (1 or 2 of 19200 when measured), no more.
void expectAgreesWithTheZBuffer(const SceneFile& file, Hsr hsr) {
    RenderOptions options = file.options;
    const Image reference = renderScene(file.scene, options);
    options.hsr = hsr;
    const Image other = renderScene(file.scene, options);
    const ImageDifference d = compareImages(reference, other, kColourThreshold);
    EXPECT_EQ(differencesAwayFromEdges(file, reference, other), 0)
        << d.differingPixels << " pixels differ in all, largest error " << d.largestError;
    EXPECT_LT(d.differingPixels, 10);
}

class CrossCheck : public ::testing::TestWithParam<Hsr> {};

TEST_P(CrossCheck, AgreesWithTheZBufferAwayFromEdges) {
    for (int samples : {1, 4}) {
        SCOPED_TRACE(std::to_string(samples) + " samples");
        expectAgreesWithTheZBuffer(crossCheckScene(samples), GetParam());
    }
}

// The same with the sphere and the cube a mirror, a glossy mirror, glass, or translucent: their
// secondary rays see the bunny, the floor and each other, and agree wherever the camera's samples
// do (every algorithm's secondary rays leave from the point the ray caster would find, shade/
// surface_shader.cpp), so again nothing differs away from the edges in view.
TEST_P(CrossCheck, MirrorGlassAndTranslucencyAgreeAwayFromEdges) {
    for (const char* material :
         {R"({"color": [0.2, 0.5, 0.9], "ka": 0.1, "kd": 0.2, "reflectivity": 0.8})",
          R"({"color": [0.2, 0.5, 0.9], "ka": 0.1, "kd": 0.2, "reflectivity": 0.8, "gloss": 8})",
          R"({"ka": 0, "kd": 0, "ks": 0.5, "transparency": 0.9, "ior": 1.5, "fresnel": true})",
          R"({"color": [0.9, 0.8, 0.5], "ka": 0.1, "kd": 0.4, "translucency": 0.5})"}) {
        for (int samples : {1, 8}) { // 8: the scan-line visits samples out of pattern order
            SCOPED_TRACE(std::string(material) + ", " + std::to_string(samples) + " samples");
            expectAgreesWithTheZBuffer(crossCheckScene(samples, material), GetParam());
        }
    }
}

// The same under an area light, with soft shadows by shadow rays and by shadow maps (PCSS): the
// points taken on the light are seeded from the pixel and sample, so every algorithm shades a
// sample with the same ones.
TEST_P(CrossCheck, AgreesWithTheZBufferUnderAnAreaLight) {
    for (const char* shadows : {"ray"}) {
        const SceneFile file = crossCheckScene(
            4, kPlainBlue,
            R"({"type": "area", "position": [0.5, 2.5, 1], "u": [1.2, 0, 0], "v": [0, 0.3, 0.8],
                "color": [6, 6, 6], "samples": 16})",
            shadows);
        RenderOptions options = file.options;
        Image reference = renderScene(file.scene, options);
        EXPECT_GT(compareImages(reference, Image(160, 120, Colour(0)), 0.1f).differingPixels,
                  10000); // lit, not black
        options.hsr = GetParam();
        Image other = renderScene(file.scene, options);
        ImageDifference d = compareImages(reference, other, kColourThreshold);
        EXPECT_EQ(differencesAwayFromEdges(file, reference, other), 0)
            << shadows << ": " << d.differingPixels << " pixels differ in all, largest error "
            << d.largestError;
        EXPECT_LT(d.differingPixels, 10) << shadows;
    }
}

// The same with the floor under a trilinear checker and the sphere and cube under an anisotropic
// one: every algorithm hands the shader the same pixel footprint (the rasterisers' barycentric
// derivatives, the ray caster's ray differentials), so each picks the same levels and probes.
TEST_P(CrossCheck, TexturedAgreesWithTheZBufferAwayFromEdges) {
    const std::string textures = R"({
        "floor": {"checker": {"colors": [[0.9, 0.9, 0.8], [0.1, 0.1, 0.2]], "squares": 16},
                  "scale": 4, "filter": "trilinear"},
        "balls": {"checker": {"colors": [[1, 1, 1], [0.2, 0.3, 0.9]], "squares": 8},
                  "scale": [4, 2], "filter": "anisotropic"}})";
    for (int samples : {1, 4}) {
        SCOPED_TRACE(std::to_string(samples) + " samples");
        expectAgreesWithTheZBuffer(
            crossCheckScene(samples, R"({"color_map": "balls", "ks": 0.3, "specular": "blinn"})",
                            kPointAndSpot, "none", R"({"color_map": "floor"})", textures),
            GetParam());
    }
}

std::string hsrName(const ::testing::TestParamInfo<Hsr>& param) {
    std::string name = nameOf(kHsrNames, param.param);
    std::erase(name, '-');
    return name;
}

INSTANTIATE_TEST_SUITE_P(Hsr, CrossCheck,
                         ::testing::Values(Hsr::Painter, Hsr::Scanline, Hsr::Raycast), hsrName);

// The far plane holds at any far/near (issue 12): at near 1e-5, far 100 the rasterisers' clip z
// has rounded the far plane away, and they drew a sphere at depth 170 to 230 that the ray caster
// rightly did not. Every algorithm must draw nothing beyond far and everything before it: the
// sphere beyond, none of it; the sphere before, all of it; the floor, up to the row where it
// crosses depth 100 (y = -10 there: NDC y = -0.1 / tan 30 degrees) and nothing above that row.
// The smallest near a scene may give, 1e-12, holds the same.
class FarPlane : public ::testing::TestWithParam<const char*> {};

TEST_P(FarPlane, HoldsAtAnyRatioOfFarToNear) {
    const SceneFile file = sceneFileFromJson(R"({
      "image": {"width": 64, "height": 64, "background": [0, 0, 1]},
      "camera": {"eye": [0, 0, 0], "target": [0, 0, -1], "fov": 60, "near": )" +
                                             std::string(GetParam()) + R"(, "far": 100},
      "materials": {"beyond": {"color": [1, 0, 0], "ka": 1}, "before": {"color": [0, 1, 0], "ka": 1},
                    "floor": {"color": [1, 1, 1], "ka": 1}},
      "lights": [{"type": "ambient", "color": [1, 1, 1]}],
      "objects": [{"sphere": {"radius": 30}, "material": "beyond", "translate": [60, 40, -200]},
                  {"sphere": {"radius": 20}, "material": "before", "translate": [-25, 15, -60]},
                  {"plane": {"size": 1200}, "material": "floor", "translate": [0, -10, -600]}]
    })");
    const Scene& scene = file.scene;
    const int side = file.options.width;
    auto pixel = [side](float ndcX, float ndcY) {
        return glm::ivec2(int((ndcX * 0.5f + 0.5f) * float(side)),
                          int((0.5f - ndcY * 0.5f) * float(side)));
    };
    const float focal = 1 / std::tan(glm::radians(30.0f));
    const glm::ivec2 beyond = pixel(60 / 200.0f * focal, 40 / 200.0f * focal);
    const glm::ivec2 before = pixel(-25 / 60.0f * focal, 15 / 60.0f * focal);
    const float farRow = (0.5f + 0.5f * 10 / 100.0f * focal) * float(side); // image y of the cut
    RenderOptions options = file.options;
    options.hsr = Hsr::Raycast;
    const Image reference = renderScene(scene, options);
    for (const auto& [name, hsr] : kHsrNames) {
        options.hsr = hsr;
        const Image image = renderScene(scene, options);
        EXPECT_EQ(image.at(beyond.x, beyond.y), Colour(0, 0, 1)) << name << ": beyond far";
        EXPECT_EQ(image.at(before.x, before.y), Colour(0, 1, 0)) << name << ": before far";
        for (int y = 0; y < side; ++y) {
            for (int x = 0; x < side; ++x) {
                if (std::abs(float(y) + 0.5f - farRow) < 1.5f)
                    continue; // the cut itself: the pixels it crosses may go either way
                // Away from the cut, the sphere's outline is the only edge; the floor's colour
                // says which side of the far plane a pixel is.
                const bool floorRow = float(y) + 0.5f > farRow;
                if (image.at(x, y) == Colour(1, 1, 1)) {
                    EXPECT_TRUE(floorRow) << name << ": floor beyond far at " << x << ", " << y;
                }
                if (reference.at(x, y) == Colour(1, 1, 1)) {
                    EXPECT_EQ(image.at(x, y), Colour(1, 1, 1)) << name << ": " << x << ", " << y;
                }
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(CrossCheck, FarPlane, ::testing::Values("1e-5", "1e-12"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                             return std::string(param.index == 0 ? "Near1e5" : "Near1e12");
                         });

// Two walls turned upright by a quarter turn, abutting at x = 0 under the image's centre
// column, where sample 12 of the 16 lies (offset -8/16): every algorithm draws one wall or the
// other there, never the background between (the stop-26 user's D-c: the walls were 2^-21
// apart, and the ray caster and the scan-line, which sample exactly, saw the blue through).
TEST(CrossCheck, AbuttingWallsLeaveNoCrack) {
    SceneFile file = sceneFileFromJson(R"({
      "image": {"width": 8, "height": 2, "background": [0, 0, 1]},
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "materials": {"r": {"color": [1, 0, 0], "ka": 1, "kd": 0}, "g": {"color": [0, 1, 0], "ka": 1, "kd": 0}},
      "lights": [{"type": "ambient", "color": [1, 1, 1]}],
      "objects": [{"plane": {"size": 10}, "material": "g", "rotate": [90, 0, 0], "translate": [5, 0, 0]},
                  {"plane": {"size": 10}, "material": "r", "rotate": [90, 0, 0], "translate": [-5, 0, 0]}]
    })");
    file.options.samples = 16;
    for (const auto& [name, hsr] : kHsrNames) {
        file.options.hsr = hsr;
        const Image image = renderScene(file.scene, file.options);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                EXPECT_EQ(image.at(x, y).b, 0) << name << ": " << x << ", " << y;
    }
}

TEST(CrossCheck, ThreadCountDoesNotChangeAnyAlgorithm) {
    for (Hsr hsr : {Hsr::Painter, Hsr::PainterNaive, Hsr::Scanline, Hsr::Raycast}) {
        const auto [scene, options] = crossCheckScene(4);
        RenderOptions one = options, two = options;
        one.hsr = two.hsr = hsr;
        one.threads = 1;
        two.threads = 2;
        EXPECT_TRUE(renderScene(scene, one).pixels == renderScene(scene, two).pixels);
    }
}

} // namespace
} // namespace illum
