// Shadows by shadow rays: from the shaded point toward the light, through the BVH (Appel 1968;
// Whitted 1980). Transparent occluders filter the light by their k_t, surface by surface, so
// coloured glass casts a coloured shadow; the ray is not bent (no caustics).
// In: the render's BVH, a surface point and how the light arrives there. Out: per channel, the
// share of the light that arrives: 1 if nothing is in the way, 0 behind an opaque surface.
#pragma once

#include <vector>

#include "ray/bvh.h"
#include "scene/scene.h"
#include "shade/light_visibility.h"

namespace illum {

/// The most surfaces one shadow ray passes through: the next one blocks it, as an opaque one
/// would (a bound on the work per ray, deterministic).
inline constexpr int kMaxShadowSurfaces = 64;

class ShadowRays : public LightVisibility {
public:
    /// Traces through `bvh`, the render's one BVH, which must outlive this.
    ShadowRays(const Scene& scene, const Bvh& bvh);
    /// The product over the surfaces between the point and the light, nearest first, of each
    /// one's transmittance(): 1 with none, 0 at the first opaque one.
    Colour visible(std::size_t light, const SurfacePoint& point,
                   const Incidence& incidence) const override;

private:
    const Scene& m_scene;
    const Bvh& m_bvh;
    std::vector<float>
        m_offsets;         // per mesh, how far past a surface a ray goes on (ray/ray_offset.h)
    bool m_anyTransparent; // whether any material has a k_t: else the first hit ends a ray
};

/// What a shadow ray keeps of the light where it crosses one surface of `material`, at `cosine`
/// between the ray and the surface's normal (either side): its k_t, times 1 - F (Schlick at ior)
/// with `fresnel`; 0 for an opaque one. The ray goes on straight: refraction is not followed.
Colour transmittance(const Material& material, float cosine);

} // namespace illum
