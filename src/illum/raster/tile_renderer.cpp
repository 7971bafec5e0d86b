#include "raster/tile_renderer.h"

#include "core/parallel.h"
#include "raster/vertex.h"

namespace illum {

Matrix4 clipFromWorld(const Scene& scene, const RenderOptions& options) {
    const Camera& camera = scene.camera;
    return camera.clipFromCamera(float(options.width) / float(options.height)) *
           camera.cameraFromWorld();
}

DepthPlanes cameraPlanes(const Scene& scene) {
    return DepthPlanes::perspective(scene.camera.near, scene.camera.far);
}

std::vector<std::vector<Point4>> cameraVertices(const Scene& scene, const RenderOptions& options,
                                                Stats& stats) {
    FrameStorage storage;
    cameraVertices(scene, options, stats, storage);
    return std::move(storage.clip);
}

const std::vector<std::vector<Point4>>& cameraVertices(const Scene& scene,
                                                       const RenderOptions& options, Stats& stats,
                                                       FrameStorage& storage) {
    StageTimer timer;
    transformVertices(scene, clipFromWorld(scene, options), threadCount(options), storage.clip);
    stats.addStage("vertex", timer.ms());
    return storage.clip;
}

void rasterizeTiles(const BinnedTriangles& binned, const TileGrid& grid,
                    const std::vector<SampleOffset>& pattern, const CutOuts* cutOuts,
                    const RenderOptions& options, Stats& stats,
                    const std::function<void(const TileBuffer&, int)>& resolve) {
    std::vector<RasterCounters> counters(grid.count());
    if (options.progress)
        options.progress->expect(grid.count());
    parallelFor(grid.count(), threadCount(options), [&](int index) {
        TileBuffer tile =
            TileBuffer::unopened(grid, index, {options.width, options.height}, int(pattern.size()));
        rasterizeTile(binned, index, pattern, tile, counters[index], cutOuts);
        resolve(tile, index);
        if (options.progress)
            options.progress->done();
    });
    for (const RasterCounters& c : counters) {
        stats.fragments += c.fragments;
        stats.depthTestPasses += c.depthTestPasses;
    }
}

} // namespace illum
