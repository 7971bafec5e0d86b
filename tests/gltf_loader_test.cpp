// glTF loading: node transforms (TRS, matrices, the hierarchy), strips and fans, flat normals
// where a primitive has none, the material rule, what tinygltf does not check (accessors and
// buffer views against their buffers, indices, finite positions, cycles, files outside the
// model's folder, nesting), texture coordinates and textures (a square whose texels are checked
// by hand), and BoxTextured, the Khronos sample, giving one image from each of its three
// encodings.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "scene/gltf_loader.h"
#include "scene/scene_loader.h"
#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

using test::base64;
using test::bytesOf;

// A glTF of one mesh: `positions` (x y z floats) and `indices` (uint16) in one embedded buffer,
// drawn in `mode` by the nodes `nodes` (JSON) of the one scene, whose roots are `roots`.
struct Gltf {
    std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    std::vector<std::uint16_t> indices = {0, 1, 2};
    int mode = 4;
    std::string nodes = R"([{"mesh": 0}])";
    std::string roots = "[0]";
    std::string materials = R"([{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1],
                                 "metallicFactor": 0, "roughnessFactor": 0.5}}])";
    std::string positionAccessor; // replaces the POSITION accessor's JSON where set
    std::string extra;            // more top-level keys, each followed by a comma

    std::string json() const {
        std::string data = bytesOf(positions), index = bytesOf(indices);
        const std::size_t vertices = positions.size() / 3;
        const std::string accessor =
            positionAccessor.empty()
                ? R"({"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": )" +
                      std::to_string(vertices) + "}"
                : positionAccessor;
        return "{" + extra + R"("asset": {"version": "2.0"}, "scene": 0,
            "scenes": [{"nodes": )" +
               roots + R"(}], "nodes": )" + nodes + R"(, "materials": )" + materials + R"(,
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1,
                                        "material": 0, "mode": )" +
               std::to_string(mode) + R"(}]}],
            "accessors": [)" +
               accessor + R"(,
                {"bufferView": 1, "componentType": 5123, "type": "SCALAR", "count": )" +
               std::to_string(indices.size()) + R"(}],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )" +
               std::to_string(data.size()) + R"(},
                            {"buffer": 0, "byteOffset": )" +
               std::to_string(data.size()) + R"(, "byteLength": )" + std::to_string(index.size()) +
               R"(}],
            "buffers": [{"byteLength": )" +
               std::to_string(data.size() + index.size()) +
               R"(, "uri": "data:application/octet-stream;base64,)" + base64(data + index) +
               R"("}]})";
    }
};

ObjModel load(const Gltf& gltf) {
    return parseGltf(gltf.json(), "m.gltf");
}

std::string gltfError(const std::string& bytes, const std::string& path = "m.gltf",
                      const Limits& limits = {}) {
    try {
        parseGltf(bytes, path, limits);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(loaded without an error)";
}

TEST(GltfLoader, NodeTransformsComposeDownTheHierarchy) {
    Gltf gltf;
    // The root: translate (1, 2, 3) * rotate 90 degrees about z * scale 2; its child: a matrix
    // that translates by (0, 0, 5), column-major as glTF writes it.
    const float h = std::sqrt(0.5f);
    gltf.nodes = R"([{"translation": [1, 2, 3], "rotation": [0, 0, )" + std::to_string(h) + ", " +
                 std::to_string(h) + R"(], "scale": [2, 2, 2], "children": [1]},
                     {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1], "mesh": 0}])";
    const ObjModel model = load(gltf);
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    // p -> (0, 0, 5) + p, scaled by 2, (x, y) -> (-y, x), then + (1, 2, 3).
    test::expectNear(mesh.positions[0], Point3(1, 2, 13), 1e-5f);
    test::expectNear(mesh.positions[1], Point3(1, 4, 13), 1e-5f);
    test::expectNear(mesh.positions[2], Point3(-1, 2, 13), 1e-5f);
    // Counter-clockwise about +z before, and a rotation keeps it so: the normal is +z.
    test::expectNear(mesh.normals[0], Normal3(0, 0, 1), 1e-6f);
    EXPECT_EQ(mesh.triangles[0], (std::array<std::uint32_t, 3>{0, 1, 2}));
    EXPECT_EQ(mesh.material, 0);
}

// Triangle t's corners, as points.
std::array<Point3, 3> corners(const Mesh& mesh, std::size_t t) {
    const auto& v = mesh.triangles.at(t);
    return {mesh.positions.at(v[0]), mesh.positions.at(v[1]), mesh.positions.at(v[2])};
}

TEST(GltfLoader, AMirroringNodeKeepsFrontsFront) {
    Gltf gltf;
    gltf.nodes = R"([{"scale": [-1, 1, 1], "mesh": 0}])";
    const Mesh mesh = load(gltf).meshes.at(0);
    // (0, 0, 0), (1, 0, 0), (0, 1, 0) mirrored in x, taken in the order 0, 2, 1.
    EXPECT_EQ(corners(mesh, 0), (std::array{Point3(0), Point3(0, 1, 0), Point3(-1, 0, 0)}));
    test::expectNear(mesh.normals[0], Normal3(0, 0, 1), 1e-6f);
}

// glTF 2.0, 3.7.2.1: a primitive without NORMAL has flat normals. A cube of 8 shared corners
// keeps its six flat faces: each triangle's corners are vertices of their own, each with the
// face's outward normal (smoothed ones would lean along the cube's diagonals).
TEST(GltfLoader, APrimitiveWithoutNormalsHasFlatOnes) {
    Gltf cube;
    // Corner i at (i & 1, i >> 1 & 1, i >> 2 & 1); two triangles a face, wound outward.
    cube.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1};
    cube.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 5, 0, 5, 4,
                    2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
    const Normal3 faces[] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
    const Mesh mesh = load(cube).meshes.at(0);
    ASSERT_EQ(mesh.triangles.size(), 12u);
    ASSERT_EQ(mesh.positions.size(), 36u);
    ASSERT_EQ(mesh.normals.size(), 36u);
    auto point = [&](std::size_t corner) {
        const std::size_t v = 3 * std::size_t(cube.indices[corner]);
        return Point3(cube.positions[v], cube.positions[v + 1], cube.positions[v + 2]);
    };
    std::set<std::uint32_t> vertices;
    for (std::size_t t = 0; t < 12; ++t) {
        EXPECT_EQ(corners(mesh, t), (std::array{point(3 * t), point(3 * t + 1), point(3 * t + 2)}))
            << "triangle " << t;
        for (std::uint32_t v : mesh.triangles[t]) {
            vertices.insert(v);
            test::expectNear(mesh.normals[v], faces[t / 2], 1e-6f);
        }
    }
    EXPECT_EQ(vertices.size(), 36u); // no two corners share one
}

TEST(GltfLoader, StripsAndFansMakeTrianglesWoundAsTheFirst) {
    Gltf strip;
    strip.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
    strip.indices = {0, 1, 2, 3};
    strip.mode = 5;
    const Point3 p[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    using T = std::array<Point3, 3>;
    const Mesh s = load(strip).meshes.at(0);
    ASSERT_EQ(s.triangles.size(), 2u);
    EXPECT_EQ(corners(s, 0), (T{p[0], p[1], p[2]}));
    EXPECT_EQ(corners(s, 1), (T{p[2], p[1], p[3]})); // every second one turned back
    Gltf fan = strip;
    fan.indices = {0, 1, 3, 2};
    fan.mode = 6;
    const Mesh f = load(fan).meshes.at(0);
    ASSERT_EQ(f.triangles.size(), 2u);
    EXPECT_EQ(corners(f, 0), (T{p[0], p[1], p[3]}));
    EXPECT_EQ(corners(f, 1), (T{p[0], p[3], p[2]}));
    for (const Normal3& n : f.normals)
        test::expectNear(n, Normal3(0, 0, 1), 1e-6f);
}

TEST(GltfLoader, MetallicRoughnessMapsOntoTheLecturesCoefficients) {
    const Material plastic = lectureMaterial({{1, 0.5f, 0.25f}, 0, 1, {0, 0, 0}});
    EXPECT_EQ(plastic.colour, Colour(1, 0.5f, 0.25f));
    EXPECT_EQ(plastic.kd, Colour(1));
    EXPECT_EQ(plastic.ks, Colour(0.04f));
    EXPECT_EQ(plastic.shininess, 1); // 2 / 1 - 2 = 0, held at 1
    EXPECT_EQ(plastic.reflectivity, Colour(0));
    EXPECT_EQ(plastic.specular, SpecularModel::Blinn);
    const Material satin = lectureMaterial({{1, 1, 1}, 0, 0.5f, {0.5f, 0, 0}});
    EXPECT_FLOAT_EQ(satin.shininess, 30); // alpha = 1/4: 2 * 16 - 2
    EXPECT_EQ(satin.ke, Colour(0.5f, 0, 0));
    const Material gold = lectureMaterial({{1, 0.8f, 0.3f}, 1, 0, {0, 0, 0}});
    EXPECT_EQ(gold.kd, Colour(0));
    EXPECT_EQ(gold.ks, Colour(1, 0.8f, 0.3f));
    EXPECT_EQ(gold.reflectivity, Colour(1, 0.8f, 0.3f));
    EXPECT_EQ(gold.shininess, 1e4f);
    // And from a file: its one material, as the rule makes it.
    const ObjModel model = load(Gltf{});
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].colour, Colour(1, 0.5f, 0.25f));
    EXPECT_FLOAT_EQ(model.materials[0].shininess, 30);
}

TEST(GltfLoader, ADoubleSidedMaterialIsTwoSided) {
    Gltf gltf;
    EXPECT_FALSE(load(gltf).materials.at(0).twoSided);
    gltf.materials = R"([{"doubleSided": true}])";
    EXPECT_TRUE(load(gltf).materials.at(0).twoSided);
}

// KHR_materials_emissive_strength scales the emission beyond 1; every other extension a file
// uses or requires that illum does not read is a warning naming it, once.
TEST(GltfLoader, EmissiveStrengthIsReadAndOtherExtensionsAreNamed) {
    Gltf gltf;
    gltf.materials = R"([{"emissiveFactor": [1, 0.5, 0.25],
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}}])";
    gltf.extra = R"("extensionsUsed": ["KHR_materials_emissive_strength"],)";
    const ObjModel strong = load(gltf);
    EXPECT_EQ(strong.materials.at(0).ke, Colour(4, 2, 1));
    EXPECT_TRUE(strong.warnings.empty());
    gltf.extra =
        R"("extensionsUsed": ["KHR_lights_punctual", "KHR_materials_pbrSpecularGlossiness"],
                    "extensionsRequired": ["KHR_lights_punctual"],)";
    EXPECT_EQ(load(gltf).warnings,
              (std::vector<std::string>{
                  "m.gltf: it requires the extension KHR_lights_punctual, which illum does not "
                  "read; drawn without it",
                  "m.gltf: it uses the extension KHR_materials_pbrSpecularGlossiness, which illum "
                  "does not read; drawn without it"}));
}

TEST(GltfLoader, WhatTinygltfDoesNotCheckIsCheckedHere) {
    // Each row changes one thing of the good triangle.
    struct Row {
        std::function<void(Gltf&)> change;
        std::string expected;
    };
    const std::string position = "m.gltf: meshes[0].primitives[0].POSITION";
    auto accessor = [](const char* json) { return [json](Gltf& g) { g.positionAccessor = json; }; };
    const std::vector<Row> rows = {
        {accessor(R"({"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 4})"),
         position + " (accessor 0): 4 elements from byte 0 reach beyond its buffer view of 36 "
                    "bytes"},
        {accessor(R"({"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 3,
                      "byteOffset": 4})"),
         position + " (accessor 0): 3 elements from byte 4 reach beyond its buffer view of 36 "
                    "bytes"},
        {accessor(R"({"bufferView": 0, "componentType": 5123, "type": "VEC3", "count": 3})"),
         position + " (accessor 0): has a component type it cannot have (5123)"},
        {[](Gltf& g) {
             g.indices = {0, 1, 3};
         },
         "m.gltf: meshes[0].primitives[0].indices: index 3 (element 2) is out of range (3 "
         "vertices)"},
        {[](Gltf& g) { g.positions[4] = std::nanf(""); },
         position + ": vertex 1 is not a finite point"},
        {[](Gltf& g) { g.nodes = R"([{"children": [1]}, {"children": [0], "mesh": 0}])"; },
         "m.gltf: node 0 is reached twice in the scene's hierarchy (a cycle, or two parents)"},
        {[](Gltf& g) { g.roots = "[7]"; }, "m.gltf: node 7 does not exist (1 nodes)"},
        {[](Gltf& g) { g.extra = R"("extensionsRequired": ["KHR_draco_mesh_compression"],)"; },
         "m.gltf: its meshes are compressed (KHR_draco_mesh_compression), which illum does not "
         "read"},
    };
    for (const Row& row : rows) {
        Gltf g;
        row.change(g);
        EXPECT_EQ(gltfError(g.json()), row.expected);
    }

    EXPECT_EQ(gltfError(R"({"asset": {"version": "3.0"}})"),
              "m.gltf: glTF 3.0 is not supported (only 1.0 and 2.0)");
    EXPECT_EQ(gltfError(R"({"asset": {"version": 1}, "meshes": {"m": {"primitives": [
                           {"attributes": {"POSITION": "nowhere"}}]}}})"),
              "m.gltf: glTF 1.0: accessors \"nowhere\" is not defined");
    EXPECT_EQ(gltfError("{\"asset\": " + std::string(100, '[') + std::string(100, ']') + "}"),
              "m.gltf:1:74: nesting deeper than 64 levels; raise the limit with --max-json-depth");
    EXPECT_EQ(gltfError(std::string("glTF\x01\0\0\0\x20\0\0\0", 12) + std::string(20, '\0')),
              "m.gltf: GLB: version 1 is not supported (only 2)");
    EXPECT_EQ(gltfError(std::string("glTF\x02\0\0\0\xff\0\0\0", 12) + std::string(20, '\0')),
              "m.gltf: GLB: the header says 255 bytes, the file has 32");
}

// A data URI whose bytes are not byteLength (or are not base64) was tinygltf's "Failed to decode
// 'uri'" and 200 characters of the URI: the loader says what is wrong, quoting 60.
TEST(GltfLoader, ADataUriOfTheWrongLengthSaysSo) {
    Gltf gltf;
    gltf.positions.resize(3 * 40); // 40 vertices: a URI longer than a message quotes
    const std::string good = gltf.json();
    const std::size_t length = good.rfind(R"("byteLength": )") + 14;
    const std::size_t uri = good.find("data:application");
    const std::string quoted = "\"" + good.substr(uri, kQuotedToken) + "...\")";
    std::string json = good;
    json.replace(length, 3, "999");
    EXPECT_EQ(gltfError(json), "m.gltf: buffers[0].byteLength 999 does not match the 486 bytes "
                               "of its data URI (" +
                                   quoted);
    json = good;
    json.insert(good.find("\"}]}", uri), "!!!!");
    EXPECT_EQ(gltfError(json), "m.gltf: buffers[0].uri: its data is not base64 (" + quoted);
    json = good; // a line's end after the data, which tinygltf's decoder took
    json.insert(good.find("\"}]}", uri), "\\n");
    EXPECT_EQ(gltfError(json), "(loaded without an error)");
}

// glTF allows a scale of 0 (to hide a node), but what it draws is flattened: a warning names
// the node (it drew nothing without a word).
TEST(GltfLoader, ASingularNodeTransformIsAWarningNamingTheNode) {
    for (const std::string transform :
         {R"("scale": [0, 0, 0])",
          R"("matrix": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0])"}) {
        Gltf gltf;
        gltf.nodes = R"([{}, {"mesh": 0, )" + transform + "}]";
        gltf.roots = "[0, 1]";
        const ObjModel model = load(gltf);
        EXPECT_NE(std::find(model.warnings.begin(), model.warnings.end(),
                            "m.gltf: nodes[1]: its transform is singular (determinant 0, as a "
                            "scale of 0 makes), so meshes[0] is flattened and may draw nothing"),
                  model.warnings.end())
            << transform;
    }
}

// tinygltf takes a value of the wrong type for no value at all, and a negative byteOffset for 0
// (the triangle's indices read from its positions): each is an error at the value's line and
// column, naming its JSON path, as glTF 2.0's schema gives its type and minimum.
TEST(GltfLoader, ValuesTheSchemaForbidsAreErrorsAtTheirPlace) {
    struct Row {
        std::string from, to; // the good triangle's JSON text, and what it becomes
        std::string at;       // the value the error points at, in `to`
        std::string message, path;
    };
    const std::vector<Row> rows = {
        {R"("byteOffset": 36,)", R"("byteOffset": -4,)", "-4",
         "value -4 is out of range [0, 9007199254740991]", "bufferViews[1].byteOffset"},
        // tinygltf reads 36.0 as no byte offset at all: 0.
        {R"("byteOffset": 36,)", R"("byteOffset": 36.0,)", "36.0",
         "write the integer 36 without a fraction or exponent (the glTF reader would take it for "
         "no value)",
         "bufferViews[1].byteOffset"},
        {R"("type": "VEC3", "count": 3})", R"("type": "VEC3", "count": 3, "byteOffset": -12})",
         "-12", "value -12 is out of range [0, 9007199254740991]", "accessors[0].byteOffset"},
        {R"("scene": 0,)", R"("scene": "hello",)", R"("hello")",
         "expected an integer, found a string", "scene"},
        {R"("metallicFactor": 0,)", R"("baseColorTexture": {"index": -1}, "metallicFactor": 0,)",
         "-1", "value -1 is out of range [0, 2147483647]",
         "materials[0].pbrMetallicRoughness.baseColorTexture.index"},
        {R"({"pbrMetallicRoughness": {)", R"({"pbrMetallicRoughness": ["not an object"], "x": {)",
         R"(["not an object"])", "expected an object, found an array",
         "materials[0].pbrMetallicRoughness"},
        // A node's matrix or its translation, rotation and scale: tinygltf keeps the matrix.
        {R"([{"mesh": 0}])",
         R"([{"mesh": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
              "translation": [5, 0, 0]}])",
         "[5, 0, 0]",
         "a node with a matrix has no translation (glTF 2.0, 3.5.3: a matrix, or translation, "
         "rotation and scale)",
         "nodes[0].translation"},
        {R"("metallicFactor": 0,)",
         R"("baseColorTexture": {"index": 0,
             "extensions": {"KHR_texture_transform": {"offset": [0, 0, 0]}}}, "metallicFactor": 0,)",
         "[0, 0, 0]", "expected an array of 2 numbers, found an array of 3",
         "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform."
         "offset"},
    };
    for (const Row& row : rows) {
        std::string json = Gltf{}.json();
        ASSERT_NE(json.find(row.from), std::string::npos) << row.from;
        json.replace(json.find(row.from), row.from.size(), row.to);
        SourceLocation where = locate("m.gltf", json, json.find(row.at, json.find(row.to)));
        where.path = row.path;
        EXPECT_EQ(gltfError(json), InputError(where, row.message).what());
    }
}

TEST(GltfLoader, FilesItNamesAreReadOnlyFromItsFolder) {
    test::TempDir dir;
    fs::create_directory(dir / "model");
    dir.write("outside.bin", std::string(48, '\0'));
    std::string json = Gltf{}.json();
    const std::size_t uri = json.find("data:application");
    json.replace(uri, json.find('"', uri) - uri, "../outside.bin");
    const std::string path = dir.write("model/m.gltf", json);
    const std::string error = gltfError(json, path);
    EXPECT_NE(error.find("outside.bin is outside the model's folder"), std::string::npos) << error;
    // An absolute name is the file it names (tinygltf would join it to the folder): refused
    // where it is outside, as a ../ name is, and read where it is inside.
    json.replace(json.find("../outside.bin"), 14, "/etc/passwd");
    EXPECT_EQ(gltfError(json, path), path + ": file /etc/passwd is outside the model's folder");
    const Gltf inside;
    dir.write("model/inside.bin", bytesOf(inside.positions) + bytesOf(inside.indices));
    json.replace(json.find("/etc/passwd"), 11, (dir / "model" / "inside.bin").string());
    EXPECT_EQ(parseGltf(json, path).meshes.size(), 1u);
}

TEST(GltfLoader, AGltf1FileIsReadAsTheModelItDescribes) {
    // Interleaved: each position followed by 12 bytes of something else (a stride of 24 on the
    // accessor, as 1.0 has it); one node holding two meshes; a technique's diffuse and
    // shininess.
    std::vector<float> interleaved = {0, 0, 0, 9, 9, 9, 1, 0, 0, 9, 9, 9, 0, 1, 0, 9, 9, 9};
    const std::string data = bytesOf(interleaved) + bytesOf(std::vector<std::uint16_t>{0, 1, 2});
    const std::string json = R"({"asset": {"version": "1.0"}, "scene": "s",
        "scenes": {"s": {"nodes": ["root"]}},
        "nodes": {"root": {"translation": [0, 0, 2], "rotation": [0, 0, 0, 1], "scale": [1, 1, 1],
                           "meshes": ["a", "b"]}},
        "meshes": {"a": {"primitives": [{"attributes": {"POSITION": "p"}, "indices": "i",
                                         "material": "m", "mode": 4}]},
                   "b": {"primitives": [{"attributes": {"POSITION": "p"}, "mode": 4}]}},
        "materials": {"m": {"technique": "t", "values": {"diffuse": [0.5, 0.25, 1, 1],
                                                         "shininess": 256}}},
        "accessors": {"p": {"bufferView": "v", "byteOffset": 0, "byteStride": 24,
                            "componentType": 5126, "count": 3, "type": "VEC3"},
                      "i": {"bufferView": "v", "byteOffset": 72, "componentType": 5123,
                            "count": 3, "type": "SCALAR"}},
        "bufferViews": {"v": {"buffer": "b", "byteOffset": 0, "byteLength": 78}},
        "buffers": {"b": {"type": "arraybuffer", "byteLength": 78,
                          "uri": "data:application/octet-stream;base64,)" +
                             base64(data) + R"("}},
        "techniques": {"t": {}}, "programs": {}, "shaders": {}})";
    const ObjModel model = parseGltf(json, "v1.gltf");
    ASSERT_EQ(model.meshes.size(), 2u); // each mesh of the node, under the node's transform
    for (const Mesh& mesh : model.meshes) {
        ASSERT_EQ(mesh.positions.size(), 3u);
        EXPECT_EQ(mesh.positions[1], Point3(1, 0, 2));
        EXPECT_EQ(mesh.positions[2], Point3(0, 1, 2));
    }
    EXPECT_EQ(model.meshes[0].material, 0);
    EXPECT_EQ(model.meshes[1].material, -1);
    ASSERT_EQ(model.materials.size(), 1u);
    EXPECT_EQ(model.materials[0].colour, Colour(0.5f, 0.25f, 1));
    // shininess 256 -> roughness (2 / 258)^(1/4) -> back to 256 by the 2.0 rule.
    EXPECT_NEAR(model.materials[0].shininess, 256, 0.01);
    EXPECT_EQ(model.warnings.front(), "v1.gltf: glTF 1.0, read as the glTF 2.0 model it describes "
                                      "(its techniques and shaders are not used)");
}

// A square of side 2 facing +z whose base colour and emission are the image `imageUri` names,
// sampled nearest with its edges clamped; TEXCOORD_0 puts the image's top-left corner (glTF's
// (0, 0)) at the square's top-left corner.
std::string texturedSquare(const std::string& imageUri) {
    return test::gltfSquare(R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
                               "emissiveFactor": [1, 1, 1], "emissiveTexture": {"index": 0}})",
                            imageUri,
                            R"({"wrapS": 33071, "wrapT": 33071, "minFilter": 9728,
                                "magFilter": 9728})");
}

// A 2 x 2 image: red, green on the top row; blue, white below.
const std::string kFourTexels = test::fourTexelPng();

TEST(GltfLoader, TexCoordsTurnToABottomLeftOriginAndTexturesToMaps) {
    test::TempDir dir;
    dir.write("four.png", kFourTexels);
    const ObjModel model = parseGltf(texturedSquare("four.png"), (dir / "square.gltf").string());
    ASSERT_EQ(model.meshes.size(), 1u);
    const Mesh& mesh = model.meshes[0];
    // glTF's v runs down the image, illum's up: v becomes 1 - v. Without NORMAL each corner of
    // the triangles (0, 1, 2) and (0, 2, 3) is a vertex of its own, with its own coordinate.
    ASSERT_EQ(mesh.uvs.size(), 6u);
    EXPECT_EQ(mesh.uvs[0], TexCoord(0, 0)); // (-1, -1), the bottom-left corner
    EXPECT_EQ(mesh.uvs[2], TexCoord(1, 1)); // (1, 1), the top-right
    EXPECT_EQ(mesh.uvs[5], TexCoord(0, 1)); // (-1, 1), the top-left
    ASSERT_EQ(model.materials.size(), 1u);
    const MaterialMaps& maps = model.materials[0].maps;
    ASSERT_TRUE(maps.colour);
    ASSERT_TRUE(maps.ke);
    EXPECT_EQ(maps.colour.texture, maps.ke.texture); // both colour: one decoding
    EXPECT_EQ(maps.colour.texture->width(), 2);
    EXPECT_EQ(maps.colour.sampling.wrap, TextureWrap::Clamp);
    EXPECT_EQ(maps.colour.sampling.filter, TextureFilter::Nearest);
    EXPECT_EQ(model.textureBytes, Texture::bytes(2, 2));
    EXPECT_EQ(model.files.back(), (dir / "square.gltf").string()); // images come by tinygltf
    // Integers not normalized (0 .. 65535) are no texture coordinates: an error.
    std::string integers = texturedSquare("four.png");
    const std::string floats = R"("componentType": 5126, "type": "VEC2")";
    integers.replace(integers.find(floats), floats.size(),
                     R"("componentType": 5123, "type": "VEC2")");
    const std::string path = (dir / "square.gltf").string();
    EXPECT_EQ(gltfError(integers, path), path + ": meshes[0].primitives[0].TEXCOORD_0: integer "
                                                "texture coordinates must be normalized");
}

// Unlit but for its emission, the square fills a 66 x 66 image (at the distance
// 1 / tan(fov / 2) = 1), and each quarter shows its texel, the image's top row at the top: in
// an external file, a data URI, and a .glb's buffer view alike.
TEST(GltfLoader, ASquareShowsEachTexelInItsQuarter) {
    test::TempDir dir;
    dir.write("four.png", kFourTexels);
    dir.write("file.gltf", texturedSquare("four.png"));
    dir.write("data.gltf", texturedSquare("data:image/png;base64," + base64(kFourTexels)));
    for (const char* file : {"file.gltf", "data.gltf"}) {
        SCOPED_TRACE(file);
        const SceneFile scene = test::sceneFileFromJson(
            R"({"image": {"width": 66, "height": 66}, "render": {"shading": "phong"},
                "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 90},
                "lights": [], "objects": [{"mesh": ")" +
                std::string(file) + R"("}]})",
            dir.path().string());
        const Image image = test::renderScene(scene);
        test::expectFourTexelQuarters(image);
    }
}

// KHR_texture_transform on the four-texel square (TEXCOORD_0 as texturedSquare's): the spec's
// quarter turn with offset (0, 1) shows the image turned clockwise, its example scale (1, -1)
// with offset (0, 1) turns it upside down, and (-1, 1) with offset (1, 0) mirrors it.
TEST(GltfLoader, ATextureTransformTurnsFlipsAndMirrorsTheImage) {
    test::TempDir dir;
    dir.write("four.png", kFourTexels);
    const Colour red(1, 0, 0), green(0, 1, 0), blue(0, 0, 1), white(1);
    struct Case {
        const char* transform;
        Colour topLeft, topRight, bottomLeft, bottomRight;
    };
    const Case cases[] = {
        {R"({"offset": [0, 1], "rotation": 1.5707963267948966})", blue, red, white, green},
        {R"({"offset": [0, 1], "scale": [1, -1]})", blue, white, red, green},
        {R"({"offset": [1, 0], "scale": [-1, 1]})", green, red, white, blue},
        // Scaled, then turned: (u, v) -> (0.5 v, 1 - u), the image's left column stretched.
        {R"({"offset": [0, 1], "rotation": 1.5707963267948966, "scale": [1, 0.5]})", blue, red,
         blue, red},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.transform);
        dir.write("t.gltf",
                  test::gltfSquare(R"({"emissiveFactor": [1, 1, 1], "emissiveTexture": {"index": 0,
                                       "extensions": {"KHR_texture_transform": )" +
                                       std::string(c.transform) + "}}}",
                                   "four.png",
                                   R"({"wrapS": 33071, "wrapT": 33071, "minFilter": 9728,
                                       "magFilter": 9728})"));
        const SceneFile scene = test::sceneFileFromJson(
            R"({"image": {"width": 66, "height": 66}, "render": {"shading": "phong"},
                "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 90},
                "lights": [], "objects": [{"mesh": "t.gltf"}]})",
            dir.path().string());
        const Image image = test::renderScene(scene);
        test::expectNear(image.at(16, 16), c.topLeft);
        test::expectNear(image.at(49, 16), c.topRight);
        test::expectNear(image.at(16, 49), c.bottomLeft);
        test::expectNear(image.at(49, 49), c.bottomRight);
    }
}

TEST(GltfLoader, AnImageThatCannotBeDrawnIsAnError) {
    test::TempDir dir;
    const std::string path = (dir / "square.gltf").string();
    EXPECT_EQ(gltfError(texturedSquare("missing.png"), path),
              path + ": images[0]: the image file missing.png cannot be read (cannot open: No "
                     "such file or directory)");
    EXPECT_EQ(gltfError(texturedSquare("data:image/png;base64," + base64("not a PNG")), path),
              path + ": materials[0].pbrMetallicRoughness.baseColorTexture: texture images[0]: "
                     "not a PNG or JPEG file");
    dir.write("four.png", kFourTexels);
    std::string json = texturedSquare("four.png");
    json.replace(json.find(R"("source": 0)"), 11, R"("source": 3)");
    EXPECT_EQ(gltfError(json, path),
              path + ": materials[0].pbrMetallicRoughness.baseColorTexture: textures[0] has no "
                     "image it can use (source 3; an extension's image, such as KTX2 or WebP, is "
                     "not read)");
}

const fs::path kSamples = "/usr/share/assimp/models/glTF2";

// The three encodings hold one model, and give one image: but the .gltf + .bin's sampler (as
// assimp's copy has it) mirrors its texture along s and clamps it along t where the others
// repeat it, and the box's u runs from 0 to 6 (a period a face), so that every other face shows
// the logo mirrored. With its wrap made theirs, its image is theirs too, pixel for pixel.
TEST(GltfLoader, BoxTexturedGivesOneImageFromEachEncoding) {
    if (!fs::exists(kSamples / "BoxTextured-glTF"))
        GTEST_SKIP() << "needs Debian's assimp-testmodels (scripts/deps.sh installs it)";
    std::vector<Image> images;
    for (const char* file :
         {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Embedded/BoxTextured.gltf",
          "BoxTextured-glTF-Binary/BoxTextured.glb"}) {
        SCOPED_TRACE(file);
        SceneFile scene = parseScene(
            R"({"image": {"width": 64, "height": 48},
                "camera": {"eye": [1.5, 1.2, 2.2], "target": [0, 0, 0]},
                "lights": [{"type": "ambient", "color": [0.2, 0.2, 0.2]},
                           {"type": "directional", "direction": [-1, -2, -1.5]}],
                "objects": [{"mesh": ")" +
                std::string(file) + R"("}]})",
            "box.json", kSamples.string());
        EXPECT_EQ(scene.scene.triangleCount(), 12u);
        // The Cesium logo, 211 texels a side: an image file, a data URI, a buffer view.
        TextureMap& map = scene.scene.materials.back().maps.colour;
        ASSERT_TRUE(map);
        EXPECT_EQ(map.texture->width(), 211);
        EXPECT_EQ(map.sampling.wrap, images.empty()
                                         ? TextureWraps(TextureWrap::Mirror, TextureWrap::Clamp)
                                         : TextureWraps(TextureWrap::Repeat));
        map.sampling.wrap = TextureWrap::Repeat;
        images.push_back(test::renderScene(scene));
    }
    EXPECT_TRUE(images[0].pixels == images[1].pixels) << "embedded differs from .gltf + .bin";
    EXPECT_TRUE(images[0].pixels == images[2].pixels) << ".glb differs from .gltf + .bin";
    int box = 0, sky = 0, hills = 0;
    for (const Colour& c : images[0].pixels) {
        box += c != Colour(0);
        // The logo's sky and hills, far from grey. The hills' texels have g about twice r, so
        // filtered (mixed with their neighbours at a level of the pyramid) they are asked for
        // less: 1.5 r.
        sky += c.b > 2 * c.r && c.b > c.g;
        hills += c.g > 1.5f * c.r && c.g > c.b;
    }
    EXPECT_GT(box, 64 * 48 / 5) << "the box fills a good part of the image";
    EXPECT_GT(sky, box / 10);
    EXPECT_GT(hills, box / 40) << box << " in the box";
}

} // namespace
} // namespace illum
