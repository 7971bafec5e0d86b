// Hidden-surface removal by the painter's algorithm: order the triangles far to near and draw
// each over what is already there (Newell, Newell & Sancha 1972), on the z-buffer's rasteriser.
// In: a Scene and RenderOptions. Out: the linear image, before tone.
#pragma once

#include "core/limits.h"
#include "core/stats.h"
#include "hsr/depth_sort.h"
#include "image/image.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// Newell, Newell & Sancha's depth sort, complete: cyclic overlaps and interpenetrating
/// triangles are split, so the picture is the z-buffer's. Within hsr/depth_sort's budget: what
/// it leaves unordered is drawn last with a depth test (and a warning in `stats`); what its
/// pieces take beyond estimateRenderBytes counts against `limits.maxMemoryBytes`.
Image renderPainter(const Scene& scene, const RenderOptions& options, Stats& stats,
                    const Limits& limits = {});

/// Draws what a depth sort gave for the scene's camera: its ordered triangles each over the
/// last, then its left-over ones with the depth test (renderPainter's last stage).
Image drawDepthSorted(const Scene& scene, const RenderOptions& options, const DepthSorted& sorted,
                      Stats& stats);

/// The painter's algorithm as often taught: triangles sorted by their centroids' depth and
/// nothing more, which is wrong wherever that order is not a visibility order.
Image renderPainterNaive(const Scene& scene, const RenderOptions& options, Stats& stats);

} // namespace illum
