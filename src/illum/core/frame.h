// The one orthonormal frame about a unit vector that the direction samplers, an area disc's
// points and the hemicubes share.
// In: a unit vector. Out: two more completing it to a right-handed frame.
#pragma once

#include <cmath>

#include <glm/geometric.hpp>

#include "core/types.h"

namespace illum {

/// Two unit vectors t and b completing unit `n` to a right-handed orthonormal frame (t, b, n):
/// t is n crossed with the axis x (or y, where n lies nearly along x), so it is never short.
inline void orthonormalFrame(Vector3 n, Vector3& t, Vector3& b) {
    const Vector3 helper = std::abs(n.x) > 0.9f ? Vector3(0, 1, 0) : Vector3(1, 0, 0);
    t = glm::normalize(glm::cross(helper, n));
    b = glm::cross(n, t);
}

} // namespace illum
