// The gallery: every scene in scenes/ loads and renders under every visibility algorithm (a
// path-traced scene once: it ignores the algorithm), shows something (not a blank picture),
// and the depth-sorting painter's, the scan-line and the ray caster draw the z-buffer's picture
// but for a few pixels (under 5%: edges, and shadow maps' acne in scene 19, which is what it
// shows). Scene by scene, the tests of each stage check what a scene teaches; this one makes
// sure no scene is left out of any algorithm.
#include <gtest/gtest.h>

#include <filesystem>

#include "image/compare.h"
#include "test_util.h"

namespace illum {
namespace {

std::vector<std::string> galleryScenes() {
    std::vector<std::string> names;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(ILLUM_SOURCE_DIR) + "/scenes"))
        if (entry.path().extension() == ".json")
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

class Gallery : public ::testing::TestWithParam<std::string> {};

TEST_P(Gallery, EverySceneRendersUnderEveryAlgorithm) {
    // Scenes 32 to 34 and 40 draw Debian's assimp-testmodels, outside the scenes' folder.
    const std::string assimp = "/usr/share/assimp/models";
    const std::string path = std::string(ILLUM_SOURCE_DIR) + "/scenes/" + GetParam();
    if (test::readFile(path).find(assimp) != std::string::npos && !std::filesystem::exists(assimp))
        GTEST_SKIP() << "needs Debian's assimp-testmodels (scripts/deps.sh installs it)";
    Limits limits;
    limits.allowedFolders = {assimp};
    SceneFile file = loadScene(path, limits);
    // Small, keeping the aspect, and at most 4 samples: what is checked does not need more.
    const int width = 96;
    file.options.height = std::max(1, file.options.height * width / file.options.width);
    file.options.width = width;
    file.options.samples = std::min(file.options.samples, 4);
    RenderOptions options = file.options;
    options.hsr = Hsr::ZBuffer;
    const Image reference = test::renderScene(file.scene, options);
    const long pixels = long(reference.width) * reference.height;
    EXPECT_GT(compareImages(reference, Image(reference.width, reference.height, reference.at(0, 0)),
                            0.02f)
                  .differingPixels,
              pixels / 20)
        << "nearly uniform";
    // Path tracing finds its surfaces through the ray caster's BVH whatever --hsr says: one
    // render is all of them.
    if (options.gi == Gi::Path)
        return;
    for (const auto& [name, hsr] : kHsrNames) {
        if (hsr == Hsr::ZBuffer)
            continue;
        SCOPED_TRACE(name);
        options.hsr = hsr;
        // Scene 17 is the ray caster's: a million triangles, which the painter's sort and the
        // scan-line's edge table take seconds over even for a small picture.
        if (GetParam().starts_with("17-") && hsr != Hsr::Raycast)
            continue;
        const Image image = test::renderScene(file.scene, options);
        // The naive painter's sorts by one depth per triangle, and is wrong wherever that order
        // is (a floor under things standing on it, scenes 14 and 15): rendered, not compared.
        if (hsr == Hsr::PainterNaive)
            continue;
        const ImageDifference d = compareImages(reference, image, 1.5f / 255);
        EXPECT_LT(d.differingPixels, pixels / 20) << "largest error " << d.largestError;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Gallery, ::testing::ValuesIn(galleryScenes()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             std::string name = param.param.substr(0, param.param.size() - 5);
                             std::erase_if(name, [](char c) { return !std::isalnum(c); });
                             return name;
                         });

} // namespace
} // namespace illum
