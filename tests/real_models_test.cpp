// Real models: every OBJ, PLY and glTF file of Debian's assimp-testmodels renders or gives a
// clear error (in this process, so the sanitizer build sees it all), the named ones load whole,
// and one mesh in two formats renders alike (gallery_test renders scenes 32 to 34, of these
// models, under every algorithm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "image/compare.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

const fs::path kModels = "/usr/share/assimp/models";

Limits assimpAllowed() {
    Limits limits;
    limits.allowedFolders = {kModels.string()};
    return limits;
}

// A scene of the one model at `path`, its camera fitted to the model's bounds once loaded.
SceneFile modelScene(const fs::path& path, int width = 48, int height = 36) {
    SceneFile file = parseScene(R"({"image": {"width": )" + std::to_string(width) +
                                    R"(, "height": )" + std::to_string(height) + R"(},
            "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
            "lights": [{"type": "ambient", "color": [0.2, 0.2, 0.2]},
                       {"type": "directional", "direction": [-1, -2, -1]}],
            "objects": [{"mesh": ")" +
                                    path.string() + R"("}]})",
                                "model.json", kModels.string(), assimpAllowed());
    if (!file.scene.meshes.empty()) {
        const Bounds b = file.scene.bounds();
        const Point3 centre = (b.lo + b.hi) * 0.5f;
        const float radius = std::max(glm::length(b.hi - b.lo) * 0.5f, 1e-3f);
        Camera& c = file.scene.camera;
        c.target = centre;
        c.eye = centre + glm::normalize(Vector3(1, 0.7f, 1.6f)) * (radius * 2.8f);
        c.near = radius * 0.05f;
        c.far = radius * 10;
    }
    return file;
}

std::vector<fs::path> assimpModels() {
    std::vector<fs::path> out;
    if (!fs::exists(kModels))
        return out;
    for (const auto& entry : fs::recursive_directory_iterator(kModels)) {
        std::string extension = entry.path().extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
        if (entry.is_regular_file() && (extension == ".obj" || extension == ".ply" ||
                                        extension == ".gltf" || extension == ".glb"))
            out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The files that must be refused, each with a clear error (docs/real-models.md says which):
// broken on purpose, binary glTF 1.0, or written wrong.
const std::vector<std::string> kRefused = {
    "OBJ/box_UTF16BE.obj",
    "OBJ/number_formats.obj",
    "PLY/issue623.ply",
    "PLY/pond.0.ply",
    "glTF/BoxTextured-glTF-Binary/BoxTextured.glb",
    "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
    "glTF2/IndexOutOfRange/AllIndicesOutOfRange.gltf",
    "glTF2/IndexOutOfRange/IndexOutOfRange.gltf",
    "glTF2/MissingBin/BoxTextured.gltf",
    "glTF2/RecursiveNodes/RecursiveNodes.gltf",
    "glTF2/SchemaFailures/sceneWrongType.gltf",
    "glTF2/draco/2CylinderEngine.gltf",
    "glTF2/wrongTypes/badArray.gltf",
    "glTF2/wrongTypes/badExtension.gltf",
    "glTF2/wrongTypes/badNumber.gltf",
    "glTF2/wrongTypes/badObject.gltf",
    "glTF2/wrongTypes/badUint.gltf",
    "invalid/empty.ply",
    "invalid/malformed.obj",
    "invalid/malformed2.obj",
};

TEST(RealModels, EveryAssimpTestModelRendersOrSaysWhy) {
    const std::vector<fs::path> models = assimpModels();
    if (models.empty())
        GTEST_SKIP() << "needs Debian's assimp-testmodels (scripts/deps.sh installs it)";
    std::vector<std::string> refused;
    int rendered = 0;
    for (const fs::path& path : models) {
        const std::string name = fs::relative(path, kModels).string();
        SCOPED_TRACE(name);
        SceneFile file;
        try {
            file = modelScene(path);
        } catch (const InputError& e) {
            // A clear error: a message, and a place (the scene's mesh value, or the model's
            // own line) that names a file.
            EXPECT_FALSE(e.message().empty());
            EXPECT_FALSE(e.where().file.empty());
            refused.push_back(name);
            continue;
        }
        const Image image = test::renderScene(file);
        for (const Colour& c : image.pixels)
            ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
        ++rendered;
    }
    std::vector<std::string> expected = kRefused;
    std::sort(expected.begin(), expected.end());
    std::sort(refused.begin(), refused.end());
    EXPECT_EQ(refused, expected);
    EXPECT_EQ(rendered + refused.size(), models.size());
    EXPECT_GE(rendered, 66);
}

TEST(RealModels, TheNamedModelsLoadWhole) {
    if (!fs::exists(kModels))
        GTEST_SKIP() << "needs Debian's assimp-testmodels (scripts/deps.sh installs it)";
    struct Row {
        const char* file;
        std::size_t triangles, meshes;
    };
    for (const Row& row :
         {Row{"PLY/Wuson.ply", 3732, 1}, Row{"OBJ/WusonOBJ.obj", 3732, 1},
          Row{"OBJ/spider.obj", 1312, 4}, // and 56 faces without area, left out
          Row{"glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", 121496, 115}}) {
        SCOPED_TRACE(row.file);
        const SceneFile file = modelScene(kModels / row.file);
        EXPECT_EQ(file.scene.triangleCount(), row.triangles);
        EXPECT_EQ(file.scene.meshes.size(), row.meshes);
    }
}

TEST(RealModels, WusonIsTheSameBullAsPlyAndAsObj) {
    if (!fs::exists(kModels))
        GTEST_SKIP() << "needs Debian's assimp-testmodels (scripts/deps.sh installs it)";
    // The same positions and faces; the PLY's normals are per face (each vertex repeated), the
    // OBJ's smoothed: flat shading, from the winding alone, must then give the same image.
    SceneFile ply = modelScene(kModels / "PLY/Wuson.ply", 96, 72);
    SceneFile obj = modelScene(kModels / "OBJ/WusonOBJ.obj", 96, 72);
    ply.options.shading = obj.options.shading = Shading::Flat;
    obj.scene.camera = ply.scene.camera;
    const Image a = test::renderScene(ply), b = test::renderScene(obj);
    const ImageDifference d = compareImages(a, b, 1.0f / 255);
    EXPECT_LE(d.differingPixels, 2) << "largest error " << d.largestError;
    int bull = 0;
    for (const Colour& c : a.pixels)
        bull += c != Colour(0);
    EXPECT_GT(bull, 96 * 72 / 20);
}

} // namespace
} // namespace illum
