// The lighting equation's terms kept apart: what the per-term images (--passes) show.
// In: illuminateInto()'s pieces, through the TermSink. Out: emissive, ambient, each light's
// diffuse, specular and visibility, and the secondary rays' reflection and refraction.
#pragma once

#include <cstddef>
#include <vector>

#include "shade/lighting.h"

namespace illum {

/// One light's terms at a point.
struct LightTerms {
    Colour diffuse{0};    // f_att spot S Ip kd max(0, N.L) Od (and k_tl's light through)
    Colour specular{0};   // f_att spot S Ip ks spec
    Colour visibility{1}; // S, the mean of the shadow query's answers (1 where none was asked)
};

/// The equation's terms at a point, apart; sum() is the colour the equation gives there.
struct Terms {
    Colour emissive{0}, ambient{0};
    Colour reflection{0}, refraction{0}; // Whitted: k_r I(reflected), k_t I(refracted) + k_tl ...
    std::vector<LightTerms> lights;      // per scene light (an ambient light's stay 0)

    Terms() = default;
    explicit Terms(std::size_t lightCount) : lights(lightCount) {}
    Colour sum() const;
    /// Every term that is light times `factor` (S, a fraction, is left alone).
    void scaleLight(Colour factor);
    Terms& operator+=(const Terms& other);
};
Terms operator*(float weight, const Terms& terms);
Terms operator+(Terms a, const Terms& b);

/// The sink of illuminateInto() that keeps the terms apart, into `terms` (sized to the lights).
class TermSink {
public:
    struct Share {
        Colour diffuse{0}, specular{0}, seen{0}; // seen: the sum of `asked` answers of S
        int asked = 0;
    };
    explicit TermSink(Terms& terms) : m_terms(terms) {}
    void emission(Colour ke) { m_terms.emissive = ke; }
    void ambient(Colour term) { m_terms.ambient += term; }
    void light(std::size_t i, const Share& share) {
        LightTerms& l = m_terms.lights[i];
        l.diffuse += share.diffuse;
        l.specular += share.specular;
        if (share.asked > 0)
            l.visibility = share.seen / float(share.asked);
    }
    static Share none(const LightSample&) { return {}; }
    static Share shadowed(const LightSample& s) { return {Colour(0), Colour(0), s.visibility, 1}; }
    static Share lit(const LightSample& s, Colour weight, Colour diffuse, const Colour* specular) {
        return {weight * diffuse, specular ? weight * *specular : Colour(0),
                s.asked ? s.visibility : Colour(0), s.asked ? 1 : 0};
    }
    static void add(Share& into, const Share& share) {
        into.diffuse += share.diffuse;
        into.specular += share.specular;
        into.seen += share.seen;
        into.asked += share.asked;
    }
    static bool any(const Share& share) {
        return share.diffuse != Colour(0) || share.specular != Colour(0);
    }
    static void shade(Share& share, Colour visibility) {
        share.diffuse *= visibility;
        share.specular *= visibility;
        share.seen = visibility;
        share.asked = 1;
    }
    static Share sum(Share front, const Share& behind) {
        add(front, behind);
        return front;
    }

private:
    Terms& m_terms;
};

/// The terms of a flat or Gouraud texel under OpenGL's modulate with separate specular: every
/// term but the specular times `modulate` (the colour and kd maps' product), the specular times
/// the ks map's value.
void modulateTerms(Terms& terms, Colour modulate, Colour specularMap);

} // namespace illum
