// The local illumination equation, once, as small pure functions that every visibility
// algorithm and every shading mode calls, so that the same point always gets the same colour.
// In: a surface point, its material, the lights, the eye. Out: linear RGB before tone.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "core/hash.h"
#include "core/types.h"
#include "scene/light.h"
#include "scene/material.h"
#include "scene/scene.h"
#include "shade/lanes.h"
#include "shade/light_visibility.h"

namespace illum {

// Each function of the equation is written once, over F = float (one point) or Floats (eight
// points in SIMD lanes, shade/lanes.h); the glm versions below are its F = float instances.

/// Lambert 1760: diffuse factor = max(0, N.L).
template <class F> F lambertOf(const Vec3<F>& n, const Vec3<F>& toLight) {
    return maxOf(F(0), dot(n, toLight));
}

/// The mirror direction R = 2 (N.L) N - L of the light direction L about the normal N.
template <class F> Vec3<F> reflectOf(const Vec3<F>& n, const Vec3<F>& toLight) {
    return (F(2) * dot(n, toLight)) * n - toLight;
}

/// Phong 1975: specular factor = max(0, R.V)^n, R = 2 (N.L) N - L.
template <class F>
F phongSpecularOf(const Vec3<F>& n, const Vec3<F>& toLight, const Vec3<F>& toEye, float shininess) {
    return powOf(maxOf(F(0), dot(reflectOf(n, toLight), toEye)), shininess);
}

/// Blinn 1977: specular factor = max(0, N.H)^n, H = normalize(L + V).
template <class F>
F blinnSpecularOf(const Vec3<F>& n, const Vec3<F>& toLight, const Vec3<F>& toEye, float shininess) {
    const Vec3<F> h = toLight + toEye;
    const F size = length(h);
    // L = -V: no halfway vector, and no highlight can be seen
    return select(size == F(0), F(0), powOf(maxOf(F(0), dot(n, h / size)), shininess));
}

/// Schlick 1994: specular factor = t / (n - n t + t), t = clamp(R.V, 0, 1), a rational
/// approximation of t^n with no pow. At t = 0 and n = 0 it is taken as 1, as 0^0 is.
template <class F>
F fastSpecularOf(const Vec3<F>& n, const Vec3<F>& toLight, const Vec3<F>& toEye, float shininess) {
    const F t = clampOf(dot(reflectOf(n, toLight), toEye), 0.0f, 1.0f);
    const F denominator = F(shininess) - F(shininess) * t + t;
    return select(denominator > F(0), t / denominator, F(1));
}

template <class F>
F specularFactorOf(SpecularModel model, const Vec3<F>& n, const Vec3<F>& toLight,
                   const Vec3<F>& toEye, float shininess) {
    switch (model) {
    case SpecularModel::Blinn: return blinnSpecularOf(n, toLight, toEye, shininess);
    case SpecularModel::Fast: return fastSpecularOf(n, toLight, toEye, shininess);
    default: return phongSpecularOf(n, toLight, toEye, shininess);
    }
}

inline float lambert(Normal3 n, Vector3 toLight) {
    return lambertOf(Vec3<float>(n), Vec3<float>(toLight));
}
inline Vector3 reflect(Normal3 n, Vector3 toLight) {
    return toGlm(reflectOf(Vec3<float>(n), Vec3<float>(toLight)));
}
inline float phongSpecular(Normal3 n, Vector3 toLight, Vector3 toEye, float shininess) {
    return phongSpecularOf(Vec3<float>(n), Vec3<float>(toLight), Vec3<float>(toEye), shininess);
}
inline float blinnSpecular(Normal3 n, Vector3 toLight, Vector3 toEye, float shininess) {
    return blinnSpecularOf(Vec3<float>(n), Vec3<float>(toLight), Vec3<float>(toEye), shininess);
}
inline float fastSpecular(Normal3 n, Vector3 toLight, Vector3 toEye, float shininess) {
    return fastSpecularOf(Vec3<float>(n), Vec3<float>(toLight), Vec3<float>(toEye), shininess);
}
inline float specularFactor(SpecularModel model, Normal3 n, Vector3 toLight, Vector3 toEye,
                            float shininess) {
    return specularFactorOf(model, Vec3<float>(n), Vec3<float>(toLight), Vec3<float>(toEye),
                            shininess);
}

/// The mirror direction of a ray's unit direction D about the normal N: R = D - 2 (N.D) N.
inline Vector3 mirror(Vector3 d, Normal3 n) {
    return d - 2 * glm::dot(n, d) * n;
}

/// Snell 1621, n1 sin(theta) = n2 sin(theta'): the refracted direction of unit D through a surface
/// whose unit normal N faces D's side, eta = n1 / n2, T = eta D + (eta cos(theta) - cos(theta')) N
/// with cos(theta')^2 = 1 - eta^2 (1 - cos(theta)^2); nothing past the critical angle
/// sin(theta) = n2 / n1, where all of it reflects (total internal reflection).
std::optional<Vector3> refract(Vector3 d, Normal3 n, float eta);

/// Schlick 1994: F = R0 + (1 - R0) (1 - cos(theta))^5, R0 = ((n1 - n2) / (n1 + n2))^2, the share
/// of light reflected at an interface; theta is the angle on the side of the smaller index.
inline float schlick(float cosTheta, float n1, float n2) {
    const float r0 = ((n1 - n2) / (n1 + n2)) * ((n1 - n2) / (n1 + n2));
    const float m = 1 - std::clamp(cosTheta, 0.0f, 1.0f);
    return r0 + (1 - r0) * m * m * m * m * m;
}

/// What an interface does with a ray: the share k_r reflected in the mirror direction and the
/// share k_t transmitted along the refracted direction (Whitted 1980), for a ray of unit
/// direction D meeting unit normal N (facing D's side) from index n1 into n2. With Fresnel,
/// k_r = F by Schlick (its cosine on the side of the smaller index) and k_t (1 - F); past the
/// critical angle there is no refracted direction and what would pass reflects (k_r + k_t).
struct Interface {
    Colour reflected, transmitted;
    std::optional<Vector3> refracted;
};
Interface interfaceAt(const Material& material, Vector3 d, Normal3 n, float n1, float n2);

/// `local` (its z along unit `axis`) in world space, x and y along orthonormalFrame()'s t and b
/// (core/frame.h): the one frame the direction samplers, area discs and hemicubes share.
Vector3 aroundAxis(Vector3 axis, Vector3 local);

/// A direction in the cone of half-angle `degrees` about unit `axis`, uniform over its cap: sample
/// `stratum` of `strata` (stratified in the polar angle, spread by the golden ratio in azimuth),
/// jittered within its stratum by `u` (glossy reflection, translucency: Cook et al. 1984).
Vector3 inCone(Vector3 axis, float degrees, int stratum, int strata, glm::vec2 u);

/// Shirley & Chiu 1997: the unit square onto the unit disc, keeping its strata compact.
glm::vec2 concentricDisc(glm::vec2 s);

/// Light attenuation: f_att = min(1, 1 / (c1 + c2 d + c3 d^2)); inverse-square: min(1, 1 / d^2).
template <class F> F attenuationOf(const Attenuation& a, const F& distance) {
    switch (a.kind) {
    case Attenuation::Kind::Polynomial: {
        const F denominator =
            a.coefficients[0] + (a.coefficients[1] + a.coefficients[2] * distance) * distance;
        return select(denominator > F(1), F(1) / denominator, F(1));
    }
    case Attenuation::Kind::InverseSquare: {
        const F d2 = distance * distance;
        return select(d2 > F(1), F(1) / d2, F(1));
    }
    default: return F(1);
    }
}
inline float attenuation(const Attenuation& a, float distance) {
    return attenuationOf(a, distance);
}

/// Warn 1983 spot light: cos(alpha)^e inside the cut-off angle, 0 outside, with the smooth edge
/// smoothstep(cos(angle), cos(angle - penumbra), cos(alpha)); alpha is the angle between the
/// spot's axis and the direction from the light to the point.
template <class F> F spotFactorOf(const Light& spot, const Vec3<F>& fromLight) {
    const F cosAlpha = dot(Vec3<F>(spot.direction), fromLight);
    const float cosCutoff = std::cos(glm::radians(spot.angle));
    F edge(1);
    if (spot.penumbra > 0) {
        const float cosInner = std::cos(glm::radians(spot.angle - spot.penumbra));
        const F x = clampOf((cosAlpha - cosCutoff) / (cosInner - cosCutoff), 0.0f, 1.0f);
        edge = x * x * (3 - 2 * x);
    }
    const F inside = spot.exponent > 0 ? edge * powOf(cosAlpha, spot.exponent) : edge;
    return select(cosAlpha < F(cosCutoff), F(0), inside);
}
inline float spotFactor(const Light& spot, Vector3 fromLight) {
    return spotFactorOf(spot, Vec3<float>(fromLight));
}

/// How a point, spot or directional light reaches points P, one per lane of F: the unit
/// direction L = (P_light - P) / d toward it, d = |P_light - P|, and f_att(d) times the spot
/// factor of -L; for a directional light L = -direction, d infinite, 1. Where d = 0 (P at the
/// light) there is no direction and L is not a number: incidence() gives nothing there.
template <class F> struct IncidenceOf {
    Vec3<F> toLight;
    F distance, falloff;
};
template <class F> IncidenceOf<F> incidenceOf(const Light& light, const Vec3<F>& point) {
    if (light.type == LightType::Directional)
        return {Vec3<F>(-light.direction), F(std::numeric_limits<float>::infinity()), F(1)};
    const Vec3<F> offset = Vec3<F>(light.position) - point;
    const F distance = length(offset);
    IncidenceOf<F> in{offset / distance, distance, attenuationOf(light.attenuation, distance)};
    if (light.type == LightType::Spot)
        in.falloff = in.falloff * spotFactorOf(light, -in.toLight);
    return in;
}

/// The ambient term of the equation for one ambient light, per channel: ka Ia Od.
inline Colour ambientTerm(const Material& material, const Light& ambient) {
    return material.ka * ambient.colour * material.colour;
}

/// One light's diffuse term before its weight, per channel: kd max(0, N.L) Od (or k_tl's).
template <class F> RgbOf<F> diffuseTermOf(const Material& material, const F& cosine) {
    return RgbOf<F>(material.kd) * cosine * RgbOf<F>(material.colour);
}

/// One light's specular term before its weight, per channel: ks spec, spec the specular
/// model's factor.
template <class F> RgbOf<F> specularTermOf(const Material& material, const F& specular) {
    return RgbOf<F>(material.ks) * specular;
}

/// One light's weight, per channel: f_att spot S Ip, `factor` = f_att spot S.
template <class C> C lightWeightOf(const C& factor, Colour ip) {
    return factor * C(ip);
}

/// One light's share of the equation, per channel: weight (diffuse + specular), or weight
/// diffuse where there is no specular term (ks = 0, or light through from behind).
template <class C> C shareOf(const C& weight, const C& diffuse) {
    return weight * diffuse;
}
template <class C> C shareOf(const C& weight, const C& diffuse, const C& specular) {
    return weight * (diffuse + specular);
}

/// Light evaluation, once for lighting, both shadow methods and the memory estimate: the unit
/// direction L from `point` toward the light, the distance d, and f_att(d) times the spot factor
/// (a directional light: L = -direction, d infinite, 1). Nothing for an ambient light, or at the
/// light's own position, where no direction exists. An area light is taken whole, as one point
/// at its centre: falloff A cos(theta') / d^2, theta' the angle at the light between its front
/// normal and -L (0 behind it); the shadow maps look it up from there.
std::optional<Incidence> incidence(const Light& light, Point3 point);

/// How many points light evaluation takes on a light: an area light's `samples`, else 1.
inline int lightSamples(const Light& light) {
    return light.type == LightType::Area ? light.samples : 1;
}

/// Sample `sample` of lightSamples(light) points on the light, seen from `point`: for an area
/// light a point y on it, stratified (a rank-1 lattice over the rectangle, or over the disc by
/// Shirley & Chiu's concentric map) and shifted by a hash of `seed` (Cranley & Patterson), so
/// that the incidences over all samples estimate the area integral
///     integral over the light of  L cos(theta') / d^2 dA  (the term's Ip max(0, N.L) Od ...)
/// with falloff A cos(theta') / (n d^2) each, source y; one-sided, so 0 where the point is
/// behind the light. Any other light: incidence(light, point).
std::optional<Incidence> incidence(const Light& light, Point3 point, int sample,
                                   std::uint32_t seed);

/// Point `sample` of an area light's `samples` points, as incidence() takes them for `seed`: a
/// rank-1 lattice over the rectangle (or the disc, by Shirley & Chiu's concentric map), shifted
/// as a whole by a hash of `seed`.
Point3 areaLightPoint(const Light& light, int sample, std::uint32_t seed);

/// Depth cueing: I' = s I + (1 - s) I_fog, s = s_front before z_front, s_back beyond z_back,
/// linear between, z the eye-space depth along the view axis.
float depthCueFactor(const Fog& fog, float zEye);
inline Colour depthCue(Colour intensity, float zEye, const Fog& fog) {
    float s = depthCueFactor(fog, zEye);
    return s * intensity + (1 - s) * fog.colour;
}

/// The terms no light's position or shadow can change: ke + ka Ia Od, summed over ambient lights.
Colour emissiveAndAmbient(const Material& material, const std::vector<Light>& lights);

/// The local illumination equation, per channel:
/// I = ke + ka Ia Od + sum over lights of f_att spot S (kd Ip max(0, N.L) Od + ks Ip spec),
/// with no specular where N.L <= 0, and only ke + ka Ia Od on a back face (one-sided lighting).
/// V points toward `viewer` (the eye, or where a reflected ray left); S is the light's visibility
/// from `shadows`, per channel (1 without shadows; coloured behind coloured glass); ambient and
/// emission are never shadowed. A translucent material (k_tl) adds f_att spot S k_tl Ip max(0,
/// -N.L) for each light behind the surface. An area light of radiance L is the same sum over its
/// lightSamples() points, each with Ip = L and f_att = A cos(theta') / (n d^2), and S asked for
/// each point (shadow rays) or once for the whole light (shadow maps, LightVisibility::wholeLight).
/// The sum as one colour: illuminateInto() with the BeautySink.
Colour illuminate(const SurfacePoint& point, const Material& material, SpecularModel model,
                  const std::vector<Light>& lights, Point3 viewer,
                  const LightVisibility* shadows = nullptr);

/// One light point's pieces of the equation, as illuminateInto() hands them to a sink.
struct LightSample {
    const Incidence& in;  // L, d, and f_att times the spot factor
    float cosine = 0;     // N.L, or -N.L for a translucent surface lit from behind
    float specular = 0;   // the specular model's factor (R.V)^n, (N.H)^n or Schlick's
    Colour visibility{1}; // S from the shadow query, where `asked`
    bool asked = false;   // whether the shadow query was asked (only where it matters)
    bool behind = false;  // lit through the surface from behind (k_tl)
};

/// The sink that sums: the beauty image's colour, bit for bit what the equation always gave.
/// A sink's Share is one light's contribution while it is gathered (an area light's points are
/// added, then shadowed once where the shadow method answers for the whole light).
struct BeautySink {
    using Share = Colour;
    Colour intensity{0};
    void emission(Colour ke) { intensity = ke; }
    void ambient(Colour term) { intensity += term; }
    void light(std::size_t, Colour share) { intensity += share; }
    static Colour none(const LightSample&) { return Colour(0); }
    static Colour shadowed(const LightSample&) { return Colour(0); }
    // weight (f_att spot S Ip) times (the diffuse term + the specular term, where there is one)
    static Colour lit(const LightSample&, Colour weight, Colour diffuse, const Colour* specular) {
        return specular ? shareOf(weight, diffuse, *specular) : shareOf(weight, diffuse);
    }
    static void add(Colour& into, Colour share) { into += share; }
    static bool any(Colour share) { return share != Colour(0); }
    static void shade(Colour& share, Colour visibility) { share *= visibility; }
    static Colour sum(Colour front, Colour behind) { return front + behind; }
};

namespace detail {

// One light point's share of the equation: f S (kd Ip max(0, N.L) Od + ks Ip spec) on the front,
// or, for a translucent material lit from behind, f S k_tl Ip max(0, -N.L). `shadow(behind,
// side, in)` gives S for the point or for its mirror `side` behind the surface, asked only
// where the answer matters.
template <class Sink, class Shadow>
typename Sink::Share lightShare(const SurfacePoint& point, const Material& material,
                                SpecularModel model, Colour ip, const Incidence& in,
                                Vector3 toViewer, Shadow shadow) {
    const float diffuse = lambert(point.normal, in.toLight);
    LightSample sample{in, diffuse};
    if (in.falloff == 0)
        return Sink::none(sample);
    if (diffuse == 0) {
        if (material.translucency == Colour(0))
            return Sink::none(sample);
        // A light behind a thin surface: what passes through, diffusely. Shadows are asked
        // from the side the light is on.
        const float through = lambert(-point.normal, in.toLight);
        sample.cosine = through;
        sample.behind = true;
        if (through > 0) {
            sample.visibility = shadow(true, seenFromBehind(point), in);
            sample.asked = true;
        }
        const Colour factor = through > 0 ? in.falloff * sample.visibility : Colour(in.falloff);
        return Sink::lit(sample, factor * through * ip, material.translucency, nullptr);
    }
    sample.visibility = shadow(false, point, in);
    sample.asked = true;
    const Colour factor = in.falloff * sample.visibility; // S per channel
    if (factor == Colour(0))
        return Sink::shadowed(sample);
    const Colour weight = lightWeightOf(factor, ip);
    const Colour diffuseTerm = diffuseTermOf(material, diffuse);
    if (material.ks == Colour(0))
        return Sink::lit(sample, weight, diffuseTerm, nullptr);
    sample.specular = specularFactor(model, point.normal, in.toLight, toViewer, material.shininess);
    const Colour specularTerm = specularTermOf(material, sample.specular);
    return Sink::lit(sample, weight, diffuseTerm, &specularTerm);
}

} // namespace detail

/// The equation above, its terms handed to `sink` as they are found: emission(ke), ambient(ka
/// Ia Od) for each ambient light, then light(i, share) for each other light that reaches the
/// point (see BeautySink for what a sink provides). The beauty image sums them (BeautySink);
/// the per-term images and `illum explain` keep them apart, so all three see the same numbers.
template <class Sink>
void illuminateInto(Sink& sink, const SurfacePoint& point, const Material& material,
                    SpecularModel model, const std::vector<Light>& lights, Point3 viewer,
                    const LightVisibility* shadows) {
    using Share = typename Sink::Share;
    sink.emission(material.ke);
    for (const Light& light : lights)
        if (light.type == LightType::Ambient)
            sink.ambient(ambientTerm(material, light));
    if (!point.frontFacing)
        return;
    const Vector3 toViewer = glm::normalize(viewer - point.position);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const Light& light = lights[i];
        if (light.type == LightType::Ambient)
            continue;
        if (light.type != LightType::Area) {
            const std::optional<Incidence> in = incidence(light, point.position);
            if (!in)
                continue;
            sink.light(i, detail::lightShare<Sink>(
                              point, material, model, light.colour, *in, toViewer,
                              [&](bool, const SurfacePoint& side, const Incidence& at) {
                                  return shadows ? shadows->visible(i, side, at) : Colour(1);
                              }));
            continue;
        }
        // An area light: the sum over its points, each seeded apart from the other lights'.
        const std::uint32_t seed = hashMix(point.seed ^ hashMix(std::uint32_t(i) + 0x632be5abu));
        const bool whole = shadows && shadows->wholeLight(i);
        Share front{}, behind{}; // with `whole`: unshadowed, then shadowed once per side
        for (int sample = 0; sample < light.samples; ++sample) {
            const std::optional<Incidence> in = incidence(light, point.position, sample, seed);
            if (!in)
                continue;
            bool fromBehind = false;
            const Share share = detail::lightShare<Sink>(
                point, material, model, light.colour, *in, toViewer,
                [&](bool back, const SurfacePoint& side, const Incidence& at) {
                    fromBehind = back;
                    return shadows && !whole ? shadows->visible(i, side, at) : Colour(1);
                });
            Sink::add(fromBehind ? behind : front, share);
        }
        if (whole) {
            const std::optional<Incidence> centre = incidence(light, point.position);
            if (Sink::any(front) && centre)
                Sink::shade(front, shadows->visible(i, point, *centre));
            if (Sink::any(behind) && centre)
                Sink::shade(behind, shadows->visible(i, seenFromBehind(point), *centre));
        }
        sink.light(i, Sink::sum(front, behind));
    }
}

} // namespace illum
