#include "shade/lighting.h"

#include <glm/gtc/constants.hpp>

namespace illum {

float spotFactor(const Light& spot, Vector3 fromLight) {
    float cosAlpha = glm::dot(spot.direction, fromLight);
    float cosCutoff = std::cos(glm::radians(spot.angle));
    if (cosAlpha < cosCutoff)
        return 0;
    float edge = 1;
    if (spot.penumbra > 0) {
        float cosInner = std::cos(glm::radians(spot.angle - spot.penumbra));
        float x = std::clamp((cosAlpha - cosCutoff) / (cosInner - cosCutoff), 0.0f, 1.0f);
        edge = x * x * (3 - 2 * x);
    }
    return spot.exponent > 0 ? edge * std::pow(cosAlpha, spot.exponent) : edge;
}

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
            intensity += material.ka * light.colour * material.colour;
    return intensity;
}

std::optional<Vector3> refract(Vector3 d, Normal3 n, float eta) {
    const float cosIn = -glm::dot(n, d);
    const float k = 1 - eta * eta * (1 - cosIn * cosIn);
    if (k < 0)
        return std::nullopt;
    return eta * d + (eta * cosIn - std::sqrt(k)) * n;
}

std::optional<Incidence> incidence(const Light& light, Point3 point) {
    switch (light.type) {
    case LightType::Ambient: return std::nullopt;
    case LightType::Directional:
        return Incidence{-light.direction, std::numeric_limits<float>::infinity(), 1};
    default: break;
    }
    const Vector3 offset = light.position - point;
    const float distance = glm::length(offset);
    if (distance == 0)
        return std::nullopt;
    Incidence in{offset / distance, distance, attenuation(light.attenuation, distance)};
    if (light.type == LightType::Spot)
        in.falloff *= spotFactor(light, -in.toLight);
    return in;
}

Colour illuminate(const SurfacePoint& point, const Material& material, SpecularModel model,
                  const std::vector<Light>& lights, Point3 viewer, const LightVisibility* shadows) {
    Colour intensity = emissiveAndAmbient(material, lights);
    if (!point.frontFacing)
        return intensity;
    const Vector3 toViewer = glm::normalize(viewer - point.position);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const std::optional<Incidence> in = incidence(lights[i], point.position);
        if (!in)
            continue;
        float factor = in->falloff;
        float diffuse = lambert(point.normal, in->toLight);
        if (diffuse == 0 && material.translucency != Colour(0) && factor != 0) {
            // A light behind a thin surface: what passes through, diffusely. Shadows are asked
            // from the side the light is on.
            const float through = lambert(-point.normal, in->toLight);
            const SurfacePoint behind{point.position, -point.normal, true};
            if (through > 0 && shadows)
                factor *= shadows->visible(i, behind, *in);
            intensity += factor * through * lights[i].colour * material.translucency;
            continue;
        }
        if (factor == 0 || diffuse == 0)
            continue;
        if (shadows && (factor *= shadows->visible(i, point, *in)) == 0) // only where it matters
            continue;
        Colour term = material.kd * diffuse * material.colour;
        if (material.ks != Colour(0))
            term += material.ks *
                    specularFactor(model, point.normal, in->toLight, toViewer, material.shininess);
        intensity += factor * lights[i].colour * term;
    }
    return intensity;
}

} // namespace illum
