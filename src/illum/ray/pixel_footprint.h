// A sample's pixel footprint on the triangle it sees: how its barycentrics move for a step of one
// pixel along the screen's x and y. The rasterisers find it from their barycentrics' screen
// derivatives; the ray caster transfers the camera ray's differentials to the hit's plane (Igehy
// 1999). Both are the same derivative of the same point, so every algorithm gives one footprint.
// In: a ray, its differentials and a triangle. Out: the barycentrics' derivatives.
#pragma once

#include "core/types.h"

namespace illum {

/// d(bary)/dx and d(bary)/dy, one pixel each (each sums to zero); both zero where nothing is
/// known, which a texture reads at its finest level.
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

/// What a ray differential is carried on by at a hit: how the point, the unit shading normal and
/// the arriving ray's unit direction change along the screen's x and y (Igehy 1999).
struct HitDifferential {
    Vector3 dPdx{0}, dPdy{0}, dNdx{0}, dNdy{0}, dDdx{0}, dDdy{0};
};

/// Igehy 1999, mirror reflection of unit D about unit N, R = D - 2 (D.N) N: the reflected ray
/// leaves from P, so dO = dP, and dR = dD - 2 ((D.N) dN + (dD.N + D.dN) N).
RayDifferential reflectedDifferential(const HitDifferential& hit, Vector3 d, Normal3 n);

/// Igehy 1999, refraction of unit D through unit N (facing D's side), eta = n1 / n2:
/// T = eta D + mu N, mu = eta c - sqrt(k), c = -D.N, k = 1 - eta^2 (1 - c^2); so dO = dP and
/// dT = eta dD + mu dN + dmu N, dmu = (eta - eta^2 c / sqrt(k)) dc, dc = -(dD.N + D.dN). Zero
/// past the critical angle (k <= 0), where there is no refracted ray.
RayDifferential refractedDifferential(const HitDifferential& hit, Vector3 d, Normal3 n, float eta);

} // namespace illum
