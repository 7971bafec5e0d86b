#include "shadow/soft_shadow_map.h"

#include <algorithm>
#include <cmath>

#include "core/hash.h"
#include "shade/lighting.h"
#include "shadow/shadow_maps.h"

namespace illum {

namespace {

int halved(int size) {
    return (size + 1) / 2;
}

} // namespace

std::uint64_t SoftShadowMap::pyramidBytes(int resolution) {
    std::uint64_t bytes = 0;
    for (int side = resolution; side > 1;) {
        side = halved(side);
        bytes += std::uint64_t(side) * std::uint64_t(side) * sizeof(float);
    }
    return bytes;
}

SoftShadowMap::SoftShadowMap(const DepthMap& map, const Light& light)
    : m_light(light), m_view(map.cameraFromWorld), m_rotation(map.cameraFromWorld) {
    m_light.samples = std::max(kLeastTaps, light.samples);
    m_search = m_light;
    m_search.samples = kSearchTaps * m_light.samples;
    // The light's shape across the map: u and v (or the disc) lie in the plane the map looks
    // out of, so their camera x and y are all of them.
    m_u = glm::vec2(m_rotation * light.u);
    m_v = glm::vec2(m_rotation * light.v);
    m_extent = light.shape == AreaShape::Disc
                   ? glm::vec2(light.radius)
                   : (glm::abs(m_u) + glm::abs(m_v)) / 2.0f; // a parallelogram's half box
    // The pyramid of nearest surfaces: level l + 1 keeps the largest key of each 2 x 2 block of
    // level l (level 0 is the map itself).
    const std::vector<float>* below = &map.depth;
    for (int side = map.resolution; side > 1;) {
        const int next = halved(side);
        std::vector<float> level(std::size_t(next) * std::size_t(next), 0.0f);
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x) {
                float& k = level[std::size_t(y / 2) * std::size_t(next) + std::size_t(x / 2)];
                k = std::max(k, (*below)[std::size_t(y) * std::size_t(side) + std::size_t(x)]);
            }
        m_nearest.push_back(std::move(level));
        below = &m_nearest.back();
        side = next;
    }
}

bool SoftShadowMap::onLight(glm::vec2 y) const {
    constexpr float kSlack = 1 + 1e-4f; // the lattice's points on the edge are on the light
    if (m_light.shape == AreaShape::Disc)
        return glm::length(y) <= m_light.radius * kSlack;
    // y = a u + b v with |a|, |b| <= 1/2.
    const float det = m_u.x * m_v.y - m_u.y * m_v.x;
    if (det == 0)
        return false;
    const float a = (y.x * m_v.y - y.y * m_v.x) / det, b = (m_u.x * y.y - m_u.y * y.x) / det;
    return std::abs(a) <= 0.5f * kSlack && std::abs(b) <= 0.5f * kSlack;
}

float SoftShadowMap::nearestIn(const DepthMap& map, glm::ivec2 lo, glm::ivec2 hi) const {
    lo = glm::max(lo, glm::ivec2(0));
    hi = glm::min(hi, glm::ivec2(map.resolution - 1));
    if (lo.x > hi.x || lo.y > hi.y)
        return 0;
    // The finest level on which the box spans at most 2 x 2 blocks.
    int level = 0;
    while ((hi.x >> level) - (lo.x >> level) > 1 || (hi.y >> level) - (lo.y >> level) > 1)
        ++level;
    const std::vector<float>& keys = level == 0 ? map.depth : m_nearest[std::size_t(level - 1)];
    int side = map.resolution;
    for (int l = 0; l < level; ++l)
        side = halved(side);
    float nearest = 0;
    for (int y = lo.y >> level; y <= hi.y >> level; ++y)
        for (int x = lo.x >> level; x <= hi.x >> level; ++x)
            nearest = std::max(nearest, keys[std::size_t(y) * std::size_t(side) + std::size_t(x)]);
    return nearest;
}

float SoftShadowMap::visible(const DepthMap& map, Point3 moved, Normal3 normal,
                             std::uint32_t seed) const {
    // The receiver in the light's view: depth d_r along the axis, and where it falls on the map
    // as tangents (x / d, y / d), the map's plane at unit distance.
    const Point3 p(m_view * Point4(moved, 1));
    const float receiver = -p.z;
    if (!(receiver > 0))
        return 1;
    const glm::vec2 centre = glm::vec2(p) / receiver;
    const float tanHalf = map.texelAtUnitDistance * float(map.resolution) / 2;
    const float resolution = float(map.resolution);
    auto texelOf = [&](glm::vec2 t) {
        return glm::ivec2(int(std::floor((t.x / tanHalf * 0.5f + 0.5f) * resolution)),
                          int(std::floor((0.5f - t.y / tanHalf * 0.5f) * resolution)));
    };
    auto keyAt = [&](glm::vec2 t) {
        const glm::ivec2 c = texelOf(t);
        if (c.x < 0 || c.y < 0 || c.x >= map.resolution || c.y >= map.resolution)
            return 0.0f; // nothing was drawn there
        return map.depth[std::size_t(c.y) * std::size_t(map.resolution) + std::size_t(c.x)];
    };
    // The receiver's plane (through the moved point, normal N) where the map's ray through t
    // meets it, as a depth key: nearer than that is in front of the receiver. A plane the ray
    // does not meet in front of the light is infinitely far (key 0).
    const Vector3 n = m_rotation * normal;
    const float np = glm::dot(n, Vector3(p));
    auto receiverKey = [&](glm::vec2 t) {
        if (!(np < 0)) // the plane faces away from the light's centre: take it square to the axis
            return 1 / receiver;
        const float nr = glm::dot(n, Vector3(t, -1));
        return nr < 0 ? nr / np : 0.0f;
    };
    // The light's points across the map, as the lattice of incidence() takes them.
    auto lightPoint = [&](const Light& pattern, int sample, std::uint32_t s) {
        return glm::vec2(m_rotation * (areaLightPoint(pattern, sample, s) - m_light.position));
    };
    // Where rays from the receiver to the light cross depth d, seen from the light's centre: the
    // light's shape scaled by (d_r - d) / (d_r d) about the receiver's own place on the map.
    auto scaleAt = [&](float depth) { return (receiver - depth) / (receiver * depth); };

    // 1. The nearest thing that could block: from the whole map's nearest surface, narrowed
    // while the region the light's rays cross at that depth holds nothing nearer.
    float nearKey = nearestIn(map, {0, 0}, {map.resolution - 1, map.resolution - 1});
    for (int narrowing = 0; narrowing < kNarrowings; ++narrowing) {
        if (!(nearKey * receiver > 1)) // nothing nearer the light than the receiver
            return 1;
        const glm::vec2 reach = m_extent * scaleAt(1 / nearKey);
        const glm::ivec2 a = texelOf(centre - reach), b = texelOf(centre + reach);
        const float key = nearestIn(map, glm::min(a, b), glm::max(a, b));
        if (key >= nearKey)
            break;
        nearKey = key;
    }
    if (!(nearKey * receiver > 1))
        return 1;

    // 2. Blocker search: the light's points, scaled to that depth, each a tap; a tap is a blocker
    // where the map holds a surface in front of the receiver's plane whose place lies on the
    // light's rays at its own depth (on the light once scaled back).
    const float searchScale = scaleAt(1 / nearKey);
    const std::uint32_t searchSeed = hashMix(seed ^ 0xb5297a4du);
    double blockerDepths = 0;
    int blockers = 0;
    for (int tap = 0; tap < m_search.samples; ++tap) {
        const glm::vec2 t = centre + searchScale * lightPoint(m_search, tap, searchSeed);
        const float key = keyAt(t);
        if (!(key > receiverKey(t)) || !(key * receiver > 1))
            continue;
        const float depth = 1 / key;
        if (!onLight((t - centre) / scaleAt(depth)))
            continue;
        blockerDepths += depth;
        ++blockers;
    }
    if (blockers == 0)
        return 1;

    // 3. The penumbra: w_p = w (d_r - d_b) / d_b on the receiver, d_r times the kernel's width on
    // the map; the kernel is the light's shape scaled by (d_r - d_b) / (d_r d_b), at least
    // `filter` texels across. Percentage-closer filtering over it.
    const float blocker = float(blockerDepths / blockers);
    const float widest = 2 * std::max(m_extent.x, m_extent.y);
    const float kernelScale =
        std::max(scaleAt(blocker), float(m_light.shadow.filter) * map.texelAtUnitDistance / widest);
    const std::uint32_t filterSeed = hashMix(seed ^ 0x68e31da4u);
    int lit = 0;
    for (int tap = 0; tap < m_light.samples; ++tap) {
        const glm::vec2 t = centre + kernelScale * lightPoint(m_light, tap, filterSeed);
        lit += !(keyAt(t) > receiverKey(t));
    }
    return float(lit) / float(m_light.samples);
}

} // namespace illum
