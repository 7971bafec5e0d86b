#include "scene/gltf1_upgrade.h"

#include <cmath>
#include <map>

#include "core/error.h"

namespace illum {

namespace {

using nlohmann::json;

class Upgrade {
public:
    Upgrade(const json& v1, const std::string& path) : m_v1(v1), m_path(path) {
        // Every dictionary's names, numbered in the order the file has them (nlohmann keeps
        // objects sorted by name: any fixed order will do, the references follow it).
        for (const char* kind : {"accessors", "bufferViews", "buffers", "images", "materials",
                                 "meshes", "nodes", "samplers", "scenes", "textures"})
            if (v1.contains(kind) && v1[kind].is_object()) {
                int next = 0;
                for (const auto& [name, value] : v1[kind].items())
                    m_index[kind][name] = next++;
            }
    }

    json run() {
        json v2 = json::object();
        v2["asset"] = {{"version", "2.0"}, {"generator", "illum's glTF 1.0 upgrade"}};
        buffers(v2);
        accessors(v2);
        for (const char* kind : {"images", "samplers"})
            for (const json& item : dictionary(kind))
                v2[kind].push_back(
                    copy(item, kind == std::string("images")
                                   ? std::initializer_list<const char*>{"uri", "name"}
                                   : std::initializer_list<const char*>{"magFilter", "minFilter",
                                                                        "wrapS", "wrapT"}));
        for (const json& texture : dictionary("textures")) {
            json t = json::object();
            if (texture.contains("source"))
                t["source"] = index("images", texture["source"]);
            if (texture.contains("sampler"))
                t["sampler"] = index("samplers", texture["sampler"]);
            v2["textures"].push_back(t);
        }
        materials(v2);
        meshes(v2);
        nodes(v2);
        for (const json& scene : dictionary("scenes")) {
            json s = {{"nodes", json::array()}};
            if (scene.contains("nodes") && scene["nodes"].is_array())
                for (const json& node : scene["nodes"])
                    s["nodes"].push_back(index("nodes", node));
            v2["scenes"].push_back(s);
        }
        if (m_v1.contains("scene"))
            v2["scene"] = index("scenes", m_v1["scene"]);
        return v2;
    }

private:
    [[noreturn]] void fail(const std::string& message) const {
        throw InputError({m_path, 0, 0, ""}, "glTF 1.0: " + message);
    }

    // The values of the dictionary `kind`, in its numbering.
    std::vector<json> dictionary(const char* kind) const {
        std::vector<json> out;
        if (m_v1.contains(kind) && m_v1[kind].is_object())
            for (const auto& [name, value] : m_v1[kind].items())
                out.push_back(value);
        return out;
    }

    // The number of the `kind` object named `name`.
    int index(const char* kind, const json& name) const {
        if (!name.is_string())
            fail(std::string(kind) + ": a reference that is not a name");
        const auto table = m_index.find(kind);
        const std::string key = name.get<std::string>();
        if (table == m_index.end() || !table->second.count(key))
            fail(std::string(kind) + " \"" + excerpt(key) + "\" is not defined");
        return table->second.at(key);
    }

    static json copy(const json& from, std::initializer_list<const char*> keys) {
        json out = json::object();
        for (const char* key : keys)
            if (from.is_object() && from.contains(key))
                out[key] = from[key];
        return out;
    }

    void buffers(json& v2) const {
        for (const json& buffer : dictionary("buffers"))
            v2["buffers"].push_back(copy(buffer, {"uri", "byteLength"}));
    }

    // An accessor's stride moves to a buffer view of its own, which starts where it starts.
    void accessors(json& v2) const {
        const std::vector<json> views = dictionary("bufferViews");
        for (const json& accessor : dictionary("accessors")) {
            if (!accessor.is_object() || !accessor.contains("bufferView"))
                fail("an accessor without a buffer view");
            const json& view = views.at(std::size_t(index("bufferViews", accessor["bufferView"])));
            auto number = [](const json& object, const char* key) -> std::uint64_t {
                return object.is_object() && object.contains(key) &&
                               object[key].is_number_unsigned()
                           ? object[key].get<std::uint64_t>()
                           : 0;
            };
            const std::uint64_t offset = number(accessor, "byteOffset");
            const std::uint64_t viewLength = number(view, "byteLength");
            json v = {{"buffer", index("buffers", view.value("buffer", json()))},
                      {"byteOffset", number(view, "byteOffset") + offset},
                      {"byteLength", offset <= viewLength ? viewLength - offset : 0}};
            if (number(accessor, "byteStride") > 0)
                v["byteStride"] = number(accessor, "byteStride");
            v2["bufferViews"].push_back(v);
            json a = copy(accessor, {"componentType", "count", "type", "min", "max", "normalized"});
            a["bufferView"] = v2["bufferViews"].size() - 1;
            v2["accessors"].push_back(a);
        }
    }

    // A technique's values (or KHR_materials_common's) onto metallic-roughness.
    void materials(json& v2) const {
        for (const json& material : dictionary("materials")) {
            json values = material.is_object() ? material.value("values", json::object()) : json();
            if (material.is_object() && material.contains("extensions") &&
                material["extensions"].contains("KHR_materials_common"))
                values =
                    material["extensions"]["KHR_materials_common"].value("values", json::object());
            json pbr = {{"metallicFactor", 0.0}};
            if (values.is_object() && values.contains("diffuse")) {
                const json& diffuse = values["diffuse"];
                if (diffuse.is_string())
                    pbr["baseColorTexture"] = {{"index", index("textures", diffuse)}};
                else if (diffuse.is_array() && diffuse.size() >= 3)
                    pbr["baseColorFactor"] = {diffuse[0], diffuse[1], diffuse[2],
                                              diffuse.size() > 3 ? diffuse[3] : json(1.0)};
            }
            double shininess = 32;
            if (values.is_object() && values.contains("shininess") &&
                values["shininess"].is_number())
                shininess = values["shininess"].get<double>();
            else if (values.is_object() && values.contains("shininess") &&
                     values["shininess"].is_array() && !values["shininess"].empty() &&
                     values["shininess"][0].is_number())
                shininess = values["shininess"][0].get<double>();
            // The inverse of shininess = 2 / alpha^2 - 2, alpha = roughness^2.
            pbr["roughnessFactor"] = std::pow(2 / (std::max(shininess, 0.0) + 2), 0.25);
            json m = {{"pbrMetallicRoughness", pbr}};
            if (material.is_object() && material.contains("name"))
                m["name"] = material["name"];
            v2["materials"].push_back(m);
        }
    }

    void meshes(json& v2) const {
        for (const json& mesh : dictionary("meshes")) {
            json m = {{"primitives", json::array()}};
            if (mesh.is_object() && mesh.contains("primitives") && mesh["primitives"].is_array())
                for (const json& primitive : mesh["primitives"]) {
                    json p = copy(primitive, {"mode"});
                    p["attributes"] = json::object();
                    if (primitive.contains("attributes") && primitive["attributes"].is_object())
                        for (const char* attribute : {"POSITION", "NORMAL", "TEXCOORD_0"})
                            if (primitive["attributes"].contains(attribute))
                                p["attributes"][attribute] =
                                    index("accessors", primitive["attributes"][attribute]);
                    if (primitive.contains("indices"))
                        p["indices"] = index("accessors", primitive["indices"]);
                    if (primitive.contains("material"))
                        p["material"] = index("materials", primitive["material"]);
                    m["primitives"].push_back(p);
                }
            v2["meshes"].push_back(m);
        }
    }

    // A 1.0 node may hold several meshes; a 2.0 node one: the rest go to children of their own.
    void nodes(json& v2) const {
        std::vector<json> extra;
        const std::size_t count = dictionary("nodes").size();
        for (const json& node : dictionary("nodes")) {
            json n = copy(node, {"name", "matrix", "translation", "rotation", "scale"});
            if (node.contains("children") && node["children"].is_array())
                for (const json& child : node["children"])
                    n["children"].push_back(index("nodes", child));
            if (node.contains("meshes") && node["meshes"].is_array())
                for (std::size_t i = 0; i < node["meshes"].size(); ++i) {
                    const int mesh = index("meshes", node["meshes"][i]);
                    if (i == 0) {
                        n["mesh"] = mesh;
                    } else {
                        n["children"].push_back(count + extra.size());
                        extra.push_back({{"mesh", mesh}});
                    }
                }
            v2["nodes"].push_back(n);
        }
        for (json& node : extra)
            v2["nodes"].push_back(std::move(node));
    }

    const json& m_v1;
    const std::string& m_path;
    std::map<std::string, std::map<std::string, int>> m_index;
};

} // namespace

nlohmann::json upgradeGltf1(const nlohmann::json& document, const std::string& path) {
    return Upgrade(document, path).run();
}

} // namespace illum
