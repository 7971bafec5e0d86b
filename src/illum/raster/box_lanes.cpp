// Compiled once per instruction set (cmake/isa.cmake): ILLUM_ISA_NAMESPACE is its namespace.
#include "raster/box_lanes.h"

#include <experimental/simd>

namespace illum::ILLUM_ISA_NAMESPACE {

namespace {

namespace stdx = std::experimental;
using Ints = stdx::native_simd<std::int32_t>;
using Floats = stdx::rebind_simd_t<float, Ints>;
constexpr int kWidth = int(Ints::size());

// Bit i set where lane i of `mask` is (GCC's extension of the simd TS; one movemask), inlined so
// that the variant keeps no copy of std::bitset's functions (core/isa.h).
template <class M> [[gnu::always_inline]] inline unsigned bitsOf(const M& mask) {
    return unsigned(mask.__to_bitset().to_ulong());
}

// One group's samples, kWidth pixels `step` samples apart from `at`, of which `valid` lie in the
// tile's memory: the depths and triangles of those (0 past them).
struct GroupSamples {
    Floats depth;
    Ints triangle;
};
GroupSamples samplesAt(const VisibilitySample* at, int step, int valid) {
    if (valid >= kWidth)
        return {Floats([&](auto k) { return at[int(k) * step].depth; }),
                Ints([&](auto k) { return std::int32_t(at[int(k) * step].triangle); })};
    return {Floats([&](auto k) { return int(k) < valid ? at[int(k) * step].depth : 0.0f; }),
            Ints([&](auto k) {
                return int(k) < valid ? std::int32_t(at[int(k) * step].triangle) : 0;
            })};
}

void cover(const LaneBox& box, RasterCounters& counters) {
    const int n = box.samplesPerPixel;
    const int groups = (box.width - 1) / kWidth + 1;
    const Ints lane([](int i) { return i; });
    Ints across[3], groupStep[3], bias[3];
    Floats weight[3];
    for (int i = 0; i < 3; ++i) {
        across[i] = lane * Ints(box.stepX[i]);
        groupStep[i] = Ints(box.stepX[i] * kWidth);
        bias[i] = Ints(box.bias[i]);
        weight[i] = Floats(box.depthWeight[i]);
    }
    Ints fragments(0), passes(0);
    std::int64_t rowStart[3] = {0, 0, 0}; // the rows' steps so far
    for (int y = 0; y < box.height; ++y) {
        VisibilitySample* row = box.first + std::ptrdiff_t(y) * box.rowStride;
        for (int s = 0; s < n; ++s) {
            Ints e[3];
            for (int i = 0; i < 3; ++i)
                e[i] = Ints(std::int32_t(box.start[s * 3 + i] + rowStart[i])) + across[i];
            for (int g = 0;; ++g) {
                const auto inside = ((e[0] | e[1] | e[2]) >= 0) && (lane < box.width - g * kWidth);
                if (stdx::any_of(inside)) {
                    const Floats depth =
                        stdx::static_simd_cast<Floats>(e[0] + bias[0]) * weight[0] +
                        stdx::static_simd_cast<Floats>(e[1] + bias[1]) * weight[1] +
                        stdx::static_simd_cast<Floats>(e[2] + bias[2]) * weight[2];
                    VisibilitySample* at = row + std::ptrdiff_t(g) * kWidth * n + s;
                    const int valid = box.room - g * kWidth;
                    GroupSamples group = samplesAt(at, n, valid);
                    auto pass = stdx::__proposed::static_simd_cast<Floats>(inside);
                    if (!box.always)
                        pass = pass && depth > group.depth;
                    const auto passing = stdx::__proposed::static_simd_cast<Ints>(pass);
                    stdx::where(inside, fragments) += 1;
                    stdx::where(passing, passes) += 1;
                    // Each lane the new sample where it passes, else the one it held: written
                    // back whole, without a branch, where the group lies in the tile's memory
                    // (the tile is this thread's alone, so a sample written back unchanged is no
                    // change, wherever it lies); the passing lanes alone elsewhere.
                    stdx::where(pass, group.depth) = depth;
                    stdx::where(passing, group.triangle) = Ints(std::int32_t(box.id));
                    float depths[kWidth];
                    std::int32_t triangles[kWidth];
                    group.depth.copy_to(depths, stdx::element_aligned);
                    group.triangle.copy_to(triangles, stdx::element_aligned);
                    if (valid >= kWidth) {
                        for (int k = 0; k < kWidth; ++k)
                            at[k * n] = {depths[k], std::uint32_t(triangles[k])};
                    } else {
                        for (unsigned bits = bitsOf(pass); bits != 0; bits &= bits - 1) {
                            const int k = __builtin_ctz(bits);
                            at[k * n] = {depths[k], box.id};
                        }
                    }
                }
                if (g + 1 == groups)
                    break; // (a step more might leave 32 bits)
                for (int i = 0; i < 3; ++i)
                    e[i] += groupStep[i];
            }
        }
        for (int i = 0; i < 3; ++i)
            rowStart[i] += box.stepY[i];
    }
    counters.fragments += stdx::reduce(fragments);
    counters.depthTestPasses += stdx::reduce(passes);
}

} // namespace

const BoxLanes kBoxLanes = {kWidth, cover};

} // namespace illum::ILLUM_ISA_NAMESPACE
