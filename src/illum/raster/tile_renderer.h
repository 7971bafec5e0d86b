// The rasteriser's back end, shared by the z-buffer and the painter's algorithm: per screen
// tile, in parallel, rasterise into a visibility buffer, shade each visible sample, resolve.
// In: binned screen triangles and a shader. Out: the linear image, before tone.
#pragma once

#include "core/stats.h"
#include "image/image.h"
#include "raster/assemble.h"
#include "raster/rasterize.h"
#include "render_options.h"
#include "shade/surface_shader.h"

namespace illum {

inline constexpr int kTileSize = 64;

Image renderTiles(const BinnedTriangles& binned, const TileGrid& grid, DepthTest test,
                  const SurfaceShader& shader, const RenderOptions& options, Stats& stats);

/// clipFromWorld for the scene's camera at the options' aspect ratio.
Matrix4 clipFromWorld(const Scene& scene, const RenderOptions& options);

/// The scene's camera's near and far planes, for clipping.
DepthPlanes cameraPlanes(const Scene& scene);

/// The vertex stage for the scene's camera, timed into `stats`: clip-space positions per mesh
/// and vertex.
std::vector<std::vector<Point4>> cameraVertices(const Scene& scene, const RenderOptions& options,
                                                Stats& stats);

} // namespace illum
