#include "shade/spot_sampling.h"

#include <limits>
#include <map>
#include <tuple>

#include "ray/ray.h"
#include "shade/lighting.h"

namespace illum {

namespace {

// Whether `point` is inside the spot's cone: its spot factor is above 0.
bool insideCone(const Light& spot, Point3 point) {
    const Vector3 fromLight = point - spot.position;
    return glm::dot(fromLight, fromLight) > 0 && spotFactor(spot, glm::normalize(fromLight)) > 0;
}

struct Sampling {
    bool fallsOn = false; // the axis meets the object, or a vertex is inside the cone
    bool sampled = false; // a point the mode lights at is inside the cone
};

void sample(const Light& spot, const Mesh& mesh, Shading shading, Sampling& s) {
    for (const Point3& p : mesh.positions)
        if (insideCone(spot, p)) {
            s.fallsOn = true;
            if (shading == Shading::Gouraud) {
                s.sampled = true;
                return;
            }
        }
    const ShearedRay axis(Ray{spot.position, spot.direction});
    for (const auto& t : mesh.triangles) {
        const Point3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        if (shading == Shading::Flat && insideCone(spot, (a + b + c) / 3.0f)) {
            s.fallsOn = s.sampled = true;
            return;
        }
        if (!s.fallsOn &&
            intersectTriangle(axis, a, b, c, 0, std::numeric_limits<float>::infinity()))
            s.fallsOn = true;
    }
}

} // namespace

std::vector<std::string> missedSpotWarnings(const Scene& scene, const RenderOptions& options) {
    // By light, object and mode: an object of several meshes (an OBJ's groups) is one object.
    std::map<std::tuple<std::size_t, int, Shading>, Sampling> found;
    for (std::size_t l = 0; l < scene.lights.size(); ++l) {
        const Light& light = scene.lights[l];
        if (light.type != LightType::Spot)
            continue;
        for (const Mesh& mesh : scene.meshes) {
            const Shading shading = mesh.shading.value_or(options.shading);
            if (shading == Shading::Phong)
                continue;
            Sampling& s = found[{l, mesh.object, shading}];
            if (!s.sampled)
                sample(light, mesh, shading, s);
        }
    }
    std::vector<std::string> warnings;
    for (const auto& [key, s] : found) {
        if (!s.fallsOn || s.sampled)
            continue;
        const auto& [light, object, shading] = key;
        const bool gouraud = shading == Shading::Gouraud;
        warnings.push_back(
            "spot light lights[" + std::to_string(light) + "] falls on " +
            (object >= 0 ? "objects[" + std::to_string(object) + "]" : std::string("a mesh")) +
            ", but " + (gouraud ? "gouraud" : "flat") + " shading lights it only at its " +
            (gouraud ? "vertices" : "triangles' centroids") +
            ", and none is inside the cone: the spot is lost there (phong shading, or a finer "
            "mesh, keeps it)");
    }
    return warnings;
}

} // namespace illum
