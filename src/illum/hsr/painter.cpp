// The painter's algorithm: vertex stage and clipping as for the z-buffer, then an order far to
// near (hsr/depth_sort, or a centroid sort for the naive variant), then the tiled rasteriser with
// DepthTest::Always, so that the last triangle drawn over a sample is the one it shows; what the
// depth sort left unordered is drawn after those, with the depth test.
#include "hsr/painter.h"

#include <algorithm>
#include <iterator>

#include "hsr/render_shading.h"
#include "raster/tile_renderer.h"
#include "render_memory.h"

namespace illum {

namespace {

// Draws the ordered triangles each over the last (DepthTest::Always), then the left-over ones
// with the depth test, against what the ordered ones left in the visibility buffer.
Image drawInOrder(const DepthSorted& sorted, const Scene& scene, const DepthPlanes& depth,
                  const SurfaceShader& shader, const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const Viewport viewport{options.width, options.height};
    const TileGrid grid(viewport, kTileSize);
    // The triangles are already clipped (and maybe split): count the scene's triangles as in.
    Stats assembly;
    const int threads = threadCount(options);
    const SampleBox samples = SampleBox::of(samplePattern(options.samples));
    BinnedTriangles binned =
        assembleTriangles(sorted.ordered, viewport, depth, grid, threads, assembly, samples);
    for (BinnedTriangles::Chunk& chunk : binned.chunks)
        chunk.test = DepthTest::Always;
    if (!sorted.leftOver.empty()) {
        // Chunks keep their triangles' names (chunk, index) wherever the chunk stands.
        BinnedTriangles rest =
            assembleTriangles(sorted.leftOver, viewport, depth, grid, threads, assembly, samples);
        std::move(rest.chunks.begin(), rest.chunks.end(), std::back_inserter(binned.chunks));
    }
    stats.trianglesIn += std::int64_t(scene.triangleCount());
    stats.trianglesClipped += assembly.trianglesClipped;
    stats.trianglesCulled += assembly.trianglesCulled;
    stats.trianglesRasterized += assembly.trianglesRasterized;
    stats.addStage("setup, bin", timer.ms());
    const CutOuts cutOuts(scene);
    return renderTiles(binned, grid, CameraRays(scene.camera, options.width, options.height),
                       shader, &cutOuts, options, stats);
}

} // namespace

Image renderPainter(const Scene& scene, const RenderOptions& options, Stats& stats,
                    const Limits& limits) {
    StageTimer timer;
    const RenderShading shading(scene, options);
    stats.addStage("shading setup", timer.ms());

    const auto clip = cameraVertices(scene, options, stats);

    const DepthPlanes depth = cameraPlanes(scene);
    DepthSortBudget budget = depthSortBudget(scene.triangleCount());
    const std::uint64_t estimate = estimateRenderBytes(scene, options);
    budget.bytes = limits.maxMemoryBytes > estimate ? limits.maxMemoryBytes - estimate : 0;
    budget.limitBytes = limits.maxMemoryBytes;
    const DepthSorted sorted = depthSort(clipTriangles(scene, clip),
                                         {options.width, options.height}, depth, budget, stats);
    return drawInOrder(sorted, scene, depth, shading.shader(), options, stats);
}

Image drawDepthSorted(const Scene& scene, const RenderOptions& options, const DepthSorted& sorted,
                      Stats& stats) {
    const RenderShading shading(scene, options);
    return drawInOrder(sorted, scene, cameraPlanes(scene), shading.shader(), options, stats);
}

Image renderPainterNaive(const Scene& scene, const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const RenderShading shading(scene, options);
    stats.addStage("shading setup", timer.ms());

    const auto clip = cameraVertices(scene, options, stats);

    timer = StageTimer();
    const Viewport viewport{options.width, options.height};
    const DepthPlanes depth = cameraPlanes(scene);
    std::vector<ClipTriangle> triangles;
    for (const ClipTriangle& t : clipTriangles(scene, clip))
        clipForSetup(t, viewport, depth, triangles, stats);
    stats.addStage("clip", timer.ms());

    timer = StageTimer();
    // The centroid's NDC z, farthest first. NDC z is increasing and affine in -1/w (see
    // depthSpace), so the mean of -1/w orders triangles exactly as the mean of z/w would.
    std::vector<std::pair<double, std::uint32_t>> keys(triangles.size());
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        double sum = 0;
        for (const ClipVertex& v : triangles[i].corners)
            sum -= 1.0 / double(v.position.w);
        keys[i] = {sum / 3, i};
    }
    // Ties by input order, as a stable sort would.
    std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
        return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    DepthSorted sorted;
    sorted.ordered.reserve(triangles.size());
    for (const auto& key : keys)
        sorted.ordered.push_back(triangles[key.second]);
    stats.addStage("sort", timer.ms());

    return drawInOrder(sorted, scene, depth, shading.shader(), options, stats);
}

} // namespace illum
