#include "scene/gltf_schema.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <functional>

#include "core/limits.h"

namespace illum {

namespace {

using Check = std::function<void(JsonValue&)>;

// The largest integer a JSON number holds exactly, 2^53 - 1: the bound of a byte count.
constexpr std::int64_t kLargestInteger = (std::int64_t(1) << 53) - 1;

// `key` of `object` (which must be an object), checked by `check` where it is there; an error
// where it is `required` and not there.
void member(JsonValue& object, const std::string& key, const Check& check, bool required = false) {
    if (!required && !object.has(key))
        return;
    JsonValue value = object[key];
    check(value);
}

// An integer in [min, max], written as one: JSON Schema counts 12.0 as the integer 12, but
// tinygltf reads such a member as absent (a byte offset of 12.0 as 0), so it is an error here.
std::int64_t wholeNumber(JsonValue& v, std::int64_t min, std::int64_t max) {
    const std::int64_t value = v.integer(min, max);
    if (!v.isIntegerToken())
        v.fail("write the integer " + std::to_string(value) +
               " without a fraction or exponent (the glTF reader would take it for no value)");
    return value;
}

Check integer(std::int64_t min, std::int64_t max = kLargestInteger) {
    return [=](JsonValue& v) { wholeNumber(v, min, max); };
}

// glTF's glTFid: an index into one of the file's arrays (an int, as tinygltf holds it). Whether
// the element exists is the loader's to say, where it is used.
void index(JsonValue& v) {
    wholeNumber(v, 0, INT_MAX);
}

// An integer from glTF's list of GL constants `values`.
Check oneOf(std::vector<std::int64_t> values) {
    return [values = std::move(values)](JsonValue& v) {
        const std::int64_t value = wholeNumber(v, INT_MIN, INT_MAX);
        if (std::find(values.begin(), values.end(), value) != values.end())
            return;
        std::string list;
        for (std::int64_t allowed : values)
            list += (list.empty() ? "" : ", ") + std::to_string(allowed);
        v.fail("value " + std::to_string(value) + " is none of " + list);
    };
}

Check number(double min = -DBL_MAX, double max = DBL_MAX) {
    return [=](JsonValue& v) { v.number(min, max); };
}

// An array of exactly `n` numbers, each in [min, max].
Check numbers(std::size_t n, double min = -DBL_MAX, double max = DBL_MAX) {
    return [=](JsonValue& v) {
        std::vector<JsonValue> items = v.items();
        if (items.size() != n)
            v.fail("expected an array of " + std::to_string(n) + " numbers, found an array of " +
                   std::to_string(items.size()));
        for (JsonValue& item : items)
            item.number(min, max);
    };
}

Check arrayOf(Check each) {
    return [each = std::move(each)](JsonValue& v) {
        for (JsonValue& item : v.items())
            each(item);
    };
}

void string(JsonValue& v) {
    v.string();
}

void boolean(JsonValue& v) {
    v.boolean();
}

// A texture reference (textureInfo; a normal texture's adds `scale`), and the placement
// KHR_texture_transform gives it, whose numbers the loader checks.
void textureInfo(JsonValue& info) {
    member(info, "index", index, true);
    member(info, "texCoord", integer(0, INT_MAX));
    member(info, "extensions", [](JsonValue& extensions) {
        // An object (keys() says so where it is not); the loader checks its numbers.
        member(extensions, "KHR_texture_transform", [](JsonValue& t) {
            member(t, "offset", numbers(2, -1e6, 1e6));
            member(t, "rotation", number(-1e6, 1e6));
            member(t, "scale", numbers(2, -1e6, 1e6));
            member(t, "texCoord", integer(0, INT_MAX));
        });
    });
}

void normalTextureInfo(JsonValue& info) {
    textureInfo(info);
    member(info, "scale", number());
}

void material(JsonValue& m) {
    member(m, "pbrMetallicRoughness", [](JsonValue& pbr) {
        member(pbr, "baseColorFactor", numbers(4, 0, 1));
        member(pbr, "metallicFactor", number(0, 1));
        member(pbr, "roughnessFactor", number(0, 1));
        member(pbr, "baseColorTexture", textureInfo);
    });
    member(m, "normalTexture", normalTextureInfo);
    member(m, "emissiveTexture", textureInfo);
    member(m, "emissiveFactor", numbers(3, 0, 1));
    member(m, "alphaMode", string); // the loader names the three it may be
    member(m, "alphaCutoff", number(0));
    member(m, "doubleSided", boolean);
    member(m, "extensions", [](JsonValue& extensions) {
        member(extensions, "KHR_materials_emissive_strength",
               [](JsonValue& e) { member(e, "emissiveStrength", number(0, kBrightest)); });
    });
}

void primitive(JsonValue& p) {
    member(
        p, "attributes",
        [](JsonValue& attributes) {
            for (const std::string& name : attributes.keys()) {
                JsonValue accessor = attributes[name];
                index(accessor);
            }
        },
        true);
    member(p, "indices", index);
    member(p, "material", index);
    member(p, "mode", integer(0, 6));
}

void accessor(JsonValue& a) {
    member(a, "bufferView", index);
    member(a, "byteOffset", integer(0));
    member(a, "componentType", oneOf({5120, 5121, 5122, 5123, 5125, 5126}), true);
    member(a, "normalized", boolean);
    member(a, "count", integer(1), true);
    member(a, "type", string, true); // the loader says which it must be where it is used
}

void bufferView(JsonValue& v) {
    member(v, "buffer", index, true);
    member(v, "byteOffset", integer(0));
    member(v, "byteLength", integer(1), true);
    member(v, "byteStride", integer(4, 252));
}

void buffer(JsonValue& b) {
    member(b, "uri", string);
    member(b, "byteLength", integer(1), true);
}

void image(JsonValue& i) {
    member(i, "uri", string);
    member(i, "bufferView", index);
}

void texture(JsonValue& t) {
    member(t, "sampler", index);
    member(t, "source", index);
}

void sampler(JsonValue& s) {
    member(s, "magFilter", oneOf({9728, 9729}));
    member(s, "minFilter", oneOf({9728, 9729, 9984, 9985, 9986, 9987}));
    member(s, "wrapS", oneOf({33071, 33648, 10497}));
    member(s, "wrapT", oneOf({33071, 33648, 10497}));
}

void node(JsonValue& n) {
    member(n, "children", arrayOf(index));
    member(n, "mesh", index);
    member(n, "matrix", numbers(16));
    member(n, "rotation", numbers(4, -1, 1));
    member(n, "scale", numbers(3));
    member(n, "translation", numbers(3));
    // A matrix or a translation, rotation and scale, never both (glTF 2.0, 3.5.3).
    if (n.has("matrix"))
        for (const char* key : {"translation", "rotation", "scale"})
            if (n.has(key))
                n[key].fail("a node with a matrix has no " + std::string(key) +
                            " (glTF 2.0, 3.5.3: a matrix, or translation, rotation and scale)");
}

} // namespace

void checkGltfSchema(const JsonDocument& document) {
    JsonValue root(document, document.root(), {});
    member(root, "scene", index);
    member(root, "scenes",
           arrayOf([](JsonValue& scene) { member(scene, "nodes", arrayOf(index)); }));
    member(root, "nodes", arrayOf(node));
    member(root, "meshes",
           arrayOf([](JsonValue& mesh) { member(mesh, "primitives", arrayOf(primitive), true); }));
    member(root, "accessors", arrayOf(accessor));
    member(root, "bufferViews", arrayOf(bufferView));
    member(root, "buffers", arrayOf(buffer));
    member(root, "materials", arrayOf(material));
    member(root, "textures", arrayOf(texture));
    member(root, "images", arrayOf(image));
    member(root, "samplers", arrayOf(sampler));
}

} // namespace illum
