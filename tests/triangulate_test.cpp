// Ear clipping: L, U, spiral and star polygons, in tilted planes and either winding, split into
// triangles that tile them exactly (areas against the closed forms, none outside, none
// overlapping); convex faces as the fan from corner 0; collinear, duplicate and crossed corners.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "scene/triangulate.h"

namespace illum {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;
using Polygon2 = std::vector<glm::dvec2>;

double orient(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

double signedArea(const Polygon2& polygon) {
    double twice = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i)
        twice += orient({0, 0}, polygon[i], polygon[(i + 1) % polygon.size()]);
    return twice / 2;
}

// The polygon's corners in a plane tilted away from every axis and far from the origin, so that
// nothing depends on the projection being onto a coordinate plane.
std::vector<Point3> inTiltedPlane(const Polygon2& polygon) {
    const glm::dvec3 e1 = glm::normalize(glm::dvec3(1, 0.3, -0.2));
    const glm::dvec3 e2 = glm::normalize(glm::cross(glm::dvec3(0.2, 0.4, 1), e1));
    const glm::dvec3 origin(100, -50, 25);
    std::vector<Point3> corners;
    for (glm::dvec2 p : polygon)
        corners.push_back(Point3(origin + p.x * e1 + p.y * e2));
    return corners;
}

// The polygon in the plane z = 0, its coordinates exact.
std::vector<Point3> inPlaneZ(const Polygon2& polygon) {
    std::vector<Point3> corners;
    for (glm::dvec2 p : polygon)
        corners.push_back(Point3(float(p.x), float(p.y), 0));
    return corners;
}

bool pointInPolygon(glm::dvec2 q, const Polygon2& polygon) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const glm::dvec2 a = polygon[i], b = polygon[j];
        if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x)
            inside = !inside;
    }
    return inside;
}

bool properlyCross(glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 q1, glm::dvec2 q2) {
    return orient(p1, p2, q1) * orient(p1, p2, q2) < 0 &&
           orient(q1, q2, p1) * orient(q1, q2, p2) < 0;
}

// Whether the interiors of two counter-clockwise triangles meet: no edge of either separates
// them (the separating axis theorem), with a margin for the rounding of a shared edge.
bool overlap(const std::array<glm::dvec2, 3>& s, const std::array<glm::dvec2, 3>& t,
             double margin) {
    for (const auto* a : {&s, &t}) {
        const auto& other = a == &s ? t : s;
        for (int e = 0; e < 3; ++e) {
            const glm::dvec2 p = (*a)[e], q = (*a)[(e + 1) % 3];
            bool separated = true;
            for (glm::dvec2 r : other)
                separated = separated && orient(p, q, r) <= margin * glm::length(q - p);
            if (separated)
                return false;
        }
    }
    return true;
}

// Triangulates `polygon` (counter-clockwise, simple) in a tilted plane, both ways round, and
// checks that its triangles tile it: each wound as the polygon, inside it, none overlapping
// another, their areas summing to `area`.
// `tilted` false puts it in the plane z = 0, where collinear corners stay exactly collinear.
void expectTiles(const Polygon2& polygon, double area, bool tilted = true) {
    ASSERT_NEAR(signedArea(polygon), area, 1e-9 * area) << "the test's own polygon";
    for (bool reversed : {false, true}) {
        SCOPED_TRACE(reversed ? "clockwise" : "counter-clockwise");
        Polygon2 corners2 = polygon;
        if (reversed)
            std::reverse(corners2.begin(), corners2.end());
        const double sign = reversed ? -1 : 1;
        Triangles triangles;
        PolygonTriangulator triangulator;
        PolygonTriangulation result = triangulator.triangulate(
            tilted ? inTiltedPlane(corners2) : inPlaneZ(corners2), triangles);
        EXPECT_EQ(result.kind, PolygonKind::Simple);
        EXPECT_EQ(triangles.size(), polygon.size() - 2);
        double sum = 0;
        std::vector<std::array<glm::dvec2, 3>> flat;
        const double scale = std::sqrt(area);
        for (const auto& t : triangles) {
            const std::array<glm::dvec2, 3> p = {corners2[t[0]], corners2[t[1]], corners2[t[2]]};
            const double twice = sign * orient(p[0], p[1], p[2]);
            EXPECT_GT(twice, 0) << "a triangle wound against the polygon, or without area";
            sum += twice / 2;
            const glm::dvec2 centre = (p[0] + p[1] + p[2]) / 3.0;
            EXPECT_TRUE(pointInPolygon(centre, polygon)) << "a triangle outside the polygon";
            for (int e = 0; e < 3; ++e)
                for (std::size_t i = 0; i < polygon.size(); ++i)
                    EXPECT_FALSE(properlyCross(p[e], p[(e + 1) % 3], polygon[i],
                                               polygon[(i + 1) % polygon.size()]))
                        << "a triangle edge crosses the outline";
            flat.push_back(reversed ? std::array{p[0], p[2], p[1]} : p);
        }
        for (std::size_t i = 0; i < flat.size(); ++i)
            for (std::size_t j = i + 1; j < flat.size(); ++j)
                EXPECT_FALSE(overlap(flat[i], flat[j], 1e-6 * scale))
                    << "triangles " << i << " and " << j << " overlap";
        EXPECT_NEAR(sum, area, 1e-6 * area);
    }
}

TEST(Triangulate, LShapeKeepsItsNotch) {
    // A 2 x 2 square less its top-right unit square: area 3, where a fan from corner 0 would
    // also fill the notch (area 4).
    expectTiles({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 3);
    // The same L started at its reflex corner: corner 0 sees no triangle a fan could make.
    expectTiles({{1, 1}, {1, 2}, {0, 2}, {0, 0}, {2, 0}, {2, 1}}, 3);
}

TEST(Triangulate, UShape) {
    // A 3 x 3 square less the 1 x 2 slot cut down into its middle: 9 - 2 = 7.
    expectTiles({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, 7);
}

TEST(Triangulate, StarWithManyPoints) {
    // 2n corners on radii R and r, alternately, pi / n apart: 2n triangles about the centre of
    // area R r sin(pi / n) / 2 each, n R r sin(pi / n) in all.
    for (int n : {5, 12, 40}) {
        SCOPED_TRACE(n);
        const double R = 3, r = 1.2;
        Polygon2 star;
        for (int i = 0; i < 2 * n; ++i) {
            const double angle = std::numbers::pi * i / n, radius = i % 2 ? r : R;
            star.push_back({radius * std::cos(angle), radius * std::sin(angle)});
        }
        expectTiles(star, n * R * r * std::sin(std::numbers::pi / n));
    }
}

TEST(Triangulate, SpiralBand) {
    // Three turns of a band between radii a + b t and a + b t - w at angles t, sampled every
    // 2 pi / 40: out along the outer edge, back along the inner. Between neighbouring rays it is
    // the outer triangle about the centre less the inner one: sin(dt) (R0 R1 - r0 r1) / 2.
    const double a = 1, b = 0.5, w = 0.8, dt = 2 * std::numbers::pi / 40;
    const int steps = 120;
    Polygon2 outer, inner;
    double area = 0;
    for (int k = 0; k <= steps; ++k) {
        const double t = k * dt, R = a + b * t, r = R - w;
        outer.push_back({R * std::cos(t), R * std::sin(t)});
        inner.push_back({r * std::cos(t), r * std::sin(t)});
        if (k < steps) {
            const double R1 = a + b * (t + dt), r1 = R1 - w;
            area += std::sin(dt) * (R * R1 - r * r1) / 2;
        }
    }
    Polygon2 spiral = outer;
    spiral.insert(spiral.end(), inner.rbegin(), inner.rend());
    expectTiles(spiral, area);
}

TEST(Triangulate, ConvexFaceIsTheFanFromCornerZero) {
    // As OBJ readers have always split convex faces, and without a single containment test.
    Polygon2 hexagon;
    for (int i = 0; i < 6; ++i)
        hexagon.push_back({std::cos(i * std::numbers::pi / 3), std::sin(i * std::numbers::pi / 3)});
    Triangles triangles;
    PolygonTriangulator triangulator;
    PolygonTriangulation result = triangulator.triangulate(inTiltedPlane(hexagon), triangles);
    EXPECT_EQ(result.kind, PolygonKind::Simple);
    EXPECT_EQ(triangles, (Triangles{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}}));

    // Many corners, in a plane where a float keeps them convex (their spacing far above its
    // rounding).
    Polygon2 circle;
    const std::uint32_t n = 2000;
    for (std::uint32_t i = 0; i < n; ++i)
        circle.push_back(
            {std::cos(2 * std::numbers::pi * i / n), std::sin(2 * std::numbers::pi * i / n)});
    triangles.clear();
    result = triangulator.triangulate(inPlaneZ(circle), triangles);
    EXPECT_EQ(triangles.size(), std::size_t(n - 2));
    EXPECT_EQ(triangles.back(), (std::array<std::uint32_t, 3>{0, n - 2, n - 1}));
    EXPECT_EQ(result.tests, std::uint64_t(n - 3)) << "one ear look per cut, no containment test";
}

TEST(Triangulate, CollinearCornersAreKeptWithoutSlivers) {
    // A 3 x 1 rectangle with two corners on its bottom edge and one on its top: every corner is
    // a corner of some triangle (no T-junction with the faces beside it) and no triangle is flat.
    const Polygon2 rectangle = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {1.5, 1}, {0, 1}};
    expectTiles(rectangle, 3, false);
    Triangles triangles;
    PolygonTriangulator().triangulate(inPlaneZ(rectangle), triangles);
    std::vector<bool> used(rectangle.size());
    for (const auto& t : triangles)
        for (std::uint32_t c : t)
            used[c] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), true), 7);
}

TEST(Triangulate, DuplicateCornersAndSpikesAddNothing) {
    struct Row {
        const char* name;
        Polygon2 polygon;
        double area;
        std::size_t triangles;
    };
    const Row rows[] = {
        {"repeated corner", {{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}, 1, 2},
        {"closed by repeating the first", {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}, 1, 2},
        // Out from (2, 1) to (4, 1) and straight back: a spike without width.
        {"spike", {{0, 0}, {2, 0}, {2, 1}, {4, 1}, {2, 1}, {2, 2}, {0, 2}}, 4, 3},
        // The unit square three times round (assimp's box_longline.obj is 234 times round):
        // each round is covered once, as Newell's area counts it.
        {"square three times round",
         {{0, 0},
          {1, 0},
          {1, 1},
          {0, 1},
          {0, 0},
          {1, 0},
          {1, 1},
          {0, 1},
          {0, 0},
          {1, 0},
          {1, 1},
          {0, 1}},
         3,
         6},
    };
    for (const Row& row : rows) {
        SCOPED_TRACE(row.name);
        Triangles triangles;
        PolygonTriangulation result =
            PolygonTriangulator().triangulate(inTiltedPlane(row.polygon), triangles);
        EXPECT_EQ(result.kind, PolygonKind::Simple);
        EXPECT_EQ(triangles.size(), row.triangles);
        double sum = 0;
        for (const auto& t : triangles) {
            const double twice = orient(row.polygon[t[0]], row.polygon[t[1]], row.polygon[t[2]]);
            EXPECT_GT(twice, 0);
            sum += twice / 2;
        }
        EXPECT_NEAR(sum, row.area, 1e-6);
    }
}

TEST(Triangulate, PolygonWithoutAreaGivesNoTriangles) {
    const Polygon2 rows[] = {
        {{0, 0}, {1, 0}, {2, 0}, {3, 0}}, // every corner on one line
        {{1, 1}, {1, 1}, {1, 1}, {1, 1}}, // one point four times
    };
    for (const Polygon2& polygon : rows) {
        Triangles triangles;
        EXPECT_EQ(PolygonTriangulator().triangulate(inPlaneZ(polygon), triangles).kind,
                  PolygonKind::NoArea);
        EXPECT_TRUE(triangles.empty());
    }
}

// A symmetric bow tie's lobes cancel (Newell's normal is zero), yet it has area: it is split all
// the same, the fan from corner 0, each triangle wound as its corners are, one lobe in each.
TEST(Triangulate, ABowTieWhoseLobesCancelIsSplitAllTheSame) {
    const Polygon2 bowTie = {{0, 0}, {1, 1}, {1, 0}, {0, 1}};
    Triangles triangles;
    EXPECT_EQ(PolygonTriangulator().triangulate(inPlaneZ(bowTie), triangles).kind,
              PolygonKind::Crossed);
    EXPECT_EQ(triangles, (Triangles{{0, 1, 2}, {0, 2, 3}}));
}

TEST(Triangulate, CrossedPolygonsEndWithValidTriangles) {
    // Random corners make polygons whose edges cross: there is no right answer, but the clipper
    // must end, with at most n - 2 triangles over the polygon's own corners, each wound as the
    // polygon's normal says (never a flat one).
    std::mt19937 random(12);
    std::uniform_real_distribution<double> coordinate(-1, 1);
    int crossed = 0;
    for (int trial = 0; trial < 200; ++trial) {
        Polygon2 polygon(3 + trial % 40);
        for (glm::dvec2& p : polygon)
            p = {coordinate(random), coordinate(random)};
        Triangles triangles;
        const std::vector<Point3> corners = inTiltedPlane(polygon);
        PolygonTriangulation result = PolygonTriangulator().triangulate(corners, triangles);
        crossed += result.kind == PolygonKind::Crossed;
        EXPECT_LE(triangles.size(), polygon.size() - 2);
        const glm::dvec3 normal = newellNormal(corners);
        for (const auto& t : triangles) {
            ASSERT_LT(std::max({t[0], t[1], t[2]}), polygon.size());
            const glm::dvec3 a(corners[t[0]]), b(corners[t[1]]), c(corners[t[2]]);
            EXPECT_GT(glm::dot(glm::cross(b - a, c - a), normal), 0);
        }
    }
    EXPECT_GT(crossed, 0) << "no trial reached the crossed-polygon path";
}

TEST(Triangulate, StopsAtItsTestBudget) {
    Polygon2 star;
    for (int i = 0; i < 400; ++i)
        star.push_back({(i % 2 ? 1 : 3) * std::cos(std::numbers::pi * i / 200),
                        (i % 2 ? 1 : 3) * std::sin(std::numbers::pi * i / 200)});
    Triangles triangles;
    PolygonTriangulator triangulator;
    EXPECT_EQ(triangulator.triangulate(inTiltedPlane(star), triangles, 1000).kind,
              PolygonKind::TooIntricate);
    triangles.clear();
    PolygonTriangulation result = triangulator.triangulate(inTiltedPlane(star), triangles);
    EXPECT_EQ(result.kind, PolygonKind::Simple) << "the scratch memory is reused cleanly";
    EXPECT_EQ(triangles.size(), 398u);
}

TEST(Triangulate, NewellNormalIsTwiceTheVectorArea) {
    // A 2 x 3 rectangle in the plane x = 5, wound about +x: area 6.
    const std::vector<Point3> corners = {{5, 0, 0}, {5, 2, 0}, {5, 2, 3}, {5, 0, 3}};
    const glm::dvec3 normal = newellNormal(corners);
    EXPECT_DOUBLE_EQ(normal.x, 12);
    EXPECT_DOUBLE_EQ(normal.y, 0);
    EXPECT_DOUBLE_EQ(normal.z, 0);
}

} // namespace
} // namespace illum
