// The built-in shapes' sizes, which the loader checks against --max-triangles and --max-memory
// before it makes a shape, must be the sizes the shapes then have, and what they allocate.
#include <gtest/gtest.h>

#include "heap_counter.h"
#include "scene/primitives.h"

namespace illum {
namespace {

void expectSize(const Mesh& mesh, MeshSize size) {
    EXPECT_EQ(mesh.positions.size(), size.vertices);
    EXPECT_EQ(mesh.normals.size(), size.vertices);
    EXPECT_EQ(mesh.triangles.size(), size.triangles);
}

TEST(Primitives, SphereSizeIsWhatMakeSphereMakes) {
    for (int segments : {1, 2, 3, 4, 5, 8, 31, 32, 100}) {
        SCOPED_TRACE(segments);
        expectSize(makeSphere(1, segments), sphereSize(segments));
    }
    // The largest the scene format allows, counted without being made: 4096 x 4094 cells' worth,
    // on a grid of 2049 x 4097 vertices.
    EXPECT_EQ(sphereSize(4096).triangles, 4096u * (2 * 2048 - 2));
    EXPECT_EQ(sphereSize(4096).vertices, 2049u * 4097);
}

TEST(Primitives, PlaneSizeIsWhatMakePlaneMakes) {
    for (int segments : {0, 1, 2, 7, 64}) {
        SCOPED_TRACE(segments);
        expectSize(makePlane(1, segments), planeSize(segments));
    }
    EXPECT_EQ(planeSize(4096).triangles, 2u * 4096 * 4096);
    EXPECT_EQ(planeSize(4096).vertices, 4097u * 4097);
}

TEST(Primitives, CubeSizeIsWhatMakeCubeMakes) {
    expectSize(makeCube(1), cubeSize());
}

// What a shape allocates while it is made is its size's bytes, and no more: its vectors never
// grow by doubling (a plane of 4096 segments peaked at twice its 768 MiB that way).
TEST(Primitives, MakingAShapeAllocatesExactlyItsSize) {
    // 12 bytes a position, 12 a normal, 12 a triangle: 101 x 101 x 24 + 2 x 100 x 100 x 12.
    EXPECT_EQ(planeSize(100).bytes(), 101u * 101 * 24 + 2u * 100 * 100 * 12);
    for (int segments : {100, 333}) {
        SCOPED_TRACE(segments);
        std::size_t before = test::resetHeapPeak();
        Mesh plane = makePlane(1, segments);
        EXPECT_EQ(test::heapPeak() - before, planeSize(segments).bytes());
        before = test::resetHeapPeak();
        Mesh sphere = makeSphere(1, segments);
        EXPECT_EQ(test::heapPeak() - before, sphereSize(segments).bytes());
    }
}

} // namespace
} // namespace illum
