// What the tile loop hands a shader at once: up to kLanes camera samples of one mesh, side by
// side, so that the shader may light them in SIMD lanes (shade/lanes.h).
// In: visible samples' triangles, edge functions and facing. Out: the record, its barycentrics and
// depths interpolated kLanes at a time.
#pragma once

#include <algorithm>
#include <cstdint>
#include <experimental/simd>

#include "core/types.h"
#include "raster/interpolate_lanes.h"
#include "raster/setup.h"

namespace illum {

/// Samples gathered for the shader at once: 8, or the build's SIMD width of floats where that is
/// wider, so that a batch is always whole registers. (This header is the baseline build's only,
/// never a per-ISA variant's, so that is 8: two SSE2 registers.)
inline constexpr int kLanes = std::max(8, int(std::experimental::native_simd<float>::size()));
static_assert(kLanes % 4 == 0, "interpolateInLanes takes groups of four");

/// Up to kLanes camera samples of one mesh, all seen from the eye.
struct SampleLanes {
    int count = 0;
    std::int32_t mesh = 0;
    std::uint32_t triangle[kLanes];
    // [c][i]: lane i's perspective-correct barycentric c, in the scene triangle. Set, so that a
    // lane left unset may be read and written back as it was (interpolateLanes).
    float bary[3][kLanes] = {};
    float zEye[kLanes] = {}; // eye-space depth
    bool frontFacing[kLanes];
};

/// The edge functions of a SampleLanes' samples, edge k of lane i at [k][i], as doubles.
using EdgeLanes = double[3][kLanes];

/// Interpolator::at() for lanes [first, lanes.count) of `lanes`, whose samples are all of the
/// interpolator's triangle, through `inLanes` (raster/interpolate_lanes.h, the variant of an
/// instruction set): each lane's barycentrics and depth the bits at() gives it, the other lanes
/// left as they were.
inline void interpolateLanes(const Interpolator& interpolator, const EdgeLanes& edges, int first,
                             SampleLanes& lanes, InterpolateInLanes inLanes) {
    inLanes(interpolator, &edges[0][0], kLanes, first, lanes.count, &lanes.bary[0][0], lanes.zEye);
}

} // namespace illum
