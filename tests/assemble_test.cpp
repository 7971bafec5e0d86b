// Primitive assembly's promises: a scene's triangles, each vertex projected once, set up exactly
// as the same triangles handed over one by one are; and a triangle that holds no sample between
// its corners is culled without changing a sample of the visibility buffer; and small triangles,
// whose boxes setup shrinks to the pixels they cover, take the samples their edge functions say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "raster/assemble.h"
#include "raster/rasterize.h"
#include "raster/tile_renderer.h"
#include "raster/vertex.h"
#include "test_util.h"

namespace illum {
namespace {

// A fine sphere seen from just outside it, its near side cut by the near plane, much of it
// outside the view, many of its triangles smaller than a pixel, and a small one beyond the far
// plane: every path of assembly runs (culled, clipped, set up whole, between samples).
const char* kScene = R"({
  "image": { "width": 96, "height": 64 },
  "camera": { "eye": [0, 0, 2], "target": [0, 0, 0], "fov": 90, "near": 1.5, "far": 2.5 },
  "objects": [
    { "sphere": { "radius": 1, "segments": 160 } },
    { "sphere": { "radius": 0.2, "segments": 24 }, "translate": [0.3, 0.1, -3] }
  ]
})";

// Equal in every field; `box`: the pixel boxes too (a sample box tightens them).
bool sameTriangle(const ScreenTriangle& a, const ScreenTriangle& b, bool box = true) {
    return std::memcmp(a.x, b.x, sizeof a.x) == 0 && std::memcmp(a.y, b.y, sizeof a.y) == 0 &&
           a.area2() == b.area2() && std::memcmp(a.bias, b.bias, sizeof a.bias) == 0 &&
           a.invW(0) == b.invW(0) && a.invW(1) == b.invW(1) && a.invW(2) == b.invW(2) &&
           std::memcmp(a.depth, b.depth, sizeof a.depth) == 0 && a.bary(0) == b.bary(0) &&
           a.bary(1) == b.bary(1) && a.bary(2) == b.bary(2) &&
           (!box ||
            (a.minX == b.minX && a.minY == b.minY && a.maxX == b.maxX && a.maxY == b.maxY)) &&
           a.mesh == b.mesh && a.triangle == b.triangle && a.frontFacing == b.frontFacing;
}

TEST(Assemble, SceneVerticesProjectedOnceSetUpAsTrianglesOneByOne) {
    const SceneFile file = test::sceneFileFromJson(kScene);
    const Scene& scene = file.scene;
    RenderOptions options = file.options;
    const Viewport viewport{options.width, options.height};
    const TileGrid grid(viewport, 16);
    Stats stats;
    const auto clip = cameraVertices(scene, options, stats);
    for (int samples : {1, 4}) {
        const SampleBox box = SampleBox::of(samplePattern(samples));
        Stats fromScene, fromList;
        const BinnedTriangles a =
            assembleTriangles(scene, clip, viewport, cameraPlanes(scene), grid, 2, fromScene, box);
        const BinnedTriangles b = assembleTriangles(clipTriangles(scene, clip), viewport,
                                                    cameraPlanes(scene), grid, 1, fromList, box);
        EXPECT_GT(fromScene.trianglesClipped, 0);
        EXPECT_GT(fromScene.trianglesCulled, 0);
        EXPECT_EQ(fromScene.trianglesClipped, fromList.trianglesClipped);
        EXPECT_EQ(fromScene.trianglesCulled, fromList.trianglesCulled);
        ASSERT_EQ(a.chunks.size(), b.chunks.size());
        for (std::size_t c = 0; c < a.chunks.size(); ++c) {
            ASSERT_EQ(a.chunks[c].triangles.size(), b.chunks[c].triangles.size());
            for (std::size_t i = 0; i < a.chunks[c].triangles.size(); ++i)
                ASSERT_TRUE(sameTriangle(a.chunks[c].triangles[i], b.chunks[c].triangles[i]))
                    << "chunk " << c << ", triangle " << i;
            EXPECT_EQ(a.chunks[c].tiles, b.chunks[c].tiles);
        }
    }
}

TEST(Assemble, TrianglesBetweenSamplesAreCulledAndTheSamplesUnchanged) {
    const SceneFile file = test::sceneFileFromJson(kScene);
    const Scene& scene = file.scene;
    const Viewport viewport{file.options.width, file.options.height};
    const TileGrid grid(viewport, kTileSize);
    Stats stats;
    const auto clip = cameraVertices(scene, file.options, stats);
    for (int samples : {1, 2, 4}) {
        const auto pattern = samplePattern(samples);
        Stats whole, between;
        const BinnedTriangles a =
            assembleTriangles(scene, clip, viewport, cameraPlanes(scene), grid, 1, whole);
        const BinnedTriangles b = assembleTriangles(scene, clip, viewport, cameraPlanes(scene),
                                                    grid, 1, between, SampleBox::of(pattern));
        EXPECT_GT(between.trianglesCulled, whole.trianglesCulled) << samples << " samples";
        for (int index = 0; index < grid.count(); ++index) {
            TileBuffer ta = TileBuffer::of(grid, index, viewport, samples);
            TileBuffer tb = ta;
            RasterCounters ca, cb;
            rasterizeTile(a, index, pattern, ta, ca);
            rasterizeTile(b, index, pattern, tb, cb);
            EXPECT_EQ(ca.fragments, cb.fragments);
            for (std::size_t s = 0; s < ta.samples.size(); ++s) {
                ASSERT_EQ(ta.samples[s].depth, tb.samples[s].depth);
                // The names differ (fewer triangles before it in its chunk); the corners do not.
                if (ta.samples[s].triangle == kNoTriangle) {
                    ASSERT_EQ(tb.samples[s].triangle, kNoTriangle);
                    continue;
                }
                ASSERT_TRUE(
                    sameTriangle(a[ta.samples[s].triangle], b[tb.samples[s].triangle], false));
            }
        }
    }
}

// Every sample as the edge functions say, one triangle at a time in draw order: the triangle
// `triangle` (an input triangle's number) that covers it (edge i at least its bias) nearest,
// the first drawn of equal ones, at depth sum float(e_i) * float(depth_i / area2) left to right.
struct Expected {
    float depth = 0;
    std::uint32_t triangle = kNoTriangle;
};
std::vector<Expected> bruteForce(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                                 const std::vector<SampleOffset>& pattern) {
    const int n = int(pattern.size());
    std::vector<Expected> samples(std::size_t(viewport.width) * viewport.height * n);
    for (const ClipTriangle& c : triangles) {
        const auto& v = c.corners;
        const auto t = setupTriangle(v[0], v[1], v[2], viewport, c.mesh, c.triangle);
        if (!t)
            continue;
        const double inverseArea = 1.0 / double(t->area2());
        const float weight[3] = {float(t->depth[0] * inverseArea), float(t->depth[1] * inverseArea),
                                 float(t->depth[2] * inverseArea)};
        // Every pixel the snapped corners' box touches.
        const auto [minX, maxX] = std::minmax({t->x[0], t->x[1], t->x[2]});
        const auto [minY, maxY] = std::minmax({t->y[0], t->y[1], t->y[2]});
        for (int y = std::max(0, minY >> kSubpixelBits);
             y <= std::min(viewport.height - 1, maxY >> kSubpixelBits); ++y)
            for (int x = std::max(0, minX >> kSubpixelBits);
                 x <= std::min(viewport.width - 1, maxX >> kSubpixelBits); ++x)
                for (int s = 0; s < n; ++s) {
                    std::int64_t e[3];
                    edgesAt(*t, x, y, pattern[s], e);
                    if (e[0] < t->bias[0] || e[1] < t->bias[1] || e[2] < t->bias[2])
                        continue;
                    const float depth =
                        float(e[0]) * weight[0] + float(e[1]) * weight[1] + float(e[2]) * weight[2];
                    Expected& out = samples[(std::size_t(y) * viewport.width + x) * n + s];
                    if (depth > out.depth)
                        out = {depth, c.triangle};
                }
    }
    return samples;
}

// A box of at most 4 x 4 pixels set up at one sample a pixel (at `sample`) is tight: its first
// and last columns and rows each hold a pixel whose sample `t` covers.
void expectTightBox(const ScreenTriangle& t, SampleOffset sample) {
    if (t.maxX - t.minX >= 4 || t.maxY - t.minY >= 4)
        return;
    auto covers = [&](int x, int y) {
        std::int64_t e[3];
        edgesAt(t, x, y, sample, e);
        return e[0] >= t.bias[0] && e[1] >= t.bias[1] && e[2] >= t.bias[2];
    };
    auto column = [&](int x) {
        for (int y = t.minY; y <= t.maxY; ++y)
            if (covers(x, y))
                return true;
        return false;
    };
    auto row = [&](int y) {
        for (int x = t.minX; x <= t.maxX; ++x)
            if (covers(x, y))
                return true;
        return false;
    };
    EXPECT_TRUE(column(t.minX) && column(t.maxX) && row(t.minY) && row(t.maxY))
        << "triangle " << t.triangle << ": box " << t.minX << ".." << t.maxX << " x " << t.minY
        << ".." << t.maxY;
}

// Six hundred triangles from a fifth of a pixel to three pixels across, their corners at
// random depths, overlapping, over several tiles and past the screen's sides: assembled (at one
// sample a pixel setup shrinks a box of up to 4 x 4 pixels to the pixels whose sample it covers,
// or culls it) and rasterised (a one-pixel box takes the pixel's samples directly, and at one
// sample a pixel a box of up to 4 x 4 is tested pixel by pixel), every sample holds what the edge
// functions say, and at one sample a pixel each such box's outer columns and rows hold a covered
// sample.
TEST(Assemble, SmallTrianglesTakeTheSamplesTheirEdgeFunctionsCover) {
    const Viewport viewport{24, 16};
    const TileGrid grid(viewport, 8);
    const DepthPlanes planes = DepthPlanes::perspective(0.5f, 10);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0, 1);
    std::vector<ClipTriangle> triangles;
    for (std::uint32_t n = 0; n < 600; ++n) {
        const float cx = unit(random) * viewport.width, cy = unit(random) * viewport.height;
        const float size = 0.2f + 2.8f * unit(random); // pixels across
        const float turn = 6.2831853f * unit(random);
        ClipTriangle& t = triangles.emplace_back();
        for (int k = 0; k < 3; ++k) { // a third of a turn apart, give or take a sixth
            const float angle = turn + 2.0943951f * (float(k) + unit(random) - 0.5f);
            const float x = cx + 0.5f * size * std::cos(angle),
                        y = cy + 0.5f * size * std::sin(angle);
            const float w = 1 + 3 * unit(random);
            // Pixel (x, y) is NDC (2x / width - 1, 1 - 2y / height).
            t.corners[k] = {Point4((2 * x / viewport.width - 1) * w,
                                   (1 - 2 * y / viewport.height) * w, 0.5f * w, w),
                            glm::vec3(k == 0, k == 1, k == 2)};
        }
        t.mesh = 0, t.triangle = n;
    }
    for (int samples : {1, 4}) {
        const auto pattern = samplePattern(samples);
        Stats stats;
        const BinnedTriangles binned =
            assembleTriangles(triangles, viewport, planes, grid, 1, stats, SampleBox::of(pattern));
        const std::vector<Expected> expected = bruteForce(triangles, viewport, pattern);
        int onePixel = 0; // boxes of one pixel, which the rasteriser takes sample by sample
        int small = 0;    // boxes of 2 to 16 pixels within 4 x 4
        for (const BinnedTriangles::Chunk& chunk : binned.chunks)
            for (std::size_t i = 0; i < chunk.triangles.size(); ++i) {
                const ScreenTriangle& t = chunk.triangles[i];
                const int columns = t.maxX - t.minX + 1, rows = t.maxY - t.minY + 1;
                onePixel += columns * rows == 1;
                small += columns * rows > 1 && columns <= 4 && rows <= 4;
            }
        EXPECT_GT(onePixel, 50) << samples << " samples";
        EXPECT_GT(small, 50) << samples << " samples";
        if (samples == 1)
            for (const BinnedTriangles::Chunk& chunk : binned.chunks)
                for (std::size_t i = 0; i < chunk.triangles.size(); ++i)
                    expectTightBox(chunk.triangles[i], pattern[0]);
        std::int64_t fragments = 0, covered = 0;
        for (int index = 0; index < grid.count(); ++index) {
            TileBuffer tile = TileBuffer::of(grid, index, viewport, samples);
            RasterCounters counters;
            rasterizeTile(binned, index, pattern, tile, counters);
            fragments += counters.fragments;
            for (int y = tile.y0; y < tile.y1; ++y)
                for (int x = tile.x0; x < tile.x1; ++x)
                    for (int s = 0; s < samples; ++s) {
                        const VisibilitySample& got = tile.samples[tile.index(x, y, s)];
                        const Expected& want =
                            expected[(std::size_t(y) * viewport.width + x) * samples + s];
                        const auto where = ::testing::Message()
                                           << samples << " samples, pixel " << x << ", " << y
                                           << ", sample " << s;
                        if (want.triangle == kNoTriangle) {
                            ASSERT_EQ(got.triangle, kNoTriangle) << where;
                            continue;
                        }
                        ++covered;
                        ASSERT_NE(got.triangle, kNoTriangle) << where;
                        ASSERT_EQ(binned[got.triangle].triangle, want.triangle) << where;
                        ASSERT_EQ(got.depth, want.depth) << where;
                    }
        }
        EXPECT_GT(covered, std::int64_t(viewport.width) * viewport.height * samples / 2);
        EXPECT_GT(fragments, covered); // triangles overlap
    }
}

} // namespace
} // namespace illum
