#include "gi/emitters.h"

#include <algorithm>

#include "core/colour.h"
#include "gi/sampling.h"

namespace illum {

Emitters::Emitters(const Scene& scene) : m_scene(scene), m_meshPdf(scene.meshes.size(), 0) {
    double total = 0;
    std::vector<double> sums;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        const float power = meanChannel(scene.materials[std::size_t(mesh.material)].ke);
        if (!(power > 0))
            continue;
        for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
            const auto& c = mesh.triangles[t];
            const Point3 a = mesh.positions[c[0]], b = mesh.positions[c[1]],
                         d = mesh.positions[c[2]];
            const double area = 0.5 * glm::length(glm::cross(glm::dvec3(b - a), glm::dvec3(d - a)));
            if (!(area > 0) || !faceNormal(mesh, t))
                continue;
            total += area * power;
            m_entries.push_back({std::int32_t(m), t});
            sums.push_back(total);
        }
    }
    if (!(total > 0))
        return;
    m_cdf.reserve(sums.size());
    for (double s : sums)
        m_cdf.push_back(s / total);
    m_cdf.back() = 1;
    for (const Entry& e : m_entries)
        m_meshPdf[std::size_t(e.mesh)] =
            float(meanChannel(
                      scene.materials[std::size_t(scene.meshes[std::size_t(e.mesh)].material)].ke) /
                  total);
}

EmitterPoint Emitters::sampleTriangle(double pick, glm::vec2 u) const {
    const std::size_t i = std::min<std::size_t>(
        std::size_t(std::upper_bound(m_cdf.begin(), m_cdf.end(), pick) - m_cdf.begin()),
        m_cdf.size() - 1);
    const Entry& e = m_entries[i];
    const Mesh& mesh = m_scene.meshes[std::size_t(e.mesh)];
    const auto& c = mesh.triangles[e.triangle];
    const Point3 a = mesh.positions[c[0]], b = mesh.positions[c[1]], d = mesh.positions[c[2]];
    const glm::vec3 w = uniformTriangle(u);
    const Material& material = m_scene.materials[std::size_t(mesh.material)];
    const Colour radiance =
        material.maps.ke
            ? material.ke * Colour(material.maps.ke.sample(uvAt(mesh, e.triangle, w), {}))
            : material.ke;
    return {w[0] * a + w[1] * b + w[2] * d, *faceNormal(mesh, e.triangle), radiance,
            m_meshPdf[std::size_t(e.mesh)]};
}

float Emitters::trianglePdfArea(int mesh) const {
    return m_meshPdf[std::size_t(mesh)];
}

std::optional<float> Emitters::meetArea(const Light& light, const Ray& ray, float tMin,
                                        float tMax) {
    const Normal3 n = light.direction;
    const float facing = glm::dot(ray.direction, n);
    if (!(facing < 0)) // from behind, or along it: it emits only from its front
        return std::nullopt;
    const float t = glm::dot(light.position - ray.origin, n) / facing;
    if (!(t > tMin && t < tMax))
        return std::nullopt;
    const Vector3 q = ray.origin + t * ray.direction - light.position;
    if (light.shape == AreaShape::Disc)
        return glm::dot(q, q) <= light.radius * light.radius ? std::optional(t) : std::nullopt;
    // The parallelogram's coordinates along u and v, by the dual basis in its plane.
    const Vector3 du = glm::cross(light.v, n), dv = glm::cross(n, light.u);
    const float a = glm::dot(q, du) / glm::dot(light.u, du);
    const float b = glm::dot(q, dv) / glm::dot(light.v, dv);
    if (std::abs(a) <= 0.5f && std::abs(b) <= 0.5f)
        return t;
    return std::nullopt;
}

} // namespace illum
