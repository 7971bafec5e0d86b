// Hidden-surface removal by the z-buffer (Catmull 1974), as a tiled rasteriser: vertex stage,
// clip, setup, bin, then per tile rasterise into a visibility buffer, shade, resolve.
// In: a Scene and RenderOptions. Out: the linear image, before tone.
#pragma once

#include "core/stats.h"
#include "image/eye.h"
#include "image/image.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// The linear image; or, given `finish`, each pixel already through the eye and clamped.
Image renderZBuffer(const Scene& scene, const RenderOptions& options, Stats& stats,
                    const ClampedThroughEye* finish = nullptr);

} // namespace illum
