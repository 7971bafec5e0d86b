#include "scene/gltf_loader.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/gltf1_upgrade.h"
#include "scene/gltf_schema.h"
#include "scene/input_file.h"
#include "scene/load_budget.h"
#include "scene/model_textures.h"

// Debian's tinygltf is a shared library, which sanitizers and fuzzers do not see into: their
// builds compile it here (ILLUM_TINYGLTF_IMPLEMENTATION), without stb_image, which illum never
// lets it call.
#ifdef ILLUM_TINYGLTF_IMPLEMENTATION
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#endif
#include <tiny_gltf.h>

namespace illum {

namespace fs = std::filesystem;

Material lectureMaterial(const PbrMaterial& pbr) {
    Material m;
    const float metallic = std::clamp(pbr.metallic, 0.0f, 1.0f);
    const float roughness = std::clamp(pbr.roughness, 0.0f, 1.0f);
    m.colour = pbr.baseColour;
    m.kd = Colour(1 - metallic); // a metal has no diffuse term
    // The reflectance at normal incidence: 4% for a dielectric, the base colour for a metal.
    m.ks = glm::mix(Colour(0.04f), pbr.baseColour, metallic);
    // Blinn-Phong's exponent of the same lobe width as a microfacet distribution of roughness
    // alpha = roughness^2 (Walter et al. 2007): n = 2 / alpha^2 - 2.
    const double alpha = double(roughness) * roughness;
    m.shininess = float(std::clamp(alpha > 0 ? 2 / (alpha * alpha) - 2 : 1e4, 1.0, 1e4));
    m.specular = SpecularModel::Blinn;
    // A smooth metal mirrors its surroundings in its own colour; a rough one not visibly.
    m.reflectivity = pbr.baseColour * (metallic * (1 - roughness) * (1 - roughness));
    m.ke = pbr.emissive;
    return m;
}

namespace {

// What is wrong with a buffer's base64 data URI, which tinygltf reports as "Failed to decode
// 'uri' : " and the whole URI (200 characters of it here): "" where nothing is. tinygltf
// decodes the base64 up to its first character that is none (padding "=" may follow) and
// takes exactly byteLength bytes.
std::string dataUriProblem(const nlohmann::json& document) {
    if (!document.contains("buffers") || !document["buffers"].is_array())
        return "";
    const nlohmann::json& buffers = document["buffers"];
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const nlohmann::json& buffer = buffers[i];
        if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string())
            continue;
        const std::string& uri = buffer["uri"].get_ref<const std::string&>();
        const std::size_t comma = uri.find(',');
        if (uri.rfind("data:", 0) != 0 || comma == std::string::npos || comma < 7 ||
            uri.compare(comma - 7, 7, ";base64") != 0)
            continue;
        const std::string at = "buffers[" + std::to_string(i) + "]";
        const std::string_view data = std::string_view(uri).substr(comma + 1);
        std::size_t n = 0;
        while (n < data.size() && (std::isalnum(static_cast<unsigned char>(data[n])) ||
                                   data[n] == '+' || data[n] == '/'))
            ++n;
        // Padding, then perhaps white space (a line's end, which tinygltf's decoder stops at).
        std::string_view rest = data.substr(n);
        const std::size_t padding = std::min(rest.find_first_not_of('='), rest.size());
        rest.remove_prefix(padding);
        rest.remove_prefix(std::min(rest.find_first_not_of(" \t\r\n"), rest.size()));
        if (padding > 2 || !rest.empty())
            return at + ".uri: its data is not base64 (\"" + excerpt(uri) + "\")";
        const std::uint64_t bytes = n / 4 * 3 + (n % 4 > 1 ? n % 4 - 1 : 0);
        if (buffer.contains("byteLength") && buffer["byteLength"].is_number_unsigned() &&
            buffer["byteLength"].get<std::uint64_t>() != bytes)
            return at + ".byteLength " + std::to_string(buffer["byteLength"].get<std::uint64_t>()) +
                   " does not match the " + std::to_string(bytes) + " bytes of its data URI (\"" +
                   excerpt(uri) + "\")";
    }
    return "";
}

// The largest normal scale a glTF material may give (the scene's normal_scale has the same).
constexpr double kMaxNormalScale = 1e6;

// The files a glTF names, read only inside its folder, each within the file limit, all of them
// together within what the memory limit leaves.
struct FileAccess {
    fs::path folder;
    const Limits* limits;
    std::uint64_t budget; // bytes the files it reads may still take
    std::string refused;  // why the last file was refused, for the error
};

// A name as the file gives it (tinygltf's base folder is left empty), as a URI reference is
// resolved against the model's: a relative one from its folder, an absolute one as it is.
fs::path resolved(const std::string& name, const FileAccess& access) {
    return (access.folder / name).lexically_normal();
}

bool fileExists(const std::string& name, void* user) {
    auto& access = *static_cast<FileAccess*>(user);
    const fs::path path = resolved(name, access);
    std::error_code error;
    const bool exists = fs::is_regular_file(path, error);
    if (isInside(path, access.folder))
        return exists;
    // Refused, but only a file that is there is worth a word of its own.
    if (exists)
        access.refused =
            "file " + excerpt(path.string(), kQuotedPath) + " is outside the model's folder";
    return false;
}

std::string expandFilePath(const std::string& path, void*) {
    return path; // no shell expansion, no home folder: the path as the file gives it
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& name,
                   void* user) {
    auto& access = *static_cast<FileAccess*>(user);
    const std::string path = resolved(name, access).string();
    try {
        if (!isInside(path, access.folder))
            throw InputError({path, 0, 0, ""}, "is outside the model's folder");
        std::string bytes = readInputFile(path, access.limits->maxFileBytes);
        if (bytes.size() > access.budget)
            throw InputError({path, 0, 0, ""}, "would take the loading beyond the limit of " +
                                                   formatBytes(access.limits->maxMemoryBytes) +
                                                   "; raise it with --max-memory");
        access.budget -= bytes.size();
        out->assign(bytes.begin(), bytes.end());
        return true;
    } catch (const InputError& e) {
        access.refused = "file " + excerpt(path, kQuotedPath) + " " + e.message();
        if (err)
            *err += access.refused + "\n";
        return false;
    }
}

bool writeWholeFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
    return false;
}

// Images are not decoded by tinygltf: it hands stb_image whatever a file holds (a 6 KB GLB can
// ask for a 289 MB image). The bytes of an image file or data URI are kept, by image index, for
// illum's own reader (texture/image_file), which sizes an image before decoding it; a buffer
// view's are not read here, where tinygltf has not checked the view against its buffer.
bool keepImageBytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void* user) {
    auto& kept = *static_cast<std::vector<std::string>*>(user);
    if (image->bufferView >= 0 || index < 0 || size < 0)
        return true;
    if (kept.size() <= std::size_t(index))
        kept.resize(std::size_t(index) + 1);
    kept[std::size_t(index)].assign(reinterpret_cast<const char*>(bytes), std::size_t(size));
    return true;
}

// glTF's sampler onto illum's: wrapS the wrap along u, wrapT along v; the minification filter
// the filter (a mipmapped one, or none given, trilinear; NEAREST nearest; LINEAR bilinear).
TextureSampling sampling(const tinygltf::Sampler& sampler) {
    auto wrap = [](int gl) {
        return gl == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE     ? TextureWrap::Clamp
               : gl == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT ? TextureWrap::Mirror
                                                             : TextureWrap::Repeat;
    };
    TextureSampling s;
    s.wrap = {wrap(sampler.wrapS), wrap(sampler.wrapT)};
    if (sampler.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST)
        s.filter = TextureFilter::Nearest;
    else if (sampler.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR)
        s.filter = TextureFilter::Bilinear;
    return s;
}

std::uint32_t le32(const std::string& bytes, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i)
        v = (v << 8) | std::uint8_t(bytes[at + std::size_t(i)]);
    return v;
}

// A GLB's JSON chunk, after its header is checked against the file.
std::string_view glbJson(const std::string& path, const std::string& bytes) {
    auto fail = [&](const std::string& message) -> std::string_view {
        throw InputError({path, 0, 0, ""}, "GLB: " + message);
    };
    if (bytes.size() < 20)
        return fail("the file is too short for a GLB header");
    if (le32(bytes, 4) != 2)
        return fail("version " + std::to_string(le32(bytes, 4)) + " is not supported (only 2)");
    if (le32(bytes, 8) > bytes.size())
        return fail("the header says " + std::to_string(le32(bytes, 8)) + " bytes, the file has " +
                    std::to_string(bytes.size()));
    const std::uint32_t jsonLength = le32(bytes, 12);
    if (le32(bytes, 16) != 0x4E4F534A) // "JSON"
        return fail("the first chunk is not JSON");
    if (jsonLength > bytes.size() - 20)
        return fail("the JSON chunk of " + std::to_string(jsonLength) +
                    " bytes is longer than the file");
    return std::string_view(bytes).substr(20, jsonLength);
}

// A checked accessor: `count` elements of `components` components each, `stride` bytes apart.
struct View {
    const unsigned char* data = nullptr;
    std::size_t count = 0, stride = 0;
    int componentType = 0, components = 0;
    bool normalized = false;

    // Element i's component c as a double (normalized integers mapped to [0, 1] or [-1, 1]).
    double get(std::size_t i, int c) const {
        const unsigned char* p = data + i * stride;
        auto read = [&]<class T>(T) {
            T v;
            std::memcpy(&v, p + std::size_t(c) * sizeof(T), sizeof v);
            return v;
        };
        switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return read(float());
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double v = read(std::uint8_t());
            return normalized ? v / 255 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double v = read(std::int8_t());
            return normalized ? std::max(v / 127, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double v = read(std::uint16_t());
            return normalized ? v / 65535 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double v = read(std::int16_t());
            return normalized ? std::max(v / 32767, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return read(std::uint32_t());
        }
        return 0;
    }
};

// One primitive drawn under one node's matrix.
struct Instance {
    const tinygltf::Primitive* primitive;
    std::string name; // "meshes[2].primitives[0]", for messages
    glm::dmat4 modelFromNode;
};

class GltfReader {
public:
    GltfReader(const std::string& file, const std::string& bytes, const Limits& limits,
               std::uint64_t trianglesBefore, std::uint64_t bytesBefore)
        : m_file(file), m_bytes(bytes), m_limits(limits), m_trianglesBefore(trianglesBefore),
          m_bytesBefore(bytesBefore) {}

    ObjModel read() {
        parse();
        m_model.files.push_back(m_file);
        ModelTextures textures(m_access.folder, m_limits,
                               m_bytesBefore + m_bytes.size() + m_buffersBytes);
        materials(textures);
        m_model.textureBytes = textures.bytes();
        instances();
        // Count first: the triangles against the limit, then what the meshes will take.
        std::uint64_t triangles = 0, bytes = m_bytes.size() + m_buffersBytes + textures.bytes();
        for (const Instance& instance : m_instances) {
            const auto [vertices, count] = size(instance);
            triangles += count;
            const bool colours = instance.primitive->attributes.count("COLOR_0") > 0;
            bytes += vertices * (12 + 12 + 8 + 24 + 12 + (colours ? 16 : 0)) + count * 12;
        }
        if (m_trianglesBefore + triangles > m_limits.maxTriangles)
            fail(triangleLimitMessage(m_limits));
        checkLoadMemory(m_file, bytes, m_bytesBefore, m_limits, "about ");
        for (const Instance& instance : m_instances)
            build(instance);
        if (m_model.meshes.empty())
            m_model.warnings.push_back(excerpt(m_file, kQuotedPath) +
                                       ": the scene has no triangles; nothing to draw");
        return std::move(m_model);
    }

private:
    [[noreturn]] void fail(const std::string& message) const {
        throw InputError({m_file, 0, 0, ""}, message);
    }

    void warn(const std::string& message) {
        const std::string line = excerpt(m_file, kQuotedPath) + ": " + printable(message);
        if (std::find(m_model.warnings.begin(), m_model.warnings.end(), line) ==
            m_model.warnings.end())
            m_model.warnings.push_back(line);
    }

    void parse() {
        // The text, a copy of it to locate errors in, nlohmann's tree of it, tinygltf's, and the
        // buffers it decodes (about as large as the file, or three quarters of an embedded
        // one's base64).
        checkLoadMemory(m_file, 5 * std::uint64_t(m_bytes.size()), m_bytesBefore, m_limits,
                        "about ");
        if (m_bytes.size() > UINT32_MAX)
            fail("a glTF file may have at most " + std::to_string(UINT32_MAX) + " bytes");
        const bool binary = m_bytes.size() >= 4 && m_bytes.compare(0, 4, "glTF") == 0;
        const std::string_view json = binary ? glbJson(m_file, m_bytes) : std::string_view(m_bytes);
        // Nesting (which tinygltf copies recursively, its extras), syntax and duplicate keys,
        // each an error at its line and column (in a .glb, of its JSON chunk).
        const JsonDocument parsed(m_file, std::string(json), m_limits.maxJsonDepth);
        const nlohmann::json& document = parsed.root();
        // The version first: tinygltf reads a glTF 1.0 file (objects where 2.0 has arrays) as
        // an empty model, without a word.
        const nlohmann::json* version = nullptr;
        if (document.is_object() && document.contains("asset") && document["asset"].is_object() &&
            document["asset"].contains("version"))
            version = &document["asset"]["version"];
        if (!version || !(version->is_string() || version->is_number()))
            fail("not a glTF file: it has no asset.version");
        // glTF 1.0 wrote the version as a string or a number ("1.0", 1).
        const std::string named =
            version->is_string() ? version->get<std::string>() : version->dump();
        std::string upgraded; // the 2.0 JSON of a 1.0 file
        if (named == "1" || named.rfind("1.", 0) == 0) {
            if (binary)
                fail("binary glTF 1.0 (KHR_binary_glTF) is not supported");
            try {
                upgraded = upgradeGltf1(document, m_file).dump();
            } catch (const nlohmann::json::exception& e) {
                fail("glTF 1.0: " + excerpt(e.what(), 200));
            }
            warn("glTF " + excerpt(named) +
                 ", read as the glTF 2.0 model it describes (its techniques and shaders are "
                 "not used)");
        } else if (named.rfind("2.", 0) != 0) {
            fail("glTF " + excerpt(named) + " is not supported (only 1.0 and 2.0)");
        } else {
            checkGltfSchema(parsed); // where tinygltf would take a wrong value for no value
            if (const std::string problem = dataUriProblem(document); !problem.empty())
                fail(problem);
        }
        extensions(document, !upgraded.empty());

        m_access = {resolvedPath(fs::path(m_file).parent_path().empty()
                                     ? fs::path(".")
                                     : fs::path(m_file).parent_path()),
                    &m_limits,
                    m_limits.maxMemoryBytes -
                        std::min(m_limits.maxMemoryBytes, m_bytesBefore + m_bytes.size()),
                    ""};
        FileAccess& access = m_access;
        tinygltf::TinyGLTF loader;
        loader.SetFsCallbacks(
            {&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
        loader.SetImageLoader(&keepImageBytes, &m_imageBytes);
        std::string error, warning;
        // No base folder: the callbacks resolve each name against the model's (an absolute
        // one, which tinygltf would join to the folder, stays absolute and is refused where
        // it leads outside).
        const std::string base;
        bool loaded = false;
        try {
            loaded = binary
                         ? loader.LoadBinaryFromMemory(
                               &m_gltf, &error, &warning,
                               reinterpret_cast<const unsigned char*>(m_bytes.data()),
                               unsigned(m_bytes.size()), base)
                         : loader.LoadASCIIFromString(
                               &m_gltf, &error, &warning,
                               upgraded.empty() ? m_bytes.data() : upgraded.data(),
                               unsigned(upgraded.empty() ? m_bytes.size() : upgraded.size()), base);
        } catch (const std::exception& e) {
            fail(std::string("tinygltf: ") + e.what());
        }
        if (!loaded) {
            if (!access.refused.empty())
                fail(access.refused);
            fail("tinygltf: " + excerpt(firstLine(error), 200));
        }
        if (!warning.empty())
            warn("tinygltf: " + excerpt(firstLine(warning), 200));
        for (const tinygltf::Buffer& buffer : m_gltf.buffers)
            m_buffersBytes += buffer.data.size();
    }

    // The extensions illum reads: of a glTF 1.0 file, KHR_materials_common (which its upgrade
    // to 2.0 reads).
    static bool readsExtension(const std::string& name, bool gltf1) {
        return name == "KHR_texture_transform" || name == "KHR_materials_emissive_strength" ||
               (gltf1 && name == "KHR_materials_common");
    }

    // An extension the file uses or requires and illum does not read: without a geometry one
    // (compressed meshes) that it requires there is nothing to draw; without another, the look
    // is not the author's: a warning, once for each.
    void extensions(const nlohmann::json& document, bool gltf1) {
        std::set<std::string> told;
        for (const char* list : {"extensionsRequired", "extensionsUsed"}) {
            if (!document.contains(list) || !document[list].is_array())
                continue;
            const bool required = std::string_view(list) == "extensionsRequired";
            for (const nlohmann::json& extension : document[list]) {
                const std::string name = extension.is_string() ? extension.get<std::string>() : "";
                if (required &&
                    (name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression"))
                    fail("its meshes are compressed (" + name + "), which illum does not read");
                if (!readsExtension(name, gltf1) && told.insert(name).second)
                    warn((required ? "it requires the extension " : "it uses the extension ") +
                         excerpt(name) + ", which illum does not read; drawn without it");
            }
        }
    }

    static std::string firstLine(const std::string& text) {
        return text.substr(0, text.find('\n'));
    }

    // The image a texture reference names, decoded (as colour or data) once, with its sampler;
    // `what` names the reference in errors ("materials[0].emissiveTexture").
    TextureMap textureMap(const tinygltf::TextureInfo& info, const std::string& what,
                          ModelTextures& textures, TextureValues values) {
        if (info.index < 0 || std::size_t(info.index) >= m_gltf.textures.size())
            fail(what + ": texture " + std::to_string(info.index) + " does not exist (" +
                 std::to_string(m_gltf.textures.size()) + " textures)");
        const tinygltf::Texture& texture = m_gltf.textures[std::size_t(info.index)];
        if (texture.source < 0 || std::size_t(texture.source) >= m_gltf.images.size())
            fail(what + ": textures[" + std::to_string(info.index) + "] has no image it can use " +
                 "(source " + std::to_string(texture.source) +
                 "; an extension's image, such as "
                 "KTX2 or WebP, is not read)");
        if (const int set = texCoordOf(info); set != 0)
            warn(what +
                 (set < 0 ? std::string(" names no texture coordinate set")
                          : " uses TEXCOORD_" + std::to_string(set)) +
                 "; illum reads only TEXCOORD_0, which it is drawn with");
        TextureMap map;
        if (texture.sampler >= 0) {
            if (std::size_t(texture.sampler) >= m_gltf.samplers.size())
                fail(what + ": sampler " + std::to_string(texture.sampler) + " does not exist");
            map.sampling = sampling(m_gltf.samplers[std::size_t(texture.sampler)]);
        }
        const std::string image = "images[" + std::to_string(texture.source) + "]";
        map.texture = textures.held(image, imageBytes(texture.source, image), {m_file, 0, 0, ""},
                                    what, values);
        textureTransform(info.extensions, what, map);
        return map;
    }

    // The texture coordinate set a reference reads: its KHR_texture_transform's texCoord, where
    // that has one, overrides its own; -1 where that is not a whole number from 0 to 10^6.
    static int texCoordOf(const tinygltf::TextureInfo& info) {
        const auto found = info.extensions.find("KHR_texture_transform");
        if (found == info.extensions.end() || !found->second.IsObject() ||
            !found->second.Has("texCoord"))
            return info.texCoord;
        const tinygltf::Value& set = found->second.Get("texCoord");
        const double value = set.IsNumber() ? set.GetNumberAsDouble() : -1;
        return value >= 0 && value <= 1e6 && value == std::floor(value) ? int(value) : -1;
    }

    // KHR_texture_transform on a texture reference: glTF's coordinates scaled, turned by
    // `rotation` (u' = cos u + sin v, v' = -sin u + cos v: counter-clockwise with glTF's v
    // running down) and offset, carried into illum's, whose v = 1 - v_glTF runs up: there the
    // same rotation turns counter-clockwise, after the same scale, and the offset is
    // (o_u + s_v sin r, 1 - o_v - s_v cos r).
    void textureTransform(const tinygltf::ExtensionMap& extensions, const std::string& what,
                          TextureMap& map) {
        const auto found = extensions.find("KHR_texture_transform");
        if (found == extensions.end())
            return;
        const std::string at = what + ".extensions.KHR_texture_transform";
        const tinygltf::Value& t = found->second;
        if (!t.IsObject())
            fail(at + " is not an object");
        auto number = [&](const tinygltf::Value& v, const std::string& key, const char* kind) {
            if (!v.IsNumber() || !(std::abs(v.GetNumberAsDouble()) <= 1e6))
                fail(at + "." + key + " must be " + kind + " within -10^6 .. 10^6");
            return float(v.GetNumberAsDouble());
        };
        auto pair = [&](const char* key, TexCoord absent) {
            if (!t.Has(key))
                return absent;
            const tinygltf::Value& v = t.Get(key);
            if (!v.IsArray() || v.ArrayLen() != 2)
                fail(at + "." + key + " must be an array of 2 numbers");
            return TexCoord(number(v.Get(0), key, "numbers"), number(v.Get(1), key, "numbers"));
        };
        const TexCoord offset = pair("offset", TexCoord(0)), scale = pair("scale", TexCoord(1));
        const float rotation =
            t.Has("rotation") ? number(t.Get("rotation"), "rotation", "a number") : 0;
        map.scale = scale;
        map.rotation = rotation;
        map.offset = {offset.x + scale.y * std::sin(rotation),
                      1 - offset.y - scale.y * std::cos(rotation)};
    }

    // Why tinygltf found no bytes for the image file `uri` (it only asks whether a file exists):
    // " (cannot open: No such file or directory)", the reader's own words.
    std::string whyUnread(const std::string& uri) const {
        if (uri.rfind("data:", 0) == 0)
            return "";
        try {
            readInputFile(resolved(uri, m_access).string(), m_limits.maxFileBytes);
        } catch (const InputError& e) {
            return " (" + e.message() + ")";
        }
        return "";
    }

    // An image's bytes: an image file's or data URI's as tinygltf read them, or a buffer view's,
    // the view checked against its buffer.
    std::string imageBytes(int index, const std::string& image) {
        const tinygltf::Image& img = m_gltf.images[std::size_t(index)];
        if (img.bufferView < 0) {
            if (std::size_t(index) < m_imageBytes.size() &&
                !m_imageBytes[std::size_t(index)].empty())
                return m_imageBytes[std::size_t(index)];
            fail(image + ": " +
                 (m_access.refused.empty() ? "the image file " + excerpt(img.uri, kQuotedPath) +
                                                 " cannot be read" + whyUnread(img.uri)
                                           : m_access.refused));
        }
        if (std::size_t(img.bufferView) >= m_gltf.bufferViews.size())
            fail(image + ": buffer view " + std::to_string(img.bufferView) + " does not exist");
        const tinygltf::BufferView& bv = m_gltf.bufferViews[std::size_t(img.bufferView)];
        if (bv.buffer < 0 || std::size_t(bv.buffer) >= m_gltf.buffers.size())
            fail(image + ": buffer " + std::to_string(bv.buffer) + " does not exist");
        const std::vector<unsigned char>& buffer = m_gltf.buffers[std::size_t(bv.buffer)].data;
        if (bv.byteOffset > buffer.size() || bv.byteLength > buffer.size() - bv.byteOffset)
            fail(image + ": buffer view " + std::to_string(img.bufferView) +
                 " reaches beyond its buffer of " + std::to_string(buffer.size()) + " bytes");
        return std::string(reinterpret_cast<const char*>(buffer.data()) + bv.byteOffset,
                           bv.byteLength);
    }

    void materials(ModelTextures& textures) {
        for (const tinygltf::Material& material : m_gltf.materials) {
            const tinygltf::PbrMetallicRoughness& pbr = material.pbrMetallicRoughness;
            PbrMaterial in;
            auto finite = [](const std::vector<double>& v, std::size_t n) {
                return v.size() >= n &&
                       std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
            };
            if (finite(pbr.baseColorFactor, 3))
                in.baseColour = glm::clamp(glm::vec3(float(pbr.baseColorFactor[0]),
                                                     float(pbr.baseColorFactor[1]),
                                                     float(pbr.baseColorFactor[2])),
                                           0.0f, 1.0f);
            if (std::isfinite(pbr.metallicFactor))
                in.metallic = float(pbr.metallicFactor);
            if (std::isfinite(pbr.roughnessFactor))
                in.roughness = float(pbr.roughnessFactor);
            if (finite(material.emissiveFactor, 3))
                in.emissive = glm::clamp(glm::vec3(float(material.emissiveFactor[0]),
                                                   float(material.emissiveFactor[1]),
                                                   float(material.emissiveFactor[2])),
                                         0.0f, 1.0f);
            // KHR_materials_emissive_strength: the emission's factor, beyond 1 (its schema
            // checked as glTF's is).
            if (const auto found = material.extensions.find("KHR_materials_emissive_strength");
                found != material.extensions.end() && found->second.Has("emissiveStrength"))
                in.emissive *= float(found->second.Get("emissiveStrength").GetNumberAsDouble());
            Material m = lectureMaterial(in);
            m.name = material.name.empty()
                         ? "materials[" + std::to_string(m_model.materials.size()) + "]"
                         : material.name;
            // The textures multiply their factors (glTF 2.0, 3.9.2 and 3.9.4): base colour onto
            // Od, emission onto ke; both are sRGB-encoded.
            const std::string at = "materials[" + std::to_string(m_model.materials.size()) + "]";
            if (pbr.baseColorTexture.index >= 0)
                m.maps.colour =
                    textureMap(pbr.baseColorTexture, at + ".pbrMetallicRoughness.baseColorTexture",
                               textures, TextureValues::Srgb);
            if (material.emissiveTexture.index >= 0)
                m.maps.ke = textureMap(material.emissiveTexture, at + ".emissiveTexture", textures,
                                       TextureValues::Srgb);
            // The normal texture (3.9.3): a tangent-space normal map, data, its x and y times
            // `scale`; the frame is illum's own from the texture coordinates (shade/bump.h), a
            // TANGENT attribute is not read.
            if (material.normalTexture.index >= 0) {
                tinygltf::TextureInfo normal;
                normal.index = material.normalTexture.index;
                normal.texCoord = material.normalTexture.texCoord;
                normal.extensions = material.normalTexture.extensions;
                m.maps.normal =
                    textureMap(normal, at + ".normalTexture", textures, TextureValues::AsStored);
                if (std::isfinite(material.normalTexture.scale))
                    m.maps.normalScale = float(std::clamp(material.normalTexture.scale,
                                                          -kMaxNormalScale, kMaxNormalScale));
            }
            cutOut(material, m, at);
            // A double-sided material's back faces are lit with the normal reversed (3.9.5).
            m.twoSided = material.doubleSided;
            m_model.materials.push_back(m);
        }
    }

    // alphaMode (glTF 2.0, 3.9.5): OPAQUE ignores alpha; MASK makes a hole where the base colour's
    // alpha (baseColorFactor's times the texture's alpha channel times COLOR_0's) is below
    // alphaCutoff; BLEND, which illum cannot draw (it has no alpha blending), is drawn as MASK at
    // 0.5, with a warning, so that a cut-out card (leaves, hair) keeps its outline.
    void cutOut(const tinygltf::Material& material, Material& m, const std::string& at) {
        const std::string& mode = material.alphaMode;
        if (mode == "OPAQUE")
            return;
        if (mode != "MASK" && mode != "BLEND")
            fail(at + ".alphaMode \"" + excerpt(mode, 40) + "\" is none of OPAQUE, MASK, BLEND");
        const std::vector<double>& factor = material.pbrMetallicRoughness.baseColorFactor;
        m.cutOut.mask = true;
        if (factor.size() == 4 && std::isfinite(factor[3]))
            m.cutOut.factor = float(std::clamp(factor[3], 0.0, 1.0));
        if (mode == "MASK") {
            if (!(material.alphaCutoff >= 0) || !std::isfinite(material.alphaCutoff))
                fail(at + ".alphaCutoff must be a number at least 0");
            m.cutOut.cutoff = float(std::min(material.alphaCutoff, 2.0));
        } else {
            warn(at + " (" + m.name +
                 "): alphaMode BLEND is drawn as MASK with alphaCutoff 0.5 (illum does not blend)");
        }
        if (m.maps.colour && m.maps.colour.texture->hasAlpha())
            m.maps.alpha = m.maps.colour;
    }

    // A node's matrix: its `matrix`, or T * R * S from its translation, rotation and scale.
    static glm::dmat4 localMatrix(const tinygltf::Node& node) {
        if (node.matrix.size() == 16) {
            glm::dmat4 m(1.0);
            for (int column = 0; column < 4; ++column)
                for (int row = 0; row < 4; ++row)
                    m[column][row] = node.matrix[std::size_t(column * 4 + row)];
            return m;
        }
        glm::dmat4 t(1.0), r(1.0), s(1.0);
        if (node.translation.size() == 3)
            t = glm::translate(glm::dmat4(1.0), glm::dvec3(node.translation[0], node.translation[1],
                                                           node.translation[2]));
        if (node.rotation.size() == 4) // x, y, z, w
            r = glm::mat4_cast(glm::normalize(glm::dquat(node.rotation[3], node.rotation[0],
                                                         node.rotation[1], node.rotation[2])));
        if (node.scale.size() == 3)
            s = glm::scale(glm::dmat4(1.0),
                           glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
        return t * r * s;
    }

    // Every primitive of every mesh the scene's node tree reaches, under its node's matrix.
    void instances() {
        std::vector<int> roots;
        const int sceneIndex = m_gltf.defaultScene >= 0 ? m_gltf.defaultScene : 0;
        if (!m_gltf.scenes.empty()) {
            if (std::size_t(sceneIndex) >= m_gltf.scenes.size())
                fail("scene " + std::to_string(sceneIndex) + " does not exist (" +
                     std::to_string(m_gltf.scenes.size()) + " scenes)");
            roots = m_gltf.scenes[std::size_t(sceneIndex)].nodes;
        } else {
            // No scene: every node that is no node's child.
            std::vector<bool> child(m_gltf.nodes.size(), false);
            for (const tinygltf::Node& node : m_gltf.nodes)
                for (int c : node.children)
                    if (c >= 0 && std::size_t(c) < child.size())
                        child[std::size_t(c)] = true;
            for (std::size_t n = 0; n < child.size(); ++n)
                if (!child[n])
                    roots.push_back(int(n));
            if (!roots.empty())
                warn("the file has no scene; every root node is drawn");
        }
        // A node has one parent at most, so each is met once; a second meeting is a cycle (or
        // a shared child), which would otherwise never end.
        std::vector<bool> met(m_gltf.nodes.size(), false);
        struct Step {
            int node;
            glm::dmat4 parent;
        };
        std::vector<Step> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it)
            stack.push_back({*it, glm::dmat4(1.0)});
        while (!stack.empty()) {
            const Step step = stack.back();
            stack.pop_back();
            if (step.node < 0 || std::size_t(step.node) >= m_gltf.nodes.size())
                fail("node " + std::to_string(step.node) + " does not exist (" +
                     std::to_string(m_gltf.nodes.size()) + " nodes)");
            if (met[std::size_t(step.node)])
                fail("node " + std::to_string(step.node) +
                     " is reached twice in the scene's hierarchy (a cycle, or two parents)");
            met[std::size_t(step.node)] = true;
            const tinygltf::Node& node = m_gltf.nodes[std::size_t(step.node)];
            const glm::dmat4 local = localMatrix(node), matrix = step.parent * local;
            // glTF allows a scale of 0, to hide a node; the scene's own is an error. Said of the
            // node whose own transform it is, once, not of each mesh below it.
            if (glm::determinant(glm::dmat3(local)) == 0)
                warn("nodes[" + std::to_string(step.node) +
                     "]: its transform is singular (determinant 0, as a scale of 0 makes), so " +
                     (node.mesh >= 0 ? "meshes[" + std::to_string(node.mesh) + "]"
                                     : std::string("what its children draw")) +
                     " is flattened and may draw nothing");
            if (node.mesh >= 0) {
                if (std::size_t(node.mesh) >= m_gltf.meshes.size())
                    fail("nodes[" + std::to_string(step.node) + "].mesh " +
                         std::to_string(node.mesh) + " does not exist");
                const tinygltf::Mesh& mesh = m_gltf.meshes[std::size_t(node.mesh)];
                for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
                    m_instances.push_back({&mesh.primitives[p],
                                           "meshes[" + std::to_string(node.mesh) + "].primitives[" +
                                               std::to_string(p) + "]",
                                           matrix});
            }
            for (auto it = node.children.rbegin(); it != node.children.rend(); ++it)
                stack.push_back({*it, matrix});
        }
    }

    // The accessor `index` for `what`, every byte it names checked to lie in its buffer view
    // and the view in its buffer; `types` are the component types it may have.
    View view(int index, const std::string& what, int type,
              std::initializer_list<int> componentTypes) const {
        auto failHere = [&](const std::string& message) {
            fail(what + " (accessor " + std::to_string(index) + "): " + message);
        };
        if (index < 0 || std::size_t(index) >= m_gltf.accessors.size())
            fail(what + ": accessor " + std::to_string(index) + " does not exist (" +
                 std::to_string(m_gltf.accessors.size()) + " accessors)");
        const tinygltf::Accessor& a = m_gltf.accessors[std::size_t(index)];
        if (a.sparse.isSparse)
            failHere("sparse accessors are not supported");
        if (a.type != type)
            failHere("has the wrong type for it");
        if (std::find(componentTypes.begin(), componentTypes.end(), a.componentType) ==
            componentTypes.end())
            failHere("has a component type it cannot have (" + std::to_string(a.componentType) +
                     ")");
        if (a.bufferView < 0 || std::size_t(a.bufferView) >= m_gltf.bufferViews.size())
            failHere("its buffer view " + std::to_string(a.bufferView) + " does not exist");
        const tinygltf::BufferView& bv = m_gltf.bufferViews[std::size_t(a.bufferView)];
        if (bv.buffer < 0 || std::size_t(bv.buffer) >= m_gltf.buffers.size())
            failHere("its buffer " + std::to_string(bv.buffer) + " does not exist");
        const std::vector<unsigned char>& buffer = m_gltf.buffers[std::size_t(bv.buffer)].data;
        if (bv.byteOffset > buffer.size() || bv.byteLength > buffer.size() - bv.byteOffset)
            failHere("buffer view " + std::to_string(a.bufferView) + " (bytes " +
                     std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength) +
                     ") reaches beyond its buffer of " + std::to_string(buffer.size()) + " bytes");
        View v;
        v.components = tinygltf::GetNumComponentsInType(std::uint32_t(a.type));
        const int componentBytes =
            tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
        const std::size_t element = std::size_t(v.components) * std::size_t(componentBytes);
        v.stride = bv.byteStride ? bv.byteStride : element;
        if (v.stride < element)
            failHere("its buffer view's stride of " + std::to_string(v.stride) +
                     " bytes is less than an element's " + std::to_string(element));
        v.count = a.count;
        if (v.count > 0 &&
            (a.byteOffset > bv.byteLength || element > bv.byteLength - a.byteOffset ||
             (v.count - 1) > (bv.byteLength - a.byteOffset - element) / v.stride))
            failHere(std::to_string(a.count) + " elements from byte " +
                     std::to_string(a.byteOffset) + " reach beyond its buffer view of " +
                     std::to_string(bv.byteLength) + " bytes");
        v.data = buffer.data() + bv.byteOffset + a.byteOffset;
        v.componentType = a.componentType;
        v.normalized = a.normalized;
        return v;
    }

    // An attribute of integers must map them onto [0, 1] (glTF 2.0, 3.7.2.1: TEXCOORD_n and
    // COLOR_n are floats or normalized unsigned bytes or shorts); unnormalized, 0 .. 65535
    // would be read as coordinates or colours far outside the unit square.
    void requireNormalized(const View& v, const std::string& what, const char* values) const {
        if (v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !v.normalized)
            fail(what + ": integer " + values + " must be normalized");
    }

    int positionAccessor(const Instance& instance) const {
        const auto found = instance.primitive->attributes.find("POSITION");
        if (found == instance.primitive->attributes.end())
            fail(instance.name + " has no POSITION");
        return found->second;
    }

    // Vertices and triangles an instance makes (without NORMAL, its vertices and then a vertex
    // for each corner, which flat normals give their own); its accessors checked on the way.
    std::pair<std::uint64_t, std::uint64_t> size(const Instance& instance) {
        const tinygltf::Primitive& p = *instance.primitive;
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN) {
            warn("points and lines are not drawn (" + instance.name + ")");
            return {0, 0};
        }
        const View positions = view(positionAccessor(instance), instance.name + ".POSITION",
                                    TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT});
        const std::uint64_t corners =
            p.indices >= 0 ? view(p.indices, instance.name + ".indices", TINYGLTF_TYPE_SCALAR,
                                  {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT})
                                 .count
                           : positions.count;
        const std::uint64_t triangles = mode == TINYGLTF_MODE_TRIANGLES ? corners / 3
                                        : corners >= 3                  ? corners - 2
                                                                        : 0;
        const bool flat = p.attributes.count("NORMAL") == 0;
        return {positions.count + (flat ? 3 * triangles : 0), triangles};
    }

    void build(const Instance& instance) {
        const tinygltf::Primitive& p = *instance.primitive;
        const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
            mode != TINYGLTF_MODE_TRIANGLE_FAN)
            return;
        if (p.material >= int(m_model.materials.size()))
            fail(instance.name + ".material " + std::to_string(p.material) + " does not exist");
        const View positions = view(positionAccessor(instance), instance.name + ".POSITION",
                                    TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT});
        if (positions.count > UINT32_MAX)
            fail(instance.name + " has more than " + std::to_string(UINT32_MAX) + " vertices");
        Mesh mesh;
        mesh.material = p.material < 0 ? -1 : p.material;
        mesh.positions.reserve(positions.count);
        const glm::dmat4& m = instance.modelFromNode;
        for (std::size_t i = 0; i < positions.count; ++i) {
            const glm::dvec3 v(positions.get(i, 0), positions.get(i, 1), positions.get(i, 2));
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                fail(instance.name + ".POSITION: vertex " + std::to_string(i) +
                     " is not a finite point");
            const glm::dvec3 world = glm::dvec3(m * glm::dvec4(v, 1.0));
            if (!(std::abs(world.x) <= FLT_MAX && std::abs(world.y) <= FLT_MAX &&
                  std::abs(world.z) <= FLT_MAX))
                fail(instance.name + ": vertex " + std::to_string(i) +
                     " is beyond a float's range after its node's transform");
            mesh.positions.emplace_back(world);
        }

        // Corners: the indices (each naming a vertex that exists) or the vertices in order.
        std::vector<std::uint32_t> corners;
        if (p.indices >= 0) {
            const View indices =
                view(p.indices, instance.name + ".indices", TINYGLTF_TYPE_SCALAR,
                     {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT});
            corners.reserve(indices.count);
            for (std::size_t i = 0; i < indices.count; ++i) {
                const double index = indices.get(i, 0);
                if (index >= double(positions.count))
                    fail(instance.name + ".indices: index " + std::to_string(std::uint64_t(index)) +
                         " (element " + std::to_string(i) + ") is out of range (" +
                         std::to_string(positions.count) + " vertices)");
                corners.push_back(std::uint32_t(index));
            }
        } else {
            for (std::size_t i = 0; i < positions.count; ++i)
                corners.push_back(std::uint32_t(i));
        }
        // A mirroring transform turns the winding: turn it back, so fronts stay fronts.
        const bool mirrored = glm::determinant(glm::dmat3(m)) < 0;
        auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            mesh.triangles.push_back(mirrored ? std::array{a, c, b} : std::array{a, b, c});
        };
        if (mode == TINYGLTF_MODE_TRIANGLES) {
            if (corners.size() % 3 != 0)
                warn(instance.name + ": " + std::to_string(corners.size()) +
                     " corners are not whole triangles; the last are left out");
            for (std::size_t i = 0; i + 2 < corners.size(); i += 3)
                triangle(corners[i], corners[i + 1], corners[i + 2]);
        } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            for (std::size_t i = 0; i + 2 < corners.size(); ++i)
                if (i % 2 == 0)
                    triangle(corners[i], corners[i + 1], corners[i + 2]);
                else
                    triangle(corners[i + 1], corners[i], corners[i + 2]);
        } else {
            for (std::size_t i = 1; i + 1 < corners.size(); ++i)
                triangle(corners[0], corners[i], corners[i + 1]);
        }
        if (mesh.triangles.empty())
            return;

        // Texture coordinates: glTF's origin is the image's top-left corner, v growing down
        // (glTF 2.0, 3.7.2.1), illum's (OBJ's) the bottom-left, v growing up: v becomes 1 - v.
        const auto texcoord = p.attributes.find("TEXCOORD_0");
        if (texcoord != p.attributes.end()) {
            const View uvs =
                view(texcoord->second, instance.name + ".TEXCOORD_0", TINYGLTF_TYPE_VEC2,
                     {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
            if (uvs.count != positions.count)
                fail(instance.name + ".TEXCOORD_0 has " + std::to_string(uvs.count) +
                     " elements, POSITION " + std::to_string(positions.count));
            requireNormalized(uvs, instance.name + ".TEXCOORD_0", "texture coordinates");
            mesh.uvs.reserve(uvs.count);
            for (std::size_t i = 0; i < uvs.count; ++i) {
                const double u = uvs.get(i, 0), v = uvs.get(i, 1);
                if (!std::isfinite(u) || !std::isfinite(v))
                    fail(instance.name + ".TEXCOORD_0: element " + std::to_string(i) +
                         " is not a finite pair");
                mesh.uvs.emplace_back(float(u), float(1 - v));
            }
        }
        // Vertex colours (3.7.2.1): linear RGB or RGBA, floats or normalized integers, each in
        // [0, 1]; they multiply the base colour.
        const auto colour = p.attributes.find("COLOR_0");
        if (colour != p.attributes.end()) {
            const std::string what = instance.name + ".COLOR_0";
            const int accessor = colour->second;
            const int type =
                accessor >= 0 && std::size_t(accessor) < m_gltf.accessors.size() &&
                        m_gltf.accessors[std::size_t(accessor)].type == TINYGLTF_TYPE_VEC3
                    ? TINYGLTF_TYPE_VEC3
                    : TINYGLTF_TYPE_VEC4;
            const View colours =
                view(accessor, what, type,
                     {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
            if (colours.count != positions.count)
                fail(what + " has " + std::to_string(colours.count) + " elements, POSITION " +
                     std::to_string(positions.count));
            requireNormalized(colours, what, "colours");
            mesh.colours.reserve(colours.count);
            for (std::size_t i = 0; i < colours.count; ++i) {
                glm::vec4 c(1);
                for (int k = 0; k < colours.components; ++k) {
                    const double value = colours.get(i, k);
                    if (!(value >= 0 && value <= 1))
                        fail(what + ": element " + std::to_string(i) +
                             " is not a colour in [0, 1]");
                    c[k] = float(value);
                }
                mesh.colours.push_back(c);
            }
        }
        // Normals: the file's where they have a direction, the rest computed from the faces
        // around each vertex; without NORMAL, flat (glTF 2.0, 3.7.2.1: "client implementations
        // MUST calculate flat normals"), each corner its own vertex.
        const auto normal = p.attributes.find("NORMAL");
        if (normal != p.attributes.end()) {
            mesh.normals =
                givenOrComputedNormals(mesh.positions, mesh.triangles,
                                       fileNormals(normal->second, instance, positions.count));
        } else {
            if (3 * mesh.triangles.size() > UINT32_MAX)
                fail(instance.name + " has more than " + std::to_string(UINT32_MAX / 3) +
                     " triangles, too many for flat normals (a vertex for each corner)");
            unweldWithFaceNormals(mesh);
        }
        m_model.meshes.push_back(std::move(mesh));
    }

    // The NORMAL accessor's normals, turned as the node turns its surface (by the inverse
    // transpose of its matrix); zero where one has no direction.
    std::vector<Normal3> fileNormals(int accessor, const Instance& instance,
                                     std::size_t vertices) const {
        const View normals = view(accessor, instance.name + ".NORMAL", TINYGLTF_TYPE_VEC3,
                                  {TINYGLTF_COMPONENT_TYPE_FLOAT});
        if (normals.count != vertices)
            fail(instance.name + ".NORMAL has " + std::to_string(normals.count) +
                 " elements, POSITION " + std::to_string(vertices));
        const glm::dmat3 normalMatrix =
            glm::transpose(glm::inverse(glm::dmat3(instance.modelFromNode)));
        std::vector<Normal3> out;
        out.reserve(normals.count);
        for (std::size_t i = 0; i < normals.count; ++i) {
            const glm::dvec3 n(normals.get(i, 0), normals.get(i, 1), normals.get(i, 2));
            out.push_back(unitNormal(normalMatrix * n).value_or(Normal3(0)));
        }
        return out;
    }

    const std::string& m_file;
    const std::string& m_bytes;
    const Limits& m_limits;
    std::uint64_t m_trianglesBefore, m_bytesBefore;
    tinygltf::Model m_gltf;
    FileAccess m_access;
    std::vector<std::string> m_imageBytes; // by image index: the image files' and data URIs'
    std::uint64_t m_buffersBytes = 0;
    std::vector<Instance> m_instances;
    ObjModel m_model;
};

} // namespace

ObjModel loadGltf(const std::string& path, const Limits& limits, std::uint64_t trianglesBefore,
                  std::uint64_t bytesBefore) {
    return parseGltf(readModelFile(path, limits, bytesBefore, 1), path, limits, trianglesBefore,
                     bytesBefore);
}

ObjModel parseGltf(const std::string& bytes, const std::string& path, const Limits& limits,
                   std::uint64_t trianglesBefore, std::uint64_t bytesBefore) {
    return GltfReader(path, bytes, limits, trianglesBefore, bytesBefore).read();
}

} // namespace illum
