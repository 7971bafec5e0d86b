// The path tracer's BSDF (gi/brdf) against what a reflectance must be: it conserves energy (the
// integral of f cos over the sphere is the lobes' albedo, at most 1), it is reciprocal, its
// sampling density integrates to the smooth lobes' share and the samples' weights average to
// the integral of f cos found by quadrature; and the delta lobes weigh as the local model does.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "gi/brdf.h"
#include "gi/rng.h"
#include "gi/sampling.h"
#include "shade/lighting.h"

namespace illum {
namespace {

constexpr float kPi = glm::pi<float>();

// A unit direction at polar angle `theta` from +z, azimuth `phi`.
Vector3 direction(float theta, float phi) {
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// The integral over the whole sphere of g(w), by the midpoint rule in (theta, phi), each cell
// sin(theta) dtheta dphi of solid angle: fine enough near the poles for a lobe of n = 100.
template <class G> double overSphere(G g, int rows = 480, int columns = 480) {
    double sum = 0;
    const double dTheta = kPi / rows, dPhi = 2 * kPi / columns;
    for (int i = 0; i < rows; ++i) {
        const double theta = (i + 0.5) * dTheta;
        double row = 0;
        for (int j = 0; j < columns; ++j)
            row += g(direction(float(theta), float((j + 0.5) * dPhi)));
        sum += row * std::sin(theta);
    }
    return sum * dTheta * dPhi;
}

Material lambertian(float albedo) {
    Material m;
    m.kd = Colour(1);
    m.colour = Colour(albedo);
    return m;
}

Material phong(float kd, float ks, float n) {
    Material m;
    m.kd = Colour(kd);
    m.ks = Colour(ks);
    m.shininess = n;
    return m;
}

const Normal3 kUp(0, 0, 1);

// A BSDF on the plane z = 0 seen by a ray arriving along -wo.
Bsdf bsdfFor(const Material& m, Vector3 wo) {
    return makeBsdf(m, kUp, kUp, -wo, true);
}

TEST(Brdf, LambertReflectsItsAlbedoFromEveryDirection) {
    for (float theta : {0.0f, 0.7f, 1.4f}) {
        const Vector3 wo = direction(theta, 0.3f);
        const Bsdf b = bsdfFor(lambertian(0.8f), wo);
        const double reflected =
            overSphere([&](Vector3 wi) { return evaluate(b, wo, wi).g * std::max(0.0f, wi.z); });
        EXPECT_NEAR(reflected, 0.8, 0.8 * 2e-3) << theta;
    }
}

// The normalised Phong lobe reflects at most ks, and exactly ks where the whole lobe is above
// the surface (looking straight down at a narrow lobe): Lafortune & Willems's normalisation.
TEST(Brdf, NormalisedPhongConservesEnergyAndIsReciprocal) {
    for (float n : {1.0f, 10.0f, 100.0f}) {
        for (float theta : {0.0f, 0.8f, 1.45f}) {
            SCOPED_TRACE(testing::Message() << "n " << n << " theta " << theta);
            const Vector3 wo = direction(theta, 1.1f);
            const Bsdf b = bsdfFor(phong(0, 1, n), wo);
            const double reflected = overSphere(
                [&](Vector3 wi) { return evaluate(b, wo, wi).r * std::max(0.0f, wi.z); });
            EXPECT_LE(reflected, 1.003);
            EXPECT_GT(reflected, 0.1);   // not black
            if (theta == 0 && n >= 10) { // the whole lobe above the surface
                EXPECT_NEAR(reflected, 1, 0.01);
            }
        }
    }
    const PathRng rng(7, 0);
    const Material m = phong(0.3f, 0.6f, 20);
    for (int i = 0; i < 100; ++i) {
        const Vector3 a = direction(1.5f * rng.uniform(i, 0), 6.28f * rng.uniform(i, 1));
        const Vector3 c = direction(1.5f * rng.uniform(i, 2), 6.28f * rng.uniform(i, 3));
        const Colour ab = evaluate(bsdfFor(m, a), a, c), ba = evaluate(bsdfFor(m, c), c, a);
        EXPECT_NEAR(ab.r, ba.r, 1e-5f * std::max(1.0f, ab.r));
    }
}

// The density sample() draws from integrates to 1 over the sphere where no lobe reaches below
// the surface, and the mean of its weights f cos / pdf is the quadrature of f cos: sampling,
// density and f agree.
TEST(Brdf, SamplingDensityIntegratesAndWeightsAverageToTheIntegral) {
    for (const Material& m : {lambertian(0.7f), phong(0.5f, 0.4f, 8)}) {
        const Vector3 wo = direction(0.5f, 0.2f);
        const Bsdf b = bsdfFor(m, wo);
        const double mass = overSphere([&](Vector3 wi) { return density(b, wo, wi); });
        const double reflected =
            overSphere([&](Vector3 wi) { return evaluate(b, wo, wi).r * std::max(0.0f, wi.z); });
        EXPECT_LE(mass, 1.003);
        EXPECT_GT(mass, 0.97);
        double weights = 0;
        constexpr int kSamples = 20000;
        for (int i = 0; i < kSamples; ++i) {
            const PathRng rng(std::uint32_t(i), 1);
            if (const auto s =
                    sample(b, wo, rng.uniform(0, 0), {rng.uniform(0, 1), rng.uniform(0, 2)}))
                weights += s->weight.r;
        }
        EXPECT_NEAR(weights / kSamples, reflected, 0.01);
    }
    EXPECT_NEAR(overSphere([](Vector3 w) { return w.z > 0 ? w.z / kPi : 0.0f; }), 1, 1e-3);
}

// A translucent surface with a wide Phong lobe seen at a grazing angle: the lobe about the
// mirror direction reaches below the surface, where the direction it draws scatters by
// translucency. The density must count the lobe there too, or the weights f cos / pdf of such
// directions come out too large (the surface too bright): it integrates to 1 over the sphere,
// and the weights average to the quadrature of f |cos| over both sides.
TEST(Brdf, GlossyLobeBelowAGrazingTranslucentSurfaceKeepsItsDensity) {
    Material m = phong(0.2f, 0.4f, 2);
    m.translucency = Colour(0.3f);
    const Vector3 wo = direction(1.45f, 0.3f); // 83 degrees from the normal
    const Bsdf b = bsdfFor(m, wo);
    EXPECT_NEAR(overSphere([&](Vector3 wi) { return density(b, wo, wi); }), 1, 0.005);
    const double scattered =
        overSphere([&](Vector3 wi) { return evaluate(b, wo, wi).r * std::abs(wi.z); });
    double weights = 0;
    constexpr int kSamples = 40000;
    for (int i = 0; i < kSamples; ++i) {
        const PathRng rng(std::uint32_t(i), 2);
        if (const auto s = sample(b, wo, rng.uniform(0, 0), {rng.uniform(0, 1), rng.uniform(0, 2)}))
            weights += s->weight.r;
    }
    EXPECT_NEAR(weights / kSamples, scattered, 0.01);
}

TEST(Brdf, CoefficientsOverOneAreScaledToConserveEnergy) {
    const Material bright = phong(0.8f, 0.6f, 10);
    EXPECT_TRUE(makesEnergy(bright));
    EXPECT_FALSE(makesEnergy(phong(0.5f, 0.5f, 10)));
    const Bsdf b = bsdfFor(bright, kUp);
    Colour total(0);
    for (const Colour& a : b.albedo)
        total += a;
    EXPECT_NEAR(total.r, 1, 1e-6f);
    EXPECT_NEAR(b.albedo[int(Lobe::Diffuse)].r / b.albedo[int(Lobe::Glossy)].r, 0.8f / 0.6f, 1e-5f);
}

// Glass with Fresnel: the mirror and refraction lobes take F and k_t (1 - F) of the local
// model's interfaceAt(), and the refracted direction is Snell's.
TEST(Brdf, GlassLobesWeighAsTheLocalModel) {
    Material glass;
    glass.kd = Colour(0);
    glass.transparency = Colour(1);
    glass.ior = 1.5f;
    glass.fresnel = true;
    const Vector3 d = -direction(0.6f, 0);
    const Bsdf b = makeBsdf(glass, kUp, kUp, d, true);
    const Interface local = interfaceAt(glass, d, kUp, 1, 1.5f);
    EXPECT_FLOAT_EQ(b.albedo[int(Lobe::Mirror)].r, local.reflected.r);
    EXPECT_FLOAT_EQ(b.albedo[int(Lobe::Glass)].r, local.transmitted.r);
    EXPECT_FALSE(b.smooth());
    ASSERT_TRUE(b.refracted);
    EXPECT_NEAR(std::sqrt(1 - b.refracted->z * b.refracted->z), std::sin(0.6f) / 1.5f, 1e-5f);
    // Drawn: a delta lobe, weighted by its albedo over its probability, radiance scaled (1/1.5)^2.
    const auto s = sample(b, -d, 0.999f, {0.5f, 0.5f});
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->delta && s->transmitted);
    EXPECT_NEAR(s->weight.r, (local.reflected.r + local.transmitted.r) / 2.25f, 1e-5f);
}

TEST(Sampling, PowerHeuristic) {
    EXPECT_FLOAT_EQ(powerHeuristic(1, 1), 0.5f);
    EXPECT_FLOAT_EQ(powerHeuristic(3, 1), 0.9f);
    EXPECT_FLOAT_EQ(powerHeuristic(0, 1), 0);
    EXPECT_FLOAT_EQ(powerHeuristic(2, 0), 1);
    // Densities whose squares overflow a float still weigh by their ratio.
    EXPECT_FLOAT_EQ(powerHeuristic(1e20f, 1e20f), 0.5f);
    EXPECT_FLOAT_EQ(powerHeuristic(3e20f, 1e20f), 0.9f);
    EXPECT_FLOAT_EQ(powerHeuristic(1, 1e30f), 0);
}

// Every prefix of a pixel's sample positions covers it evenly: of the first 64, each of the
// 4 x 4 strata holds 4 +- 2.
TEST(Sampling, PixelSamplesCoverThePixelEvenly) {
    int strata[16] = {};
    for (std::uint32_t s = 0; s < 64; ++s) {
        const glm::vec2 p = pixelSample(s, {0.3f, 0.8f});
        ASSERT_TRUE(p.x >= 0 && p.x < 1 && p.y >= 0 && p.y < 1);
        ++strata[int(p.y * 4) * 4 + int(p.x * 4)];
    }
    for (int n : strata) {
        EXPECT_GE(n, 2);
        EXPECT_LE(n, 6);
    }
}

} // namespace
} // namespace illum
