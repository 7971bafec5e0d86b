#include "scene/obj_loader.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <tiny_obj_loader.h>
#include <unordered_map>

#include "core/error.h"
#include "scene/input_file.h"

namespace illum {

namespace fs = std::filesystem;

namespace {

// The line of every v and vn statement, so that a bad number can be reported where it stands,
// and the counts that size what tinyobjloader and the mesh builder will allocate.
struct ObjLines {
    std::vector<int> vertex, normal;
    std::vector<std::size_t> weights;      // offsets of the "vw" keywords
    std::vector<std::size_t> faceComments; // offsets of a "#" after a face's corners
    std::uint64_t textures = 0, faces = 0, corners = 0, triangles = 0;
};

// What loading a checked OBJ will allocate at its peak, from its counts: the text twice (ours
// and tinyobjloader's stream), tinyobjloader's attributes (a vertex carries a weight and a
// colour too) and its per-face vectors and per-corner indices, then per corner one mesh vertex
// (position, normal), its entry in the vertex map, and the triangles; vectors grow by doubling.
std::uint64_t objLoadBytes(std::uint64_t textBytes, const ObjLines& lines) {
    const std::uint64_t vertices = lines.vertex.size(), normals = lines.normal.size();
    return 2 * textBytes + 2 * (vertices * (28 + 4) + normals * (12 + 4) + lines.textures * 12) +
           lines.faces * 96 + lines.corners * (2 * 12 + 2 * 24 + 64) + 2 * lines.triangles * 12;
}

// Refuses a load that would take `bytes`, with the scene's `bytesBefore`, beyond the limit.
void checkLoadMemory(const std::string& path, std::uint64_t bytes, std::uint64_t bytesBefore,
                     const Limits& limits, const char* estimate) {
    if (bytesBefore + bytes <= limits.maxMemoryBytes)
        return;
    throw InputError({path, 0, 0, ""},
                     "loading it would take " + std::string(estimate) +
                         std::to_string(bytes / kMiB + 1) + " MiB" +
                         (bytesBefore > 0
                              ? ", with the scene loaded before it " +
                                    std::to_string((bytesBefore + bytes) / kMiB + 1) + " MiB"
                              : std::string()) +
                         ", more than the limit of " + formatBytes(limits.maxMemoryBytes) +
                         "; raise it with --max-memory");
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

// tinyobjloader ends a line at a lone CR (old Mac files) as well as at LF and CRLF; making each
// lone CR an LF, in place, lets every check below and every reported line see the same lines.
void endLinesWithLf(std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))
            text[i] = '\n';
}

// Checks what tinyobjloader rc10 does not: that every coordinate is a finite number that fits a
// float, that every face has three or more corners and every index is a whole number that names
// an element that exists (OBJ: 1-based, negative = relative).
class FaceChecker {
public:
    FaceChecker(const std::string& file, const std::string& text, std::uint64_t trianglesBefore,
                std::uint64_t maxTriangles)
        : m_file(file), m_text(text), m_trianglesBefore(trianglesBefore),
          m_maxTriangles(maxTriangles) {}

    ObjLines run() {
        // First pass: totals, because a positive index may name a vertex defined further down.
        std::size_t totals[3] = {0, 0, 0};
        forEachLine([&](std::string_view keyword, std::size_t, int) {
            if (keyword == "v")
                ++totals[0];
            else if (keyword == "vt")
                ++totals[1];
            else if (keyword == "vn")
                ++totals[2];
        });
        ObjLines lines;
        std::size_t seen[3] = {0, 0, 0};
        forEachLine([&](std::string_view keyword, std::size_t rest, int line) {
            if (keyword == "v") {
                ++seen[0];
                lines.vertex.push_back(line);
                checkCoordinates(keyword, rest);
            } else if (keyword == "vt") {
                ++seen[1];
                ++lines.textures;
                checkCoordinates(keyword, rest);
            } else if (keyword == "vn") {
                ++seen[2];
                lines.normal.push_back(line);
                checkCoordinates(keyword, rest);
            } else if (keyword == "vw") {
                lines.weights.push_back(rest - keyword.size());
            } else if (keyword == "f") {
                std::uint64_t corners = checkFace(rest, seen, totals, lines.faceComments);
                ++lines.faces;
                lines.corners += corners;
                lines.triangles += corners - 2;
                // Checked here, at the face that crosses it, before anything is allocated for
                // the faces: the count is exact, since a face of n corners fans into n - 2.
                if (m_trianglesBefore + lines.triangles > m_maxTriangles)
                    fail(rest - 1, "the scene has more than " + std::to_string(m_maxTriangles) +
                                       " triangles; raise the limit with --max-triangles");
            }
        });
        return lines;
    }

    [[noreturn]] void fail(std::size_t offset, const std::string& message) const {
        throw InputError(locate(m_file, m_text, offset), message);
    }

private:
    template <class F> void forEachLine(F&& f) const {
        int line = 1;
        for (std::size_t start = 0; start < m_text.size(); ++line) {
            std::size_t end = m_text.find('\n', start);
            end = end == std::string::npos ? m_text.size() : end;
            std::size_t k = start;
            while (k < end && isSpace(m_text[k]))
                ++k;
            std::size_t keywordEnd = k;
            while (keywordEnd < end && !isSpace(m_text[keywordEnd]))
                ++keywordEnd;
            f(std::string_view(m_text).substr(k, keywordEnd - k), keywordEnd, line);
            start = end + 1;
        }
    }

    // tinyobjloader reads a number it cannot parse ("nan", "inf", "1,5", "abc") as 0 and a
    // missing one as 0, and one beyond a float (1e39) as infinity: each would draw a wrong model
    // without a word.
    void checkCoordinates(std::string_view keyword, std::size_t at) const {
        const bool texture = keyword == "vt";
        const std::string what = keyword == "v" ? "vertex" : texture ? "texture" : "normal";
        const int minimum = texture ? 1 : 3;
        const std::size_t statementStart = at - keyword.size();
        int count = 0;
        for (;;) {
            while (at < m_text.size() && isSpace(m_text[at]))
                ++at;
            if (at >= m_text.size() || m_text[at] == '\n' || m_text[at] == '#')
                break;
            std::size_t end = at;
            while (end < m_text.size() && !isSpace(m_text[end]) && m_text[end] != '\n' &&
                   m_text[end] != '#')
                ++end;
            std::string token = m_text.substr(at, end - at);
            const char* first = token.data() + (token[0] == '+' ? 1 : 0);
            const char* last = token.data() + token.size();
            double x = 0;
            auto [stop, error] = std::from_chars(first, last, x);
            if (error == std::errc::invalid_argument || stop != last)
                fail(at, what + " coordinate \"" + token + "\" is not a number");
            if (error == std::errc::result_out_of_range)
                x = std::strtod(token.c_str(), nullptr); // tells overflow from underflow to 0
            if (std::isnan(x) || (std::isinf(x) && error == std::errc()))
                fail(at, what + " coordinate " + token + " is not a finite number");
            if (!(std::abs(x) <= double(std::numeric_limits<float>::max())))
                fail(at, what + " coordinate " + token + " is out of range");
            ++count;
            at = end;
        }
        if (count < minimum)
            fail(statementStart, (texture ? "a texture coordinate needs at least 1 number"
                                          : "a " + what + " needs at least 3 coordinates") +
                                     ", this one has " + std::to_string(count));
    }

    // The number of corners of a valid face; an error for any other. A comment after the
    // corners is noted in `comments`: tinyobjloader would read it as a corner.
    int checkFace(std::size_t at, const std::size_t seen[3], const std::size_t totals[3],
                  std::vector<std::size_t>& comments) const {
        std::size_t faceStart = at - 1; // the "f", not the space after it
        int corners = 0;
        auto slash = [&] { // steps over a '/' if one is next
            const bool found = at < m_text.size() && m_text[at] == '/';
            at += found;
            return found;
        };
        for (;;) {
            while (at < m_text.size() && isSpace(m_text[at]))
                ++at;
            if (at < m_text.size() && m_text[at] == '#')
                comments.push_back(at);
            if (at >= m_text.size() || m_text[at] == '\n' || m_text[at] == '#')
                break;
            ++corners;
            // A corner is v, v/t, v//n or v/t/n.
            at = checkIndex(at, 0, seen[0], totals[0]);
            if (slash()) {
                if (!slash()) {
                    at = checkIndex(at, 1, seen[1], totals[1]);
                    if (slash())
                        at = checkIndex(at, 2, seen[2], totals[2]);
                } else {
                    at = checkIndex(at, 2, seen[2], totals[2]);
                }
            }
            if (at < m_text.size() && !isSpace(m_text[at]) && m_text[at] != '\n' &&
                m_text[at] != '#')
                fail(at, "unexpected character in a face");
        }
        if (corners < 3)
            fail(faceStart,
                 "a face needs at least 3 vertices, this one has " + std::to_string(corners));
        return corners;
    }

    std::size_t checkIndex(std::size_t at, int slot, std::size_t seen, std::size_t total) const {
        static const char* kNames[3] = {"vertex", "texture coordinate", "normal"};
        long long index = 0;
        const char* first = m_text.data() + at;
        const char* last = m_text.data() + m_text.size();
        auto [end, error] = std::from_chars(first, last, index);
        if (error == std::errc::result_out_of_range)
            fail(at, std::string(kNames[slot]) + " index is out of range");
        if (error != std::errc() ||
            (end < last && !isSpace(*end) && *end != '/' && *end != '\n' && *end != '#'))
            fail(at, std::string("expected a ") + kNames[slot] + " index");
        if (index == 0)
            fail(at, std::string(kNames[slot]) + " index 0 is invalid (OBJ indices start at 1)");
        bool inRange = index > 0 ? std::size_t(index) <= total : std::size_t(-index) <= seen;
        if (!inRange)
            fail(at, std::string(kNames[slot]) + " index " + std::to_string(index) +
                         " is out of range (" + std::to_string(index > 0 ? total : seen) +
                         " defined" + (index > 0 ? "" : " so far") + ")");
        return std::size_t(end - m_text.data());
    }

    const std::string& m_file;
    const std::string& m_text;
    std::uint64_t m_trianglesBefore, m_maxTriangles;
};

// Reads MTL files named by mtllib only if they are regular files inside the model's folder.
class ConfinedMaterialReader : public tinyobj::MaterialReader {
public:
    ConfinedMaterialReader(fs::path folder, std::uint64_t maxBytes, ObjModel& model)
        // An OBJ named without a folder lives in ".": an empty folder would contain every path.
        : m_folder(canonical(folder.empty() ? fs::path(".") : folder)), m_maxBytes(maxBytes),
          m_model(model) {}

    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warn, std::string*) override {
        // The name is whatever bytes follow mtllib: a NUL, or a name longer than the system
        // allows, makes the throwing weakly_canonical throw (the fuzzer found it).
        std::error_code resolveError;
        fs::path path = name.find('\0') == std::string::npos
                            ? fs::weakly_canonical(m_folder / name, resolveError)
                            : fs::path();
        if (path.empty() || resolveError) {
            m_model.warnings.push_back("material file " + name + " cannot be found; ignored");
            return false;
        }
        auto [inFolder, rest] =
            std::mismatch(m_folder.begin(), m_folder.end(), path.begin(), path.end());
        if (inFolder != m_folder.end() || fs::path(name).is_absolute()) {
            m_model.warnings.push_back("material file " + name +
                                       " is outside the model's folder; ignored");
            return false;
        }
        std::error_code error;
        if (!fs::is_regular_file(path, error) || fs::file_size(path, error) > m_maxBytes) {
            m_model.warnings.push_back("material file " + path.string() +
                                       " is missing, not a regular file or too large; ignored");
            return false;
        }
        std::string text = readInputFile(path.string(), m_maxBytes);
        endLinesWithLf(text);
        m_model.files.push_back(path.string());
        noteStatements(path.string(), text);
        std::istringstream in(text);
        tinyobj::LoadMtl(names, materials, &in, warn, nullptr);
        return true;
    }

    /// Whether material `name`'s MTL block has a statement `keyword` (tinyobjloader fills in its
    /// own defaults, illum 0 and Ns 1, without saying so).
    bool states(const std::string& name, const std::string& keyword) const {
        return m_statements.count(name + "\n" + keyword) > 0;
    }

    /// Where material `name`'s statement `keyword` is (its last), else its newmtl, else nowhere
    /// known in `fallback`.
    SourceLocation where(const std::string& name, const std::string& keyword,
                         const std::string& fallback) const {
        for (const std::string& key : {name + "\n" + keyword, name + "\nnewmtl"})
            if (auto found = m_statements.find(key); found != m_statements.end())
                return found->second;
        return {fallback, 0, 0, ""};
    }

private:
    // The folder with links and dot-dots resolved, or as given where that fails.
    static fs::path canonical(const fs::path& folder) {
        std::error_code error;
        fs::path resolved = fs::weakly_canonical(folder, error);
        return error ? fs::absolute(folder, error).lexically_normal() : resolved;
    }

    void noteStatements(const std::string& file, const std::string& text) {
        std::istringstream lines(text);
        std::string current;
        int number = 0;
        for (std::string line; std::getline(lines, line);) {
            ++number;
            std::istringstream words(line);
            std::string keyword, rest;
            words >> keyword >> std::ws;
            std::getline(words, rest);
            while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back())))
                rest.pop_back();
            if (keyword.empty())
                continue;
            if (keyword == "newmtl")
                current = rest;
            int column = int(line.find_first_not_of(" \t")) + 1;
            // The last one: it is the one tinyobjloader keeps.
            m_statements.insert_or_assign(current + "\n" + keyword,
                                          SourceLocation{file, number, column, ""});
        }
    }

    fs::path m_folder;
    std::uint64_t m_maxBytes;
    ObjModel& m_model;
    std::map<std::string, SourceLocation> m_statements; // "material\nkeyword" -> its last
};

void checkFinite(const std::vector<tinyobj::real_t>& values, const std::vector<int>& lines,
                 const std::string& file, const char* what) {
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throw InputError({file, i / 3 < lines.size() ? lines[i / 3] : 0, 1, ""},
                             std::string(what) + " has a coordinate that is not a finite number");
}

} // namespace

Material materialFromMtl(const std::string& name, const float Ka[3], const float Kd[3],
                         const float Ks[3], const float Ke[3], float Ns, int illum) {
    Material m;
    m.name = name;
    m.colour = {Kd[0], Kd[1], Kd[2]};
    m.kd = Colour(1);
    m.ka = {Ka[0], Ka[1], Ka[2]};
    m.ks = {Ks[0], Ks[1], Ks[2]};
    m.ke = {Ke[0], Ke[1], Ke[2]};
    m.shininess = std::max(0.0f, Ns);
    if (illum == 0) { // constant colour: Kd, unlit
        m.ke += m.colour;
        m.ka = m.kd = m.ks = Colour(0);
    } else if (illum == 1) { // no highlights
        m.ks = Colour(0);
    }
    return m;
}

ObjModel loadObj(const std::string& path, const Limits& limits, std::uint64_t trianglesBefore,
                 std::uint64_t bytesBefore) {
    // Before the file is read: loading holds its text twice (see objLoadBytes).
    std::error_code error;
    if (const std::uintmax_t size = fs::file_size(path, error); !error)
        checkLoadMemory(path, 2 * std::uint64_t(size), bytesBefore, limits, "at least ");
    return parseObj(readInputFile(path, limits.maxFileBytes), path, limits, trianglesBefore,
                    bytesBefore);
}

ObjModel parseObj(std::string text, const std::string& path, const Limits& limits,
                  std::uint64_t trianglesBefore, std::uint64_t bytesBefore) {
    endLinesWithLf(text);
    ObjLines lines = FaceChecker(path, text, trianglesBefore, limits.maxTriangles).run();
    checkLoadMemory(path, objLoadBytes(text.size(), lines), bytesBefore, limits, "about ");

    // Vertex weights ("vw", tinyobjloader's own extension) are not used by illum, and
    // tinyobjloader casts a joint id it read as a float to int unchecked (undefined for 1e10;
    // the fuzzer found it): they are made comments before it sees them. A comment after a
    // face's corners becomes spaces. Neither moves a byte, so the lines stay where they were.
    for (std::size_t at : lines.weights)
        text[at] = '#';
    for (std::size_t at : lines.faceComments)
        for (; at < text.size() && text[at] != '\n'; ++at)
            text[at] = ' ';

    ObjModel model;
    model.files.push_back(path);
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    std::istringstream in(text);
    ConfinedMaterialReader reader(fs::path(path).parent_path(), limits.maxMtlBytes, model);
    if (!tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, &reader, false)) {
        while (!err.empty() && std::isspace(static_cast<unsigned char>(err.back())))
            err.pop_back();
        throw InputError({path, 0, 0, ""}, "cannot parse OBJ: " + err);
    }
    checkFinite(attrib.vertices, lines.vertex, path, "vertex");
    checkFinite(attrib.normals, lines.normal, path, "normal");

    for (const auto& m : materials) {
        // An MTL without `illum` means the usual lit material (2), without `Ns` illum's default.
        int illum = reader.states(m.name, "illum") ? m.illum : 2;
        float shininess = reader.states(m.name, "Ns") ? m.shininess : Material{}.shininess;
        // tinyobjloader reads 1e39 as infinity and "-1" as it is; a reflectance must be a
        // finite number, not negative. Every channel: the fuzzer found an infinite green.
        auto check = [&](const char* keyword, const float* values, int count, double largest) {
            std::ostringstream range;
            range << " must be a number from 0 to " << largest;
            for (int i = 0; i < count; ++i)
                if (!(values[i] >= 0 && values[i] <= largest))
                    throw InputError(reader.where(m.name, keyword, path),
                                     std::string(keyword) + " of material " + m.name + range.str());
        };
        check("Ka", m.ambient, 3, kBrightest);
        check("Kd", m.diffuse, 3, kBrightest);
        check("Ks", m.specular, 3, kBrightest);
        check("Ke", m.emission, 3, kBrightest);
        check("Ns", &shininess, 1, kLargestCoordinate);
        model.materials.push_back(materialFromMtl(m.name, m.ambient, m.diffuse, m.specular,
                                                  m.emission, shininess, illum));
    }

    // One mesh per material; a vertex is one (position, normal) pair.
    struct Part {
        Mesh mesh;
        std::unordered_map<std::uint64_t, std::uint32_t> vertexOf;
        std::vector<bool> hasNormal;
    };
    std::map<int, Part> parts;
    const std::size_t vertexCount = attrib.vertices.size() / 3;
    const std::size_t normalCount = attrib.normals.size() / 3;
    for (const auto& shape : shapes) {
        std::size_t offset = 0;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            std::size_t corners = shape.mesh.num_face_vertices[f];
            int materialId = f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
            if (materialId < -1 || materialId >= int(materials.size()))
                materialId = -1;
            Part& part = parts[materialId];
            std::vector<std::uint32_t> face;
            for (std::size_t c = 0; c < corners; ++c) {
                const tinyobj::index_t& index = shape.mesh.indices[offset + c];
                std::size_t v = std::size_t(index.vertex_index);
                if (index.vertex_index < 0 || v >= vertexCount)
                    throw InputError({path, 0, 0, ""}, "face refers to a missing vertex");
                bool hasNormal =
                    index.normal_index >= 0 && std::size_t(index.normal_index) < normalCount;
                std::uint64_t key =
                    (std::uint64_t(v) << 32) | std::uint32_t(hasNormal ? index.normal_index : -1);
                auto [found, inserted] =
                    part.vertexOf.try_emplace(key, std::uint32_t(part.mesh.positions.size()));
                if (inserted) {
                    part.mesh.positions.emplace_back(attrib.vertices[3 * v],
                                                     attrib.vertices[3 * v + 1],
                                                     attrib.vertices[3 * v + 2]);
                    std::size_t n = hasNormal ? std::size_t(index.normal_index) : 0;
                    part.mesh.normals.push_back(hasNormal ? Normal3(attrib.normals[3 * n],
                                                                    attrib.normals[3 * n + 1],
                                                                    attrib.normals[3 * n + 2])
                                                          : Normal3(0));
                }
                face.push_back(found->second);
            }
            for (std::size_t c = 1; c + 1 < face.size(); ++c)
                part.mesh.triangles.push_back({face[0], face[c], face[c + 1]});
            offset += corners;
        }
    }

    for (auto& [materialId, part] : parts) {
        // Keep normals the file gave; compute the rest from the faces around each vertex.
        std::vector<Normal3> computed = vertexNormals(part.mesh.positions, part.mesh.triangles);
        for (std::size_t i = 0; i < part.mesh.normals.size(); ++i) {
            float length = glm::length(part.mesh.normals[i]);
            part.mesh.normals[i] = length > 0 ? part.mesh.normals[i] / length : computed[i];
        }
        part.mesh.material = materialId;
        model.meshes.push_back(std::move(part.mesh));
    }
    if (!warn.empty() && model.meshes.empty())
        model.warnings.push_back(path + ": " + warn);
    return model;
}

} // namespace illum
