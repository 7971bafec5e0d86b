// The run-time choice of instruction set, and its promise: each compiled variant of the BVH's
// traversal answers exactly what the baseline does.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "core/isa.h"
#include "ray/bvh_build.h"
#include "ray/bvh_traverse.h"
#include "test_util.h"

namespace illum {
namespace {

TEST(Isa, TheEnvironmentCapsTheSetButNeverRaisesIt) {
    EXPECT_EQ(cappedIsa(Isa::Avx2, nullptr), Isa::Avx2);
    EXPECT_EQ(cappedIsa(Isa::Avx2, "avx2"), Isa::Avx2);
    EXPECT_EQ(cappedIsa(Isa::Avx2, "baseline"), Isa::Baseline);
    EXPECT_EQ(cappedIsa(Isa::Baseline, "avx2"), Isa::Baseline);
    EXPECT_EQ(cappedIsa(Isa::Baseline, nullptr), Isa::Baseline);
}

TEST(Isa, AnUnknownSetIsNotTakenForOne) {
    EXPECT_EQ(cappedIsa(Isa::Avx2, "AVX2"), std::nullopt);
    EXPECT_EQ(cappedIsa(Isa::Avx2, "sse4"), std::nullopt);
    EXPECT_EQ(cappedIsa(Isa::Avx2, ""), std::nullopt);
}

// A bit for bit comparison of two kernels' answers.
bool sameHit(bool foundA, const RawHit& a, bool foundB, const RawHit& b) {
    return foundA == foundB && (!foundA || std::memcmp(&a, &b, sizeof(RawHit)) == 0);
}

// Every ray through both variants' walks of one tree, `expectHits` of them at least hitting.
template <int W>
void expectTheSameAnswers(const Scene& scene, const std::vector<Ray>& rays, int expectHits) {
    const BvhTree<W> tree = buildBvh<W>(scene, 1);
    const BvhArrays<W> arrays = arraysOf(tree);
    int hits = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const Ray& ray = rays[i];
        const ShearedRay sheared(ray);
        const BvhQuery query{&sheared,
                             {ray.origin.x, ray.origin.y, ray.origin.z},
                             {ray.direction.x, ray.direction.y, ray.direction.z},
                             0,
                             1e30f,
                             nullptr};
        RawHit base{}, avx{};
        bool foundBase, foundAvx, occludedBase, occludedAvx;
        if constexpr (W == 8) {
            foundBase = baseline::kBvhKernels.intersect8(arrays, query, base);
            foundAvx = avx2::kBvhKernels.intersect8(arrays, query, avx);
            occludedBase = baseline::kBvhKernels.occluded8(arrays, query);
            occludedAvx = avx2::kBvhKernels.occluded8(arrays, query);
        } else {
            foundBase = baseline::kBvhKernels.intersect4(arrays, query, base);
            foundAvx = avx2::kBvhKernels.intersect4(arrays, query, avx);
            occludedBase = baseline::kBvhKernels.occluded4(arrays, query);
            occludedAvx = avx2::kBvhKernels.occluded4(arrays, query);
        }
        ASSERT_TRUE(sameHit(foundBase, base, foundAvx, avx))
            << W << " wide, ray " << i << ": baseline " << foundBase << " t " << base.t
            << " triangle " << base.triangle << ", avx2 " << foundAvx << " t " << avx.t
            << " triangle " << avx.triangle;
        ASSERT_EQ(occludedBase, foundBase) << W << " wide, ray " << i;
        ASSERT_EQ(occludedAvx, foundAvx) << W << " wide, ray " << i;
        hits += foundBase;
    }
    EXPECT_GE(hits, expectHits); // the comparison must cover hits, not only misses
}

TEST(Isa, TheAvx2TraversalFindsTheBaselinesHitsBitForBit) {
    if (!cpuRuns(Isa::Avx2))
        GTEST_SKIP() << "this CPU has no AVX2";
    const Scene scene = test::sceneFromJson(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "objects": [{"mesh": "bunny.obj", "scale": 0.1},
                  {"sphere": {"segments": 12}, "translate": [1.2, 0.3, 0], "scale": 0.5},
                  {"plane": {"size": 4, "segments": 8}}]
    })",
                                            std::string(ILLUM_SOURCE_DIR) + "/scenes/models");
    // Random rays, and rays aimed at the sphere's and plane's corners, where edge functions are
    // exactly zero and the redo in double decides.
    std::vector<Ray> rays;
    std::mt19937 random(11);
    std::uniform_real_distribution<float> coordinate(-2, 2);
    for (int i = 0; i < 1500; ++i) {
        const Point3 from(coordinate(random), coordinate(random) + 1, coordinate(random) + 3);
        const Point3 to(coordinate(random) * 0.5f, coordinate(random) * 0.3f, 0);
        rays.push_back({from, to - from});
    }
    for (std::size_t m = 1; m < scene.meshes.size(); ++m)
        for (const Point3& corner : scene.meshes[m].positions)
            rays.push_back({Point3(0.01f, 3.02f, 2.03f), corner - Point3(0.01f, 3.02f, 2.03f)});
    expectTheSameAnswers<4>(scene, rays, 1000);
    expectTheSameAnswers<8>(scene, rays, 1000);
}

} // namespace
} // namespace illum
