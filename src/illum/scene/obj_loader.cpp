#include "scene/obj_loader.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "core/error.h"
#include "scene/input_file.h"
#include "scene/load_budget.h"
#include "scene/model_textures.h"
#include "scene/mtl_loader.h"
#include "scene/obj_text.h"
#include "scene/triangulate.h"
#include "texture/image_file.h"

namespace illum {

namespace fs = std::filesystem;

namespace {

// The statements' counts, from a first pass over the text, which size everything the reader
// and the mesh builder allocate.
struct ObjCounts {
    std::uint64_t vertices = 0, textures = 0, normals = 0;
    bool colours = false; // some vertex has a colour (v x y z r g b)
    std::uint64_t faces = 0, corners = 0, triangles = 0, largestFace = 0;
    std::uint64_t materials = 0; // usemtl statements, which bound the meshes
    std::uint64_t smoothing = 0; // s statements, which may split a mesh's vertices
};

// What loading a checked OBJ allocates at its peak, from its counts: the text, the positions,
// texture coordinates and normals, per corner its indices, per face its record, per mesh vertex
// its position, normal and texture coordinate (twice: vectors grow by doubling), its vertex-map
// entry and its computed normal's sum, the triangles (twice), and ear clipping's scratch for the
// largest face; with vertex colours, a colour per vertex and per mesh vertex (twice). A mesh vertex
// is one (position, texture coordinate, normal) triple of one material's mesh and smoothing
// group: at most one per corner, and where no s statement splits them, at most one per such
// triple and material.
std::uint64_t objLoadBytes(std::uint64_t textBytes, const ObjCounts& counts) {
    const double triples = double(counts.vertices) * double(counts.textures + 1) *
                           double(counts.normals + 1) *
                           double(counts.materials + 1); // in double: the product may pass 2^64
    const std::uint64_t meshVertices = triples < double(counts.corners) && counts.smoothing == 0
                                           ? std::uint64_t(triples)
                                           : counts.corners;
    return textBytes + counts.vertices * 12 + counts.textures * 8 + counts.normals * 12 +
           counts.faces * 24 + counts.corners * 12 + meshVertices * (2 * 32 + 56 + 24 + 12) +
           2 * counts.triangles * 12 + counts.largestFace * 64 +
           (counts.colours ? (counts.vertices + meshVertices * 2) * sizeof(glm::vec4) : 0);
}

// The keywords of the OBJ format (Wavefront's Appendix B1): a file without any of them, or with
// a NUL byte, is some other file (an STL, an FBX, an image) and not an OBJ without faces.
bool isObjKeyword(std::string_view keyword) {
    static constexpr std::array<std::string_view, 40> kKeywords = {
        "v",     "vt",    "vn",    "vp",       "f",        "l",      "p",          "g",
        "o",     "s",     "mg",    "usemtl",   "mtllib",   "cstype", "deg",        "bmat",
        "step",  "curv",  "curv2", "surf",     "parm",     "trim",   "hole",       "scrv",
        "sp",    "end",   "con",   "lod",      "usemap",   "maplib", "shadow_obj", "trace_obj",
        "ctech", "stech", "bevel", "c_interp", "d_interp", "call",   "csh",        "res"};
    return std::find(kKeywords.begin(), kKeywords.end(), keyword) != kKeywords.end();
}

// One face corner: a position, a texture coordinate and a normal (-1 for none), 0-based.
struct Corner {
    std::uint32_t vertex;
    std::int32_t texture, normal;
};

// The smoothing group a face is in: that of the s statement in force (s off and s 0: none), or
// where none has come yet, kUnstated.
inline constexpr std::int64_t kUnstated = -1;

struct Face {
    std::uint32_t first, count; // its corners in ObjReader::m_corners
    std::int32_t material;      // the usemtl in force (ObjReader::m_usedNames), or -1
    std::int32_t line;
    std::size_t offset;     // of the "f"
    std::int64_t smoothing; // 0: none; kUnstated: before any s statement
};

// Reads an OBJ file statement by statement. What it does not use (groups, objects, lines,
// points, vertex weights, free-form geometry) is passed over unread.
class ObjReader {
public:
    ObjReader(const std::string& file, const std::string& text, const Limits& limits,
              std::uint64_t trianglesBefore, std::uint64_t bytesBefore)
        : m_file(file), m_text(text), m_limits(limits), m_trianglesBefore(trianglesBefore),
          m_bytesBefore(bytesBefore),
          // An OBJ named without a folder lives in ".": an empty folder would contain every
          // path.
          m_folder(canonicalFolder(fs::path(file).parent_path())) {}

    ObjModel read() {
        checkIsObj();
        ObjCounts counts = count();
        m_coloured = counts.colours;
        m_counts[0] = counts.vertices;
        m_counts[1] = counts.textures;
        m_counts[2] = counts.normals;
        m_anySmoothing = counts.smoothing > 0;
        const std::uint64_t loadBytes = objLoadBytes(m_text.size(), counts);
        checkLoadMemory(m_file, loadBytes, m_bytesBefore, m_limits, "about ");
        m_images.emplace(m_folder, m_limits, m_bytesBefore + loadBytes);
        m_positions.reserve(counts.vertices);
        if (m_coloured)
            m_colours.reserve(counts.vertices);
        m_textures.reserve(counts.textures);
        m_normals.reserve(counts.normals);
        m_faces.reserve(counts.faces);
        m_corners.reserve(counts.corners);
        m_model.files.push_back(m_file);
        forEachStatement(m_text, [&](const ObjStatement& s) { statement(s); });
        buildMeshes();
        if (m_faces.empty()) // as a PLY or glTF without triangles says
            warn(1, "the file has no faces (points or lines only?); nothing to draw");
        m_model.textureBytes = m_images->bytes();
        m_model.files.insert(m_model.files.end(), m_images->files().begin(),
                             m_images->files().end());
        return std::move(m_model);
    }

private:
    [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
        throw InputError(locate(m_file, m_text, offset), message);
    }

    void warn(int line, const std::string& message) {
        m_model.warnings.push_back(excerpt(m_file, kQuotedPath) + ":" + std::to_string(line) +
                                   ": " + printable(message));
    }

    // Some line is an OBJ statement, or the file holds none but comments and blank lines; and
    // no byte is NUL, which no text has.
    void checkIsObj() const {
        if (const std::size_t nul = m_text.find('\0'); nul != std::string::npos)
            fail(nul, "not an OBJ file: it holds binary bytes (a NUL)");
        std::optional<ObjStatement> firstOther;
        bool anyObj = false;
        forEachStatement(m_text, [&](const ObjStatement& s) {
            anyObj = anyObj || isObjKeyword(s.keyword);
            if (!firstOther && !s.keyword.empty() && s.keyword[0] != '#')
                firstOther = s;
        });
        if (!anyObj && firstOther)
            fail(firstOther->start, "not an OBJ file: no line is an OBJ statement (v, f, ...); "
                                    "this one starts \"" +
                                        excerpt(firstOther->keyword) + "\"");
    }

    // First pass: counts, because a positive index may name a vertex defined further down and
    // everything is sized before it is allocated. The triangle limit is checked at the face
    // that crosses it: a face of n corners makes at most n - 2.
    ObjCounts count() const {
        ObjCounts counts;
        forEachStatement(m_text, [&](const ObjStatement& s) {
            if (s.keyword == "v") {
                ++counts.vertices;
                if (!counts.colours) {
                    int numbers = 0;
                    forEachToken(m_text, s.rest, s.end,
                                 [&](std::size_t, std::string_view) { ++numbers; });
                    counts.colours = numbers >= 6;
                }
            } else if (s.keyword == "vt") {
                ++counts.textures;
            } else if (s.keyword == "vn") {
                ++counts.normals;
            } else if (s.keyword == "usemtl") {
                ++counts.materials;
            } else if (s.keyword == "s") {
                ++counts.smoothing;
            } else if (s.keyword == "f") {
                std::uint64_t corners = 0;
                forEachToken(m_text, s.rest, s.end,
                             [&](std::size_t, std::string_view) { ++corners; });
                ++counts.faces;
                counts.corners += corners;
                counts.triangles += corners > 2 ? corners - 2 : 0;
                counts.largestFace = std::max(counts.largestFace, corners);
                if (m_trianglesBefore + counts.triangles > m_limits.maxTriangles)
                    fail(s.start, triangleLimitMessage(m_limits));
            }
        });
        return counts;
    }

    void statement(const ObjStatement& s) {
        if (s.keyword == "v") {
            const Coordinates xyz = coordinates(s, "vertex", 3);
            m_positions.emplace_back(float(xyz.values[0]), float(xyz.values[1]),
                                     float(xyz.values[2]));
            if (m_coloured)
                m_colours.push_back(vertexColour(xyz));
        } else if (s.keyword == "vt") {
            const Coordinates uvw = coordinates(s, "texture", 1);
            m_textures.emplace_back(float(uvw.values[0]),
                                    float(uvw.values[1])); // a w is checked, not kept
        } else if (s.keyword == "vn") {
            const Coordinates xyz = coordinates(s, "normal", 3);
            m_normals.emplace_back(float(xyz.values[0]), float(xyz.values[1]),
                                   float(xyz.values[2]));
        } else if (s.keyword == "f") {
            face(s);
        } else if (s.keyword == "usemtl") {
            std::string name(restOfLine(m_text, s.rest, s.end));
            if (name.empty()) {
                m_material = -1; // back to the default material
                return;
            }
            auto [found, inserted] = m_usedIndex.try_emplace(name, int(m_usedNames.size()));
            if (inserted)
                m_usedNames.push_back({name, s.line});
            m_material = found->second;
        } else if (s.keyword == "mtllib") {
            materialLibraries(s);
        } else if (s.keyword == "s") {
            m_smoothing = smoothingGroup(s);
        }
    }

    // `s N` (a whole number; 0 is none) or `s off`.
    std::int64_t smoothingGroup(const ObjStatement& s) const {
        std::int64_t group = -1;
        int tokens = 0;
        forEachToken(m_text, s.rest, s.end, [&](std::size_t at, std::string_view token) {
            const auto [stop, error] =
                std::from_chars(token.data(), token.data() + token.size(), group);
            if (++tokens > 1 ||
                (token != "off" &&
                 (error != std::errc() || stop != token.data() + token.size() || group < 0)))
                fail(at, "expected one smoothing group, a whole number or off, not \"" +
                             excerpt(token) + "\"");
            if (token == "off")
                group = 0;
        });
        if (tokens == 0)
            fail(s.start, "expected a smoothing group, a whole number or off");
        return group;
    }

    // A statement's numbers: the first six (x y z and a vertex's r g b), how many there are
    // and where each of the first six stands.
    struct Coordinates {
        std::array<double, 6> values{};
        std::array<std::size_t, 6> at{};
        std::size_t count = 0;
    };

    // At least `minimum` finite numbers that fit a float (a vertex may carry a w, which illum
    // does not use, or a colour).
    Coordinates coordinates(const ObjStatement& s, const char* what, std::size_t minimum) const {
        Coordinates c;
        std::size_t& count = c.count;
        forEachToken(m_text, s.rest, s.end, [&](std::size_t at, std::string_view token) {
            NumberToken number = readNumberToken(token);
            if (number.problem == NumberToken::Problem::NotANumber)
                fail(at,
                     std::string(what) + " coordinate \"" + excerpt(token) + "\" is not a number");
            if (number.problem == NumberToken::Problem::NotFinite)
                fail(at, std::string(what) + " coordinate " + excerpt(token) +
                             " is not a finite number");
            if (number.problem == NumberToken::Problem::Overflows ||
                !(std::abs(number.value) <= double(std::numeric_limits<float>::max())))
                fail(at, std::string(what) + " coordinate " + excerpt(token) + " is out of range");
            if (count < c.values.size()) {
                c.values[count] = number.value;
                c.at[count] = at;
            }
            ++count;
        });
        if (count < minimum)
            fail(s.start,
                 (minimum == 1 ? std::string("a texture coordinate needs at least 1 number")
                               : std::string("a ") + what + " needs at least 3 coordinates") +
                     ", this one has " + std::to_string(count));
        return c;
    }

    // The colour of a vertex `v x y z r g b` (MeshLab's and ZBrush's extension), each in
    // [0, 1], a display's colour decoded from sRGB as a PLY's are; white where the vertex has
    // none (v x y z, or x y z w) in a file where others have one.
    glm::vec4 vertexColour(const Coordinates& c) const {
        if (c.count < 6)
            return glm::vec4(1);
        static const char* kChannels[3] = {"red", "green", "blue"};
        glm::vec4 colour(1);
        for (int i = 0; i < 3; ++i) {
            const double value = c.values[std::size_t(3 + i)];
            if (!(value >= 0 && value <= 1))
                fail(c.at[std::size_t(3 + i)],
                     std::string("the vertex colour's ") + kChannels[i] + " is outside [0, 1]");
            colour[i] = srgbToLinear(float(value));
        }
        return colour;
    }

    // A face: three or more corners, each v, v/t, v//n or v/t/n, every index naming an
    // element that exists (1-based; negative counts back from the last one so far).
    void face(const ObjStatement& s) {
        Face f{std::uint32_t(m_corners.size()), 0, m_material, s.line, s.start, m_smoothing};
        forEachToken(m_text, s.rest, s.end, [&](std::size_t at, std::string_view token) {
            const std::size_t end = at + token.size();
            auto slash = [&] { // steps over a '/' if one is next
                const bool found = at < end && m_text[at] == '/';
                at += found;
                return found;
            };
            Corner corner{0, -1, -1};
            corner.vertex = std::uint32_t(index(at, end, 0, m_positions.size(), m_counts[0]));
            if (slash()) {
                if (!slash()) {
                    corner.texture =
                        std::int32_t(index(at, end, 1, m_textures.size(), m_counts[1]));
                    if (slash())
                        corner.normal =
                            std::int32_t(index(at, end, 2, m_normals.size(), m_counts[2]));
                } else {
                    corner.normal = std::int32_t(index(at, end, 2, m_normals.size(), m_counts[2]));
                }
            }
            if (at < end)
                fail(at, "unexpected character in a face");
            m_corners.push_back(corner);
        });
        f.count = std::uint32_t(m_corners.size()) - f.first;
        if (f.count < 3)
            fail(s.start,
                 "a face needs at least 3 vertices, this one has " + std::to_string(f.count));
        m_faces.push_back(f);
    }

    // The 0-based index at `at` (moved past it) into `seen` elements so far of `total`.
    std::size_t index(std::size_t& at, std::size_t end, int slot, std::size_t seen,
                      std::uint64_t total) const {
        static const char* kNames[3] = {"vertex", "texture coordinate", "normal"};
        long long index = 0;
        const char* first = m_text.data() + at;
        const char* last = m_text.data() + end;
        auto [stop, error] = std::from_chars(first, last, index);
        if (error == std::errc::result_out_of_range)
            fail(at, std::string(kNames[slot]) + " index is out of range");
        if (error != std::errc() || (stop < last && *stop != '/'))
            fail(at, std::string("expected a ") + kNames[slot] + " index");
        if (index == 0)
            fail(at, std::string(kNames[slot]) + " index 0 is invalid (OBJ indices start at 1)");
        const bool inRange =
            index > 0 ? std::uint64_t(index) <= total : std::uint64_t(-index) <= seen;
        if (!inRange)
            fail(at, std::string(kNames[slot]) + " index " + std::to_string(index) +
                         " is out of range (" + std::to_string(index > 0 ? total : seen) +
                         " defined" + (index > 0 ? "" : " so far") + ")");
        at = std::size_t(stop - m_text.data());
        return index > 0 ? std::size_t(index - 1) : seen - std::size_t(-index);
    }

    // `mtllib a.mtl b.mtl`: every file named, each only if it is a regular file inside the
    // model's folder and within the MTL size limit (a backslash keeps a space in a name).
    void materialLibraries(const ObjStatement& s) {
        std::vector<std::string> names(1);
        for (std::size_t at = s.rest; at < s.end; ++at) {
            const char c = m_text[at];
            if (c == '\\' && at + 1 < s.end && m_text[at + 1] == ' ')
                names.back() += m_text[++at];
            else if (isObjSpace(c) && !names.back().empty())
                names.emplace_back();
            else if (!isObjSpace(c))
                names.back() += c;
        }
        if (names.back().empty())
            names.pop_back();
        if (names.empty())
            warn(s.line, "mtllib names no file");
        for (const std::string& name : names)
            if (m_mtlNames.insert(name).second) // each file once
                materialFile(name, s.line);
    }

    void materialFile(const std::string& name, int line) {
        // The name is whatever bytes follow mtllib: a NUL, or a name longer than the system
        // allows, makes the throwing weakly_canonical throw (the fuzzer found it).
        std::error_code resolveError;
        fs::path path = name.find('\0') == std::string::npos
                            ? fs::weakly_canonical(m_folder / name, resolveError)
                            : fs::path();
        if (path.empty() || resolveError) {
            warn(line, "material file " + excerpt(name, kQuotedPath) + " cannot be found; ignored");
            return;
        }
        auto [inFolder, rest] =
            std::mismatch(m_folder.begin(), m_folder.end(), path.begin(), path.end());
        if (inFolder != m_folder.end() || fs::path(name).is_absolute()) {
            warn(line, "material file " + excerpt(name, kQuotedPath) +
                           " is outside the model's folder; ignored");
            return;
        }
        std::error_code error;
        if (!fs::is_regular_file(path, error) ||
            fs::file_size(path, error) > m_limits.maxMtlBytes) {
            warn(line, "material file " + excerpt(path.string(), kQuotedPath) +
                           " is missing, not a regular file or too large; ignored");
            return;
        }
        std::string text = readInputFile(path.string(), m_limits.maxMtlBytes);
        endLinesWithLf(text);
        m_model.files.push_back(path.string());
        readMtl(text, path.string(), m_library, m_model.warnings, &*m_images);
    }

    // The folder with links and dot-dots resolved, or as given where that fails.
    static fs::path canonicalFolder(const fs::path& folder) {
        const fs::path given = folder.empty() ? fs::path(".") : folder;
        std::error_code error;
        fs::path resolved = fs::weakly_canonical(given, error);
        return error ? fs::absolute(given, error).lexically_normal() : resolved;
    }

    // One mesh per material; a vertex is one (position, texture coordinate, normal) triple,
    // numbered in order of first use. A mesh whose corners name no texture coordinate has none;
    // in one that has them, a corner without one gets (0, 0). A corner without a normal gets
    // vertexNormals()' from the faces that share its vertex (joinOf()).
    void buildMeshes() {
        // usemtl names, resolved once every mtllib is read (wherever in the file it stands).
        std::vector<int> materialOf(m_usedNames.size(), -1);
        for (std::size_t i = 0; i < m_usedNames.size(); ++i) {
            auto found = m_library.index.find(m_usedNames[i].name);
            if (found != m_library.index.end())
                materialOf[i] = found->second;
            else
                warn(m_usedNames[i].line, "usemtl " + excerpt(m_usedNames[i].name) +
                                              ": no material file of the model defines it; "
                                              "its faces get the default material");
        }
        m_model.materials = std::move(m_library.materials);

        // A mesh vertex: a corner, and for one without a normal, the faces it is shared by.
        struct MeshCorner {
            Corner corner;
            std::int64_t join;
        };
        struct CornerHash {
            std::size_t operator()(const MeshCorner& m) const {
                const Corner& c = m.corner;
                return std::hash<std::uint64_t>()((std::uint64_t(c.vertex) << 32) ^
                                                  (std::uint64_t(std::uint32_t(c.texture)) << 16) ^
                                                  std::uint32_t(c.normal) ^
                                                  (std::uint64_t(m.join) << 40));
            }
        };
        struct CornerEqual {
            bool operator()(const MeshCorner& a, const MeshCorner& b) const {
                return a.corner.vertex == b.corner.vertex && a.corner.texture == b.corner.texture &&
                       a.corner.normal == b.corner.normal && a.join == b.join;
            }
        };
        struct Part {
            Mesh mesh;
            std::unordered_map<MeshCorner, std::uint32_t, CornerHash, CornerEqual> vertexOf;
            bool textured = false;
        };
        std::map<int, Part> parts;
        FaceSplitter splitter;
        std::vector<Point3> polygon;
        std::vector<std::array<std::uint32_t, 3>> triangles;
        for (std::size_t f = 0; f < m_faces.size(); ++f) {
            const Face& face = m_faces[f];
            const Corner* corners = m_corners.data() + face.first;
            const std::int64_t join = joinOf(face, f);
            polygon.clear();
            for (std::uint32_t c = 0; c < face.count; ++c)
                polygon.push_back(m_positions[corners[c].vertex]);
            triangles.clear();
            if (!splitter.split(polygon, triangles, std::size_t(face.line)))
                fail(face.offset, FaceSplitter::tooIntricate(face.count));
            const int material = face.material < 0 ? -1 : materialOf[std::size_t(face.material)];
            Part& part = parts[material];
            auto vertex = [&](const Corner& corner) {
                auto [found, inserted] =
                    part.vertexOf.try_emplace({corner, corner.normal < 0 ? join : 0},
                                              std::uint32_t(part.mesh.positions.size()));
                if (inserted) {
                    part.mesh.positions.push_back(m_positions[corner.vertex]);
                    if (m_coloured)
                        part.mesh.colours.push_back(m_colours[corner.vertex]);
                    part.mesh.uvs.push_back(
                        corner.texture < 0 ? TexCoord(0) : m_textures[std::size_t(corner.texture)]);
                    part.textured |= corner.texture >= 0;
                    part.mesh.normals.push_back(
                        corner.normal < 0 ? Normal3(0) : m_normals[std::size_t(corner.normal)]);
                }
                return found->second;
            };
            for (const auto& t : triangles)
                part.mesh.triangles.push_back(
                    {vertex(corners[t[0]]), vertex(corners[t[1]]), vertex(corners[t[2]])});
        }
        for (const FaceSplitter::Warning& warning : splitter.warnings())
            warn(int(warning.place), warning.message);

        for (auto& [material, part] : parts) {
            part.vertexOf = {};
            if (!part.textured)
                part.mesh.uvs = {};
            // A corner without a normal has a zero one here, which has no direction.
            part.mesh.normals =
                givenOrComputedNormals(part.mesh.positions, part.mesh.triangles, part.mesh.normals);
            part.mesh.material = material;
            if (!part.mesh.triangles.empty())
                m_model.meshes.push_back(std::move(part.mesh));
        }
    }

    // Which faces a corner without a normal shares its vertex with, so that its normal is theirs
    // smoothed: those of its smoothing group (s N), or none (s off, s 0: the face flat, as it is
    // before the first s statement of a file that has them), or in a file without any s
    // statement, all (as most scanned models come, the bunny among them: no normals, no
    // groups). Positive: a group; negative: face `index` alone.
    std::int64_t joinOf(const Face& face, std::size_t index) const {
        const std::int64_t group =
            face.smoothing == kUnstated ? (m_anySmoothing ? 0 : 1) : face.smoothing;
        return group > 0 ? group : -std::int64_t(index) - 1;
    }

    const std::string& m_file;
    const std::string& m_text;
    const Limits& m_limits;
    std::uint64_t m_trianglesBefore, m_bytesBefore;
    fs::path m_folder;

    std::vector<Point3> m_positions;
    std::vector<glm::vec4> m_colours; // per position, where the file has vertex colours
    bool m_coloured = false;
    std::vector<Normal3> m_normals;
    std::vector<TexCoord> m_textures;
    std::vector<Corner> m_corners;
    std::vector<Face> m_faces;
    std::uint64_t m_counts[3] = {0, 0, 0}; // of v, vt and vn in the whole file
    bool m_anySmoothing = false;           // whether the file has an s statement

    struct UsedName {
        std::string name;
        int line; // of its first usemtl
    };
    std::vector<UsedName> m_usedNames;
    std::map<std::string, int> m_usedIndex;
    int m_material = -1;
    std::int64_t m_smoothing = kUnstated; // the s statement in force
    std::set<std::string> m_mtlNames;
    MtlLibrary m_library;
    std::optional<ModelTextures> m_images; // the MTL maps' textures, once the counts are known
    ObjModel m_model;
};

} // namespace

ObjModel loadObj(const std::string& path, const Limits& limits, std::uint64_t trianglesBefore,
                 std::uint64_t bytesBefore) {
    // Reading may hold its text twice while the string grows.
    return parseObj(readModelFile(path, limits, bytesBefore, 2), path, limits, trianglesBefore,
                    bytesBefore);
}

ObjModel parseObj(std::string text, const std::string& path, const Limits& limits,
                  std::uint64_t trianglesBefore, std::uint64_t bytesBefore) {
    endLinesWithLf(text);
    return ObjReader(path, text, limits, trianglesBefore, bytesBefore).read();
}

} // namespace illum
