#include "raster/setup.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>
#include <utility>

#include "core/error.h"

namespace illum {

namespace {

// std::llround (half away from zero) to the bit, inline: v - trunc(v) is exact in double, so the
// half is decided exactly. Beyond 2^52 (where every double is whole), or NaN, the library's.
std::int32_t roundToFixed(double v) {
    if (!(std::abs(v) < 4503599627370496.0))
        return std::int32_t(std::llround(v));
    const auto whole = std::int64_t(v); // truncates toward zero
    const double rest = v - double(whole);
    return std::int32_t(whole + (rest >= 0.5) - (rest <= -0.5));
}

// A triangle's pixel box while it is set up, inclusive.
struct PixelBox {
    int minX, minY, maxX, maxY;
};

// One sample a pixel, at `sample`: where the triangle's pixel box is at most kSmallBoxSide pixels
// a side (as all of a fine mesh's are), the box shrunk to the columns and rows of the pixels
// whose sample the triangle covers (edge i at least its bias, as the rasteriser tests it); false
// if it covers none, so that a triangle between the samples is never binned or rasterised. A
// larger box is left as it is.
bool coverSampleOfSmallBox(const ScreenTriangle& t, SampleBox sample, PixelBox& box) {
    if (box.maxX - box.minX >= kSmallBoxSide || box.maxY - box.minY >= kSmallBoxSide)
        return true;
    unsigned columns = 0, rows = 0; // bit c: column (row) c holds a covered sample
    forEachPixelsEdges(t, box.minX, box.maxX, box.minY, box.maxY, sample.minX, sample.minY,
                       [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
                           const unsigned covered = (e0 | e1 | e2) >= 0;
                           columns |= covered << (x - box.minX);
                           rows |= covered << (y - box.minY);
                       });
    if (rows == 0)
        return false;
    const int minX = box.minX, minY = box.minY;
    box.maxX = minX + std::bit_width(columns) - 1;
    box.minX = minX + std::countr_zero(columns);
    box.maxY = minY + std::bit_width(rows) - 1;
    box.minY = minY + std::countr_zero(rows);
    return true;
}

const glm::vec3 kUnitCorners[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// A whole triangle's corners at w = 1 (an orthographic view's), as it is wound: back-facing (as
// given), front-facing (corners 1 and 2 swapped).
const PieceCorners kWholeAtUnitW[2] = {{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {1, 1, 1}},
                                       {{{1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {1, 1, 1}}};

bool sameBits(float a, float b) {
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}

} // namespace

ScreenVertex projectVertex(const Point4& p, Viewport viewport, DepthKey key) {
    const float invW = 1 / p.w;
    // Viewport: NDC x in [-1, 1] to [0, width], NDC y up to rows down.
    const double sx = (double(p.x) * invW * 0.5 + 0.5) * viewport.width;
    const double sy = (0.5 - double(p.y) * invW * 0.5) * viewport.height;
    return {roundToFixed(sx * kSubpixel), roundToFixed(sy * kSubpixel), invW,
            key == DepthKey::InverseW ? invW : (1 - p.z * invW) / 2};
}

SampleBox SampleBox::of(const std::vector<SampleOffset>& pattern) {
    SampleBox box{kSubpixel, kSubpixel, -1, -1};
    for (const SampleOffset& s : pattern) {
        box.minX = std::min(box.minX, s.x), box.maxX = std::max(box.maxX, s.x);
        box.minY = std::min(box.minY, s.y), box.maxY = std::max(box.maxY, s.y);
    }
    return box;
}

std::optional<ScreenTriangle> setupTriangle(const ScreenVertex (&corners)[3],
                                            const glm::vec3 (&bary)[3], Viewport viewport,
                                            std::int32_t mesh, std::uint32_t triangle,
                                            SampleBox samples, PieceStore* pieces) {
    ScreenTriangle t{};
    if (!setupTriangle(t, corners, viewport, mesh, triangle, samples))
        return std::nullopt;
    if (pieces) {
        attachPiece(t, corners, bary, *pieces);
    } else {
        PieceStore none;
        attachPiece(t, corners, bary, none);
        ILLUM_CHECK(none.empty()); // a piece, and nowhere to keep its corners
    }
    return t;
}

bool setupTriangle(ScreenTriangle& t, const ScreenVertex (&corners)[3], Viewport viewport,
                   std::int32_t mesh, std::uint32_t triangle, SampleBox samples) {
    for (int i = 0; i < 3; ++i) {
        t.x[i] = corners[i].x;
        t.y[i] = corners[i].y;
        t.depth[i] = corners[i].depth;
    }
    const std::int64_t area2 = t.area2();
    if (area2 == 0)
        return false;
    // Counter-clockwise in NDC (y up) is negative area with y down.
    t.frontFacing = area2 < 0;
    if (area2 < 0) {
        std::swap(t.x[1], t.x[2]);
        std::swap(t.y[1], t.y[2]);
        std::swap(t.depth[1], t.depth[2]);
    }
    for (int i = 0; i < 3; ++i) {
        // Top-left rule: edge i runs from vertex i+1 to i+2; with y down and positive area the
        // inside is on its right. A left edge goes up (dy < 0); a top edge goes right (dx > 0).
        std::int64_t dx = t.stepY(i), dy = -t.stepX(i);
        bool topLeft = dy < 0 || (dy == 0 && dx > 0);
        t.bias[i] = topLeft ? 0 : 1;
    }
    // Pixel p holds samples at p * kSubpixel + [min, max]: the pixels whose samples can fall in
    // the snapped box [lo, hi] run from ceil((lo - max) / kSubpixel) to floor((hi - min) /
    // kSubpixel). (With the whole pixel, min 0 and max kSubpixel - 1, that is lo >> 8 to hi >> 8.)
    auto [minX, maxX] = std::minmax({t.x[0], t.x[1], t.x[2]});
    auto [minY, maxY] = std::minmax({t.y[0], t.y[1], t.y[2]});
    auto firstPixel = [](std::int32_t lo, int most) {
        return (lo - most + kSubpixel - 1) >> kSubpixelBits;
    };
    auto lastPixel = [](std::int32_t hi, int least) { return (hi - least) >> kSubpixelBits; };
    PixelBox box{std::max(0, firstPixel(minX, samples.maxX)),
                 std::max(0, firstPixel(minY, samples.maxY)),
                 std::min(viewport.width - 1, lastPixel(maxX, samples.minX)),
                 std::min(viewport.height - 1, lastPixel(maxY, samples.minY))};
    if (box.minX > box.maxX || box.minY > box.maxY)
        return false;
    if (samples.minX == samples.maxX && samples.minY == samples.maxY &&
        !coverSampleOfSmallBox(t, samples, box))
        return false;
    assert(box.maxX <= 0xFFFF && box.maxY <= 0xFFFF);
    t.minX = std::uint16_t(box.minX), t.minY = std::uint16_t(box.minY);
    t.maxX = std::uint16_t(box.maxX), t.maxY = std::uint16_t(box.maxY);
    t.mesh = mesh;
    t.triangle = triangle;
    t.piece = nullptr;
    return true;
}

void attachPiece(ScreenTriangle& t, const ScreenVertex (&corners)[3], const glm::vec3 (&bary)[3],
                 PieceStore& pieces) {
    const bool whole = std::memcmp(bary, kUnitCorners, sizeof kUnitCorners) == 0;
    bool depthIsInvW = true, unitW = true;
    for (const ScreenVertex& v : corners) {
        depthIsInvW = depthIsInvW && sameBits(v.depth, v.invW);
        unitW = unitW && sameBits(v.invW, 1.0f);
    }
    if (whole && depthIsInvW) {
        t.piece = nullptr;
    } else if (whole && unitW) {
        t.piece = &kWholeAtUnitW[t.frontFacing];
    } else {
        PieceCorners& piece = pieces.emplace_back();
        for (int i = 0; i < 3; ++i) {
            const int corner = t.frontFacing && i > 0 ? 3 - i : i; // as setup wound it
            piece.bary[i] = bary[corner];
            piece.invW[i] = corners[corner].invW;
        }
        t.piece = &piece;
    }
}

std::optional<ScreenTriangle> setupTriangle(const ClipVertex& a, const ClipVertex& b,
                                            const ClipVertex& c, Viewport viewport,
                                            std::int32_t mesh, std::uint32_t triangle, DepthKey key,
                                            SampleBox samples, PieceStore* pieces) {
    const ScreenVertex corners[3] = {projectVertex(a.position, viewport, key),
                                     projectVertex(b.position, viewport, key),
                                     projectVertex(c.position, viewport, key)};
    const glm::vec3 bary[3] = {a.bary, b.bary, c.bary};
    return setupTriangle(corners, bary, viewport, mesh, triangle, samples, pieces);
}

Interpolated interpolate(const ScreenTriangle& t, std::int64_t e0, std::int64_t e1,
                         std::int64_t e2) {
    return Interpolator(t).at(e0, e1, e2);
}

PixelFootprint pixelFootprint(const ScreenTriangle& t, const Interpolated& at) {
    // The quotient rule on bary = sum q_i bary_i / sum q_i (sum q_i = 1/w), each q_i linear on
    // screen, its step per pixel dq_i = (de_i / area2) invW_i with de_i the edge function's step
    // times kSubpixel: d(bary) = (sum dq_i bary_i - bary sum dq_i) w.
    const double inverseArea = 1.0 / double(t.area2());
    const glm::dvec3 bary(at.bary);
    auto derivative = [&](const std::int64_t step[3]) {
        glm::dvec3 weighted(0);
        double sum = 0;
        for (int i = 0; i < 3; ++i) {
            const double dq = double(step[i] * kSubpixel) * inverseArea * t.invW(i);
            weighted += dq * glm::dvec3(t.bary(i));
            sum += dq;
        }
        return glm::vec3((weighted - sum * bary) * double(at.w));
    };
    const std::int64_t stepX[3] = {t.stepX(0), t.stepX(1), t.stepX(2)};
    const std::int64_t stepY[3] = {t.stepY(0), t.stepY(1), t.stepY(2)};
    return {derivative(stepX), derivative(stepY)};
}

} // namespace illum
