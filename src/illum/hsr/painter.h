// Hidden-surface removal by the painter's algorithm: order the triangles far to near and draw
// each over what is already there (Newell, Newell & Sancha 1972), on the z-buffer's rasteriser.
// In: a Scene and RenderOptions. Out: the linear image, before tone.
#pragma once

#include <cstdint>
#include <vector>

#include "core/stats.h"
#include "image/image.h"
#include "raster/assemble.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// Newell, Newell & Sancha's depth sort, complete: cyclic overlaps and interpenetrating
/// triangles are split, so the picture is the z-buffer's.
Image renderPainter(const Scene& scene, const RenderOptions& options, Stats& stats);

/// The painter's algorithm as often taught: triangles sorted by their centroids' depth and
/// nothing more, which is wrong wherever that order is not a visibility order.
Image renderPainterNaive(const Scene& scene, const RenderOptions& options, Stats& stats);

/// What the depth sort did, beyond what Stats counts.
struct DepthSortCounts {
    std::int64_t pairsTested = 0; // pairs whose screen boxes and depth ranges overlap
    std::int64_t moves = 0;       // a triangle moved ahead of the one that hid it
    std::int64_t splits = 0;      // triangles cut in pieces by another's plane
    std::int64_t fallbacks = 0;   // drawn out of order: no split would help, or budget spent
};

/// Clip-space triangles, clipped for setup, split where needed, in drawing order (far to near).
struct DepthSorted {
    std::vector<ClipTriangle> triangles;
    DepthSortCounts counts;
};

/// Newell, Newell & Sancha's depth sort of clip-space triangles (any w; they are clipped here).
/// Runs on one thread, so the order never depends on the thread count.
DepthSorted depthSort(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                      const DepthPlanes& depth, Stats& stats);

} // namespace illum
