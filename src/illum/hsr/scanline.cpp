#include "hsr/scanline.h"

#include <algorithm>
#include <cmath>

#include "hsr/render_shading.h"
#include "raster/assemble.h"
#include "raster/sample_pattern.h"
#include "raster/tile_renderer.h"
#include "raster/vertex.h"
#include "ray/camera_rays.h"

namespace illum {

namespace {

// The quantities that are linear in screen space: 1/w and the barycentrics divided by w.
struct Linear {
    double invW = 0;
    glm::dvec3 baryOverW{0};
    Linear operator+(const Linear& o) const { return {invW + o.invW, baryOverW + o.baryOverW}; }
    Linear operator*(double s) const { return {invW * s, baryOverW * s}; }
};

struct ScanVertex {
    double x, y; // pixels, y down
    Linear value;
};

// A triangle on screen with its corners sorted top to bottom and the screen gradients of its
// linear quantities (constant over the triangle: the plane of the scan-line formulation).
struct ScanTriangle {
    ScanVertex top, middle, bottom;
    Linear ddx, ddy;
    bool longEdgeLeft; // the edge top-bottom is on the left of the middle corner
    bool frontFacing;
    bool cutOut = false; // its mesh has an alpha map: a sample must ask whether it is a hole
    std::int32_t mesh;
    std::uint32_t triangle;
    std::int64_t firstRow; // the first sample row it covers
};

// An edge from its upper to its lower corner, stepped down the sample rows.
struct Edge {
    double x, dxdy, yBottom;
};

// The sample rows: pixel row y holds one per sample, at y + offset, in increasing offset order.
class SampleRows {
public:
    SampleRows(const std::vector<SampleOffset>& pattern, int height) : m_height(height) {
        for (int s = 0; s < int(pattern.size()); ++s)
            m_order.push_back(s);
        std::stable_sort(m_order.begin(), m_order.end(),
                         [&](int a, int b) { return pattern[a].y < pattern[b].y; });
        for (int s : m_order)
            m_offsetY.push_back(double(pattern[s].y) / kSubpixel);
        for (int s : m_order)
            m_offsetX.push_back(double(pattern[s].x) / kSubpixel);
    }
    std::int64_t count() const { return std::int64_t(m_height) * perPixel(); }
    int perPixel() const { return int(m_order.size()); }
    double y(std::int64_t row) const {
        return double(row / perPixel()) + m_offsetY[row % perPixel()];
    }
    double offsetX(std::int64_t row) const { return m_offsetX[row % perPixel()]; }
    // Which sample of the pattern the row holds: distribution rays are stratified by it.
    int sample(std::int64_t row) const { return m_order[row % perPixel()]; }
    // The first row at or below y (top-inclusive, like the top-left rule).
    std::int64_t firstAtOrBelow(double yTop) const {
        std::int64_t row = std::max<std::int64_t>(0, std::int64_t(std::floor(yTop)) * perPixel());
        while (row < count() && y(row) < yTop)
            ++row;
        return row;
    }

private:
    int m_height;
    std::vector<int> m_order;
    std::vector<double> m_offsetY, m_offsetX;
};

ScanVertex toScreen(const ClipVertex& v, Viewport viewport) {
    double invW = 1.0 / double(v.position.w);
    return {(double(v.position.x) * invW * 0.5 + 0.5) * viewport.width,
            (0.5 - double(v.position.y) * invW * 0.5) * viewport.height,
            {invW, glm::dvec3(v.bary) * invW}};
}

std::optional<ScanTriangle> makeScanTriangle(const ClipTriangle& t, Viewport viewport,
                                             const SampleRows& rows) {
    ScanVertex v[3] = {toScreen(t.corners[0], viewport), toScreen(t.corners[1], viewport),
                       toScreen(t.corners[2], viewport)};
    double area2 = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area2 == 0 || !std::isfinite(area2))
        return std::nullopt;
    ScanTriangle s;
    s.frontFacing = area2 < 0; // counter-clockwise in NDC (y up) is negative with y down
    // Gradients of a linear quantity q over the plane through the three corners.
    auto gradient = [&](auto q) {
        auto q0 = q(v[0]), q1 = q(v[1]), q2 = q(v[2]);
        auto ddx = ((q1 - q0) * (v[2].y - v[0].y) - (q2 - q0) * (v[1].y - v[0].y)) / area2;
        auto ddy = ((q2 - q0) * (v[1].x - v[0].x) - (q1 - q0) * (v[2].x - v[0].x)) / area2;
        return std::pair{ddx, ddy};
    };
    auto [dInvWdx, dInvWdy] = gradient([](const ScanVertex& p) { return p.value.invW; });
    auto [dBdx, dBdy] = gradient([](const ScanVertex& p) { return p.value.baryOverW; });
    s.ddx = {dInvWdx, dBdx};
    s.ddy = {dInvWdy, dBdy};
    std::sort(v, v + 3, [](const ScanVertex& a, const ScanVertex& b) { return a.y < b.y; });
    s.top = v[0];
    s.middle = v[1];
    s.bottom = v[2];
    if (s.bottom.y == s.top.y)
        return std::nullopt;
    double longX =
        s.top.x + (s.middle.y - s.top.y) * (s.bottom.x - s.top.x) / (s.bottom.y - s.top.y);
    s.longEdgeLeft = longX < s.middle.x;
    s.mesh = t.mesh;
    s.triangle = t.triangle;
    s.firstRow = rows.firstAtOrBelow(s.top.y);
    return s;
}

// An edge starting at the first sample row at or below its upper corner.
Edge startEdge(const ScanVertex& upper, const ScanVertex& lower, double y) {
    double dxdy = (lower.x - upper.x) / (lower.y - upper.y);
    return {upper.x + (y - upper.y) * dxdy, dxdy, lower.y};
}

struct ActiveTriangle {
    std::uint32_t index; // into the triangle table
    Edge longEdge, shortEdge;
    bool onLowerShortEdge;
    Linear atLeft; // the linear quantities where the left edge crosses the current row
};

// One sample row of the depth buffer: the nearest triangle at each pixel's sample.
struct RowSample {
    double invW;
    glm::dvec3 baryOverW;
    std::uint32_t triangle; // kNone if empty
};
constexpr std::uint32_t kNone = 0xFFFFFFFF;

class ScanlineRenderer {
public:
    ScanlineRenderer(const Scene& scene, const RenderOptions& options, Stats& stats)
        : m_options(options), m_stats(stats), m_shading(scene, options), m_cutOuts(scene),
          m_camera(scene.camera, options.width, options.height),
          m_rows(samplePattern(options.samples), options.height) {
        StageTimer timer;
        const Viewport viewport{options.width, options.height};
        auto clip = transformVertices(scene, clipFromWorld(scene, options), 1);
        std::vector<ClipTriangle> pieces;
        for (const ClipTriangle& t : clipTriangles(scene, clip)) {
            ++m_stats.trianglesIn;
            std::size_t before = pieces.size();
            if (!clipForSetup(t, viewport, cameraPlanes(scene), pieces))
                ++m_stats.trianglesCulled;
            m_stats.trianglesClipped += pieces.size() - before > 1;
        }
        for (const ClipTriangle& t : pieces)
            if (auto s = makeScanTriangle(t, viewport, m_rows)) {
                s->cutOut = m_cutOuts.cutsOut(t.mesh);
                m_triangles.push_back(*s);
            }
        // The edge table: triangles in the order of their first scan line (scene order within).
        std::stable_sort(
            m_triangles.begin(), m_triangles.end(),
            [](const ScanTriangle& a, const ScanTriangle& b) { return a.firstRow < b.firstRow; });
        m_stats.trianglesRasterized += std::int64_t(m_triangles.size());
        m_stats.addStage("edge table", timer.ms());
    }

    void run(const RowSink& sink) {
        StageTimer timer;
        const int width = m_options.width, n = m_rows.perPixel();
        std::vector<RowSample> depth(width);
        std::vector<Colour> colour(width);
        std::size_t next = 0; // the next triangle of the edge table to activate
        std::vector<ActiveTriangle> active;
        for (std::int64_t row = 0; row < m_rows.count(); ++row) {
            const double y = m_rows.y(row);
            while (next < m_triangles.size() && m_triangles[next].firstRow == row)
                active.push_back(activate(std::uint32_t(next++), y));
            std::fill(depth.begin(), depth.end(), RowSample{0, {}, kNone});
            for (ActiveTriangle& a : active)
                if (y < m_triangles[a.index].bottom.y)
                    drawSpan(a, m_rows.offsetX(row), depth);
            std::size_t kept = 0; // step the survivors to the next row, keeping their order
            for (ActiveTriangle& a : active)
                if (advance(a, row))
                    active[kept++] = a;
            active.resize(kept);
            if (row % n == 0)
                std::fill(colour.begin(), colour.end(), Colour(0));
            shadeRow(depth, row, colour);
            if (row % n == n - 1) {
                for (Colour& c : colour)
                    c /= float(n);
                sink(int(row / n), colour.data());
            }
        }
        m_stats.rays += m_shading.shader().setupRays();
        m_stats.rays.primary += m_rows.count() * width;
        m_stats.addStage("scan, shade", timer.ms());
    }

private:
    ActiveTriangle activate(std::uint32_t index, double y) {
        const ScanTriangle& t = m_triangles[index];
        ActiveTriangle a{index, startEdge(t.top, t.bottom, y), {}, false, {}};
        if (y < t.middle.y) {
            a.shortEdge = startEdge(t.top, t.middle, y);
        } else {
            a.shortEdge = startEdge(t.middle, t.bottom, y);
            a.onLowerShortEdge = true;
        }
        a.atLeft = valueAt(t, t.longEdgeLeft ? a.longEdge.x : a.shortEdge.x, y);
        return a;
    }

    static Linear valueAt(const ScanTriangle& t, double x, double y) {
        return t.top.value + t.ddx * (x - t.top.x) + t.ddy * (y - t.top.y);
    }

    // Steps a triangle's edges to the next sample row; false once it has no rows left.
    bool advance(ActiveTriangle& a, std::int64_t row) {
        const ScanTriangle& t = m_triangles[a.index];
        if (row + 1 >= m_rows.count())
            return false;
        const double y = m_rows.y(row), yNext = m_rows.y(row + 1), dy = yNext - y;
        if (yNext >= t.bottom.y)
            return false;
        const Edge& leftBefore = t.longEdgeLeft ? a.longEdge : a.shortEdge;
        // Along the left edge the linear quantities change by (d/dx) dx/dy + d/dy per unit y.
        a.atLeft = a.atLeft + (t.ddx * leftBefore.dxdy + t.ddy) * dy;
        a.longEdge.x += a.longEdge.dxdy * dy;
        a.shortEdge.x += a.shortEdge.dxdy * dy;
        if (!a.onLowerShortEdge && yNext >= t.middle.y) {
            a.shortEdge = startEdge(t.middle, t.bottom, yNext);
            a.onLowerShortEdge = true;
            if (!t.longEdgeLeft)
                a.atLeft = valueAt(t, a.shortEdge.x, yNext);
        }
        return true;
    }

    // Covers the samples at x + offsetX with xLeft <= x + offsetX < xRight.
    void drawSpan(const ActiveTriangle& a, double offsetX, std::vector<RowSample>& depth) {
        const ScanTriangle& t = m_triangles[a.index];
        const Edge& left = t.longEdgeLeft ? a.longEdge : a.shortEdge;
        const Edge& right = t.longEdgeLeft ? a.shortEdge : a.longEdge;
        const int width = int(depth.size());
        const double first = std::ceil(left.x - offsetX), end = std::ceil(right.x - offsetX);
        const int x0 = int(std::clamp(first, 0.0, double(width)));
        const int x1 = int(std::clamp(end, 0.0, double(width)));
        if (x0 >= x1)
            return;
        Linear value = a.atLeft + t.ddx * (double(x0) + offsetX - left.x);
        for (int x = x0; x < x1; ++x, value = value + t.ddx) {
            ++m_stats.fragments;
            if (value.invW > depth[x].invW &&
                !(t.cutOut &&
                  m_cutOuts.hole(t.mesh, t.triangle, glm::vec3(value.baryOverW / value.invW)))) {
                depth[x] = {value.invW, value.baryOverW, a.index};
                ++m_stats.depthTestPasses;
            }
        }
    }

    void shadeRow(const std::vector<RowSample>& depth, std::int64_t row,
                  std::vector<Colour>& colour) {
        const float y = float(m_rows.y(row));
        for (std::size_t x = 0; x < depth.size(); ++x) {
            const RowSample& s = depth[x];
            if (s.triangle == kNone) {
                colour[x] += m_options.background;
                continue;
            }
            const ScanTriangle& t = m_triangles[s.triangle];
            double w = 1 / s.invW;
            const glm::dvec3 bary = s.baryOverW * w;
            // The pixel footprint, by the quotient rule on bary = (bary / w) / (1 / w), both
            // linear on screen: d(bary) = (d(bary / w) - bary d(1 / w)) w.
            const PixelFootprint footprint =
                m_shading.shader().needsFootprint(t.mesh)
                    ? PixelFootprint{glm::vec3((t.ddx.baryOverW - bary * t.ddx.invW) * w),
                                     glm::vec3((t.ddy.baryOverW - bary * t.ddy.invW) * w)}
                    : PixelFootprint{};
            const Ray ray = m_camera.at(float(double(x) + m_rows.offsetX(row)), y).ray;
            colour[x] += m_shading.shader().shadeSample(
                {t.mesh, t.triangle, glm::vec3(bary), t.frontFacing, ray,
                 std::uint32_t(row / m_rows.perPixel() * m_options.width + std::int64_t(x)),
                 std::uint32_t(m_rows.sample(row)), footprint},
                float(w), m_stats.rays);
        }
    }

    const RenderOptions& m_options;
    Stats& m_stats;
    RenderShading m_shading;
    CutOuts m_cutOuts;
    CameraRays m_camera;
    SampleRows m_rows;
    std::vector<ScanTriangle> m_triangles;
};

} // namespace

void renderScanline(const Scene& scene, const RenderOptions& options, Stats& stats,
                    const RowSink& sink) {
    if (!options.progress) {
        ScanlineRenderer(scene, options, stats).run(sink);
        return;
    }
    options.progress->expect(options.height);
    ScanlineRenderer(scene, options, stats).run([&](int y, const Colour* row) {
        sink(y, row);
        options.progress->done();
    });
}

Image renderScanline(const Scene& scene, const RenderOptions& options, Stats& stats) {
    Image image(options.width, options.height);
    renderScanline(scene, options, stats, [&](int y, const Colour* row) {
        std::copy(row, row + options.width, &image.at(0, y));
    });
    return image;
}

} // namespace illum
