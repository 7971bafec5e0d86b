// Bumpiness: Blinn's (1978) bump mapping from a height texture and normal maps in tangent space,
// over the surface derivatives dP/du and dP/dv that a mesh's texture coordinates give (its
// tangent frame, handedness kept as glTF's MikkTSpace convention expects).
// In: a mesh, a material's bump and normal maps, a hit's interpolated normal and texture
// coordinate. Out: the tilted shading normal (shade/mapped_material.h warns where a shading
// mode cannot show it).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"
#include "render_options.h"
#include "scene/material.h"
#include "scene/scene.h"

namespace illum {

/// How the surface moves with its texture coordinates at a point: dP/du and dP/dv.
struct SurfaceDerivatives {
    Vector3 dpdu{0}, dpdv{0};
};

/// Per vertex of `mesh`: the mean of the dP/du and dP/dv of the triangles around it, weighted by
/// their areas (each triangle's from its corners' positions and texture coordinates, Lengyel
/// 2001). Zero where no triangle's texture coordinates span an area (a mesh without them).
std::vector<SurfaceDerivatives> vertexDerivatives(const Mesh& mesh);

/// dP/du and dP/dv at barycentrics `bary` of the triangle with vertices `corners`, interpolated
/// from its vertices' `derivatives` (vertexDerivatives()).
SurfaceDerivatives interpolatedDerivatives(const std::vector<SurfaceDerivatives>& derivatives,
                                           const std::array<std::uint32_t, 3>& corners,
                                           glm::vec3 bary);

/// The shading normal `normal` (interpolated, not yet unit length) tilted by the maps at `uv`
/// over the frame `d`, not yet unit length; `normal` itself, bit for bit, where the maps tilt
/// nothing (a flat normal map (0.5, 0.5, 1), a constant height) or `d` spans no frame. With N
/// the unit normal, sigma = sign((dP/du x dP/dv) . N) the frame's handedness:
///  - a normal map's texel t gives n = (2 t - 1) (normalScale, normalScale, 1) in the frame
///    (T, B, N) of the map's own coordinates u' v' (TextureMap::place: dP/du' and dP/dv' are
///    [dP/du dP/dv] L^-1), T = dP/du' made orthogonal to N and unit, B = sigma' N x T:
///        N' = n.z N + n.x T + n.y B;
///  - then a height F = bumpScale h (h the bump map's first channel), Blinn 1978:
///        N' = N + sigma (F_u (N x dP/dv) + F_v (dP/du x N)) / |(dP/du x dP/dv) . N|
///    with (F_u, F_v) = L^T (F_x, F_y), F_x and F_y central differences one texel apart in the
///    map's own coordinates.
Normal3 bumpedNormal(const MaterialMaps& maps, Normal3 normal, const SurfaceDerivatives& d,
                     TexCoord uv, UvFootprint footprint);

} // namespace illum
