#include "shadow/shadow_rays.h"

#include "shade/lighting.h"

namespace illum {

ShadowRays::ShadowRays(const Scene& scene, const Bvh* bvh)
    : m_scene(scene), m_ownBvh(bvh ? nullptr : std::make_unique<const Bvh>(scene)),
      m_bvh(bvh ? bvh : m_ownBvh.get()) {
    Bounds b = scene.bounds();
    m_offset = b.empty() ? 1e-4f : 1e-4f * glm::length(b.hi - b.lo);
}

float ShadowRays::visible(std::size_t index, const SurfacePoint& point) const {
    const Light& light = m_scene.lights[index];
    // Start off the surface, along the normal on the light's side, so the ray cannot hit the
    // triangle it leaves (self-intersection, "shadow acne").
    Ray ray{point.position + m_offset * point.normal, -light.direction};
    float tMax = 1e30f;
    if (light.type != LightType::Directional) {
        ray.direction = light.position - ray.origin;
        tMax = 1 - 1e-4f; // up to the light, not beyond it (direction is not normalised)
    }
    return m_bvh->occluded(ray, 0, tMax) ? 0.0f : 1.0f;
}

} // namespace illum
