#include "shade/lighting.h"

#include <glm/gtc/constants.hpp>

#include "core/frame.h"
#include "core/hash.h"

namespace illum {

float depthCueFactor(const Fog& fog, float zEye) {
    if (zEye <= fog.zFront)
        return fog.sFront;
    if (zEye >= fog.zBack)
        return fog.sBack;
    float t = (zEye - fog.zFront) / (fog.zBack - fog.zFront);
    return fog.sFront + t * (fog.sBack - fog.sFront);
}

Colour emissiveAndAmbient(const Material& material, const std::vector<Light>& lights) {
    Colour intensity = material.ke;
    for (const Light& light : lights)
        if (light.type == LightType::Ambient)
            intensity += ambientTerm(material, light);
    return intensity;
}

std::optional<Vector3> refract(Vector3 d, Normal3 n, float eta) {
    const float cosIn = -glm::dot(n, d);
    const float k = 1 - eta * eta * (1 - cosIn * cosIn);
    if (k < 0)
        return std::nullopt;
    return eta * d + (eta * cosIn - std::sqrt(k)) * n;
}

Interface interfaceAt(const Material& material, Vector3 d, Normal3 n, float n1, float n2) {
    Interface out{material.reflectivity, material.transparency, refract(d, n, n1 / n2)};
    if (material.fresnel) {
        const float cosIn = std::max(0.0f, -glm::dot(n, d));
        const float cosOut = out.refracted ? std::max(0.0f, -glm::dot(n, *out.refracted)) : 0;
        const float f = out.refracted ? schlick(n1 <= n2 ? cosIn : cosOut, n1, n2) : 1;
        out.reflected = Colour(f);
        out.transmitted *= 1 - f;
    }
    if (!out.refracted) { // total internal reflection: what would pass reflects
        out.reflected += out.transmitted;
        out.transmitted = Colour(0);
    }
    return out;
}

Vector3 aroundAxis(Vector3 axis, Vector3 local) {
    Vector3 t, b;
    orthonormalFrame(axis, t, b);
    return local.x * t + local.y * b + local.z * axis;
}

Vector3 inCone(Vector3 axis, float degrees, int stratum, int strata, glm::vec2 u) {
    const float cosMax = std::cos(glm::radians(degrees));
    const float s1 = (float(stratum) + u.x) / float(strata);
    const float s2 = std::fmod(float(stratum) * 0.618034f + u.y, 1.0f);
    const float cosTheta = 1 - s1 * (1 - cosMax);
    const float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta));
    const float phi = 2 * glm::pi<float>() * s2;
    return glm::normalize(
        aroundAxis(axis, {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta}));
}

glm::vec2 concentricDisc(glm::vec2 s) {
    const float a = 2 * s.x - 1, b = 2 * s.y - 1;
    if (a == 0 && b == 0)
        return {0, 0};
    const float quarter = glm::pi<float>() / 4;
    const bool wide = std::abs(a) > std::abs(b);
    const float r = wide ? a : b;
    const float phi = wide ? quarter * (b / a) : 2 * quarter - quarter * (a / b);
    return {r * std::cos(phi), r * std::sin(phi)};
}

namespace {

// An area light's point y seen from `point`, standing for `share` of the light's area: the
// incidence A_share cos(theta') / d^2, one-sided (0 where `point` is behind the light).
std::optional<Incidence> fromAreaPoint(const Light& light, Point3 point, Point3 y, float share) {
    const Vector3 offset = y - point;
    const float distance = glm::length(offset);
    if (!(distance > 0))
        return std::nullopt;
    const Vector3 toLight = offset / distance;
    const float cosAtLight = std::max(0.0f, -glm::dot(light.direction, toLight));
    const float falloff = share * cosAtLight / (distance * distance);
    if (!std::isfinite(falloff)) // a point within a hair of the light
        return std::nullopt;
    return Incidence{toLight, distance, falloff, y};
}

// Point `sample` of `count` in the unit square: the rank-1 lattice ((s + 1/2) / n, s phi) mod 1
// (phi the golden ratio's fraction), shifted by `shift` mod 1 (Cranley & Patterson 1976): each
// point is uniform over the square, and together they cover it evenly.
glm::vec2 latticePoint(int sample, int count, glm::vec2 shift) {
    const double x = (double(sample) + 0.5) / double(count) + double(shift.x);
    const double y = double(sample) * 0.6180339887498949 + double(shift.y);
    return {float(x - std::floor(x)), float(y - std::floor(y))};
}

} // namespace

std::optional<Incidence> incidence(const Light& light, Point3 point) {
    switch (light.type) {
    case LightType::Ambient: return std::nullopt;
    case LightType::Area: return fromAreaPoint(light, point, light.position, light.area());
    default: break;
    }
    const IncidenceOf<float> in = incidenceOf(light, Vec3<float>(point));
    if (in.distance == 0)
        return std::nullopt;
    const bool directional = light.type == LightType::Directional; // no source: d infinite
    return Incidence{toGlm(in.toLight), in.distance, in.falloff,
                     directional ? Point3(0) : light.position};
}

Point3 areaLightPoint(const Light& light, int sample, std::uint32_t seed) {
    const std::uint32_t a = hashMix(seed), b = hashMix(a ^ 0x27d4eb2fu);
    const glm::vec2 s = latticePoint(sample, light.samples, {unitFloat(a), unitFloat(b)});
    if (light.shape == AreaShape::Rectangle)
        return light.position + (s.x - 0.5f) * light.u + (s.y - 0.5f) * light.v;
    Vector3 t, bitangent;
    orthonormalFrame(light.direction, t, bitangent);
    const glm::vec2 d = light.radius * concentricDisc(s);
    return light.position + d.x * t + d.y * bitangent;
}

std::optional<Incidence> incidence(const Light& light, Point3 point, int sample,
                                   std::uint32_t seed) {
    if (light.type != LightType::Area)
        return incidence(light, point);
    return fromAreaPoint(light, point, areaLightPoint(light, sample, seed),
                         light.area() / float(light.samples));
}

Colour illuminate(const SurfacePoint& point, const Material& material, SpecularModel model,
                  const std::vector<Light>& lights, Point3 viewer, const LightVisibility* shadows) {
    BeautySink sink;
    illuminateInto(sink, point, material, model, lights, viewer, shadows);
    return sink.intensity;
}

} // namespace illum
