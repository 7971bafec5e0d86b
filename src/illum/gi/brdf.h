// The lecture's coefficients as a physically plausible scattering function (a BSDF) at one hit:
// Lambert kd Od / pi, the normalised Phong lobe ks (n + 2) / (2 pi) cos^n(alpha) (Lafortune &
// Willems 1994), translucency k_tl / pi through the surface, and mirror (k_r) and glass (k_t,
// ior, Fresnel as the local model weighs them) as delta lobes.
// In: a material, the hit's normals and the arriving direction. Out: f, a sampled direction with
// its weight f cos / pdf, and the density it is drawn with.
#pragma once

#include <array>
#include <optional>

#include "core/types.h"
#include "scene/material.h"

namespace illum {

/// The lobes of a Bsdf, the smooth ones (which next-event estimation reaches) first.
enum class Lobe { Diffuse, Glossy, Translucent, Mirror, Glass };
inline constexpr int kLobes = 5;
inline constexpr int kSmoothLobes = 3; // Diffuse, Glossy, Translucent

/// One hit's scattering. Directions point away from the hit: wo toward where the path came
/// from, wi toward where light arrives from. Both normals face wo's side.
struct Bsdf {
    Normal3 normal{0, 0, 1};             // the shading normal, unit
    Normal3 geometric{0, 0, 1};          // the triangle's, unit
    std::array<Colour, kLobes> albedo{}; // each lobe's share; they sum to at most 1 per channel
    std::array<float, kLobes> choice{};  // the probability of sampling each lobe (sum 1, or 0)
    float exponent = 0;                  // the Phong lobe's n
    float gloss = 0;                     // the mirror lobe's spread, degrees (0: a delta)
    std::optional<Vector3> refracted;    // the glass lobe's direction
    float radianceScale = 1;             // (n1 / n2)^2: radiance crossing into index n2

    /// Whether some smooth lobe is non-zero (next-event estimation can reach it).
    bool smooth() const { return choice[0] + choice[1] + choice[2] > 0; }
};

/// The BSDF of `material` at a hit whose shading and geometric normals are `shading` and
/// `geometric` (unit, the winding's outside), met by a ray of unit direction `d` from the side
/// `frontFacing` says (inside a closed glass mesh on a back face: from ior to 1). The lobes'
/// albedos kd Od, ks, k_tl, k_r, k_t (Fresnel-weighted as the local model weighs them) are
/// scaled down together where they sum to more than 1 in some channel, so no hit makes energy.
Bsdf makeBsdf(const Material& material, Normal3 shading, Normal3 geometric, Vector3 d,
              bool frontFacing);

/// Whether `material`'s coefficients kd Od + ks + k_tl + k_r + k_t exceed 1 in some channel at
/// normal incidence (Fresnel's k_r there is Schlick's R0): makeBsdf() scales them down.
bool makesEnergy(const Material& material);

/// f(wo, wi) of the smooth lobes (the delta ones are 0 for every wi that is not theirs).
Colour evaluate(const Bsdf& bsdf, Vector3 wo, Vector3 wi);

/// The density, per solid angle, with which sample() draws wi from its smooth lobes (each
/// lobe's density times the probability of choosing it), on either side of the surface: a
/// glossy lobe at a grazing angle reaches below it, where only translucency scatters.
float density(const Bsdf& bsdf, Vector3 wo, Vector3 wi);

/// A direction drawn from the BSDF: the weight f cos(theta_i) / pdf to multiply the path's
/// throughput by, the density (smooth lobes; 0 for a delta lobe), and what kind of lobe.
struct BsdfSample {
    Vector3 wi;
    Colour weight;
    float pdf = 0;
    bool delta = false;       // mirror or glass: no other strategy can find this direction
    bool transmitted = false; // through the surface (glass, translucency)
};

/// Draws a lobe by `choice` (with `pick`) and a direction from it (with `u`); nothing where
/// the BSDF is black or the direction falls below the surface.
std::optional<BsdfSample> sample(const Bsdf& bsdf, Vector3 wo, float pick, glm::vec2 u);

} // namespace illum
