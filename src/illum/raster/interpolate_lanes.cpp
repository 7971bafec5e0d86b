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
        // The lanes of [first, end) take the new values, the others keep theirs (a group the
        // run's ends cut), all written back whole.
        const Floats lane([](int i) { return float(i); });
        const auto inRun = lane >= float(first - j) && lane < float(end - j);
        auto write = [&](const Doubles& value, float* into) {
            Floats v(into, stdx::element_aligned);
            stdx::where(inRun, v) = stdx::static_simd_cast<Floats>(value);
            v.copy_to(into, stdx::element_aligned);
        };
        for (int c = 0; c < 3; ++c)
            write(b[c], bary + c * stride + j);
        write(depth, w + j);
    }
}

} // namespace illum::ILLUM_ISA_NAMESPACE
