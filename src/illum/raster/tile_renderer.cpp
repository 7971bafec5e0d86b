#include "raster/tile_renderer.h"

#include "core/parallel.h"
#include "raster/vertex.h"

namespace illum {

namespace {

// Shades every visible sample of a tile and box-filters each pixel's samples into the image.
void shadeAndResolve(const TileBuffer& tile, const BinnedTriangles& triangles,
                     const std::vector<SampleOffset>& pattern, const SurfaceShader& shader,
                     Colour background, Image& image) {
    const int n = int(pattern.size());
    const float weight = 1.0f / float(n);
    for (int y = tile.y0; y < tile.y1; ++y) {
        for (int x = tile.x0; x < tile.x1; ++x) {
            Colour sum(0);
            for (int s = 0; s < n; ++s) {
                const VisibilitySample& sample = tile.samples[tile.index(x, y, s)];
                if (sample.triangle == kNoTriangle) {
                    sum += background;
                    continue;
                }
                const ScreenTriangle& t = triangles[sample.triangle];
                std::int64_t e[3];
                edgesAt(t, x, y, pattern[s], e);
                Interpolated at = interpolate(t, e[0], e[1], e[2]);
                sum += shader.shade(t.mesh, t.triangle, at.bary, t.frontFacing, at.w);
            }
            image.at(x, y) = sum * weight;
        }
    }
}

} // namespace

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
    StageTimer timer;
    auto clip = transformVertices(scene, clipFromWorld(scene, options), threadCount(options));
    stats.addStage("vertex", timer.ms());
    return clip;
}

Image renderTiles(const BinnedTriangles& binned, const TileGrid& grid, DepthTest test,
                  const SurfaceShader& shader, const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const std::vector<SampleOffset> pattern = samplePattern(options.samples);
    Image image(options.width, options.height, options.background);
    std::vector<RasterCounters> counters(grid.count());
    parallelFor(grid.count(), threadCount(options), [&](int index) {
        TileBuffer tile =
            TileBuffer::of(grid, index, {options.width, options.height}, int(pattern.size()));
        rasterizeTile(binned, index, pattern, test, tile, counters[index]);
        shadeAndResolve(tile, binned, pattern, shader, options.background, image);
    });
    for (const RasterCounters& c : counters) {
        stats.fragments += c.fragments;
        stats.depthTestPasses += c.depthTestPasses;
    }
    stats.addStage("rasterize, shade", timer.ms());
    return image;
}

} // namespace illum
