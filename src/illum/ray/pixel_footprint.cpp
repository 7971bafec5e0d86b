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

} // namespace illum
