// The value types every stage shares: names say what a vector is (pbrt: a point is not a normal).
// In: nothing. Out: aliases over GLM, which does the arithmetic.
#pragma once

#include <glm/glm.hpp>

namespace illum {

using Point3 = glm::vec3;   ///< a position
using Vector3 = glm::vec3;  ///< a direction or offset, not necessarily unit length
using Normal3 = glm::vec3;  ///< a surface normal, unit length where it is used for shading
using Colour = glm::vec3;   ///< linear RGB, unbounded until tone mapping
using Point4 = glm::vec4;   ///< a homogeneous (clip-space) position
using TexCoord = glm::vec2; ///< a texture coordinate (u, v); v = 0 at an image's bottom row
using Matrix4 = glm::mat4;

} // namespace illum
