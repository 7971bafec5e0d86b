#include "shadow/shadow_rays.h"

#include <cmath>

namespace illum {

ShadowRays::ShadowRays(const Scene& scene, const Bvh& bvh) : m_scene(scene), m_bvh(bvh) {
    Bounds b = scene.bounds();
    m_offset = b.empty() ? 1e-4f : 1e-4f * glm::length(b.hi - b.lo);
}

float ShadowRays::visible(std::size_t /*light*/, const SurfacePoint& point,
                          const Incidence& in) const {
    // Start off the surface, along the normal on the light's side, so the ray cannot hit the
    // triangle it leaves (self-intersection, "shadow acne").
    const Point3 origin = point.position + m_offset * point.normal;
    if (std::isinf(in.distance)) // a directional light: every occluder along L counts
        return m_bvh.occluded({origin, in.toLight}, 0, 1e30f) ? 0.0f : 1.0f;
    // A light at a position (a point light's, a spot's, a point on an area light): the segment
    // from the origin to it, t in (0, 1), stopping just short of the light (the direction is not
    // normalised).
    const Ray segment{origin, in.source - origin};
    return m_bvh.occluded(segment, 0, 1 - 1e-4f) ? 0.0f : 1.0f;
}

} // namespace illum
