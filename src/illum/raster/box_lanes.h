// A triangle's box within a tile, rasterised SIMD lanes of pixels at a time: 32-bit edge
// functions, the depth test and the write in lanes. Compiled once per instruction set
// (core/isa.h): 4 pixels at a time under the SSE2 baseline, 8 under AVX2.
// In: the box's edge values and steps (each fitting 32 bits), the depth's weights. Out: the
// visibility buffer's samples the triangle covers and passes the depth test at.
#pragma once

#include <cstdint>

#include "core/isa.h"
#include "raster/rasterize.h"

namespace illum {

/// A box as the lanes take it: raw numbers, so that a variant calls no inline function that
/// baseline code instantiates too (core/isa.h).
struct LaneBox {
    VisibilitySample* first; // the samples of the box's top-left pixel
    int rowStride;           // samples from one of the tile's rows to the next
    int samplesPerPixel;     // n
    int width, height;       // the box's pixels
    int room;                // pixels from the box's left column to its row's end in the tile
    const std::int64_t*
        start;             // [s * 3 + i]: edge i at sample s of the top-left pixel, less its bias
    std::int64_t stepY[3]; // edge i's step from one row to the next
    std::int32_t stepX[3]; // edge i's step from one pixel to the next
    std::int32_t bias[3];
    float depthWeight[3]; // the depth = sum (e_i + bias_i) weight_i, left to right
    std::uint32_t id;     // what a covered sample records
    bool always;          // DepthTest::Always: every covered sample written
};

/// One instruction set's lanes: how many pixels they take at once (`width`: a box whose edge
/// values, over its width rounded up to whole groups, fit in 32 bits may be given them) and the
/// kernel: each covered sample of `box` depth-tested and written as rasterize.cpp's scalar path
/// does (covered where every edge value, less its bias, is >= 0; depth the sum of each value plus
/// its bias, as float, times its weight, left to right; written where nearer, or always), its
/// fragments and passes counted into `counters`.
struct BoxLanes {
    int width;
    void (*cover)(const LaneBox& box, RasterCounters& counters);
};

namespace baseline {
extern const BoxLanes kBoxLanes;
}
namespace avx2 {
extern const BoxLanes kBoxLanes;
}

/// The lanes for `isa` (the baseline's where this CPU does not run it).
inline const BoxLanes& boxLanesFor(Isa isa) {
    return isa == Isa::Avx2 && cpuRuns(Isa::Avx2) ? avx2::kBoxLanes : baseline::kBoxLanes;
}

} // namespace illum
