// The JSON scene loader: the contract of docs/scene-format.md, key by key.
// In: a scene file and the meshes it names. Out: a Scene in world space, or an InputError.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

#include "render_passes.h"
#include "scene/gltf_loader.h"
#include "scene/input_file.h"
#include "scene/json_reader.h"
#include "scene/load_budget.h"
#include "scene/obj_loader.h"
#include "scene/ply_loader.h"
#include "scene/primitives.h"
#include "scene/scene_loader.h"
#include "scene/transform.h"
#include "texture/image_file.h"

namespace illum {

namespace {

// The field of view, in degrees: 0 and 180 are degenerate, and near them a float's tangent of
// the half angle is no longer finite and positive; these keep it between 1e-5 and 1.2e5.
inline constexpr double kSmallestFov = 1e-3, kLargestFov = 179.999;

// nlohmann's tree of a scene takes about this many bytes per byte of JSON (a 43 MB scene takes
// 600 MB, mostly small arrays of numbers), so a huge scene is refused before it is parsed.
inline constexpr std::uint64_t kJsonBytesPerByte = 16;

bool withinLargestCoordinate(const std::vector<Vector3>& values) {
    for (const Vector3& v : values)
        for (int axis = 0; axis < 3; ++axis)
            if (!(std::abs(v[axis]) <= kLargestCoordinate))
                return false;
    return true;
}

// A mesh file by its extension, in any case: .ply is PLY, .gltf and .glb glTF, .obj (or none)
// OBJ; any other is refused, since an STL, FBX or PNG read as OBJ was an empty model.
ObjModel loadModel(const std::filesystem::path& path, const Limits& limits,
                   std::uint64_t trianglesBefore, std::uint64_t bytesBefore) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (extension == ".ply")
        return loadPly(path.string(), limits, trianglesBefore, bytesBefore);
    if (extension == ".gltf" || extension == ".glb")
        return loadGltf(path.string(), limits, trianglesBefore, bytesBefore);
    if (extension == ".obj" || extension.empty())
        return loadObj(path.string(), limits, trianglesBefore, bytesBefore);
    throw InputError({path.string(), 0, 0, ""},
                     "unsupported model format " + excerpt(path.extension().string()) +
                         "; illum reads OBJ (.obj), PLY (.ply) and glTF (.gltf, .glb)");
}

template <class Enum> Enum pick(const JsonValue& value, const Names<Enum>& names) {
    std::vector<std::string> choices;
    for (const auto& [name, e] : names)
        choices.push_back(name);
    std::string chosen = value.choice(choices);
    for (const auto& [name, e] : names)
        if (name == chosen)
            return e;
    return names.front().second;
}

class Loader {
public:
    // `documentBytes`: what the parsed JSON takes, which stays while the meshes are made.
    Loader(const JsonDocument& document, std::string directory, const Limits& limits,
           std::uint64_t documentBytes)
        : m_document(document), m_directory(std::move(directory)), m_limits(limits),
          m_bytes(documentBytes) {}

    SceneFile load() {
        JsonValue root(m_document, m_document.root(), {});
        if (!root.isObject())
            root.fail("a scene must be a JSON object");
        m_scene.materials.emplace_back().name = "default";
        if (root.has("image"))
            readImage(root["image"]);
        readCamera(root["camera"]);
        if (root.has("render"))
            readRender(root["render"]);
        if (root.has("fog"))
            readFog(root["fog"]);
        if (root.has("eye"))
            readEye(root["eye"]);
        if (root.has("textures"))
            readTextures(root["textures"]);
        if (root.has("materials"))
            readMaterials(root["materials"]);
        if (root.has("lights")) {
            std::vector<JsonValue> lights = root["lights"].items();
            if (lights.size() > m_limits.maxLights)
                lights[m_limits.maxLights].fail("more than " + std::to_string(m_limits.maxLights) +
                                                " lights; raise the limit with --max-lights");
            for (JsonValue& light : lights)
                readLight(light);
        }
        for (std::size_t i = 0; i < m_options.passes.size(); ++i)
            if (const std::string problem = passLightProblem(m_options.passes[i], m_scene.lights);
                !problem.empty())
                throw InputError(m_passesAt[i], problem);
        countMeshUses(root["objects"]);
        for (JsonValue& object : root["objects"].items())
            readObject(object);
        root.rejectUnknownKeys();
        return {std::move(m_scene), m_options};
    }

private:
    void readImage(JsonValue image) {
        RenderOptions& o = m_options;
        // Where they are, for render(): how large an image may be depends on the algorithm,
        // which a flag may still change.
        if (image.has("width")) {
            JsonValue width = image["width"];
            o.width = int(width.integer(1, m_limits.maxStreamedImageSide));
            o.widthAt = width.where();
        }
        if (image.has("height")) {
            JsonValue height = image["height"];
            o.height = int(height.integer(1, m_limits.maxStreamedImageSide));
            o.heightAt = height.where();
        }
        if (image.has("background"))
            o.background = image["background"].vec3(0, kBrightest);
        if (image.has("display"))
            o.display = pick<Display>(image["display"],
                                      {{"linear", Display::Linear}, {"srgb", Display::Srgb}});
        image.rejectUnknownKeys();
    }

    void readCamera(JsonValue camera) {
        Camera& c = m_scene.camera;
        c.eye = camera["eye"].vec3();
        c.target = camera["target"].vec3();
        if (camera.has("up"))
            c.up = camera["up"].vec3();
        if (camera.has("fov"))
            c.fov = camera["fov"].number(kSmallestFov, kLargestFov);
        if (camera.has("near"))
            c.near = camera["near"].number(kSmallestLength, kLargestCoordinate);
        if (camera.has("far")) {
            JsonValue far = camera["far"];
            c.far = far.number(0, kLargestCoordinate);
            if (!(c.far > c.near))
                far.fail("far must be greater than near");
        }
        // In double, so that neither a tiny nor a huge vector's squared length leaves the range.
        const glm::dvec3 forward = glm::dvec3(c.target) - glm::dvec3(c.eye), up(c.up);
        if (glm::length(forward) == 0)
            camera["target"].fail("target must differ from eye");
        if (glm::length(up) == 0 ||
            glm::length(glm::cross(glm::normalize(forward), glm::normalize(up))) <= 1e-6) {
            if (!camera.has("up"))
                camera.fail(
                    "the default up [0, 1, 0] is parallel to the view direction; set \"up\"");
            camera["up"].fail("up must not be zero or parallel to the view direction");
        }
        camera.rejectUnknownKeys();
    }

    void readRender(JsonValue render) {
        RenderOptions& o = m_options;
        if (render.has("hsr"))
            o.hsr = pick(render["hsr"], kHsrNames);
        if (render.has("shading"))
            o.shading = pick(render["shading"], kShadingNames);
        if (render.has("specular"))
            o.specular = pick(render["specular"], kSpecularNames);
        if (render.has("shadows"))
            o.shadows = pick(render["shadows"], kShadowNames);
        if (render.has("tone"))
            o.tone = pick(render["tone"], kToneNames);
        if (render.has("gi")) {
            o.gi = pick(render["gi"], kGiNames);
            o.giAt = render["gi"].where();
        }
        // Path tracing accumulates its samples one at a time, so it may take many more: which
        // limit applies is checked by render(), once --gi has had its say.
        if (render.has("samples")) {
            JsonValue samples = render["samples"];
            o.samples = int(samples.integer(1, m_limits.maxPathSamples));
            o.samplesAt = samples.where();
        }
        if (render.has("max_depth"))
            o.maxDepth = int(render["max_depth"].integer(0, 64));
        if (render.has("passes")) {
            readPasses(render["passes"]);
            o.passesAt = render["passes"].where();
        }
        if (render.has("patch_size")) {
            JsonValue size = render["patch_size"];
            o.patchSize = size.number(kSmallestLength, kLargestCoordinate);
            o.patchSizeAt = size.where();
        }
        if (render.has("radiosity_tolerance"))
            o.radiosityTolerance = render["radiosity_tolerance"].number(1e-9, 1);
        if (render.has("radiosity_specular"))
            o.radiositySpecular = render["radiosity_specular"].boolean();
        render.rejectUnknownKeys();
    }

    // "all", or an array of pass names; the lights they name are checked once lights are read.
    void readPasses(JsonValue passes) {
        if (passes.isString()) {
            if (passes.string() != "all")
                passes.fail("expected \"all\" or an array of pass names");
            m_options.allPasses = true;
            return;
        }
        if (!passes.isArray())
            passes.fail("expected \"all\" or an array of pass names");
        for (const JsonValue& entry : passes.items()) {
            std::string why;
            const std::optional<Pass> pass = parsePass(entry.string(), why);
            if (!pass)
                entry.fail(why);
            m_options.passes.push_back(*pass);
            m_passesAt.push_back(entry.where());
        }
    }

    void readFog(JsonValue fog) {
        Fog f;
        f.colour = fog["color"].vec3(0, kBrightest);
        f.zFront = fog["z_front"].number(0, kLargestCoordinate);
        JsonValue zBack = fog["z_back"];
        f.zBack = zBack.number(0, kLargestCoordinate);
        if (f.zBack < f.zFront)
            zBack.fail("z_back must not be less than z_front");
        if (fog.has("s_front"))
            f.sFront = fog["s_front"].number(0, 1);
        if (fog.has("s_back"))
            f.sBack = fog["s_back"].number(0, 1);
        fog.rejectUnknownKeys();
        m_scene.fog = f;
    }

    void readEye(JsonValue eye) {
        Eye& e = m_options.eye;
        if (eye.has("filter"))
            e.filter = eye["filter"].vec3(0, 1);
        if (eye.has("vision"))
            e.vision = pick(eye["vision"], kVisionNames);
        if (eye.has("severity"))
            e.severity = eye["severity"].number(0, 1);
        if (eye.has("model"))
            e.model = pick(eye["model"], kVisionModelNames);
        eye.rejectUnknownKeys();
        if (const EyeProblem problem = eyeProblem(e); !problem.message.empty()) {
            if (eye.has(problem.key))
                eye[problem.key].fail(problem.message);
            eye.fail(problem.message);
        }
    }

    // A texture coordinate pair, or one number for both.
    static TexCoord uvPair(JsonValue value, double min, double max) {
        if (value.isNumber())
            return TexCoord(value.number(min, max));
        std::vector<JsonValue> items = value.items();
        if (items.size() != 2)
            value.fail("expected a number or [u, v]");
        return {items[0].number(min, max), items[1].number(min, max)};
    }

    // "textures": each a checker or an image file with its filter, wrap and placement, for
    // materials' *_map keys to name. A file is decoded where a material first uses it, as colour
    // or as data, and once for each.
    void readTextures(JsonValue textures) {
        for (const std::string& name : textures.keys()) {
            JsonValue t = textures[name];
            SceneTexture& entry = m_textures[name];
            TextureMap& map = entry.map;
            readSampling(t, map);
            if (t.has("file") == t.has("checker"))
                t.fail("a texture needs exactly one of \"file\", \"checker\"");
            if (t.has("file")) {
                JsonValue file = t["file"];
                entry.path = meshPath(file.string());
                confine(file, entry.path, "texture");
                entry.where = file.where();
                t.rejectUnknownKeys();
                continue;
            }
            JsonValue checker = t["checker"];
            Colour first(1), second(0);
            if (checker.has("colors")) {
                std::vector<JsonValue> colours = checker["colors"].items();
                if (colours.size() != 2)
                    checker["colors"].fail("a checker needs two colors");
                first = colours[0].vec3(0, kBrightest);
                second = colours[1].vec3(0, kBrightest);
            }
            const int squares =
                checker.has("squares") ? int(checker["squares"].integer(1, kMaxCheckerSquares)) : 8;
            checker.rejectUnknownKeys();
            const auto side = std::uint64_t(checkerSide(squares));
            reserveMemory(t, Texture::bytes(side, side), "texture");
            m_bytes += Texture::bytes(side, side);
            map.texture = std::make_shared<const Texture>(makeChecker(first, second, squares));
            entry.colour = entry.data = map.texture; // its colours are linear already
            t.rejectUnknownKeys();
        }
    }

    static void readSampling(JsonValue& t, TextureMap& map) {
        if (t.has("filter"))
            map.sampling.filter =
                pick<TextureFilter>(t["filter"], {{"nearest", TextureFilter::Nearest},
                                                  {"bilinear", TextureFilter::Bilinear},
                                                  {"trilinear", TextureFilter::Trilinear},
                                                  {"anisotropic", TextureFilter::Anisotropic}});
        if (t.has("wrap")) {
            // One wrap for both directions, or [along u, along v].
            auto wrap = [](const JsonValue& value) {
                return pick<TextureWrap>(value, {{"repeat", TextureWrap::Repeat},
                                                 {"clamp", TextureWrap::Clamp},
                                                 {"mirror", TextureWrap::Mirror}});
            };
            JsonValue value = t["wrap"];
            if (value.isArray()) {
                std::vector<JsonValue> items = value.items();
                if (items.size() != 2)
                    value.fail("expected a wrap or [along u, along v]");
                map.sampling.wrap = TextureWraps(wrap(items[0]), wrap(items[1]));
            } else {
                map.sampling.wrap = wrap(value);
            }
        }
        if (t.has("scale"))
            map.scale = uvPair(t["scale"], -1e6, 1e6);
        if (t.has("offset"))
            map.offset = uvPair(t["offset"], -1e6, 1e6);
    }

    // A material's "*_map" key: the name of one of the scene's textures, its values read as
    // colours (sRGB-decoded) or as data.
    TextureMap textureMap(JsonValue value, TextureValues values) {
        auto found = m_textures.find(value.string());
        if (found == m_textures.end())
            value.fail("unknown texture \"" + excerpt(value.string()) + "\"");
        SceneTexture& entry = found->second;
        std::shared_ptr<const Texture>& decoded =
            values == TextureValues::Srgb ? entry.colour : entry.data;
        if (!decoded) {
            const std::uint64_t left =
                m_limits.maxMemoryBytes > m_bytes ? m_limits.maxMemoryBytes - m_bytes : 0;
            try {
                decoded = std::make_shared<const Texture>(
                    decodeTexture(readInputFile(entry.path.string(), m_limits.maxFileBytes),
                                  entry.path.string(), values, left));
            } catch (const InputError& e) {
                throw InputError(entry.where, "texture " +
                                                  excerpt(entry.path.string(), kQuotedPath) + ": " +
                                                  e.message());
            }
            m_bytes +=
                Texture::bytes(std::uint64_t(decoded->width()), std::uint64_t(decoded->height()));
            m_scene.inputs.push_back(entry.path.string());
        }
        TextureMap map = entry.map;
        map.texture = decoded;
        return map;
    }

    void readMaterials(JsonValue materials) {
        for (const std::string& name : materials.keys()) {
            JsonValue m = materials[name];
            Material material;
            material.name = name;
            if (m.has("color"))
                material.colour = m["color"].vec3(0, kBrightest);
            if (m.has("ka"))
                material.ka = m["ka"].vec3OrNumber(0, kBrightest);
            if (m.has("kd"))
                material.kd = m["kd"].vec3OrNumber(0, kBrightest);
            if (m.has("ks"))
                material.ks = m["ks"].vec3OrNumber(0, kBrightest);
            if (m.has("ke"))
                material.ke = m["ke"].vec3OrNumber(0, kBrightest);
            if (m.has("shininess"))
                material.shininess = m["shininess"].number(0, 1e6);
            if (m.has("specular"))
                material.specular = pick(m["specular"], kSpecularNames);
            if (m.has("reflectivity"))
                material.reflectivity = m["reflectivity"].vec3OrNumber(0, 1);
            if (m.has("gloss"))
                material.gloss = m["gloss"].number(0, 90);
            if (m.has("transparency"))
                material.transparency = m["transparency"].vec3OrNumber(0, 1);
            if (m.has("translucency"))
                material.translucency = m["translucency"].vec3OrNumber(0, 1);
            if (m.has("ior")) {
                JsonValue ior = m["ior"];
                material.ior = ior.number(-1e6, 1e6);
                if (!(material.ior > 0))
                    ior.fail("ior must be greater than 0");
            }
            if (m.has("fresnel"))
                material.fresnel = m["fresnel"].boolean();
            if (m.has("two_sided"))
                material.twoSided = m["two_sided"].boolean();
            if (material.fresnel && m.has("reflectivity") && material.reflectivity != Colour(0))
                warn(m["reflectivity"], "reflectivity is not used: with \"fresnel\": true, k_r "
                                        "is Schlick's F from ior");
            MaterialMaps& maps = material.maps;
            for (auto [key, slot] : {std::pair{"color_map", &maps.colour},
                                     {"ka_map", &maps.ka},
                                     {"kd_map", &maps.kd},
                                     {"ks_map", &maps.ks},
                                     {"ke_map", &maps.ke},
                                     {"shininess_map", &maps.shininess},
                                     {"alpha_map", &maps.alpha}})
                if (m.has(key))
                    *slot = textureMap(m[key], slot == &maps.shininess || slot == &maps.alpha
                                                   ? TextureValues::AsStored
                                                   : TextureValues::Srgb);
            // Bumpiness (shade/bump.h): a height and a tangent-space normal, both data.
            if (m.has("bump_map"))
                maps.bump = textureMap(m["bump_map"], TextureValues::AsStored);
            if (m.has("bump_scale"))
                maps.bumpScale = float(m["bump_scale"].number(-1e6, 1e6));
            if (m.has("normal_map"))
                maps.normal = textureMap(m["normal_map"], TextureValues::AsStored);
            if (m.has("normal_scale"))
                maps.normalScale = float(m["normal_scale"].number(-1e6, 1e6));
            m.rejectUnknownKeys();
            m_materialIndex[name] = int(m_scene.materials.size());
            m_scene.materials.push_back(material);
        }
    }

    static Vector3 direction(JsonValue value) {
        const glm::dvec3 d(value.vec3());
        if (glm::length(d) == 0)
            value.fail("direction must not be zero");
        return Vector3(glm::normalize(d));
    }

    void readLight(JsonValue& light) {
        Light l;
        l.type = pick<LightType>(light["type"], {{"ambient", LightType::Ambient},
                                                 {"directional", LightType::Directional},
                                                 {"point", LightType::Point},
                                                 {"spot", LightType::Spot},
                                                 {"area", LightType::Area}});
        if (light.has("color"))
            l.colour = light["color"].vec3(0, kBrightest);
        if (l.type == LightType::Directional || l.type == LightType::Spot)
            l.direction = direction(light["direction"]);
        if (l.type == LightType::Point || l.type == LightType::Spot) {
            l.position = light["position"].vec3();
            if (light.has("attenuation"))
                l.attenuation = readAttenuation(light["attenuation"]);
        }
        if (l.type == LightType::Spot) {
            JsonValue angle = light["angle"];
            l.angle = angle.positiveNumber(90);
            if (light.has("penumbra"))
                l.penumbra = light["penumbra"].number(0, l.angle);
            if (light.has("exponent"))
                l.exponent = light["exponent"].number(0, 1e4);
        }
        if (l.type == LightType::Area)
            readAreaLight(light, l);
        if (l.type != LightType::Ambient && light.has("shadow"))
            l.shadow = readShadow(light["shadow"]);
        if (light.has("local_only"))
            l.localOnly = light["local_only"].boolean();
        light.rejectUnknownKeys();
        m_scene.lights.push_back(l);
    }

    // An area light: a rectangle (u, v, its front u x v) or a disc (radius, direction), centred
    // on its position, with a number of points per shaded point.
    static void readAreaLight(JsonValue& light, Light& l) {
        l.position = light["position"].vec3();
        if (light.has("radius")) {
            if (light.has("u"))
                light["u"].fail("an area light is a rectangle (u, v) or a disc (radius, "
                                "direction), not both");
            l.shape = AreaShape::Disc;
            l.radius = light["radius"].number(kSmallestLength, kLargestCoordinate);
            l.direction = direction(light["direction"]);
        } else {
            JsonValue u = light["u"];
            l.u = u.vec3();
            l.v = light["v"].vec3();
            const glm::dvec3 normal = glm::cross(glm::dvec3(l.u), glm::dvec3(l.v));
            if (!(glm::length(normal) > 0) || !(l.area() > 0))
                u.fail("the rectangle has no area: u x v is zero (u and v are parallel or zero)");
            l.direction = Vector3(glm::normalize(normal));
        }
        if (light.has("samples"))
            l.samples = int(light["samples"].integer(1, kMaxAreaLightSamples));
    }

    static ShadowSettings readShadow(JsonValue shadow) {
        ShadowSettings s;
        if (shadow.has("resolution"))
            s.resolution = int(shadow["resolution"].integer(16, 16384));
        if (shadow.has("bias"))
            s.bias = shadow["bias"].number(0, kLargestCoordinate);
        if (shadow.has("normal_offset"))
            s.normalOffset = shadow["normal_offset"].number(0, 1000);
        if (shadow.has("filter"))
            s.filter = int(shadow["filter"].integer(1, 15));
        shadow.rejectUnknownKeys();
        return s;
    }

    static Attenuation readAttenuation(JsonValue value) {
        Attenuation a;
        if (value.isString()) {
            value.choice({"inverse-square"});
            a.kind = Attenuation::Kind::InverseSquare;
            return a;
        }
        if (!value.isArray())
            value.fail("attenuation must be [c1, c2, c3] or \"inverse-square\"");
        a.kind = Attenuation::Kind::Polynomial;
        a.coefficients = value.vec3(0, kLargestCoordinate);
        if (a.coefficients == glm::vec3(0)) {
            const std::vector<JsonValue> items = value.items();
            const bool underflowed =
                std::any_of(items.begin(), items.end(),
                            [](const JsonValue& c) { return c.underflowsAFloat(); });
            value.fail(
                std::string("attenuation coefficients must not all be zero") +
                (underflowed ? " (as floats: one below about 1.4e-45, such as 1e-300, is 0)" : ""));
        }
        return a;
    }

    void readObject(JsonValue& object) {
        int shapes =
            object.has("mesh") + object.has("sphere") + object.has("plane") + object.has("cube");
        if (shapes != 1)
            object.fail("an object needs exactly one of \"mesh\", \"sphere\", \"plane\", \"cube\"");
        std::optional<int> material;
        if (object.has("material")) {
            JsonValue name = object["material"];
            auto found = m_materialIndex.find(name.string());
            if (found == m_materialIndex.end())
                name.fail("unknown material \"" + excerpt(name.string()) + "\"");
            material = found->second;
        }
        std::optional<Shading> shading;
        if (object.has("shading"))
            shading = pick(object["shading"], kShadingNames);

        // Each object's meshes are its own copy in world space; readMesh and readPrimitive
        // count them against the limits before they are made. The primitive is moved in: a
        // braced list would copy it, and the copy doubled the loading's peak (a sphere of 4096
        // segments, 449 MiB, peaked at 925 MB).
        std::vector<Mesh> meshes;
        if (object.has("mesh"))
            meshes = readMesh(object["mesh"], material);
        else
            meshes.push_back(readPrimitive(object));
        Vector3 translate(0), rotate(0), scale(1);
        if (object.has("translate"))
            translate = object["translate"].vec3();
        if (object.has("rotate"))
            rotate = object["rotate"].vec3();
        if (object.has("scale")) {
            JsonValue s = object["scale"];
            scale = s.vec3OrNumber();
            if (scale.x == 0 || scale.y == 0 || scale.z == 0)
                s.fail("scale must not be zero");
        }
        object.rejectUnknownKeys();

        warnOfMapsWithoutUvs(object, meshes, material);
        Matrix4 m = worldFromObject(translate, rotate, scale);
        for (Mesh& mesh : meshes) {
            if (material)
                mesh.material = *material;
            mesh.shading = shading;
            mesh.object = m_objects;
            transformMesh(mesh, m);
            // An OBJ's coordinates may reach a float's largest, and scaling multiplies them.
            if (!withinLargestCoordinate(mesh.positions))
                object.fail("the transformed object has a coordinate beyond 1e12 in magnitude");
            m_triangles += mesh.triangles.size();
            m_bytes += sizeOf(mesh).bytes();
            m_scene.meshes.push_back(std::move(mesh));
        }
        ++m_objects;
    }

    // The limits are checked on the size a shape or a mesh's copy will have, before it is made.
    void reserveTriangles(const JsonValue& shape, std::uint64_t count) const {
        if (m_triangles + count > m_limits.maxTriangles)
            shape.fail(triangleLimitMessage(m_limits));
    }

    // The loading so far (the JSON, the meshes, the models kept for later objects) and what
    // `shape` adds.
    void reserveMemory(const JsonValue& shape, std::uint64_t bytes, const std::string& what) const {
        if (m_bytes + bytes > m_limits.maxMemoryBytes)
            shape.fail("loading the scene would take about " +
                       std::to_string((m_bytes + bytes) / kMiB + 1) + " MiB with this " + what +
                       ", more than the limit of " + formatBytes(m_limits.maxMemoryBytes) +
                       "; raise it with --max-memory");
    }

    void reserve(const JsonValue& shape, MeshSize size, const std::string& what) const {
        reserveTriangles(shape, size.triangles);
        reserveMemory(shape, size.bytes(), what);
    }

    Mesh readPrimitive(JsonValue& object) {
        auto size = [](JsonValue& shape, const char* key, float fallback) {
            if (!shape.has(key))
                return fallback;
            return shape[key].number(kSmallestLength, kLargestCoordinate);
        };
        if (object.has("sphere")) {
            JsonValue sphere = object["sphere"];
            float radius = size(sphere, "radius", 1);
            int segments = sphere.has("segments") ? int(sphere["segments"].integer(3, 4096)) : 32;
            sphere.rejectUnknownKeys();
            reserve(sphere, sphereSize(segments), "sphere");
            return makeSphere(radius, segments);
        }
        if (object.has("plane")) {
            JsonValue plane = object["plane"];
            float edge = size(plane, "size", 10);
            int segments = plane.has("segments") ? int(plane["segments"].integer(1, 4096)) : 1;
            plane.rejectUnknownKeys();
            reserve(plane, planeSize(segments), "plane");
            return makePlane(edge, segments);
        }
        JsonValue cube = object["cube"];
        float edge = size(cube, "size", 1);
        cube.rejectUnknownKeys();
        reserve(cube, cubeSize(), "cube");
        return makeCube(edge);
    }

    // A mesh file's parsed model, in object space, shared by the objects that name the file.
    struct SharedModel {
        ObjModel model;
        bool parsed = false;
        int usesLeft = 0;       // objects still to come that name the file, this one included
        int firstMaterial = -1; // where its materials start in Scene::materials, once added
        std::uint64_t triangles = 0, bytes = 0; // of its meshes
    };

    // A mesh file's path as the scene names it, relative to the scene's folder.
    std::filesystem::path meshPath(const std::string& name) const {
        std::filesystem::path path(name);
        return path.is_relative() ? std::filesystem::path(m_directory) / path : path;
    }

    // A scene from anywhere must not read the machine's files (an absolute path to the password
    // database was read, and its words quoted in the parse error): only in the scene's folder
    // or an allowed one, links and dot-dots resolved before the check.
    void confine(const JsonValue& value, const std::filesystem::path& path,
                 const char* what = "mesh") const {
        if (isInside(path, m_directory))
            return;
        for (const std::string& folder : m_limits.allowedFolders)
            if (isInside(path, folder))
                return;
        value.fail(what + (" " + excerpt(path.string(), kQuotedPath)) +
                   " is outside the scene's folder; allow its folder with --allow-path");
    }

    // One key per file, however the scene spells its path ("a.obj", "./a.obj", a link).
    static std::string fileKey(const std::filesystem::path& path) {
        std::error_code error;
        std::filesystem::path resolved = std::filesystem::weakly_canonical(path, error);
        return error ? path.lexically_normal().string() : resolved.string();
    }

    // How many objects name each mesh file, so that the last of them can take the parsed model
    // instead of copying it. A value that is not a file name is left for readObject to report.
    void countMeshUses(const JsonValue& objects) {
        if (!objects.isArray())
            return;
        for (JsonValue& object : objects.items())
            if (object.isObject() && object.has("mesh") && object["mesh"].isString())
                ++m_models[fileKey(meshPath(object["mesh"].string()))].usesLeft;
    }

    // A mesh file is parsed once, at its first object, and kept (in object space) until its last
    // object: each object gets its own copy of the meshes, and the last one takes the model's.
    std::vector<Mesh> readMesh(JsonValue value, std::optional<int> material) {
        const std::filesystem::path path = meshPath(value.string());
        confine(value, path);
        SharedModel& shared = m_models[fileKey(path)];
        if (!shared.parsed) {
            parseMesh(value, path, shared); // checks the triangles against the limit
            m_bytes += shared.bytes;        // kept for the objects after this one, or taken by it
        } else {
            reserveTriangles(value, shared.triangles);
        }
        // The MTL's materials join the scene's once, at the first object that uses them (one
        // that names its own material does not).
        if (!material && shared.firstMaterial < 0 && !shared.model.materials.empty()) {
            shared.firstMaterial = int(m_scene.materials.size());
            for (Material& m : shared.model.materials) {
                m.origin = path.string();
                m_scene.materials.push_back(m);
            }
        }
        const int first = shared.firstMaterial;
        std::vector<Mesh> meshes;
        if (shared.usesLeft <= 1) {
            meshes = std::move(shared.model.meshes); // its memory is counted already
            m_bytes -= shared.bytes;
            shared = SharedModel{}; // (a later object naming the file would parse it again)
        } else {
            reserveMemory(value, shared.bytes, "mesh");
            meshes = shared.model.meshes;
            --shared.usesLeft;
        }
        for (Mesh& mesh : meshes)
            mesh.material = mesh.material < 0 || material ? 0 : first + mesh.material;
        return meshes;
    }

    // A textured material on a mesh without texture coordinates reads every map at (0, 0): a
    // warning naming the object and the material, once an object.
    // A warning at a value of the scene: "FILE:LINE:COL: message (json.path)", as an error is.
    void warn(const JsonValue& at, const std::string& message) {
        const SourceLocation where = at.where();
        m_scene.warnings.push_back(where.file + ":" + std::to_string(where.line) + ":" +
                                   std::to_string(where.column) + ": " + message + " (" +
                                   where.path + ")");
    }

    // `objectMaterial`: the object's own "material", which replaces its meshes'.
    void warnOfMapsWithoutUvs(const JsonValue& object, const std::vector<Mesh>& meshes,
                              std::optional<int> objectMaterial) {
        for (const Mesh& mesh : meshes) {
            const Material& material =
                m_scene.materials[std::size_t(objectMaterial.value_or(mesh.material))];
            if (!mesh.uvs.empty() || !(material.maps.any() || material.maps.alpha))
                continue;
            warn(object, "material \"" + excerpt(material.name) +
                             "\" has texture maps but the object's mesh has no texture "
                             "coordinates; every map is read at (0, 0)");
            return;
        }
    }

    void parseMesh(JsonValue& value, const std::filesystem::path& path, SharedModel& shared) {
        try {
            shared.model = loadModel(path, m_limits, m_triangles, m_bytes);
        } catch (const InputError& e) {
            // A file-level problem: point at the scene's reference, naming the MTL file where
            // it is that one's.
            if (e.where().line == 0)
                value.fail("mesh " + excerpt(path.string(), kQuotedPath) + ": " +
                           (e.where().file == path.string() ? e.message() : std::string(e.what())));
            throw;
        }
        shared.parsed = true;
        m_bytes += shared.model.textureBytes; // held by the scene's materials from now on
        for (Mesh& mesh : shared.model.meshes) {
            // What the scene holds is then what is counted (the loader's vectors grow by
            // doubling), within the loading's own peak.
            mesh.positions.shrink_to_fit();
            mesh.normals.shrink_to_fit();
            mesh.uvs.shrink_to_fit();
            mesh.colours.shrink_to_fit();
            mesh.triangles.shrink_to_fit();
            shared.triangles += mesh.triangles.size();
            shared.bytes += sizeOf(mesh).bytes();
        }
        // Once each: a file named in two ways says its warnings once.
        for (auto& warning : shared.model.warnings)
            if (std::find(m_scene.warnings.begin(), m_scene.warnings.end(), warning) ==
                m_scene.warnings.end())
                m_scene.warnings.push_back(warning);
        for (auto& file : shared.model.files)
            m_scene.inputs.push_back(file);
    }

    const JsonDocument& m_document;
    std::string m_directory;
    Scene m_scene;
    RenderOptions m_options;
    std::vector<SourceLocation> m_passesAt; // where each of render.passes is
    const Limits& m_limits;
    std::map<std::string, int> m_materialIndex;
    // A scene texture: its sampling, and its image decoded as colour and as data where used.
    struct SceneTexture {
        TextureMap map;
        std::filesystem::path path; // a file's; empty for a checker
        SourceLocation where;       // of its "file"
        std::shared_ptr<const Texture> colour, data;
    };
    std::map<std::string, SceneTexture> m_textures;
    std::map<std::string, SharedModel> m_models; // by fileKey
    std::uint64_t m_triangles = 0;
    int m_objects = 0;     // objects read so far
    std::uint64_t m_bytes; // the JSON, the meshes so far, and the models kept for later objects
};

} // namespace

std::size_t Scene::triangleCount() const {
    std::size_t n = 0;
    for (const Mesh& mesh : meshes)
        n += mesh.triangles.size();
    return n;
}

SceneFile parseScene(const std::string& text, const std::string& fileName,
                     const std::string& directory, const Limits& limits) {
    const std::uint64_t bytes = text.size() * kJsonBytesPerByte;
    if (bytes > limits.maxMemoryBytes)
        throw InputError({fileName, 0, 0, ""},
                         "parsing it would take about " + std::to_string(bytes / kMiB + 1) +
                             " MiB, more than the limit of " + formatBytes(limits.maxMemoryBytes) +
                             "; raise it with --max-memory");
    JsonDocument document(fileName, text, limits.maxJsonDepth);
    return Loader(document, directory, limits, bytes).load();
}

SceneFile loadScene(const std::string& path, const Limits& limits) {
    std::string text = readInputFile(path, limits.maxFileBytes);
    std::string directory = std::filesystem::path(path).parent_path().string();
    SceneFile file = parseScene(text, path, directory.empty() ? "." : directory, limits);
    file.scene.inputs.insert(file.scene.inputs.begin(), path);
    return file;
}

} // namespace illum
