// Polygons into triangles by ear clipping in the polygon's own plane (Newell's normal).
// In: a face's corners in order, in 3D, any number from 3. Out: triangles as corner indices,
// wound as the polygon is, and what kind of polygon it turned out to be.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/types.h"

namespace illum {

/// What triangulating one polygon found.
enum class PolygonKind {
    Simple,      // every triangle an ear: they tile the polygon exactly, none outside, no overlap
    NoArea,      // every corner on one line
    Crossed,     // edges cross or touch (no ear was left before the end, or lobes that cancel
                 // leave Newell's normal zero: then the fan from corner 0); cut all the same
    TooIntricate // the test budget ran out; `out` holds only the triangles cut so far
};

struct PolygonTriangulation {
    PolygonKind kind = PolygonKind::Simple;
    std::uint64_t tests = 0; // corner-in-triangle tests made, the work it took
};

/// Ear clipping (Meisters 1975; Eberly, "Triangulation by Ear Clipping"), reusing its scratch
/// memory from one polygon to the next.
class PolygonTriangulator {
public:
    /// Appends the triangles of the polygon `corners` to `out`, as indices into `corners`.
    /// A convex polygon gives the fan from corner 0, (0,1,2), (0,2,3), ..., in that order.
    /// Duplicate corners and zero-width spikes are skipped; collinear corners are kept (they
    /// become corners of the triangles beside them, so no T-junction is made). Stops after
    /// `maxTests` corner-in-triangle tests (a convex polygon needs none).
    PolygonTriangulation triangulate(std::span<const Point3> corners,
                                     std::vector<std::array<std::uint32_t, 3>>& out,
                                     std::uint64_t maxTests = UINT64_MAX);

private:
    static PolygonTriangulation cancellingLobes(std::span<const Point3> corners,
                                                std::vector<std::array<std::uint32_t, 3>>& out);
    bool isEar(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint64_t& tests);
    void unlink(std::uint32_t i);
    void listReflexCorners();
    void delist(std::uint32_t i);
    std::uint32_t column(double x) const;
    std::uint32_t row(double y) const;

    std::vector<glm::dvec2> m_points;
    std::vector<std::uint32_t> m_prev, m_next;
    // The reflex corners in a grid of about one a cell over the polygon's box, so that the
    // corners an ear might hold are found in the cells the ear's triangle touches, a few for an
    // ear however thin and slanted; a corner leaves its cell when it is cut or turns convex.
    // Cell c holds m_cellCorners[m_cellStart[c], m_cellStart[c] + m_cellCount[c]).
    std::vector<std::uint32_t> m_cellStart, m_cellCount, m_cellCorners, m_cellOf, m_slotOf;
    glm::dvec2 m_gridLow{0}, m_gridScale{0};
    std::uint32_t m_columns = 1, m_rows = 1, m_listed = 0;
};

/// The most corner-in-triangle tests ear clipping may make for one model file (a few seconds);
/// a face that would need more is refused at its place in the file. A convex face needs none.
inline constexpr std::uint64_t kMaxTriangulationTests = 200'000'000;

/// A model file's faces split one after another under one budget of kMaxTriangulationTests,
/// the first face of each kind of trouble kept for the file's warnings. `place` is the loader's
/// own (a line, a byte offset), handed back in those warnings.
class FaceSplitter {
public:
    /// Appends the triangles of the polygon `corners` to `out` as indices into `corners` (a
    /// triangle as it is; none for a face without area, which the warnings count); false where
    /// the file's budget ran out.
    bool split(std::span<const Point3> corners, std::vector<std::array<std::uint32_t, 3>>& out,
               std::size_t place);

    struct Warning {
        std::size_t place; // of the first such face
        std::string message;
    };
    /// One warning for each kind of trouble met: crossed faces, faces without area.
    std::vector<Warning> warnings() const;

    /// Why split() refused a face of `corners` corners.
    static std::string tooIntricate(std::size_t corners);

private:
    PolygonTriangulator m_triangulator;
    std::uint64_t m_testsLeft = kMaxTriangulationTests;
    struct Noted {
        std::uint64_t count = 0;
        std::size_t place = 0;
    } m_crossed, m_noArea;
};

/// Newell's normal of a polygon: twice its vector area (its length is twice the area of a planar
/// polygon), in double, computed about corner 0 so that a far-off polygon keeps its precision.
glm::dvec3 newellNormal(std::span<const Point3> corners);

} // namespace illum
