// Clipping in homogeneous clip space (Sutherland-Hodgman against planes, Blinn & Newell 1978).
// In: a triangle in clip space and the view volume. Out: a convex polygon inside the near and far
// planes and a guard band around the viewport, each vertex carrying its barycentrics in the
// original triangle.
#pragma once

#include <array>

#include "core/types.h"

namespace illum {

/// A clip-space vertex and where it lies in the triangle it came from.
struct ClipVertex {
    Point4 position;
    glm::vec3 bary; // (1,0,0), (0,1,0), (0,0,1) at the original corners
};

/// Each plane cuts off at most one corner, so 3 + 6 planes leave at most 9 vertices.
inline constexpr int kMaxClippedVertices = 9;
using ClippedPolygon = std::array<ClipVertex, kMaxClippedVertices>;

/// Where the near and far planes are. A perspective projection's clip w is the eye-space depth,
/// so its planes are tested on w: near <= w <= far, as exact as the depth itself at any far/near.
/// OpenGL's -w <= z <= w is not: in float, clip z rounds the far plane away once far/near
/// passes about 1e7 (near 1e-5, far 100 drew a sphere at 200). An orthographic projection
/// (w = 1) has no such loss and tests -w <= z <= w.
struct DepthPlanes {
    bool onW = false;        // tested on w (perspective), else on z (orthographic)
    float near = 0, far = 0; // eye-space depths of the planes, where onW

    static DepthPlanes perspective(float near, float far) { return {true, near, far}; }
    static DepthPlanes orthographic() { return {}; }
};

/// Outside bits of a vertex for the view volume: -w <= x, y <= w and the depth planes; a
/// triangle whose three vertices share a bit is wholly outside.
unsigned outcode(Point4 p, const DepthPlanes& depth);

/// Outcode's bits (the low six), and above them a bit for each side of the guard band the vertex
/// lies beyond: computed once per vertex, they give a triangle's cull and clip tests at once.
unsigned clipCode(Point4 p, float guard, const DepthPlanes& depth);

/// Of three vertices' clipCode()s: all outside one plane of the view volume.
inline bool outsideView(unsigned a, unsigned b, unsigned c) {
    return (a & b & c & 0x3Fu) != 0;
}

/// Of three vertices' clipCode()s: needsClipping() of the triangle.
inline bool needsClipping(unsigned a, unsigned b, unsigned c) {
    return ((a | b | c) & 0x3F0u) != 0; // near, far and the guard band's four sides
}

/// True if the triangle reaches outside near, far or the guard band |x|, |y| <= guard * w.
bool needsClipping(const Point4& a, const Point4& b, const Point4& c, float guard,
                   const DepthPlanes& depth);

/// Clips a triangle against near, far and the guard band; returns the polygon's vertex count
/// (0 if nothing is left). An edge cut by a plane is cut at the same point whichever triangle
/// it belongs to, because the cut is always computed from its inside end.
int clipTriangle(const std::array<ClipVertex, 3>& triangle, float guard, const DepthPlanes& depth,
                 ClippedPolygon& out);

} // namespace illum
