#include "hsr/render_shading.h"

#include "shadow/shadows.h"

namespace illum {

bool tracesSecondaryRays(const Scene& scene, const RenderOptions& options) {
    if (options.shadows == Shadows::Ray)
        return true;
    if (options.maxDepth == 0)
        return false;
    for (const Mesh& mesh : scene.meshes)
        if (scene.materials[mesh.material].tracesRays())
            return true;
    return false;
}

RenderShading::RenderShading(const Scene& scene, const RenderOptions& options, const Bvh* bvh)
    : m_ownBvh(!bvh && tracesSecondaryRays(scene, options)
                   ? std::make_unique<const Bvh>(scene, threadCount(options))
                   : nullptr),
      m_shadows(makeShadows(scene, options, bvh ? bvh : m_ownBvh.get())),
      m_shader(scene, options, m_shadows.get(),
               tracesSecondaryRays(scene, options) ? (bvh ? bvh : m_ownBvh.get()) : nullptr) {}

} // namespace illum
