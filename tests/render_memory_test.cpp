// The memory estimate that --max-memory is checked against, held to what each algorithm really
// allocates (counted by tests/heap_counter): never below it, or the limit would let through a
// render that does not fit; and not far above it, or the limit would refuse real work.
#include <gtest/gtest.h>

#include "heap_counter.h"
#include "illum.h"
#include "render_memory.h"
#include "test_util.h"

namespace illum {
namespace {

struct MemoryCase {
    const char* name;
    std::string json; // objects, lights and render settings
    int width, height, samples;
    std::string camera = R"("camera": {"eye": [1, 2, 5], "target": [0, 0, 0]})";
};

std::ostream& operator<<(std::ostream& out, const MemoryCase& c) {
    return out << c.name;
}

// Many copies of one object, as a JSON list of objects.
std::string copies(int count, const std::string& object) {
    std::string objects = R"("objects": [)";
    for (int i = 0; i < count; ++i)
        objects += (i ? ", " : "") + object;
    return objects + "]";
}

// Thin strips across the whole width of a wide image, one above the other: each triangle is
// binned into every tile of its row (the z-buffer's bins once took 4.5 times the estimate
// for triangles that each touch many tiles).
std::string stripsAcross(int count) {
    std::string objects = R"("objects": [)";
    for (int i = 0; i < count; ++i)
        objects += std::string(i ? ", " : "") +
                   R"({"plane": {"size": 1}, "scale": [1200, 1, 0.005], "rotate": [90, 0, 0], )" +
                   R"("translate": [0, )" + std::to_string(-1.9 + 3.8 * i / count) + ", 0]}";
    return objects + "]";
}

const MemoryCase kCases[] = {
    {"ManySmallTriangles", R"("objects": [{"sphere": {"segments": 400}}])", 256, 256, 1},
    {"LargeImageFewTriangles", R"("objects": [{"cube": {}}])", 2048, 2048, 1},
    {"ManySamples", R"("objects": [{"sphere": {"segments": 64}}])", 256, 256, 64},
    {"TrianglesAcrossManyTiles",
     R"("objects": [{"plane": {"size": 4, "segments": 100}, "rotate": [80, 0, 0]}])", 1024, 1024,
     1},
    {"ShadowMaps",
     R"("objects": [{"sphere": {"segments": 96}}, {"plane": {"size": 8}, "translate": [0, -1, 0]}],
        "lights": [{"type": "point", "position": [2, 3, 2], "shadow": {"resolution": 512}},
                   {"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0], "angle": 40},
                   {"type": "directional", "direction": [-1, -1, 0],
                    "shadow": {"resolution": 1024}}])",
     256, 256, 1},
    {"AreaLightSoftShadowMap",
     R"("objects": [{"sphere": {"segments": 96}}, {"plane": {"size": 8}, "translate": [0, -1, 0]}],
        "lights": [{"type": "area", "position": [0, 3, 0], "u": [1, 0, 0], "v": [0, 0, -1],
                    "shadow": {"resolution": 1024}}])",
     256, 256, 1},
    {"PointLightWithALargeMap",
     R"("objects": [{"cube": {}}],
        "lights": [{"type": "point", "position": [2, 3, 2], "shadow": {"resolution": 2048}}])",
     64, 64, 1},
    {"TrianglesEachInManyTiles", stripsAcross(4096), 16384, 64, 1,
     R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})"},
    // One screen-covering square many times over: every pair overlaps, so the painter's depth
    // sort once listed each triangle in each of its n / 2 grid cells, n^2 / 2 entries in all.
    {"ScreenCoveringTrianglesRepeated",
     copies(500, R"({"plane": {"size": 40}, "rotate": [90, 0, 0]})"), 128, 128, 1,
     R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})"},
};

const Hsr kAlgorithms[] = {Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast};

class RenderMemory : public testing::TestWithParam<MemoryCase> {};

TEST_P(RenderMemory, EstimateBoundsWhatEveryAlgorithmAllocates) {
    const MemoryCase& c = GetParam();
    const SceneFile file = test::sceneFileFromJson("{" + c.camera + ", " + c.json + "}");
    const Scene& scene = file.scene;
    for (Hsr hsr : kAlgorithms) {
        for (Shadows shadows : {Shadows::None, Shadows::Map, Shadows::Ray}) {
            if (scene.lights.empty() && shadows != Shadows::None)
                continue;
            SCOPED_TRACE(nameOf(kHsrNames, hsr) + " shadows " + nameOf(kShadowNames, shadows));
            RenderOptions options = file.options;
            options.width = c.width;
            options.height = c.height;
            options.samples = c.samples;
            options.hsr = hsr;
            options.shadows = shadows;
            options.threads = 2;
            const double estimate = double(estimateRenderBytes(scene, options));
            Stats stats;
            std::size_t before = test::resetHeapPeak();
            Image image = render(scene, options, stats);
            const double peak = double(test::heapPeak() - before);
            const std::string figures = "peak " + std::to_string(peak / (1 << 20)) +
                                        " MiB, estimate " + std::to_string(estimate / (1 << 20)) +
                                        " MiB";
            EXPECT_GE(estimate, peak) << figures;
            // Measured: 1.0 to 2.7 times the peak; 4 leaves room for the algorithms to change.
            EXPECT_LE(estimate, 4 * peak + double(1 << 20)) << figures;
            // render() checks the limit against the bound from the meshes' boxes first, and
            // counts the bin entries only where the bound does not fit: the bound must never be
            // below the count, or a render the limit refused would pass.
            EXPECT_GE(double(estimateRenderBytes(scene, options, false, BinEntries::Bounded)),
                      estimate);
        }
    }
}

// The heap peak of rendering `scene` at 16 x 16 with shadow maps, and its estimate.
std::pair<double, double> shadowMapPeakAndEstimate(const Scene& scene) {
    RenderOptions options;
    options.width = options.height = 16;
    options.shadows = Shadows::Map;
    options.threads = 2;
    const double estimate = double(estimateRenderBytes(scene, options));
    Stats stats;
    std::size_t before = test::resetHeapPeak();
    Image image = render(scene, options, stats);
    return {double(test::heapPeak() - before), estimate};
}

std::string figures(std::pair<double, double> peakAndEstimate) {
    return "peak " + std::to_string(peakAndEstimate.first / (1 << 20)) + " MiB, estimate " +
           std::to_string(peakAndEstimate.second / (1 << 20)) + " MiB";
}

// A light's map is made once and moved into place: a spot light's 2048 x 2048 map (16 MiB) took
// twice that when an initializer list copied it, and the estimate counted the copy. (Issue 12's
// 16384-texel point light, 6 GiB of maps, is the PointLightWithALargeMap case above at 2048.)
TEST(RenderMemory, AShadowMapIsMadeOnceAndCountedOnce) {
    Scene scene = test::sceneFromJson(
        R"({"camera": {"eye": [1, 2, 5], "target": [0, 0, 0]},
            "lights": [{"type": "spot", "position": [0, 4, 0], "direction": [0, -1, 0],
                        "angle": 30, "shadow": {"resolution": 2048}}],
            "objects": [{"cube": {}}]})");
    const auto [peak, estimate] = shadowMapPeakAndEstimate(scene);
    const double map = 2048.0 * 2048 * sizeof(float);
    EXPECT_LT(peak, 1.25 * map) << figures({peak, estimate});
    EXPECT_GE(estimate, peak) << figures({peak, estimate});
    EXPECT_LE(estimate, 1.25 * map) << figures({peak, estimate});
}

// A shadow pass bins its triangles as the camera's pass does, from the light's view: a floor of
// wide strips under a point light spans every tile of its rows in the face below the light (it
// was assumed to touch a few tiles a triangle).
TEST(RenderMemory, ShadowMapPassesAreEstimatedFromTheLightsViews) {
    test::TempDir dir;
    // A 6 x 6 floor cut into 16384 rows of two triangles, each as wide as the floor.
    constexpr int kRows = 16384;
    std::string strips;
    for (int i = 0; i <= kRows; ++i) {
        const std::string z = std::to_string(-3 + 6.0 * i / kRows);
        strips += "v -3 0 " + z + "\nv 3 0 " + z + "\n";
    }
    for (int i = 0; i < kRows; ++i) {
        const int left = 2 * i + 1, right = left + 1; // then left + 2, right + 2 on the next row
        strips += "f " + std::to_string(left) + " " + std::to_string(left + 2) + " " +
                  std::to_string(right + 2) + "\nf " + std::to_string(left) + " " +
                  std::to_string(right + 2) + " " + std::to_string(right) + "\n";
    }
    dir.write("strips.obj", strips);
    Scene scene = test::sceneFromJson(
        R"({"camera": {"eye": [0, 4, 6], "target": [0, 0, 0]},
            "lights": [{"type": "point", "position": [0, 3, 0], "shadow": {"resolution": 2048}}],
            "objects": [{"mesh": "strips.obj"}]})",
        dir.path().string());
    const auto [peak, estimate] = shadowMapPeakAndEstimate(scene);
    EXPECT_GE(estimate, peak) << figures({peak, estimate});
    EXPECT_LE(estimate, 1.5 * peak) << figures({peak, estimate});
}

INSTANTIATE_TEST_SUITE_P(Cases, RenderMemory, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<MemoryCase>& row) {
                             return std::string(row.param.name);
                         });

} // namespace
} // namespace illum
