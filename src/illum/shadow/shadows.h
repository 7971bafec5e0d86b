// The shadow method a render asks for, made here and handed to the shader, which sees only the
// LightVisibility query.
// In: the scene, RenderOptions::shadows, the render's BVH. Out: shadow maps, shadow rays, or none.
#pragma once

#include <memory>

#include "ray/bvh.h"
#include "render_options.h"
#include "scene/scene.h"
#include "shade/light_visibility.h"

namespace illum {

/// Shadow maps (drawn here, now), shadow rays through `bvh` (which must be given and outlive
/// them), or nothing for Shadows::None.
std::unique_ptr<LightVisibility> makeShadows(const Scene& scene, const RenderOptions& options,
                                             const Bvh* bvh);

} // namespace illum
