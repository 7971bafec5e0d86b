// Cut-out alpha: a material's alpha map (the scene's "alpha_map", MTL map_d) makes holes in its
// surface. Where the map's alpha is below 1/2 there is no surface, for every visibility
// algorithm, every secondary and shadow ray and every shadow map alike: all of them ask here.
// In: the scene's meshes and their materials' alpha maps. Out: whether a point of a triangle is
// a hole.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace illum {

/// A texel whose alpha is below this is a hole.
inline constexpr float kCutOutAlpha = 0.5f;

/// The alpha map of each of a scene's meshes, which must outlive it.
class CutOuts {
public:
    explicit CutOuts(const Scene& scene);

    /// Whether any mesh is cut out.
    bool any() const { return m_any; }
    /// Whether `mesh` has an alpha map, so that its points must be asked about.
    bool cutsOut(std::int32_t mesh) const { return m_maps[std::size_t(mesh)] != nullptr; }
    /// Whether the point of `triangle` of `mesh` with barycentrics `bary` is a hole: its alpha
    /// map's alpha there (the alpha channel, or the first channel of an image without one, as a
    /// grey map_d is) is below kCutOutAlpha. Read at level 0 (nearest under "filter": "nearest",
    /// else bilinear) whoever asks, since a shadow ray or a shadow map's texel has no pixel
    /// footprint: the same point is a hole from everywhere.
    bool hole(std::int32_t mesh, std::uint32_t triangle, glm::vec3 bary) const;

private:
    const Scene* m_scene;
    std::vector<const TextureMap*> m_maps; // per mesh; null where it has no alpha map
    bool m_any = false;
};

} // namespace illum
