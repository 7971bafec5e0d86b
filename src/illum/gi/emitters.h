// What emits light in a path-traced scene and how a path finds it: the emissive triangles
// (ke > 0, seen from both sides, as the local model shows ke on either), drawn by area times
// emission, and the area lights, drawn uniformly over their area and met by rays as emitting
// sheets that hide nothing.
// In: the scene. Out: points on emitters with their densities, and the density of a point a
// ray met, for multiple importance sampling.
#pragma once

#include <optional>
#include <vector>

#include <glm/gtc/constants.hpp>

#include "core/types.h"
#include "ray/ray.h"
#include "scene/scene.h"

namespace illum {

/// The factor on the local model's lights under global illumination: it makes a white
/// Lambertian surface (f = 1 / pi) look as the local model lights it (kd Od Ip N.L, no 1 / pi).
/// A delta light's irradiance is pi Ip f_att spot N.L, an area light's radiance pi L (and its
/// exitance, which radiosity shoots, pi L too: pi times pi L / pi).
inline constexpr float kLightPower = glm::pi<float>();

/// A point drawn on an emissive triangle: where, its unit geometric normal, the radiance it
/// emits (ke, times its ke map there at the finest level) and the density per unit area it was
/// drawn with.
struct EmitterPoint {
    Point3 point;
    Normal3 normal;
    Colour radiance;
    float pdfArea;
};

class Emitters {
public:
    explicit Emitters(const Scene& scene);

    /// Whether some triangle emits.
    bool anyTriangle() const { return !m_cdf.empty(); }
    /// A point on the emissive triangles: a triangle by area times mean(ke) (with `pick`, in
    /// [0, 1)), then a point uniform on it (u). Call only where anyTriangle().
    EmitterPoint sampleTriangle(double pick, glm::vec2 u) const;
    /// The density per unit area with which sampleTriangle() draws a point of mesh `mesh`.
    float trianglePdfArea(int mesh) const;

    /// Where `ray` (t in its own units) crosses area light `light` from its front, with t in
    /// (tMin, tMax): a parallelogram or a disc, one-sided as the local model lights.
    static std::optional<float> meetArea(const Light& light, const Ray& ray, float tMin,
                                         float tMax);

private:
    struct Entry {
        std::int32_t mesh;
        std::uint32_t triangle;
    };
    const Scene& m_scene;
    std::vector<Entry> m_entries;
    std::vector<double> m_cdf;    // running sums of area times mean(ke), normalised to end at 1:
                                  // in double, so that a triangle with a share below a float's
                                  // last bit beside the running sum is still drawn
    std::vector<float> m_meshPdf; // per mesh: mean(ke) / the total (0: it does not emit)
};

} // namespace illum
