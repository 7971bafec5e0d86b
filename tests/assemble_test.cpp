// Primitive assembly's promises: a scene's triangles, each vertex projected once, set up exactly
// as the same triangles handed over one by one are; and a triangle that holds no sample between
// its corners is culled without changing a sample of the visibility buffer.
#include <gtest/gtest.h>

#include <cstring>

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
           a.area2 == b.area2 && std::memcmp(a.bias, b.bias, sizeof a.bias) == 0 &&
           std::memcmp(a.invW, b.invW, sizeof a.invW) == 0 &&
           std::memcmp(a.depth, b.depth, sizeof a.depth) == 0 && a.bary[0] == b.bary[0] &&
           a.bary[1] == b.bary[1] && a.bary[2] == b.bary[2] &&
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

} // namespace
} // namespace illum
