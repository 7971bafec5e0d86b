// Newell, Newell & Sancha's depth sort in depth space, on a grid of screen cells, within a
// budget of steps, splits and memory; see depth_sort.h.
#include "hsr/depth_sort.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "core/memory_allowance.h"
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

// Replaced: split into pieces. LeftOver: given up on, for the depth test.
enum class State : std::uint8_t { Pending, Drawn, Replaced, LeftOver };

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
    // A triangle is listed in every cell its box touches. With about two triangles a cell a
    // mesh's triangles touch one to four cells each, but a triangle as large as the screen
    // touches all n / 2, and n of them n^2 / 2 entries (20,000 took 2 GB). So the side is halved,
    // which quarters what a large triangle takes, until the entries are at most this many a
    // triangle: memory linear in the input, whatever the overlap (one cell lists each once).
    static constexpr std::uint64_t kEntriesPerTriangle = 8;

    // A triangle in a cell, with the first cell of its range: enough to skip a pair that is
    // tested in another cell without reading the triangle.
    struct Entry {
        std::uint32_t id;
        std::int16_t x0, y0;
    };

    // The grid for these boxes, every cell's list sized to what it holds.
    explicit BoxGrid(const std::vector<Bounds>& boxes) : m_side(sideFor(boxes)) {
        m_cells.resize(std::size_t(m_side) * m_side);
        std::vector<std::uint32_t> counts(m_cells.size(), 0);
        for (const Bounds& b : boxes)
            forEachCell(range(b), [&](int x, int y) { ++counts[std::size_t(y) * m_side + x]; });
        for (std::size_t i = 0; i < m_cells.size(); ++i)
            m_cells[i].reserve(counts[i]);
    }

    CellRange range(const Bounds& t) const { return rangeAt(t, m_side); }

    void insert(std::uint32_t id, const CellRange& r) {
        forEachCell(r, [&](int x, int y) { at(x, y).push_back({id, r.x0, r.y0}); });
    }
    std::vector<Entry>& at(int x, int y) { return m_cells[std::size_t(y) * m_side + x]; }
    std::size_t cellCount() const { return m_cells.size(); }

    static std::uint64_t cellsIn(const CellRange& r) {
        return std::uint64_t(r.x1 - r.x0 + 1) * std::uint64_t(r.y1 - r.y0 + 1);
    }
    template <class F> static void forEachCell(const CellRange& r, F&& f) {
        for (int y = r.y0; y <= r.y1; ++y)
            for (int x = r.x0; x <= r.x1; ++x)
                f(x, y);
    }

private:
    static int sideFor(const std::vector<Bounds>& boxes) {
        int side = std::clamp(int(std::sqrt(double(boxes.size()) / 2)), 1, kMaxSide);
        for (; side > 1; side /= 2) {
            std::uint64_t entries = 0;
            for (const Bounds& b : boxes)
                entries += cellsIn(rangeAt(b, side));
            if (entries <= kEntriesPerTriangle * boxes.size())
                break;
        }
        return side;
    }
    static CellRange rangeAt(const Bounds& t, int side) {
        return {cell(t.minX, side), cell(t.minY, side), cell(t.maxX, side), cell(t.maxY, side)};
    }
    static std::int16_t cell(double v, int side) {
        double c = std::floor((std::clamp(v, -1.0, 1.0) + 1) * 0.5 * side);
        return std::int16_t(std::min(int(c), side - 1));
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
// ahead of the one below them. Within the budget: steps and splits are counted as they are
// spent, and what the pieces take is taken from the memory allowance as it grows.
class DepthSorter {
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

public:
    DepthSorter(Viewport viewport, const DepthSortBudget& budget)
        : m_viewport(viewport), m_budget(budget),
          m_memory(budget.bytes, budget.limitBytes, "the painter's depth sort") {}

    // What depthSortBytes counts: room for the input and an eighth more, then the run's lists.
    void reserve(std::size_t inputs) {
        m_items.reserve(inputs + inputs / 8);
        m_bounds.reserve(inputs + inputs / 8);
    }

    // Adds a clipped triangle; false if setup would drop it (no area after snapping, or off
    // screen): it can hide nothing, so it need not be ordered.
    bool add(const ClipTriangle& t, const Plane& plane) {
        const auto& c = t.corners;
        const ScreenVertex screen[3] = {
            projectVertex(c[0].position, m_viewport, DepthKey::InverseW),
            projectVertex(c[1].position, m_viewport, DepthKey::InverseW),
            projectVertex(c[2].position, m_viewport, DepthKey::InverseW)};
        ScreenTriangle unkept;
        if (!setupTriangle(unkept, screen, m_viewport, t.mesh, t.triangle))
            return false;
        m_memory.roomForOne(m_items);
        m_memory.roomForOne(m_bounds);
        Item& item = m_items.emplace_back();
        item.triangle = t;
        item.plane = plane;
        for (int i = 0; i < 3; ++i)
            item.s[i] = depthSpace(c[i].position);
        Bounds& b = m_bounds.emplace_back();
        std::tie(b.minX, b.maxX) = std::minmax({item.s[0].x, item.s[1].x, item.s[2].x});
        std::tie(b.minY, b.maxY) = std::minmax({item.s[0].y, item.s[1].y, item.s[2].y});
        std::tie(b.minZ, b.maxZ) = std::minmax({item.s[0].z, item.s[1].z, item.s[2].z});
        if (m_grid) // a piece of a split
            addPiece(std::uint32_t(m_items.size() - 1));
        return true;
    }

    // Orders everything added, `inputs` being what depthSortBytes was told.
    DepthSorted run(std::size_t inputs, Stats& stats);

    // Heap per input triangle: its copy in the input, its item and box (with an eighth more,
    // rounded up), and in the run its place in the sorted input, the stack and the output, and
    // its grid entries and cells. Reserved up front; beyond these, what grows is taken from the
    // memory allowance as it grows.
    static constexpr std::uint64_t kRunBytesPerTriangle =
        sizeof(Farthest) + sizeof(StackEntry) + sizeof(ClipTriangle) +
        BoxGrid::kEntriesPerTriangle * sizeof(BoxGrid::Entry) +
        sizeof(std::vector<BoxGrid::Entry>) + sizeof(std::uint32_t); // a cell and its count
    static constexpr std::uint64_t kBytesPerTriangle =
        sizeof(ClipTriangle) + (sizeof(Item) + sizeof(Bounds)) * 9 / 8 + 1 + kRunBytesPerTriangle;

private:
    // A piece is listed in its cells, queued by its depth, and charged what it will take to draw:
    // what the limit allows a triangle on screen and 4 bytes a tile for its bins.
    void addPiece(std::uint32_t id) {
        Bounds& b = m_bounds[id];
        b.cells = m_grid->range(b);
        m_items[id].restartScan(b.cells);
        BoxGrid::forEachCell(b.cells, [&](int x, int y) { m_memory.roomForOne(m_grid->at(x, y)); });
        m_grid->insert(id, b.cells);
        m_counts.steps += std::int64_t(BoxGrid::cellsIn(b.cells));
        m_memory.roomForOne(m_pieces);
        m_pieces.push_back({b.maxZ, id});
        std::push_heap(m_pieces.begin(), m_pieces.end());
        m_memory.take(kScreenBytesPerTriangle + 4 * tilesUnder(b));
    }
    // The screen tiles the box touches, one pixel wider on each side.
    std::uint64_t tilesUnder(const Bounds& b) const {
        auto tiles = [](double lo, double hi, int pixels) {
            auto tile = [&](double ndc, double widen) {
                double pixel = (std::clamp(ndc, -1.0, 1.0) + 1) * 0.5 * pixels + widen;
                return std::clamp(int(std::floor(pixel / kTileSize)), 0, (pixels - 1) / kTileSize);
            };
            return std::uint64_t(tile(hi, 1) - tile(lo, -1) + 1);
        };
        return tiles(b.minX, b.maxX, m_viewport.width) * tiles(b.minY, b.maxY, m_viewport.height);
    }
    std::optional<std::uint32_t> nextFarthest();
    std::optional<Conflict> findConflict(std::uint32_t p);
    std::optional<Conflict> compare(std::uint32_t p, std::uint32_t q) const;
    void compact(int x, int y);
    Cut cutFor(std::uint32_t p, const Conflict& c) const;
    bool split(std::uint32_t target, Plane plane);
    void retire(std::uint32_t id, State to, std::vector<ClipTriangle>& out);
    void draw(std::uint32_t id) { retire(id, State::Drawn, m_out.ordered); }
    void leaveOver(std::uint32_t id) { retire(id, State::LeftOver, m_out.leftOver); }
    void push(std::uint32_t id, Cut cut) {
        m_memory.roomForOne(m_stack);
        m_items[id].onStack = true;
        m_stack.push_back({id, cut});
    }
    bool pending(std::uint32_t id) const { return m_bounds[id].state == State::Pending; }
    bool outOfSteps() const { return m_counts.steps > m_budget.steps; }

    Viewport m_viewport;
    DepthSortBudget m_budget;
    MemoryAllowance m_memory;
    DepthSortCounts m_counts;
    std::vector<Item> m_items;
    std::vector<Bounds> m_bounds; // parallel to m_items
    std::optional<BoxGrid> m_grid;
    std::vector<Farthest> m_sorted; // the input, farthest first
    std::size_t m_nextSorted = 0;
    std::vector<Farthest> m_pieces; // a heap, farthest on top
    std::vector<StackEntry> m_stack;
    DepthSorted m_out;
};

std::optional<std::uint32_t> DepthSorter::nextFarthest() {
    while (m_nextSorted < m_sorted.size() && !pending(m_sorted[m_nextSorted].id))
        ++m_nextSorted;
    while (!m_pieces.empty() && !pending(m_pieces.front().id)) {
        std::pop_heap(m_pieces.begin(), m_pieces.end());
        m_pieces.pop_back();
    }
    const bool haveSorted = m_nextSorted < m_sorted.size();
    if (!m_pieces.empty() && (!haveSorted || m_sorted[m_nextSorted] < m_pieces.front()))
        return m_pieces.front().id;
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

// Removes drawn, replaced and left-over triangles from a cell, moving the scan cursors that
// point into it.
void DepthSorter::compact(int x, int y) {
    std::vector<BoxGrid::Entry>& cell = m_grid->at(x, y);
    m_counts.steps += std::int64_t(cell.size() + m_stack.size());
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
// in the first cell the two share (the corner of their ranges' overlap), so once. Stops at a
// cell's start once the steps are spent (the sort then stops too).
std::optional<DepthSorter::Conflict> DepthSorter::findConflict(std::uint32_t p) {
    Item& pItem = m_items[p]; // nothing is added during a scan, so these stay valid
    const Bounds& pBounds = m_bounds[p];
    const CellRange r = pBounds.cells;
    for (int y = pItem.cursorY; y <= r.y1; ++y) {
        for (int x = y == pItem.cursorY ? pItem.cursorX : r.x0; x <= r.x1; ++x) {
            if (outOfSteps())
                return std::nullopt;
            std::vector<BoxGrid::Entry>& cell = m_grid->at(x, y);
            std::size_t gone = 0;
            const std::uint32_t first =
                x == pItem.cursorX && y == pItem.cursorY ? pItem.cursorEntry : 0;
            m_counts.steps += std::int64_t(cell.size() - first);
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
                ++m_counts.pairsTested;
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
        m_counts.steps += std::int64_t(m_stack.size());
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

// P leaves the pending set: drawn now (in order), or left over for the depth test.
void DepthSorter::retire(std::uint32_t id, State to, std::vector<ClipTriangle>& out) {
    Item& item = m_items[id];
    m_bounds[id].state = to;
    m_memory.roomForOne(out);
    out.push_back(item.triangle);
    if (item.onStack) {
        item.onStack = false;
        m_stack.pop_back(); // only the top of the stack is ever drawn or left over
    }
}

DepthSorted DepthSorter::run(std::size_t inputs, Stats& stats) {
    StageTimer timer;
    // Clipping may have made more items than there were inputs; their share of the run's
    // lists is beyond what depthSortBytes counted.
    if (m_items.size() > inputs)
        m_memory.take((m_items.size() - inputs) * kRunBytesPerTriangle);
    m_grid.emplace(m_bounds);
    m_sorted.reserve(m_items.size());
    m_stack.reserve(m_items.size());
    m_out.ordered.reserve(m_items.size());
    for (std::uint32_t id = 0; id < m_items.size(); ++id) {
        Bounds& b = m_bounds[id];
        b.cells = m_grid->range(b);
        m_items[id].restartScan(b.cells);
        m_grid->insert(id, b.cells);
        m_counts.steps += std::int64_t(BoxGrid::cellsIn(b.cells));
        m_sorted.push_back({b.maxZ, id});
    }
    std::sort(m_sorted.begin(), m_sorted.end(),
              [](const Farthest& a, const Farthest& b) { return b < a; });
    stats.addStage("sort", timer.ms());

    timer = StageTimer();
    double splitMs = 0;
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
        std::optional<Conflict> c = findConflict(p);
        if (outOfSteps()) {
            m_counts.budgetSpent = true;
            break;
        }
        if (!c) {
            draw(p);
            continue;
        }
        const Cut pairCut = cutFor(p, *c);
        if (c->moveQ && !m_items[c->q].onStack) {
            if (m_stack.empty())
                push(p, {});
            push(c->q, pairCut);
            ++m_counts.moves;
            continue;
        }
        // P and Q interpenetrate (no order between them: each plane cuts the other), or Q was
        // already moved ahead in this chain: a cycle. Cut one triangle of the cycle by the plane
        // of its neighbour in it, where that plane crosses it. For three triangles overlapping
        // pairwise on screen such a cut always exists: were each wholly on one side of the other
        // two's planes, those sides would put their overlaps in disjoint regions of the screen.
        Cut cut = pairCut;
        if (cut.target == kNone && m_items[c->q].onStack) {
            m_counts.steps += std::int64_t(m_stack.size());
            auto at = std::find_if(m_stack.begin(), m_stack.end(),
                                   [&](const StackEntry& e) { return e.id == c->q; });
            for (++at; at != m_stack.end() && cut.target == kNone; ++at)
                cut = at->cut;
        }
        if (cut.target != kNone) {
            if (m_counts.splits >= m_budget.splits) {
                m_counts.budgetSpent = true;
                break;
            }
            StageTimer splitTimer;
            bool done = split(cut.target, m_items[cut.by].plane);
            splitMs += splitTimer.ms();
            if (done) {
                ++m_counts.splits;
                continue;
            }
        }
        // No plane of the cycle cuts a triangle of it (a longer cycle of slivers, or a cut
        // lost in rounding): P goes to the depth test rather than be drawn out of order.
        leaveOver(p);
    }
    // Past the budget, whatever is still pending goes to the depth test, in input order.
    for (const StackEntry& e : m_stack)
        m_items[e.id].onStack = false;
    m_stack.clear();
    for (std::uint32_t id = 0; id < m_items.size(); ++id)
        if (pending(id))
            leaveOver(id);
    m_counts.leftOver = std::int64_t(m_out.leftOver.size());
    stats.addStage("depth order", timer.ms() - splitMs);
    stats.addStage("split", splitMs);
    m_out.counts = m_counts;
    return std::move(m_out);
}

// The budget. Each split settles one pair for good, and a mesh needs a few splits per hundred
// triangles; but large triangles that all cross one another cut each other's pieces again and
// again (60 took 30,000 splits, 120 spent the old budget of 65,536 and 9 seconds). Steps bound
// the scans, which in a pile of n overlapping triangles read n^2 / 2 entries.
constexpr std::int64_t kSplitsPerTriangle = 4, kSplitsBase = 4096;
constexpr std::int64_t kStepsPerTriangle = 1024, kStepsBase = std::int64_t(1) << 22;

} // namespace

DepthSortBudget depthSortBudget(std::size_t triangles) {
    const auto n = std::int64_t(triangles);
    return {kSplitsPerTriangle * n + kSplitsBase, kStepsPerTriangle * n + kStepsBase};
}

std::uint64_t depthSortBytes(std::uint64_t triangles) {
    return triangles * DepthSorter::kBytesPerTriangle;
}

DepthSorted depthSort(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                      const DepthPlanes& depth, const DepthSortBudget& budget, Stats& stats) {
    StageTimer timer;
    DepthSorter sorter(viewport, budget);
    sorter.reserve(triangles.size());
    std::vector<ClipTriangle> pieces;
    for (const ClipTriangle& t : triangles) {
        pieces.clear();
        Stats counted;
        clipForSetup(t, viewport, depth, pieces, counted);
        const Plane plane = planeOf(t.corners);
        bool kept = false;
        for (const ClipTriangle& piece : pieces)
            kept |= sorter.add(piece, plane);
        stats.trianglesClipped += counted.trianglesClipped;
        stats.trianglesCulled += !kept;
    }
    stats.addStage("clip", timer.ms());

    DepthSorted sorted = sorter.run(triangles.size(), stats);
    const DepthSortCounts& counts = sorted.counts;
    stats.depthSortSteps += counts.steps;
    stats.depthSortSplits += counts.splits;
    stats.depthSortLeftOver += counts.leftOver;
    if (counts.leftOver > 0) {
        const std::string why =
            counts.budgetSpent ? "its budget for " + std::to_string(triangles.size()) +
                                     " triangles (" + std::to_string(budget.splits) + " splits, " +
                                     std::to_string(budget.steps) + " steps) ran out"
                               : "no cut could order them";
        stats.warnings.push_back("the painter's depth sort left " +
                                 std::to_string(counts.leftOver) + " of " +
                                 std::to_string(sorted.ordered.size() + sorted.leftOver.size()) +
                                 " triangles to a depth test: " + why);
    }
    return sorted;
}

} // namespace illum
