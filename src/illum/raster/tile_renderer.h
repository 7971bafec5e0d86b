// The rasteriser's back end, shared by the z-buffer and the painter's algorithm: per screen
// tile, in parallel, rasterise into a visibility buffer, hand each visible sample to the shader
// as a surface hit seen along the camera's ray, resolve.
// In: binned screen triangles, the camera's rays and a shader. Out: the linear image, before tone.
#pragma once

#include <concepts>
#include <functional>

#include "core/stats.h"
#include "image/image.h"
#include "raster/assemble.h"
#include "raster/rasterize.h"
#include "ray/camera_rays.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

inline constexpr int kTileSize = 64;

/// What the tile loop needs of a shader: the colour of a camera sample, from its surface hit and
/// its eye-space depth, counting the rays it takes (shade/surface_shader.h is the one there is),
/// the rays it took before any sample, and whether a mesh's samples need their pixel footprint
/// (only textured ones do, so an untextured render computes none).
template <class S>
concept SampleShader = requires(const S& shader, const SurfaceHit& hit, float zEye, RayCounts& rays,
                                int mesh) {
    { shader.shadeSample(hit, zEye, rays) } -> std::convertible_to<Colour>;
    { shader.setupRays() } -> std::convertible_to<RayCounts>;
    { shader.needsFootprint(mesh) } -> std::convertible_to<bool>;
};

/// Rasterises every tile of `grid` in parallel, the holes of `cutOuts` (null: none) left open,
/// and calls
/// `resolve` on each finished tile's visibility buffer with the tile's index, on the thread that
/// drew it; counts fragments into `stats`.
void rasterizeTiles(const BinnedTriangles& binned, const TileGrid& grid,
                    const std::vector<SampleOffset>& pattern, const CutOuts* cutOuts,
                    const RenderOptions& options, Stats& stats,
                    const std::function<void(const TileBuffer&, int)>& resolve);

/// The image: each visible sample shaded (a shader template, so no call per sample is
/// indirect), each pixel the box filter of its samples; the holes of `cutOuts` (null: none) show
/// what is behind them.
template <SampleShader Shader>
Image renderTiles(const BinnedTriangles& binned, const TileGrid& grid, const CameraRays& camera,
                  const Shader& shader, const CutOuts* cutOuts, const RenderOptions& options,
                  Stats& stats) {
    StageTimer timer;
    const std::vector<SampleOffset> pattern = samplePattern(options.samples);
    const int n = int(pattern.size());
    const float weight = 1.0f / float(n);
    Image image(options.width, options.height, options.background);
    std::vector<RayCounts> rays(grid.count()); // each tile its own
    rasterizeTiles(
        binned, grid, pattern, cutOuts, options, stats, [&](const TileBuffer& tile, int index) {
            for (int y = tile.y0; y < tile.y1; ++y) {
                for (int x = tile.x0; x < tile.x1; ++x) {
                    Colour sum(0);
                    for (int s = 0; s < n; ++s) {
                        const VisibilitySample& sample = tile.samples[tile.index(x, y, s)];
                        if (sample.triangle == kNoTriangle) {
                            sum += options.background;
                            continue;
                        }
                        const ScreenTriangle& t = binned[sample.triangle];
                        std::int64_t e[3];
                        edgesAt(t, x, y, pattern[s], e);
                        const Interpolated at = interpolate(t, e[0], e[1], e[2]);
                        const Ray ray = camera
                                            .at(float(x) + float(pattern[s].x) / kSubpixel,
                                                float(y) + float(pattern[s].y) / kSubpixel)
                                            .ray;
                        const auto pixel = std::uint32_t(y * options.width + x);
                        sum += shader.shadeSample({t.mesh, t.triangle, at.bary, t.frontFacing, ray,
                                                   pixel, std::uint32_t(s),
                                                   shader.needsFootprint(t.mesh)
                                                       ? pixelFootprint(t, at)
                                                       : PixelFootprint{}},
                                                  at.w, rays[index]);
                    }
                    image.at(x, y) = sum * weight;
                }
            }
        });
    stats.rays += shader.setupRays();
    stats.rays.primary += std::int64_t(options.width) * options.height * n;
    for (const RayCounts& r : rays)
        stats.rays += r;
    stats.addStage("rasterize, shade", timer.ms());
    return image;
}

/// clipFromWorld for the scene's camera at the options' aspect ratio.
Matrix4 clipFromWorld(const Scene& scene, const RenderOptions& options);

/// The scene's camera's near and far planes, for clipping.
DepthPlanes cameraPlanes(const Scene& scene);

/// The vertex stage for the scene's camera, timed into `stats`: clip-space positions per mesh
/// and vertex.
std::vector<std::vector<Point4>> cameraVertices(const Scene& scene, const RenderOptions& options,
                                                Stats& stats);

} // namespace illum
