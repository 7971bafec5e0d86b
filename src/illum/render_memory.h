// How much memory a render will take at its peak, estimated from the scene and the options
// before anything is allocated, so that render() can refuse a render that would not fit.
// In: a Scene and RenderOptions. Out: bytes; tests/render_memory_test.cpp holds it above what
// each algorithm really allocates, and not far above.
#pragma once

#include <cstdint>

#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// How the estimate counts the z-buffer's bin entries (a triangle's index in each tile it
/// touches): each triangle projected as assembly will (Counted), or at most the tiles its mesh's
/// box covers (Bounded: no pass over the vertices but the box's, never fewer than Counted, and
/// Counted for a mesh whose box reaches the near or far plane or the guard band), or none (None:
/// a lower bound on the estimate, from the counts alone).
enum class BinEntries { Counted, Bounded, None };

/// The peak heap bytes of rendering `scene` with `options`: the image (unless `streamed`, as
/// renderToFile runs the scan-line algorithm), the algorithm's buffers and per-triangle data,
/// and shadow maps or the shadow rays' BVH.
std::uint64_t estimateRenderBytes(const Scene& scene, const RenderOptions& options,
                                  bool streamed = false, BinEntries counting = BinEntries::Counted);

} // namespace illum
