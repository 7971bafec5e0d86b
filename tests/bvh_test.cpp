// The BVH against brute force, and watertightness of closed meshes to random rays.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ray/bvh.h"
#include "ray/bvh_build.h"
#include "test_util.h"

namespace illum {
namespace {

Scene bunnyAndFriends() {
    return test::sceneFromJson(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "objects": [{"mesh": "bunny.obj", "scale": 0.1},
                  {"sphere": {"segments": 30}, "translate": [1.2, 0.3, 0], "scale": 0.5},
                  {"cube": {"size": 0.6}, "translate": [-1.2, 0.3, 0.2], "rotate": [10, 20, 30]},
                  {"plane": {"size": 6, "segments": 5}}]
    })",
                               std::string(ILLUM_SOURCE_DIR) + "/scenes/models");
}

std::optional<Hit> bruteForce(const Scene& scene, const Ray& ray, float tMin, float tMax) {
    ShearedRay sheared(ray);
    std::optional<Hit> best;
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
            const auto& t = mesh.triangles[f];
            if (auto h = intersectTriangle(sheared, mesh.positions[t[0]], mesh.positions[t[1]],
                                           mesh.positions[t[2]], tMin, tMax)) {
                best = Hit{h->t, h->bary, std::int32_t(m), std::uint32_t(f)};
                tMax = h->t;
            }
        }
    }
    return best;
}

Vector3 randomDirection(std::mt19937& random) {
    std::normal_distribution<float> normal;
    Vector3 d;
    do
        d = {normal(random), normal(random), normal(random)};
    while (glm::length(d) < 1e-3f);
    return glm::normalize(d);
}

// Every layout this CPU runs: both widths under each instruction set (core/isa.h).
std::vector<BvhLayout> runnableLayouts() {
    std::vector<BvhLayout> layouts;
    for (Isa isa : {Isa::Baseline, Isa::Avx2})
        if (cpuRuns(isa))
            for (int width : {4, 8})
                layouts.push_back({isa, width});
    return layouts;
}

TEST(Bvh, NearestHitEqualsBruteForce) {
    Scene scene = bunnyAndFriends();
    std::vector<Bvh> bvhs;
    for (BvhLayout layout : runnableLayouts()) {
        const Bvh& bvh = bvhs.emplace_back(scene, 1, layout);
        ASSERT_EQ(bvh.layout().isa, layout.isa);
        ASSERT_EQ(bvh.layout().width, layout.width);
    }
    std::mt19937 random(42);
    std::uniform_real_distribution<float> coordinate(-2, 2);
    int hits = 0;
    for (int i = 0; i < 3000; ++i) {
        Ray ray{{coordinate(random), coordinate(random) + 1, coordinate(random)},
                randomDirection(random)};
        auto expected = bruteForce(scene, ray, 0, 1e30f);
        hits += expected.has_value();
        for (const Bvh& bvh : bvhs) {
            SCOPED_TRACE(std::string(isaName(bvh.layout().isa)) + " " +
                         std::to_string(bvh.layout().width) + " wide");
            auto got = bvh.intersect(ray, 0, 1e30f);
            ASSERT_EQ(got.has_value(), expected.has_value()) << i;
            if (!got)
                continue;
            EXPECT_EQ(got->t, expected->t) << i;
            EXPECT_EQ(got->bary, expected->bary) << i;
            EXPECT_EQ(got->mesh, expected->mesh) << i;
            EXPECT_EQ(got->triangle, expected->triangle) << i;
            EXPECT_EQ(bvh.occluded(ray, 0, expected->t * 1.001f), true);
            EXPECT_EQ(bvh.occluded(ray, 0, expected->t * 0.999f), false);
        }
    }
    EXPECT_GT(hits, 500); // the test must exercise hits, not only misses
}

TEST(Bvh, ClosedMeshesAreWatertight) {
    // From points inside a closed mesh every ray must hit it, also through its edges and vertices.
    Scene scene = test::sceneFromJson(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "objects": [{"sphere": {"segments": 16}}, {"cube": {"size": 2}, "translate": [5, 0, 0], "rotate": [20, 30, 40]}]
    })");
    Bvh bvh(scene);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
    int misses = 0;
    for (int i = 0; i < 200000; ++i) {
        Point3 centre = i % 2 ? Point3(5, 0, 0) : Point3(0);
        Point3 origin = centre + Vector3(jitter(random), jitter(random), jitter(random));
        misses += !bvh.intersect({origin, randomDirection(random)}, 0, 1e30f);
    }
    EXPECT_EQ(misses, 0);
}

TEST(Bvh, RaysAimedAtSharedVerticesAndEdgesHit) {
    // The exact corners and edge midpoints of a tessellated sphere: the worst case for gaps.
    Scene scene = test::sceneFromJson(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "objects": [{"sphere": {"segments": 24}}]
    })");
    Bvh bvh(scene);
    const Mesh& mesh = scene.meshes[0];
    int misses = 0;
    for (const auto& t : mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            Point3 targets[2] = {mesh.positions[t[i]],
                                 (mesh.positions[t[i]] + mesh.positions[t[(i + 1) % 3]]) / 2.0f};
            for (Point3 target : targets)
                misses += !bvh.intersect(
                    {Point3(0.01f, 0.02f, 0.03f), target - Point3(0.01f, 0.02f, 0.03f)}, 0, 1e30f);
        }
    }
    EXPECT_EQ(misses, 0);
}

TEST(Bvh, EquallyNearHitsGoToTheFirstTriangleInTheScene) {
    // Rays straight down onto a grid's vertices and edge midpoints meet two to six triangles at
    // the same t; the hit must be the first of them in the scene, as brute force's strict
    // "nearer" keeps it, whatever the tree's shape or the order it visits them.
    Scene scene = test::sceneFromJson(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "objects": [{"plane": {"size": 4, "segments": 16}}, {"plane": {"size": 4, "segments": 8}}]
    })");
    Bvh bvh(scene);
    int ties = 0, rays = 0;
    for (const Mesh& mesh : scene.meshes) {
        for (const auto& t : mesh.triangles) {
            const Point3 targets[2] = {mesh.positions[t[0]],
                                       (mesh.positions[t[0]] + mesh.positions[t[1]]) / 2.0f};
            for (Point3 target : targets) {
                const Ray ray{target + Vector3(0, 1, 0), Vector3(0, -1, 0)};
                const auto expected = bruteForce(scene, ray, 0, 1e30f);
                const auto got = bvh.intersect(ray, 0, 1e30f);
                ASSERT_TRUE(expected && got);
                EXPECT_EQ(got->t, expected->t);
                EXPECT_EQ(got->mesh, expected->mesh);
                EXPECT_EQ(got->triangle, expected->triangle);
                ++rays;
                // A tie: another triangle is hit at the same t.
                const ShearedRay sheared(ray);
                int equal = 0;
                for (const Mesh& m : scene.meshes)
                    for (const auto& u : m.triangles)
                        if (auto h =
                                intersectTriangle(sheared, m.positions[u[0]], m.positions[u[1]],
                                                  m.positions[u[2]], 0, 1e30f))
                            equal += h->t == expected->t;
                ties += equal > 1;
            }
        }
    }
    EXPECT_GT(ties, rays / 2); // the test must exercise ties
}

// Boxes whose surface areas overflow a float (sides past 1e19; positions may be as large as a
// float goes): the collapse's costs are all infinite, and the tree is still built and walked.
TEST(Bvh, BoxesTooLargeForTheirAreaStillBuild) {
    // A flat field 1.65e19 across: its box's area 2 dx dy overflows, so the top nodes' costs are
    // infinite. Triangles 4e12 across: large beside a float's step there (2e12), small enough
    // for the ray test's products of coordinates.
    Scene scene;
    scene.materials.emplace_back();
    Mesh& mesh = scene.meshes.emplace_back();
    auto corner = [](int i, int j) { return Point3(float(i) * 1.5e18f, float(j) * 1.5e18f, 0); };
    for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 12; ++j) {
            const Point3 o = corner(i, j);
            const auto v = std::uint32_t(mesh.positions.size());
            mesh.positions.insert(mesh.positions.end(),
                                  {o, o + Vector3(4e12f, 0, 0), o + Vector3(0, 4e12f, 0)});
            mesh.normals.insert(mesh.normals.end(), 3, Normal3(0, 0, 1));
            mesh.triangles.push_back({v, v + 1, v + 2});
        }
    for (BvhLayout layout : runnableLayouts()) {
        SCOPED_TRACE(std::to_string(layout.width) + " wide");
        const Bvh bvh(scene, 1, layout);
        for (int i = 0; i < 12; ++i)
            for (int j = 0; j < 12; ++j) {
                const Ray ray{corner(i, j) + Vector3(1.5e12f, 1.5e12f, 1e12f), {0, 0, -1}};
                const auto expected = bruteForce(scene, ray, 0, 1e30f),
                           got = bvh.intersect(ray, 0, 1e30f);
                ASSERT_TRUE(expected.has_value()) << i << " " << j;
                ASSERT_TRUE(got.has_value()) << i << " " << j;
                EXPECT_EQ(got->triangle, expected->triangle);
                EXPECT_EQ(got->t, expected->t);
            }
    }
}

TEST(Bvh, TheSameTreeForAnyThreadCount) {
    Scene scene = bunnyAndFriends();
    // This scene is smaller than kBvhParallelFrom: built on threads from its first triangle.
    EXPECT_EQ(fingerprintOf(buildBvh<4>(scene, 1, 0)), fingerprintOf(buildBvh<4>(scene, 3, 0)));
    EXPECT_EQ(fingerprintOf(buildBvh<8>(scene, 1, 0)), fingerprintOf(buildBvh<8>(scene, 3, 0)));
    for (int width : {4, 8}) {
        const Bvh one(scene, 1, {Isa::Baseline, width}), three(scene, 3, {Isa::Baseline, width});
        EXPECT_EQ(one.nodeCount(), three.nodeCount());
        EXPECT_EQ(one.fingerprint(), three.fingerprint()) << width << " wide";
        std::mt19937 random(9);
        std::uniform_real_distribution<float> coordinate(-2, 2);
        for (int i = 0; i < 500; ++i) {
            const Ray ray{{coordinate(random), coordinate(random) + 1, coordinate(random)},
                          randomDirection(random)};
            const auto a = one.intersect(ray, 0, 1e30f), b = three.intersect(ray, 0, 1e30f);
            ASSERT_EQ(a.has_value(), b.has_value()) << i;
            if (a) {
                EXPECT_EQ(a->t, b->t);
                EXPECT_EQ(a->bary, b->bary);
                EXPECT_EQ(a->triangle, b->triangle);
            }
        }
    }
}

} // namespace
} // namespace illum
