#include "scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace illum {

// In double: the loader accepts an eye 1e-30 from its target, whose squared distance a float
// would round to 0.
Matrix4 Camera::cameraFromWorld() const {
    return Matrix4(glm::lookAt(glm::dvec3(eye), glm::dvec3(target), glm::dvec3(up)));
}

Matrix4 Camera::clipFromCamera(float aspect) const {
    return glm::perspective(glm::radians(fov), aspect, near, far);
}

} // namespace illum
