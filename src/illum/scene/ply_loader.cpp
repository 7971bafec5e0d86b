#include "scene/ply_loader.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "scene/input_file.h"
#include "scene/load_budget.h"
#include "scene/obj_text.h"
#include "scene/triangulate.h"
#include "texture/image_file.h"

namespace illum {

namespace {

enum class Format { Ascii, LittleEndian, BigEndian };

enum class Type : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct TypeInfo {
    const char* name;  // PLY 1.0's name
    const char* sized; // the sized name later writers use
    std::uint32_t bytes;
    bool integer;
    double lowest, highest;
};

constexpr TypeInfo kTypes[] = {
    {"char", "int8", 1, true, -128.0, 127.0},
    {"uchar", "uint8", 1, true, 0.0, 255.0},
    {"short", "int16", 2, true, -32768.0, 32767.0},
    {"ushort", "uint16", 2, true, 0.0, 65535.0},
    {"int", "int32", 4, true, -2147483648.0, 2147483647.0},
    {"uint", "uint32", 4, true, 0.0, 4294967295.0},
    {"float", "float32", 4, false, -double(FLT_MAX), double(FLT_MAX)},
    {"double", "float64", 8, false, -DBL_MAX, DBL_MAX},
};

const TypeInfo& typeInfo(Type type) {
    return kTypes[int(type)];
}

// What illum does with a property: most are read past.
enum class Role : std::uint8_t {
    Skip,
    X,
    Y,
    Z,
    NX,
    NY,
    NZ,
    U,
    V,
    Red,
    Green,
    Blue,
    Alpha,
    Indices,
    FaceUvs // a face's list of u, v for each of its corners (MeshLab's "texcoord")
};
constexpr int kRoles = int(Role::FaceUvs) + 1;

struct Property {
    std::string name;
    Type type = Type::Float32;     // of the value, or of a list's items
    std::optional<Type> countType; // a list's: the type of its length
    Role role = Role::Skip;
    std::size_t at = 0; // of its name in the header
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
    std::size_t at = 0; // of its "element" keyword in the header
    bool used = false;  // whether any property has a role

    Property* find(std::string_view property) {
        for (Property& p : properties)
            if (p.name == property)
                return &p;
        return nullptr;
    }
};

struct Word {
    std::size_t at;
    std::string_view text;
};

// A line's words, split at spaces, tabs and CRs.
std::vector<Word> words(std::string_view bytes, std::size_t at, std::size_t end) {
    std::vector<Word> out;
    while (at < end) {
        while (at < end && isObjSpace(bytes[at]))
            ++at;
        std::size_t stop = at;
        while (stop < end && !isObjSpace(bytes[stop]))
            ++stop;
        if (stop > at)
            out.push_back({at, bytes.substr(at, stop - at)});
        at = stop;
    }
    return out;
}

std::optional<Type> typeNamed(std::string_view name) {
    for (std::size_t t = 0; t < std::size(kTypes); ++t)
        if (name == kTypes[t].name || name == kTypes[t].sized)
            return Type(t);
    return std::nullopt;
}

// Reads a PLY file in two passes over its data: the first checks every row and counts the
// faces' corners and triangles, which size what the second allocates and fills.
class PlyReader {
public:
    PlyReader(const std::string& file, const std::string& bytes, const Limits& limits,
              std::uint64_t trianglesBefore, std::uint64_t bytesBefore)
        : m_file(file), m_bytes(bytes), m_limits(limits), m_trianglesBefore(trianglesBefore),
          m_bytesBefore(bytesBefore) {}

    ObjModel read() {
        readHeader();
        assignRoles();
        checkDataSize();
        readData(false);
        // Everything the second pass and the mesh hold, at their peak together: the file, per
        // vertex its position, normal, texture coordinate and the computed normal's sum, the
        // faces' corners and offsets, the triangles, and ear clipping's scratch for the largest
        // face; and a colour per vertex where it has one. Where the faces give texture
        // coordinates: those, each triangle's corners among them, and a copy of each vertex for
        // each corner at most (its position, normal, coordinate and colour, and a list link).
        const std::uint64_t vertices = m_vertex ? m_vertex->count : 0;
        const std::uint64_t faceUvBytes =
            m_hasFaceUvs ? m_faceUvItems * 4 + m_faces * 4 + m_triangles * 12 + vertices * 4 +
                               m_corners * (12 + 12 + 8 + 4 + (m_hasColours ? 16 : 0))
                         : 0;
        checkLoadMemory(m_file,
                        m_bytes.size() +
                            vertices * (12 + 12 + 8 + 24 + 12 + (m_hasColours ? 16 : 0)) +
                            m_corners * 4 + m_faces * (4 + 8) + m_triangles * 12 +
                            m_largestFace * (12 + 64) + faceUvBytes,
                        m_bytesBefore, m_limits, "about ");
        m_mesh.positions.reserve(vertices);
        if (m_hasNormals)
            m_mesh.normals.reserve(vertices);
        if (m_hasUvs)
            m_mesh.uvs.reserve(vertices);
        if (m_hasColours)
            m_mesh.colours.reserve(vertices);
        m_faceCorners.reserve(m_corners);
        m_faceSizes.reserve(m_faces);
        m_faceOffsets.reserve(m_faces);
        if (m_hasFaceUvs) {
            m_faceUvCounts.reserve(m_faces);
            m_faceUvValues.reserve(m_faceUvItems);
        }
        m_mesh.triangles.reserve(m_triangles);
        readData(true);
        buildMesh();
        m_model.files.push_back(m_file);
        return std::move(m_model);
    }

private:
    // A problem in the header or in ASCII data, at its line and column.
    [[noreturn]] void failAtText(std::size_t at, const std::string& message) const {
        throw InputError(locate(m_file, m_bytes, at), message);
    }

    // A problem in the data: at its line and column in ASCII, at its byte offset in binary.
    [[noreturn]] void fail(std::size_t at, const std::string& message) const {
        if (m_format == Format::Ascii)
            failAtText(at, message);
        throw InputError({m_file, 0, 0, ""}, "byte " + std::to_string(at) + ": " + message);
    }

    // Where a warning is: "FILE:LINE" in the header or ASCII data, "FILE: byte N" in binary.
    std::string position(std::size_t at, bool inData) const {
        if (inData && m_format != Format::Ascii)
            return excerpt(m_file, kQuotedPath) + ": byte " + std::to_string(at);
        return excerpt(m_file, kQuotedPath) + ":" +
               std::to_string(locate(m_file, m_bytes, at).line);
    }

    void warn(std::size_t at, bool inData, const std::string& message) {
        m_model.warnings.push_back(position(at, inData) + ": " + printable(message));
    }

    // ---- the header ----------------------------------------------------------------------

    void readHeader() {
        const std::string_view bytes(m_bytes);
        bool sawFormat = false;
        for (std::size_t at = 0, line = 1;; ++line) {
            if (line == 1 && bytes.substr(0, 3) != "ply")
                failAtText(0, "not a PLY file: its first line must be \"ply\"");
            if (at >= bytes.size())
                failAtText(at, "the header ends without end_header");
            if (at >= kMaxPlyHeaderBytes)
                failAtText(at, "the header has no end_header in its first " +
                                   std::to_string(kMaxPlyHeaderBytes / 1024) + " KiB");
            std::size_t end = bytes.find('\n', at);
            end = end == std::string_view::npos ? bytes.size() : end;
            const std::vector<Word> w = words(bytes, at, end);
            const std::size_t next = end + 1;
            if (line == 1) {
                if (w.size() != 1 || w[0].text != "ply" || w[0].at != 0)
                    failAtText(0, "not a PLY file: its first line must be \"ply\"");
            } else if (w.empty()) {
                // A blank line says nothing.
            } else if (w[0].text == "format") {
                if (sawFormat)
                    failAtText(w[0].at, "a second format line");
                if (!m_elements.empty())
                    failAtText(w[0].at, "the format line must come before the first element");
                if (w.size() != 3)
                    failAtText(w[0].at, "expected \"format ascii|binary_little_endian|"
                                        "binary_big_endian 1.0\"");
                if (w[1].text == "ascii")
                    m_format = Format::Ascii;
                else if (w[1].text == "binary_little_endian")
                    m_format = Format::LittleEndian;
                else if (w[1].text == "binary_big_endian")
                    m_format = Format::BigEndian;
                else
                    failAtText(w[1].at, "unknown format \"" + excerpt(w[1].text) +
                                            "\" (ascii, binary_little_endian, binary_big_endian)");
                if (w[2].text != "1.0")
                    failAtText(w[2].at, "PLY version \"" + excerpt(w[2].text) +
                                            "\" is not supported (only 1.0)");
                sawFormat = true;
            } else if (w[0].text == "comment" || w[0].text == "obj_info") {
                // Free text.
            } else if (w[0].text == "element") {
                element(w);
            } else if (w[0].text == "property") {
                property(w);
            } else if (w[0].text == "end_header") {
                if (w.size() != 1)
                    failAtText(w[1].at, "unexpected words after end_header");
                if (!sawFormat)
                    failAtText(w[0].at, "the header has no format line");
                m_dataStart = std::min(next, bytes.size());
                return;
            } else {
                // Blender 2.47 wrote a comment without its keyword (Wuson.ply); a line that
                // declares nothing is passed over.
                warn(w[0].at, false,
                     "unknown header line \"" + excerpt(w[0].text) + " ...\"; ignored");
            }
            at = next;
        }
    }

    void element(const std::vector<Word>& w) {
        if (w.size() != 3)
            failAtText(w[0].at, "expected \"element NAME COUNT\"");
        if (m_elements.size() == kMaxPlyElements)
            failAtText(w[0].at,
                       "more than " + std::to_string(kMaxPlyElements) + " elements in the header");
        for (const Element& e : m_elements)
            if (e.name == w[1].text)
                failAtText(w[1].at, "element \"" + excerpt(w[1].text) + "\" is declared twice");
        std::uint64_t count = 0;
        const char* first = w[2].text.data();
        const char* last = first + w[2].text.size();
        auto [stop, error] = std::from_chars(first, last, count);
        if (error == std::errc::result_out_of_range)
            failAtText(w[2].at, "element count " + excerpt(w[2].text) + " is out of range");
        if (error != std::errc() || stop != last)
            failAtText(w[2].at,
                       "element count \"" + excerpt(w[2].text) + "\" is not a whole number");
        m_elements.push_back({std::string(w[1].text), count, {}, w[0].at});
    }

    Type type(const Word& word) const {
        std::optional<Type> t = typeNamed(word.text);
        if (!t)
            failAtText(word.at, "unknown property type \"" + excerpt(word.text) +
                                    "\" (char, uchar, short, ushort, int, uint, float, double, "
                                    "or int8 ... float64)");
        return *t;
    }

    void property(const std::vector<Word>& w) {
        if (m_elements.empty())
            failAtText(w[0].at, "a property before the first element");
        Element& e = m_elements.back();
        if (e.properties.size() == kMaxPlyProperties)
            failAtText(w[0].at, "element \"" + excerpt(e.name) + "\" has more than " +
                                    std::to_string(kMaxPlyProperties) + " properties");
        Property p;
        if (w.size() >= 2 && w[1].text == "list") {
            if (w.size() != 5)
                failAtText(w[0].at, "expected \"property list COUNT_TYPE ITEM_TYPE NAME\"");
            p.countType = type(w[2]);
            if (!typeInfo(*p.countType).integer)
                failAtText(w[2].at, "a list's length must have an integer type, not " +
                                        std::string(w[2].text));
            p.type = type(w[3]);
        } else {
            if (w.size() != 3)
                failAtText(w[0].at, "expected \"property TYPE NAME\"");
            p.type = type(w[1]);
        }
        const Word& name = w.back();
        if (e.find(name.text))
            failAtText(name.at, "property \"" + excerpt(name.text) + "\" of element \"" +
                                    excerpt(e.name) + "\" is declared twice");
        p.name = std::string(name.text);
        p.at = name.at;
        e.properties.push_back(std::move(p));
    }

    // Which properties illum reads: the vertex element's coordinates, normal, texture
    // coordinates and colour, and the face element's corner list.
    void assignRoles() {
        for (Element& e : m_elements) {
            if (e.count > 0 && e.properties.empty())
                failAtText(e.at, "element \"" + excerpt(e.name) + "\" has rows but no properties");
            if (e.name == "vertex") {
                m_vertex = &e;
                vertexRoles(e);
            } else if (e.name == "face") {
                m_face = &e;
                faceRoles(e);
            }
        }
        if (m_face && m_face->count > 0 && !m_vertex)
            failAtText(m_face->at, "faces but no vertex element");
    }

    // Gives the vertex properties `names` the roles `roles` where all of them are present; a
    // partial set (nx and ny without nz) is left unread, with a warning.
    bool claim(Element& e, std::initializer_list<const char*> names,
               std::initializer_list<Role> roles) {
        std::vector<Property*> found;
        std::string all;
        for (const char* name : names) {
            Property* p = e.find(name);
            if (p && p->countType)
                failAtText(p->at,
                           "vertex property \"" + p->name + "\" must be a number, not a list");
            found.push_back(p);
            all += (all.empty() ? "" : ", ") + std::string(name);
        }
        const auto missing = std::count(found.begin(), found.end(), nullptr);
        if (missing == 0) {
            auto role = roles.begin();
            for (Property* p : found)
                p->role = *role++;
            return true;
        }
        if (std::size_t(missing) < found.size())
            warn(e.at, false, "the vertex element has only some of " + all + "; they are not used");
        return false;
    }

    void vertexRoles(Element& e) {
        e.used = true;
        if (!claim(e, {"x", "y", "z"}, {Role::X, Role::Y, Role::Z}))
            failAtText(e.at, "the vertex element needs the properties x, y and z");
        if (e.count > UINT32_MAX)
            failAtText(e.at, "more than " + std::to_string(UINT32_MAX) + " vertices");
        m_hasNormals = claim(e, {"nx", "ny", "nz"}, {Role::NX, Role::NY, Role::NZ});
        // Texture coordinates go by several names; the first pair present is read.
        for (auto [u, v] :
             {std::pair{"u", "v"}, std::pair{"s", "t"}, std::pair{"texture_u", "texture_v"},
              std::pair{"texture_s", "texture_t"}})
            if (e.find(u) && e.find(v)) {
                m_hasUvs = claim(e, {u, v}, {Role::U, Role::V});
                break;
            }
        // Colours: red, green, blue (or diffuse_red, ... as some scanners write), and alpha.
        for (const char* prefix : {"", "diffuse_"}) {
            const std::string p = prefix;
            if (!e.find(p + "red") && !e.find(p + "green") && !e.find(p + "blue"))
                continue;
            const std::string r = p + "red", g = p + "green", b = p + "blue", a = p + "alpha";
            m_hasColours =
                claim(e, {r.c_str(), g.c_str(), b.c_str()}, {Role::Red, Role::Green, Role::Blue});
            if (m_hasColours && e.find(a))
                m_hasAlpha = claim(e, {a.c_str()}, {Role::Alpha});
            if (m_hasColours)
                for (Role role : {Role::Red, Role::Green, Role::Blue, Role::Alpha})
                    for (const Property& property : e.properties)
                        if (property.role == role && property.type != Type::UInt8 &&
                            property.type != Type::UInt16 && property.type != Type::Float32 &&
                            property.type != Type::Float64)
                            failAtText(property.at, "vertex property \"" + property.name +
                                                        "\" is a colour: uchar, ushort, float "
                                                        "or double, not " +
                                                        typeInfo(property.type).name);
            break;
        }
    }

    void faceRoles(Element& e) {
        e.used = true;
        Property* list = e.find("vertex_indices");
        if (!list)
            list = e.find("vertex_index");
        if (!list)
            failAtText(e.at, "the face element has no \"vertex_indices\" list");
        if (!list->countType)
            failAtText(list->at, "\"" + list->name + "\" must be a list");
        if (!typeInfo(list->type).integer)
            failAtText(list->at, "\"" + list->name + "\" must be a list of integers");
        list->role = Role::Indices;
        // Texture coordinates per corner (MeshLab's way): u, v for each of the face's corners.
        if (Property* uvs = e.find("texcoord"); uvs && uvs->countType) {
            uvs->role = Role::FaceUvs;
            m_hasFaceUvs = true;
        }
    }

    // Before a row is read: the rows the header declares must fit in the data the file holds
    // (in binary each value takes its type's bytes, a list at least its length's; in ASCII
    // each value at least a character and a separator), so that no count is trusted further
    // than the file backs it.
    void checkDataSize() const {
        std::uint64_t left = m_bytes.size() - m_dataStart + (m_format == Format::Ascii ? 1 : 0);
        for (const Element& e : m_elements) {
            std::uint64_t row = 0;
            for (const Property& p : e.properties)
                row += m_format == Format::Ascii ? 2 : typeInfo(p.countType.value_or(p.type)).bytes;
            if (row == 0)
                continue;
            if (e.count > left / row)
                failAtText(e.at, "the header declares " + std::to_string(e.count) + " \"" +
                                     excerpt(e.name) + "\" rows of at least " +
                                     std::to_string(row) + " bytes, more than the " +
                                     std::to_string(m_bytes.size() - m_dataStart) +
                                     " bytes of data the file holds");
            left -= e.count * row;
        }
    }

    // ---- the data ------------------------------------------------------------------------

    // Names the value being read in messages: "x of vertex 12".
    std::string what() const {
        return m_property->name + " of " + m_element->name + " " + std::to_string(m_row);
    }

    [[noreturn]] void failEnded(std::size_t at) const {
        fail(at, "the file ends inside " + m_element->name + " " + std::to_string(m_row) +
                     " (the header declares " + std::to_string(m_element->count) + ")");
    }

    // ASCII: the next word on the row's line.
    Word nextWord() {
        while (m_at < m_bytes.size() && isObjSpace(m_bytes[m_at]))
            ++m_at;
        if (m_at >= m_bytes.size())
            failEnded(m_at);
        if (m_bytes[m_at] == '\n')
            fail(m_at, "the line ends before " + what() + " (the header declares " +
                           std::to_string(m_element->properties.size()) + " properties for each " +
                           m_element->name + ")");
        const std::size_t start = m_at;
        while (m_at < m_bytes.size() && !isObjSpace(m_bytes[m_at]) && m_bytes[m_at] != '\n')
            ++m_at;
        return {start, std::string_view(m_bytes).substr(start, m_at - start)};
    }

    // The next value of `type` (an integer is exact in a double); `at` is where it starts.
    double next(Type type, std::size_t& at) {
        const TypeInfo& t = typeInfo(type);
        if (m_format == Format::Ascii) {
            const Word word = nextWord();
            at = word.at;
            if (t.integer) {
                long long value = 0;
                const char* first = word.text.data() + (word.text[0] == '+' ? 1 : 0);
                const char* last = word.text.data() + word.text.size();
                auto [stop, error] = std::from_chars(first, last, value);
                if (error == std::errc::invalid_argument || stop != last || first == last ||
                    (first != word.text.data() && *first == '-'))
                    fail(at, what() + ": \"" + excerpt(word.text) + "\" is not an integer");
                if (error != std::errc() || double(value) < t.lowest || double(value) > t.highest)
                    fail(at, what() + ": " + excerpt(word.text) + " is out of range for " + t.name);
                return double(value);
            }
            const NumberToken number = readNumberToken(word.text);
            if (number.problem == NumberToken::Problem::NotANumber)
                fail(at, what() + ": \"" + excerpt(word.text) + "\" is not a number");
            if (number.problem == NumberToken::Problem::Overflows)
                return number.value < 0 ? -DBL_MAX : DBL_MAX; // out of range, where it is used
            return number.value;
        }
        at = m_at;
        if (m_bytes.size() - m_at < t.bytes)
            failEnded(m_at);
        unsigned char b[8];
        std::memcpy(b, m_bytes.data() + m_at, t.bytes);
        m_at += t.bytes;
        const bool big = m_format == Format::BigEndian;
        if (big != (std::endian::native == std::endian::big))
            std::reverse(b, b + t.bytes);
        auto as = [&]<class T>(T) {
            T value;
            std::memcpy(&value, b, sizeof value);
            return double(value);
        };
        switch (type) {
        case Type::Int8: return as(std::int8_t());
        case Type::UInt8: return as(std::uint8_t());
        case Type::Int16: return as(std::int16_t());
        case Type::UInt16: return as(std::uint16_t());
        case Type::Int32: return as(std::int32_t());
        case Type::UInt32: return as(std::uint32_t());
        case Type::Float32: return as(float());
        case Type::Float64: return as(double());
        }
        return 0;
    }

    // The data: every element's rows in the header's order. `keep` is the second pass.
    void readData(bool keep) {
        m_at = m_dataStart;
        for (const Element& e : m_elements) {
            m_element = &e;
            if (const auto row = fixedRow(e); !e.used && m_format != Format::Ascii && row) {
                // No overflow: checkDataSize saw that the rows fit the file, on their own.
                if (e.count * *row > m_bytes.size() - m_at) {
                    m_row = (m_bytes.size() - m_at) / *row;
                    failEnded(m_at + m_row * *row);
                }
                m_at += e.count * *row;
                continue;
            }
            for (m_row = 0; m_row < e.count; ++m_row) {
                if (m_format == Format::Ascii)
                    while (m_at < m_bytes.size() &&
                           (isObjSpace(m_bytes[m_at]) || m_bytes[m_at] == '\n'))
                        ++m_at; // blank lines between rows
                for (const Property& p : e.properties) {
                    m_property = &p;
                    std::size_t at = 0;
                    if (!p.countType) {
                        const double value = next(p.type, at);
                        if (p.role != Role::Skip)
                            use(p.role, value, at);
                        continue;
                    }
                    const double length = next(*p.countType, at);
                    if (length < 0)
                        fail(at, what() + ": a list cannot have " +
                                     std::to_string(std::int64_t(length)) + " items");
                    const std::uint64_t items = std::uint64_t(length);
                    const std::uint64_t itemBytes =
                        m_format == Format::Ascii ? 2 : typeInfo(p.type).bytes;
                    if (items > (m_bytes.size() - m_at + 1) / itemBytes)
                        fail(at, what() + ": a list of " + std::to_string(items) +
                                     " items is longer than the rest of the file");
                    if (p.role == Role::Indices)
                        face(items, at, keep);
                    else if (p.role == Role::FaceUvs)
                        faceUvs(items, keep);
                    else
                        for (std::uint64_t i = 0; i < items; ++i)
                            next(p.type, at);
                }
                if (m_format == Format::Ascii)
                    endRow();
                if (&e == m_vertex && keep)
                    keepVertex();
            }
        }
        if (keep)
            checkTrailing();
    }

    std::optional<std::uint64_t> fixedRow(const Element& e) const {
        std::uint64_t bytes = 0;
        for (const Property& p : e.properties) {
            if (p.countType)
                return std::nullopt;
            bytes += typeInfo(p.type).bytes;
        }
        return bytes;
    }

    void endRow() {
        while (m_at < m_bytes.size() && isObjSpace(m_bytes[m_at]))
            ++m_at;
        if (m_at < m_bytes.size() && m_bytes[m_at] != '\n')
            fail(m_at, m_element->name + " " + std::to_string(m_row) +
                           " has more values than the header declares (" +
                           std::to_string(m_element->properties.size()) + " properties)");
        m_at += m_at < m_bytes.size();
    }

    void checkTrailing() {
        std::size_t at = std::min(m_at, m_bytes.size());
        if (m_format == Format::Ascii)
            while (at < m_bytes.size() && (isObjSpace(m_bytes[at]) || m_bytes[at] == '\n'))
                ++at;
        if (at < m_bytes.size())
            warn(at, true,
                 std::to_string(m_bytes.size() - at) + " bytes after the last element; not read");
    }

    // A vertex property: coordinates and normals must be finite numbers that fit a float,
    // texture coordinates too, colours finite and not negative.
    void use(Role role, double value, std::size_t at) {
        if (!std::isfinite(value))
            fail(at, what() + " is not a finite number");
        if (std::abs(value) > double(FLT_MAX))
            fail(at, what() + " is out of range");
        if (role == Role::Red || role == Role::Green || role == Role::Blue || role == Role::Alpha) {
            // An integer colour is a fraction of its type's largest value; a float one is that
            // fraction itself.
            const TypeInfo& type = typeInfo(m_property->type);
            if (type.integer)
                value /= type.highest;
            else if (!(value >= 0 && value <= 1))
                fail(at, what() + " is outside [0, 1] (a float colour's range)");
        }
        m_values[int(role)] = value;
    }

    void keepVertex() {
        const double* v = m_values.data();
        m_mesh.positions.emplace_back(float(v[int(Role::X)]), float(v[int(Role::Y)]),
                                      float(v[int(Role::Z)]));
        if (m_hasNormals)
            m_mesh.normals.emplace_back(float(v[int(Role::NX)]), float(v[int(Role::NY)]),
                                        float(v[int(Role::NZ)]));
        // PLY has no convention of its own: its writers (Blender, assimp) give v = 0 at the
        // image's bottom, as OBJ does.
        if (m_hasUvs)
            m_mesh.uvs.emplace_back(float(v[int(Role::U)]), float(v[int(Role::V)]));
        // Colours are a display's (MeshLab, Blender and scanners write sRGB), decoded to linear
        // as a colour texture's texels are; alpha is coverage, as stored.
        if (m_hasColours)
            m_mesh.colours.emplace_back(srgbToLinear(float(v[int(Role::Red)])),
                                        srgbToLinear(float(v[int(Role::Green)])),
                                        srgbToLinear(float(v[int(Role::Blue)])),
                                        m_hasAlpha ? float(v[int(Role::Alpha)]) : 1.0f);
    }

    // A face: its corners, each naming a vertex that exists; counted in the first pass, kept in
    // the second (split once every vertex is read: the face element may come first).
    void face(std::uint64_t corners, std::size_t at, bool keep) {
        if (corners > UINT32_MAX)
            fail(at, what() + ": more than " + std::to_string(UINT32_MAX) + " corners");
        if (corners < 3)
            fail(at, m_element->name + " " + std::to_string(m_row) +
                         " needs at least 3 vertices, this one has " + std::to_string(corners));
        if (!keep) {
            ++m_faces;
            m_corners += corners;
            m_triangles += corners - 2;
            m_largestFace = std::max(m_largestFace, corners);
            if (m_trianglesBefore + m_triangles > m_limits.maxTriangles)
                fail(at, triangleLimitMessage(m_limits));
        } else {
            m_faceSizes.push_back(std::uint32_t(corners));
            m_faceOffsets.push_back(at);
        }
        const std::uint64_t vertices = m_vertex->count;
        for (std::uint64_t i = 0; i < corners; ++i) {
            std::size_t indexAt = 0;
            const double index = next(m_property->type, indexAt);
            if (index < 0 || index >= double(vertices))
                fail(indexAt, "vertex index " + std::to_string(std::int64_t(index)) + " of " +
                                  m_element->name + " " + std::to_string(m_row) +
                                  " is out of range (" + std::to_string(vertices) + " vertices)");
            if (keep)
                m_faceCorners.push_back(std::uint32_t(index));
        }
    }

    // A face's texture coordinates, u and v for each corner (v = 0 at the image's bottom, as
    // MeshLab writes them), finite and within a float; kept in the second pass.
    void faceUvs(std::uint64_t items, bool keep) {
        if (!keep)
            m_faceUvItems += items;
        else
            m_faceUvCounts.push_back(std::uint32_t(std::min<std::uint64_t>(items, UINT32_MAX)));
        for (std::uint64_t i = 0; i < items; ++i) {
            std::size_t at = 0;
            const double value = next(m_property->type, at);
            if (!std::isfinite(value) || std::abs(value) > double(FLT_MAX))
                fail(at, what() + ": " + excerpt(std::to_string(value)) +
                             " is not a finite number within a float");
            if (keep)
                m_faceUvValues.push_back(float(value));
        }
    }

    // The corners' texture coordinates where the faces give them: each vertex is copied for
    // every different coordinate its corners have (its position, normal and colour with it),
    // the triangles renumbered onto the copies. `cornerOf` is each triangle corner's index
    // among the faces' corners.
    void unweldFaceUvs(const std::vector<std::array<std::uint32_t, 3>>& cornerOf) {
        constexpr std::uint32_t kNoCopy = UINT32_MAX;
        const Mesh welded = std::move(m_mesh);
        m_mesh = Mesh{};
        m_mesh.triangles.resize(welded.triangles.size());
        // Each vertex's copies, a list through nextCopy.
        std::vector<std::uint32_t> firstCopy(welded.positions.size(), kNoCopy), nextCopy;
        for (std::size_t t = 0; t < welded.triangles.size(); ++t)
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = welded.triangles[t][k];
                const float* value = m_faceUvValues.data() + 2 * std::size_t(cornerOf[t][k]);
                const TexCoord uv(value[0], value[1]);
                std::uint32_t copy = firstCopy[v];
                while (copy != kNoCopy && m_mesh.uvs[copy] != uv)
                    copy = nextCopy[copy];
                if (copy == kNoCopy) {
                    copy = std::uint32_t(m_mesh.positions.size());
                    m_mesh.positions.push_back(welded.positions[v]);
                    m_mesh.normals.push_back(welded.normals[v]);
                    if (!welded.colours.empty())
                        m_mesh.colours.push_back(welded.colours[v]);
                    m_mesh.uvs.push_back(uv);
                    nextCopy.push_back(firstCopy[v]);
                    firstCopy[v] = copy;
                }
                m_mesh.triangles[t][k] = copy;
            }
    }

    // The faces into triangles (a triangle as written, a polygon by ear clipping), and the
    // normals: the file's where it gives them, else computed from the faces around each vertex.
    void buildMesh() {
        FaceSplitter splitter;
        std::vector<Point3> polygon;
        std::vector<std::array<std::uint32_t, 3>> triangles;
        std::vector<std::array<std::uint32_t, 3>> cornerOf; // where the faces give coordinates
        if (m_hasFaceUvs)
            cornerOf.reserve(m_triangles);
        std::size_t first = 0;
        for (std::size_t f = 0; f < m_faceSizes.size(); ++f) {
            const std::uint32_t* corners = m_faceCorners.data() + first;
            const std::uint32_t size = m_faceSizes[f];
            if (m_hasFaceUvs && m_faceUvCounts[f] != 2 * std::uint64_t(size))
                fail(m_faceOffsets[f], "face " + std::to_string(f) + " has " +
                                           std::to_string(m_faceUvCounts[f]) +
                                           " texcoord values for its " + std::to_string(size) +
                                           " corners (u and v for each)");
            polygon.clear();
            for (std::uint32_t c = 0; c < size; ++c)
                polygon.push_back(m_mesh.positions[corners[c]]);
            triangles.clear();
            if (!splitter.split(polygon, triangles, m_faceOffsets[f]))
                fail(m_faceOffsets[f], FaceSplitter::tooIntricate(size));
            for (const auto& t : triangles) {
                m_mesh.triangles.push_back({corners[t[0]], corners[t[1]], corners[t[2]]});
                if (m_hasFaceUvs)
                    cornerOf.push_back({std::uint32_t(first + t[0]), std::uint32_t(first + t[1]),
                                        std::uint32_t(first + t[2])});
            }
            first += size;
        }
        for (const FaceSplitter::Warning& warning : splitter.warnings())
            warn(warning.place, true, warning.message);
        const std::size_t faces = m_faceSizes.size();
        m_faceCorners = {};
        m_faceSizes = {};
        m_faceOffsets = {};

        if (m_mesh.triangles.empty()) {
            warn(m_dataStart, false,
                 faces == 0 ? std::string("the file has no faces (a point cloud?); nothing to draw")
                            : "none of the file's " + std::to_string(faces) +
                                  (faces == 1 ? " face has" : " faces have") +
                                  " an area; nothing to draw");
            return;
        }
        m_mesh.normals = givenOrComputedNormals(m_mesh.positions, m_mesh.triangles, m_mesh.normals);
        if (m_hasFaceUvs)
            unweldFaceUvs(cornerOf);
        m_faceUvValues = {};
        m_mesh.material = -1;
        m_model.meshes.push_back(std::move(m_mesh));
    }

    const std::string& m_file;
    const std::string& m_bytes;
    const Limits& m_limits;
    std::uint64_t m_trianglesBefore, m_bytesBefore;

    Format m_format = Format::Ascii;
    std::vector<Element> m_elements;
    std::size_t m_dataStart = 0;
    const Element* m_vertex = nullptr;
    const Element* m_face = nullptr;
    bool m_hasNormals = false, m_hasUvs = false, m_hasColours = false, m_hasAlpha = false;
    bool m_hasFaceUvs = false; // the face element's "texcoord" list

    // Where the reading is.
    std::size_t m_at = 0;
    const Element* m_element = nullptr;
    const Property* m_property = nullptr;
    std::uint64_t m_row = 0;
    std::array<double, kRoles> m_values{};

    // The first pass's counts.
    std::uint64_t m_faces = 0, m_corners = 0, m_triangles = 0, m_largestFace = 0;
    std::uint64_t m_faceUvItems = 0; // the faces' texcoord values

    // The second pass's faces, split once every vertex is known.
    std::vector<std::uint32_t> m_faceCorners, m_faceSizes;
    std::vector<std::size_t> m_faceOffsets;
    std::vector<std::uint32_t> m_faceUvCounts; // each face's texcoord values
    std::vector<float> m_faceUvValues;         // u, v for each corner, face after face
    Mesh m_mesh;
    ObjModel m_model;
};

} // namespace

ObjModel loadPly(const std::string& path, const Limits& limits, std::uint64_t trianglesBefore,
                 std::uint64_t bytesBefore) {
    return parsePly(readModelFile(path, limits, bytesBefore, 1), path, limits, trianglesBefore,
                    bytesBefore);
}

ObjModel parsePly(const std::string& bytes, const std::string& path, const Limits& limits,
                  std::uint64_t trianglesBefore, std::uint64_t bytesBefore) {
    return PlyReader(path, bytes, limits, trianglesBefore, bytesBefore).read();
}

} // namespace illum
