// Shadows by shadow rays: from the shaded point toward the light, through the BVH, stopping at
// the first hit (Appel 1968; Whitted 1980).
// In: the scene (for its BVH) and a surface point. Out: 1 if the light is seen, else 0.
#pragma once

#include <memory>

#include "ray/bvh.h"
#include "scene/scene.h"
#include "shade/light_visibility.h"

namespace illum {

class ShadowRays : public LightVisibility {
public:
    /// Traces through `bvh` (the ray caster's, which must outlive this) or, without one, through
    /// a BVH of its own.
    explicit ShadowRays(const Scene& scene, const Bvh* bvh = nullptr);
    float visible(std::size_t light, const SurfacePoint& point) const override;

private:
    const Scene& m_scene;
    std::unique_ptr<const Bvh> m_ownBvh;
    const Bvh* m_bvh;
    float m_offset; // how far rays start off the surface, relative to the scene's size
};

} // namespace illum
