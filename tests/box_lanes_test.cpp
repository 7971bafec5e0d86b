#include "raster/box_lanes.h"

#include <gtest/gtest.h>

#include <random>

#include "raster/sample_pattern.h"
#include "raster/setup.h"

namespace illum {
namespace {

// Overlapping triangles of every size, some reaching past the tile, drawn by each instruction
// set's lanes this CPU runs, give each sample what the scalar arithmetic gives it: covered where
// every edge value is at least its bias, depth the sum of each value, as float, times its
// corner's depth over twice the area, left to right; written where nearer (or, for a chunk
// drawn without the test, always); fragments and passes counted. The tile is 61 pixels wide, so
// that the lanes' last group of a row may reach past the tile's memory.
TEST(BoxLanes, EachVariantGivesEachSampleTheScalarCoverageAndDepthTest) {
    const Viewport viewport{61, 45};
    std::mt19937 random(5);
    std::uniform_real_distribution<float> centre(-1.1f, 1.1f), size(0.02f, 1.2f), w(1, 4);
    std::vector<ScreenTriangle> triangles;
    PieceStore pieces; // every corner's barycentrics (1, 0, 0): pieces
    while (triangles.size() < 60) {
        const float cx = centre(random), cy = centre(random), r = size(random);
        auto at = [&](float dx, float dy) {
            return ClipVertex{Point4(cx + dx * r, cy + dy * r, 0, 1) * w(random), {1, 0, 0}};
        };
        if (auto t =
                setupTriangle(at(0, 0), at(1, 0.3f), at(0.2f, 1), viewport, 0,
                              std::uint32_t(triangles.size()), DepthKey::InverseW, {}, &pieces))
            triangles.push_back(*t);
    }
    for (DepthTest test : {DepthTest::Nearer, DepthTest::Always}) {
        BinnedTriangles binned;
        BinnedTriangles::Chunk& chunk = binned.chunks.emplace_back();
        for (const ScreenTriangle& t : triangles)
            chunk.triangles.push_back(t);
        chunk.tiles = TileLists(std::vector<TileBox>(triangles.size(), {0, 0, 0, 0}), 1, 1);
        chunk.test = test;
        for (int samples : {1, 4}) {
            const std::vector<SampleOffset> pattern = samplePattern(samples);
            TileBuffer expected(0, 0, viewport.width, viewport.height, samples);
            RasterCounters counted;
            for (std::uint16_t i = 0; i < triangles.size(); ++i) {
                const ScreenTriangle& t = triangles[i];
                const double inverseArea = 1.0 / double(t.area2());
                for (int y = t.minY; y <= t.maxY; ++y)
                    for (int x = t.minX; x <= t.maxX; ++x)
                        for (int s = 0; s < samples; ++s) {
                            std::int64_t e[3];
                            edgesAt(t, x, y, pattern[s], e);
                            if (e[0] < t.bias[0] || e[1] < t.bias[1] || e[2] < t.bias[2])
                                continue;
                            const float depth = float(e[0]) * float(t.depth[0] * inverseArea) +
                                                float(e[1]) * float(t.depth[1] * inverseArea) +
                                                float(e[2]) * float(t.depth[2] * inverseArea);
                            VisibilitySample& out = expected.samples[expected.index(x, y, s)];
                            ++counted.fragments;
                            if (test == DepthTest::Always || depth > out.depth) {
                                out = {depth, BinnedTriangles::id(0, i)};
                                ++counted.depthTestPasses;
                            }
                        }
            }
            for (Isa isa : {Isa::Baseline, Isa::Avx2}) {
                if (!cpuRuns(isa))
                    continue;
                TileBuffer tile(0, 0, viewport.width, viewport.height, samples);
                RasterCounters counters;
                rasterizeTile(binned, 0, pattern, tile, counters, nullptr, isa);
                EXPECT_EQ(counters.fragments, counted.fragments) << isaName(isa);
                EXPECT_EQ(counters.depthTestPasses, counted.depthTestPasses) << isaName(isa);
                for (std::size_t k = 0; k < tile.samples.size(); ++k) {
                    ASSERT_EQ(tile.samples[k].triangle, expected.samples[k].triangle)
                        << isaName(isa) << " " << samples << " sample " << k;
                    ASSERT_EQ(tile.samples[k].depth, expected.samples[k].depth)
                        << isaName(isa) << " " << samples << " sample " << k;
                }
            }
        }
    }
}

} // namespace
} // namespace illum
