#include "ray/camera_rays.h"

#include <cmath>

namespace illum {

CameraRays::CameraRays(const Camera& camera, int width, int height)
    : m_eye(camera.eye), m_width(float(width)), m_height(float(height)), m_near(camera.near),
      m_far(camera.far) {
    // The frame glm::lookAt builds (in double, as Camera::cameraFromWorld does), and
    // gluPerspective's extent at unit depth: unit length along `forward` makes t the eye-space
    // depth the rasteriser calls w.
    const glm::dvec3 f = glm::normalize(glm::dvec3(camera.target) - glm::dvec3(camera.eye));
    const glm::dvec3 r = glm::normalize(glm::cross(f, glm::dvec3(camera.up)));
    m_forward = Vector3(f);
    m_right = Vector3(r);
    m_up = Vector3(glm::cross(r, f));
    m_halfHeight = std::tan(glm::radians(camera.fov) / 2);
    m_halfWidth = m_halfHeight * m_width / m_height;
}

} // namespace illum
