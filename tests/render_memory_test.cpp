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
    {"TrianglesEachInManyTiles", stripsAcross(4096), 16384, 64, 1,
     R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})"},
};

const Hsr kAlgorithms[] = {Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast};

class RenderMemory : public testing::TestWithParam<MemoryCase> {};

TEST_P(RenderMemory, EstimateBoundsWhatEveryAlgorithmAllocates) {
    const MemoryCase& c = GetParam();
    Scene scene = test::sceneFromJson("{" + c.camera + ", " + c.json + "}");
    for (Hsr hsr : kAlgorithms) {
        for (Shadows shadows : {Shadows::None, Shadows::Map, Shadows::Ray}) {
            if (scene.lights.empty() && shadows != Shadows::None)
                continue;
            SCOPED_TRACE(nameOf(kHsrNames, hsr) + " shadows " + nameOf(kShadowNames, shadows));
            RenderOptions options = scene.options;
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
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, RenderMemory, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<MemoryCase>& row) {
                             return std::string(row.param.name);
                         });

} // namespace
} // namespace illum
