// Vertex colours (PLY red/green/blue/alpha, glTF COLOR_0) multiply the colour Od, interpolated as
// texture coordinates are under every algorithm, a flat face's the mean of its corners'; glTF's
// alphaMode MASK cuts out where the base colour's alpha (factor, texture, COLOR_0) is below
// alphaCutoff.
#include <gtest/gtest.h>

#include <filesystem>

#include "scene/gltf_loader.h"
#include "scene/ply_loader.h"
#include "test_util.h"
#include "texture/image_file.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

const fs::path kSamples = "/usr/share/assimp/models";

// A square of side 2 facing +z, as two triangles (0, 1, 2) and (0, 2, 3), its left corners red
// and its right ones blue (uchar 255 and 0, which sRGB-decode to exactly 1 and 0), the top ones
// with alpha 0.
std::string colouredSquarePly() {
    return "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
           "property uchar alpha\nelement face 2\nproperty list uchar int vertex_indices\n"
           "end_header\n"
           "-1 -1 0 255 0 0 255\n1 -1 0 0 0 255 255\n1 1 0 0 0 255 0\n-1 1 0 255 0 0 0\n"
           "3 0 1 2\n3 0 2 3\n";
}

TEST(VertexColours, PlyColoursAreReadAsFractionsOfTheirTypeSrgbDecoded) {
    test::TempDir dir;
    const ObjModel square = loadPly(dir.write("square.ply", colouredSquarePly()));
    ASSERT_EQ(square.meshes.size(), 1u);
    const std::vector<glm::vec4>& c = square.meshes[0].colours;
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(c[2], glm::vec4(0, 0, 1, 0));
    // ushort and float colours, named diffuse_*, and no alpha: opaque.
    const ObjModel named = loadPly(dir.write(
        "named.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nproperty ushort diffuse_red\nproperty float diffuse_green\n"
                     "property double diffuse_blue\nelement face 1\n"
                     "property list uchar int vertex_indices\nend_header\n"
                     "0 0 0 65535 0.5 0.25\n1 0 0 0 0 0\n0 1 0 0 0 0\n3 0 1 2\n"));
    ASSERT_EQ(named.meshes.size(), 1u);
    ASSERT_EQ(named.meshes[0].colours.size(), 3u);
    test::expectNear(glm::vec3(named.meshes[0].colours[0]),
                     {1, srgbToLinear(0.5f), srgbToLinear(0.25f)});
    EXPECT_EQ(named.meshes[0].colours[0].a, 1);
    // A file without colours has none.
    EXPECT_TRUE(loadPly(dir.write("plain.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                               "property float x\nproperty float y\n"
                                               "property float z\nelement face 1\n"
                                               "property list uchar int vertex_indices\n"
                                               "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"))
                    .meshes[0]
                    .colours.empty());
}

// assimp's float-colour PLY (written by MeshLab's VCG library): a blue opaque triangle.
TEST(VertexColours, AssimpsFloatColourPlyIsBlue) {
    const fs::path file = kSamples / "PLY/float-color.ply";
    if (!fs::exists(file))
        GTEST_SKIP() << "needs Debian's assimp-testmodels (scripts/deps.sh installs it)";
    const ObjModel model = loadPly(file.string());
    ASSERT_EQ(model.meshes.size(), 1u);
    ASSERT_EQ(model.meshes[0].colours.size(), 3u);
    for (const glm::vec4& c : model.meshes[0].colours)
        EXPECT_EQ(c, glm::vec4(0, 0, 1, 1));
}

// The square fills a 66 x 66 image (eye at distance 1, fov 90); lit by ambient light alone
// (ka 1, Od white), a pixel is the colour interpolated at its centre: at x, the fraction
// f = (x + 1/2) / 66 of the way from the red side to the blue one, (1 - f, 0, f). A flat face is
// its corners' mean: (1/3, 0, 2/3) below the diagonal (triangle 0, 1, 2), (2/3, 0, 1/3) above.
SceneFile squareScene(const test::TempDir& dir, const std::string& shading, Hsr hsr) {
    SceneFile file = test::sceneFileFromJson(
        R"({"image": {"width": 66, "height": 66}, "render": {"shading": ")" + shading + R"("},
            "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 90},
            "materials": {"white": {"ka": 1, "kd": 0}},
            "lights": [{"type": "ambient"}],
            "objects": [{"mesh": "square.ply", "material": "white"}]})",
        dir.path().string());
    file.options.hsr = hsr;
    return file;
}

TEST(VertexColours, MultiplyTheColourInterpolatedUnderEveryAlgorithmAndMode) {
    test::TempDir dir;
    dir.write("square.ply", colouredSquarePly());
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast})
        for (const char* shading : {"phong", "gouraud", "flat"}) {
            SCOPED_TRACE(std::string(nameOf(kHsrNames, hsr)) + " " + shading);
            const Image image = test::renderScene(squareScene(dir, shading, hsr));
            const bool flat = std::string(shading) == "flat";
            int checked = 0;
            for (int y = 0; y < 66; ++y)
                for (int x = 0; x < 66; ++x) {
                    const float f = (float(x) + 0.5f) / 66, up = 1 - (float(y) + 0.5f) / 66;
                    if (flat && std::abs(f - up) < 0.05f)
                        continue; // near the diagonal, the faces' shared edge
                    const Colour expected = !flat    ? Colour(1 - f, 0, f)
                                            : up < f ? Colour(1.0f / 3, 0, 2.0f / 3)
                                                     : Colour(2.0f / 3, 0, 1.0f / 3);
                    const Colour c = image.at(x, y);
                    ASSERT_NEAR(c.r, expected.r, 2e-3f) << x << ", " << y;
                    ASSERT_NEAR(c.g, expected.g, 2e-3f) << x << ", " << y;
                    ASSERT_NEAR(c.b, expected.b, 2e-3f) << x << ", " << y;
                    ++checked;
                }
            EXPECT_GT(checked, 3800); // of 4356
        }
}

// A glTF square of side 2 facing +z (corners (-1, -1), (1, -1), (1, 1), (-1, 1)) with COLOR_0
// as normalized unsigned bytes, red on the left, blue on the right, alpha 1 at the bottom and 0
// at the top, and the material `material` (JSON).
std::string colouredSquareGltf(const std::string& material) {
    const std::string data =
        test::bytesOf(std::vector<float>{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}) +
        test::bytesOf(
            std::vector<std::uint8_t>{255, 0, 0, 255, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 0, 0}) +
        test::bytesOf(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3});
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1},
                                    "indices": 2, "material": 0}]}],
        "materials": [)" +
           material + R"(],
        "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 4},
                      {"bufferView": 1, "componentType": 5121, "normalized": true,
                       "type": "VEC4", "count": 4},
                      {"bufferView": 2, "componentType": 5123, "type": "SCALAR", "count": 6}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48},
                        {"buffer": 0, "byteOffset": 48, "byteLength": 16},
                        {"buffer": 0, "byteOffset": 64, "byteLength": 12}],
        "buffers": [{"byteLength": 76, "uri": "data:application/octet-stream;base64,)" +
           test::base64(data) + R"("}]})";
}

// glTF's colours are linear: COLOR_0 as stored, times the base colour. A dielectric (metallic 0)
// under ambient light alone is ka Od = 0.2 Od.
Image renderGltfSquare(const test::TempDir& dir, const std::string& material, Hsr hsr) {
    dir.write("square.gltf", colouredSquareGltf(material));
    SceneFile file = test::sceneFileFromJson(
        R"({"image": {"width": 66, "height": 66}, "render": {"shading": "phong"},
            "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 90},
            "lights": [{"type": "ambient"}], "objects": [{"mesh": "square.gltf"}]})",
        dir.path().string());
    file.options.hsr = hsr;
    return test::renderScene(file);
}

// The alpha at height Y is (1 - Y) / 2 (COLOR_0's, interpolated), times baseColorFactor's 0.5:
// below alphaCutoff 0.25 above Y = 0, the image's top half. Opaque, the alpha is not looked at.
TEST(VertexColours, GltfColoursAndAlphaMaskUnderEveryAlgorithm) {
    test::TempDir dir;
    const std::string masked =
        R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.5], "metallicFactor": 0},
            "alphaMode": "MASK", "alphaCutoff": 0.25})";
    const std::string opaque =
        R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.5], "metallicFactor": 0}})";
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast}) {
        SCOPED_TRACE(nameOf(kHsrNames, hsr));
        for (const std::string* material : {&masked, &opaque}) {
            const Image image = renderGltfSquare(dir, *material, hsr);
            for (int y = 0; y < 66; ++y) {
                const float up = 1 - 2 * (float(y) + 0.5f) / 66; // Y
                if (std::abs(up) < 0.05f)
                    continue;
                for (int x = 0; x < 66; ++x) {
                    const float f = (float(x) + 0.5f) / 66;
                    const Colour c = image.at(x, y);
                    if (material == &masked && up > 0) {
                        ASSERT_EQ(c, Colour(0)) << x << ", " << y; // the background
                        continue;
                    }
                    ASSERT_NEAR(c.r, 0.2f * (1 - f), 2e-3f) << x << ", " << y;
                    ASSERT_NEAR(c.b, 0.2f * f, 2e-3f) << x << ", " << y;
                }
            }
        }
    }
}

TEST(VertexColours, GltfAlphaModes) {
    test::TempDir dir;
    const std::string path = (dir / "square.gltf").string();
    // MASK: the cutoff and the factor's alpha onto the rule; no texture, so no alpha map.
    ObjModel model = parseGltf(
        colouredSquareGltf(R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.5]},
                               "alphaMode": "MASK", "alphaCutoff": 0.3})"),
        path);
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_TRUE(model.materials[0].cutOut.mask);
    EXPECT_FLOAT_EQ(model.materials[0].cutOut.cutoff, 0.3f);
    EXPECT_FLOAT_EQ(model.materials[0].cutOut.factor, 0.5f);
    EXPECT_FALSE(model.materials[0].maps.alpha);
    EXPECT_TRUE(model.warnings.empty());
    // BLEND: drawn as MASK at 0.5, with a warning.
    model = parseGltf(colouredSquareGltf(R"({"name": "glass", "alphaMode": "BLEND"})"), path);
    EXPECT_TRUE(model.materials[0].cutOut.mask);
    EXPECT_EQ(model.materials[0].cutOut.cutoff, 0.5f);
    ASSERT_EQ(model.warnings.size(), 1u);
    EXPECT_EQ(model.warnings[0], path + ": materials[0] (glass): alphaMode BLEND is drawn as MASK "
                                        "with alphaCutoff 0.5 (illum does not blend)");
    // OPAQUE (the default): no mask.
    EXPECT_FALSE(parseGltf(colouredSquareGltf("{}"), path).materials[0].cutOut.mask);
    // A base colour texture with an alpha channel is the mask's alpha map too; one without is not.
    const std::string rgba = test::pngOf(1, 1, 6, 8, {10, 20, 30, 40});
    dir.write("rgba.png", rgba);
    dir.write("rgb.png", test::rgbPng(1, 1, {10, 20, 30}));
    for (const char* image : {"rgba.png", "rgb.png"}) {
        model = parseGltf(test::gltfSquare(R"({"pbrMetallicRoughness": {"baseColorTexture":
                                                   {"index": 0}}, "alphaMode": "MASK"})",
                                           image),
                          path);
        const MaterialMaps& maps = model.materials[0].maps;
        ASSERT_TRUE(maps.colour);
        if (std::string(image) == "rgba.png")
            EXPECT_EQ(maps.alpha.texture, maps.colour.texture);
        else
            EXPECT_FALSE(maps.alpha);
    }
}

} // namespace
} // namespace illum
