// A sample's pixel footprint on the triangle it sees: how its barycentrics move for a step of one
// pixel along the screen's x and y. The rasterisers find it from their barycentrics' screen
// derivatives; the ray caster transfers the camera ray's differentials to the hit's plane (Igehy
// 1999). Both are the same derivative of the same point, so every algorithm gives one footprint.
// In: a ray, its differentials and a triangle. Out: the barycentrics' derivatives.
#pragma once

#include "core/types.h"

namespace illum {

/// d(bary)/dx and d(bary)/dy, one pixel each (each sums to zero); both zero where nothing is
/// known (a secondary ray), which a texture reads at its finest level.
struct PixelFootprint {
    glm::vec3 dBaryDx{0}, dBaryDy{0};
};

/// How a ray changes from one pixel to the next (Igehy 1999): its origin's and direction's
/// derivatives along the screen's x and y, in the parameterisation the ray itself uses.
struct RayDifferential {
    Vector3 dOriginDx{0}, dOriginDy{0}, dDirectionDx{0}, dDirectionDy{0};
};

struct Ray;

/// Igehy 1999, transfer to the plane of triangle (a, b, c): P = O + t D with
/// dt/dx = -N.(dO/dx + t dD/dx) / N.D and dP/dx = dO/dx + t dD/dx + (dt/dx) D; then the
/// barycentrics of P, b_b = (P - a).(e2 x N) / |N|^2 and b_c = (P - a).(N x e1) / |N|^2
/// (e1 = b - a, e2 = c - a, N = e1 x e2), are differentiated along dP/dx. Zero where the ray runs
/// in the plane or the triangle has no area.
PixelFootprint footprintOnTriangle(const Ray& ray, const RayDifferential& differential, Point3 a,
                                   Point3 b, Point3 c);

} // namespace illum
