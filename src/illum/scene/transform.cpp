#include "scene/transform.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>

namespace illum {

namespace {

// sin and cos of an angle in degrees, exact at every multiple of 90: the angle is reduced in
// double to within 45 degrees of the nearest multiple, whose quarter turn swaps and negates the
// two. (glm::rotate's float cos(radians(90)) is -4.4e-8 and its axis entry c + (1 - c) is
// 1 - 2^-24: a wall turned upright by [90, 0, 0] came out 2^-24 of its size narrower, and two
// walls meant to abut left a crack that a sample on the seam fell through.)
glm::dvec2 sinCosDegrees(double degrees) {
    const double quarters = std::nearbyint(degrees / 90);
    const double r = glm::radians(degrees - 90 * quarters);
    const double s = std::sin(r), c = std::cos(r);
    switch ((int(std::fmod(quarters, 4)) + 4) % 4) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
    }
}

// The rotation by `degrees` about coordinate axis `axis` (0, 1, 2: x, y, z), right-handed: the
// next axis turns toward the one after it.
glm::dmat4 axisRotation(double degrees, int axis) {
    const glm::dvec2 sc = sinCosDegrees(degrees);
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    glm::dmat4 m(1);
    m[i][i] = sc.y;
    m[i][j] = sc.x;
    m[j][i] = -sc.x;
    m[j][j] = sc.y;
    return m;
}

} // namespace

Matrix4 worldFromObject(Vector3 translate, Vector3 rotateDegrees, Vector3 scale) {
    const glm::dmat4 m = glm::translate(glm::dmat4(1), glm::dvec3(translate)) *
                         axisRotation(rotateDegrees.z, 2) * axisRotation(rotateDegrees.y, 1) *
                         axisRotation(rotateDegrees.x, 0) *
                         glm::scale(glm::dmat4(1), glm::dvec3(scale));
    return Matrix4(m);
}

void transformMesh(Mesh& mesh, const Matrix4& worldFromObject) {
    // In double: a scale as small as the scene format allows (1e-30 a side) has a determinant
    // that underflows a float, whose inverse would make every normal NaN.
    const glm::dmat3 normalFromObject = glm::transpose(glm::inverse(glm::dmat3(worldFromObject)));
    for (Point3& p : mesh.positions)
        p = Point3(worldFromObject * glm::vec4(p, 1));
    for (Normal3& n : mesh.normals)
        n = unitNormal(normalFromObject * glm::dvec3(n)).value_or(n);
    if (glm::determinant(glm::dmat3(worldFromObject)) < 0)
        for (auto& t : mesh.triangles)
            std::swap(t[1], t[2]);
}

} // namespace illum
