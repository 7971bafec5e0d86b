// The tile loop's lanes (raster/sample_lanes.h): barycentrics and depths interpolated kLanes at
// a time must be Interpolator::at()'s, to the bit, in every lane a run fills, through each
// instruction set's interpolateInLanes this CPU runs.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "raster/rasterize.h"
#include "raster/sample_lanes.h"

namespace illum {
namespace {

bool sameBits(float a, float b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Random perspective triangles (w from 0.2 to 50 at the corners, clipped pieces' barycentrics),
// each sampled at random pixels inside its box; each run starts at a random lane, as one does
// where the triangle before it filled the lanes below, and the lanes outside it keep what they
// held.
TEST(SampleLanes, InterpolatedLanesAreInterpolatorAtToTheBit) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> ndc(-1.5f, 1.5f), w(0.2f, 50), weight(0, 1);
    const Viewport viewport{200, 150};
    PieceStore pieces; // the corners' barycentrics are random: pieces
    int runs = 0;
    while (runs < 200) {
        ClipVertex v[3];
        for (ClipVertex& c : v) {
            const float cw = w(random);
            c.position = Point4(ndc(random) * cw, ndc(random) * cw, 0.5f * cw, cw);
            const glm::vec3 b(weight(random), weight(random), weight(random));
            c.bary = b / (b.x + b.y + b.z);
        }
        const std::optional<ScreenTriangle> t =
            setupTriangle(v[0], v[1], v[2], viewport, 0, 0, DepthKey::InverseW, {}, &pieces);
        if (!t)
            continue;
        ++runs;
        const Interpolator interpolator(*t);
        std::uniform_int_distribution<int> px(t->minX, t->maxX), py(t->minY, t->maxY);
        SampleLanes lanes;
        EdgeLanes edges{};
        const int first = std::uniform_int_distribution<int>(0, kLanes - 1)(random);
        lanes.count = std::uniform_int_distribution<int>(first + 1, kLanes)(random);
        std::int64_t e[kLanes][3];
        for (int i = first; i < lanes.count; ++i) {
            edgesAt(*t, px(random), py(random), samplePattern(1)[0], e[i]);
            for (int k = 0; k < 3; ++k)
                edges[k][i] = double(e[i][k]);
        }
        for (Isa isa : {Isa::Baseline, Isa::Avx2}) {
            if (!cpuRuns(isa))
                continue;
            for (int i = 0; i < kLanes; ++i) { // a lane outside [first, count) keeps these
                for (int c = 0; c < 3; ++c)
                    lanes.bary[c][i] = -1;
                lanes.zEye[i] = -1;
            }
            interpolateLanes(interpolator, edges, first, lanes, interpolateInLanesFor(isa));
            for (int i = 0; i < kLanes; ++i) {
                const bool interpolated = i >= first && i < lanes.count;
                const Interpolated at = interpolated ? interpolator.at(e[i][0], e[i][1], e[i][2])
                                                     : Interpolated{glm::vec3(-1), -1};
                for (int c = 0; c < 3; ++c)
                    EXPECT_TRUE(sameBits(lanes.bary[c][i], at.bary[c]))
                        << isaName(isa) << " lane " << i;
                EXPECT_TRUE(sameBits(lanes.zEye[i], at.w)) << isaName(isa) << " lane " << i;
            }
        }
    }
}

} // namespace
} // namespace illum
