// Homogeneous clipping: what survives is inside every plane, and the cut is where it should be.
#include <gtest/gtest.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "raster/clip.h"

namespace illum {
namespace {

const DepthPlanes kOnZ = DepthPlanes::orthographic();

TEST(Clip, TriangleInsideIsUntouched) {
    std::array<ClipVertex, 3> t = {ClipVertex{{0, 0, 0, 1}, {1, 0, 0}},
                                   ClipVertex{{0.5f, 0, 0, 1}, {0, 1, 0}},
                                   ClipVertex{{0, 0.5f, 0, 1}, {0, 0, 1}}};
    EXPECT_FALSE(needsClipping(t[0].position, t[1].position, t[2].position, 2, kOnZ));
    ClippedPolygon out;
    ASSERT_EQ(clipTriangle(t, 2, kOnZ, out), 3);
    EXPECT_EQ(out[1].position, t[1].position);
}

TEST(Clip, NearPlaneCutsOneCornerIntoAQuad) {
    // Vertex 0 is behind the near plane (z < -w). The cut points are at z = -w exactly.
    std::array<ClipVertex, 3> t = {ClipVertex{{0, 0, -3, 1}, {1, 0, 0}},
                                   ClipVertex{{0, 0, 0, 1}, {0, 1, 0}},
                                   ClipVertex{{0, 1, 0, 1}, {0, 0, 1}}};
    ClippedPolygon out;
    int n = clipTriangle(t, 2, kOnZ, out);
    ASSERT_EQ(n, 4);
    for (int i = 0; i < n; ++i) {
        EXPECT_GE(out[i].position.z + out[i].position.w, -1e-6f);
        // Barycentrics still sum to one and reproduce the position.
        glm::vec3 b = out[i].bary;
        EXPECT_NEAR(b.x + b.y + b.z, 1, 1e-6f);
        Point4 p = b.x * t[0].position + b.y * t[1].position + b.z * t[2].position;
        EXPECT_NEAR(glm::length(p - out[i].position), 0, 1e-5f);
    }
    // Edge 0-1 runs z from -3 to 0 at w = 1: it crosses z = -1 a third of the way from vertex 1.
    bool found = false;
    for (int i = 0; i < n; ++i)
        found |= std::abs(out[i].bary.x - 1.0f / 3) < 1e-6f && std::abs(out[i].bary.z) < 1e-6f;
    EXPECT_TRUE(found);
}

TEST(Clip, TriangleBehindTheEyeVanishes) {
    // w < 0 everywhere: behind the eye. Nothing of it may survive.
    std::array<ClipVertex, 3> t = {ClipVertex{{0, 0, 1, -1}, {1, 0, 0}},
                                   ClipVertex{{1, 0, 1, -2}, {0, 1, 0}},
                                   ClipVertex{{0, 1, 1, -1}, {0, 0, 1}}};
    ClippedPolygon out;
    EXPECT_EQ(clipTriangle(t, 2, kOnZ, out), 0);
}

TEST(Clip, TriangleThroughTheEyePlaneKeepsOnlyWhatIsInFront) {
    // One vertex far behind the eye (w = -5), two in front: all survivors have w > 0.
    std::array<ClipVertex, 3> t = {ClipVertex{{0, 0, 7, -5}, {1, 0, 0}},
                                   ClipVertex{{-1, 0, 0, 2}, {0, 1, 0}},
                                   ClipVertex{{1, 0.5f, 0, 2}, {0, 0, 1}}};
    ClippedPolygon out;
    int n = clipTriangle(t, 2, kOnZ, out);
    ASSERT_GE(n, 3);
    for (int i = 0; i < n; ++i) {
        EXPECT_GT(out[i].position.w, 0);
        EXPECT_GE(out[i].position.z + out[i].position.w, -1e-5f);
    }
}

TEST(Clip, SharedEdgeIsCutAtTheSamePointFromBothSides) {
    // Two triangles share edge a-b, listed in opposite directions; the cut must be bitwise equal.
    ClipVertex a{{0.3f, 0.1f, -2.7f, 1.1f}, {1, 0, 0}}, b{{-0.2f, 0.4f, 0.9f, 1.3f}, {0, 1, 0}};
    ClipVertex c{{0.5f, 0.9f, 0.2f, 1.0f}, {0, 0, 1}}, d{{-0.7f, -0.6f, 0.1f, 1.2f}, {0, 0, 1}};
    ClippedPolygon first, second;
    int n1 = clipTriangle({a, b, c}, 2, kOnZ, first);
    int n2 = clipTriangle({b, a, d}, 2, kOnZ, second);
    int matches = 0;
    for (int i = 0; i < n1; ++i)
        for (int j = 0; j < n2; ++j)
            matches += first[i].position == second[j].position;
    EXPECT_GE(matches, 2); // b and the cut point on a-b
}

// A perspective view's planes are where w, the eye-space depth, is near or far: a triangle
// reaching from w = 50 to w = 200 through far = 100 keeps exactly the part with w <= 100,
// whatever clip z says. Here z is what glm::perspective gives at near 1e-5, far 100, rounded
// to float: from z alone the far plane is lost (w - z of a vertex at w = 200 is about 0).
TEST(Clip, PerspectivePlanesAreTestedOnTheEyeDepth) {
    const float near = 1e-5f, far = 100;
    const Matrix4 clipFromCamera = glm::perspective(glm::radians(60.0f), 1.0f, near, far);
    auto at = [&](float x, float depth, glm::vec3 bary) {
        return ClipVertex{clipFromCamera * Point4(x, 0, -depth, 1), bary};
    };
    const std::array<ClipVertex, 3> t = {at(0, 50, {1, 0, 0}), at(10, 200, {0, 1, 0}),
                                         at(-10, 200, {0, 0, 1})};
    const DepthPlanes planes = DepthPlanes::perspective(near, far);
    EXPECT_TRUE(needsClipping(t[0].position, t[1].position, t[2].position, 2, planes));
    ClippedPolygon out;
    int n = clipTriangle(t, 2, planes, out);
    ASSERT_EQ(n, 3);
    for (int i = 0; i < n; ++i)
        EXPECT_LE(out[i].position.w, far * (1 + 1e-6f));
    // The cut points are a third of the way from w = 50 to w = 200.
    EXPECT_NEAR(out[1].bary.x, 2.0f / 3, 1e-5f);
    EXPECT_NEAR(out[1].position.w, far, far * 1e-6f);
    EXPECT_NEAR(out[2].position.w, far, far * 1e-6f);

    // Wholly beyond far: every vertex has the far bit, so it is rejected at once.
    const std::array<ClipVertex, 3> beyond = {at(0, 170, {1, 0, 0}), at(10, 230, {0, 1, 0}),
                                              at(-10, 230, {0, 0, 1})};
    EXPECT_NE(outcode(beyond[0].position, planes) & outcode(beyond[1].position, planes) &
                  outcode(beyond[2].position, planes),
              0u);
    EXPECT_EQ(clipTriangle(beyond, 2, planes, out), 0);
}

// A vertex's clip code, computed once, gives outcode() in its low bits and, of any three,
// needsClipping() of their triangle.
TEST(Clip, ClipCodeAgreesWithOutcodeAndNeedsClipping) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> coordinate(-4, 4), depth(-0.5f, 3);
    for (const DepthPlanes planes : {kOnZ, DepthPlanes::perspective(0.1f, 2)}) {
        for (int i = 0; i < 2000; ++i) {
            Point4 p[3];
            unsigned code[3];
            for (int k = 0; k < 3; ++k) {
                const float w = planes.onW ? depth(random) : 1;
                p[k] = {coordinate(random) * std::abs(w), coordinate(random) * std::abs(w),
                        planes.onW ? w : coordinate(random) / 3, w};
                code[k] = clipCode(p[k], 2, planes);
                ASSERT_EQ(code[k] & 0x3Fu, outcode(p[k], planes));
            }
            ASSERT_EQ(needsClipping(code[0], code[1], code[2]),
                      needsClipping(p[0], p[1], p[2], 2, planes));
            ASSERT_EQ(outsideView(code[0], code[1], code[2]),
                      (outcode(p[0], planes) & outcode(p[1], planes) & outcode(p[2], planes)) != 0);
        }
    }
}

} // namespace
} // namespace illum
