// The bad-input corpus, end to end: the real illum binary on each malformed scene, mesh, path
// or limit in tests/bad_inputs/ (or built here, where it is a folder, a permission or a name),
// and the exact line it must print: exit 2, "illum: error: FILE:LINE:COL: what (json.path)",
// nothing on stdout, and the output folder exactly as it was. The loaders' own tables
// (scene_loader_test, obj_loader_test) hold the finer cases; this is what a user sees.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

const fs::path kInputs = fs::path(ILLUM_SOURCE_DIR) / "tests" / "bad_inputs";

struct BadInput {
    const char* name;
    // The command after "illum render" (or "illum explain", where it starts "explain "), run in
    // tests/bad_inputs; {tmp} is a fresh folder, and
    // "-o {tmp}/out/out.png" is added unless the row names its own output.
    std::string args;
    // The line after "illum: error: ", with {in} (tests/bad_inputs) and {tmp} filled in.
    std::string expected;
    // What the row builds in {tmp} before the run.
    std::function<void(const fs::path& tmp)> setup = nullptr;
    // The row needs file permissions to bind, which they do not for root: it then runs as
    // nobody (runuser), or is skipped where that is impossible.
    bool unprivileged = false;
};

std::ostream& operator<<(std::ostream& out, const BadInput& row) {
    return out << row.name;
}

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

using test::readFile;

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// A scene in {tmp} whose one object is the mesh at `mesh` (relative to the scene).
void meshScene(const fs::path& tmp, const std::string& mesh) {
    writeFile(tmp / "scene.json", "{\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0]},\n"
                                  " \"objects\": [{\"mesh\": \"" +
                                      mesh + "\"}]}\n");
}

// A scene in {tmp}/scenes whose mesh `name` reaches {tmp}/mesh.obj, outside its folder.
void meshOutside(const fs::path& tmp, const std::string& name) {
    fs::copy_file(kInputs / "obj" / "four-triangles.obj", tmp / "mesh.obj");
    fs::create_directories(tmp / "scenes");
    meshScene(tmp / "scenes", name);
}

// A scene in {tmp} that uses the committed mesh obj/NAME by its absolute path.
std::function<void(const fs::path&)> objRow(const std::string& name) {
    return [name](const fs::path& tmp) { meshScene(tmp, (kInputs / "obj" / name).string()); };
}

// The committed meshes are outside {tmp}, the scene's folder: their folder is allowed.
std::string objArgs() {
    return "{tmp}/scene.json --allow-path {in}/obj";
}

// A token of `size` bytes as a file may hold one, and the most of it a message may quote.
std::string huge(char c, std::size_t size = 1 << 20) {
    return std::string(size, c);
}
std::string quoted(char c) {
    return std::string(kQuotedToken, c) + "...";
}

// A glTF of one triangle whose one buffer is `buffer` (its JSON keys).
std::string gltfTriangle(const std::string& buffer) {
    return R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
               "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
               "accessors": [{"bufferView": 0, "componentType": 5126, "type": "VEC3", "count": 3}],
               "bufferViews": [{"buffer": 0, "byteLength": 36}], "buffers": [{)" +
           buffer + "}]}";
}

// The header of a PLY file of `vertices` vertices (x, y, z floats) and one face.
std::string plyTriangleHeader(const std::string& format, const std::string& vertices) {
    return "ply\nformat " + format + " 1.0\nelement vertex " + vertices +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
           "property list uchar int vertex_indices\nend_header\n";
}

// The header of an ASCII PLY file of 3 vertices (x, y, z floats and red, green, blue of `type`)
// and one face.
std::string plyColourHeader(const std::string& type) {
    return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
           "property float z\nproperty " +
           type + " red\nproperty " + type + " green\nproperty " + type +
           " blue\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
}

const std::string kNotUtf8Name = "sc\xE8ne-\xFF.json"; // Latin-1 and a byte no UTF-8 has

std::vector<BadInput> badInputs() {
    return {
        // Scenes: types, keys, numbers, syntax.
        {"WrongType", "scenes/width-is-a-string.json",
         "scenes/width-is-a-string.json:2:21: expected an integer, found a string (image.width)"},
        {"UnknownKey", "scenes/unknown-key.json",
         R"(scenes/unknown-key.json:3:27: unknown key "materal" (objects[0].materal))"},
        {"NanInJson", "scenes/nan.json",
         "scenes/nan.json:1:59: invalid JSON: syntax error while parsing value - invalid literal; "
         "last read: '\"fov\": N'"},
        {"NumberBeyondADouble", "scenes/number-beyond-a-double.json",
         "scenes/number-beyond-a-double.json:2:44: number 1e400 is out of range "
         "(objects[0].translate[1])"},
        {"IntegerBeyond64Bits", "scenes/integer-beyond-64-bits.json",
         "scenes/integer-beyond-64-bits.json:2:24: value 1e+20 is out of range [1, 65536] "
         "(render.samples)"},
        {"IorZero", "scenes/ior-zero.json",
         "scenes/ior-zero.json:2:52: ior must be greater than 0 (materials.glass.ior)"},
        {"NegativeReflectivity", "scenes/negative-reflectivity.json",
         "scenes/negative-reflectivity.json:2:43: value -0.5 is out of range [0, 1] "
         "(materials.mirror.reflectivity)"},
        {"IorNegative", "scenes/ior-negative.json",
         "scenes/ior-negative.json:2:52: ior must be greater than 0 (materials.glass.ior)"},
        {"NegativeReflectivityChannel", "scenes/negative-reflectivity-channel.json",
         "scenes/negative-reflectivity-channel.json:2:49: value -0.1 is out of range [0, 1] "
         "(materials.mirror.reflectivity[1])"},
        {"GlossBeyond90", "scenes/gloss-above-90.json",
         "scenes/gloss-above-90.json:2:55: value 91 is out of range [0, 90] "
         "(materials.mirror.gloss)"},
        {"UnknownTexture", "scenes/unknown-texture.json",
         "scenes/unknown-texture.json:2:35: unknown texture \"wood\" (materials.m.color_map)"},
        {"WrapOfThree", "scenes/wrap-of-three.json",
         "scenes/wrap-of-three.json:2:44: expected a wrap or [along u, along v] "
         "(textures.t.wrap)"},
        {"BumpScaleTooLarge", "scenes/bump-scale-too-large.json",
         "scenes/bump-scale-too-large.json:2:36: value 10000000.0 is out of range [-1000000, "
         "1000000] "
         "(materials.m.bump_scale)"},
        {"UnknownNormalMap", "scenes/unknown-normal-map.json",
         "scenes/unknown-normal-map.json:2:36: unknown texture \"bricks\" "
         "(materials.m.normal_map)"},
        {"TextureFileMissing", "scenes/texture-file-missing.json",
         "scenes/texture-file-missing.json:2:32: texture scenes/no-such-wood.png: cannot open: "
         "No such file or directory (textures.wood.file)"},
        {"CheckerWithOneColour", "scenes/checker-one-colour.json",
         "scenes/checker-one-colour.json:2:43: a checker needs two colors "
         "(textures.c.checker.colors)"},
        {"CheckerBeyond256Squares", "scenes/checker-257-squares.json",
         "scenes/checker-257-squares.json:2:44: value 257 is out of range [1, 256] "
         "(textures.c.checker.squares)"},
        {"MaxDepthBeyond64", "scenes/max-depth-65.json",
         "scenes/max-depth-65.json:2:26: value 65 is out of range [0, 64] (render.max_depth)"},
        // Global illumination: the method's name, and what path tracing allows.
        {"GiUnknown", "scenes/gi-unknown.json",
         "scenes/gi-unknown.json:2:19: unknown value \"photons\"; expected one of none, "
         "radiosity, path (render.gi)"},
        {"PathSamplesBeyond65536", "scenes/path-samples-beyond-65536.json",
         "scenes/path-samples-beyond-65536.json:2:38: value 65537 is out of range [1, 65536] "
         "(render.samples)"},
        {"SamplesBeyond256WithoutPath", "scenes/sphere.json --samples 300",
         "samples must be between 1 and 256 (up to 65536 with --gi path)"},
        // The file's samples are checked against the gi the flags leave: at the file's place.
        {"FileSamplesBeyond256WithoutPath", "scenes/path-samples-300.json --gi none",
         "scenes/path-samples-300.json:2:38: samples must be between 1 and 256 (up to 65536 with "
         "--gi path) (render.samples)"},
        {"TimeLimitWithoutPath", "scenes/sphere.json --time-limit 5",
         "--time-limit is for --gi path, which stops at a whole number of samples per pixel; "
         "--timeout bounds any render"},
        {"PassesUnderPath", "scenes/sphere.json --gi path --passes diffuse",
         "--passes are the local model's terms; they are not drawn when gi is path"},
        {"FilePassesUnderPath", "scenes/passes-under-path.json",
         "scenes/passes-under-path.json:2:37: the passes are the local model's terms; they are "
         "not drawn when gi is path (render.passes)"},
        {"FilePatchesBeyondTheLimit", "scenes/patches-beyond-the-limit.json",
         "scenes/patches-beyond-the-limit.json:2:46: radiosity: patches of size 0.01 would be "
         "16006482, more than the limit of 16384; raise render.patch_size or --max-patches "
         "(render.patch_size)"},
        // Past 2^16 cuts a side a triangle's count is clamped: a lower bound, said so.
        {"FilePatchesClampedAtTheMostCuts", "scenes/patches-clamped.json",
         "scenes/patches-clamped.json:2:46: radiosity: patches of size 1e-09 would be at least "
         "8589934592, more than the limit of 16384; raise render.patch_size or --max-patches "
         "(render.patch_size)"},
        {"ExplainUnderPath", "explain scenes/sphere.json 0 0 --gi path",
         "illum explain shows the local model's equation; it does not take --gi path"},
        // The scene's own gi, no flag: said at the file's render.gi, with the flag that helps
        // (it named --gi, never given).
        {"ExplainUnderTheFilesPath", "explain scenes/gi-path.json 0 0",
         "scenes/gi-path.json:2:19: illum explain shows the local model's equation, not path's; "
         "pass --gi none to explain it (render.gi)"},
        {"PassesUnderTheFilesPath", "scenes/gi-path.json --passes diffuse",
         "scenes/gi-path.json:2:19: --passes are the local model's terms; they are not drawn "
         "when gi is path; pass --gi none to draw them (render.gi)"},
        // Radiosity's settings (docs/global-illumination.md).
        {"PatchSizeZero", "scenes/patch-size-zero.json",
         "scenes/patch-size-zero.json:2:27: value 0 is out of range [1e-12, 1e+12] "
         "(render.patch_size)"},
        {"RadiosityToleranceAboveOne", "scenes/radiosity-tolerance-two.json",
         "scenes/radiosity-tolerance-two.json:2:36: value 2 is out of range [1e-09, 1] "
         "(render.radiosity_tolerance)"},
        {"RadiositySpecularNotBoolean", "scenes/radiosity-specular-string.json",
         "scenes/radiosity-specular-string.json:2:35: expected true or false, found a string "
         "(render.radiosity_specular)"},
        // The eye: each value in its range, and the combinations that mean something.
        {"EyeSeverityAboveOne", "scenes/eye-severity-above-one.json",
         "scenes/eye-severity-above-one.json:2:47: value 1.5 is out of range [0, 1] "
         "(eye.severity)"},
        {"EyeUnknownVision", "scenes/eye-unknown-vision.json",
         "scenes/eye-unknown-vision.json:2:20: unknown value \"colourblind\"; expected one of "
         "normal, protanopia, deuteranopia, tritanopia, protanomaly, deuteranomaly, tritanomaly, "
         "achromatopsia (eye.vision)"},
        {"EyeNegativeFilter", "scenes/eye-negative-filter.json",
         "scenes/eye-negative-filter.json:2:24: value -0.5 is out of range [0, 1] "
         "(eye.filter[1])"},
        {"EyeSeverityForADichromacy", "scenes/eye-severity-for-a-dichromacy.json",
         "scenes/eye-severity-for-a-dichromacy.json:2:46: only protanomaly, deuteranomaly and "
         "tritanomaly take a severity (protanopia, deuteranopia and tritanopia are their "
         "severity 1) (eye.severity)"},
        {"EyeAnomalyWithoutSeverity", "scenes/eye-anomaly-without-severity.json",
         "scenes/eye-anomaly-without-severity.json:2:20: protanomaly, deuteranomaly and "
         "tritanomaly need a severity from 0 to 1 (\"severity\", or --vision NAME:SEVERITY) "
         "(eye.vision)"},
        {"EyeBrettelForAnAnomaly", "scenes/eye-brettel-for-an-anomaly.json",
         "scenes/eye-brettel-for-an-anomaly.json:2:61: the brettel model simulates the "
         "dichromacies only (protanopia, deuteranopia, tritanopia); use machado for the others "
         "(eye.model)"},
        {"VisionFlagSeverityAboveOne", "scenes/sphere.json --vision protanomaly:2",
         "--vision: the severity \"2\" is not a number from 0 to 1"},
        {"VisionFlagUnknownName", "scenes/sphere.json --vision purple",
         "--vision: unknown vision \"purple\"; expected one of normal, protanopia, "
         "deuteranopia, tritanopia, protanomaly, deuteranomaly, tritanomaly, achromatopsia"},
        {"EyeFilterFlagNegative", "scenes/sphere.json --eye-filter 1,-1,1",
         "--eye-filter: expected R,G,B, three numbers from 0 to 1, found \"1,-1,1\""},
        {"VisionModelFlagForAnAnomaly",
         "scenes/sphere.json --vision tritanomaly:0.3 --vision-model brettel",
         "--vision-model: the brettel model simulates the dichromacies only (protanopia, "
         "deuteranopia, tritanopia); use machado for the others"},
        // The per-term images: a pass illum has, of a light the scene has.
        {"PassesFlagUnknownPass", "scenes/sphere.json --passes diffuse,glow",
         "--passes: unknown pass \"glow\"; expected all, or a list of emissive, ambient, "
         "diffuse, specular, reflection, refraction, background, fog_light, shadow, fog, depth, "
         "normal, albedo, object"},
        {"PassesFlagLightOutOfRange", "scenes/sphere.json --passes diffuse:0",
         "--passes: the pass diffuse:0 names light 0, but the scene has no lights"},
        {"PassesFlagLightOnAPassOfNoLight", "scenes/sphere.json --passes depth:1",
         "--passes: the pass \"depth\" is of no one light; only diffuse, specular and shadow "
         "take :LIGHT"},
        {"PassesUnknownPass", "scenes/passes-unknown.json",
         "scenes/passes-unknown.json:2:34: unknown pass \"glow\"; expected all, or a list of "
         "emissive, ambient, diffuse, specular, reflection, refraction, background, fog_light, "
         "shadow, fog, depth, normal, albedo, object (render.passes[1])"},
        {"PassesLightOutOfRange", "scenes/passes-light-out-of-range.json",
         "scenes/passes-light-out-of-range.json:2:24: the pass shadow:1 names light 1, but the "
         "scene has 1 light (index 0) (render.passes[0])"},
        {"ExplainPixelOutsideTheImage", "explain scenes/sphere.json 800 10",
         "the pixel (800, 10) is outside the 800 x 600 image"},
        {"ExplainPixelOutsideTheImageAbove", "explain scenes/sphere.json 0 -1 --width 20",
         "the pixel (0, -1) is outside the 20 x 600 image"},
        {"AreaLightWithParallelEdges", "scenes/area-light-parallel-edges.json",
         "scenes/area-light-parallel-edges.json:2:58: the rectangle has no area: u x v is zero "
         "(u and v are parallel or zero) (lights[0].u)"},
        {"AreaLightOfRadiusZero", "scenes/area-light-radius-zero.json",
         "scenes/area-light-radius-zero.json:2:63: value 0 is out of range [1e-12, 1e+12] "
         "(lights[0].radius)"},
        {"LocalOnlyNotABoolean", "scenes/local-only-not-a-boolean.json",
         "scenes/local-only-not-a-boolean.json:3:28: expected true or false, found a number "
         "(lights[0].local_only)"},
        {"AreaLightWithNoSamples", "scenes/area-light-no-samples.json",
         "scenes/area-light-no-samples.json:2:96: value 0 is out of range [1, 4096] "
         "(lights[0].samples)"},
        {"AreaLightWithAMillionSamples", "scenes/area-light-million-samples.json",
         "scenes/area-light-million-samples.json:2:96: value 1000000 is out of range [1, 4096] "
         "(lights[0].samples)"},
        {"NegativeSize", "scenes/negative-size.json",
         "scenes/negative-size.json:2:32: value -2 is out of range [1e-12, 1e+12] "
         "(objects[0].cube.size)"},
        {"TransformedBeyondTheLargestCoordinate", "scenes/transformed-beyond-1e12.json",
         "scenes/transformed-beyond-1e12.json:3:14: the transformed object has a coordinate "
         "beyond 1e12 in magnitude (objects[1])"},
        {"CoordinateBeyondTheLargest", "scenes/coordinate-beyond-1e12.json",
         "scenes/coordinate-beyond-1e12.json:1:27: value 10000000000000.0 is out of range "
         "[-1e+12, 1e+12] (camera.eye[2])"},
        // Lower bounds said as they are: 1e-300 is greater than 0, but no float is.
        {"NearBelowTheSmallest", "scenes/near-below-the-smallest.json",
         "scenes/near-below-the-smallest.json:1:60: value 1e-300 is out of range [1e-12, 1e+12] "
         "(camera.near)"},
        {"RadiusBelowTheSmallest", "scenes/radius-below-the-smallest.json",
         "scenes/radius-below-the-smallest.json:2:36: value 1e-300 is out of range "
         "[1e-12, 1e+12] (objects[0].sphere.radius)"},
        // Below 180, but 180 as a float: the bound says how near 180 a fov may come.
        {"FovAHairBelow180", "scenes/fov-a-hair-below-180.json",
         "scenes/fov-a-hair-below-180.json:1:59: value 179.99999999 is out of range "
         "[0.001, 179.999] (camera.fov)"},
        // A key is echoed in the message: its control characters are escaped, so the message
        // stays one line and a NUL does not end it.
        {"KeyWithControlCharacters", "scenes/key-with-control-characters.json",
         R"(scenes/key-with-control-characters.json:2:2: unknown key "x\x00y\x1b[31m\nillum: ok" )"
         R"((x\x00y\x1b[31m\nillum: ok))"},
        {"EmptyScene", "scenes/empty.json",
         "scenes/empty.json:1:1: invalid JSON: syntax error while parsing value - unexpected end "
         "of input; expected '[', '{', or a literal"},
        {"NotUtf8InsideTheScene", "scenes/not-utf-8.json",
         "scenes/not-utf-8.json:2:21: invalid JSON: syntax error while parsing object key - "
         "invalid string: ill-formed UTF-8 byte; last read: '\"caf\\xe9\"'; expected string "
         "literal"},
        {"NestingTooDeep", "scenes/nesting-65-deep.json",
         "scenes/nesting-65-deep.json:1:70: nesting deeper than 64 levels; raise the limit with "
         "--max-json-depth"},

        // A message quotes at most kQuotedToken characters of a token, however long it is: a
        // key, a number or a value of 10 MB gave a line of 10 to 20 MB (1 MB shows it here).
        {"HugeKey", "{tmp}/scene.json",
         "{tmp}/scene.json:1:68: unknown key \"" + quoted('k') + "\" (" + quoted('k') + ")",
         [](const fs::path& tmp) {
             writeFile(tmp / "scene.json", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},)"
                                           R"( "objects": [], ")" +
                                               huge('k') + "\": 1}");
         }},
        {"HugeNumber", "{tmp}/scene.json",
         "{tmp}/scene.json:1:21: number " + quoted('9') + " is out of range (image.width)",
         [](const fs::path& tmp) {
             writeFile(tmp / "scene.json", R"({"image": {"width": )" + huge('9') + "}}");
         }},
        {"HugeValue", "{tmp}/scene.json",
         "{tmp}/scene.json:1:20: unknown value \"" + quoted('z') +
             "\"; expected one of zbuffer, painter, painter-naive, scanline, raycast (render.hsr)",
         [](const fs::path& tmp) {
             writeFile(tmp / "scene.json",
                       R"({"render": {"hsr": ")" + huge('z') +
                           "\"}, \"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0]}}");
         }},
        {"HugeUnterminatedString", "{tmp}/scene.json",
         "{tmp}/scene.json:1:1048589: invalid JSON: syntax error while parsing object key - "
         "invalid string: missing closing quote; last read: '\"" +
             std::string(kQuotedToken - 1, 's') + "...'; expected string literal",
         [](const fs::path& tmp) { writeFile(tmp / "scene.json", R"({"image": {")" + huge('s')); }},
        {"HugeObjToken", "{tmp}/scene.json",
         "{tmp}/mesh.obj:1:3: vertex coordinate \"" + quoted('7') + "\" is not a number",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.obj", "v " + huge('7') + "x 0 0\n");
             meshScene(tmp, "mesh.obj");
         }},

        // Meshes: numbers, indices, faces.
        {"NanCoordinate", objArgs(),
         "{in}/obj/nan-coordinate.obj:2:3: vertex coordinate nan is not a finite number",
         objRow("nan-coordinate.obj")},
        {"InfiniteNormal", objArgs(),
         "{in}/obj/infinite-normal.obj:5:6: normal coordinate -inf is not a finite number",
         objRow("infinite-normal.obj")},
        {"CoordinateBeyondAFloat", objArgs(),
         "{in}/obj/coordinate-beyond-a-float.obj:2:3: vertex coordinate 1e39 is out of range",
         objRow("coordinate-beyond-a-float.obj")},
        {"WordForACoordinate", objArgs(),
         "{in}/obj/word-for-a-coordinate.obj:1:5: vertex coordinate \"zero\" is not a number",
         objRow("word-for-a-coordinate.obj")},
        {"IndexOutOfRange", objArgs(),
         "{in}/obj/index-out-of-range.obj:4:7: vertex index 4 is out of range (3 defined)",
         objRow("index-out-of-range.obj")},
        {"IndexBeyondInt", objArgs(),
         "{in}/obj/index-beyond-int.obj:4:7: vertex index 2147483648 is out of range (3 defined)",
         objRow("index-beyond-int.obj")},
        {"IndexZero", objArgs(),
         "{in}/obj/index-zero.obj:4:3: vertex index 0 is invalid (OBJ indices start at 1)",
         objRow("index-zero.obj")},
        {"NegativeIndexOutOfRange", objArgs(),
         "{in}/obj/negative-index-out-of-range.obj:4:7: vertex index -4 is out of range "
         "(3 defined so far)",
         objRow("negative-index-out-of-range.obj")},
        {"NegativeIndexBeforeTheStart", objArgs(),
         "{in}/obj/negative-index-before-the-start.obj:3:9: vertex index -3 is out of range "
         "(2 defined so far)",
         objRow("negative-index-before-the-start.obj")},
        {"TextureIndexOutOfRange", objArgs(),
         "{in}/obj/texture-index-out-of-range.obj:5:9: texture coordinate index 2 is out of range "
         "(1 defined)",
         objRow("texture-index-out-of-range.obj")},
        {"FaceWithTwoVertices", objArgs(),
         "{in}/obj/face-with-two-vertices.obj:4:1: a face needs at least 3 vertices, this one has "
         "2",
         objRow("face-with-two-vertices.obj")},
        {"FaceWithOneVertex", objArgs(),
         "{in}/obj/face-with-one-vertex.obj:4:1: a face needs at least 3 vertices, this one has 1",
         objRow("face-with-one-vertex.obj")},
        // PLY files: the header's counts held to the file's size, then every value where it is
        // (line and column in ASCII, byte offset in binary); the scene points at a binary one.
        {"PlyCountBeyondTheFile", "{tmp}/scene.json",
         "{tmp}/mesh.ply:3:1: the header declares 4000000000 \"vertex\" rows of at least 12 "
         "bytes, more than the 12 bytes of data the file holds",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.ply", plyTriangleHeader("binary_little_endian", "4000000000") +
                                             std::string(12, '\0'));
             meshScene(tmp, "mesh.ply");
         }},
        {"PlyIndexOutOfRange", "{tmp}/scene.json",
         "{tmp}/mesh.PLY:13:7: vertex index 3 of face 0 is out of range (3 vertices)",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.PLY",
                       plyTriangleHeader("ascii", "3") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
             meshScene(tmp, "mesh.PLY");
         }},
        {"PlyNanInBinary", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/mesh.ply: byte 173: y of vertex 0 is not a finite "
         "number (objects[0].mesh)",
         [](const fs::path& tmp) {
             std::string data(3 * 12 + 13, '\0');
             data.replace(4, 4, "\x00\x00\xc0\x7f", 4); // a quiet NaN, little-endian
             data.replace(36, 13, "\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00", 13);
             writeFile(tmp / "mesh.ply", plyTriangleHeader("binary_little_endian", "3") + data);
             meshScene(tmp, "mesh.ply");
         }},

        {"PlyColourOfAnIntegerType", "{tmp}/scene.json",
         "{tmp}/mesh.ply:7:14: vertex property \"red\" is a colour: uchar, ushort, float or "
         "double, not int",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.ply",
                       plyColourHeader("int") + "0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2\n");
             meshScene(tmp, "mesh.ply");
         }},
        {"PlyFloatColourBeyondOne", "{tmp}/scene.json",
         "{tmp}/mesh.ply:14:7: red of vertex 1 is outside [0, 1] (a float colour's range)",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.ply", plyColourHeader("float") +
                                             "0 0 0 1 1 1\n1 0 0 1.5 1 1\n0 1 0 1 1 1\n3 0 1 2\n");
             meshScene(tmp, "mesh.ply");
         }},

        // glTF files: what tinygltf does not check, at the scene's mesh value.
        {"GltfViewBeyondItsBuffer", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/mesh.gltf: meshes[0].primitives[0].POSITION "
         "(accessor 0): buffer view 0 (bytes 0 + 36) reaches beyond its buffer of 4 bytes "
         "(objects[0].mesh)",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.gltf", gltfTriangle(R"("byteLength": 4, "uri": )"
                                                       R"("data:application/octet-stream;)"
                                                       R"(base64,AAAAAA==")"));
             meshScene(tmp, "mesh.gltf");
         }},
        {"GltfColourBeyondOne", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/mesh.gltf: meshes[0].primitives[0].COLOR_0: element "
         "1 is not a colour in [0, 1] (objects[0].mesh)",
         [](const fs::path& tmp) {
             std::string json = gltfTriangle(
                 R"("byteLength": 84, "uri": "data:application/octet-stream;base64,)"
                 R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAACAPwAAgD8AAIA/AACAPwAAgD8)"
                 R"(AAABAAACAPwAAgD8AAIA/AACAPwAAgD8AAIA/")");
             json.replace(json.find(R"("POSITION": 0)"), 13, R"("POSITION": 0, "COLOR_0": 1)");
             json.replace(json.find(R"("count": 3})"), 11,
                          R"("count": 3}, {"bufferView": 1, "componentType": 5126, )"
                          R"("type": "VEC4", "count": 3})");
             json.replace(json.find(R"("byteLength": 36})"), 17,
                          R"("byteLength": 36}, {"buffer": 0, "byteOffset": 36, )"
                          R"("byteLength": 48})");
             writeFile(tmp / "mesh.gltf", json);
             meshScene(tmp, "mesh.gltf");
         }},
        {"GltfAlphaModeUnknown", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/mesh.gltf: materials[0].alphaMode \"CUTOUT\" is none "
         "of OPAQUE, MASK, BLEND (objects[0].mesh)",
         [](const fs::path& tmp) {
             std::string json =
                 gltfTriangle(R"("byteLength": 36, "uri": "data:application/octet-stream;base64,)"
                              R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA")");
             json.replace(json.find(R"({"POSITION": 0})"), 15, R"({"POSITION": 0}, "material": 0)");
             json.replace(json.find(R"("accessors")"), 11,
                          R"("materials": [{"alphaMode": "CUTOUT"}], "accessors")");
             writeFile(tmp / "mesh.gltf", json);
             meshScene(tmp, "mesh.gltf");
         }},
        {"GltfValueOfTheWrongType", "{tmp}/scene.json",
         "{tmp}/mesh.gltf:1:11: expected an integer, found a string (scene)",
         [](const fs::path& tmp) {
             std::string json =
                 gltfTriangle(R"("byteLength": 36, "uri": "data:application/octet-stream;base64,)"
                              R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA")");
             json.insert(1, R"("scene": "hello", )"); // tinygltf would draw scene 0
             writeFile(tmp / "mesh.gltf", json);
             meshScene(tmp, "mesh.gltf");
         }},
        {"GltfBufferOutsideTheModelsFolder", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/model/mesh.gltf: file {tmp}/secret.bin is outside "
         "the model's folder (objects[0].mesh)",
         [](const fs::path& tmp) {
             fs::create_directory(tmp / "model");
             writeFile(tmp / "secret.bin", std::string(36, '\0'));
             writeFile(tmp / "model" / "mesh.gltf",
                       gltfTriangle(R"("byteLength": 36, "uri": "../secret.bin")"));
             meshScene(tmp, "model/mesh.gltf");
         }},

        // MTL values: each number illum uses is checked, at its line and column in the MTL.
        {"MtlColourIsNan", objArgs(),
         "{in}/obj/kd-nan.mtl:3:4: Kd of material shiny must be a number from 0 to 1e+09",
         objRow("kd-nan.obj")},
        {"MtlColourInWords", objArgs(),
         "{in}/obj/kd-words.mtl:2:6: Kd of material shiny: \"red\" is not a number",
         objRow("kd-words.obj")},
        {"MtlColourWithTwoNumbers", objArgs(),
         "{in}/obj/kd-two-numbers.mtl:2:1: Kd of material shiny needs 1 or 3 numbers, this one "
         "has 2",
         objRow("kd-two-numbers.obj")},
        {"MtlIorNegative", objArgs(),
         "{in}/obj/ni-negative.mtl:3:4: Ni of material glass must be a number from 0 to 1e+06",
         objRow("ni-negative.obj")},
        // MTL texture maps: the file at the MTL's line and column of its name.
        {"MtlMapFileMissing", objArgs(),
         "{in}/obj/map-missing-file.mtl:3:15: map_Kd of material m: texture file "
         "{in}/obj/missing.png: cannot open: No such file or directory",
         objRow("map-missing-file.obj")},
        {"MtlMapNotAnImage", objArgs(),
         "{in}/obj/map-not-an-image.mtl:2:7: map_d of material m: texture "
         "{in}/obj/not-an-image.png: not a PNG or JPEG file",
         objRow("map-not-an-image.obj")},
        {"MtlMapClampNeitherOnNorOff", objArgs(),
         "{in}/obj/map-clamp-yes.mtl:2:15: map_Ks of material m: -clamp must be on or off",
         objRow("map-clamp-yes.obj")},
        {"MtlBumpMultiplierNotANumber", objArgs(),
         "{in}/obj/bump-bm-not-a-number.mtl:2:10: bump of material m: -bm must be a number from "
         "-1e+06 to 1e+06",
         objRow("bump-bm-not-a-number.obj")},
        {"MtlMapOutsideTheModelsFolder", "{tmp}/scene.json",
         "{tmp}/model/mesh.mtl:2:8: map_Kd of material m: texture file {tmp}/secret.png is "
         "outside the model's folder; allow its folder with --allow-path",
         [](const fs::path& tmp) {
             fs::create_directory(tmp / "model");
             fs::copy_file(kInputs / "obj" / "not-an-image.png", tmp / "secret.png");
             writeFile(tmp / "model" / "mesh.mtl", "newmtl m\nmap_Kd ../secret.png\n");
             writeFile(tmp / "model" / "mesh.obj",
                       "mtllib mesh.mtl\nusemtl m\n" +
                           readFile(kInputs / "obj" / "four-triangles.obj"));
             meshScene(tmp, "model/mesh.obj");
         }},
        {"MtlDissolveAboveOne", objArgs(),
         "{in}/obj/d-above-one.mtl:3:3: d of material glass must be a number from 0 to 1",
         objRow("d-above-one.obj")},
        {"MtlTransparencyNegative", objArgs(),
         "{in}/obj/tr-negative.mtl:3:4: Tr of material glass must be a number from 0 to 1",
         objRow("tr-negative.obj")},
        {"MtlTransmissionFilterAboveOne", objArgs(),
         "{in}/obj/tf-above-one.mtl:3:8: Tf of material glass must be a number from 0 to 1",
         objRow("tf-above-one.obj")},

        // Files that are not what they should be.
        {"MeshOfAnotherFormat", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/mesh.stl: unsupported model format .stl; illum reads "
         "OBJ (.obj), PLY (.ply) and glTF (.gltf, .glb) (objects[0].mesh)",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.stl", "solid cube\nendsolid cube\n");
             meshScene(tmp, "mesh.stl");
         }},
        {"SceneIsAFolder", "{tmp}/folder.json", "{tmp}/folder.json: is a directory, not a file",
         [](const fs::path& tmp) { fs::create_directory(tmp / "folder.json"); }},
        {"MeshIsAFolder", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/folder.obj: is a directory, not a file "
         "(objects[0].mesh)",
         [](const fs::path& tmp) {
             fs::create_directory(tmp / "folder.obj");
             meshScene(tmp, "folder.obj");
         }},
        {"MeshIsADevice", "{tmp}/scene.json --allow-path /dev",
         "{tmp}/scene.json:2:23: mesh /dev/zero: is not a regular file (objects[0].mesh)",
         [](const fs::path& tmp) { meshScene(tmp, "/dev/zero"); }},

        // Meshes are read from the scene's folder and below, and from folders --allow-path
        // names: a scene from anywhere read the password database, and quoted its words.
        {"MeshOutsideTheScenesFolder", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh /etc/passwd is outside the scene's folder; allow its "
         "folder with --allow-path (objects[0].mesh)",
         [](const fs::path& tmp) { meshScene(tmp, "/etc/passwd"); }},
        {"MeshOutsideTheAllowedFolder", "{tmp}/scene.json --allow-path {tmp}/out",
         "{tmp}/scene.json:2:23: mesh /etc/passwd is outside the scene's folder; allow its "
         "folder with --allow-path (objects[0].mesh)",
         [](const fs::path& tmp) { meshScene(tmp, "/etc/passwd"); }},
        {"MeshUpThroughDotDot", "{tmp}/scenes/scene.json",
         "{tmp}/scenes/scene.json:2:23: mesh {tmp}/scenes/../mesh.obj is outside the scene's "
         "folder; allow its folder with --allow-path (objects[0].mesh)",
         [](const fs::path& tmp) { meshOutside(tmp, "../mesh.obj"); }},
        {"MeshThroughALinkOutOfTheFolder", "{tmp}/scenes/scene.json",
         "{tmp}/scenes/scene.json:2:23: mesh {tmp}/scenes/mesh.obj is outside the scene's "
         "folder; allow its folder with --allow-path (objects[0].mesh)",
         [](const fs::path& tmp) {
             fs::create_directory(tmp / "scenes");
             fs::create_symlink(tmp / "mesh.obj", tmp / "scenes" / "mesh.obj");
             meshOutside(tmp, "mesh.obj");
         }},
        {"UnreadableScene", "{tmp}/secret.json",
         "{tmp}/secret.json: cannot open: Permission denied",
         [](const fs::path& tmp) {
             fs::copy_file(kInputs / "scenes" / "sphere.json", tmp / "secret.json");
             fs::permissions(tmp / "secret.json", fs::perms::none);
         },
         true},
        {"UnreadableMesh", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/secret.obj: cannot open: Permission denied "
         "(objects[0].mesh)",
         [](const fs::path& tmp) {
             fs::copy_file(kInputs / "obj" / "four-triangles.obj", tmp / "secret.obj");
             fs::permissions(tmp / "secret.obj", fs::perms::none);
             meshScene(tmp, "secret.obj");
         },
         true},
        {"UnreadableMaterialFile", "{tmp}/scene.json",
         "{tmp}/scene.json:2:23: mesh {tmp}/mesh.obj: {tmp}/secret.mtl: cannot open: Permission "
         "denied (objects[0].mesh)",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.obj",
                       "mtllib secret.mtl\n" + readFile(kInputs / "obj" / "four-triangles.obj"));
             writeFile(tmp / "secret.mtl", "newmtl red\nKd 1 0 0\n");
             fs::permissions(tmp / "secret.mtl", fs::perms::none);
             meshScene(tmp, "mesh.obj");
         },
         true},
        // A path is bytes: the message gives them back as they were, for the user to match.
        {"NotUtf8Path", "{tmp}/" + kNotUtf8Name,
         R"({tmp}/sc\xe8ne-\xff.json:3:27: unknown key "materal" (objects[0].materal))",
         [](const fs::path& tmp) {
             fs::copy_file(kInputs / "scenes" / "unknown-key.json", tmp / kNotUtf8Name);
         }},

        // Outputs that cannot be written, found before anything is read or rendered.
        {"OutputInAMissingFolder", "scenes/sphere.json -o {tmp}/missing/out.png",
         "cannot write {tmp}/missing/out.png: No such file or directory"},
        {"OutputInAReadOnlyFolder", "scenes/sphere.json -o {tmp}/read-only/out.png",
         "cannot write {tmp}/read-only/out.png: Permission denied",
         [](const fs::path& tmp) {
             fs::create_directory(tmp / "read-only");
             fs::permissions(tmp / "read-only", fs::perms::owner_read | fs::perms::owner_exec |
                                                    fs::perms::group_read | fs::perms::group_exec |
                                                    fs::perms::others_read |
                                                    fs::perms::others_exec);
         },
         true},
        // Too long a name was found only when the finished image was linked in: after an 18 s,
        // 1.8 GB render, exit 1. (A path beyond PATH_MAX: png_writer_test.)
        {"OutputNameLongerThanTheFolderAllows",
         "scenes/sphere.json -o {tmp}/out/" + std::string(300, 'n') + ".png",
         "cannot write {tmp}/out/" + std::string(300, 'n') +
             ".png: the file name is 304 bytes, more than the 255 its folder allows"},
        {"OutputFolderNameTooLong",
         "scenes/sphere.json -o {tmp}/" + std::string(300, 'f') + "/out.png",
         "cannot write {tmp}/" + std::string(300, 'f') + "/out.png: File name too long"},
        {"OutputIsAFolder", "scenes/sphere.json -o {tmp}/out",
         "cannot write {tmp}/out: Is a directory"},
        {"OutputIsAFifo", "scenes/sphere.json -o {tmp}/pipe",
         "cannot write {tmp}/pipe: not a regular file",
         [](const fs::path& tmp) { ASSERT_EQ(::mkfifo((tmp / "pipe").c_str(), 0666), 0); }},
        {"OutputIsTheScene", "{tmp}/scene.json -o {tmp}/scene.json",
         "the output {tmp}/scene.json is the scene file itself",
         [](const fs::path& tmp) { meshScene(tmp, "/no/mesh/needed/first.obj"); }},
        {"OutputIsTheMesh", "{tmp}/scene.json -o {tmp}/mesh.obj",
         "the output {tmp}/mesh.obj is one of the scene's inputs ({tmp}/mesh.obj)",
         [](const fs::path& tmp) {
             fs::copy_file(kInputs / "obj" / "four-triangles.obj", tmp / "mesh.obj");
             meshScene(tmp, "mesh.obj");
         }},
        {"OutputIsTheMaterialFile", "{tmp}/scene.json -o {tmp}/mesh.mtl",
         "the output {tmp}/mesh.mtl is one of the scene's inputs ({tmp}/mesh.mtl)",
         [](const fs::path& tmp) {
             writeFile(tmp / "mesh.obj",
                       "mtllib mesh.mtl\n" + readFile(kInputs / "obj" / "four-triangles.obj"));
             writeFile(tmp / "mesh.mtl", "newmtl red\nKd 1 0 0\n");
             meshScene(tmp, "mesh.obj");
         }},

        // Limits, at their defaults and lowered by their flags.
        {"ImageBeyondTheSideLimit", "scenes/width-beyond-the-limit.json",
         "scenes/width-beyond-the-limit.json:2:21: the image is 20000 x 100; images larger than "
         "16384 pixels a side need --hsr scanline, which streams rows instead of holding the "
         "whole image (image.width)"},
        // The same size from a flag has no place in a file.
        {"ImageFromAFlagBeyondTheSideLimit", "scenes/sphere.json --height 20000",
         "the image is 800 x 20000; images larger than 16384 pixels a side need --hsr scanline, "
         "which streams rows instead of holding the whole image"},
        {"ImageBeyondTheStreamedLimit", "scenes/width-beyond-the-streamed-limit.json",
         "scenes/width-beyond-the-streamed-limit.json:2:21: value 100000 is out of range "
         "[1, 65536] (image.width)"},
        {"SamplesBeyondTheLimit", "scenes/samples-beyond-the-limit.json",
         "scenes/samples-beyond-the-limit.json:2:24: samples must be between 1 and 256 (up to "
         "65536 with --gi path) (render.samples)"},
        {"TooManyLights", "scenes/three-lights.json --max-lights 2",
         "scenes/three-lights.json:4:13: more than 2 lights; raise the limit with --max-lights "
         "(lights[2])"},
        {"TooManyTrianglesInAPrimitive", "scenes/sphere.json --max-triangles 1000",
         "scenes/sphere.json:2:25: the scene has more than 1000 triangles; raise the limit with "
         "--max-triangles (objects[0].sphere)"},
        {"TooManyTrianglesInAMesh", objArgs() + " --max-triangles 3",
         "{in}/obj/four-triangles.obj:7:1: the scene has more than 3 triangles; raise the limit "
         "with --max-triangles",
         objRow("four-triangles.obj")},
        // A sphere's 3968 triangles at the automatic patch size (a sixteenth of its box's
        // diagonal) are cut 1 x 1.
        {"TooManyPatchesForTheFlag", "scenes/sphere.json --gi radiosity --max-patches 100",
         "radiosity: the scene's 3968 triangles are a patch each at least, more than the limit "
         "of 100; raise --max-patches"},
        {"TooDeepForTheFlag", "scenes/sphere.json --max-json-depth 3",
         "scenes/sphere.json:2:25: nesting deeper than 3 levels; raise the limit with "
         "--max-json-depth"},
        {"ShadowMapsBeyondTheDefaultMemory", "scenes/huge-shadow-maps.json --shadows map",
         "the render would take at least 12298 MiB, more than the limit of 8192 MiB; raise it with "
         "--max-memory"},
        {"ImageBeyondTheMemoryFlag",
         "scenes/sphere.json --width 4096 --height 4096 --threads 1 --max-memory 64",
         "the render would take at least 195 MiB, more than the limit of 64 MiB; raise it with "
         "--max-memory"},
        // Checked before the passes' buffers are made: they alone would be 65536^2 pixels of
        // 12 bytes a pass, so the render ran out of memory before the limit was asked.
        {"PassesBeyondTheDefaultMemory",
         "scenes/sphere.json --hsr scanline --width 65536 --height 65536 --passes all",
         "the render would take at least 1310730 MiB, more than the limit of 8192 MiB; raise it "
         "with --max-memory"},
        // Counted before the shape or the copy is made: 4097 x 4097 vertices of 32 bytes (a
        // position, a normal, a texture coordinate) and 2 x 4096 x 4096 triangles of 12 are
        // 896.2 MiB (it peaked at 1.5 GB before the check).
        {"PrimitiveBeyondTheMemoryFlag", "scenes/plane-of-4096-segments.json --max-memory 64",
         "scenes/plane-of-4096-segments.json:2:24: loading the scene would take about 897 MiB "
         "with this plane, more than the limit of 64 MiB; raise it with --max-memory "
         "(objects[0].plane)"},
        // A 50 x 50 grid is 2601 x 32 + 5000 x 12 = 143,232 bytes a copy (a vertex has a texture
        // coordinate); with the model kept for the objects still to come and the JSON's
        // 16 x 2066 bytes, the copy for objects[28] makes 30 x 143,232 + 33,056 bytes =
        // 4.13 MiB, beyond 4 MiB. The file is parsed once.
        {"MeshCopiesBeyondTheMemoryFlag", "{tmp}/scene.json --max-memory 4",
         "{tmp}/scene.json:31:12: loading the scene would take about 5 MiB with this mesh, more "
         "than the limit of 4 MiB; raise it with --max-memory (objects[28].mesh)",
         [](const fs::path& tmp) {
             writeFile(tmp / "grid.obj", test::gridObj(50));
             std::string scene = "{\"camera\": {\"eye\": [0, 0, 5], \"target\": [0, 0, 0]},\n"
                                 " \"objects\": [\n";
             for (int i = 0; i < 40; ++i)
                 scene += std::string("  {\"mesh\": \"grid.obj\", \"translate\": [0, 0, ") +
                          (i < 10 ? " " : "") + std::to_string(-i) + "]}" +
                          (i < 39 ? ",\n" : "]}\n");
             writeFile(tmp / "scene.json", scene);
         }},
        {"FileBeyondTheSizeFlag", objArgs() + " --max-file-size 1",
         "{tmp}/scene.json:2:23: mesh {tmp}/big.obj: file is larger than the limit of 1 MiB; "
         "raise it with --max-file-size (objects[0].mesh)",
         [](const fs::path& tmp) {
             writeFile(tmp / "big.obj", std::string(std::size_t(1) << 20, '#') + "\n" +
                                            readFile(kInputs / "obj" / "four-triangles.obj"));
             meshScene(tmp, "big.obj");
         }},
        {"SceneTooLargeToParseInTheMemoryFlag", "{tmp}/scene.json --max-memory 1",
         "{tmp}/scene.json: parsing it would take about 2 MiB, more than the limit of 1 MiB; "
         "raise it with --max-memory",
         [](const fs::path& tmp) {
             writeFile(tmp / "scene.json", "// " + std::string(100'000, '-') + "\n" +
                                               readFile(kInputs / "scenes" / "sphere.json"));
         }},
        // 60 large triangles that all cross one another: the estimate (7 MiB) fits, but the
        // depth sort's pieces outgrow what is left, and are counted as they grow.
        {"PainterSplitsBeyondTheMemoryFlag",
         "{tmp}/scene.json --hsr painter --threads 2 --max-memory 8",
         "the painter's depth sort grew past the memory limit of 8 MiB; raise it with "
         "--max-memory",
         [](const fs::path& tmp) {
             writeFile(tmp / "crossing.obj", test::crossingTrianglesObj(60));
             meshScene(tmp, "crossing.obj");
         }},
    };
}

using test::quote;

// The names in a folder with their contents, to see that a failed run changed nothing there.
std::map<std::string, std::string> snapshot(const fs::path& folder) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        files[entry.path().string()] =
            entry.is_regular_file() ? readFile(entry.path()) : "<not a file>";
    return files;
}

class BadInputTest : public testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsTwoWithTheExactErrorAndWritesNothing) {
    const BadInput& row = GetParam();
    const bool root = ::geteuid() == 0;
    if (row.unprivileged && root && std::system("command -v runuser >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "running as root without runuser: root reads and writes past permissions";
    test::TempDir dir, capture;
    const fs::path tmp = dir.path();
    // For a run as nobody: the folders it must reach and the output folder it must write.
    fs::permissions(tmp, fs::perms::all);
    fs::permissions(capture.path(), fs::perms::all);
    fs::create_directory(tmp / "out");
    fs::permissions(tmp / "out", fs::perms::all);
    writeFile(tmp / "out" / "out.png", "a previous render");
    if (row.setup)
        row.setup(tmp);

    std::string args = replaceAll(row.args, "{tmp}", tmp.string());
    args = replaceAll(args, "{in}", kInputs.string());
    std::string subcommand = "render";
    if (args.rfind("explain ", 0) == 0) { // explain writes no file
        subcommand = "explain";
        args = args.substr(8);
    } else if (args.find(" -o ") == std::string::npos) {
        args += " -o " + (tmp / "out" / "out.png").string();
    }
    std::istringstream words(args);
    std::string quoted;
    for (std::string word; words >> word;) {
        quoted += ' ';
        quoted += quote(word);
    }
    const auto before = snapshot(tmp);
    const fs::path err = capture.path() / "stderr", out = capture.path() / "stdout";
    const std::string command = "cd " + quote(kInputs.string()) + " && " +
                                (row.unprivileged && root ? "runuser -u nobody -- " : "") +
                                quote(ILLUM_CLI) + " " + subcommand + quoted + " >" +
                                quote(out.string()) + " 2>" + quote(err.string()) + " </dev/null";
    const int status = std::system(command.c_str());

    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 2) << command;
    std::string expected = replaceAll(row.expected, "{tmp}", tmp.string());
    expected = replaceAll(expected, "{in}", kInputs.string());
    EXPECT_EQ(readFile(err), "illum: error: " + expected + "\n");
    EXPECT_EQ(readFile(out), "");
    EXPECT_EQ(snapshot(tmp), before) << "a failed run must leave its folders as they were";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputTest, testing::ValuesIn(badInputs()),
                         [](const testing::TestParamInfo<BadInput>& row) {
                             return std::string(row.param.name);
                         });

// A file added to the corpus without a row would never be checked.
TEST(BadInputCorpus, EveryFileHasARow) {
    std::string used;
    for (const BadInput& row : badInputs())
        used += row.args + "\n" + row.expected + "\n";
    std::set<std::string> unused;
    for (const auto& entry : fs::recursive_directory_iterator(kInputs)) {
        if (!entry.is_regular_file())
            continue;
        const std::string relative = fs::relative(entry.path(), kInputs).string();
        // An OBJ and its MTL share a name: a row that names the one (where the error is) uses
        // both.
        if (used.find(relative) == std::string::npos &&
            used.find(entry.path().filename().string()) == std::string::npos &&
            used.find("/" + entry.path().stem().string() + ".") == std::string::npos)
            unused.insert(relative);
    }
    EXPECT_TRUE(unused.empty()) << "files without a row: " << testing::PrintToString(unused);
}

} // namespace
} // namespace illum
