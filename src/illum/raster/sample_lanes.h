// What the tile loop hands a shader at once: up to kLanes camera samples of one mesh, side by
// side, so that the shader may light them in SIMD lanes (shade/lanes.h).
// In: visible samples' triangles, barycentrics and depths. Out: nothing; a plain record.
#pragma once

#include <algorithm>
#include <cstdint>
#include <experimental/simd>

#include "core/types.h"

namespace illum {

/// Samples gathered for the shader at once: 8, or the build's SIMD width of floats where that is
/// wider, so that a batch is always whole registers. (This header is the baseline build's only,
/// never a per-ISA variant's, so that is 8: two SSE2 registers.)
inline constexpr int kLanes = std::max(8, int(std::experimental::native_simd<float>::size()));

/// Up to kLanes camera samples of one mesh, all seen from the eye.
struct SampleLanes {
    int count = 0;
    std::int32_t mesh = 0;
    std::uint32_t triangle[kLanes];
    glm::vec3 bary[kLanes]; // perspective-correct, in the scene triangle
    float zEye[kLanes];     // eye-space depth
    bool frontFacing[kLanes];
};

} // namespace illum
