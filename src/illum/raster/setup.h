// Triangle setup: from clip space to a fixed-point screen triangle with edge functions.
// In: three clipped vertices and the viewport. Out: a ScreenTriangle ready to rasterise, or
// nothing if it has no area after snapping to the sub-pixel grid or misses the viewport.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "raster/clip.h"
#include "raster/sample_pattern.h"
#include "ray/pixel_footprint.h"

namespace illum {

/// What a piece of a triangle carries at its corners beyond the screen: where each lies in the
/// scene triangle, and 1/w there. A whole triangle (its corners the scene triangle's) whose depth
/// key is 1/w needs none: its barycentrics are its corners' unit vectors and its 1/w its depth.
struct PieceCorners {
    glm::vec3 bary[3]; // barycentrics in the original triangle at each corner, in wound order
    float invW[3];     // 1 / w at each corner
};

/// A triangle on screen in 24.8 fixed point, wound so that its edge functions are positive
/// inside. Edge i is the edge opposite vertex i. One cache line: what the rasteriser reads of
/// every triangle, and what the tile loop reads of a visible one; a piece of a triangle, or one
/// whose depth key is not 1/w, points at the rest (PieceCorners).
struct ScreenTriangle {
    std::int32_t x[3], y[3]; // sub-pixel units, y down; |x|, |y| < 2^29 inside the guard band
    float depth[3];          // the depth key at each vertex: linear on screen, larger is nearer
    std::uint16_t minX, minY, maxX, maxY; // covered pixels, inclusive, inside the viewport
    std::int32_t mesh;
    std::uint32_t triangle;
    std::int8_t bias[3]; // 0 where edge i is a top or left edge (it owns its samples), else 1
    bool frontFacing;    // wound counter-clockwise as seen by the viewer (corners 1 and 2 swapped)
    const PieceCorners* piece; // null: a whole triangle whose depth key is 1/w

    /// Edge function i at sub-pixel position (px, py): >= bias[i] inside.
    std::int64_t edge(int i, std::int64_t px, std::int64_t py) const {
        int a = (i + 1) % 3, b = (i + 2) % 3;
        return std::int64_t(x[b] - x[a]) * (py - y[a]) - std::int64_t(y[b] - y[a]) * (px - x[a]);
    }
    std::int64_t stepX(int i) const { return -std::int64_t(y[(i + 2) % 3] - y[(i + 1) % 3]); }
    std::int64_t stepY(int i) const { return std::int64_t(x[(i + 2) % 3]) - x[(i + 1) % 3]; }
    /// Twice the area, > 0: edge 0 at vertex 0.
    std::int64_t area2() const { return edge(0, x[0], y[0]); }
    /// 1 / w at vertex i: linear on screen, for perspective correction.
    float invW(int i) const { return piece ? piece->invW[i] : depth[i]; }
    /// The barycentrics in the original triangle at vertex i.
    glm::vec3 bary(int i) const {
        if (piece)
            return piece->bary[i];
        glm::vec3 unit(0);
        unit[frontFacing && i > 0 ? 3 - i : i] = 1; // the scene triangle's corner, as wound
        return unit;
    }
};
static_assert(sizeof(ScreenTriangle) == 64, "one cache line");

/// Calls visit(x, y, e0, e1, e2) for each pixel of [x0, x1] x [y0, y1], row by row, with the edge
/// values at its sample (sub-pixel offset (sx, sy) in every pixel) less each edge's bias: the
/// sample is covered where all three are >= 0. They step exactly from the first pixel's:
/// e(x + 1 pixel) = e(x) + stepX * kSubpixel (the functions are linear with integer steps).
template <class Visit>
void forEachPixelsEdges(const ScreenTriangle& t, int x0, int x1, int y0, int y1, int sx, int sy,
                        Visit&& visit) {
    const std::int64_t px = std::int64_t(x0) * kSubpixel + sx,
                       py = std::int64_t(y0) * kSubpixel + sy;
    std::int64_t rowStart[3], right[3], down[3];
    for (int i = 0; i < 3; ++i) {
        rowStart[i] = t.edge(i, px, py) - t.bias[i];
        right[i] = t.stepX(i) * kSubpixel;
        down[i] = t.stepY(i) * kSubpixel;
    }
    for (int y = y0; y <= y1; ++y) {
        std::int64_t e0 = rowStart[0], e1 = rowStart[1], e2 = rowStart[2];
        for (int x = x0; x <= x1; ++x) {
            visit(x, y, e0, e1, e2);
            e0 += right[0], e1 += right[1], e2 += right[2];
        }
        for (int i = 0; i < 3; ++i)
            rowStart[i] += down[i];
    }
}

/// Where a chunk keeps its pieces' corners: their addresses stay while it grows or moves.
using PieceStore = std::deque<PieceCorners>;

/// What the memory limit allows a triangle on screen: two screen triangles (clipping cuts some
/// into several, most into none) and a piece's corners.
inline constexpr std::size_t kScreenBytesPerTriangle =
    2 * sizeof(ScreenTriangle) + sizeof(PieceCorners);

struct Viewport {
    int width, height;
};

/// What the depth test compares, both linear in screen space and larger nearer: 1/w for a
/// perspective camera (float precision where it matters, near the eye), or (1 - z/w) / 2 for
/// any projection, orthographic ones included (shadow maps of directional lights).
enum class DepthKey { InverseW, NdcZ };

/// A vertex in front of the eye on screen, as setup takes it: projected once, it serves every
/// triangle that shares it.
struct ScreenVertex {
    std::int32_t x, y; // 24.8 fixed point, y down
    float invW;        // 1 / w
    float depth;       // the depth key
};

/// Projects and snaps a clip-space vertex with w > 0.
ScreenVertex projectVertex(const Point4& p, Viewport viewport, DepthKey key);

/// Where in its pixel a sample may lie, in sub-pixel units, inclusive: a triangle's pixel box
/// keeps only the pixels one of whose samples its snapped box holds. The default, the whole
/// pixel, keeps every pixel the box touches.
struct SampleBox {
    int minX = 0, minY = 0, maxX = kSubpixel - 1, maxY = kSubpixel - 1;

    /// The box around a sample pattern's offsets.
    static SampleBox of(const std::vector<SampleOffset>& pattern);
};

/// At one sample a pixel, setup tests the sample of every pixel of a box of at most this many
/// pixels a side, and shrinks the box to the columns and rows holding a covered one (or drops the
/// triangle): such a box is tight, and the rasteriser takes it pixel by pixel.
inline constexpr int kSmallBoxSide = 4;

/// Sets up the triangle of three projected corners, each with its barycentrics in the scene
/// triangle; nullopt if it has no area after snapping, or its box holds no sample of `samples`.
/// A piece's corners (attachPiece) go into `pieces`, which must be given unless the triangle is
/// whole (its barycentrics the unit vectors) and its depth key 1/w.
std::optional<ScreenTriangle> setupTriangle(const ScreenVertex (&corners)[3],
                                            const glm::vec3 (&bary)[3], Viewport viewport,
                                            std::int32_t mesh, std::uint32_t triangle,
                                            SampleBox samples = {}, PieceStore* pieces = nullptr);

/// The same, written into `t` (assembly's slot for it), its piece null as for a whole triangle
/// whose depth key is 1/w (attachPiece for any other); false where that gives nullopt, `t` then
/// partly written. The viewport is at most 65536 a side.
bool setupTriangle(ScreenTriangle& t, const ScreenVertex (&corners)[3], Viewport viewport,
                   std::int32_t mesh, std::uint32_t triangle, SampleBox samples = {});

/// Points `t`, set up from `corners` whose barycentrics are `bary`, at what it needs beyond the
/// screen (ScreenTriangle::piece): nothing where it is whole and its depth is 1/w, a constant
/// where it is whole at w = 1 (an orthographic view's), else its corners, kept in `pieces`.
void attachPiece(ScreenTriangle& t, const ScreenVertex (&corners)[3], const glm::vec3 (&bary)[3],
                 PieceStore& pieces);

/// Projects, snaps and sets up a triangle; nullopt if it covers no sample centre's grid cell.
/// `pieces` as above.
std::optional<ScreenTriangle> setupTriangle(const ClipVertex& a, const ClipVertex& b,
                                            const ClipVertex& c, Viewport viewport,
                                            std::int32_t mesh, std::uint32_t triangle,
                                            DepthKey key = DepthKey::InverseW,
                                            SampleBox samples = {}, PieceStore* pieces = nullptr);

/// Perspective-correct barycentrics in the original triangle at a sample whose edge functions
/// are e0, e1, e2, and the eye-space depth w there.
struct Interpolated {
    glm::vec3 bary;
    float w;
};
Interpolated interpolate(const ScreenTriangle& t, std::int64_t e0, std::int64_t e1,
                         std::int64_t e2);

/// interpolate() for the samples of one triangle, its per-triangle terms computed once.
class Interpolator {
public:
    explicit Interpolator(const ScreenTriangle& t)
        : m_inverseArea(1.0 / double(t.area2())), m_invW{t.invW(0), t.invW(1), t.invW(2)},
          m_bary{glm::dvec3(t.bary(0)), glm::dvec3(t.bary(1)), glm::dvec3(t.bary(2))} {}

    /// interpolate(t, e0, e1, e2).
    Interpolated at(std::int64_t e0, std::int64_t e1, std::int64_t e2) const {
        double bary[3], w;
        atOf(double(e0), double(e1), double(e2), bary, w);
        return {glm::vec3(float(bary[0]), float(bary[1]), float(bary[2])), float(w)};
    }

    /// at()'s arithmetic over D, double or SIMD lanes of doubles (the edge functions of several
    /// samples of this triangle), the same lane for lane: the barycentrics and w, in double.
    /// Always inlined: raster/interpolate_lanes.cpp's AVX2 variant instantiates it, and an out-of-
    /// line copy (an unoptimised build's) would be a symbol baseline code could share.
    template <class D>
    [[gnu::always_inline]] void atOf(const D& e0, const D& e1, const D& e2, D (&bary)[3],
                                     D& w) const {
        // Screen-space weights l_i = e_i / area2; perspective-correct weights l_i / w_i,
        // renormalised.
        const D q0 = e0 * m_inverseArea * double(m_invW[0]);
        const D q1 = e1 * m_inverseArea * double(m_invW[1]);
        const D q2 = e2 * m_inverseArea * double(m_invW[2]);
        const D invW = q0 + q1 + q2;
        w = D(1) / invW;
        for (int c = 0; c < 3; ++c)
            bary[c] = (q0 * m_bary[0][c] + q1 * m_bary[1][c] + q2 * m_bary[2][c]) * w;
    }

private:
    double m_inverseArea;
    float m_invW[3];
    glm::dvec3 m_bary[3];
};

/// The pixel footprint of a sample of `t` where interpolate() gave `at`: its barycentrics'
/// derivatives along the screen.
PixelFootprint pixelFootprint(const ScreenTriangle& t, const Interpolated& at);

} // namespace illum
