// Percentage-closer soft shadows (Fernando 2005) from an area light's one depth map, drawn from
// the light's centre along its normal: a blocker search over the part of the map the receiver's
// rays to the light cross, the blockers' mean depth d_b, the penumbra's width
// w_p = w (d_r - d_b) / d_b by similar triangles, and percentage-closer filtering over a kernel
// that is the light's own shape scaled to that width.
// In: the map, its light, a receiver point (moved off its surface) and its normal. Out: the
// share of the light it sees, 0 to 1.
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.h"
#include "scene/light.h"

namespace illum {

struct DepthMap;

class SoftShadowMap {
public:
    /// For `light`'s map; builds a pyramid of the map's nearest surfaces.
    SoftShadowMap(const DepthMap& map, const Light& light);

    /// The share of the light `moved` (a receiver point, already moved off its surface by the
    /// bias and normal offset) sees, with `normal` its surface's: 1 where no blocker is found,
    /// else the share of the kernel's taps that pass. The taps are the light's `samples` points,
    /// as area-light sampling takes them, shifted by a hash of `seed`.
    float visible(const DepthMap& map, Point3 moved, Normal3 normal, std::uint32_t seed) const;

    /// The heap bytes of the pyramid for a map `resolution` texels a side (about a third of it).
    static std::uint64_t pyramidBytes(int resolution);

private:
    static constexpr int kNarrowings = 4; // steps of narrowing the blocker search's region
    static constexpr int kLeastTaps = 64; // taps of the filter, at least
    static constexpr int kSearchTaps = 4; // the blocker search's taps, per tap of the filter

    // Whether `y` (in the map's x and y, relative to the light's centre) lies on the light.
    bool onLight(glm::vec2 y) const;
    // The largest depth key (the nearest surface) of the map's texels in [lo, hi], or of a few
    // more: the pyramid's blocks that cover them.
    float nearestIn(const DepthMap& map, glm::ivec2 lo, glm::ivec2 hi) const;

    Light m_light;  // the light, its `samples` the filter's taps: its own, at least kLeastTaps
    Light m_search; // the same, its `samples` the blocker search's taps
    Matrix4 m_view; // the map's camera from world
    glm::mat3 m_rotation; // its rotation
    glm::vec2 m_u, m_v;   // the rectangle's edges across the map
    glm::vec2 m_extent;   // the light's half-size across the map, along its x and y
    std::vector<std::vector<float>> m_nearest; // levels 1, 2, ...: the largest key of 2^l blocks
};

} // namespace illum
