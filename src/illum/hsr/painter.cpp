// The painter's algorithm: vertex stage and clipping as for the z-buffer, then an order far to
// near (a depth sort, or a centroid sort for the naive variant), then the tiled rasteriser with
// DepthTest::Always, so that the last triangle drawn over a sample is the one it shows.
#include "hsr/painter.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <queue>
#include <tuple>

#include "hsr/render_shading.h"
#include "raster/setup.h"
#include "raster/tile_renderer.h"

namespace illum {

namespace {

// Depth space: s = (x/w, y/w, -1/w). For any perspective projection NDC z = a - b/w with b > 0
// (glm::perspective: a = (f+n)/(f-n), b = 2fn/(f-n)), so this is NDC with z remapped by an
// increasing affine function: the same order along every viewing ray, planes stay planes, every
// test below means the same. But -1/w keeps float precision far from the eye, where z/w crowds
// against 1, and 1/w is what the z-buffer compares, so the two agree on close surfaces.
using Point3d = glm::dvec3;

Point3d depthSpace(const Point4& p) {
    double inverseW = 1.0 / double(p.w);
    return {double(p.x) * inverseW, double(p.y) * inverseW, -inverseW};
}

double cross2(glm::dvec2 a, glm::dvec2 b) {
    return a.x * b.y - a.y * b.x;
}

// A plane in depth space, f(s) = n.s + d, with n.z >= 0 so that f > 0 is its far side. A plane
// seen edge-on (n.z = 0) may face either way: what lies on it covers no area on screen.
struct Plane {
    glm::dvec3 n{0};
    double d = 0;
    double at(const Point3d& s) const { return glm::dot(n, s) + d; }
};

// The plane of a scene triangle, from its clip-space corners. With s = (x, y, -1) / w, n.s + d = 0
// reads n.x x + n.y y - n.z + d w = 0, linear in (x, y, -1, w), so (n, d) is the null vector of
// the corners' rows (cofactors of a 4x4 determinant with a repeated row): no division by w, and
// corners behind the eye still define it. Every piece of the triangle, clipped or split, keeps
// this plane rather than refit one to its own rounded corners.
Plane planeOf(const std::array<ClipVertex, 3>& corners) {
    glm::dvec4 r[3];
    for (int i = 0; i < 3; ++i) {
        const Point4& p = corners[i].position;
        r[i] = {p.x, p.y, -1.0, p.w};
    }
    auto minor = [&](int a, int b, int c) {
        return r[0][a] * (r[1][b] * r[2][c] - r[1][c] * r[2][b]) -
               r[0][b] * (r[1][a] * r[2][c] - r[1][c] * r[2][a]) +
               r[0][c] * (r[1][a] * r[2][b] - r[1][b] * r[2][a]);
    };
    glm::dvec4 l(minor(1, 2, 3), -minor(0, 2, 3), minor(0, 1, 3), -minor(0, 1, 2));
    if (l.z < 0)
        l = -l;
    double largest = std::max({std::abs(l.x), std::abs(l.y), std::abs(l.z), std::abs(l.w)});
    if (largest > 0)
        l /= largest;
    return {{l.x, l.y, l.z}, l.w};
}

// Corners are floats, and a corner made by a cut is rounded to float: about 1.2e-7 relative in
// each depth-space coordinate. A point within 8 times that of a plane lies on it, so mesh
// neighbours (which share corners) and the pieces of a split (which share the cut) never seem to
// cross each other's planes, while surfaces 1e-6 apart relative to 1/w are still told apart.
constexpr double kOnPlane = 1e-6;

// Which side of the plane s is on: -1 near, 0 on it, +1 far.
int side(const Plane& plane, const Point3d& s) {
    glm::dvec3 terms = glm::abs(plane.n * s);
    double magnitude = terms.x + terms.y + terms.z;
    // The second term covers cancellation in the double sum itself.
    double tolerance = kOnPlane * magnitude + 1e-12 * (magnitude + std::abs(plane.d));
    double f = plane.at(s);
    return f > tolerance ? 1 : f < -tolerance ? -1 : 0;
}

// Projections that overlap by less than this, relative to the size of their coordinates, only
// touch (an edge shared in all but rounding): no sample can tell the order.
constexpr double kTouching = 1e-7;

enum class State : std::uint8_t { Pending, Drawn, Replaced };

// Cells of a screen grid, inclusive (the grid is at most 512 cells a side).
struct CellRange {
    std::int16_t x0, y0, x1, y1;
};

// What a scan reads of every triangle it meets, in one cache line: the scan is bound by memory.
struct alignas(64) Bounds {
    double minX, maxX, minY, maxY, minZ, maxZ; // in depth space
    CellRange cells;
    State state = State::Pending;
};

// The rest of a triangle waiting to be drawn.
struct Item {
    ClipTriangle triangle;
    Point3d s[3]; // corners in depth space
    Plane plane;  // of the scene triangle it is (part of)
    // Where its scan for conflicts stopped: everything before passed the tests against it, and
    // stays passed, since triangles never change (pieces are new triangles).
    int cursorX = 0, cursorY = 0;
    std::uint32_t cursorEntry = 0;
    bool onStack = false; // moved ahead of the triangle below it on the stack

    void restartScan(const CellRange& cells) {
        cursorX = cells.x0, cursorY = cells.y0, cursorEntry = 0;
    }
};

// True if one of a's edge lines has all of b outside it or within `slack` of it.
bool separatedByEdgeOf(const Item& a, const Item& b, double slack) {
    double area = cross2(glm::dvec2(a.s[1] - a.s[0]), glm::dvec2(a.s[2] - a.s[0]));
    if (area == 0)
        return false;
    const double inward = area > 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i) {
        glm::dvec2 from(a.s[i]), edge = glm::dvec2(a.s[(i + 1) % 3]) - from;
        double reach = slack * glm::length(edge);
        bool separated = true;
        for (int j = 0; j < 3 && separated; ++j)
            separated = inward * cross2(edge, glm::dvec2(b.s[j]) - from) <= reach;
        if (separated)
            return true;
    }
    return false;
}

// Test 5: the two projected triangles share interior (separating axes: for two convex polygons
// in the plane, one of their edges separates them if anything does).
bool projectionsOverlap(const Item& a, const Bounds& aBounds, const Item& b,
                        const Bounds& bBounds) {
    double extent = 1;
    for (const Bounds* t : {&aBounds, &bBounds})
        extent = std::max(
            {extent, std::abs(t->minX), std::abs(t->maxX), std::abs(t->minY), std::abs(t->maxY)});
    double slack = kTouching * extent;
    return !separatedByEdgeOf(a, b, slack) && !separatedByEdgeOf(b, a, slack);
}

// Screen boxes in a uniform grid over the viewport (NDC x, y in [-1, 1]), so that looking for what
// may overlap a triangle looks only near it. Boxes reaching past the viewport are clamped to its
// border cells; clamping keeps overlapping intervals overlapping, so an overlapping pair always
// shares a cell.
class BoxGrid {
public:
    static constexpr int kMaxSide = 512;

    explicit BoxGrid(int side) : m_side(side), m_cells(std::size_t(side) * side) {}

    CellRange range(const Bounds& t) const {
        return {cell(t.minX), cell(t.minY), cell(t.maxX), cell(t.maxY)};
    }

    // A triangle in a cell, with the first cell of its range: enough to skip a pair that is
    // tested in another cell without reading the triangle.
    struct Entry {
        std::uint32_t id;
        std::int16_t x0, y0;
    };

    void insert(std::uint32_t id, const CellRange& r) {
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x)
                at(x, y).push_back({id, r.x0, r.y0});
    }
    std::vector<Entry>& at(int x, int y) { return m_cells[std::size_t(y) * m_side + x]; }

private:
    std::int16_t cell(double v) const {
        double c = std::floor((std::clamp(v, -1.0, 1.0) + 1) * 0.5 * m_side);
        return std::int16_t(std::min(int(c), m_side - 1));
    }

    int m_side;
    std::vector<std::vector<Entry>> m_cells;
};

// The cut of edge (far, near) by a plane with values gFar > 0 > gNear there, g = w f(s), which is
// linear along the clip-space edge. Computed from the far end, in double, then rounded: an edge
// two triangles share is cut at the same point for both, and the rounding is relative to the
// cut point alone, well within kOnPlane of the plane.
ClipVertex cutEdge(const ClipVertex& far, const ClipVertex& near, double gFar, double gNear) {
    double t = gFar / (gFar - gNear);
    glm::dvec4 a(far.position), b(near.position);
    glm::dvec3 baryA(far.bary), baryB(near.bary);
    return {Point4(a + t * (b - a)), glm::vec3(baryA + t * (baryB - baryA))};
}

// Newell, Newell & Sancha 1972. Pending triangles come farthest maxZ first, from the input
// sorted once and a heap of pieces made by splits; a stack holds the chain of triangles moved
// ahead of the one below them.
class DepthSorter {
public:
    explicit DepthSorter(Viewport viewport) : m_viewport(viewport) {}

    void reserve(std::size_t count) {
        m_items.reserve(count);
        m_bounds.reserve(count);
    }

    // Adds a clipped triangle; false if setup would drop it (no area after snapping, or off
    // screen): it can hide nothing, so it need not be ordered.
    bool add(const ClipTriangle& t, const Plane& plane) {
        const auto& c = t.corners;
        if (!setupTriangle(c[0], c[1], c[2], m_viewport, t.mesh, t.triangle))
            return false;
        Item& item = m_items.emplace_back();
        item.triangle = t;
        item.plane = plane;
        for (int i = 0; i < 3; ++i)
            item.s[i] = depthSpace(c[i].position);
        Bounds& b = m_bounds.emplace_back();
        std::tie(b.minX, b.maxX) = std::minmax({item.s[0].x, item.s[1].x, item.s[2].x});
        std::tie(b.minY, b.maxY) = std::minmax({item.s[0].y, item.s[1].y, item.s[2].y});
        std::tie(b.minZ, b.maxZ) = std::minmax({item.s[0].z, item.s[1].z, item.s[2].z});
        if (m_grid) {
            auto id = std::uint32_t(m_items.size() - 1);
            index(id);
            m_pieces.push({b.maxZ, id});
        }
        return true;
    }

    // Drawing order of everything added; at most splitBudget splits.
    std::vector<ClipTriangle> run(std::int64_t splitBudget, DepthSortCounts& counts, Stats& stats);

private:
    static constexpr std::uint32_t kNone = ~0u;

    // Q hides part of P although P is to be drawn first; what could be done about it.
    struct Conflict {
        std::uint32_t q;
        bool moveQ;       // Q lies behind P: draw Q first
        bool qPlaneCutsP; // P has corners on both sides of Q's plane
        bool pPlaneCutsQ;
    };
    // Split `target` by the plane of `by`.
    struct Cut {
        std::uint32_t target = kNone, by = kNone;
    };
    struct StackEntry {
        std::uint32_t id;
        Cut cut; // a split that would break the order between this entry and the one below
    };
    struct Farthest {
        double maxZ;
        std::uint32_t id; // ties: input order first (pieces come after all inputs)
        bool operator<(const Farthest& o) const {
            return maxZ < o.maxZ || (maxZ == o.maxZ && id > o.id);
        }
    };

    void index(std::uint32_t id) {
        Bounds& b = m_bounds[id];
        b.cells = m_grid->range(b);
        m_items[id].restartScan(b.cells);
        m_grid->insert(id, b.cells);
    }
    std::optional<std::uint32_t> nextFarthest();
    std::optional<Conflict> findConflict(std::uint32_t p, DepthSortCounts& counts);
    std::optional<Conflict> compare(std::uint32_t p, std::uint32_t q) const;
    void compact(int x, int y);
    Cut cutFor(std::uint32_t p, const Conflict& c) const;
    bool split(std::uint32_t target, Plane plane);
    void draw(std::uint32_t id, std::vector<ClipTriangle>& out);
    void push(std::uint32_t id, Cut cut) {
        m_items[id].onStack = true;
        m_stack.push_back({id, cut});
    }
    bool pending(std::uint32_t id) const { return m_bounds[id].state == State::Pending; }

    Viewport m_viewport;
    std::vector<Item> m_items;
    std::vector<Bounds> m_bounds; // parallel to m_items
    std::optional<BoxGrid> m_grid;
    std::vector<Farthest> m_sorted; // the input, farthest first
    std::size_t m_nextSorted = 0;
    std::priority_queue<Farthest> m_pieces;
    std::vector<StackEntry> m_stack;
};

std::optional<std::uint32_t> DepthSorter::nextFarthest() {
    while (m_nextSorted < m_sorted.size() && !pending(m_sorted[m_nextSorted].id))
        ++m_nextSorted;
    while (!m_pieces.empty() && !pending(m_pieces.top().id))
        m_pieces.pop();
    const bool haveSorted = m_nextSorted < m_sorted.size();
    if (!m_pieces.empty() && (!haveSorted || m_sorted[m_nextSorted] < m_pieces.top()))
        return m_pieces.top().id;
    if (haveSorted)
        return m_sorted[m_nextSorted].id;
    return std::nullopt;
}

std::optional<DepthSorter::Conflict> DepthSorter::compare(std::uint32_t p, std::uint32_t q) const {
    const Item& pItem = m_items[p];
    const Item& qItem = m_items[q];
    int pSide[3], qSide[3]; // P's corners against Q's plane, Q's against P's
    for (int i = 0; i < 3; ++i) {
        pSide[i] = side(qItem.plane, pItem.s[i]);
        qSide[i] = side(pItem.plane, qItem.s[i]);
    }
    auto all = [](const int* sides, auto pred) {
        return pred(sides[0]) && pred(sides[1]) && pred(sides[2]);
    };
    auto farOrOn = [](int s) { return s >= 0; };
    auto nearOrOn = [](int s) { return s <= 0; };
    const bool pFar = all(pSide, farOrOn), pNear = all(pSide, nearOrOn);
    const bool qFar = all(qSide, farOrOn), qNear = all(qSide, nearOrOn);
    // Test 3: P wholly beyond Q's plane. Test 4: Q wholly on the eye's side of P's plane.
    if (pFar || qNear)
        return std::nullopt;
    if (!projectionsOverlap(pItem, m_bounds[p], qItem, m_bounds[q]))
        return std::nullopt;
    return Conflict{q, qFar || pNear, !pFar && !pNear, !qFar && !qNear};
}

// Removes drawn and replaced triangles from a cell, moving the scan cursors that point into it.
void DepthSorter::compact(int x, int y) {
    std::vector<BoxGrid::Entry>& cell = m_grid->at(x, y);
    auto kept = [&](const BoxGrid::Entry& e) { return pending(e.id); };
    for (const StackEntry& e : m_stack) {
        Item& item = m_items[e.id];
        if (item.cursorX == x && item.cursorY == y)
            item.cursorEntry =
                std::uint32_t(std::count_if(cell.begin(), cell.begin() + item.cursorEntry, kept));
    }
    std::erase_if(cell, [&](const BoxGrid::Entry& e) { return !kept(e); });
}

// Scans P's cells from where its last scan stopped, in row-major order. A pair is tested only
// in the first cell the two share (the corner of their ranges' overlap), so once.
std::optional<DepthSorter::Conflict> DepthSorter::findConflict(std::uint32_t p,
                                                               DepthSortCounts& counts) {
    Item& pItem = m_items[p]; // nothing is added during a scan, so these stay valid
    const Bounds& pBounds = m_bounds[p];
    const CellRange r = pBounds.cells;
    for (int y = pItem.cursorY; y <= r.y1; ++y) {
        for (int x = y == pItem.cursorY ? pItem.cursorX : r.x0; x <= r.x1; ++x) {
            std::vector<BoxGrid::Entry>& cell = m_grid->at(x, y);
            std::size_t gone = 0;
            const std::uint32_t first =
                x == pItem.cursorX && y == pItem.cursorY ? pItem.cursorEntry : 0;
            for (std::uint32_t i = first; i < cell.size(); ++i) {
                const BoxGrid::Entry& e = cell[i];
                if (x != std::max(r.x0, e.x0) || y != std::max(r.y0, e.y0))
                    continue;
                const std::uint32_t q = e.id;
                const Bounds& qBounds = m_bounds[q];
                if (qBounds.state != State::Pending) {
                    ++gone;
                    continue;
                }
                if (q == p)
                    continue;
                // Q wholly nearer than P cannot be hidden by it; tests 1 and 2: boxes disjoint.
                if (qBounds.maxZ <= pBounds.minZ || pBounds.maxX <= qBounds.minX ||
                    qBounds.maxX <= pBounds.minX || pBounds.maxY <= qBounds.minY ||
                    qBounds.maxY <= pBounds.minY)
                    continue;
                ++counts.pairsTested;
                if (std::optional<Conflict> found = compare(p, q)) {
                    pItem.cursorX = x, pItem.cursorY = y, pItem.cursorEntry = i;
                    return found;
                }
            }
            pItem.cursorX = x + 1, pItem.cursorY = y, pItem.cursorEntry = 0;
            // Drawn and replaced triangles leave a cell lazily, once they are half of it.
            if (2 * gone > cell.size() - first)
                compact(x, y);
        }
        pItem.cursorX = r.x0, pItem.cursorY = y + 1;
    }
    return std::nullopt;
}

DepthSorter::Cut DepthSorter::cutFor(std::uint32_t p, const Conflict& c) const {
    if (c.qPlaneCutsP && c.pPlaneCutsQ) {
        // Cut the smaller on screen: a floor cut by the plane of every small triangle that dips
        // into it would fall into long slivers, each with T-junctions where it meets its
        // neighbours (which the rasteriser's snapping can open into hairline cracks).
        auto area = [&](std::uint32_t id) {
            const Bounds& t = m_bounds[id];
            return (t.maxX - t.minX) * (t.maxY - t.minY);
        };
        return area(c.q) < area(p) ? Cut{c.q, p} : Cut{p, c.q};
    }
    return c.qPlaneCutsP ? Cut{p, c.q} : c.pPlaneCutsQ ? Cut{c.q, p} : Cut{};
}

bool DepthSorter::split(std::uint32_t target, Plane plane) {
    const Item parent = m_items[target]; // a copy: adding pieces grows m_items
    int sides[3];
    double g[3];
    for (int i = 0; i < 3; ++i) {
        sides[i] = side(plane, parent.s[i]);
        g[i] = plane.at(parent.s[i]) * double(parent.triangle.corners[i].position.w);
    }
    // Walk the boundary in order: each side's polygon keeps the parent's winding, so the pieces
    // face the way it does. A triangle cut by a line leaves at most 4 corners on a side.
    std::array<ClipVertex, 4> farSide, nearSide;
    int nFar = 0, nNear = 0;
    for (int i = 0; i < 3; ++i) {
        int j = (i + 1) % 3;
        const ClipVertex& a = parent.triangle.corners[i];
        const ClipVertex& b = parent.triangle.corners[j];
        if (sides[i] >= 0)
            farSide[nFar++] = a;
        if (sides[i] <= 0)
            nearSide[nNear++] = a;
        if (sides[i] * sides[j] < 0) {
            ClipVertex x = sides[i] > 0 ? cutEdge(a, b, g[i], g[j]) : cutEdge(b, a, g[j], g[i]);
            farSide[nFar++] = x;
            nearSide[nNear++] = x;
        }
    }
    if (nFar < 3 || nNear < 3)
        return false; // the plane does not cross it after all
    m_bounds[target].state = State::Replaced;
    if (parent.onStack) {
        // The chain below it still holds; what was moved ahead of it now faces its pieces anew.
        auto at = std::find_if(m_stack.begin(), m_stack.end(),
                               [&](const StackEntry& e) { return e.id == target; });
        for (auto e = at; e != m_stack.end(); ++e) {
            m_items[e->id].onStack = false;
            m_items[e->id].restartScan(m_bounds[e->id].cells);
        }
        m_stack.erase(at, m_stack.end());
    }
    // Scans already under way need not look back for the pieces. A piece lies inside its
    // parent with the parent's plane, so against any P it passes every test the parent passed;
    // and its range of cells lies inside the parent's, so the first cell it shares with P comes
    // no earlier in P's scan than the parent's did (and within that cell it was added last).
    for (const auto& [polygon, n] : {std::pair{&farSide, nFar}, std::pair{&nearSide, nNear}})
        for (int k = 1; k + 1 < n; ++k)
            add({{(*polygon)[0], (*polygon)[k], (*polygon)[k + 1]},
                 parent.triangle.mesh,
                 parent.triangle.triangle},
                parent.plane);
    return true;
}

void DepthSorter::draw(std::uint32_t id, std::vector<ClipTriangle>& out) {
    Item& item = m_items[id];
    m_bounds[id].state = State::Drawn;
    out.push_back(item.triangle);
    if (item.onStack) {
        item.onStack = false;
        m_stack.pop_back(); // only the top of the stack is ever drawn
    }
}

std::vector<ClipTriangle> DepthSorter::run(std::int64_t splitBudget, DepthSortCounts& counts,
                                           Stats& stats) {
    StageTimer timer;
    // About two triangles per cell if they were spread evenly; they rarely are.
    const int side = std::clamp(int(std::sqrt(double(m_items.size()) / 2)), 1, BoxGrid::kMaxSide);
    m_grid.emplace(side);
    m_sorted.reserve(m_items.size());
    for (std::uint32_t id = 0; id < m_items.size(); ++id) {
        index(id);
        m_sorted.push_back({m_bounds[id].maxZ, id});
    }
    std::sort(m_sorted.begin(), m_sorted.end(),
              [](const Farthest& a, const Farthest& b) { return b < a; });
    stats.addStage("sort", timer.ms());

    timer = StageTimer();
    double splitMs = 0;
    std::vector<ClipTriangle> out;
    out.reserve(m_items.size());
    for (;;) {
        // P: the top of the stack, else the pending triangle that reaches farthest.
        std::uint32_t p;
        if (!m_stack.empty()) {
            p = m_stack.back().id;
        } else if (std::optional<std::uint32_t> farthest = nextFarthest()) {
            p = *farthest;
        } else {
            break;
        }
        std::optional<Conflict> c = findConflict(p, counts);
        if (!c) {
            draw(p, out);
            continue;
        }
        const Cut pairCut = cutFor(p, *c);
        if (c->moveQ && !m_items[c->q].onStack) {
            if (m_stack.empty())
                push(p, {});
            push(c->q, pairCut);
            ++counts.moves;
            continue;
        }
        // P and Q interpenetrate (no order between them: each plane cuts the other), or Q was
        // already moved ahead in this chain: a cycle. Cut one triangle of the cycle by the plane
        // of its neighbour in it, where that plane crosses it. For three triangles overlapping
        // pairwise on screen such a cut always exists: were each wholly on one side of the other
        // two's planes, those sides would put their overlaps in disjoint regions of the screen.
        Cut cut = pairCut;
        if (cut.target == kNone && m_items[c->q].onStack) {
            auto at = std::find_if(m_stack.begin(), m_stack.end(),
                                   [&](const StackEntry& e) { return e.id == c->q; });
            for (++at; at != m_stack.end() && cut.target == kNone; ++at)
                cut = at->cut;
        }
        if (cut.target != kNone && counts.splits < splitBudget) {
            StageTimer splitTimer;
            bool done = split(cut.target, m_items[cut.by].plane);
            splitMs += splitTimer.ms();
            if (done) {
                ++counts.splits;
                continue;
            }
        }
        // No plane of the cycle cuts a triangle of it, or the budget is spent: draw P as it is.
        ++counts.fallbacks;
        draw(p, out);
    }
    stats.addStage("depth order", timer.ms() - splitMs);
    stats.addStage("split", splitMs);
    return out;
}

bool sameCorners(const ClipTriangle& a, const ClipTriangle& b) {
    for (int i = 0; i < 3; ++i)
        if (a.corners[i].position != b.corners[i].position)
            return false;
    return true;
}

// Clips a scene triangle for setup, counting it as clipped or culled as assembleTriangles would.
void clipCounted(const ClipTriangle& t, Viewport viewport, const DepthPlanes& depth,
                 std::vector<ClipTriangle>& out, Stats& stats) {
    std::size_t before = out.size();
    if (!clipForSetup(t, viewport, depth, out)) {
        ++stats.trianglesCulled;
        return;
    }
    if (out.size() != before + 1 || !sameCorners(out.back(), t))
        ++stats.trianglesClipped;
}

// Draws triangles in the order given, each over the last (DepthTest::Always).
Image drawInOrder(const std::vector<ClipTriangle>& triangles, const Scene& scene,
                  const DepthPlanes& depth, const SurfaceShader& shader,
                  const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const Viewport viewport{options.width, options.height};
    const TileGrid grid(viewport, kTileSize);
    // The triangles are already clipped (and maybe split): count the scene's triangles as in.
    Stats assembly;
    const BinnedTriangles binned =
        assembleTriangles(triangles, viewport, depth, grid, threadCount(options), assembly);
    stats.trianglesIn += std::int64_t(scene.triangleCount());
    stats.trianglesClipped += assembly.trianglesClipped;
    stats.trianglesCulled += assembly.trianglesCulled;
    stats.trianglesRasterized += assembly.trianglesRasterized;
    stats.addStage("setup, bin", timer.ms());
    return renderTiles(binned, grid, DepthTest::Always,
                       CameraRays(scene.camera, options.width, options.height), shader, options,
                       stats);
}

} // namespace

DepthSorted depthSort(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                      const DepthPlanes& depth, Stats& stats) {
    StageTimer timer;
    DepthSorter sorter(viewport);
    sorter.reserve(triangles.size() + triangles.size() / 8); // room for a few pieces
    std::vector<ClipTriangle> pieces;
    for (const ClipTriangle& t : triangles) {
        pieces.clear();
        Stats counted;
        clipCounted(t, viewport, depth, pieces, counted);
        const Plane plane = planeOf(t.corners);
        bool kept = false;
        for (const ClipTriangle& piece : pieces)
            kept |= sorter.add(piece, plane);
        stats.trianglesClipped += counted.trianglesClipped;
        stats.trianglesCulled += !kept;
    }
    stats.addStage("clip", timer.ms());

    DepthSorted sorted;
    // Each split settles one pair for good, so the budget only guards against a loop nobody
    // foresaw. Meshes need a few splits per hundred triangles; a soup of 60 large triangles that
    // all cross each other needed 12 per triangle, hence the constant.
    const auto budget = 8 * std::int64_t(triangles.size()) + 65536;
    sorted.triangles = sorter.run(budget, sorted.counts, stats);
    stats.depthSortSplits += sorted.counts.splits;
    stats.depthSortFallbacks += sorted.counts.fallbacks;
    return sorted;
}

Image renderPainter(const Scene& scene, const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const RenderShading shading(scene, options);
    stats.addStage("shading setup", timer.ms());

    const auto clip = cameraVertices(scene, options, stats);

    const DepthPlanes depth = cameraPlanes(scene);
    const DepthSorted sorted =
        depthSort(clipTriangles(scene, clip), {options.width, options.height}, depth, stats);
    return drawInOrder(sorted.triangles, scene, depth, shading.shader(), options, stats);
}

Image renderPainterNaive(const Scene& scene, const RenderOptions& options, Stats& stats) {
    StageTimer timer;
    const RenderShading shading(scene, options);
    stats.addStage("shading setup", timer.ms());

    const auto clip = cameraVertices(scene, options, stats);

    timer = StageTimer();
    const Viewport viewport{options.width, options.height};
    const DepthPlanes depth = cameraPlanes(scene);
    std::vector<ClipTriangle> triangles;
    for (const ClipTriangle& t : clipTriangles(scene, clip))
        clipCounted(t, viewport, depth, triangles, stats);
    stats.addStage("clip", timer.ms());

    timer = StageTimer();
    // The centroid's NDC z, farthest first. NDC z is increasing and affine in -1/w (see
    // depthSpace), so the mean of -1/w orders triangles exactly as the mean of z/w would.
    std::vector<std::pair<double, std::uint32_t>> keys(triangles.size());
    for (std::uint32_t i = 0; i < triangles.size(); ++i) {
        double sum = 0;
        for (const ClipVertex& v : triangles[i].corners)
            sum -= 1.0 / double(v.position.w);
        keys[i] = {sum / 3, i};
    }
    // Ties by input order, as a stable sort would.
    std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) {
        return a.first > b.first || (a.first == b.first && a.second < b.second);
    });
    std::vector<ClipTriangle> ordered;
    ordered.reserve(triangles.size());
    for (const auto& key : keys)
        ordered.push_back(triangles[key.second]);
    stats.addStage("sort", timer.ms());

    return drawInOrder(ordered, scene, depth, shading.shader(), options, stats);
}

} // namespace illum
