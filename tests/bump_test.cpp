// Bumpiness: Blinn's bump mapping tilts a plane under a height ramp h = a u by exactly
// atan(a du/dx); a normal map tilts it toward dP/du and dP/dv, the same way on a mirrored copy
// (handedness kept); maps that tilt nothing leave the image byte-identical; flat and Gouraud
// shading warn that they cannot show a bump; MTL bump, map_bump (-bm) and norm fill the slots.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "scene/obj_loader.h"
#include "shade/bump.h"
#include "test_util.h"

namespace illum {
namespace {

using test::renderScene;
using test::sceneFileFromJson;

// A white Lambertian floor, 4 across (x from -2 to 2, so u = x / 4 + 1/2 and du/dx = 1/4), seen
// straight down, lit by one directional light toward `direction`; `material` adds keys.
SceneFile floorUnder(const std::string& direction, const std::string& material,
                     const std::string& transform = "") {
    return sceneFileFromJson(
        R"({"image": {"width": 64, "height": 64},
      "camera": {"eye": [0, 6, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 30},
      "render": {"shading": "phong"},
      "textures": {"flat": {"checker": {"colors": [[0.5, 0.5, 1], [0.5, 0.5, 1]]}},
                   "level": {"checker": {"colors": [[0.25, 0.25, 0.25], [0.25, 0.25, 0.25]]}},
                   "tilted": {"checker": {"colors": [[0.5, 0.8, 0.9], [0.5, 0.8, 0.9]]}}},
      "materials": {"floor": {"color": [1, 1, 1], "ka": 0, "kd": 1)" +
        material + R"(}},
      "lights": [{"type": "directional", "direction": )" +
        direction + R"(}],
      "objects": [{"plane": {"size": 4}, "material": "floor")" +
        transform + "}]}");
}

// A ramp h = u over 64 texels: texel x holds (x + 1/2) / 64, so bilinear filtering gives h = u
// exactly away from the edges, and clamping keeps the edges from wrapping.
std::shared_ptr<const Texture> ramp() {
    std::vector<glm::vec4> texels;
    for (int x = 0; x < 64; ++x)
        texels.emplace_back(glm::vec4(glm::vec3((float(x) + 0.5f) / 64), 1));
    return std::make_shared<const Texture>(64, 1, std::move(texels), 1, "ramp");
}

// The floor's colour at the middle pixels (u from 0.375 to 0.625: away from the ramp's ends).
std::vector<float> middle(const Image& image) {
    std::vector<float> values;
    for (int y = 24; y < 40; ++y)
        for (int x = 24; x < 40; ++x)
            values.push_back(image.at(x, y).g);
    return values;
}

TEST(Bump, AHeightRampTiltsTheNormalByAtanOfItsSlope) {
    // h = a u with a = bump_scale = 2: the surface rises by a du/dx = 0.5 per unit of x, so the
    // normal tilts toward -x by phi = atan(0.5): N' = (-sin phi, cos phi, 0) = (-1, 2, 0) / sqrt 5.
    // On the plane's mirror image in x, u runs toward -x and the normal tilts toward +x: the
    // frame's handedness turns the tilt round.
    const float tilted = 2 / std::sqrt(5.0f);
    for (const auto& [direction, lit, mirrored] : {std::tuple{"[0, -1, 0]", tilted, tilted},
                                                   {"[-1, -2, 0]", 3.0f / 5, 1.0f},
                                                   {"[1, -2, 0]", 1.0f, 3.0f / 5}}) {
        for (const bool mirror : {false, true}) {
            SCOPED_TRACE(std::string(direction) + (mirror ? " mirrored" : ""));
            SceneFile file = floorUnder(direction, "", mirror ? R"(, "scale": [-1, 1, 1])" : "");
            MaterialMaps& maps = file.scene.materials.back().maps;
            maps.bump.texture = ramp();
            maps.bump.sampling = {TextureFilter::Bilinear, TextureWrap::Clamp};
            maps.bumpScale = 2;
            for (float value : middle(renderScene(file)))
                EXPECT_NEAR(value, mirror ? mirrored : lit, 2e-6f);
        }
    }
}

TEST(Bump, TheTiltIsExactOnTheNormalItself) {
    const Scene scene = floorUnder("[0, -1, 0]", "").scene;
    const Mesh& plane = scene.meshes.at(0);
    const std::vector<SurfaceDerivatives> d = vertexDerivatives(plane);
    test::expectNear(d[0].dpdu, {4, 0, 0});  // x = (u - 1/2) 4
    test::expectNear(d[0].dpdv, {0, 0, -4}); // z = (1/2 - v) 4
    MaterialMaps maps;
    maps.bump.texture = ramp();
    maps.bump.sampling = {TextureFilter::Bilinear, TextureWrap::Clamp};
    for (float a : {0.5f, 2.0f, 8.0f, -3.0f}) {
        maps.bumpScale = a;
        const Normal3 n = glm::normalize(bumpedNormal(maps, {0, 1, 0}, d[0], {0.4f, 0.6f}, {}));
        EXPECT_NEAR(std::atan2(-n.x, n.y), std::atan(a / 4), 1e-6f) << a;
        EXPECT_NEAR(n.z, 0, 1e-7f);
    }
}

TEST(Bump, MapsThatTiltNothingLeaveTheImageByteIdentical) {
    const std::string light = "[-0.3, -1, -0.5]";
    for (const std::string& object :
         {std::string(R"(, "rotate": [20, 30, 0])"), std::string(R"(, "scale": [-1, 1, 1])")}) {
        const Image plain = renderScene(floorUnder(light, R"(, "ks": 0.5)", object));
        EXPECT_GT(plain.at(32, 32).g, 0.1f);
        for (const char* map :
             {R"(, "normal_map": "flat")", R"(, "bump_map": "level", "bump_scale": 5)",
              R"(, "normal_map": "flat", "bump_map": "level")"}) {
            SCOPED_TRACE(std::string(map) + object);
            EXPECT_TRUE(renderScene(floorUnder(light, R"(, "ks": 0.5)" + std::string(map), object))
                            .pixels == plain.pixels);
        }
    }
    // A sphere, its frames from its longitude and latitude, under every algorithm.
    auto sphere = [](const std::string& map, Hsr hsr) {
        SceneFile file = sceneFileFromJson(
            R"({"image": {"width": 48, "height": 48}, "camera": {"eye": [0, 1, 4], "target": [0, 0, 0]},
                "textures": {"flat": {"checker": {"colors": [[0.5, 0.5, 1], [0.5, 0.5, 1]]}}},
                "materials": {"m": {"ks": 0.5)" +
            map + R"(}}, "lights": [{"type": "point", "position": [2, 3, 4]}],
                "objects": [{"sphere": {"segments": 24}, "material": "m"}]})");
        file.options.hsr = hsr;
        return renderScene(file);
    };
    for (const auto& [name, hsr] : kHsrNames)
        EXPECT_TRUE(sphere(R"(, "normal_map": "flat")", hsr).pixels == sphere("", hsr).pixels)
            << name;
}

TEST(Bump, ANormalMapTiltsTowardTheTangentsWithHandednessKept) {
    // The texel (0.5, 0.8, 0.9) is n = (0, 0.6, 0.8): tilted from N toward B, the direction of
    // dP/dv, which is -z on the plane and on its mirror image in x alike (there dP/du turns to -x
    // and the frame's handedness with it). Lit from -z: N'.L = (0.6 + 0.8 * 2) / sqrt 5.
    const float lit = (0.6f + 1.6f) / std::sqrt(5.0f);
    for (const std::string& object : {std::string(), std::string(R"(, "scale": [-1, 1, 1])")}) {
        SCOPED_TRACE(object);
        const Image image = renderScene(
            floorUnder("[0, -2, 1]", R"(, "normal_map": "tilted")", object)); // toward -z, down
        for (float value : middle(image))
            EXPECT_NEAR(value, lit, 1e-5f);
    }
}

// A normal map is drawn in its own coordinates' frame: placed turned a quarter (u' = -v, v' = u:
// dP/du' = -dP/dv), its tilt toward +u' leans toward -dP/dv; mirrored in u (dP/du' = -dP/du,
// the frame's handedness turned), toward -dP/du. The texel (0.8, 0.5, 0.9) is n = (0.6, 0, 0.8).
TEST(Bump, ANormalMapTiltsInTheFrameOfItsPlacement) {
    MaterialMaps maps;
    maps.normal.texture = std::make_shared<const Texture>(
        1, 1, std::vector<glm::vec4>{{0.8f, 0.5f, 0.9f, 1}}, 3, "tilted");
    const SurfaceDerivatives d{{1, 0, 0}, {0, 1, 0}};
    auto tilted = [&] {
        return glm::normalize(bumpedNormal(maps, {0, 0, 1}, d, {0.3f, 0.6f}, {}));
    };
    test::expectNear(tilted(), Normal3(0.6f, 0, 0.8f), 1e-5f);
    maps.normal.rotation = glm::half_pi<float>();
    test::expectNear(tilted(), Normal3(0, -0.6f, 0.8f), 1e-5f);
    maps.normal.rotation = 0;
    maps.normal.scale = {-1, 1};
    test::expectNear(tilted(), Normal3(-0.6f, 0, 0.8f), 1e-5f);
}

TEST(Bump, FlatAndGouraudShadingWarnThatTheyCannotShowABump) {
    for (const auto& [shading, mode] : kShadingNames) {
        SceneFile file = floorUnder("[0, -1, 0]", R"(, "normal_map": "tilted")");
        file.options.shading = mode;
        Stats stats;
        render(file.scene, file.options, stats);
        const bool warned =
            std::any_of(stats.warnings.begin(), stats.warnings.end(), [](const std::string& w) {
                return w.find("cannot show a bump") != std::string::npos;
            });
        EXPECT_EQ(warned, mode != Shading::Phong) << shading;
    }
}

TEST(Bump, MtlBumpMapBumpAndNormFillTheirSlots) {
    test::TempDir dir;
    dir.write("h.png", test::rgbPng(2, 2, {0, 0, 0, 255, 255, 255, 0, 0, 0, 255, 255, 255}));
    dir.write("m.mtl", "newmtl a\nbump -bm 0.25 h.png\nnorm h.png\n"
                       "newmtl b\nmap_bump h.png\n");
    const std::string obj =
        dir.write("m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                           "usemtl a\nf 1/1 2/2 3/3\nusemtl b\nf 1/1 2/2 3/3\n");
    const ObjModel model = loadObj(obj);
    ASSERT_EQ(model.materials.size(), 2u);
    const MaterialMaps& a = model.materials[0].maps;
    const MaterialMaps& b = model.materials[1].maps;
    ASSERT_TRUE(a.bump && a.normal && b.bump);
    EXPECT_FALSE(b.normal);
    EXPECT_EQ(a.bumpScale, 0.25f);
    EXPECT_EQ(b.bumpScale, 1.0f);
    EXPECT_EQ(a.bump.texture, a.normal.texture);                // both data, decoded once
    EXPECT_EQ(a.bump.texture->level(0).at(1, 0), glm::vec4(1)); // as stored, not sRGB-decoded
    EXPECT_TRUE(model.warnings.empty());
}

// glTF's normalTexture (3.9.3): +x along u, +y up the image, its x and y times `scale`. A square
// facing +z, the image's top row at its top; one texel (128, 204, 230) at scale 2; lit from up
// and in front, (0, 1, 1) / sqrt 2.
TEST(Bump, AGltfNormalTextureTiltsUpTheImage) {
    test::TempDir dir;
    dir.write("n.png", test::rgbPng(1, 1, {128, 204, 230}));
    dir.write("square.gltf",
              test::gltfSquare(R"({"normalTexture": {"index": 0, "scale": 2}})", "n.png"));
    SceneFile file = sceneFileFromJson(
        R"({"image": {"width": 32, "height": 32}, "render": {"shading": "phong"},
            "camera": {"eye": [0, 0, 4], "target": [0, 0, 0], "fov": 20},
            "lights": [{"type": "directional", "direction": [0, -1, -1]}],
            "objects": [{"mesh": "square.gltf"}]})",
        dir.path().string());
    Material& m = file.scene.materials.at(std::size_t(file.scene.meshes.at(0).material));
    ASSERT_TRUE(m.maps.normal);
    EXPECT_EQ(m.maps.normalScale, 2.0f);
    // Lambert alone, white, so the picture is N'.L; n = (2 t - 1) (2, 2, 1) in the frame
    // (x, y, z).
    m.colour = m.kd = Colour(1);
    m.ka = m.ks = m.ke = Colour(0);
    const glm::vec3 t = glm::vec3(128, 204, 230) / 255.0f;
    const glm::vec3 n = glm::normalize((2.0f * t - 1.0f) * glm::vec3(2, 2, 1));
    const float expected = glm::dot(n, glm::normalize(glm::vec3(0, 1, 1)));
    const Image image = renderScene(file);
    for (int y = 12; y < 20; ++y)
        for (int x = 12; x < 20; ++x)
            EXPECT_NEAR(image.at(x, y).g, expected, 1e-5f);
}

} // namespace
} // namespace illum
