// Rays and the watertight ray-triangle test (Woop, Benthin & Wald 2013).
// In: a ray and a triangle's corners. Out: the hit distance and barycentrics, or nothing.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include "core/types.h"
#include "ray/pixel_footprint.h"

namespace illum {

/// origin + t direction; direction need not be unit length (t is then in its units).
struct Ray {
    Point3 origin;
    Vector3 direction;
};

/// Where a ray meets a triangle of the scene: which one, where in it, and the ray that found it,
/// so that shading sees the point from the ray's origin (the eye, or the surface it left).
struct SurfaceHit {
    std::int32_t mesh;
    std::uint32_t triangle;
    glm::vec3 bary;   // weights of the triangle's corners
    bool frontFacing; // the ray arrives on the side the winding calls outside
    Ray ray;
    // Which pixel and which of its samples the ray serves: distribution rays are stratified
    // over a pixel's samples and seeded from these, never from the thread.
    std::uint32_t pixel = 0, sample = 0;
    // The sample's footprint on the triangle, for texture filtering (zero: the finest level).
    PixelFootprint footprint{};
    // A secondary ray's differential, carried from the camera's through mirror reflection and
    // refraction (Igehy 1999); zero for a camera ray, whose footprint and eye give it.
    RayDifferential differential{};
};

/// A ray prepared for the watertight test: the axis of largest |direction| becomes z, and a
/// shear maps the direction onto it, so every triangle is tested in the same 2-D frame.
struct ShearedRay {
    Point3 origin;
    int kx, ky, kz;
    float sx, sy, sz;

    explicit ShearedRay(const Ray& ray) : origin(ray.origin) {
        Vector3 d = glm::abs(ray.direction);
        kz = d.x > d.y ? (d.x > d.z ? 0 : 2) : (d.y > d.z ? 1 : 2);
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        if (ray.direction[kz] < 0) // keep the winding of the 2-D frame
            std::swap(kx, ky);
        sx = ray.direction[kx] / ray.direction[kz];
        sy = ray.direction[ky] / ray.direction[kz];
        sz = 1 / ray.direction[kz];
    }
};

struct TriangleHit {
    float t;
    glm::vec3 bary; // weights of corners a, b, c
};

/// Woop, Benthin & Wald 2013, "Watertight Ray/Triangle Intersection": 2-D edge functions in the
/// ray's sheared frame, redone in double where one is exactly zero, so a ray through a shared
/// edge or vertex never slips between two triangles. Both windings hit; t in (tMin, tMax).
inline std::optional<TriangleHit> intersectTriangle(const ShearedRay& r, Point3 a, Point3 b,
                                                    Point3 c, float tMin, float tMax) {
    const Vector3 pa = a - r.origin, pb = b - r.origin, pc = c - r.origin;
    const float ax = pa[r.kx] - r.sx * pa[r.kz], ay = pa[r.ky] - r.sy * pa[r.kz];
    const float bx = pb[r.kx] - r.sx * pb[r.kz], by = pb[r.ky] - r.sy * pb[r.kz];
    const float cx = pc[r.kx] - r.sx * pc[r.kz], cy = pc[r.ky] - r.sy * pc[r.kz];
    float u = cx * by - cy * bx, v = ax * cy - ay * cx, w = bx * ay - by * ax;
    if (u == 0 || v == 0 || w == 0) {
        u = float(double(cx) * by - double(cy) * bx);
        v = float(double(ax) * cy - double(ay) * cx);
        w = float(double(bx) * ay - double(by) * ax);
    }
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0))
        return std::nullopt;
    const float det = u + v + w;
    if (det == 0)
        return std::nullopt;
    const float t = (u * r.sz * pa[r.kz] + v * r.sz * pb[r.kz] + w * r.sz * pc[r.kz]) / det;
    if (!(t > tMin && t < tMax))
        return std::nullopt;
    return TriangleHit{t, glm::vec3(u, v, w) / det};
}

} // namespace illum
