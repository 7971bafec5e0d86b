#include "scene/transform.h"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <utility>

namespace illum {

Matrix4 worldFromObject(Vector3 translate, Vector3 rotateDegrees, Vector3 scale) {
    Matrix4 m = glm::translate(Matrix4(1), translate);
    m = glm::rotate(m, glm::radians(rotateDegrees.z), Vector3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotateDegrees.y), Vector3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotateDegrees.x), Vector3(1, 0, 0));
    return glm::scale(m, scale);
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
