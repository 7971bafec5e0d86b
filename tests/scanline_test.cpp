// The scan-line z-buffer's reason to exist: it streams rows, so its memory grows with the
// image's width and not with its height. Also: rows arrive in order, exactly once.
#include <gtest/gtest.h>

#include <fstream>

#include "heap_counter.h"
#include "hsr/scanline.h"
#include "test_util.h"

namespace illum {
namespace {

SceneFile streamedScene() {
    return test::sceneFileFromJson(R"({
      "camera": {"eye": [0, 1, 4], "target": [0, 0.5, 0]},
      "render": {"hsr": "scanline", "samples": 4},
      "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
      "objects": [{"mesh": "bunny.obj", "scale": 0.12}, {"plane": {"size": 6}}]
    })",
                                   std::string(ILLUM_SOURCE_DIR) + "/scenes/models");
}

// Heap bytes the scan-line render needs beyond what was allocated before it started.
std::size_t peakHeapFor(const SceneFile& file, int width, int height) {
    RenderOptions options = file.options;
    options.width = width;
    options.height = height;
    Stats stats;
    int rows = 0;
    std::size_t before = test::resetHeapPeak();
    renderScanline(file.scene, options, stats, [&](int y, const Colour*) { EXPECT_EQ(y, rows++); });
    EXPECT_EQ(rows, height);
    return test::heapPeak() - before;
}

TEST(Scanline, MemoryGrowsWithWidthNotHeight) {
    // Few triangles, so that the rows, not the triangle table, are what the render holds.
    SceneFile scene = test::sceneFileFromJson(R"({
      "camera": {"eye": [0, 1, 4], "target": [0, 0.5, 0]},
      "render": {"hsr": "scanline", "samples": 4},
      "lights": [{"type": "directional", "direction": [-1, -1, -1]}],
      "objects": [{"sphere": {"segments": 10}}, {"plane": {"size": 6}}]
    })");
    std::size_t square = peakHeapFor(scene, 256, 256);
    std::size_t tall = peakHeapFor(scene, 256, 8192);
    std::size_t wide = peakHeapFor(scene, 8192, 256);
    // 32 times the rows: the same memory, give or take the edge table's slack.
    EXPECT_LT(double(tall), 1.1 * double(square)) << square << " vs " << tall;
    // 32 times the columns: the one-row depth buffer alone (32 bytes a sample) grows by 31 x 256
    // x 32.
    EXPECT_GT(double(wide), double(square) + 31 * 256 * 32) << square << " vs " << wide;
    // And nothing like a full frame: 8192 x 256 x 4 samples of depth alone would be 32 MiB.
    EXPECT_LT(wide, std::size_t(8) << 20);
}

TEST(Scanline, NormalizeStreamsInTwoPassesAndMatchesTheInMemoryTone) {
    SceneFile scene = streamedScene();
    scene.options.tone = Tone::Normalize;
    scene.options.width = 96;
    scene.options.height = 64;
    test::TempDir dir;
    Stats stats;
    renderToFile(scene.scene, scene.options, (dir / "streamed.png").string(), stats);
    Image inMemory = test::renderScene(scene); // render() tones the whole image at once
    writePng(inMemory, (dir / "whole.png").string());
    auto read = [](const std::filesystem::path& p) {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    EXPECT_EQ(read(dir / "streamed.png"), read(dir / "whole.png"));
}

} // namespace
} // namespace illum
