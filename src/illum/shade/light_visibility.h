// The one question shadows answer: how much of light i reaches a surface point.
// In: a light's index, the point, and how the light arrives there. Out: per channel, 1 where lit,
// 0 in shadow, between at a filtered edge or behind coloured glass.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/types.h"

namespace illum {

/// A point to be shaded; `normal` is unit length and faces out of the surface.
struct SurfacePoint {
    Point3 position;
    Normal3 normal;
    bool frontFacing = true; // the viewer is on the side the winding calls outside
    // Seeds the points taken on an area light: a hash of (pixel, sample), a vertex's or a
    // triangle's index, never the thread, so the same bytes come out on any thread count.
    std::uint32_t seed = 0;
    float offset = 0; // how far off the surface a ray leaving it starts (ray/ray_offset.h)
};

/// The same point seen from behind its surface: where a translucent surface is lit through.
inline SurfacePoint seenFromBehind(SurfacePoint point) {
    point.normal = -point.normal;
    point.frontFacing = true;
    return point;
}

/// How one light (not ambient), or one point on an area light, arrives at a point; see
/// incidence() in shade/lighting.h.
struct Incidence {
    Vector3 toLight;     // unit, from the point toward the light
    float distance;      // to the light; infinite for a directional light
    float falloff;       // f_att times the spot factor (1 for a directional light); for a
                         // point on an area light A cos(theta') / (n d^2)
    Point3 source{0.0f}; // where the light leaves from (not for a directional light)
};

/// Shadow maps and shadow rays answer this, so shading does not know which is in use; shadow/
/// makes them and the visibility algorithm hands one to the shader.
class LightVisibility {
public:
    virtual ~LightVisibility() = default;
    /// The light's transmittance to the point, per channel: a shadow map's share of passing
    /// texels (grey), or the product of the k_t of the transparent surfaces a shadow ray passes.
    virtual Colour visible(std::size_t light, const SurfacePoint& point,
                           const Incidence& incidence) const = 0;
    /// Whether visible() answers for the whole of area light i, asked once with the incidence
    /// from its centre (shadow maps: percentage-closer soft shadows), rather than once for each
    /// point taken on it (shadow rays: one ray to each).
    virtual bool wholeLight(std::size_t /*light*/) const { return false; }
};

} // namespace illum
