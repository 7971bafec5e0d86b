#include "raster/sample_pattern.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace illum {

namespace {

// Direct3D 11 standard sample positions, in 1/16 pixel from the pixel centre.
// clang-format off
const std::vector<std::vector<std::pair<int, int>>> kStandard = {
    {{4, 4}, {-4, -4}},
    {{-2, -6}, {6, -2}, {-6, 2}, {2, 6}},
    {{1, -3}, {-1, 3}, {5, 1}, {-3, -5}, {-5, 5}, {-7, -1}, {3, 7}, {7, -7}},
    {{1, 1}, {-1, -3}, {-3, 2}, {4, -1}, {-5, -2}, {2, 5}, {5, 3}, {3, -5},
     {-2, 6}, {0, -7}, {-4, -6}, {-6, 4}, {-8, 0}, {7, -4}, {6, 7}, {-7, -8}},
};
// clang-format on

int toFixed(double unit) {
    return std::clamp(int(std::lround(unit * kSubpixel)), 0, kSubpixel - 1);
}

double minimumDistance(int count, int k) {
    double best = 1e9;
    for (int i = 1; i < count; ++i) { // a lattice: every point sees the same neighbours as point 0
        double dx = double(i) / count;
        double dy = std::fmod(double(i) * k / count, 1.0);
        dx = std::min(dx, 1 - dx);
        dy = std::min(dy, 1 - dy);
        best = std::min(best, std::hypot(dx, dy));
    }
    return best;
}

} // namespace

std::vector<SampleOffset> samplePattern(int count) {
    std::vector<SampleOffset> samples;
    if (count <= 1)
        return {{kSubpixel / 2, kSubpixel / 2}};
    for (const auto& pattern : kStandard) {
        if (int(pattern.size()) == count) {
            for (auto [x, y] : pattern)
                samples.push_back({toFixed(0.5 + x / 16.0), toFixed(0.5 + y / 16.0)});
            return samples;
        }
    }
    int bestK = 1;
    for (int k = 1; k < count; ++k)
        if (std::gcd(k, count) == 1 && minimumDistance(count, k) > minimumDistance(count, bestK))
            bestK = k;
    for (int i = 0; i < count; ++i)
        samples.push_back(
            {toFixed((i + 0.5) / count), toFixed(std::fmod((i * bestK + 0.5) / count, 1.0))});
    return samples;
}

} // namespace illum
