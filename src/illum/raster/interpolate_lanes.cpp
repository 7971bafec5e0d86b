// Compiled once per instruction set (cmake/isa.cmake): ILLUM_ISA_NAMESPACE is its namespace.
#include "raster/interpolate_lanes.h"

#include <experimental/simd>

namespace illum::ILLUM_ISA_NAMESPACE {

namespace {
namespace stdx = std::experimental;
// Four doubles: one AVX2 register, two SSE2 ones. (Interpolator::atOf instantiated over it is
// this set's own: the type's name carries the set.)
using Doubles = stdx::simd<double, stdx::simd_abi::deduce_t<double, 4>>;
using Floats = stdx::rebind_simd_t<float, Doubles>;
} // namespace

void interpolateInLanes(const Interpolator& interpolator, const double* edges, int stride,
                        int first, int end, float* bary, float* w) {
    for (int j = first / 4 * 4; j < end; j += 4) {
        auto load = [&](int k) { return Doubles(edges + k * stride + j, stdx::element_aligned); };
        Doubles b[3], depth;
        interpolator.atOf(load(0), load(1), load(2), b, depth);
        for (int c = 0; c < 3; ++c)
            stdx::static_simd_cast<Floats>(b[c]).copy_to(bary + c * stride + j,
                                                         stdx::element_aligned);
        stdx::static_simd_cast<Floats>(depth).copy_to(w + j, stdx::element_aligned);
    }
}

} // namespace illum::ILLUM_ISA_NAMESPACE
