// Global illumination by Monte Carlo path tracing (Kajiya 1986): the rendering equation
// L_o = L_e + integral f L_i cos(theta_i) dw_i estimated along random paths from the eye, with
// next-event estimation to every light, combined with BSDF sampling by the power heuristic
// (Veach 1997), and Russian roulette.
// In: a Scene and RenderOptions (samples, max_depth, time limit). Out: the linear image.
#pragma once

#include "core/stats.h"
#include "image/image.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// Path bounces before Russian roulette may end a path.
inline constexpr int kRouletteAfter = 3;

/// The path-traced image: options.samples paths per pixel (or as many whole samples per pixel
/// as options.timeLimit allows, at least one, said in stats.notes), through the ray caster's
/// BVH. Surfaces are lit from both sides; camera rays that meet nothing see the background,
/// and so does any path that leaves the scene (it is a uniform sky). Where the scene has fog,
/// what a camera ray brings back is depth-cued by the depth of its first hit, as in the local
/// model.
Image renderPathTraced(const Scene& scene, const RenderOptions& options, Stats& stats);

} // namespace illum
