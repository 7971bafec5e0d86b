// What every visibility algorithm hands its samples to, built once per render: the BVH that
// secondary rays trace, the shadow method (made by shadow/), and the shader over both.
// In: the scene, the options, the ray caster's BVH where it has one. Out: a SurfaceShader.
#pragma once

#include <memory>

#include "ray/bvh.h"
#include "render_options.h"
#include "scene/scene.h"
#include "shade/light_visibility.h"
#include "shade/surface_shader.h"

namespace illum {

/// Whether a render traces rays beyond the camera's (shadow rays; reflected or transmitted rays of
/// a material that has them, with render.max_depth above 0), and so needs a BVH.
bool tracesSecondaryRays(const Scene& scene, const RenderOptions& options);

class RenderShading {
public:
    /// Builds a BVH only where secondary rays need one and `bvh` (the ray caster's, which must
    /// outlive this) is not given.
    RenderShading(const Scene& scene, const RenderOptions& options, const Bvh* bvh = nullptr);

    const SurfaceShader& shader() const { return m_shader; }

private:
    std::unique_ptr<const Bvh> m_ownBvh;
    std::unique_ptr<LightVisibility> m_shadows;
    SurfaceShader m_shader;
};

} // namespace illum
