// Hidden-surface removal by ray casting (Appel 1968): one primary ray per sample, nearest hit
// through a BVH, shaded from the hit's barycentrics by the same shader as the rasterisers.
// In: a Scene and RenderOptions. Out: the linear image, before tone.
#pragma once

#include "core/stats.h"
#include "image/image.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

Image renderRaycast(const Scene& scene, const RenderOptions& options, Stats& stats);

} // namespace illum
