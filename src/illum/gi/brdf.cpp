#include "gi/brdf.h"

#include <algorithm>

#include <glm/gtc/constants.hpp>

#include "core/colour.h"
#include "gi/sampling.h"
#include "shade/lighting.h"

namespace illum {

namespace {

constexpr float kInvPi = 1 / glm::pi<float>();

} // namespace

Bsdf makeBsdf(const Material& material, Normal3 shading, Normal3 geometric, Vector3 d,
              bool frontFacing) {
    Bsdf b;
    const float side = frontFacing ? 1.0f : -1.0f;
    b.normal = side * shading;
    b.geometric = side * geometric;
    const float n1 = frontFacing ? 1 : material.ior, n2 = frontFacing ? material.ior : 1;
    b.albedo[int(Lobe::Diffuse)] = material.kd * material.colour;
    b.albedo[int(Lobe::Glossy)] = material.ks;
    b.albedo[int(Lobe::Translucent)] = material.translucency;
    if (material.reflectivity != Colour(0) || material.transparency != Colour(0) ||
        material.fresnel) {
        const Interface interface = interfaceAt(material, d, b.normal, n1, n2);
        b.albedo[int(Lobe::Mirror)] = interface.reflected;
        if (interface.refracted) {
            b.albedo[int(Lobe::Glass)] = interface.transmitted;
            b.refracted = glm::normalize(*interface.refracted);
        }
    }
    Colour total(0);
    for (const Colour& a : b.albedo)
        total += a;
    if (const float most = largestChannel(total); most > 1)
        for (Colour& a : b.albedo)
            a /= most;
    float sum = 0;
    for (int i = 0; i < kLobes; ++i)
        sum += b.choice[i] = meanChannel(b.albedo[i]);
    for (float& c : b.choice)
        c = sum > 0 ? c / sum : 0;
    b.exponent = material.shininess;
    b.gloss = material.gloss;
    b.radianceScale = (n1 / n2) * (n1 / n2);
    return b;
}

bool makesEnergy(const Material& material) {
    Colour kr = material.reflectivity;
    if (material.fresnel) {
        const float r0 = (material.ior - 1) / (material.ior + 1);
        kr = Colour(r0 * r0);
    }
    const Colour kt = material.fresnel ? material.transparency * (1 - kr.r) : material.transparency;
    return largestChannel(material.kd * material.colour + material.ks + material.translucency + kr +
                          kt) > 1 + 1e-6f;
}

Colour evaluate(const Bsdf& b, Vector3 wo, Vector3 wi) {
    const float cosI = glm::dot(b.normal, wi);
    if (glm::dot(b.geometric, wi) > 0) {
        if (cosI <= 0)
            return Colour(0);
        Colour f = b.albedo[int(Lobe::Diffuse)] * kInvPi;
        if (b.choice[int(Lobe::Glossy)] > 0) {
            const float cosAlpha = glm::dot(reflect(b.normal, wo), wi);
            if (cosAlpha > 0)
                f += b.albedo[int(Lobe::Glossy)] * ((b.exponent + 2) * 0.5f * kInvPi) *
                     std::pow(cosAlpha, b.exponent);
        }
        return f;
    }
    return cosI < 0 ? b.albedo[int(Lobe::Translucent)] * kInvPi : Colour(0);
}

float density(const Bsdf& b, Vector3 wo, Vector3 wi) {
    // Each lobe's density as sample() draws it, whichever side of the surface wi lies on: the
    // Phong lobe about the mirror direction reaches below a grazing surface, and the cosine lobes
    // about the shading normal below the geometric one.
    const float cosI = glm::dot(b.normal, wi);
    float p = cosI > 0 ? b.choice[int(Lobe::Diffuse)] * cosI * kInvPi
                       : b.choice[int(Lobe::Translucent)] * -cosI * kInvPi;
    if (b.choice[int(Lobe::Glossy)] > 0)
        p += b.choice[int(Lobe::Glossy)] *
             phongLobeDensity(glm::dot(reflect(b.normal, wo), wi), b.exponent);
    return p;
}

std::optional<BsdfSample> sample(const Bsdf& b, Vector3 wo, float pick, glm::vec2 u) {
    int lobe = 0;
    float below = 0;
    for (; lobe < kLobes - 1; ++lobe) {
        if (pick < below + b.choice[lobe] && b.choice[lobe] > 0)
            break;
        below += b.choice[lobe];
    }
    if (!(b.choice[lobe] > 0))
        return std::nullopt; // black, or rounding left `pick` past the last lobe with a share
    BsdfSample s;
    switch (Lobe(lobe)) {
    case Lobe::Diffuse: s.wi = aroundAxis(b.normal, cosineHemisphere(u)); break;
    case Lobe::Glossy: s.wi = aroundAxis(reflect(b.normal, wo), phongLobe(u, b.exponent)); break;
    case Lobe::Translucent: s.wi = aroundAxis(-b.normal, cosineHemisphere(u)); break;
    case Lobe::Mirror: {
        const Vector3 r = reflect(b.normal, wo);
        s.wi = b.gloss > 0 ? inCone(r, b.gloss, 0, 1, u) : r;
        if (glm::dot(s.wi, b.geometric) <= 0) // the cone reaches below: keep the mirror ray
            s.wi = r;
        if (glm::dot(s.wi, b.geometric) <= 0)
            return std::nullopt;
        s.weight = b.albedo[lobe] / b.choice[lobe];
        s.delta = true;
        return s;
    }
    case Lobe::Glass:
        s.wi = *b.refracted;
        if (glm::dot(s.wi, b.geometric) >= 0)
            return std::nullopt;
        s.weight = b.albedo[lobe] * (b.radianceScale / b.choice[lobe]);
        s.delta = true;
        s.transmitted = true;
        return s;
    }
    // A smooth lobe: the weight is of all the smooth lobes together, so that each direction has
    // one density however it was drawn (the one-sample model over lobes, Veach 1997).
    s.pdf = density(b, wo, s.wi);
    const Colour f = evaluate(b, wo, s.wi);
    if (!(s.pdf > 0) || f == Colour(0))
        return std::nullopt; // below the surface where nothing transmits, or no density
    s.weight = f * (std::abs(glm::dot(b.normal, s.wi)) / s.pdf);
    s.transmitted = glm::dot(s.wi, b.geometric) < 0;
    return s;
}

} // namespace illum
