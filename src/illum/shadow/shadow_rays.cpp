#include "shadow/shadow_rays.h"

#include <algorithm>
#include <cmath>

#include "ray/ray_offset.h"
#include "shade/lighting.h"

namespace illum {

ShadowRays::ShadowRays(const Scene& scene, const Bvh& bvh)
    : m_scene(scene), m_bvh(bvh), m_offsets(rayOffsets(scene)),
      m_anyTransparent(std::any_of(scene.materials.begin(), scene.materials.end(),
                                   [](const Material& m) { return m.transparency != Colour(0); })) {
}

Colour transmittance(const Material& material, float cosine) {
    if (!material.fresnel)
        return material.transparency;
    return material.transparency * (1 - schlick(std::abs(cosine), 1, material.ior));
}

Colour ShadowRays::visible(std::size_t /*light*/, const SurfacePoint& point,
                           const Incidence& in) const {
    // Start off the surface, along the normal on the light's side, so the ray cannot hit the
    // triangle it leaves (self-intersection, "shadow acne").
    const Point3 origin = point.position + point.offset * point.normal;
    // A directional light: every occluder along L counts. A light at a position (a point
    // light's, a spot's, a point on an area light): the segment from the origin to it, t in
    // (0, 1), stopping just short of the light (the direction is not normalised).
    const bool directional = std::isinf(in.distance);
    const Ray ray = directional ? Ray{origin, in.toLight} : Ray{origin, in.source - origin};
    const float end = directional ? 1e30f : 1 - 1e-4f;
    if (!m_anyTransparent)
        return m_bvh.occluded(ray, 0, end) ? Colour(0) : Colour(1);
    // Through transparent surfaces, nearest first, each filtering what is left. The next search
    // starts the surface's ray offset past the last hit, so a ray through an edge shared by two
    // triangles crosses the surface once, not twice.
    const float length = glm::length(ray.direction);
    const Vector3 direction = glm::normalize(ray.direction);
    Colour left(1);
    float from = 0;
    for (int crossed = 0;; ++crossed) {
        const std::optional<Hit> hit = m_bvh.intersect(ray, from, end);
        if (!hit)
            return left;
        if (crossed == kMaxShadowSurfaces)
            return Colour(0);
        const Mesh& mesh = m_scene.meshes[std::size_t(hit->mesh)];
        const Material& material = m_scene.materials[std::size_t(mesh.material)];
        if (material.transparency == Colour(0))
            return Colour(0);
        const std::optional<Normal3> n = faceNormal(mesh, hit->triangle);
        left *= transmittance(material, n ? glm::dot(*n, direction) : 1);
        if (left == Colour(0))
            return left;
        from = hit->t + m_offsets[std::size_t(hit->mesh)] / length;
    }
}

} // namespace illum
