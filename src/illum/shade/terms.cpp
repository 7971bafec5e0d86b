#include "shade/terms.h"

namespace illum {

Colour Terms::sum() const {
    Colour total = emissive + ambient;
    for (const LightTerms& light : lights)
        total += light.diffuse + light.specular;
    return total + reflection + refraction;
}

void Terms::scaleLight(Colour factor) {
    emissive *= factor;
    ambient *= factor;
    reflection *= factor;
    refraction *= factor;
    for (LightTerms& light : lights) {
        light.diffuse *= factor;
        light.specular *= factor;
    }
}

Terms& Terms::operator+=(const Terms& other) {
    emissive += other.emissive;
    ambient += other.ambient;
    reflection += other.reflection;
    refraction += other.refraction;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        lights[i].diffuse += other.lights[i].diffuse;
        lights[i].specular += other.lights[i].specular;
        lights[i].visibility += other.lights[i].visibility;
    }
    return *this;
}

Terms operator*(float weight, const Terms& terms) {
    Terms out = terms;
    out.emissive *= weight;
    out.ambient *= weight;
    out.reflection *= weight;
    out.refraction *= weight;
    for (LightTerms& light : out.lights) {
        light.diffuse *= weight;
        light.specular *= weight;
        light.visibility *= weight;
    }
    return out;
}

Terms operator+(Terms a, const Terms& b) {
    return a += b;
}

void modulateTerms(Terms& terms, Colour modulate, Colour specularMap) {
    terms.emissive *= modulate;
    terms.ambient *= modulate;
    for (LightTerms& light : terms.lights) {
        light.diffuse *= modulate;
        light.specular *= specularMap;
    }
}

} // namespace illum
