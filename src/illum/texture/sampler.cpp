#include "texture/sampler.h"

#include <algorithm>
#include <cmath>

namespace illum {

namespace {

// An integer texel index wrapped into [0, n).
int wrapIndex(long long i, int n, TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::Clamp: return int(std::clamp<long long>(i, 0, n - 1));
    case TextureWrap::Mirror: {
        const long long period = 2 * (long long)n;
        long long m = ((i % period) + period) % period;
        return int(m < n ? m : period - 1 - m);
    }
    default: return int(((i % n) + n) % n);
    }
}

// A coordinate brought near [0, 1] first where the wrap repeats, so that a large u keeps its
// fraction's precision and the texel index fits an integer; a clamped one is clamped just
// outside [0, 1]. Not finite: 0.
float reduce(float u, TextureWrap wrap) {
    if (!std::isfinite(u))
        return 0;
    switch (wrap) {
    case TextureWrap::Clamp: return std::clamp(u, -1.0f, 2.0f);
    case TextureWrap::Mirror: return u - 2 * std::floor(u / 2);
    default: return u - std::floor(u);
    }
}

glm::vec4 trilinear(const Texture& texture, TextureWraps wrap, TexCoord uv, float lambda) {
    const float top = float(texture.levels() - 1);
    lambda = std::clamp(lambda, 0.0f, top);
    const int fine = int(lambda);
    const float f = lambda - float(fine);
    const glm::vec4 a = bilinear(texture.level(fine), wrap, uv);
    return f > 0 ? glm::mix(a, bilinear(texture.level(fine + 1), wrap, uv), f) : a;
}

// The mean of `count` trilinear lookups at level lambda, evenly spaced along `axis` (end to end,
// in texture coordinates) about uv.
glm::vec4 probeLine(const Texture& texture, TextureWraps wrap, TexCoord uv, glm::vec2 axis,
                    int count, float lambda) {
    glm::vec4 sum(0);
    for (int i = 0; i < count; ++i) {
        const float offset = (float(i) + 0.5f) / float(count) - 0.5f;
        sum += trilinear(texture, wrap, uv + offset * axis, lambda);
    }
    return sum / float(count);
}

} // namespace

glm::vec4 nearest(const TextureLevel& level, TextureWraps wrap, TexCoord uv) {
    const float u = reduce(uv.x, wrap.u), v = reduce(uv.y, wrap.v);
    const auto x = (long long)std::floor(u * float(level.width));
    const auto y = (long long)std::floor((1 - v) * float(level.height));
    return level.at(wrapIndex(x, level.width, wrap.u), wrapIndex(y, level.height, wrap.v));
}

glm::vec4 bilinear(const TextureLevel& level, TextureWraps wrap, TexCoord uv) {
    const float s = reduce(uv.x, wrap.u) * float(level.width) - 0.5f;
    const float t = (1 - reduce(uv.y, wrap.v)) * float(level.height) - 0.5f;
    const float x0 = std::floor(s), y0 = std::floor(t);
    const float fx = s - x0, fy = t - y0;
    const int xa = wrapIndex((long long)x0, level.width, wrap.u);
    const int xb = wrapIndex((long long)x0 + 1, level.width, wrap.u);
    const int ya = wrapIndex((long long)y0, level.height, wrap.v);
    const int yb = wrapIndex((long long)y0 + 1, level.height, wrap.v);
    const glm::vec4 top = glm::mix(level.at(xa, ya), level.at(xb, ya), fx);
    const glm::vec4 bottom = glm::mix(level.at(xa, yb), level.at(xb, yb), fx);
    return glm::mix(top, bottom, fy);
}

float mipLevel(const Texture& texture, UvFootprint footprint) {
    const glm::vec2 size(float(texture.width()), float(texture.height()));
    const float rho = std::max(glm::length(footprint.dx * size), glm::length(footprint.dy * size));
    return rho > 0 && std::isfinite(rho) ? std::log2(rho) : 0.0f;
}

glm::vec4 sampleTexture(const Texture& texture, TextureSampling sampling, TexCoord uv,
                        UvFootprint footprint) {
    switch (sampling.filter) {
    case TextureFilter::Nearest: return nearest(texture.level(0), sampling.wrap, uv);
    case TextureFilter::Bilinear: return bilinear(texture.level(0), sampling.wrap, uv);
    case TextureFilter::Trilinear:
        return trilinear(texture, sampling.wrap, uv, mipLevel(texture, footprint));
    case TextureFilter::Anisotropic: break;
    }
    // Probes along the footprint's major axis, each a trilinear lookup at the level of the minor
    // one, r = major / minor of them (at most kMaxAnisotropy; beyond, the level rises to cover
    // the axis). A fractional r blends the lines of floor(r) and floor(r) + 1 probes, so the
    // result is continuous in the footprint and algorithms whose footprints differ by float noise
    // agree.
    const FootprintEllipse e = footprintEllipse(texture, footprint);
    if (!(e.major > 0) || !std::isfinite(e.major))
        return trilinear(texture, sampling.wrap, uv, 0);
    const float ratio = std::clamp(e.major / std::max(e.minor, 1e-6f), 1.0f, float(kMaxAnisotropy));
    const float lambda = std::log2(e.major / ratio);
    const int count = int(ratio);
    const float fraction = ratio - float(count);
    const glm::vec4 line = probeLine(texture, sampling.wrap, uv, e.majorAxis, count, lambda);
    return fraction > 0
               ? glm::mix(line,
                          probeLine(texture, sampling.wrap, uv, e.majorAxis, count + 1, lambda),
                          fraction)
               : line;
}

FootprintEllipse footprintEllipse(const Texture& texture, UvFootprint footprint) {
    const glm::vec2 size(float(texture.width()), float(texture.height()));
    const glm::vec2 dx = footprint.dx * size, dy = footprint.dy * size; // in texels
    const float a = dx.x * dx.x + dy.x * dy.x, b = dx.x * dx.y + dy.x * dy.y,
                c = dx.y * dx.y + dy.y * dy.y;
    const float mean = (a + c) / 2, spread = std::hypot((a - c) / 2, b);
    const float larger = mean + spread, smaller = std::max(0.0f, mean - spread);
    // The larger eigenvalue's eigenvector of [[a, b], [b, c]], from whichever row is the steadier.
    glm::vec2 direction = a >= c ? glm::vec2(larger - c, b) : glm::vec2(b, larger - a);
    const float length = glm::length(direction);
    direction = length > 0 ? direction / length : glm::vec2(a >= c ? 1 : 0, a >= c ? 0 : 1);
    const float major = std::sqrt(larger);
    return {major * direction / size, major, std::sqrt(smaller)};
}

} // namespace illum
