// The built-in shapes' sizes, which the loader checks against --max-triangles and --max-memory
// before it makes a shape, must be the sizes the shapes then have, and what they allocate.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "heap_counter.h"
#include "scene/primitives.h"
#include "test_util.h"

namespace illum {
namespace {

void expectSize(const Mesh& mesh, MeshSize size) {
    EXPECT_EQ(mesh.positions.size(), size.vertices);
    EXPECT_EQ(mesh.normals.size(), size.vertices);
    EXPECT_EQ(mesh.uvs.size(), size.vertices);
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
    // 12 bytes a position, 12 a normal, 8 a texture coordinate, 12 a triangle:
    // 101 x 101 x 32 + 2 x 100 x 100 x 12.
    EXPECT_EQ(planeSize(100).bytes(), 101u * 101 * 32 + 2u * 100 * 100 * 12);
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

// The generated texture coordinates: the sphere's longitude and latitude (u = 0 toward +z and
// a quarter toward +x; v = 1 at the north pole, 1/2 on the equator), the plane's extent (u along
// +x, v along -z) and each cube face's [0, 1]^2, unmirrored seen from outside: going up u is
// going right, with the face's normal toward the viewer, du x dv along the outward normal.
TEST(Primitives, TextureCoordinatesFollowTheShape) {
    const Mesh sphere = makeSphere(2, 8);
    for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
        const Point3 p = sphere.positions[i] / 2.0f;
        const TexCoord uv = sphere.uvs[i];
        EXPECT_NEAR(p.y, std::cos(glm::pi<float>() * (1 - uv.y)), 1e-5f);
        const float ring = std::sqrt(p.x * p.x + p.z * p.z);
        if (ring > 1e-3f) {
            EXPECT_NEAR(p.x, ring * std::sin(glm::two_pi<float>() * uv.x), 1e-5f);
            EXPECT_NEAR(p.z, ring * std::cos(glm::two_pi<float>() * uv.x), 1e-5f);
        }
    }
    const Mesh plane = makePlane(4, 3);
    for (std::size_t i = 0; i < plane.positions.size(); ++i) {
        EXPECT_NEAR(plane.uvs[i].x, plane.positions[i].x / 4 + 0.5f, 1e-6f);
        EXPECT_NEAR(plane.uvs[i].y, 0.5f - plane.positions[i].z / 4, 1e-6f);
    }
    for (const Mesh& mesh : {makeCube(2), plane, sphere}) {
        for (const auto& t : mesh.triangles) {
            const Point3 p0 = mesh.positions[t[0]];
            const Vector3 e1 = mesh.positions[t[1]] - p0, e2 = mesh.positions[t[2]] - p0;
            const TexCoord d1 = mesh.uvs[t[1]] - mesh.uvs[t[0]],
                           d2 = mesh.uvs[t[2]] - mesh.uvs[t[0]];
            const float det = d1.x * d2.y - d1.y * d2.x;
            if (std::abs(det) < 1e-9f)
                continue; // a pole's triangle
            // dP/du and dP/dv from the triangle's edges; their cross product faces outward.
            const Vector3 dPdu = (d2.y * e1 - d1.y * e2) / det,
                          dPdv = (d1.x * e2 - d2.x * e1) / det;
            EXPECT_GT(glm::dot(glm::cross(dPdu, dPdv), mesh.normals[t[0]]), 0);
        }
    }
    const Mesh cube = makeCube(2);
    for (std::size_t i = 0; i < cube.uvs.size(); ++i)
        for (int c = 0; c < 2; ++c)
            EXPECT_TRUE(cube.uvs[i][c] == 0 || cube.uvs[i][c] == 1);
}

// Each cube face's texture as docs/textures.md says: a side face upright seen from outside
// (dP/dv up +y, dP/du to the viewer's right, up x n), the top's dP/dv toward -z and the bottom's
// toward +z, dP/du along +x for both. Before, the -z and +x faces and the top were turned a
// quarter.
TEST(Primitives, CubeFacesAreUpright) {
    const Mesh cube = makeCube(2);
    for (const auto& t : cube.triangles) {
        const Normal3 n = cube.normals[t[0]];
        SCOPED_TRACE(testing::Message() << "face " << n.x << " " << n.y << " " << n.z);
        const Point3 p0 = cube.positions[t[0]];
        const Vector3 e1 = cube.positions[t[1]] - p0, e2 = cube.positions[t[2]] - p0;
        const TexCoord d1 = cube.uvs[t[1]] - cube.uvs[t[0]], d2 = cube.uvs[t[2]] - cube.uvs[t[0]];
        const float det = d1.x * d2.y - d1.y * d2.x;
        const Vector3 dPdu = (d2.y * e1 - d1.y * e2) / det, dPdv = (d1.x * e2 - d2.x * e1) / det;
        const Vector3 up = n.y == 0 ? Vector3(0, 1, 0) : Vector3(0, 0, -n.y);
        test::expectNear(glm::normalize(dPdv), up);
        test::expectNear(glm::normalize(dPdu), glm::cross(up, n));
    }
}

} // namespace
} // namespace illum
