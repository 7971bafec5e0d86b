// The shader's seam: a hit is shaded from its ray's origin, so the same call shades a camera
// sample and a ray from anywhere else; light evaluation is the one incidence().
#include <gtest/gtest.h>

#include "shade/surface_shader.h"
#include "test_util.h"

namespace illum {
namespace {

// A unit square at y = 0 facing up (two triangles), lit by a point light straight above its
// centre, seen by a camera off to one side.
SceneFile litSquare(const std::string& shading) {
    return test::sceneFileFromJson(R"({
      "camera": {"eye": [3, 1, 0], "target": [0, 0, 0]},
      "render": {"shading": ")" + shading +
                                   R"("},
      "materials": {"m": {"color": [0.5, 0.5, 0.5], "ka": 0, "kd": 1, "ks": 1, "shininess": 4}},
      "lights": [{"type": "point", "position": [0, 2, 0]}],
      "objects": [{"plane": {"size": 1}, "material": "m"}]
    })");
}

// A hit at the square's centre (the first triangle, its corners' barycentrics chosen so the
// point is the centre) seen from `viewer`.
SurfaceHit hitAtCentreFrom(const Scene& scene, Point3 viewer) {
    const Mesh& m = scene.meshes[0];
    const auto& t = m.triangles[0];
    // The centre of the square lies on the diagonal both triangles share: halfway along it.
    glm::vec3 bary(0);
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (glm::length(0.5f * (m.positions[t[i]] + m.positions[t[j]])) < 1e-6f) {
                bary[i] = bary[j] = 0.5f;
            }
    EXPECT_FLOAT_EQ(bary[0] + bary[1] + bary[2], 1);
    return {0, 0, bary, true, {viewer, Point3(0) - viewer}};
}

// A 2 x 2 checker on a plane seen straight down, lit by ambient light alone (ka = 1, kd = 0),
// so each pixel is Od, the texel under it: the first colour at the bottom-left (u, v < 1/2),
// where the plane's -x and +z lie. Every visibility algorithm and every shading mode (flat and
// Gouraud modulate the lit colour by the texel) shows the same squares.
TEST(SurfaceShader, AColourMapDrivesOdInEveryAlgorithmAndShadingMode) {
    for (const auto& [hsr, algorithm] : kHsrNames)
        for (const auto& [shading, mode] : kShadingNames) {
            SCOPED_TRACE(hsr + " " + shading);
            const SceneFile file = test::sceneFileFromJson(R"({
              "image": {"width": 32, "height": 32},
              "camera": {"eye": [0, 10, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 10},
              "render": {"hsr": ")" + hsr + R"(", "shading": ")" +
                                                           shading +
                                                           R"("},
              "textures": {"checks": {"checker": {"colors": [[1, 0, 0], [0, 0, 1]], "squares": 2},
                                      "filter": "nearest"}},
              "materials": {"m": {"color_map": "checks", "ka": 1, "kd": 0}},
              "lights": [{"type": "ambient"}],
              "objects": [{"plane": {"size": 2}, "material": "m"}]
            })");
            const Image image = test::renderScene(file);
            const Colour red(1, 0, 0), blue(0, 0, 1);
            EXPECT_EQ(image.at(8, 8), blue);   // top-left: -x, -z
            EXPECT_EQ(image.at(24, 8), red);   // top-right: +x, -z
            EXPECT_EQ(image.at(8, 24), red);   // bottom-left: -x, +z
            EXPECT_EQ(image.at(24, 24), blue); // bottom-right
        }
}

TEST(SurfaceShader, ShadesFromTheRaysOriginNotTheEye) {
    const SceneFile file = litSquare("phong");
    const SurfaceShader shader(file.scene, file.options, nullptr);
    // Diffuse: kd Od Ip N.L = 0.5 at the centre, whoever looks. Specular: the light is straight
    // above, so R = N = +y; seen from straight above R.V = 1 and ks (R.V)^n = 1; from the eye at
    // (3, 1, 0), R.V = 1/sqrt(10) and (R.V)^4 = 1/100.
    EXPECT_NEAR(shader.shade(hitAtCentreFrom(file.scene, {0, 5, 0})).g, 0.5f + 1, 1e-5f);
    EXPECT_NEAR(shader.shade(hitAtCentreFrom(file.scene, file.scene.camera.eye)).g, 0.5f + 0.01f,
                1e-5f);
}

TEST(SurfaceShader, FlatAndGouraudLitFromWhereverTheRayStarts) {
    // Off the eye the colours made up front for the eye do not apply; they are lit as asked and
    // agree with illuminate() at the corners (Gouraud) or the centroid (flat) from that viewer.
    for (const char* shading : {"flat", "gouraud"}) {
        const SceneFile file = litSquare(shading);
        const Scene& scene = file.scene;
        const SurfaceShader shader(scene, file.options, nullptr);
        const Point3 viewer(0.1f, 3, 0.2f);
        const SurfaceHit hit = hitAtCentreFrom(scene, viewer);
        const Mesh& m = scene.meshes[0];
        const auto& t = m.triangles[0];
        const Material& material = scene.materials[m.material];
        Colour expected(0);
        if (std::string(shading) == "flat") {
            Point3 centroid = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0f;
            expected = illuminate({centroid, {0, 1, 0}, true}, material, SpecularModel::Phong,
                                  scene.lights, viewer);
        } else {
            for (int i = 0; i < 3; ++i)
                expected +=
                    hit.bary[i] * illuminate({m.positions[t[i]], m.normals[t[i]], true}, material,
                                             SpecularModel::Phong, scene.lights, viewer);
        }
        test::expectNear(shader.shade(hit), expected);
        // The highlight is seen from above, not from the eye: the two differ.
        EXPECT_GT(
            glm::length(shader.shade(hit) - shader.shade(hitAtCentreFrom(scene, scene.camera.eye))),
            0.01f)
            << shading;
    }
}

TEST(Lighting, IncidenceIsDirectionDistanceAndFalloff) {
    Light directional;
    directional.type = LightType::Directional;
    directional.direction = glm::normalize(Vector3(1, -1, 0));
    const auto d = incidence(directional, {5, 5, 5});
    ASSERT_TRUE(d);
    test::expectNear(d->toLight, -directional.direction);
    EXPECT_TRUE(std::isinf(d->distance));
    EXPECT_EQ(d->falloff, 1);

    Light point; // 1 / (1 + 0.5 d) at d = 4: 1/3
    point.position = {0, 4, 0};
    point.attenuation = {Attenuation::Kind::Polynomial, {1, 0.5f, 0}};
    const auto p = incidence(point, {0, 0, 0});
    ASSERT_TRUE(p);
    test::expectNear(p->toLight, {0, 1, 0});
    EXPECT_FLOAT_EQ(p->distance, 4);
    EXPECT_NEAR(p->falloff, 1.0f / 3, 1e-6f);
    EXPECT_FALSE(incidence(point, point.position)); // no direction at the light itself

    Light spot = point; // pointing straight down, 60-degree cut-off, cos^2 falloff
    spot.type = LightType::Spot;
    spot.direction = {0, -1, 0};
    spot.angle = 60;
    spot.exponent = 2;
    // From (3, 0, 0) the light is at 4 up and 3 across: d = 5, cos(alpha) = 4/5.
    const auto s = incidence(spot, {3, 0, 0});
    ASSERT_TRUE(s);
    EXPECT_FLOAT_EQ(s->distance, 5);
    EXPECT_NEAR(s->falloff, 1 / (1 + 0.5f * 5) * 0.64f, 1e-6f);

    Light ambient;
    ambient.type = LightType::Ambient;
    EXPECT_FALSE(incidence(ambient, {0, 0, 0}));
}

// A surface that lets light through or mirrors it is seen from both sides, and lit on the side it
// is seen from: the square seen from below, lit from below, is the square seen from above, lit
// from above, in every shading mode (a lampshade's inside, glass seen from within). A plain
// material's back face stays one-sided: ke + ka Ia Od only.
TEST(SurfaceShader, BackFacesOfThinSurfacesAreLitLikeFrontFaces) {
    auto square = [](const std::string& shading, const std::string& material) {
        return test::sceneFileFromJson(R"({
          "camera": {"eye": [3, 1, 0], "target": [0, 0, 0]},
          "render": {"shading": ")" + shading +
                                       R"("},
          "materials": {"m": )" + material +
                                       R"(},
          "lights": [{"type": "ambient", "color": [0.1, 0.1, 0.1]},
                     {"type": "point", "position": [0.2, 2, 0.1]},
                     {"type": "point", "position": [0.2, -2, 0.1], "color": [0.3, 0.3, 0.3]}],
          "objects": [{"plane": {"size": 1}, "material": "m"}]
        })");
    };
    const std::string shade = R"({"color": [0.9, 0.8, 0.6], "ka": 0.5, "kd": 0.7, "ks": 0.4,
                                  "shininess": 8, "translucency": 0.4})";
    for (const char* shading : {"flat", "gouraud", "phong"}) {
        SCOPED_TRACE(shading);
        // Above: lit by the bright light, the dim one behind. Below: the scene turned upside
        // down, the bright light below and the dim one above, seen from below.
        const SceneFile file = square(shading, shade);
        const SurfaceShader shader(file.scene, file.options, nullptr);
        SurfaceHit above = hitAtCentreFrom(file.scene, {1, 1.5f, 0.5f});
        const Colour fromAbove = shader.shade(above);
        Scene flipped = file.scene;
        for (Light& light : flipped.lights)
            light.position.y = -light.position.y;
        const SurfaceShader flippedShader(flipped, file.options, nullptr);
        SurfaceHit below = hitAtCentreFrom(flipped, {1, -1.5f, 0.5f});
        below.frontFacing = false;
        test::expectNear(flippedShader.shade(below), fromAbove);
        EXPECT_GT(fromAbove.r, 0.5f); // lit, not only ambient (0.5 * 0.1 * 0.9)
        // A plain material's back face: its ambient term alone.
        const SceneFile plain = square(shading, R"({"color": [0.9, 0.8, 0.6], "ka": 0.5})");
        const SurfaceShader plainShader(plain.scene, plain.options, nullptr);
        test::expectNear(plainShader.shade(below), 0.5f * 0.1f * Colour(0.9f, 0.8f, 0.6f));
    }
}

// A two_sided material (a glTF's doubleSided) is lit from behind as from the front, under every
// visibility algorithm and shading mode: the square seen from below, lit from below, is the
// square seen from above, lit from above, mirrored left to right (the camera's right turns).
TEST(SurfaceShader, ATwoSidedBackFaceIsLitLikeItsFrontInEveryAlgorithm) {
    auto square = [](const std::string& hsr, const std::string& shading, float side) {
        const std::string y = std::to_string(side);
        return test::sceneFileFromJson(R"({
          "image": {"width": 8, "height": 8},
          "camera": {"eye": [0, )" + std::to_string(10 * side) +
                                       R"(, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 5},
          "render": {"hsr": ")" + hsr + R"(", "shading": ")" +
                                       shading + R"("},
          "materials": {"m": {"color": [0.9, 0.8, 0.6], "ka": 0.5, "kd": 0.7, "ks": 0.4,
                              "shininess": 8, "two_sided": true}},
          "lights": [{"type": "ambient", "color": [0.1, 0.1, 0.1]},
                     {"type": "point", "position": [0.2, )" +
                                       y + R"(, 0.1]}],
          "objects": [{"plane": {"size": 1}, "material": "m"}]
        })");
    };
    for (const auto& [hsr, algorithm] : kHsrNames)
        for (const auto& [shading, mode] : kShadingNames) {
            SCOPED_TRACE(hsr + " " + shading);
            const Image above = test::renderScene(square(hsr, shading, 1));
            const Image below = test::renderScene(square(hsr, shading, -1));
            EXPECT_GT(above.at(2, 3).r, 0.2f); // lit, not only ambient (0.5 * 0.1 * 0.9)
            // Pixels 3 and 4 of row 3 lie on the square's diagonal, where either view may take
            // either triangle (a flat one's colour is its centroid's).
            for (int x : {0, 1, 2, 5, 6, 7})
                test::expectNear(below.at(7 - x, 3), above.at(x, 3));
        }
}

} // namespace
} // namespace illum
