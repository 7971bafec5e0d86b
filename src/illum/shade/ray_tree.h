// The ray tree a camera sample can spawn (Whitted 1980): at each surface a reflected, a
// refracted and a translucent ray, each weighted by its coefficient times the weight of the
// ray that met the surface, traced while the weight stays at least kLeastRayWeight (Hall &
// Greenberg 1983) and the depth within render.max_depth. Counted before rendering, so that a
// material whose k_r + k_t exceed 1 is warned of before a render that may never end.
// In: a material and max_depth. Out: how many rays the tree holds at most.
#pragma once

#include <string>
#include <vector>

#include "render_options.h"
#include "scene/material.h"
#include "scene/scene.h"

namespace illum {

/// Secondary rays fainter than this are not traced (Hall & Greenberg 1983).
inline constexpr float kLeastRayWeight = 1.0f / 256;

/// The most secondary rays one camera sample spawns where every surface it meets is `material`,
/// traced at most `maxDepth` deep: the number of sequences of lobes (reflected k_r, refracted
/// k_t, translucent k_tl, each its largest channel) of length 1 .. maxDepth whose product of
/// weights stays at least kLeastRayWeight, sum over a + b + c = d of d! / (a! b! c!). A
/// Fresnel surface's split k_r = F, k_t (1 - F) is counted at the worst of F in 0, 1/8, ..., 1
/// (its reflectivity unused, as the shader ignores it), and total internal reflection elsewhere
/// as one ray of k_r + k_t. A float, as the count can pass any
/// integer's range (2^64 at max_depth 64).
double rayTreeSize(const Material& material, int maxDepth);

/// A warning for each material a mesh uses whose ray tree could pass a million rays a camera
/// sample (none under --gi path, which follows one ray a bounce). The count is a bound: most
/// rays leave for the sky long before (a cube of k_r 0.9, k_t 0.9 renders in milliseconds at
/// max_depth 64, bounded at 9e15), so it is said, not refused; said before the render starts,
/// by the caller, since a render that never ends would never report it (--timeout bounds one).
std::vector<std::string> rayTreeWarnings(const Scene& scene, const RenderOptions& options);

} // namespace illum
