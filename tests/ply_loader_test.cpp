// PLY loading: the same mesh from ASCII, binary little- and big-endian files of every property
// type, unused elements and properties read past, the header and data checks with their exact
// places (line and column, or byte offset), the limits, and the Stanford bunny as a PLY.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "heap_counter.h"
#include "scene/obj_loader.h"
#include "scene/ply_loader.h"
#include "test_util.h"

namespace illum {
namespace {

// ---- a small PLY writer, enough to say the same thing in each encoding -------------------

struct PlyProperty {
    std::string type; // of the value, or a list's items
    std::string name;
    std::string countType; // a list's length type, or empty
};

struct PlyElement {
    std::string name;
    std::vector<PlyProperty> properties;
    std::vector<std::vector<double>> rows; // a list is its length, then its items
};

// `value` as `type` in the file's byte order.
void putBinary(std::string& out, const std::string& type, double value, bool bigEndian) {
    unsigned char bytes[8];
    std::size_t size = 0;
    auto put = [&]<class T>(T v) {
        size = sizeof v;
        std::memcpy(bytes, &v, size);
    };
    if (type == "char" || type == "int8")
        put(std::int8_t(value));
    else if (type == "uchar" || type == "uint8")
        put(std::uint8_t(value));
    else if (type == "short" || type == "int16")
        put(std::int16_t(value));
    else if (type == "ushort" || type == "uint16")
        put(std::uint16_t(value));
    else if (type == "int" || type == "int32")
        put(std::int32_t(value));
    else if (type == "uint" || type == "uint32")
        put(std::uint32_t(value));
    else if (type == "float" || type == "float32")
        put(float(value));
    else
        put(value);
    if (bigEndian != (std::endian::native == std::endian::big))
        std::reverse(bytes, bytes + size);
    out.append(reinterpret_cast<const char*>(bytes), size);
}

std::string plyFile(const std::string& format, const std::vector<PlyElement>& elements) {
    std::ostringstream header;
    header << "ply\nformat " << format << " 1.0\ncomment written by ply_loader_test\n";
    for (const PlyElement& e : elements) {
        header << "element " << e.name << ' ' << e.rows.size() << '\n';
        for (const PlyProperty& p : e.properties)
            header << "property "
                   << (p.countType.empty() ? p.type : "list " + p.countType + " " + p.type) << ' '
                   << p.name << '\n';
    }
    header << "end_header\n";
    std::string out = header.str();
    for (const PlyElement& e : elements)
        for (const std::vector<double>& row : e.rows) {
            std::size_t at = 0;
            std::ostringstream line;
            line.precision(17);
            for (const PlyProperty& p : e.properties) {
                const std::size_t items = p.countType.empty() ? 0 : std::size_t(row[at]);
                for (std::size_t i = 0; i <= items; ++i, ++at) {
                    const std::string& type = i == 0 && !p.countType.empty() ? p.countType : p.type;
                    if (format == "ascii")
                        line << (at ? " " : "") << row[at];
                    else
                        putBinary(out, type, row[at], format == "binary_big_endian");
                }
            }
            if (format == "ascii")
                out += line.str() + "\n";
        }
    return out;
}

// A quad and a triangle, over every property type, between elements illum does not use (one
// of fixed rows, one with a list) and beside properties it does not use.
std::vector<PlyElement> quadAndTriangle() {
    PlyElement edges{"edge", {{"int", "vertex1", ""}, {"uint8", "vertex2", ""}}, {{0, 1}, {1, 2}}};
    PlyElement vertices{"vertex",
                        {{"float", "x", ""},
                         {"double", "y", ""},
                         {"short", "z", ""},
                         {"float", "confidence", ""},
                         {"uchar", "red", ""},
                         {"uchar", "green", ""},
                         {"uchar", "blue", ""},
                         {"int8", "nx", ""},
                         {"float32", "ny", ""},
                         {"float64", "nz", ""},
                         {"ushort", "tag", ""}},
                        {{0, 0, 0, 0.5, 255, 0, 0, 0, 0, 2, 7},
                         {1, 0, 0, 0.5, 0, 255, 0, 0, 0, 2, 7},
                         {1, 1.25, 0, 0.5, 0, 0, 255, 0, 0, 2, 7},
                         {0, 1.25, 0, 0.5, 9, 9, 9, 0, 0, 2, 7},
                         {2, 0.5, -3, 0.5, 9, 9, 9, 0, 0, 0, 7}}};
    PlyElement faces{"face",
                     {{"int", "vertex_indices", "uchar"}, {"uint16", "flags", ""}},
                     {{4, 0, 1, 2, 3, 1}, {3, 1, 4, 2, 0}}};
    PlyElement extra{"material", {{"float", "weights", "uint"}}, {{2, 0.25, 0.75}, {0}}};
    return {edges, vertices, faces, extra};
}

using T = std::array<std::uint32_t, 3>;

TEST(PlyLoader, EveryEncodingGivesTheSameMesh) {
    test::TempDir dir;
    for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
        SCOPED_TRACE(format);
        const std::string path =
            dir.write(std::string(format) + ".ply", plyFile(format, quadAndTriangle()));
        const ObjModel model = loadPly(path);
        EXPECT_TRUE(model.warnings.empty()) << model.warnings.front();
        ASSERT_EQ(model.meshes.size(), 1u);
        const Mesh& mesh = model.meshes[0];
        EXPECT_EQ(mesh.material, -1);
        ASSERT_EQ(mesh.positions.size(), 5u);
        EXPECT_EQ(mesh.positions[2], Point3(1, 1.25f, 0));
        EXPECT_EQ(mesh.positions[4], Point3(2, 0.5f, -3));
        // The quad is convex: the fan from its first corner.
        ASSERT_EQ(mesh.triangles.size(), 3u);
        EXPECT_EQ(mesh.triangles[0], (T{0, 1, 2}));
        EXPECT_EQ(mesh.triangles[1], (T{0, 2, 3}));
        EXPECT_EQ(mesh.triangles[2], (T{1, 4, 2}));
        // The file's normals at unit length; the zero one (vertex 4) computed from its face.
        EXPECT_EQ(mesh.normals[0], Normal3(0, 0, 1));
        const Normal3 computed = glm::normalize(glm::cross(mesh.positions[4] - mesh.positions[1],
                                                           mesh.positions[2] - mesh.positions[1]));
        test::expectNear(mesh.normals[4], computed);
        EXPECT_EQ(model.files, std::vector<std::string>{path});
    }
}

TEST(PlyLoader, ReadsTheHandWrittenAsciiOfTheSpecification) {
    // Turk's example (a cube of six quads), with its comments, CRLF line ends, tabs and a
    // blank line; faces before the vertices would be read as well.
    test::TempDir dir;
    const std::string path = dir.write("cube.ply", "ply\r\n"
                                                   "format ascii 1.0\r\n"
                                                   "comment made by Greg Turk\r\n"
                                                   "element vertex 8\r\n"
                                                   "property float x\r\n"
                                                   "property float y\r\n"
                                                   "property float z\r\n"
                                                   "element face 6\r\n"
                                                   "property list uchar int vertex_index\r\n"
                                                   "end_header\r\n"
                                                   "0 0 0\r\n0 0 1\r\n0 1 1\r\n0 1 0\r\n"
                                                   "1 0 0\r\n1 0 1\r\n1 1 1\r\n1 1 0\r\n"
                                                   "4 0 1 2 3\r\n4 7 6 5 4\r\n\r\n"
                                                   "4 0 4 5 1\r\n4\t1 5 6 2\r\n"
                                                   "4 2 6 7 3\r\n4 3 7 4 0\r\n");
    const ObjModel model = loadPly(path);
    ASSERT_EQ(model.meshes.size(), 1u);
    EXPECT_EQ(model.meshes[0].positions.size(), 8u);
    EXPECT_EQ(model.meshes[0].triangles.size(), 12u);
    EXPECT_EQ(model.meshes[0].positions[6], Point3(1, 1, 1));
    EXPECT_EQ(model.meshes[0].triangles[2], (T{7, 6, 5}));
    // Computed normals point out of the cube, weighted by the triangles' areas around the
    // corner: vertex 0 is in both triangles of the x = 0 and y = 0 faces but in one of z = 0's.
    test::expectNear(model.meshes[0].normals[0], glm::normalize(Normal3(-2, -2, -1)), 1e-6f);
}

// What loading `bytes` as a PLY says: the error, or that it loaded.
std::string plyError(const std::string& bytes, const Limits& limits = {}) {
    try {
        parsePly(bytes, "m.ply", limits);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(loaded without an error)";
}

const std::string kTriangleHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                    "property float y\nproperty float z\nelement face 1\n"
                                    "property list uchar int vertex_indices\nend_header\n";

std::string binaryTriangle(const std::string& format) {
    return plyFile(format, {{"vertex",
                             {{"float", "x", ""}, {"float", "y", ""}, {"float", "z", ""}},
                             {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                            {"face", {{"int", "vertex_indices", "uchar"}}, {{3, 0, 1, 2}}}});
}

// Texture coordinates by each of their names, in every encoding, as the file gives them (v = 0
// at the image's bottom, as OBJ's); a file with none gives a mesh with none.
TEST(PlyLoader, TextureCoordinatesByEachOfTheirNames) {
    test::TempDir dir;
    for (auto [u, v] : {std::pair{"u", "v"}, std::pair{"s", "t"},
                        std::pair{"texture_u", "texture_v"}, std::pair{"texture_s", "texture_t"}})
        for (const char* format : {"ascii", "binary_big_endian"}) {
            SCOPED_TRACE(std::string(u) + " " + format);
            const std::string path = dir.write(
                "uv.ply",
                plyFile(format, {{"vertex",
                                  {{"float", "x", ""},
                                   {"float", "y", ""},
                                   {"float", "z", ""},
                                   {"float", u, ""},
                                   {"double", v, ""}},
                                  {{0, 0, 0, 0.25, 0.5}, {1, 0, 0, 1, 0}, {0, 1, 0, 0, -2}}},
                                 {"face", {{"int", "vertex_indices", "uchar"}}, {{3, 0, 1, 2}}}}));
            const ObjModel model = loadPly(path);
            ASSERT_EQ(model.meshes.size(), 1u);
            EXPECT_EQ(model.meshes[0].uvs, (std::vector<TexCoord>{{0.25f, 0.5f}, {1, 0}, {0, -2}}));
        }
    const ObjModel none = loadPly(dir.write("none.ply", binaryTriangle("ascii")));
    EXPECT_TRUE(none.meshes.at(0).uvs.empty());
}

// MeshLab's texture coordinates: a face's "texcoord" list, u and v for each corner. A vertex
// whose corners' coordinates differ (the square's corner 0, on the seam between its two
// triangles) is copied for each; one whose corners agree (corner 2) stays one.
TEST(PlyLoader, TextureCoordinatesPerFaceCornerCopyTheVerticesTheySplit) {
    const std::vector<PlyElement> square = {
        {"vertex",
         {{"float", "x", ""}, {"float", "y", ""}, {"float", "z", ""}},
         {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
        {"face",
         {{"int", "vertex_indices", "uchar"}, {"float", "texcoord", "uchar"}},
         {{3, 0, 1, 2, 6, 0, 0, 1, 0, 1, 1}, {3, 0, 2, 3, 6, 0.5, 0, 1, 1, 0, 1}}}};
    for (const char* format : {"ascii", "binary_little_endian"}) {
        SCOPED_TRACE(format);
        const ObjModel model = parsePly(plyFile(format, square), "m.ply");
        ASSERT_EQ(model.meshes.size(), 1u);
        const Mesh& m = model.meshes[0];
        EXPECT_EQ(m.positions,
                  (std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {0, 1, 0}}));
        EXPECT_EQ(m.uvs, (std::vector<TexCoord>{{0, 0}, {1, 0}, {1, 1}, {0.5f, 0}, {0, 1}}));
        EXPECT_EQ(m.triangles, (std::vector<T>{{0, 1, 2}, {3, 2, 4}}));
        EXPECT_EQ(m.normals.size(), 5u);
    }
    std::vector<PlyElement> shortList = square;
    shortList[1].rows[1] = {3, 0, 2, 3, 4, 0.5, 0, 1, 1};
    EXPECT_EQ(plyError(plyFile("ascii", shortList)),
              "m.ply:17:1: face 1 has 4 texcoord values for its 3 corners (u and v for each)");
}

TEST(PlyLoader, BadFilesSayWhatAndWhere) {
    EXPECT_EQ(plyError(kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
              "(loaded without an error)");
    struct Row {
        std::string bytes, expected;
    };
    const std::string big = binaryTriangle("binary_big_endian");
    std::string nanX = big;
    const std::size_t data = big.find("end_header\n") + 11;
    nanX.replace(data + 12, 4, "\x7f\xc0\x00\x00", 4); // vertex 1's x: a quiet NaN
    std::string indexBeyond = big;
    indexBeyond.replace(big.size() - 4, 4, "\x00\x00\x00\x03", 4);
    const std::vector<Row> rows = {
        {"", "m.ply:1:1: not a PLY file: its first line must be \"ply\""},
        {"OFF\n3 1 0\n", "m.ply:1:1: not a PLY file: its first line must be \"ply\""},
        {"ply\nformat ascii 1.0\nelement vertex 1\n",
         "m.ply:4:1: the header ends without end_header"},
        {"ply\n" + std::string(kMaxPlyHeaderBytes, '\n'),
         "m.ply:65534:1: the header has no end_header in its first 64 KiB"},
        {"ply\nformat ascii 2.0\nend_header\n",
         "m.ply:2:14: PLY version \"2.0\" is not supported (only 1.0)"},
        {"ply\nformat utf8 1.0\nend_header\n",
         "m.ply:2:8: unknown format \"utf8\" (ascii, binary_little_endian, binary_big_endian)"},
        {"ply\nelement vertex 1\nend_header\n", "m.ply:3:1: the header has no format line"},
        {"ply\nformat ascii 1.0\nproperty float x\nend_header\n",
         "m.ply:3:1: a property before the first element"},
        {"ply\nformat ascii 1.0\nelement vertex -1\nend_header\n",
         "m.ply:3:16: element count \"-1\" is not a whole number"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\nend_header\n",
         "m.ply:4:10: unknown property type \"half\" (char, uchar, short, ushort, int, uint, "
         "float, double, or int8 ... float64)"},
        {"ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n"
         "end_header\n",
         "m.ply:4:15: a list's length must have an integer type, not float"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float x\n"
         "end_header\n",
         "m.ply:5:16: property \"x\" of element \"vertex\" is declared twice"},
        {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
         "end_header\n0 0\n",
         "m.ply:3:1: the vertex element needs the properties x, y and z"},
        {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar float vertex_indices\n"
         "end_header\n",
         "m.ply:4:27: \"vertex_indices\" must be a list of integers"},
        // Counts are held to the file's size before anything is read or allocated.
        {"ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
         "property float y\nproperty float z\nend_header\n" +
             std::string(100, '\0'),
         "m.ply:3:1: the header declares 4000000000 \"vertex\" rows of at least 12 bytes, more "
         "than the 100 bytes of data the file holds"},
        // ASCII data: at the value's line and column.
        {kTriangleHeader + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
         "m.ply:11:3: y of vertex 1 is not a finite number"},
        {kTriangleHeader + "0 0 0\n1 1e39 0\n0 1 0\n3 0 1 2\n",
         "m.ply:11:3: y of vertex 1 is out of range"},
        {kTriangleHeader + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n",
         "m.ply:11:3: y of vertex 1: \"zero\" is not a number"},
        {kTriangleHeader + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
         "m.ply:11:4: the line ends before z of vertex 1 (the header declares 3 properties for "
         "each vertex)"},
        {kTriangleHeader + "0 0 0\n1 0 0 1\n0 1 0\n3 0 1 2\n",
         "m.ply:11:7: vertex 1 has more values than the header declares (3 properties)"},
        {kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
         "m.ply:13:7: vertex index 3 of face 0 is out of range (3 vertices)"},
        {kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
         "m.ply:13:5: vertex index -1 of face 0 is out of range (3 vertices)"},
        {kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
         "m.ply:13:1: face 0 needs at least 3 vertices, this one has 2"},
        {kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n",
         "m.ply:13:1: vertex_indices of face 0: 256 is out of range for uchar"},
        {kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n",
         "m.ply:13:5: vertex_indices of face 0: \"1.5\" is not an integer"},
        {kTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1    ",
         "m.ply:13:10: the file ends inside face 0 (the header declares 1)"},
        // Binary data: at the value's byte offset.
        {nanX,
         "m.ply: byte " + std::to_string(data + 12) + ": x of vertex 1 is not a finite number"},
        {indexBeyond, "m.ply: byte " + std::to_string(big.size() - 4) +
                          ": vertex index 3 of face 0 is out of range (3 vertices)"},
        {big.substr(0, big.size() - 2),
         "m.ply: byte " + std::to_string(big.size() - 13) +
             ": vertex_indices of face 0: a list of 3 items is longer than the rest of the file"},
    };
    for (const Row& row : rows)
        EXPECT_EQ(plyError(row.bytes), row.expected) << printable(row.bytes.substr(0, 200));
}

TEST(PlyLoader, ListsLongerThanTheFileAreRefusedBeforeTheyAreRead) {
    // A face that claims four billion corners in a file of a few bytes.
    const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "element face 1\nproperty list uint int vertex_indices\n"
                               "end_header\n";
    std::string bytes = header + std::string(36, '\0') + "\xff\xff\xff\xff" + std::string(12, '\0');
    EXPECT_EQ(plyError(bytes), "m.ply: byte " + std::to_string(header.size() + 36) +
                                   ": vertex_indices of face 0: a list of 4294967295 items is "
                                   "longer than the rest of the file");
}

TEST(PlyLoader, LimitsAreCheckedBeforeTheWork) {
    const std::string bytes = binaryTriangle("binary_little_endian");
    Limits triangles;
    triangles.maxTriangles = 0;
    EXPECT_EQ(plyError(bytes, triangles),
              "m.ply: byte " + std::to_string(bytes.size() - 13) +
                  ": the scene has more than 0 triangles; raise the limit with --max-triangles");
    Limits memory;
    memory.maxMemoryBytes = 100;
    EXPECT_EQ(plyError(bytes, memory),
              "m.ply: loading it would take about 1 MiB, more than the limit of 100 bytes; raise "
              "it with --max-memory");
}

TEST(PlyLoader, PointCloudsAndUnknownHeaderLinesWarn) {
    test::TempDir dir;
    const ObjModel points = loadPly(
        dir.write("points.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                "property float y\nproperty float z\nend_header\n"
                                "0 0 0\n1 1 1\n"));
    EXPECT_TRUE(points.meshes.empty());
    ASSERT_EQ(points.warnings.size(), 1u);
    EXPECT_EQ(points.warnings[0],
              (dir / "points.ply").string() +
                  ":8: the file has no faces (a point cloud?); nothing to draw");
    // Faces, none with an area, are not a point cloud (a quad on a line is split into none).
    const ObjModel line =
        parsePly("ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                 "end_header\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n4 0 1 2 3\n",
                 "l.ply");
    EXPECT_TRUE(line.meshes.empty());
    ASSERT_FALSE(line.warnings.empty());
    EXPECT_NE(line.warnings.back().find("none of the file's 1 face has an area; nothing to draw"),
              std::string::npos)
        << line.warnings.back();
    // Blender 2.47 wrote a comment without its keyword (assimp's Wuson.ply).
    const ObjModel blender =
        parsePly("ply\nformat ascii 1.0\nCreated by Blender3D 247\n" + kTriangleHeader.substr(21) +
                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                 "b.ply");
    ASSERT_EQ(blender.meshes.size(), 1u);
    EXPECT_EQ(blender.warnings,
              std::vector<std::string>{"b.ply:3: unknown header line \"Created ...\"; ignored"});
}

// The bunny as a PLY, written here from the gallery's OBJ: big-endian binary, one list of
// corners per face.
std::string bunnyPly() {
    const ObjModel obj = loadObj(std::string(ILLUM_SOURCE_DIR) + "/scenes/models/bunny.obj");
    const Mesh& mesh = obj.meshes.at(0);
    PlyElement vertices{"vertex", {{"float", "x", ""}, {"float", "y", ""}, {"float", "z", ""}}, {}};
    for (const Point3& p : mesh.positions)
        vertices.rows.push_back({p.x, p.y, p.z});
    PlyElement faces{"face", {{"int", "vertex_indices", "uchar"}}, {}};
    for (const auto& t : mesh.triangles)
        faces.rows.push_back({3, double(t[0]), double(t[1]), double(t[2])});
    return plyFile("binary_big_endian", {vertices, faces});
}

TEST(PlyLoader, TheBunnyRendersAsItsObjDoes) {
    test::TempDir dir;
    dir.write("bunny.ply", bunnyPly());
    std::filesystem::copy_file(std::string(ILLUM_SOURCE_DIR) + "/scenes/models/bunny.obj",
                               dir / "bunny.obj");
    auto scene = [&](const std::string& mesh) {
        return test::sceneFileFromJson(
            R"({"image": {"width": 96, "height": 72},
                "camera": {"eye": [0, 0.6, 2.2], "target": [0, 0.45, 0]},
                "lights": [{"type": "ambient", "color": [0.2, 0.2, 0.2]},
                           {"type": "point", "position": [2, 3, 2], "color": [1, 0.9, 0.8]}],
                "materials": {"clay": {"color": [0.8, 0.6, 0.5], "ks": 0.4}},
                "objects": [{"mesh": ")" +
                mesh + R"(", "material": "clay", "scale": 0.1, "rotate": [0, 90, 0]}]})",
            dir.path().string());
    };
    const SceneFile ply = scene("bunny.ply"), obj = scene("bunny.obj");
    ASSERT_EQ(ply.scene.triangleCount(), obj.scene.triangleCount());
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Raycast}) {
        RenderOptions options = ply.options;
        options.hsr = hsr;
        const Image a = test::renderScene(ply.scene, options);
        const Image b = test::renderScene(obj.scene, options);
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        EXPECT_TRUE(a.pixels == b.pixels) << "the PLY bunny differs from the OBJ";
        int lit = 0;
        for (const Colour& c : a.pixels)
            lit += c.r > 0.1f;
        EXPECT_GT(lit, 96 * 72 / 20) << "the bunny covers a good part of the image";
    }
}

TEST(PlyLoader, TheMemoryEstimateBoundsWhatLoadingAllocates) {
    test::TempDir dir;
    for (const std::string& name : {std::string("bunny"), std::string("polygon")}) {
        SCOPED_TRACE(name);
        std::string bytes;
        if (name == "bunny") {
            bytes = bunnyPly();
        } else {
            PlyElement vertices{
                "vertex", {{"float", "x", ""}, {"float", "y", ""}, {"float", "z", ""}}, {}};
            PlyElement faces{"face", {{"int", "vertex_indices", "uint"}}, {{20000}}};
            for (int i = 0; i < 20000; ++i) {
                const double a = 6.283185307 * i / 20000;
                vertices.rows.push_back({std::cos(a), std::sin(a), 0});
                faces.rows[0].push_back(i);
            }
            bytes = plyFile("ascii", {vertices, faces});
        }
        const std::string path = dir.write(name + ".ply", bytes);
        const std::size_t before = test::resetHeapPeak();
        loadPly(path);
        const std::uint64_t peak = test::heapPeak() - before;
        Limits tight;
        tight.maxMemoryBytes = peak - 1;
        EXPECT_THROW(loadPly(path, tight), InputError) << "peak " << peak;
        Limits roomy;
        roomy.maxMemoryBytes = 4 * peak;
        EXPECT_NO_THROW(loadPly(path, roomy)) << "peak " << peak;
    }
}

} // namespace
} // namespace illum
