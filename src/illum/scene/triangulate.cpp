#include "scene/triangulate.h"

#include <algorithm>
#include <cmath>

namespace illum {

namespace {

constexpr std::uint32_t kNone = UINT32_MAX;

// Twice the signed area of the triangle (a, b, c): positive when it turns counter-clockwise.
double orient(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

} // namespace

glm::dvec3 newellNormal(std::span<const Point3> corners) {
    // Newell 1972: N = sum over edges (i, j) of ((yi - yj)(zi + zj), (zi - zj)(xi + xj),
    // (xi - xj)(yi + yj)); about corner 0, which changes nothing but the rounding.
    glm::dvec3 normal(0);
    const glm::dvec3 origin(corners[0]);
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 a = glm::dvec3(corners[i]) - origin;
        const glm::dvec3 b = glm::dvec3(corners[(i + 1) % corners.size()]) - origin;
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                             (a.x - b.x) * (a.y + b.y));
    }
    return normal;
}

PolygonTriangulation
PolygonTriangulator::triangulate(std::span<const Point3> corners,
                                 std::vector<std::array<std::uint32_t, 3>>& out,
                                 std::uint64_t maxTests) {
    PolygonTriangulation result;
    const auto n = std::uint32_t(corners.size());
    const glm::dvec3 normal = newellNormal(corners);
    // Projected along its normal's largest axis, a polygon keeps its shape up to an affine map,
    // which keeps every orientation and containment the clipper tests, and its coordinates are
    // copied, not rounded: an axis-aligned face stays exact, collinear corners stay collinear.
    const glm::dvec3 size = glm::abs(normal);
    const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
    if (!(size[axis] > 0))
        return cancellingLobes(corners, out);
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    if (normal[axis] < 0) // so that the polygon turns counter-clockwise in (u, v)
        std::swap(u, v);
    const double area = size[axis]; // twice the projected area
    m_points.resize(n);
    m_prev.resize(n);
    m_next.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        m_points[i] = {double(corners[i][u]) - double(corners[0][u]),
                       double(corners[i][v]) - double(corners[0][v])};
        m_prev[i] = (i + n - 1) % n;
        m_next[i] = (i + 1) % n;
    }
    listReflexCorners();

    // Starting at corner 1 and stepping on after each ear makes a convex polygon the fan
    // from corner 0, as OBJ readers have always split it.
    std::uint32_t left = n, i = 1 % n, failures = 0;
    while (left > 3) {
        if (result.tests > maxTests) {
            result.kind = PolygonKind::TooIntricate;
            return result;
        }
        if (failures >= left) {
            // A whole round without an ear: in exact arithmetic only a polygon whose edges
            // cross or touch has none. What is left without area is dropped; otherwise the next
            // convex corner is cut regardless, so every face is drawn and the loop ends.
            double remaining = 0;
            std::uint32_t j = i;
            do {
                remaining += orient(m_points[i], m_points[j], m_points[m_next[j]]);
                j = m_next[j];
            } while (j != i);
            if (!(std::abs(remaining) > 1e-9 * area)) {
                left = 0;
                break;
            }
            result.kind = PolygonKind::Crossed;
            std::uint32_t cut = i, tried = 0;
            while (tried < left &&
                   !(orient(m_points[m_prev[cut]], m_points[cut], m_points[m_next[cut]]) > 0)) {
                cut = m_next[cut];
                ++tried;
            }
            if (tried == left) {
                left = 0;
                break;
            }
            out.push_back({m_prev[cut], cut, m_next[cut]});
            i = m_next[cut];
            unlink(cut);
            --left;
            failures = 0;
            continue;
        }
        ++result.tests;
        const std::uint32_t a = m_prev[i], c = m_next[i];
        const glm::dvec2 pa = m_points[a], pi = m_points[i], pc = m_points[c];
        const double turn = orient(pa, pi, pc);
        // A repeated corner, or the tip of a spike that goes out and straight back, bounds no
        // area: it is passed over (a straight corner between its neighbours is kept).
        const bool empty = pi == pa || pi == pc || (turn == 0 && glm::dot(pi - pa, pc - pi) < 0);
        if (empty || (turn > 0 && isEar(a, i, c, result.tests))) {
            if (!empty)
                out.push_back({a, i, c});
            unlink(i);
            --left;
            failures = 0;
        } else {
            ++failures;
        }
        i = c;
    }
    if (left == 3) {
        const double turn = orient(m_points[m_prev[i]], m_points[i], m_points[m_next[i]]);
        if (turn > 0)
            out.push_back({m_prev[i], i, m_next[i]});
        else if (turn < 0) // a last triangle wound the other way: a lobe of a crossed polygon
            result.kind = PolygonKind::Crossed;
    }
    return result;
}

// A polygon whose Newell normal is zero: every corner on one line (no area), or lobes whose
// areas cancel (a symmetric bow tie), which cross: the fan from corner 0, each triangle with an
// area wound as its corners are, so that every lobe is covered, once or more.
PolygonTriangulation
PolygonTriangulator::cancellingLobes(std::span<const Point3> corners,
                                     std::vector<std::array<std::uint32_t, 3>>& out) {
    PolygonTriangulation result;
    result.kind = PolygonKind::NoArea;
    const glm::dvec3 origin(corners[0]);
    for (std::uint32_t i = 1; i + 1 < corners.size(); ++i) {
        const glm::dvec3 a = glm::dvec3(corners[i]) - origin;
        const glm::dvec3 b = glm::dvec3(corners[i + 1]) - origin;
        if (glm::cross(a, b) != glm::dvec3(0)) {
            out.push_back({0, i, i + 1});
            result.kind = PolygonKind::Crossed;
        }
    }
    return result;
}

bool PolygonTriangulator::isEar(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                                std::uint64_t& tests) {
    if (m_listed == 0) // every corner left is convex
        return true;
    const glm::dvec2 pa = m_points[a], pb = m_points[b], pc = m_points[c];
    const glm::dvec2 low = glm::min(pa, glm::min(pb, pc)), high = glm::max(pa, glm::max(pb, pc));
    const glm::dvec2 triangle[3] = {pa, pb, pc};
    for (std::uint32_t y = row(low.y), lastRow = row(high.y); y <= lastRow; ++y) {
        // The triangle's extent in x within this row: at its corners and where its edges
        // cross the row's lower and upper lines; a column more each side for the rounding.
        const double y0 = std::max(low.y, m_gridLow.y + y / m_gridScale.y);
        const double y1 = std::min(high.y, m_gridLow.y + (y + 1) / m_gridScale.y);
        double x0 = high.x, x1 = low.x;
        for (int e = 0; e < 3; ++e) {
            const glm::dvec2 p = triangle[e], q = triangle[(e + 1) % 3];
            if (p.y >= y0 && p.y <= y1) {
                x0 = std::min(x0, p.x);
                x1 = std::max(x1, p.x);
            }
            for (double line : {y0, y1})
                if ((p.y < line) != (q.y < line)) {
                    const double x = p.x + (q.x - p.x) * ((line - p.y) / (q.y - p.y));
                    x0 = std::min(x0, x);
                    x1 = std::max(x1, x);
                }
        }
        if (x0 > x1)
            continue;
        const std::uint32_t first = column(x0) - (column(x0) > 0);
        const std::uint32_t last = std::min(column(x1) + 1, m_columns - 1);
        for (std::uint32_t x = first; x <= last; ++x) {
            const std::uint32_t cell = y * m_columns + x;
            ++tests;
            for (std::uint32_t k = 0; k < m_cellCount[cell]; ++k) {
                const std::uint32_t p = m_cellCorners[m_cellStart[cell] + k];
                ++tests;
                if (p == a || p == b || p == c)
                    continue;
                const glm::dvec2 q = m_points[p];
                // A corner at the same place as one of the ear's (a polygon that touches
                // itself, as one with a hole cut in through a slit does) does not block it.
                if (q == pa || q == pb || q == pc)
                    continue;
                // Inside or on the boundary: a corner on the new edge (a, c) would be touched.
                if (orient(pa, pb, q) >= 0 && orient(pb, pc, q) >= 0 && orient(pc, pa, q) >= 0)
                    return false;
            }
        }
    }
    return true;
}

void PolygonTriangulator::unlink(std::uint32_t i) {
    const std::uint32_t a = m_prev[i], c = m_next[i];
    m_next[a] = c;
    m_prev[c] = a;
    delist(i);
    // Cutting an ear only ever makes its neighbours more convex (in a simple polygon): a reflex
    // one that turns convex can no longer block an ear.
    for (std::uint32_t j : {a, c})
        if (m_slotOf[j] != kNone &&
            orient(m_points[m_prev[j]], m_points[j], m_points[m_next[j]]) > 0)
            delist(j);
}

void PolygonTriangulator::listReflexCorners() {
    const auto n = std::uint32_t(m_points.size());
    glm::dvec2 low = m_points[0], high = m_points[0];
    for (glm::dvec2 p : m_points) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    // Only a reflex (or straight) corner can lie inside an ear of a simple polygon, so only
    // those are listed: a convex polygon needs no test at all.
    m_cellOf.assign(n, kNone);
    std::uint32_t listed = 0;
    for (std::uint32_t i = 0; i < n; ++i)
        if (orient(m_points[m_prev[i]], m_points[i], m_points[m_next[i]]) <= 0) {
            m_cellOf[i] = 0;
            ++listed;
        }
    // About one corner a cell, the cells as square as the box allows.
    const glm::dvec2 size = high - low;
    const double aspect = size.y > 0 ? size.x / size.y : 1;
    m_columns = std::uint32_t(std::clamp(std::sqrt(listed * aspect), 1.0, 4096.0));
    m_rows = std::uint32_t(std::clamp(std::ceil(listed / double(m_columns)), 1.0, 4096.0));
    m_gridLow = low;
    m_gridScale = {size.x > 0 ? m_columns / size.x : 0, size.y > 0 ? m_rows / size.y : 0};
    const std::uint32_t cells = m_columns * m_rows;
    m_cellStart.assign(cells + 1, 0);
    m_cellCount.assign(cells, 0);
    for (std::uint32_t i = 0; i < n; ++i)
        if (m_cellOf[i] != kNone) {
            m_cellOf[i] = row(m_points[i].y) * m_columns + column(m_points[i].x);
            ++m_cellStart[m_cellOf[i] + 1];
        }
    for (std::uint32_t cell = 0; cell < cells; ++cell)
        m_cellStart[cell + 1] += m_cellStart[cell];
    m_cellCorners.resize(listed);
    m_listed = listed;
    m_slotOf.assign(n, kNone);
    for (std::uint32_t i = 0; i < n; ++i)
        if (m_cellOf[i] != kNone) {
            const std::uint32_t cell = m_cellOf[i];
            m_slotOf[i] = m_cellCount[cell]++;
            m_cellCorners[m_cellStart[cell] + m_slotOf[i]] = i;
        }
}

void PolygonTriangulator::delist(std::uint32_t i) {
    if (m_slotOf[i] == kNone)
        return;
    // The cell's last corner takes its place.
    const std::uint32_t cell = m_cellOf[i], last = --m_cellCount[cell];
    const std::uint32_t moved = m_cellCorners[m_cellStart[cell] + last];
    m_cellCorners[m_cellStart[cell] + m_slotOf[i]] = moved;
    m_slotOf[moved] = m_slotOf[i];
    m_slotOf[i] = kNone;
    --m_listed;
}

std::uint32_t PolygonTriangulator::column(double x) const {
    return std::uint32_t(std::clamp((x - m_gridLow.x) * m_gridScale.x, 0.0, m_columns - 1.0));
}

std::uint32_t PolygonTriangulator::row(double y) const {
    return std::uint32_t(std::clamp((y - m_gridLow.y) * m_gridScale.y, 0.0, m_rows - 1.0));
}

bool FaceSplitter::split(std::span<const Point3> corners,
                         std::vector<std::array<std::uint32_t, 3>>& out, std::size_t place) {
    PolygonKind kind = PolygonKind::Simple;
    if (corners.size() == 3) {
        // A triangle is kept as it is, unless its corners are on one line, as a polygon's are.
        const glm::dvec3 normal = newellNormal(corners);
        kind = normal == glm::dvec3(0) ? PolygonKind::NoArea : PolygonKind::Simple;
        if (kind == PolygonKind::Simple)
            out.push_back({0, 1, 2});
    } else {
        const PolygonTriangulation result = m_triangulator.triangulate(corners, out, m_testsLeft);
        if (result.kind == PolygonKind::TooIntricate)
            return false;
        m_testsLeft -= result.tests;
        kind = result.kind;
    }
    Noted* noted = kind == PolygonKind::Crossed  ? &m_crossed
                   : kind == PolygonKind::NoArea ? &m_noArea
                                                 : nullptr;
    if (noted && noted->count++ == 0)
        noted->place = place;
    return true;
}

std::vector<FaceSplitter::Warning> FaceSplitter::warnings() const {
    std::vector<Warning> out;
    if (m_crossed.count)
        out.push_back(
            {m_crossed.place,
             std::to_string(m_crossed.count) +
                 (m_crossed.count == 1 ? " face crosses or touches itself"
                                       : " faces cross or touch themselves") +
                 " (the first here); split as well as can be, the triangles may overlap"});
    if (m_noArea.count)
        out.push_back({m_noArea.place, std::to_string(m_noArea.count) +
                                           (m_noArea.count == 1 ? " face has" : " faces have") +
                                           " no area (the first here); left out"});
    return out;
}

std::string FaceSplitter::tooIntricate(std::size_t corners) {
    return "this face of " + std::to_string(corners) +
           " corners is too intricate to triangulate: the file's faces would take more than " +
           std::to_string(kMaxTriangulationTests) + " tests; split it into smaller faces";
}

} // namespace illum
