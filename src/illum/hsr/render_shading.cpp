#include "hsr/render_shading.h"

#include "shadow/shadows.h"

namespace illum {

bool tracesSecondaryRays(const Scene&, const RenderOptions& options) {
    return options.shadows == Shadows::Ray;
}

RenderShading::RenderShading(const Scene& scene, const RenderOptions& options, const Bvh* bvh)
    : m_ownBvh(!bvh && tracesSecondaryRays(scene, options) ? std::make_unique<const Bvh>(scene)
                                                           : nullptr),
      m_shadows(makeShadows(scene, options, bvh ? bvh : m_ownBvh.get())),
      m_shader(scene, options, m_shadows.get()) {}

} // namespace illum
