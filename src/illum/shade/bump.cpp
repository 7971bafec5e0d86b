#include "shade/bump.h"

#include <cmath>

namespace illum {

std::vector<SurfaceDerivatives> vertexDerivatives(const Mesh& mesh) {
    std::vector<SurfaceDerivatives> sums(mesh.positions.size());
    if (mesh.uvs.empty())
        return sums;
    std::vector<float> weights(mesh.positions.size(), 0.0f);
    for (const auto& t : mesh.triangles) {
        const Vector3 e1 = mesh.positions[t[1]] - mesh.positions[t[0]];
        const Vector3 e2 = mesh.positions[t[2]] - mesh.positions[t[0]];
        const TexCoord s1 = mesh.uvs[t[1]] - mesh.uvs[t[0]], s2 = mesh.uvs[t[2]] - mesh.uvs[t[0]];
        // e1 = s1.x dP/du + s1.y dP/dv, e2 likewise: solved for dP/du and dP/dv.
        const float det = s1.x * s2.y - s2.x * s1.y;
        if (det == 0 || !std::isfinite(det))
            continue;
        const Vector3 dpdu = (e1 * s2.y - e2 * s1.y) / det, dpdv = (e2 * s1.x - e1 * s2.x) / det;
        const float area = glm::length(glm::cross(e1, e2));
        if (!std::isfinite(glm::dot(dpdu, dpdu) + glm::dot(dpdv, dpdv)) || !(area > 0))
            continue;
        for (std::uint32_t v : t) {
            sums[v].dpdu += area * dpdu;
            sums[v].dpdv += area * dpdv;
            weights[v] += area;
        }
    }
    for (std::size_t v = 0; v < sums.size(); ++v)
        if (weights[v] > 0) {
            sums[v].dpdu /= weights[v];
            sums[v].dpdv /= weights[v];
        }
    return sums;
}

SurfaceDerivatives interpolatedDerivatives(const std::vector<SurfaceDerivatives>& derivatives,
                                           const std::array<std::uint32_t, 3>& corners,
                                           glm::vec3 bary) {
    const SurfaceDerivatives &d0 = derivatives[corners[0]], &d1 = derivatives[corners[1]],
                             &d2 = derivatives[corners[2]];
    return {bary[0] * d0.dpdu + bary[1] * d1.dpdu + bary[2] * d2.dpdu,
            bary[0] * d0.dpdv + bary[1] * d1.dpdv + bary[2] * d2.dpdv};
}

namespace {

// Whether a map's placement turns or mirrors the texture (not only scales it by positive
// factors), so that the frame it is drawn in is not the mesh's own.
bool turnsOrMirrors(const TextureMap& map) {
    return map.rotation != 0 || !(map.scale.x > 0) || !(map.scale.y > 0);
}

// The surface's derivatives along a map's own coordinates: [dP/du' dP/dv'] = [dP/du dP/dv] L^-1
// (L = map.linear()), the frame a normal map is drawn in where turnsOrMirrors().
SurfaceDerivatives alongMap(const TextureMap& map, const SurfaceDerivatives& d) {
    const glm::mat2 inverse = glm::inverse(map.linear());
    return {inverse[0][0] * d.dpdu + inverse[0][1] * d.dpdv,
            inverse[1][0] * d.dpdu + inverse[1][1] * d.dpdv};
}

} // namespace

Normal3 bumpedNormal(const MaterialMaps& maps, Normal3 normal, const SurfaceDerivatives& d,
                     TexCoord uv, UvFootprint footprint) {
    const float length = glm::length(normal);
    if (!(length > 0))
        return normal;
    Normal3 n = normal / length;
    // The frame's handedness and its area: (dP/du x dP/dv) . N.
    const float spanned = glm::dot(glm::cross(d.dpdu, d.dpdv), n);
    if (spanned == 0 || !std::isfinite(spanned))
        return normal;
    const float sigma = spanned > 0 ? 1.0f : -1.0f;
    Normal3 bumped = normal;
    if (maps.normal) {
        const bool placed = turnsOrMirrors(maps.normal);
        const SurfaceDerivatives frame = placed ? alongMap(maps.normal, d) : d;
        const float handedness = !placed                                               ? sigma
                                 : glm::dot(glm::cross(frame.dpdu, frame.dpdv), n) > 0 ? 1.0f
                                                                                       : -1.0f;
        const Vector3 tangent = frame.dpdu - glm::dot(frame.dpdu, n) * n;
        const float tangentLength = glm::length(tangent);
        if (tangentLength > 0) {
            const Vector3 t = tangent / tangentLength, b = handedness * glm::cross(n, t);
            const Vector3 texel(maps.normal.sample(uv, footprint));
            const Vector3 m =
                (2.0f * texel - 1.0f) * Vector3(maps.normalScale, maps.normalScale, 1);
            bumped = m.z * bumped + length * (m.x * t + m.y * b);
            const float bumpedLength = glm::length(bumped);
            if (!(bumpedLength > 0))
                return normal;
            n = bumped / bumpedLength;
        }
    }
    if (maps.bump) {
        // F_x and F_y by central differences one texel of the finest level apart, in the map's
        // own coordinates (place(uv)), then F_u and F_v by the chain rule in the mesh's:
        // (F_u, F_v) = L^T (F_x, F_y), L = map.linear() (diag(scale) where it does not rotate).
        const TextureMap& map = maps.bump;
        const TexCoord q = map.place(uv);
        const UvFootprint scaled = map.footprint(footprint);
        auto height = [&](float x, float y) {
            return sampleTexture(*map.texture, map.sampling, q + TexCoord(x, y), scaled).r;
        };
        const float du = 1.0f / float(map.texture->width()),
                    dv = 1.0f / float(map.texture->height());
        const float hx = height(du, 0) - height(-du, 0), hy = height(0, dv) - height(0, -dv);
        const glm::mat2 l = map.linear();
        const float fu =
            maps.bumpScale * l[0][0] * hx / (2 * du) + maps.bumpScale * l[0][1] * hy / (2 * dv);
        const float fv =
            maps.bumpScale * l[1][0] * hx / (2 * du) + maps.bumpScale * l[1][1] * hy / (2 * dv);
        const float area = std::abs(glm::dot(glm::cross(d.dpdu, d.dpdv), n));
        if (area > 0 && std::isfinite(fu) && std::isfinite(fv))
            bumped += glm::length(bumped) * sigma *
                      (fu * glm::cross(n, d.dpdv) + fv * glm::cross(d.dpdu, n)) / area;
    }
    return bumped;
}

} // namespace illum
