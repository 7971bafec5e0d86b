#include "ray/pixel_footprint.h"

#include <cmath>

#include "ray/ray.h"

namespace illum {

PixelFootprint footprintOnTriangle(const Ray& ray, const RayDifferential& differential, Point3 a,
                                   Point3 b, Point3 c) {
    const Vector3 e1 = b - a, e2 = c - a, n = glm::cross(e1, e2);
    const float nn = glm::dot(n, n), nd = glm::dot(n, ray.direction);
    if (!(nn > 0) || nd == 0 || !std::isfinite(nn))
        return {};
    const float t = glm::dot(n, a - ray.origin) / nd;
    const Vector3 gb = glm::cross(e2, n) / nn, gc = glm::cross(n, e1) / nn;
    auto along = [&](Vector3 dOrigin, Vector3 dDirection) {
        const Vector3 moved = dOrigin + t * dDirection;
        const Vector3 dP = moved - (glm::dot(n, moved) / nd) * ray.direction;
        const float db = glm::dot(dP, gb), dc = glm::dot(dP, gc);
        return glm::vec3(-db - dc, db, dc);
    };
    PixelFootprint f{along(differential.dOriginDx, differential.dDirectionDx),
                     along(differential.dOriginDy, differential.dDirectionDy)};
    if (!std::isfinite(f.dBaryDx.x + f.dBaryDx.y + f.dBaryDy.x + f.dBaryDy.y))
        return {};
    return f;
}

RayDifferential reflectedDifferential(const HitDifferential& hit, Vector3 d, Normal3 n) {
    const float dn = glm::dot(d, n);
    auto along = [&](Vector3 dD, Vector3 dN) {
        return dD - 2.0f * (dn * dN + (glm::dot(dD, n) + glm::dot(d, dN)) * n);
    };
    return {hit.dPdx, hit.dPdy, along(hit.dDdx, hit.dNdx), along(hit.dDdy, hit.dNdy)};
}

RayDifferential refractedDifferential(const HitDifferential& hit, Vector3 d, Normal3 n, float eta) {
    const float c = -glm::dot(d, n), k = 1 - eta * eta * (1 - c * c);
    if (!(k > 0))
        return {};
    const float root = std::sqrt(k), mu = eta * c - root;
    auto along = [&](Vector3 dD, Vector3 dN) {
        const float dc = -(glm::dot(dD, n) + glm::dot(d, dN));
        const float dmu = (eta - eta * eta * c / root) * dc;
        return eta * dD + mu * dN + dmu * n;
    };
    return {hit.dPdx, hit.dPdy, along(hit.dDdx, hit.dNdx), along(hit.dDdy, hit.dNdy)};
}

} // namespace illum
