#include "gi/light_power.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"
#include "ray/ray_offset.h"
#include "shade/lighting.h"

namespace illum {

namespace {

// The barycentrics of the centroids of the m x m triangles of a regular grid over a triangle: m
// (m + 1) / 2 pointing as it does, m (m - 1) / 2 the other way, each 1/m^2 of its area.
std::vector<glm::vec3> gridCentroids(int m) {
    std::vector<glm::vec3> out;
    for (int i = 0; i < m; ++i)
        for (int j = 0; i + j < m; ++j) {
            const float u = (float(i) + 1.0f / 3) / float(m), v = (float(j) + 1.0f / 3) / float(m);
            out.emplace_back(1 - u - v, u, v);
            if (i + j + 1 < m) {
                const float s = (float(i) + 2.0f / 3) / float(m),
                            t = (float(j) + 2.0f / 3) / float(m);
                out.emplace_back(1 - s - t, s, t);
            }
        }
    return out;
}

// The irradiance `light` gives a point at x facing `normal` where nothing is in the way, and the
// shadow ray that asks whether anything is: Ip f_att(d) spot N.L, 0 behind the surface.
struct Arrival {
    Colour irradiance;
    Ray ray;
    float tMax;
};

// By light evaluation's incidence() (shade/lighting.h), the one the local model lights by.
Arrival arrivalAt(const Light& light, Point3 x, Normal3 normal, float offset) {
    const std::optional<Incidence> in = incidence(light, x);
    const float cosine = in ? glm::dot(normal, in->toLight) : 0.0f;
    if (!(cosine > 0))
        return {Colour(0), Ray{x, normal}, 0};
    const Point3 origin = x + offset * normal;
    const Colour irradiance = light.colour * (in->falloff * cosine);
    if (std::isinf(in->distance))
        return {irradiance, Ray{origin, in->toLight}, 1e30f};
    // The segment to the light, t in (0, 1), stopping just short of it (as shadow rays do).
    return {irradiance, Ray{origin, in->source - origin}, 1 - 1e-4f};
}

} // namespace

void lightPower(const Patches& patches, const Bvh& bvh, const CutOuts& cutOuts, const Light& light,
                int threads, std::vector<Colour>& power) {
    if (light.type != LightType::Point && light.type != LightType::Spot &&
        light.type != LightType::Directional)
        return;
    const std::vector<glm::vec3> points = gridCentroids(kLightPointsPerSide);
    const float share = 1.0f / float(points.size());
    const std::vector<float> offsets = rayOffsets(patches.scene);
    parallelFor(int(patches.count()), threads, [&](int patch) {
        const std::uint32_t j = std::uint32_t(patch);
        const std::size_t m =
            std::size_t(std::upper_bound(patches.firstPatch.begin(), patches.firstPatch.end(), j) -
                        patches.firstPatch.begin() - 1);
        const Mesh& mesh = patches.scene.meshes[m];
        const std::uint32_t triangle = j - patches.firstPatch[m];
        const auto& c = mesh.triangles[triangle];
        const bool cut = cutOuts.cutsOut(std::int32_t(m));
        const Point3 a = mesh.positions[c[0]], b = mesh.positions[c[1]], d = mesh.positions[c[2]];
        Colour sum(0);
        for (const glm::vec3& w : points) {
            if (cut && cutOuts.hole(std::int32_t(m), triangle, w))
                continue; // a hole receives nothing; the light goes on through it
            const Arrival in =
                arrivalAt(light, w[0] * a + w[1] * b + w[2] * d, patches.normal[j], offsets[m]);
            if (in.irradiance != Colour(0) && !bvh.occluded(in.ray, 0, in.tMax))
                sum += in.irradiance;
        }
        power[j] += sum * (share * patches.area[j]);
    });
}

} // namespace illum
