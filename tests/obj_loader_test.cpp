// OBJ and MTL loading: triangulation, indices, normals, materials, and the checks a reader of
// files from anywhere needs (bounds, non-finite numbers, confined material files), with exact
// locations; several rows are defects of tinyobjloader rc10, which illum used to read with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

#include "heap_counter.h"
#include "scene/obj_loader.h"
#include "test_util.h"

namespace illum {
namespace {

using test::expectNear;

// The InputError message loading `path` gives, or a note that it loaded.
std::string objError(const std::string& path, const Limits& limits = {}) {
    try {
        loadObj(path, limits);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(loaded without an error)";
}

bool hasWarningContaining(const std::vector<std::string>& warnings, const std::string& part) {
    for (const std::string& warning : warnings)
        if (warning.find(part) != std::string::npos)
            return true;
    return false;
}

TEST(ObjLoader, FanTriangulatesQuadsAndPolygons) {
    test::TempDir dir;
    std::string path = dir.write("poly.obj", "v 0 0 0\n"
                                             "v 1 0 0\n"
                                             "v 1 1 0\n"
                                             "v 0 1 0\n"
                                             "v 0.5 1.5 0\n"
                                             "f 1 2 3 4\n"
                                             "f 1 2 3 5 4\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    ASSERT_EQ(mesh.triangles.size(), 5u); // a quad gives 2, a pentagon 3
    // Vertices are numbered in order of first use: v1..v4, then v5 as 4.
    ASSERT_EQ(mesh.positions.size(), 5u);
    expectNear(mesh.positions[4], Point3(0.5f, 1.5f, 0));
    using T = std::array<std::uint32_t, 3>;
    EXPECT_EQ(mesh.triangles[0], (T{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[1], (T{0, 2, 3}));
    EXPECT_EQ(mesh.triangles[2], (T{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[3], (T{0, 2, 4}));
    EXPECT_EQ(mesh.triangles[4], (T{0, 4, 3}));
    EXPECT_EQ(mesh.material, -1);
}

// Texture coordinates are kept per corner: a position used with two texture coordinates is two
// vertices; a mesh none of whose corners names one has none; a corner without one in a mesh that
// has them gets (0, 0); a w after u v is checked, not kept.
TEST(ObjLoader, KeepsTextureCoordinatesPerCorner) {
    test::TempDir dir;
    std::string path = dir.write("uv.obj", "mtllib uv.mtl\n"
                                           "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                           "vt 0.25 0.5\nvt 1 0 0.7\nvt 0.5 0.75\n"
                                           "f 1/1 2/2 3/3\n"
                                           "f 1/3 3/3 4\n"
                                           "usemtl m\n"
                                           "f 1 2 3\n");
    dir.write("uv.mtl", "newmtl m\nKd 1 1 1\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 2u);
    const Mesh& textured = model.meshes[0];
    ASSERT_EQ(textured.positions.size(), 5u); // v1 with vt1 and with vt3 are two vertices
    ASSERT_EQ(textured.uvs.size(), 5u);
    EXPECT_EQ(textured.uvs[0], TexCoord(0.25f, 0.5f));
    EXPECT_EQ(textured.uvs[1], TexCoord(1, 0));
    EXPECT_EQ(textured.uvs[2], TexCoord(0.5f, 0.75f));
    EXPECT_EQ(textured.uvs[3], TexCoord(0.5f, 0.75f)); // v1 again, with vt3
    EXPECT_EQ(textured.uvs[4], TexCoord(0, 0));        // v4 names none
    EXPECT_TRUE(model.meshes[1].uvs.empty());
}

TEST(ObjLoader, AcceptsEveryOrdinaryNumberForm) {
    // Signs, exponents, an underflow to 0, vertex colours, comments, tabs and CRLF line ends.
    test::TempDir dir;
    std::string path = dir.write("forms.obj", "v +1.5 -2e-3 1e-50\r\n"
                                              "v\t1 0 0 0.5 0.5 0.5\r\n"
                                              "v 0 1. .5 # a comment\r\n"
                                              "vt 0.5\r\n"
                                              "vn 0 0 1\r\n"
                                              "f 1/1/1 2/1/1 3/1/1\r\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    ASSERT_EQ(mesh.positions.size(), 3u);
    expectNear(mesh.positions[0], Point3(1.5f, -0.002f, 0));
    expectNear(mesh.positions[1], Point3(1, 0, 0));
    expectNear(mesh.positions[2], Point3(0, 1, 0.5f));
}

TEST(ObjLoader, NegativeIndicesCountBackFromTheLastVertexSoFar) {
    test::TempDir dir;
    std::string path = dir.write("relative.obj", "v 0 0 0\n"
                                                 "v 1 0 0\n"
                                                 "v 0 1 0\n"
                                                 "f -3 -2 -1\n"
                                                 "v 0 0 1\n"
                                                 "f 1 -3 -1\n"); // v1, v2, v4
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    ASSERT_EQ(mesh.triangles.size(), 2u);
    auto corner = [&](std::size_t t, int c) { return mesh.positions[mesh.triangles[t][c]]; };
    expectNear(corner(0, 0), Point3(0, 0, 0));
    expectNear(corner(0, 1), Point3(1, 0, 0));
    expectNear(corner(0, 2), Point3(0, 1, 0));
    expectNear(corner(1, 0), Point3(0, 0, 0));
    expectNear(corner(1, 1), Point3(1, 0, 0));
    expectNear(corner(1, 2), Point3(0, 0, 1));
}

TEST(ObjLoader, ComputesMissingNormalsWeightedByArea) {
    // v1 is shared by a triangle of area 2 facing +z and one of area 0.5 facing +x. Weighted by
    // area its normal is (1, 0, 4) / sqrt(17); unweighted (or by angle) it would be (1, 0, 1).
    test::TempDir dir;
    std::string path = dir.write("normals.obj", "v 0 0 0\n"
                                                "v 2 0 0\n"
                                                "v 0 2 0\n"
                                                "v 0 1 0\n"
                                                "v 0 0 1\n"
                                                "f 1 2 3\n"
                                                "f 1 4 5\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    ASSERT_EQ(mesh.normals.size(), 5u);
    expectNear(mesh.normals[0], Normal3(1, 0, 4) / std::sqrt(17.0f));
    expectNear(mesh.normals[1], Normal3(0, 0, 1));
    expectNear(mesh.normals[3], Normal3(1, 0, 0));
}

// A cube of 8 shared vertices and no normals: smoothing groups decide which faces a computed
// normal is smoothed over. No s statement at all: every face (the cube a blob, as scanned models
// want it); s off or s 0: none, each face flat; faces before the first s statement: none; s 1 and
// s 2: each group on its own, a hard edge between them.
TEST(ObjLoader, SmoothingGroupsDecideWhichFacesComputedNormalsJoin) {
    const std::string cube = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                             "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
    const char* sides[6] = {"f 1 4 3 2\n", "f 5 6 7 8\n", "f 1 2 6 5\n",
                            "f 4 8 7 3\n", "f 1 5 8 4\n", "f 2 3 7 6\n"};
    auto load = [&](const std::string& faces) {
        test::TempDir dir;
        ObjModel model = loadObj(dir.write("cube.obj", cube + faces));
        EXPECT_EQ(model.meshes.size(), 1u);
        return model.meshes.at(0);
    };
    auto all = [&](const char* before, const char* between) {
        std::string faces = before;
        for (const char* side : sides)
            faces += side + std::string(between);
        return faces;
    };
    // Flat: 24 vertices, each normal along an axis; smooth: 8, each leaning out along all three
    // (by the faces' areas around it: a quad's diagonal gives a corner one or two triangles).
    auto isFlat = [](const Mesh& mesh) {
        for (const Normal3& n : mesh.normals)
            if (std::abs(std::abs(n.x) + std::abs(n.y) + std::abs(n.z) - 1) > 1e-6f)
                return false;
        return mesh.positions.size() == 24;
    };
    const Mesh smooth = load(all("", ""));
    EXPECT_EQ(smooth.positions.size(), 8u);
    for (std::size_t v = 0; v < 8; ++v)
        for (int i = 0; i < 3; ++i)
            EXPECT_GT(smooth.normals[v][i] * (smooth.positions[v][i] - 0.5f), 0.15f) << v;
    EXPECT_TRUE(isFlat(load(all("s off\n", ""))));
    EXPECT_TRUE(isFlat(load(all("s 0\n", ""))));
    EXPECT_TRUE(isFlat(load(all("", "") + "s 1\n"))); // s comes after every face
    // Top (z = 1) in group 1, the rest in group 2: the top's 4 corners split off.
    std::string two = "s 2\n";
    for (int i = 0; i < 6; ++i)
        two += (i == 1 ? "s 1\n" : "s 2\n") + std::string(sides[i]);
    const Mesh grouped = load(two);
    EXPECT_EQ(grouped.positions.size(), 12u);
    for (std::size_t v = 0; v < grouped.positions.size(); ++v)
        if (grouped.positions[v].z == 1 && grouped.normals[v].z > 0.99f)
            expectNear(grouped.normals[v], Normal3(0, 0, 1));
    // A corner with its own normal keeps it, whatever the group.
    const Mesh given = load("vn 0 0 1\ns off\nf 5//1 6//1 7//1 8//1\n" + all("", ""));
    expectNear(given.normals[0], Normal3(0, 0, 1));
}

TEST(ObjLoader, AFileWithoutFacesSaysThereIsNothingToDraw) {
    test::TempDir dir;
    const ObjModel model = loadObj(dir.write("points.obj", "v 0 0 0\nv 1 0 0\np 1 2\nl 1 2\n"));
    EXPECT_TRUE(model.meshes.empty());
    EXPECT_TRUE(hasWarningContaining(model.warnings, "points.obj:1: the file has no faces"));
}

TEST(ObjLoader, KeepsGivenNormalsAndNormalisesThem) {
    // The given normal disagrees with the winding (+z) on purpose: the file's normal wins.
    test::TempDir dir;
    std::string path = dir.write("given.obj", "v 0 0 0\n"
                                              "v 1 0 0\n"
                                              "v 0 1 0\n"
                                              "v 1 1 0\n"
                                              "vn 0 3 4\n"
                                              "f 1//1 2//1 3//1\n"
                                              "f 2 4 3\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    // (v1, vn1), (v2, vn1), (v3, vn1), then v2, v4, v3 without a normal: 6 vertices.
    ASSERT_EQ(mesh.positions.size(), 6u);
    for (std::size_t i = 0; i < 3; ++i)
        expectNear(mesh.normals[i], Normal3(0, 0.6f, 0.8f));
    for (std::size_t i = 3; i < 6; ++i)
        expectNear(mesh.normals[i], Normal3(0, 0, 1));
}

TEST(ObjLoader, OneMeshPerMaterialMappedFromMtl) {
    test::TempDir dir;
    dir.write("set.mtl", "newmtl red\n"
                         "Ka 0.1 0.2 0.3\n"
                         "Kd 0.8 0.1 0.1\n"
                         "Ks 0.5 0.4 0.3\n"
                         "Ke 0.01 0.02 0.03\n"
                         "Ns 50\n"
                         "illum 2\n"
                         "newmtl glow\n"
                         "Ka 0.1 0.1 0.1\n"
                         "Kd 0.2 0.9 0.3\n"
                         "Ks 1 1 1\n"
                         "illum 0\n"
                         "newmtl matte\n"
                         "Ka 0.05 0.05 0.05\n"
                         "Kd 0.5 0.5 0.5\n"
                         "Ks 0.7 0.7 0.7\n"
                         "Ns 10\n"
                         "illum 1\n");
    std::string path = dir.write("set.obj", "mtllib set.mtl\n"
                                            "v 0 0 0\n"
                                            "v 1 0 0\n"
                                            "v 1 1 0\n"
                                            "v 0 1 0\n"
                                            "usemtl red\n"
                                            "f 1 2 3\n"
                                            "f 1 3 4\n"
                                            "usemtl glow\n"
                                            "f 1 2 4\n"
                                            "usemtl matte\n"
                                            "f 2 3 4\n"
                                            "usemtl red\n"
                                            "f 4 3 2\n");
    ObjModel model = loadObj(path);
    EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
    ASSERT_EQ(model.materials.size(), 3u);
    ASSERT_EQ(model.meshes.size(), 3u);
    std::size_t triangles[3] = {0, 0, 0};
    for (const Mesh& mesh : model.meshes) {
        ASSERT_GE(mesh.material, 0);
        ASSERT_LT(mesh.material, 3);
        triangles[mesh.material] += mesh.triangles.size();
    }
    ASSERT_EQ(model.materials[0].name, "red");
    ASSERT_EQ(model.materials[1].name, "glow");
    ASSERT_EQ(model.materials[2].name, "matte");
    EXPECT_EQ(triangles[0], 3u);
    EXPECT_EQ(triangles[1], 1u);
    EXPECT_EQ(triangles[2], 1u);

    const Material& red = model.materials[0]; // illum 2: everything as given
    expectNear(red.colour, Colour(0.8f, 0.1f, 0.1f));
    expectNear(red.kd, Colour(1));
    expectNear(red.ka, Colour(0.1f, 0.2f, 0.3f));
    expectNear(red.ks, Colour(0.5f, 0.4f, 0.3f));
    expectNear(red.ke, Colour(0.01f, 0.02f, 0.03f));
    EXPECT_FLOAT_EQ(red.shininess, 50);
    const Material& glow = model.materials[1]; // illum 0: the colour Kd, unlit
    expectNear(glow.ke, Colour(0.2f, 0.9f, 0.3f));
    expectNear(glow.ka, Colour(0));
    expectNear(glow.kd, Colour(0));
    expectNear(glow.ks, Colour(0));
    const Material& matte = model.materials[2]; // illum 1: no highlights
    expectNear(matte.colour, Colour(0.5f));
    expectNear(matte.kd, Colour(1));
    expectNear(matte.ka, Colour(0.05f));
    expectNear(matte.ks, Colour(0));
    EXPECT_FLOAT_EQ(matte.shininess, 10);
}

// The MTL specification's ray-traced illumination models, 3 to 7, onto illum's k_r, k_t, ior
// and Fresnel: Ks is the mirror's colour, (1 - d) Tf (or Tr Tf) what passes through, Ni the
// index where the model refracts or weighs by Fresnel; 0 to 2 trace nothing whatever d and Ni say.
TEST(ObjLoader, MtlIllumThreeToSevenTraceRays) {
    test::TempDir dir;
    std::string mtl;
    for (int model = 0; model <= 8; ++model)
        mtl += "newmtl m" + std::to_string(model) + "\nKd 0.5 0.5 0.5\nKs 0.3 0.2 0.1\nNi 1.5\n" +
               (model % 2 ? "Tr 0.8\n" : "d 0.2\n") + "Tf 1 0.5 0.25\nillum " +
               std::to_string(model) + "\n";
    dir.write("rt.mtl", mtl);
    std::string obj = "mtllib rt.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int model = 0; model <= 8; ++model)
        obj += "usemtl m" + std::to_string(model) + "\nf 1 2 3\n";
    ObjModel model = loadObj(dir.write("rt.obj", obj));
    EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
    ASSERT_EQ(model.materials.size(), 9u);
    const Colour ks(0.3f, 0.2f, 0.1f), through = 0.8f * Colour(1, 0.5f, 0.25f);
    for (int i : {0, 1, 2, 8}) { // no rays: as before d, Tf and Ni were read
        SCOPED_TRACE(i);
        EXPECT_FALSE(model.materials[i].tracesRays());
        EXPECT_EQ(model.materials[i].ior, 1);
    }
    const Material* m = model.materials.data();
    expectNear(m[3].reflectivity, ks); // reflection, ray traced
    expectNear(m[3].transparency, Colour(0));
    EXPECT_FALSE(m[3].fresnel);
    expectNear(m[4].reflectivity, ks); // glass: the dissolve passes straight through
    expectNear(m[4].transparency, through);
    EXPECT_EQ(m[4].ior, 1);
    EXPECT_TRUE(m[5].fresnel); // Fresnel reflection: k_r from Ni, nothing passes
    expectNear(m[5].transparency, Colour(0));
    EXPECT_FLOAT_EQ(m[5].ior, 1.5f);
    expectNear(m[6].reflectivity, ks); // refraction
    expectNear(m[6].transparency, through);
    EXPECT_FLOAT_EQ(m[6].ior, 1.5f);
    EXPECT_FALSE(m[6].fresnel);
    EXPECT_TRUE(m[7].fresnel); // Fresnel refraction
    expectNear(m[7].transparency, through);
    EXPECT_FLOAT_EQ(m[7].ior, 1.5f);
    for (int i = 0; i <= 8; ++i)
        expectNear(m[i].ks, i == 0 || i == 1 ? Colour(0) : ks); // highlights as before
}

// A dissolve written `d -halo` is not read (illum has no halo): a warning, and it stays opaque;
// the last of d and Tr in a block counts.
TEST(ObjLoader, MtlDissolveHaloIsAWarningAndTheLastDissolveCounts) {
    test::TempDir dir;
    std::string mtl =
        std::filesystem::weakly_canonical(dir.write("h.mtl", "newmtl h\nillum 4\nd -halo 0.5\n"
                                                             "newmtl t\nillum 4\nd 0.25\nTr 0.5\n"))
            .string();
    ObjModel model = loadObj(dir.write(
        "h.obj",
        "mtllib h.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl h\nf 1 2 3\nusemtl t\nf 1 3 2\n"));
    ASSERT_EQ(model.warnings.size(), 1u);
    EXPECT_EQ(model.warnings[0], mtl + ":3: d -halo is not supported; ignored");
    ASSERT_EQ(model.materials.size(), 2u);
    expectNear(model.materials[0].transparency, Colour(0));
    expectNear(model.materials[1].transparency, Colour(0.5f));
}

TEST(ObjLoader, MtlWithoutIllumOrNsIsAnOrdinaryLitMaterial) {
    // tinyobjloader reported a missing illum as 0 (unlit) and a missing Ns as 1; exporters that
    // leave them out mean a lit surface with the usual highlight.
    test::TempDir dir;
    dir.write("plain.mtl", "newmtl plain\nKd 0.4 0.5 0.6\nKs 0.3 0.3 0.3\n");
    std::string path = dir.write(
        "plain.obj", "mtllib plain.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl plain\nf 1 2 3\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.materials.size(), 1u);
    const Material& plain = model.materials[0];
    expectNear(plain.colour, Colour(0.4f, 0.5f, 0.6f));
    expectNear(plain.kd, Colour(1));
    expectNear(plain.ks, Colour(0.3f));
    expectNear(plain.ke, Colour(0));
    EXPECT_FLOAT_EQ(plain.shininess, Material{}.shininess);
}

// The area of a mesh's triangles, and whether any of them covers the point p of the plane z = 0.
double meshArea(const Mesh& mesh) {
    double area = 0;
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
        area += glm::length(glm::cross(b - a, c - a)) / 2;
    }
    return area;
}

bool covers(const Mesh& mesh, glm::dvec2 p) {
    for (const auto& t : mesh.triangles) {
        glm::dvec2 v[3];
        for (int i = 0; i < 3; ++i)
            v[i] = glm::dvec2(mesh.positions[t[i]]);
        bool inside = true;
        for (int i = 0; i < 3; ++i) {
            const glm::dvec2 a = v[i], b = v[(i + 1) % 3];
            inside = inside && (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) > 0;
        }
        if (inside)
            return true;
    }
    return false;
}

// tinyobjloader kept a face's corner count in a byte: 300 corners read as 44, and every face
// after took its corners from the wrong place. illum reads each face whole.
TEST(ObjLoader, FacesOf256AndMoreCornersAreReadWhole) {
    for (int n : {255, 256, 300, 1000}) {
        SCOPED_TRACE(n);
        std::ostringstream text, face;
        face << "f";
        for (int i = 0; i < n; ++i) {
            const double angle = 2 * 3.14159265358979 * i / n;
            text << "v " << std::cos(angle) << ' ' << std::sin(angle) << " 0\n";
            face << ' ' << i + 1;
        }
        // Then a triangle of three vertices of its own, after the polygon.
        text << face.str() << "\nv 5 0 0\nv 6 0 0\nv 5 1 0\nf -3 -2 -1\n";
        test::TempDir dir;
        ObjModel model = loadObj(dir.write("big.obj", text.str()));
        ASSERT_EQ(model.meshes.size(), 1u);
        const Mesh& mesh = model.meshes[0];
        ASSERT_EQ(mesh.triangles.size(), std::size_t(n - 2 + 1));
        // The regular n-gon of circumradius 1 has area n sin(2 pi / n) / 2; the triangle 1/2.
        const double polygon = n * std::sin(2 * 3.14159265358979 / n) / 2;
        EXPECT_NEAR(meshArea(mesh), polygon + 0.5, 1e-5);
        const auto& last = mesh.triangles.back();
        expectNear(mesh.positions[last[0]], Point3(5, 0, 0));
        expectNear(mesh.positions[last[1]], Point3(6, 0, 0));
        expectNear(mesh.positions[last[2]], Point3(5, 1, 0));
    }
}

// assimp's box_longline.obj: one side of the unit cube written as 1 2 3 4 over and over
// (936 corners), then the other five as quads. tinyobjloader showed one side of six.
TEST(ObjLoader, BoxWithALongLineHasAllSixSides) {
    std::string text = "v -0.5 -0.5 0.5\nv -0.5 -0.5 -0.5\nv -0.5 0.5 -0.5\nv -0.5 0.5 0.5\n"
                       "v 0.5 -0.5 0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv 0.5 0.5 0.5\nf";
    for (int i = 0; i < 234; ++i)
        text += " 1 2 3 4";
    text += "\nf 2 6 5 1\nf 3 7 6 2\nf 8 7 3 4\nf 5 8 4 1\nf 6 7 8 5\n";
    test::TempDir dir;
    ObjModel model = loadObj(dir.write("box.obj", text));
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    // Each side's triangles by the side's outward axis: the long face covers x = -0.5 once per
    // round (234 times), each quad its side once.
    std::map<std::pair<int, int>, double> areaBySide;
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
        const glm::dvec3 n = glm::cross(b - a, c - a);
        const int axis = std::abs(n.x) > 0.5 ? 0 : std::abs(n.y) > 0.5 ? 1 : 2;
        areaBySide[{axis, a[axis] > 0 ? 1 : -1}] += glm::length(n) / 2;
    }
    ASSERT_EQ(areaBySide.size(), 6u);
    for (const auto& [side, area] : areaBySide)
        EXPECT_NEAR(area, (side == std::pair{0, -1} ? 234 : 1), 1e-9)
            << "axis " << side.first << ", sign " << side.second;
}

// A fan from corner 0 fills an L's notch (area 4 for an L of area 3); ear clipping keeps it.
TEST(ObjLoader, ConcaveFaceKeepsItsNotch) {
    test::TempDir dir;
    std::string path = dir.write("l.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
                                          "f 4 5 6 1 2 3\n"); // starting at the reflex corner
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    EXPECT_EQ(mesh.triangles.size(), 4u);
    EXPECT_NEAR(meshArea(mesh), 3, 1e-12);
    EXPECT_FALSE(covers(mesh, {1.5, 1.5})) << "the notch is filled";
    // Points on no diagonal the clipper could draw.
    for (glm::dvec2 p : {glm::dvec2(0.3, 0.5), glm::dvec2(1.7, 0.4), glm::dvec2(0.4, 1.7)})
        EXPECT_TRUE(covers(mesh, p)) << p.x << ", " << p.y;
    EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
}

TEST(ObjLoader, FacesWithoutAreaAreLeftOutWithOneWarning) {
    test::TempDir dir;
    // A triangle on one line too (it was kept without a word).
    std::string path = dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 0 1 0\n"
                                             "f 1 2 5\nf 1 2 3\nf 1 2 3 4\nf 4 3 2 1\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].triangles.size(), 1u);
    ASSERT_EQ(model.warnings.size(), 1u);
    EXPECT_EQ(model.warnings[0], path + ":7: 3 faces have no area (the first here); left out");
}

// vn 1e20 1e20 1e20 squared overflows a float: the normal became (0, 0, 0) and took all light
// from its vertex. Tiny ones underflowed to 0 and were replaced by computed ones. Both keep
// their direction now.
TEST(ObjLoader, HugeAndTinyNormalsKeepTheirDirection) {
    const std::pair<const char*, Normal3> rows[] = {
        {"1e20 1e20 1e20", Normal3(1) / std::sqrt(3.0f)},
        {"3e38 -3e38 3e38", Normal3(1, -1, 1) / std::sqrt(3.0f)},
        {"0 0 -1e30", Normal3(0, 0, -1)},
        {"1e-30 1e-30 0", Normal3(1, 1, 0) / std::sqrt(2.0f)},
        {"0 1e-40 0", Normal3(0, 1, 0)},
    };
    for (const auto& [normal, expected] : rows) {
        SCOPED_TRACE(normal);
        test::TempDir dir;
        std::string path = dir.write("n.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn ") +
                                                  normal + "\nf 1//1 2//1 3//1\n");
        ObjModel model = loadObj(path);
        ASSERT_EQ(model.meshes.size(), 1u);
        for (const Normal3& n : model.meshes[0].normals)
            expectNear(n, expected);
    }
}

TEST(ObjLoader, MtlColourWithOneNumberIsGrey) {
    // The MTL specification: "Kd r g b ... g and b are optional; if only r is specified, g and
    // b are assumed equal to r". tinyobjloader read Kd 0.8 as red.
    test::TempDir dir;
    dir.write("g.mtl", "newmtl grey\nKd 0.8\nKa 0.25 # a comment\nKs 0.5\nKe 0\n");
    std::string path = dir.write("g.obj", "mtllib g.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                          "usemtl grey\nf 1 2 3\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.materials.size(), 1u);
    expectNear(model.materials[0].colour, Colour(0.8f));
    expectNear(model.materials[0].ka, Colour(0.25f));
    expectNear(model.materials[0].ks, Colour(0.5f));
    expectNear(model.materials[0].ke, Colour(0));
    EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
}

TEST(ObjLoader, MaterialNamesMayHoldSpaces) {
    // As assimp's space_in_material_name.obj has them: tinyobjloader's usemtl read only
    // "Hard", so the face lost its material.
    test::TempDir dir;
    dir.write("s.mtl", "newmtl Hard Shiny Plastic White  \nKd 0.1 0.2 0.4\n"
                       "newmtl Hard\nKd 1 0 0\n");
    std::string path = dir.write("s.obj", "mtllib s.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                          "usemtl   Hard Shiny Plastic White\nf 1 2 3\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.materials.size(), 2u);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Material& used = model.materials.at(std::size_t(model.meshes[0].material));
    EXPECT_EQ(used.name, "Hard Shiny Plastic White");
    expectNear(used.colour, Colour(0.1f, 0.2f, 0.4f));
}

TEST(ObjLoader, EveryMaterialProblemIsAWarningWithItsLine) {
    test::TempDir dir;
    std::string mtl = std::filesystem::weakly_canonical(dir.write("w.mtl", "Kd 1 1 1\n"
                                                                           "newmtl a\n"
                                                                           "Kd spectral x.rfl\n"
                                                                           "newmtl a\n"
                                                                           "Kd 0 1 0\n"))
                          .string();
    std::string path = dir.write("w.obj", "mtllib w.mtl missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                          "usemtl a\nf 1 2 3\nusemtl nowhere\nf 1 3 2\n"
                                          "usemtl nowhere\nf 2 1 3\nusemtl\nf 3 2 1\n");
    ObjModel model = loadObj(path);
    const std::vector<std::string> expected = {
        mtl + ":1: Kd comes before any newmtl; ignored",
        mtl + ":3: Kd spectral is not supported; the colour stays black",
        mtl + ":4: material a is defined again; the first definition is kept",
        path + ":1: material file " +
            (std::filesystem::weakly_canonical(dir.path()) / "missing.mtl").string() +
            " is missing, not a regular file or too large; ignored",
        path + ":7: usemtl nowhere: no material file of the model defines it; its faces get "
               "the default material",
    };
    EXPECT_EQ(model.warnings.size(), expected.size()) << testing::PrintToString(model.warnings);
    for (const std::string& warning : expected)
        EXPECT_TRUE(hasWarningContaining(model.warnings, warning)) << warning;
    ASSERT_EQ(model.materials.size(), 1u);
    expectNear(model.materials[0].colour, Colour(0)); // the first definition of a
    // a, then the default material for "nowhere" and the bare usemtl.
    ASSERT_EQ(model.meshes.size(), 2u);
}

TEST(ObjLoader, EveryFileOfAnMtllibIsRead) {
    // tinyobjloader stopped at the first file it could read.
    test::TempDir dir;
    dir.write("a.mtl", "newmtl a\nKd 1 0 0\n");
    dir.write("b b.mtl", "newmtl b\nKd 0 1 0\n");
    std::string path = dir.write("ab.obj", "mtllib a.mtl b\\ b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                           "usemtl b\nf 1 2 3\nusemtl a\nf 1 3 2\n");
    ObjModel model = loadObj(path);
    EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
    ASSERT_EQ(model.materials.size(), 2u);
    EXPECT_EQ(model.materials[0].name, "a");
    EXPECT_EQ(model.materials[1].name, "b");
    EXPECT_EQ(model.meshes.size(), 2u);
    EXPECT_EQ(model.files.size(), 3u);
}

// tinyobjloader cast a vertex weight's joint id to int unchecked (undefined behaviour for
// 6644444444, which UBSan reported); illum does not use weights and passes over them unread.
TEST(ObjLoader, VertexWeightsAreIgnoredWhateverTheirNumbers) {
    test::TempDir dir;
    std::string path = dir.write("w.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 6644444444 0.5 -1e40 2\n"
                                          "  vw 0 0 0.25 1 0.75\nf 1 2 3\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].triangles.size(), 1u);
    EXPECT_EQ(model.meshes[0].positions.size(), 3u);
}

// `v x y z r g b` gives the vertex a display colour, decoded from sRGB; a vertex without one, in
// a file where others have one, is white; a w alone is no colour. Each mesh vertex takes its
// position's colour.
TEST(ObjLoader, VertexColoursAreReadAndDecodedFromSrgb) {
    test::TempDir dir;
    const ObjModel model = loadObj(dir.write(
        "c.obj", "v 0 0 0 1 0 0.5\nv 1 0 0\nv 0 1 0 0 1 0\nv 1 1 0 1\nf 1 2 3\nf 2 4 3\n"));
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    ASSERT_EQ(mesh.colours.size(), mesh.positions.size());
    const float half = std::pow((0.5f + 0.055f) / 1.055f, 2.4f); // sRGB 0.5, by hand: 0.214
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const Point3 p = mesh.positions[i];
        SCOPED_TRACE(i);
        const glm::vec4 c = mesh.colours[i];
        if (p == Point3(0, 0, 0)) {
            EXPECT_EQ(c.r, 1);
            EXPECT_EQ(c.g, 0);
            EXPECT_NEAR(c.b, half, 1e-5);
        } else if (p == Point3(0, 1, 0)) {
            EXPECT_EQ(c, glm::vec4(0, 1, 0, 1));
        } else {
            EXPECT_EQ(c, glm::vec4(1)); // no colour, or a w
        }
    }
    const ObjModel plain = loadObj(dir.write("w.obj", "v 0 0 0 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    ASSERT_EQ(plain.meshes.size(), 1u);
    EXPECT_TRUE(plain.meshes[0].colours.empty());
}

// Every number of a statement illum uses is checked, every channel, against 0 and the colour
// limit, and the error points at the number in the MTL file (columns counted by hand).
TEST(ObjLoader, MtlValuesMustBeInRange) {
    const std::pair<const char*, const char*> rows[] = {
        {"Kd 2e9 0 0", "3:6: Kd of material shiny must be a number from 0 to 1e+09"},
        {"Ks 0.9 1e39 0.9", "3:10: Ks of material shiny must be a number from 0 to 1e+09"},
        {"Kd 0.5 -0.2 0.5", "3:10: Kd of material shiny must be a number from 0 to 1e+09"},
        {"Ke 1e39 0 0", "3:6: Ke of material shiny must be a number from 0 to 1e+09"},
        {"Ns -5", "3:6: Ns of material shiny must be a number from 0 to 1e+12"},
        {"Kd nan 0 0", "3:6: Kd of material shiny must be a number from 0 to 1e+09"},
        {"Kd 0 0 inf", "3:10: Kd of material shiny must be a number from 0 to 1e+09"},
        {"Ka 1e400", "3:6: Ka of material shiny must be a number from 0 to 1e+09"},
        {"Kd red green blue", "3:6: Kd of material shiny: \"red\" is not a number"},
        {"Kd 0.5 0,5 0.5", "3:10: Kd of material shiny: \"0,5\" is not a number"},
        {"Ks 0.5 0.5", "3:3: Ks of material shiny needs 1 or 3 numbers, this one has 2"},
        {"Ks 0.5 0.5 0.5 0.5", "3:18: Ks of material shiny has more than 3 numbers"},
        {"Kd", "3:3: Kd of material shiny needs a number"},
        {"Ns 10 20", "3:9: Ns of material shiny has more than 1 number"},
        {"Ns high", "3:6: Ns of material shiny: \"high\" is not a number"},
        {"illum 2.5", "3:9: illum of material shiny must be a whole number from 0 to 10"},
        {"illum 11", "3:9: illum of material shiny must be a whole number from 0 to 10"},
        {"Ni -1.5", "3:6: Ni of material shiny must be a number from 0 to 1e+06"},
        {"Ni 2e6", "3:6: Ni of material shiny must be a number from 0 to 1e+06"},
        {"Ni nan", "3:6: Ni of material shiny must be a number from 0 to 1e+06"},
        {"d 1.01", "3:5: d of material shiny must be a number from 0 to 1"},
        {"d -0.5", "3:5: d of material shiny must be a number from 0 to 1"},
        {"d 0.5 0.5", "3:9: d of material shiny has more than 1 number"},
        {"d", "3:3: d of material shiny needs a number"},
        {"Tr 2", "3:6: Tr of material shiny must be a number from 0 to 1"},
        {"Tr clear", "3:6: Tr of material shiny: \"clear\" is not a number"},
        {"Tf 1 1 1.5", "3:10: Tf of material shiny must be a number from 0 to 1"},
        {"Tf 0.5 0.5", "3:3: Tf of material shiny needs 1 or 3 numbers, this one has 2"},
    };
    for (const auto& [statement, expected] : rows) {
        SCOPED_TRACE(statement);
        test::TempDir dir;
        std::string mtl =
            dir.write("m.mtl", std::string("newmtl shiny\nNi 1\n  ") + statement + "\n");
        std::string path = dir.write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                              "usemtl shiny\nf 1 2 3\n");
        EXPECT_EQ(objError(path), std::filesystem::weakly_canonical(mtl).string() + ":" + expected);
    }
}

TEST(ObjLoader, SceneTakesTheMtlMaterialsUnlessTheObjectNamesOne) {
    test::TempDir dir;
    dir.write("m.mtl", "newmtl a\nKd 1 0 0\nillum 2\nnewmtl b\nKd 0 1 0\nillum 2\n");
    dir.write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                       "usemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\n");
    const std::string camera = R"("camera": {"eye": [0, 0, 5], "target": [0, 0, 0]})";
    Scene fromMtl = test::sceneFromJson("{" + camera + R"(, "objects": [{"mesh": "m.obj"}]})",
                                        dir.path().string());
    ASSERT_EQ(fromMtl.meshes.size(), 2u);
    for (const Mesh& mesh : fromMtl.meshes) {
        const Material& m = fromMtl.materials.at(std::size_t(mesh.material));
        EXPECT_TRUE(m.name == "a" || m.name == "b") << m.name;
        expectNear(m.colour, m.name == "a" ? Colour(1, 0, 0) : Colour(0, 1, 0));
    }
    EXPECT_NE(fromMtl.meshes[0].material, fromMtl.meshes[1].material);

    Scene named = test::sceneFromJson("{" + camera + R"(, "materials": {"grey": {}},
        "objects": [{"mesh": "m.obj", "material": "grey"}]})",
                                      dir.path().string());
    ASSERT_EQ(named.meshes.size(), 2u);
    for (const Mesh& mesh : named.meshes)
        EXPECT_EQ(named.materials.at(std::size_t(mesh.material)).name, "grey");
}

TEST(ObjLoader, LoadSceneResolvesMeshesAgainstTheSceneFolder) {
    test::TempDir dir;
    std::filesystem::create_directory(dir / "models");
    dir.write("models/tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    std::string scene = dir.write("scene.json", R"({"camera": {"eye": [0, 0, 5],
        "target": [0, 0, 0]}, "objects": [{"mesh": "models/tri.obj"}]})");
    const Scene loaded = loadScene(scene).scene;
    ASSERT_EQ(loaded.meshes.size(), 1u);
    EXPECT_EQ(loaded.meshes[0].triangles.size(), 1u);
    EXPECT_EQ(loaded.meshes[0].material, 0);
}

// ---------------------------------------------------------------------------------------------
// Bad OBJ files: each error names the file, the line and the column (counted by hand).

struct BadObj {
    const char* name;
    const char* text;
    const char* expected; // after "PATH:"
};

std::ostream& operator<<(std::ostream& out, const BadObj& row) {
    return out << row.name;
}

const BadObj kBadObjs[] = {
    {"SmoothingGroupNotANumber", "v 0 0 0\nv 1 0 0\nv 0 1 0\ns on\nf 1 2 3\n",
     "4:3: expected one smoothing group, a whole number or off, not \"on\""},
    {"SmoothingGroupNegative", "v 0 0 0\nv 1 0 0\nv 0 1 0\ns -1\nf 1 2 3\n",
     "4:3: expected one smoothing group, a whole number or off, not \"-1\""},
    {"SmoothingGroupTwice", "v 0 0 0\nv 1 0 0\nv 0 1 0\ns 1 2 # two\nf 1 2 3\n",
     "4:5: expected one smoothing group, a whole number or off, not \"2\""},
    {"SmoothingGroupMissing", "v 0 0 0\nv 1 0 0\nv 0 1 0\ns # none\nf 1 2 3\n",
     "4:1: expected a smoothing group, a whole number or off"},
    {"VertexColourAboveOne", "v 0 0 0 1 1.5 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
     "1:11: the vertex colour's green is outside [0, 1]"},
    {"VertexColourNegative", "v 0 0 0\nv 1 0 0 -0.25 0 0\nv 0 1 0\nf 1 2 3\n",
     "2:9: the vertex colour's red is outside [0, 1]"},
    {"PositiveIndexOutOfRange", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
     "4:7: vertex index 4 is out of range (3 defined)"},
    {"NegativeIndexBeyondTheStart", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n",
     "3:9: vertex index -3 is out of range (2 defined so far)"},
    {"NormalIndexOutOfRange", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n",
     "5:16: normal index 2 is out of range (1 defined)"},
    {"IndexZero", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
     "4:3: vertex index 0 is invalid (OBJ indices start at 1)"},
    {"IndexNearIntMax", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2147483647\n",
     "4:7: vertex index 2147483647 is out of range (3 defined)"},
    {"IndexBeyond64Bits", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n",
     "4:7: vertex index is out of range"},
    {"FaceWithTwoVertices", "v 0 0 0\nv 1 0 0\n  f 1 2\n",
     "3:3: a face needs at least 3 vertices, this one has 2"},
    {"NonNumericIndex", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 a 3\n", "4:5: expected a vertex index"},
    {"IndexWithTrailingLetters", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2x 3\n",
     "4:5: expected a vertex index"},
    {"NonNumericTextureIndex", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/b 3/1\n",
     "5:9: expected a texture coordinate index"},
    // tinyobjloader read nan, inf and text as 0, and 1e39 as infinity; illum stops them.
    {"NanCoordinate", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
     "2:3: vertex coordinate nan is not a finite number"},
    {"CoordinateTooLargeForAFloat", "v 0 0 0\nv 1 0 0\n\nv 0 1e39 0\nf 1 2 3\n",
     "4:5: vertex coordinate 1e39 is out of range"},
    {"CoordinateTooLargeForADouble", "v 0 0 -1e400\n",
     "1:7: vertex coordinate -1e400 is out of range"},
    {"InfiniteNormal", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 inf 0\nf 1//1 2//1 3//1\n",
     "4:6: normal coordinate inf is not a finite number"},
    {"TextCoordinate", "v 0 abc 0\n", "1:5: vertex coordinate \"abc\" is not a number"},
    {"CommaDecimal", "v 0 0 0\nvt 1,5 0\n", "2:4: texture coordinate \"1,5\" is not a number"},
    {"TooFewCoordinates", "v 0 0 0\n\tv 1 2 # z is missing\n",
     "2:2: a vertex needs at least 3 coordinates, this one has 2"},
    {"TextureWithoutNumbers", "vt\n",
     "1:1: a texture coordinate needs at least 1 number, this one has 0"},
    // A corner is v, v/t, v//n or v/t/n; anything else is an error at its column.
    {"CornerWithOnlyANormal", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf //1 //1 //1\n",
     "5:3: expected a vertex index"},
    {"CornerWithOnlyATexture", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 /1 3/1\n",
     "5:7: expected a vertex index"},
    {"CornerEndingInASlash", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2/ 3/\n",
     "4:5: expected a texture coordinate index"},
    {"CornerEndingInTwoSlashes", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1// 2// 3//\n",
     "4:6: expected a normal index"},
    // A lone CR ends a line (old Mac files): the reported lines are the lines.
    {"LoneCrLinesAreLines", "# old Mac\rv 0 0 0\rv nan 0 0\rv 0 1 0\rf 1 2 3\r",
     "3:3: vertex coordinate nan is not a finite number"},
    {"LoneCrLinesIndexOutOfRange", "v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 4\r",
     "4:7: vertex index 4 is out of range (3 defined)"},
    // Another format read as OBJ had no faces, and drew nothing without an error.
    {"AsciiStlIsNotAnObj", "# an STL\nsolid cube\n  facet normal 0 0 1\n",
     "2:1: not an OBJ file: no line is an OBJ statement (v, f, ...); this one starts \"solid\""},
};

TEST(ObjLoader, CommentAfterAFaceIsAComment) {
    test::TempDir dir;
    std::string path = dir.write("c.obj", "v 0 0 0 # origin\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                          "f 1 2 3 # first\nf 2 4 3#second\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].triangles.size(), 2u);
}

TEST(ObjLoader, LoneCrAndCrLfFilesLoadAsTheLfFile) {
    const std::string lf = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
    std::string cr = lf, crlf;
    std::replace(cr.begin(), cr.end(), '\n', '\r');
    for (char c : lf)
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    test::TempDir dir;
    const ObjModel expected = loadObj(dir.write("lf.obj", lf));
    ASSERT_EQ(expected.meshes.size(), 1u);
    for (const auto& [name, text] : {std::pair{"cr.obj", cr}, std::pair{"crlf.obj", crlf}}) {
        SCOPED_TRACE(name);
        const ObjModel model = loadObj(dir.write(name, text));
        ASSERT_EQ(model.meshes.size(), 1u);
        EXPECT_EQ(model.meshes[0].positions, expected.meshes[0].positions);
        EXPECT_EQ(model.meshes[0].triangles, expected.meshes[0].triangles);
    }
}

class BadObjTest : public testing::TestWithParam<BadObj> {};

TEST_P(BadObjTest, IsRejectedWithFileLineAndColumn) {
    test::TempDir dir;
    std::string path = dir.write("bad.obj", GetParam().text);
    EXPECT_EQ(objError(path), path + ":" + GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(ObjLoader, BadObjTest, testing::ValuesIn(kBadObjs),
                         [](const testing::TestParamInfo<BadObj>& row) {
                             return std::string(row.param.name);
                         });

TEST(ObjLoader, BinaryBytesAreNotAnObj) {
    test::TempDir dir;
    std::string path = dir.write("png.obj", std::string("v 0 0 0\n\x89PNG\0\0", 14));
    EXPECT_EQ(objError(path), path + ":2:4: not an OBJ file: it holds binary bytes (a NUL)");
}

TEST(ObjLoader, Utf16WithItsZeroBytesIsRejected) {
    test::TempDir dir;
    const char text[] = "\xFF\xFEv\0 \0"
                        "0\0 \0"
                        "0\0 \0"
                        "0\0\n\0"; // "v 0 0 0\n", UTF-16LE
    const std::string utf16(text, sizeof text - 1);
    std::string path = dir.write("wide.obj", utf16);
    EXPECT_EQ(objError(path), path + ": file is UTF-16; save it as UTF-8");
}

TEST(ObjLoader, DirectoryIsRejected) {
    test::TempDir dir;
    std::filesystem::create_directory(dir / "folder.obj");
    std::string path = (dir / "folder.obj").string();
    EXPECT_EQ(objError(path), path + ": is a directory, not a file");
}

TEST(ObjLoader, DirectoryNamedByASceneIsReportedAtTheSceneReference) {
    test::TempDir dir;
    std::filesystem::create_directory(dir / "folder.obj");
    try {
        test::sceneFromJson(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
 "objects": [{"mesh": "folder.obj"}]})",
                            dir.path().string());
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "test.json:2:23: mesh " + (dir / "folder.obj").string() +
                                             ": is a directory, not a file (objects[0].mesh)");
    }
}

TEST(ObjLoader, ErrorInsideAnObjNamesTheObjFile) {
    test::TempDir dir;
    std::string obj = dir.write("bad.obj", "v 0 0 0\nf 1 1 2\n");
    try {
        test::sceneFromJson(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
            "objects": [{"mesh": "bad.obj"}]})",
                            dir.path().string());
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), obj + ":2:7: vertex index 2 is out of range (1 defined)");
    }
}

TEST(ObjLoader, EmptyFileLoadsWithNoMeshesAndRendersTheBackground) {
    test::TempDir dir;
    std::string path = dir.write("empty.obj", "");
    ObjModel model = loadObj(path);
    EXPECT_TRUE(model.meshes.empty());
    EXPECT_TRUE(model.materials.empty());

    const SceneFile file = test::sceneFileFromJson(R"({"image": {"width": 4, "height": 3,
                                                    "background": [0.25, 0.5, 0.75]},
        "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "lights": [{"type": "ambient"}],
        "objects": [{"mesh": "empty.obj"}]})",
                                                   dir.path().string());
    EXPECT_TRUE(file.scene.meshes.empty());
    EXPECT_EQ(file.scene.triangleCount(), 0u);
    Image image = test::renderScene(file);
    ASSERT_EQ(image.width, 4);
    ASSERT_EQ(image.height, 3);
    for (const Colour& c : image.pixels)
        expectNear(c, Colour(0.25f, 0.5f, 0.75f));
}

TEST(ObjLoader, Utf8ByteOrderMarkKeepsTheFirstLine) {
    // A byte-order mark is not part of the first keyword: v1 must not vanish and f 1 2 3 fail.
    test::TempDir dir;
    std::string path = dir.write("bom.obj", "\xEF\xBB\xBFv 7 8 9\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    ObjModel model = loadObj(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    ASSERT_EQ(model.meshes[0].triangles.size(), 1u);
    expectNear(model.meshes[0].positions[0], Point3(7, 8, 9));
}

TEST(ObjLoader, Utf8ByteOrderMarkDoesNotShiftColumns) {
    test::TempDir dir;
    std::string path = dir.write("bom.obj", "\xEF\xBB\xBF"
                                            "f 1 2 3\n");
    EXPECT_EQ(objError(path), path + ":1:3: vertex index 1 is out of range (0 defined)");
}

// The MTL outside the model's folder defines "evil"; it must never be read, so the face keeps
// no material and the model has no materials at all.
class ConfinedMtl : public testing::Test {
protected:
    void SetUp() override {
        std::filesystem::create_directory(m_dir / "model");
        m_dir.write("x.mtl", "newmtl evil\nKd 1 0 0\n");
    }
    ObjModel load(const std::string& mtllib) {
        std::string path = m_dir.write("model/m.obj", "mtllib " + mtllib +
                                                          "\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                          "usemtl evil\nf 1 2 3\n");
        return loadObj(path);
    }
    test::TempDir m_dir;
};

TEST_F(ConfinedMtl, ParentFolderIsIgnoredWithAWarning) {
    ObjModel model = load("../x.mtl");
    EXPECT_TRUE(model.materials.empty());
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].material, -1);
    EXPECT_TRUE(hasWarningContaining(model.warnings,
                                     "material file ../x.mtl is outside the model's folder"));
}

TEST_F(ConfinedMtl, AbsolutePathIsIgnoredWithAWarning) {
    for (std::string mtllib : {std::string("/etc/passwd"), (m_dir / "x.mtl").string()}) {
        SCOPED_TRACE(mtllib);
        ObjModel model = load(mtllib);
        EXPECT_TRUE(model.materials.empty());
        EXPECT_TRUE(hasWarningContaining(model.warnings, "material file " + mtllib +
                                                             " is outside the model's folder"));
    }
}

TEST_F(ConfinedMtl, SymlinkLeadingOutIsIgnoredWithAWarning) {
    std::filesystem::create_symlink("../x.mtl", m_dir / "model" / "link.mtl");
    ObjModel model = load("link.mtl");
    EXPECT_TRUE(model.materials.empty());
    EXPECT_TRUE(hasWarningContaining(model.warnings,
                                     "material file link.mtl is outside the model's folder"));
}

TEST_F(ConfinedMtl, SameFileInsideTheFolderIsRead) {
    // The control: the confinement, not a broken MTL, is what kept "evil" out above.
    std::filesystem::copy_file(m_dir / "x.mtl", m_dir / "model" / "x.mtl");
    ObjModel model = load("x.mtl");
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].name, "evil");
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].material, 0);
}

TEST_F(ConfinedMtl, ObjNamedWithoutAFolderIsConfinedToTheWorkingFolder) {
    std::filesystem::path previous = std::filesystem::current_path();
    std::filesystem::current_path(m_dir / "model");
    m_dir.write("model/m.obj",
                "mtllib ../x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl evil\nf 1 2 3\n");
    ObjModel model;
    try {
        model = loadObj("m.obj");
    } catch (...) {
        std::filesystem::current_path(previous);
        throw;
    }
    std::filesystem::current_path(previous);
    EXPECT_TRUE(model.materials.empty());
    EXPECT_TRUE(hasWarningContaining(model.warnings,
                                     "material file ../x.mtl is outside the model's folder"));
}

} // namespace
} // namespace illum

namespace illum {
namespace {

// --max-memory is checked against an estimate made from the counts before anything is loaded;
// it must not be below what loading really takes (or the limit would let too much through),
// nor far above it (or it would refuse real models).
class ObjMemory : public testing::TestWithParam<const char*> {};

// One polygon of `corners` vertices on the unit circle.
std::string polygonObj(int corners) {
    std::ostringstream text, face;
    face << 'f';
    for (int i = 0; i < corners; ++i) {
        double a = 6.283185307 * i / corners;
        text << "v " << std::cos(a) << ' ' << std::sin(a) << " 0\n";
        face << ' ' << i + 1;
    }
    return text.str() + face.str() + "\n";
}

TEST_P(ObjMemory, EstimateBoundsWhatLoadingAllocates) {
    test::TempDir dir;
    std::string path;
    if (std::string(GetParam()) == "bunny") {
        path = std::string(ILLUM_SOURCE_DIR) + "/scenes/models/bunny.obj";
    } else if (std::string(GetParam()) == "coloured-grid") {
        std::istringstream grid(test::gridObj(150));
        std::string coloured;
        for (std::string line; std::getline(grid, line);)
            coloured += line + (line.rfind("v ", 0) == 0 ? " 0.5 0.25 1\n" : "\n");
        path = dir.write("mesh.obj", coloured);
    } else
        path = dir.write("mesh.obj", std::string(GetParam()) == "grid" ? test::gridObj(150)
                                                                       : polygonObj(20000));
    std::size_t before = test::resetHeapPeak();
    loadObj(path);
    const std::uint64_t peak = test::heapPeak() - before;

    Limits tight;
    tight.maxMemoryBytes = peak - 1;
    EXPECT_NE(objError(path, tight).find("loading it would take about"), std::string::npos)
        << "a limit just below what loading takes must refuse it (peak " << peak << " bytes)";
    Limits roomy;
    roomy.maxMemoryBytes = 4 * peak;
    EXPECT_EQ(objError(path, roomy), "(loaded without an error)") << "peak " << peak << " bytes";
}

INSTANTIATE_TEST_SUITE_P(Models, ObjMemory,
                         testing::Values("bunny", "grid", "coloured-grid", "polygon"));

} // namespace
} // namespace illum
