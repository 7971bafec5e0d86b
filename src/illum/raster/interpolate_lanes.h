// Interpolator::at() for a batch of samples of one triangle, four doubles a register: compiled
// once per instruction set (core/isa.h), so that under AVX2 a register holds four lanes, not two.
// In: a triangle's interpolator and the samples' edge functions. Out: their barycentrics and
// depths, each lane the bits at() gives it.
#pragma once

#include "core/isa.h"
#include "raster/setup.h"

namespace illum {

/// For lanes [first, end) of a batch `stride` lanes wide (a multiple of 4, end <= stride), from
/// edge k of lane i at edges[k * stride + i]: barycentric c at bary[c * stride + i] and the depth
/// w at w[i], Interpolator::atOf's arithmetic in double rounded to float (at()'s bits). Lanes
/// outside [first, end) keep what they hold (those of the same groups of four are computed, from
/// what `edges` holds there, and written back as they were).
using InterpolateInLanes = void (*)(const Interpolator& interpolator, const double* edges,
                                    int stride, int first, int end, float* bary, float* w);

namespace baseline {
void interpolateInLanes(const Interpolator& interpolator, const double* edges, int stride,
                        int first, int end, float* bary, float* w);
}
namespace avx2 {
void interpolateInLanes(const Interpolator& interpolator, const double* edges, int stride,
                        int first, int end, float* bary, float* w);
}

/// The variant for `isa` (the baseline where this CPU does not run it).
inline InterpolateInLanes interpolateInLanesFor(Isa isa) {
    return isa == Isa::Avx2 && cpuRuns(Isa::Avx2) ? avx2::interpolateInLanes
                                                  : baseline::interpolateInLanes;
}

} // namespace illum
