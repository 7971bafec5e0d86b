#include "scene/camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace illum {

Matrix4 Camera::cameraFromWorld() const {
    return glm::lookAt(eye, target, up);
}

Matrix4 Camera::clipFromCamera(float aspect) const {
    return glm::perspective(glm::radians(fov), aspect, near, far);
}

} // namespace illum
