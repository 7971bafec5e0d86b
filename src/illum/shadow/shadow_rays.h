// Shadows by shadow rays: from the shaded point toward the light, through the BVH, stopping at
// the first hit (Appel 1968; Whitted 1980).
// In: the render's BVH, a surface point and how the light arrives there. Out: 1 if the light is
// seen, else 0.
#pragma once

#include "ray/bvh.h"
#include "scene/scene.h"
#include "shade/light_visibility.h"

namespace illum {

class ShadowRays : public LightVisibility {
public:
    /// Traces through `bvh`, the render's one BVH, which must outlive this.
    ShadowRays(const Scene& scene, const Bvh& bvh);
    float visible(std::size_t light, const SurfacePoint& point,
                  const Incidence& incidence) const override;

private:
    const Scene& m_scene;
    const Bvh& m_bvh;
    float m_offset; // how far rays start off the surface, relative to the scene's size
};

} // namespace illum
