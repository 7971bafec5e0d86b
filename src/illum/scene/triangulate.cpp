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
    if (!(size[axis] > 0)) {
        result.kind = PolygonKind::NoArea;
        return result;
    }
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

bool PolygonTriangulator::isEar(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                                std::uint64_t& tests) {
    const glm::dvec2 pa = m_points[a], pb = m_points[b], pc = m_points[c];
    const glm::dvec2 low = glm::min(pa, glm::min(pb, pc)), high = glm::max(pa, glm::max(pb, pc));
    // Every point of the box has a z-code between its corners' (Morton order keeps both axes'
    // order), so the listed corners in it are in that run.
    const std::uint32_t last = zCode(high);
    const auto size = std::uint32_t(m_zCode.size());
    auto first = std::uint32_t(std::lower_bound(m_zCode.begin(), m_zCode.end(), zCode(low)) -
                               m_zCode.begin());
    for (std::uint32_t k = liveFrom(first); k < size && m_zCode[k] <= last; k = liveFrom(k + 1)) {
        const std::uint32_t p = m_zCorner[k];
        ++tests;
        if (p == a || p == b || p == c)
            continue;
        const glm::dvec2 q = m_points[p];
        if (q.x < low.x || q.y < low.y || q.x > high.x || q.y > high.y)
            continue;
        // A corner at the same place as one of the ear's (a polygon that touches itself, as
        // one with a hole cut in through a slit does) does not block it.
        if (q == pa || q == pb || q == pc)
            continue;
        // Inside or on the boundary: a corner on the new edge (a, c) would be touched by it.
        if (orient(pa, pb, q) >= 0 && orient(pb, pc, q) >= 0 && orient(pc, pa, q) >= 0)
            return false;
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
        if (m_zIndex[j] != kNone &&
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
    m_zLow = low;
    for (int axis = 0; axis < 2; ++axis)
        m_zScale[axis] = high[axis] > low[axis] ? 65535 / (high[axis] - low[axis]) : 0;
    // Only a reflex (or straight) corner can lie inside an ear of a simple polygon, so only
    // those are listed: a convex polygon needs no test at all.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> listed; // (z-code, corner)
    for (std::uint32_t i = 0; i < n; ++i)
        if (orient(m_points[m_prev[i]], m_points[i], m_points[m_next[i]]) <= 0)
            listed.emplace_back(zCode(m_points[i]), i);
    std::sort(listed.begin(), listed.end());
    const auto size = std::uint32_t(listed.size());
    m_zCode.resize(size);
    m_zCorner.resize(size);
    m_zSkip.resize(size + 1);
    m_zIndex.assign(n, kNone);
    for (std::uint32_t k = 0; k < size; ++k) {
        m_zCode[k] = listed[k].first;
        m_zCorner[k] = listed[k].second;
        m_zIndex[listed[k].second] = k;
    }
    for (std::uint32_t k = 0; k <= size; ++k)
        m_zSkip[k] = k; // m_zSkip[size] ends every run
}

void PolygonTriangulator::delist(std::uint32_t i) {
    if (m_zIndex[i] == kNone)
        return;
    m_zSkip[m_zIndex[i]] = m_zIndex[i] + 1;
    m_zIndex[i] = kNone;
}

std::uint32_t PolygonTriangulator::liveFrom(std::uint32_t k) {
    while (m_zSkip[k] != k) {
        m_zSkip[k] = m_zSkip[m_zSkip[k]];
        k = m_zSkip[k];
    }
    return k;
}

std::uint32_t PolygonTriangulator::zCode(glm::dvec2 p) const {
    // 16 bits an axis over the polygon's box, interleaved (x in the even bits).
    auto spread = [](std::uint32_t x) {
        x = (x | (x << 8)) & 0x00FF00FFu;
        x = (x | (x << 4)) & 0x0F0F0F0Fu;
        x = (x | (x << 2)) & 0x33333333u;
        x = (x | (x << 1)) & 0x55555555u;
        return x;
    };
    const glm::dvec2 q = glm::clamp((p - m_zLow) * m_zScale, glm::dvec2(0), glm::dvec2(65535));
    return spread(std::uint32_t(q.x)) | (spread(std::uint32_t(q.y)) << 1);
}

} // namespace illum
