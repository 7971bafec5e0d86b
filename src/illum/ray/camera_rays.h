// The camera's rays: one through any sub-pixel position of the image, for the ray caster's
// primary rays and for the ray every rasterised sample is seen along.
// In: the camera and the image size. Out: rays from the eye, t measured as eye-space depth.
#pragma once

#include "ray/ray.h"
#include "scene/camera.h"

namespace illum {

/// A primary ray with the range of t that lies between the near and far planes, as the
/// rasteriser clips.
struct PrimaryRay {
    Ray ray; // direction has unit length along the view axis, so t is eye-space depth
    float tMin, tMax;
};

/// The camera's frame, built once per render, so a ray costs a few multiply-adds.
class CameraRays {
public:
    CameraRays(const Camera& camera, int width, int height);

    /// The ray through sub-pixel position (x, y), pixel centres at +0.5, y down.
    PrimaryRay at(float x, float y) const {
        const float ndcX = 2 * x / m_width - 1, ndcY = 1 - 2 * y / m_height;
        const Vector3 direction =
            m_forward + ndcX * m_halfWidth * m_right + ndcY * m_halfHeight * m_up;
        return {{m_eye, direction}, m_near, m_far};
    }
    /// How at()'s ray changes per pixel (Igehy 1999): from one eye, so only its direction moves,
    /// by dD/dx = (2 / width) halfWidth right and dD/dy = -(2 / height) halfHeight up.
    RayDifferential differential() const {
        return {Vector3(0), Vector3(0), (2 * m_halfWidth / m_width) * m_right,
                (-2 * m_halfHeight / m_height) * m_up};
    }

private:
    Point3 m_eye;
    Vector3 m_forward, m_right, m_up;
    float m_halfWidth, m_halfHeight, m_width, m_height, m_near, m_far;
};

} // namespace illum
