// A chunk's triangles read back as they were pushed, in order, both those in its slice of the
// pool and those past it (clipping made more triangles than the chunk had input triangles).
#include <gtest/gtest.h>

#include "raster/chunk_triangles.h"

namespace illum {
namespace {

// A triangle told apart from every other by `n`.
ScreenTriangle numbered(int n) {
    ScreenTriangle t{};
    t.x[0] = n, t.y[1] = -n;
    t.triangle = std::uint32_t(n);
    return t;
}

TEST(ChunkTriangles, TrianglesPastTheSliceReadBackInOrderAndLeaveTheNextSliceAlone) {
    constexpr int kCapacity = 5;
    auto pool = std::make_shared<TrianglePool>(2 * kCapacity);
    ChunkTriangles first(pool, pool->slots, kCapacity),
        second(pool, pool->slots + kCapacity, kCapacity);
    for (int n = 0; n < kCapacity + 3; ++n)
        first.push_back(numbered(n));
    for (int n = 0; n < kCapacity; ++n)
        second.push_back(numbered(100 + n));
    const ChunkTriangles moved = std::move(first); // as chunks are, into BinnedTriangles
    ASSERT_EQ(moved.size(), std::size_t(kCapacity + 3));
    for (int n = 0; n < kCapacity + 3; ++n) {
        EXPECT_EQ(moved[std::size_t(n)].triangle, std::uint32_t(n));
        EXPECT_EQ(moved[std::size_t(n)].x[0], n);
        EXPECT_EQ(moved[std::size_t(n)].y[1], -n);
    }
    ASSERT_EQ(second.size(), std::size_t(kCapacity));
    for (int n = 0; n < kCapacity; ++n)
        EXPECT_EQ(second[std::size_t(n)].triangle, std::uint32_t(100 + n));
}

} // namespace
} // namespace illum
