// Cut-out alpha: a material's alpha map (the scene's "alpha_map", MTL map_d, glTF's base colour
// alpha under alphaMode MASK) makes holes in its surface. Where the point's alpha is below the
// material's cutoff (1/2 but for a glTF alphaCutoff) there is no surface, for every visibility
// algorithm, every secondary and shadow ray and every shadow map alike: all of them ask here.
// In: the scene's meshes, their materials' alpha maps and cut-out rules. Out: whether a point of
// a triangle is a hole.
#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace illum {

/// The alpha map of each of a scene's meshes, which must outlive it.
class CutOuts {
public:
    explicit CutOuts(const Scene& scene);

    /// Whether any mesh is cut out.
    bool any() const { return m_any; }
    /// Whether `mesh` has an alpha map or a mask, so that its points must be asked about.
    bool cutsOut(std::int32_t mesh) const { return m_meshes[std::size_t(mesh)].cuts; }
    /// Whether the point of `triangle` of `mesh` with barycentrics `bary` is a hole: its alpha is
    /// below its material's cutoff (Material::cutOut). The alpha map's alpha is its alpha channel,
    /// or the first channel of an image without one, as a grey map_d is; it is read at level 0
    /// (nearest under "filter": "nearest", else bilinear) whoever asks, since a shadow ray or a
    /// shadow map's texel has no pixel footprint: the same point is a hole from everywhere.
    bool hole(std::int32_t mesh, std::uint32_t triangle, glm::vec3 bary) const;

private:
    struct MeshCut {
        const TextureMap* map = nullptr; // null where it has no alpha map
        const CutOutRule* rule = nullptr;
        bool cuts = false;
    };
    const Scene* m_scene;
    std::vector<MeshCut> m_meshes;
    bool m_any = false;
};

} // namespace illum
