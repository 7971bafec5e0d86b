// The JSON scene loader against docs/scene-format.md: defaults, every key, transforms, and the
// exact message (file:line:col and JSON path) of each kind of bad scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "heap_counter.h"
#include "scene/primitives.h"
#include "test_util.h"

namespace illum {
namespace {

constexpr float kEps = 1e-5f;

using test::expectNear;

// The index of the material called `name` in scene.materials, or -1.
int materialIndex(const Scene& scene, const std::string& name) {
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        if (scene.materials[i].name == name)
            return int(i);
    return -1;
}

// A scene of one object, `object` being the JSON of that object.
Scene sceneWithObject(const std::string& object) {
    return test::sceneFromJson(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
                                    "objects": [)" +
                               object + "]}");
}

// The rotation matrices written out from sines and cosines, independently of glm::rotate.
glm::mat3 rotationX(float degrees) {
    float c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
    return glm::transpose(glm::mat3(1, 0, 0, 0, c, -s, 0, s, c)); // rows given, GLM is by column
}

glm::mat3 rotationY(float degrees) {
    float c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
    return glm::transpose(glm::mat3(c, 0, s, 0, 1, 0, -s, 0, c));
}

glm::mat3 rotationZ(float degrees) {
    float c = std::cos(glm::radians(degrees)), s = std::sin(glm::radians(degrees));
    return glm::transpose(glm::mat3(c, -s, 0, s, c, 0, 0, 0, 1));
}

Vector3 geometricNormal(const Mesh& mesh, const std::array<std::uint32_t, 3>& t) {
    return glm::cross(mesh.positions[t[1]] - mesh.positions[t[0]],
                      mesh.positions[t[2]] - mesh.positions[t[0]]);
}

TEST(SceneLoader, AppliesTheContractDefaults) {
    const SceneFile file = test::sceneFileFromJson(R"({
        "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "materials": {"plain": {}},
        "lights": [{"type": "point", "position": [1, 2, 3]},
                   {"type": "spot", "position": [0, 5, 0], "direction": [0, -1, 0], "angle": 30}],
        "objects": [{"cube": {}}]
    })");
    const Scene& scene = file.scene;
    const RenderOptions& o = file.options;
    EXPECT_EQ(o.width, 800);
    EXPECT_EQ(o.height, 600);
    expectNear(o.background, Colour(0));
    EXPECT_EQ(o.display, Display::Linear);
    EXPECT_EQ(o.hsr, Hsr::ZBuffer);
    EXPECT_EQ(o.shading, Shading::Phong);
    EXPECT_EQ(o.specular, SpecularModel::Phong);
    EXPECT_EQ(o.shadows, Shadows::None);
    EXPECT_EQ(o.tone, Tone::Clamp);
    EXPECT_EQ(o.samples, 1);

    expectNear(scene.camera.up, Vector3(0, 1, 0));
    EXPECT_FLOAT_EQ(scene.camera.fov, 45);
    EXPECT_FLOAT_EQ(scene.camera.near, 0.1f);
    EXPECT_FLOAT_EQ(scene.camera.far, 1000);
    EXPECT_FALSE(scene.fog.has_value());

    ASSERT_EQ(scene.materials.size(), 2u); // the default material, then "plain"
    for (const Material& m : scene.materials) {
        SCOPED_TRACE(m.name);
        expectNear(m.colour, Colour(1));
        expectNear(m.ka, Colour(0.2f));
        expectNear(m.kd, Colour(0.8f));
        expectNear(m.ks, Colour(0));
        expectNear(m.ke, Colour(0));
        EXPECT_FLOAT_EQ(m.shininess, 32);
        EXPECT_FALSE(m.specular.has_value());
    }
    EXPECT_EQ(materialIndex(scene, "plain"), 1);

    ASSERT_EQ(scene.lights.size(), 2u);
    for (const Light& light : scene.lights) {
        expectNear(light.colour, Colour(1));
        EXPECT_EQ(light.attenuation.kind, Attenuation::Kind::None);
    }
    EXPECT_FLOAT_EQ(scene.lights[1].angle, 30);
    EXPECT_FLOAT_EQ(scene.lights[1].penumbra, 0);
    EXPECT_FLOAT_EQ(scene.lights[1].exponent, 0);

    // No material, no shading override and no transform: the cube as makeCube builds it.
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.material, 0);
    EXPECT_FALSE(mesh.shading.has_value());
    Mesh cube = makeCube(1);
    ASSERT_EQ(mesh.positions.size(), cube.positions.size());
    for (std::size_t i = 0; i < cube.positions.size(); ++i) {
        expectNear(mesh.positions[i], cube.positions[i]);
        expectNear(mesh.normals[i], cube.normals[i]);
    }
    EXPECT_EQ(mesh.triangles, cube.triangles);
}

TEST(SceneLoader, ReadsEveryKey) {
    const SceneFile file = test::sceneFileFromJson(R"({
        "image": {"width": 320, "height": 200, "background": [0.1, 0.2, 0.3], "display": "srgb"},
        "camera": {"eye": [1, 2, 3], "target": [0, 0.5, 0], "up": [0, 0, 1],
                   "fov": 60, "near": 0.5, "far": 50},
        "render": {"hsr": "painter", "shading": "gouraud", "specular": "blinn", "shadows": "map",
                   "tone": "normalize", "samples": 4},
        "fog": {"color": [0.6, 0.5, 0.7], "z_front": 4, "z_back": 30, "s_front": 0.9,
                "s_back": 0.1},
        "materials": {
            "red": {"color": [0.8, 0.1, 0.1], "ka": 0.3, "kd": [0.7, 0.6, 0.5], "ks": 0.5,
                    "ke": [0.01, 0.02, 0.03], "shininess": 64, "specular": "fast"},
            "glow": {"ka": [0.1, 0.2, 0.3], "kd": 0.4, "ks": [0.1, 0.2, 0.3], "ke": 0.25}
        },
        "lights": [
            {"type": "ambient", "color": [0.2, 0.3, 0.4]},
            {"type": "directional", "direction": [-1, -1, -1], "color": [1, 0.5, 0.25]},
            {"type": "point", "position": [2, 4, 2], "attenuation": [1, 0.05, 0.01]},
            {"type": "spot", "position": [0, 5, 0], "direction": [0, -2, 0], "color": [0.9, 1, 1],
             "angle": 25, "penumbra": 5, "exponent": 2, "attenuation": "inverse-square"}
        ],
        "objects": [
            {"sphere": {"radius": 2, "segments": 8}, "material": "red", "shading": "flat"},
            {"plane": {"size": 4, "segments": 2}, "material": "glow", "shading": "gouraud"},
            {"cube": {"size": 3}, "scale": 2}
        ]
    })");
    const Scene& scene = file.scene;
    const RenderOptions& o = file.options;
    EXPECT_EQ(o.width, 320);
    EXPECT_EQ(o.height, 200);
    expectNear(o.background, Colour(0.1f, 0.2f, 0.3f));
    EXPECT_EQ(o.display, Display::Srgb);
    EXPECT_EQ(o.hsr, Hsr::Painter);
    EXPECT_EQ(o.shading, Shading::Gouraud);
    EXPECT_EQ(o.specular, SpecularModel::Blinn);
    EXPECT_EQ(o.shadows, Shadows::Map);
    EXPECT_EQ(o.tone, Tone::Normalize);
    EXPECT_EQ(o.samples, 4);

    const Camera& c = scene.camera;
    expectNear(c.eye, Point3(1, 2, 3));
    expectNear(c.target, Point3(0, 0.5f, 0));
    expectNear(c.up, Vector3(0, 0, 1));
    EXPECT_FLOAT_EQ(c.fov, 60);
    EXPECT_FLOAT_EQ(c.near, 0.5f);
    EXPECT_FLOAT_EQ(c.far, 50);

    ASSERT_TRUE(scene.fog.has_value());
    expectNear(scene.fog->colour, Colour(0.6f, 0.5f, 0.7f));
    EXPECT_FLOAT_EQ(scene.fog->zFront, 4);
    EXPECT_FLOAT_EQ(scene.fog->zBack, 30);
    EXPECT_FLOAT_EQ(scene.fog->sFront, 0.9f);
    EXPECT_FLOAT_EQ(scene.fog->sBack, 0.1f);

    int red = materialIndex(scene, "red"), glow = materialIndex(scene, "glow");
    ASSERT_GT(red, 0);
    ASSERT_GT(glow, 0);
    const Material& r = scene.materials[std::size_t(red)];
    expectNear(r.colour, Colour(0.8f, 0.1f, 0.1f));
    expectNear(r.ka, Colour(0.3f)); // one number for all three channels
    expectNear(r.kd, Colour(0.7f, 0.6f, 0.5f));
    expectNear(r.ks, Colour(0.5f));
    expectNear(r.ke, Colour(0.01f, 0.02f, 0.03f));
    EXPECT_FLOAT_EQ(r.shininess, 64);
    ASSERT_TRUE(r.specular.has_value());
    EXPECT_EQ(*r.specular, SpecularModel::Fast);
    const Material& g = scene.materials[std::size_t(glow)];
    expectNear(g.colour, Colour(1));
    expectNear(g.ka, Colour(0.1f, 0.2f, 0.3f));
    expectNear(g.kd, Colour(0.4f));
    expectNear(g.ks, Colour(0.1f, 0.2f, 0.3f));
    expectNear(g.ke, Colour(0.25f));
    EXPECT_FLOAT_EQ(g.shininess, 32);
    EXPECT_FALSE(g.specular.has_value());

    ASSERT_EQ(scene.lights.size(), 4u);
    const Light& ambient = scene.lights[0];
    EXPECT_EQ(ambient.type, LightType::Ambient);
    expectNear(ambient.colour, Colour(0.2f, 0.3f, 0.4f));
    const Light& directional = scene.lights[1];
    EXPECT_EQ(directional.type, LightType::Directional);
    expectNear(directional.direction, glm::normalize(Vector3(-1, -1, -1)));
    expectNear(directional.colour, Colour(1, 0.5f, 0.25f));
    const Light& point = scene.lights[2];
    EXPECT_EQ(point.type, LightType::Point);
    expectNear(point.position, Point3(2, 4, 2));
    EXPECT_EQ(point.attenuation.kind, Attenuation::Kind::Polynomial);
    expectNear(point.attenuation.coefficients, glm::vec3(1, 0.05f, 0.01f));
    const Light& spot = scene.lights[3];
    EXPECT_EQ(spot.type, LightType::Spot);
    expectNear(spot.position, Point3(0, 5, 0));
    expectNear(spot.direction, Vector3(0, -1, 0)); // normalised
    expectNear(spot.colour, Colour(0.9f, 1, 1));
    EXPECT_FLOAT_EQ(spot.angle, 25);
    EXPECT_FLOAT_EQ(spot.penumbra, 5);
    EXPECT_FLOAT_EQ(spot.exponent, 2);
    EXPECT_EQ(spot.attenuation.kind, Attenuation::Kind::InverseSquare);

    ASSERT_EQ(scene.meshes.size(), 3u);
    const Mesh& sphere = scene.meshes[0];
    EXPECT_EQ(sphere.material, red);
    EXPECT_EQ(sphere.shading, Shading::Flat);
    EXPECT_EQ(sphere.triangles.size(), makeSphere(2, 8).triangles.size());
    for (const Point3& p : sphere.positions)
        EXPECT_NEAR(glm::length(p), 2, kEps);
    const Mesh& plane = scene.meshes[1];
    EXPECT_EQ(plane.material, glow);
    EXPECT_EQ(plane.shading, Shading::Gouraud);
    EXPECT_EQ(plane.triangles.size(), 8u); // 2 x 2 quads
    ASSERT_EQ(plane.positions.size(), 9u);
    expectNear(plane.positions.front(), Point3(-2, 0, -2)); // edge 4, centred
    expectNear(plane.positions.back(), Point3(2, 0, 2));
    const Mesh& cube = scene.meshes[2];
    EXPECT_EQ(cube.material, 0);
    EXPECT_FALSE(cube.shading.has_value());
    for (const Point3& p : cube.positions)
        expectNear(glm::abs(p), Vector3(3)); // size 3, scaled by 2
    EXPECT_EQ(scene.triangleCount(), sphere.triangles.size() + 8 + 12);
}

TEST(SceneLoader, ReadsAreaLights) {
    const Scene scene = test::sceneFromJson(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "lights": [{"type": "area", "position": [0, 3, 0], "u": [2, 0, 0], "v": [0, 0, 0.5],
                  "color": [5, 4, 3], "samples": 64, "shadow": {"filter": 5}},
                 {"type": "area", "position": [1, 2, 3], "radius": 0.5, "direction": [0, 0, -2]}],
      "objects": []})");
    ASSERT_EQ(scene.lights.size(), 2u);
    const Light& rectangle = scene.lights[0];
    EXPECT_EQ(rectangle.type, LightType::Area);
    EXPECT_EQ(rectangle.shape, AreaShape::Rectangle);
    expectNear(rectangle.position, Point3(0, 3, 0));
    expectNear(rectangle.u, Vector3(2, 0, 0));
    expectNear(rectangle.v, Vector3(0, 0, 0.5f));
    expectNear(rectangle.direction, Vector3(0, -1, 0)); // u x v, normalised: it faces down
    expectNear(rectangle.colour, Colour(5, 4, 3));
    EXPECT_EQ(rectangle.samples, 64);
    EXPECT_EQ(rectangle.shadow.filter, 5);
    EXPECT_FLOAT_EQ(rectangle.area(), 1);
    const Light& disc = scene.lights[1];
    EXPECT_EQ(disc.shape, AreaShape::Disc);
    expectNear(disc.direction, Vector3(0, 0, -1));
    EXPECT_FLOAT_EQ(disc.radius, 0.5f);
    EXPECT_EQ(disc.samples, 16); // the default
    EXPECT_NEAR(disc.area(), 0.25 * 3.14159265, 1e-6);
}

// Loading a primitive holds it once: its vectors' bytes and the parsed JSON, not a second
// copy (a braced list copied each primitive into the object's meshes, twice the estimate the
// --max-memory check had passed).
TEST(SceneLoader, APrimitiveIsHeldOnceWhileItLoads) {
    const std::uint64_t bytes = planeSize(333).bytes(); // 6.2 MB
    const std::size_t before = test::resetHeapPeak();
    const SceneFile file = test::sceneFileFromJson(
        R"({"camera": {"eye": [0, 1, 5], "target": [0, 0, 0]},
            "objects": [{"plane": {"segments": 333}}]})");
    EXPECT_LT(test::heapPeak() - before, bytes + bytes / 8);
    EXPECT_EQ(file.scene.meshes.size(), 1u);
}

TEST(SceneLoader, AllowsLineAndBlockComments) {
    Scene scene = test::sceneFromJson(R"(// a scene with comments
        {
            /* the camera, with a "quoted" { brace } in the comment */
            "camera": {"eye": [0, 0, 5], // trailing comment
                       "target": [0, 0, 0], "fov": /* inline */ 30},
            "objects": [] /* last */
        }
        // done)");
    EXPECT_FLOAT_EQ(scene.camera.fov, 30);
    EXPECT_TRUE(scene.meshes.empty());
}

TEST(SceneLoader, TransformScalesThenRotatesThenTranslates) {
    // Plane corner (-1, 0, -1): scale x by 2 -> (-2, 0, -1); Rz(90) takes (x, y) to (-y, x) ->
    // (0, -2, -1); translate -> (5, -2, -1). The normal (0, 1, 0) turns to (-1, 0, 0).
    Scene scene = sceneWithObject(
        R"({"plane": {"size": 2}, "translate": [5, 0, 0], "rotate": [0, 0, 90],
            "scale": [2, 1, 1]})");
    const Mesh& mesh = scene.meshes.at(0);
    ASSERT_EQ(makePlane(2, 1).positions[0], Point3(-1, 0, -1));
    expectNear(mesh.positions[0], Point3(5, -2, -1));
    expectNear(mesh.normals[0], Normal3(-1, 0, 0));
}

TEST(SceneLoader, TransformRotatesAboutXBeforeY) {
    // M = ... Ry * Rx: Rx(90) takes (-1, 0, -1) to (-1, 1, 0), then Ry(90) takes it to (0, 1, 1).
    // (Ry first would give (-1, -1, 0).) The normal: (0, 1, 0) -> (0, 0, 1) -> (1, 0, 0).
    Scene scene = sceneWithObject(R"({"plane": {"size": 2}, "rotate": [90, 90, 0]})");
    const Mesh& mesh = scene.meshes.at(0);
    expectNear(mesh.positions[0], Point3(0, 1, 1));
    expectNear(mesh.normals[0], Normal3(1, 0, 0));
}

// A quarter turn maps the axes onto the axes exactly, so that two walls turned upright side by
// side share their edge to the bit: glm::rotate's float cos(radians(90)) left them 2^-21 apart,
// a crack the ray caster and the scan-line saw a sample through (the stop-26 user's D-c).
TEST(SceneLoader, QuarterTurnsAreExact) {
    const Scene scene = test::sceneFromJson(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
        "objects": [{"plane": {"size": 10}, "rotate": [90, 0, 0], "translate": [5, 0, 0]},
                    {"plane": {"size": 10}, "rotate": [90, 0, 0], "translate": [-5, 0, 0]},
                    {"plane": {"size": 2}, "rotate": [-270, 180, 450]}]})");
    ASSERT_EQ(makePlane(10, 1).positions[0], Point3(-5, 0, -5));
    // Rx(90) takes (x, y, z) to (x, -z, y).
    EXPECT_EQ(scene.meshes.at(0).positions[0], Point3(0, 5, 0));
    EXPECT_EQ(scene.meshes.at(1).positions[1], Point3(0, 5, 0));
    // (-1, 0, -1): Rx(-270) = Rx(90) -> (-1, 1, 0); Ry(180) -> (1, 1, 0); Rz(450) = Rz(90) -> (-1,
    // 1, 0).
    EXPECT_EQ(scene.meshes.at(2).positions[0], Point3(-1, 1, 0));
}

TEST(SceneLoader, TransformIsTRzRyRxSWithNormalsByInverseTranspose) {
    Scene scene = sceneWithObject(R"({"sphere": {"radius": 1, "segments": 12},
        "translate": [1, -2, 3], "rotate": [30, 45, 60], "scale": [1, 2, 3]})");
    const Mesh& mesh = scene.meshes.at(0);
    Mesh original = makeSphere(1, 12);
    ASSERT_EQ(mesh.positions.size(), original.positions.size());
    const glm::mat3 rotation = rotationZ(60) * rotationY(45) * rotationX(30);
    const Vector3 scale(1, 2, 3), translate(1, -2, 3);
    for (std::size_t i = 0; i < original.positions.size(); ++i) {
        SCOPED_TRACE(i);
        expectNear(mesh.positions[i], translate + rotation * (scale * original.positions[i]));
        // (R S)^-T = R S^-1 for a rotation R: the normal is divided by the scale, not multiplied.
        expectNear(mesh.normals[i], glm::normalize(rotation * (original.normals[i] / scale)));
    }
}

TEST(SceneLoader, MirroringScaleReversesWindingSoFrontFacesStayCounterClockwise) {
    for (const char* scale : {"[1, 1, -1]", "[-1, 1, 1]", "[-1, -1, -1]", "-2"}) {
        SCOPED_TRACE(scale);
        Scene scene =
            sceneWithObject(std::string(R"({"sphere": {"segments": 8}, "scale": )") + scale + "}");
        const Mesh& mesh = scene.meshes.at(0);
        Mesh original = makeSphere(1, 8);
        ASSERT_EQ(mesh.triangles.size(), original.triangles.size());
        for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
            const auto& t = mesh.triangles[i];
            EXPECT_EQ(t, (std::array{original.triangles[i][0], original.triangles[i][2],
                                     original.triangles[i][1]}));
            Vector3 outward = mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]];
            EXPECT_GT(glm::dot(geometricNormal(mesh, t), outward), 0) << "triangle " << i;
        }
    }
}

TEST(SceneLoader, RotatingScaleKeepsWinding) {
    // scale [-1, -1, 1] is a rotation by 180 degrees about z: no mirror, so no swap.
    Scene scene = sceneWithObject(R"({"sphere": {"segments": 8}, "scale": [-1, -1, 1]})");
    const Mesh& mesh = scene.meshes.at(0);
    EXPECT_EQ(mesh.triangles, makeSphere(1, 8).triangles);
    for (const auto& t : mesh.triangles) {
        Vector3 outward = mesh.normals[t[0]] + mesh.normals[t[1]] + mesh.normals[t[2]];
        EXPECT_GT(glm::dot(geometricNormal(mesh, t), outward), 0);
    }
}

TEST(SceneLoader, LoadSceneReportsTheFileItRead) {
    test::TempDir dir;
    std::string path = dir.write("bad.json", "{\"camera\": {}}");
    try {
        loadScene(path);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path + ":1:12: missing required key \"eye\" (camera)");
    }
}

// A textured material on a mesh without texture coordinates is read at (0, 0) everywhere: the
// loader says so, naming the object and the material; with coordinates it says nothing.
TEST(SceneLoader, WarnsOfTextureMapsOnAMeshWithoutTextureCoordinates) {
    test::TempDir dir;
    dir.write("bare.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    dir.write("uvs.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n");
    const std::string path = dir.write("scene.json", R"({
  "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "textures": {"t": {"checker": {}}},
  "materials": {"m": {"color_map": "t"}, "holes": {"alpha_map": "t"}},
  "objects": [{"mesh": "uvs.obj", "material": "m"},
              {"mesh": "bare.obj", "material": "m"},
              {"mesh": "bare.obj", "material": "holes"},
              {"mesh": "bare.obj"}]
})");
    const SceneFile file = loadScene(path);
    ASSERT_EQ(file.scene.warnings.size(), 2u);
    EXPECT_EQ(file.scene.warnings[0],
              path + ":6:15: material \"m\" has texture maps but the object's mesh has no "
                     "texture coordinates; every map is read at (0, 0) (objects[1])");
    EXPECT_EQ(file.scene.warnings[1],
              path + ":7:15: material \"holes\" has texture maps but the object's mesh has no "
                     "texture coordinates; every map is read at (0, 0) (objects[2])");
}

// Under "fresnel": true the reflectivity is Schlick's F, whatever "reflectivity" says: the loader
// says so at that key (it was dropped without a word); a Fresnel material without one is quiet.
TEST(SceneLoader, WarnsThatAFresnelMaterialsReflectivityIsUnused) {
    const SceneFile file = parseScene(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
  "materials": {"glass": {"fresnel": true, "reflectivity": 0.5, "ior": 1.5},
                "water": {"fresnel": true, "ior": 1.33}},
  "objects": []})",
                                      "test.json", ".");
    EXPECT_EQ(file.scene.warnings,
              std::vector<std::string>{"test.json:2:60: reflectivity is not used: with "
                                       "\"fresnel\": true, k_r is Schlick's F from ior "
                                       "(materials.glass.reflectivity)"});
}

TEST(SceneLoader, MissingSceneFileIsAnInputError) {
    test::TempDir dir;
    std::string path = (dir / "absent.json").string();
    try {
        loadScene(path);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), path + ": cannot open: No such file or directory");
    }
}

// A mesh file named by several objects is read once: the OBJ and its MTL are inputs once, the
// MTL's materials join the scene once, and every object still has its own copy of the meshes,
// with its own transform and material.
TEST(SceneLoader, AMeshFileNamedSeveralTimesIsReadOnceAndEachObjectHasItsOwnCopy) {
    test::TempDir dir;
    dir.write("two.mtl", "newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\n");
    const std::string obj = dir.write("two.obj", "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                                 "usemtl red\nf 1 2 3\nusemtl blue\nf 1 3 2\n");
    Scene scene = test::sceneFromJson(
        R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
            "materials": {"grey": {}},
            "objects": [{"mesh": "two.obj"},
                        {"mesh": "two.obj", "translate": [10, 0, 0], "material": "grey"},
                        {"mesh": "./two.obj", "scale": 2},
                        {"mesh": "two.obj"}]})",
        dir.path().string());
    EXPECT_EQ(std::count(scene.inputs.begin(), scene.inputs.end(), obj), 1);
    EXPECT_EQ(scene.inputs.size(), 2u); // the OBJ and the MTL
    // default, grey, then red and blue once.
    ASSERT_EQ(scene.materials.size(), 4u);
    EXPECT_EQ(materialIndex(scene, "red"), 2);
    EXPECT_EQ(materialIndex(scene, "blue"), 3);
    ASSERT_EQ(scene.meshes.size(), 8u); // a mesh per material, per object
    for (int object = 0; object < 4; ++object) {
        SCOPED_TRACE(object);
        const Mesh& red = scene.meshes[std::size_t(2 * object)];
        const Mesh& blue = scene.meshes[std::size_t(2 * object + 1)];
        const float scale = object == 2 ? 2.0f : 1.0f;
        const float x = object == 1 ? 10.0f : 0.0f;
        EXPECT_EQ(red.material, object == 1 ? 1 : 2);
        EXPECT_EQ(blue.material, object == 1 ? 1 : 3);
        ASSERT_EQ(red.positions.size(), 3u);
        expectNear(red.positions[1], Point3(x + scale, 0, 0));
        expectNear(red.positions[2], Point3(x, scale, 0));
    }
}

// A mesh file's triangles and bytes count against the limits at each object that names it,
// before its copy is made: 32 bytes a vertex (a position, a normal and a texture coordinate) and
// 12 a triangle, in the scene's meshes and in the model kept for the objects still to come (the
// last object takes the model instead of a copy), on top of the parsed JSON's 16 bytes a byte.
TEST(SceneLoader, EveryCopyOfAMeshCountsAgainstTheLimitsBeforeItIsMade) {
    test::TempDir dir;
    dir.write("grid.obj", test::gridObj(20));           // 21 x 21 vertices, 800 triangles
    const std::uint64_t copy = 21 * 21 * 32 + 800 * 12; // 23,712 bytes
    auto scene = [&](int objects) {
        std::string json = R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "objects": [)";
        for (int i = 0; i < objects; ++i)
            json += std::string(i ? ", " : "") + R"({"mesh": "grid.obj"})";
        return json + "]}";
    };
    // The error loading `objects` objects gives, with room for the JSON and `copies` copies.
    auto error = [&](int objects, int copies, std::uint64_t triangles) -> std::string {
        Limits limits;
        limits.maxMemoryBytes = 16 * scene(objects).size() + std::uint64_t(copies) * copy;
        limits.maxTriangles = triangles;
        try {
            const Scene s =
                parseScene(scene(objects), "test.json", dir.path().string(), limits).scene;
            EXPECT_EQ(s.meshes.size(), std::size_t(objects));
            return "";
        } catch (const InputError& e) {
            return e.message() + " (" + e.where().path + ")";
        }
    };
    // Room for 24 copies: objects 0 to 22 make copies beside the kept model (24 after object
    // 22), and object 23, the last, takes the model; with a 25th, object 23 is one too many.
    EXPECT_EQ(error(24, 24, 1'000'000), "");
    EXPECT_EQ(error(25, 24, 1'000'000),
              "loading the scene would take about 1 MiB with this mesh, more than the limit of " +
                  std::to_string(16 * scene(25).size() + 24 * copy) +
                  " bytes; raise it with --max-memory (objects[23].mesh)");
    EXPECT_EQ(error(25, 26, 25 * 800), "");
    EXPECT_EQ(error(25, 26, 25 * 800 - 1),
              "the scene has more than 19999 triangles; raise the limit with --max-triangles "
              "(objects[24].mesh)");
}

// A primitive's bytes count before it is made: a plane of 4096 segments is refused at once.
TEST(SceneLoader, APrimitiveBeyondTheMemoryLimitIsRefusedBeforeItIsMade) {
    Limits limits;
    limits.maxMemoryBytes = 64 * kMiB;
    try {
        parseScene(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
                       "objects": [{"cube": {}}, {"plane": {"segments": 4096}}]})",
                   "test.json", ".", limits);
        FAIL() << "expected an InputError";
    } catch (const InputError& e) {
        // 4097 x 4097 x 32 + 2 x 4096 x 4096 x 12 bytes, the cube's 912 and the JSON's
        // 16 x 170: 896.2 MiB.
        EXPECT_EQ(e.message(), "loading the scene would take about 897 MiB with this plane, "
                               "more than the limit of 64 MiB; raise it with --max-memory");
        EXPECT_EQ(e.where().path, "objects[1].plane");
    }
}

// ---------------------------------------------------------------------------------------------
// Bad scenes: each row is a scene and the exact message, whose line:col was counted by hand.

struct BadScene {
    const char* name;
    std::vector<std::string> lines; // joined with '\n'; line 1 is lines[0]
    std::string expected;
};

std::ostream& operator<<(std::ostream& out, const BadScene& row) {
    return out << row.name;
}

// Line 1 of most rows; the error then sits on a later line, whose columns are easy to count.
const std::string kCamera = R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},)";
// Line 1 of rows whose error is inside the camera, continued on line 2.
const std::string kCameraOpen = R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0],)";

std::string nested(int brackets) {
    return R"({"a": )" + std::string(std::size_t(brackets), '[') +
           std::string(std::size_t(brackets), ']') + "}";
}

std::vector<BadScene> badScenes() {
    return {
        {"UnknownTopLevelKey",
         {kCamera, R"( "objects": [],)", R"( "imag": {"width": 10}})"},
         R"(test.json:3:2: unknown key "imag" (imag))"},
        {"UnknownNestedKey",
         {kCamera, R"( "materials": {"red": {}},)", R"( "objects": [{"cube": {}},)",
          R"(             {"cube": {}, "materal": "red"}]})"},
         R"(test.json:4:27: unknown key "materal" (objects[1].materal))"},
        {"UnknownCameraKey",
         {kCameraOpen, R"( "fob": 45}, "objects": []})"},
         R"(test.json:2:2: unknown key "fob" (camera.fob))"},
        {"WidthIsAString",
         {kCamera, R"( "image": {"width": "800"}, "objects": []})"},
         R"(test.json:2:21: expected an integer, found a string (image.width))"},
        {"EyeIsANumber",
         {R"({"camera": {"eye": 5, "target": [0, 0, 0]}, "objects": []})"},
         R"(test.json:1:20: expected an array of 3 numbers, found a number (camera.eye))"},
        {"EyeHasTwoNumbers",
         {R"({"camera": {"eye": [0, 5], "target": [0, 0, 0]}, "objects": []})"},
         R"(test.json:1:20: expected an array of 3 numbers, found an array of 2 (camera.eye))"},
        {"EyeElementIsAString",
         {R"({"camera": {"eye": [0, "5", 0], "target": [0, 0, 0]}, "objects": []})"},
         R"(test.json:1:24: expected a number, found a string (camera.eye[1]))"},
        {"ObjectsIsAnObject",
         {kCamera, R"( "objects": {}})"},
         R"(test.json:2:13: expected an array, found an object (objects))"},
        {"MaterialNameIsANumber",
         {kCamera, R"( "objects": [{"cube": {}, "material": 3}]})"},
         R"(test.json:2:39: expected a string, found a number (objects[0].material))"},
        {"ColorIsABoolean",
         {kCamera, R"( "materials": {"red": {"color": true}}, "objects": []})"},
         "test.json:2:33: expected an array of 3 numbers, found a boolean "
         "(materials.red.color)"},
        {"KaIsAString",
         {kCamera, R"( "materials": {"red": {"ka": "0.2"}}, "objects": []})"},
         "test.json:2:30: expected a number or an array of 3 numbers, found a string "
         "(materials.red.ka)"},
        {"FovZero",
         {kCameraOpen, R"( "fov": 0}, "objects": []})"},
         R"(test.json:2:9: value 0 is out of range [0.001, 179.999] (camera.fov))"},
        {"Fov180",
         {kCameraOpen, R"( "fov": 180}, "objects": []})"},
         R"(test.json:2:9: value 180 is out of range [0.001, 179.999] (camera.fov))"},
        {"WidthZero",
         {kCamera, R"( "image": {"width": 0}, "objects": []})"},
         R"(test.json:2:21: value 0 is out of range [1, 65536] (image.width))"},
        {"Width70000",
         {kCamera, R"( "image": {"width": 70000}, "objects": []})"},
         R"(test.json:2:21: value 70000 is out of range [1, 65536] (image.width))"},
        {"HeightNegative",
         {kCamera, R"( "image": {"height": -5}, "objects": []})"},
         R"(test.json:2:22: value -5 is out of range [1, 65536] (image.height))"},
        {"SamplesZero",
         {kCamera, R"( "render": {"samples": 0}, "objects": []})"},
         R"(test.json:2:24: value 0 is out of range [1, 65536] (render.samples))"},
        {"NegativeShininess",
         {kCamera, R"( "materials": {"red": {"shininess": -1}}, "objects": []})"},
         R"(test.json:2:37: value -1 is out of range [0, 1000000] (materials.red.shininess))"},
        {"ColumnsCountCodePointsNotBytes", // the é is two bytes, one column
         {kCamera, R"( "materials": {"café": {"shininess": -1}}, "objects": []})"},
         R"(test.json:2:38: value -1 is out of range [0, 1000000] (materials.café.shininess))"},
        {"UnknownMaterial",
         {kCamera, R"( "objects": [{"cube": {}, "material": "blue"}]})"},
         R"(test.json:2:39: unknown material "blue" (objects[0].material))"},
        {"UnknownShading",
         {kCamera, R"( "render": {"shading": "smooth"}, "objects": []})"},
         R"(test.json:2:24: unknown value "smooth"; expected one of flat, gouraud, phong )"
         R"((render.shading))"},
        {"UnknownLightType",
         {kCamera, R"( "objects": [], "lights": [{"type": "laser"}]})"},
         "test.json:2:37: unknown value \"laser\"; expected one of ambient, directional, point, "
         "spot, area (lights[0].type)"},
        {"MissingEye",
         {R"({"camera": {"target": [0, 0, 0]}, "objects": []})"},
         R"(test.json:1:12: missing required key "eye" (camera))"},
        {"MissingObjects",
         {R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}})"},
         R"(test.json:1:1: missing required key "objects" (top level))"},
        {"KeyOfAnotherLightType",
         {kCamera, R"( "objects": [], "lights": [{"type": "point", "position": [0, 5, 0],)",
          R"( "angle": 30}]})"},
         R"(test.json:3:2: unknown key "angle" (lights[0].angle))"},
        {"MissingCamera",
         {R"({"objects": []})"},
         R"(test.json:1:1: missing required key "camera" (top level))"},
        {"NotAnObject", {"[1, 2]"}, R"(test.json:1:1: a scene must be a JSON object (top level))"},
        {"TargetEqualsEye",
         {R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 5]}, "objects": []})"},
         R"(test.json:1:41: target must differ from eye (camera.target))"},
        {"TwoShapesInOneObject",
         {kCamera, R"( "objects": [{"cube": {}, "sphere": {}}]})"},
         "test.json:2:14: an object needs exactly one of \"mesh\", \"sphere\", \"plane\", "
         "\"cube\" (objects[0])"},
        {"DuplicateKey", // nlohmann would keep the 0 and the error point at the 30
         {kCameraOpen, R"( "fov": 30, "fov": 0}, "objects": []})"},
         R"(test.json:2:13: duplicate key "fov" (camera.fov))"},
        {"DuplicateKeyInAnArrayElement", // the same key in two objects is fine
         {kCamera, R"( "objects": [{"cube": {}}, {"cube": {}, "cube": {"size": 2}}]})"},
         R"(test.json:2:41: duplicate key "cube" (objects[1].cube))"},
        {"DuplicateKeySpelledWithAnEscape",
         {kCamera, R"( "objects": [], "obj\u0065cts": []})"},
         R"(test.json:2:17: duplicate key "objects" (objects))"},
        {"ErrorAfterComments", // the comments hold brackets and quotes the scanner must skip
         {R"(// a scene with comments: { "fov": [ })",
          R"({"camera": {"eye": [0, 0, 5], /* "target": */ "target": [0, 0, 0]},)",
          R"( "objects": [], "fog": /* { */ {"color": [1, 1, 1], "z_front": 5, "z_back": 1}})"},
         R"(test.json:3:77: z_back must not be less than z_front (fog.z_back))"},
        {"InvalidJsonMissingValue",
         {kCamera, R"( "objects": [})"},
         "test.json:2:14: invalid JSON: syntax error while parsing value - unexpected '}'; "
         "expected '[', '{', or a literal"},
        {"InvalidJsonTrailingComma",
         {kCamera, R"( "objects": [],)", "}"},
         "test.json:3:1: invalid JSON: syntax error while parsing object key - unexpected '}'; "
         "expected string literal"},
        {"DuplicateKeyAfterACommentEndedByACarriageReturn", // as nlohmann ends it, not at \n
         {kCamera + " // a note\r \"objects\": [], \"objects\": []}"},
         R"(test.json:1:79: duplicate key "objects" (objects))"},
        {"NestingHiddenFromTheDepthCheckByANulInAComment", // nlohmann ends a // comment at NUL
         {std::string("// \0", 4) + nested(64)},
         "test.json:1:74: nesting deeper than 64 levels; raise the limit with --max-json-depth"},
        {"NestingDeeperThan64", // the root is level 1, the 64th bracket (column 70) level 65
         {nested(64)},
         "test.json:1:70: nesting deeper than 64 levels; raise the limit with --max-json-depth"},
        {"NestingOf64IsAllowed", // so the error is the next one the loader meets
         {nested(63)},
         R"(test.json:1:1: missing required key "camera" (top level))"},
        {"BracketsInAStringAreNotNesting",
         {R"({"a": ")" + std::string(100, '[') + R"("})"},
         R"(test.json:1:1: missing required key "camera" (top level))"},
        {"AreaLightBothRectangleAndDisc",
         {kCamera, R"( "objects": [], "lights": [{"type": "area", "position": [0, 5, 0],)",
          R"( "u": [1, 0, 0], "v": [0, 0, 1], "radius": 1, "direction": [0, -1, 0]}]})"},
         "test.json:3:7: an area light is a rectangle (u, v) or a disc (radius, direction), not "
         "both (lights[0].u)"},
        {"AreaLightWithoutAShape",
         {kCamera, R"( "objects": [], "lights": [{"type": "area", "position": [0, 5, 0]}]})"},
         R"(test.json:2:28: missing required key "u" (lights[0]))"},
        {"AreaLightHasNoAttenuation",
         {kCamera, R"( "objects": [], "lights": [{"type": "area", "position": [0, 5, 0],)",
          R"( "radius": 1, "direction": [0, -1, 0], "attenuation": "inverse-square"}]})"},
         R"(test.json:3:40: unknown key "attenuation" (lights[0].attenuation))"},
        {"AreaLightTinyEdges", // u x v underflows a float: no area
         {kCamera, R"( "objects": [], "lights": [{"type": "area", "position": [0, 5, 0],)",
          R"( "u": [1e-12, 0, 0], "v": [0, 0, 1e-30]}]})"},
         "test.json:3:7: the rectangle has no area: u x v is zero (u and v are parallel or zero) "
         "(lights[0].u)"},
        {"SpotAngleMissing",
         {kCamera, R"( "objects": [], "lights": [{"type": "spot", "position": [0, 5, 0],)",
          R"(   "direction": [0, -1, 0]}]})"},
         R"(test.json:2:28: missing required key "angle" (lights[0]))"},
        {"SpotPenumbraWiderThanAngle",
         {kCamera, R"( "objects": [], "lights": [{"type": "spot", "position": [0, 5, 0],)",
          R"( "direction": [0, -1, 0], "angle": 20, "penumbra": 30}]})"},
         R"(test.json:3:52: value 30 is out of range [0, 20] (lights[0].penumbra))"},
        {"AttenuationAllZeros",
         {kCamera, R"( "objects": [], "lights": [{"type": "point", "position": [0, 5, 0],)",
          R"( "attenuation": [0, 0, 0]}]})"},
         "test.json:3:17: attenuation coefficients must not all be zero "
         "(lights[0].attenuation)"},
        {"AttenuationUnderflowsAFloat", // 1e-300 is greater than 0, but no float is
         {kCamera, R"( "objects": [], "lights": [{"type": "point", "position": [0, 5, 0],)",
          R"( "attenuation": [1e-300, 0, 0]}]})"},
         "test.json:3:17: attenuation coefficients must not all be zero (as floats: one below "
         "about 1.4e-45, such as 1e-300, is 0) (lights[0].attenuation)"},
        // The range said is the one taken: 0 is refused.
        {"SpotAngleBeyond90",
         {kCamera, R"( "objects": [], "lights": [{"type": "spot", "position": [0, 5, 0],)",
          R"( "direction": [0, -1, 0], "angle": 90.0001}]})"},
         R"(test.json:3:36: value 90.0001 is out of range (0, 90] (lights[0].angle))"},
        {"SpotAngleZero",
         {kCamera, R"( "objects": [], "lights": [{"type": "spot", "position": [0, 5, 0],)",
          R"( "direction": [0, -1, 0], "angle": 0}]})"},
         R"(test.json:3:36: value 0 is out of range (0, 90] (lights[0].angle))"},
        {"AttenuationUnknownName",
         {kCamera, R"( "objects": [], "lights": [{"type": "point", "position": [0, 5, 0],)",
          R"( "attenuation": "inverse-cube"}]})"},
         "test.json:3:17: unknown value \"inverse-cube\"; expected one of inverse-square "
         "(lights[0].attenuation)"},
        {"FractionForAnInteger",
         {kCamera, R"( "objects": [{"sphere": {"segments": 1.5}}]})"},
         R"(test.json:2:38: expected an integer, found 1.5 (objects[0].sphere.segments))"},
        {"NumberTooLargeForADouble",
         {kCameraOpen, R"( "fov": 1e400}, "objects": []})"},
         "test.json:2:9: number 1e400 is out of range (camera.fov)"},
        {"NumberTooLargeForADoubleAfterNestedValues",
         {kCamera, R"( "objects": [{"cube": {}, "rotate": [1, [2], {"a": [3]}]},)",
          R"( {"sphere": {}, "translate": [0, 0, -1e400]}]})"},
         "test.json:3:37: number -1e400 is out of range (objects[1].translate[2])"},
    };
}

class BadSceneTest : public testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, IsRejectedWithFileLineColumnAndPath) {
    std::string text;
    for (const std::string& line : GetParam().lines)
        text += (text.empty() ? "" : "\n") + line;
    try {
        test::sceneFromJson(text);
        FAIL() << "loaded without an error:\n" << text;
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), GetParam().expected) << text;
    }
}

INSTANTIATE_TEST_SUITE_P(SceneLoader, BadSceneTest, testing::ValuesIn(badScenes()),
                         [](const testing::TestParamInfo<BadScene>& row) {
                             return std::string(row.param.name);
                         });

} // namespace
} // namespace illum
