// Shadows against the exact answer: a sphere over a plane, lit by a directional and by a point
// light; each plane pixel is in shadow exactly when the ray from it to the light meets the
// sphere. Both methods, shadow maps and shadow rays, must agree with that away from the edge,
// show no acne where the surface is lit, and agree with each other better as maps get finer.
#include <gtest/gtest.h>

#include "image/compare.h"
#include "test_util.h"

namespace illum {
namespace {

using test::renderScene;
using test::sceneFileFromJson;

constexpr float kEdgePixels = 1.5f; // pixels this near the exact shadow edge may go either way

const Point3 kCentre(0, 1.2f, 0);
constexpr float kRadius = 0.6f;

SceneFile sphereOverPlane(const std::string& light, const std::string& shadows) {
    return sceneFileFromJson(R"({
      "image": {"width": 200, "height": 200},
      "camera": {"eye": [0, 8, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 45},
      "render": {"shadows": ")" +
                             shadows + R"("},
      "materials": {"white": {"color": [1, 1, 1], "ka": 0, "kd": 1}},
      "lights": [)" + light + R"(],
      "objects": [{"sphere": {"radius": 0.6, "segments": 128}, "material": "white", "translate": [0, 1.2, 0]},
                  {"plane": {"size": 8}, "material": "white"}]
    })");
}

struct PixelRay {
    Point3 origin;
    Vector3 direction;
};

// The camera looks straight down; pixel (x, y) sees the plane at this point.
PixelRay cameraRay(const SceneFile& file, int x, int y) {
    float half = std::tan(glm::radians(file.scene.camera.fov / 2));
    float nx = (2 * (x + 0.5f) / file.options.width - 1) * half;
    float ny = (1 - 2 * (y + 0.5f) / file.options.height) * half;
    // Right is +x, up on screen is -z (camera up), forward is -y.
    return {file.scene.camera.eye, glm::normalize(Vector3(nx, -1, -ny))};
}

std::optional<float> hitSphere(Point3 origin, Vector3 direction) {
    Vector3 oc = origin - kCentre;
    float b = glm::dot(oc, direction), c = glm::dot(oc, oc) - kRadius * kRadius, disc = b * b - c;
    if (disc < 0)
        return std::nullopt;
    float t = -b - std::sqrt(disc);
    return t > 0 ? std::optional(t) : std::nullopt;
}

struct Tally {
    int wrong = 0, shadowed = 0, lit = 0, sphereAcne = 0;
};

// Compares each pixel with the exact answer; `toLight(q)` gives the unit direction and distance.
template <class ToLight> Tally check(const SceneFile& scene, const Image& image, ToLight toLight) {
    Tally tally;
    const float pixel = 2 * 8 * std::tan(glm::radians(22.5f)) / 200; // on the plane
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            PixelRay ray = cameraRay(scene, x, y);
            float value = image.at(x, y).g;
            if (auto t = hitSphere(ray.origin, ray.direction)) {
                Point3 p = ray.origin + *t * ray.direction;
                Normal3 n = glm::normalize(p - kCentre);
                auto [l, distance] = toLight(p);
                float cosine = glm::dot(n, l);
                // Lit side away from the terminator: full Lambert, no self-shadowing. (Within
                // cos < 0.2 of it, a 3x3 filter kernel reaches texels where the sphere curves
                // toward the light and darkens the shade by about 12%: penumbra, not acne.)
                if (cosine > 0.2f)
                    tally.sphereAcne += value < 0.9f * cosine;
                continue;
            }
            Point3 q = ray.origin + (ray.origin.y / -ray.direction.y) * ray.direction;
            auto [l, distance] = toLight(q);
            float along = glm::dot(kCentre - q, l);
            float miss =
                glm::length(glm::cross(kCentre - q, l)); // distance of the light ray to the centre
            bool inShadow = along > 0 && along < distance && miss < kRadius;
            if (std::abs(miss - kRadius) < kEdgePixels * pixel)
                continue;
            float litValue = l.y; // N = +y, Lambert, attenuation 1
            bool seenLit = value > 0.5f * litValue;
            tally.wrong += seenLit == inShadow;
            (inShadow ? tally.shadowed : tally.lit)++;
        }
    }
    return tally;
}

// A light at a position: the plane is in shadow where the segment to the light meets the sphere.
Tally checkPositionalLight(const std::string& lightJson, Point3 light, const char* method) {
    SceneFile scene = sphereOverPlane(lightJson, method);
    return check(scene, renderScene(scene), [&](Point3 q) {
        return std::pair{glm::normalize(light - q), glm::length(light - q)};
    });
}

void expectExact(const Tally& t) {
    EXPECT_EQ(t.wrong, 0);
    EXPECT_EQ(t.sphereAcne, 0);
    EXPECT_GT(t.shadowed, 1000); // the test sees a real shadow
    EXPECT_GT(t.lit, 10000);
}

class ShadowMethod : public ::testing::TestWithParam<const char*> {};

TEST_P(ShadowMethod, DirectionalShadowIsTheSpheresExactProjection) {
    const Vector3 l = glm::normalize(Vector3(0.8f, 1, 0.5f));
    SceneFile scene =
        sphereOverPlane(R"({"type": "directional", "direction": [-0.8, -1, -0.5]})", GetParam());
    expectExact(check(scene, renderScene(scene), [&](Point3) { return std::pair{l, 1e30f}; }));
}

TEST_P(ShadowMethod, PointLightShadowIsTheSpheresExactProjection) {
    // Lambert under a point light varies over the plane; the classification at half the lit
    // value still separates lit from shadowed, since shadowed pixels are exactly 0.
    expectExact(checkPositionalLight(R"({"type": "point", "position": [0.4, 3.0, 0.3]})",
                                     {0.4f, 3.0f, 0.3f}, GetParam()));
}

TEST_P(ShadowMethod, SpotLightShadowIsTheSpheresExactProjection) {
    expectExact(checkPositionalLight(R"({"type": "spot", "position": [0.4, 3.0, 0.3],
                                         "direction": [-0.4, -3, -0.3], "angle": 70})",
                                     {0.4f, 3.0f, 0.3f}, GetParam()));
}

INSTANTIATE_TEST_SUITE_P(Shadows, ShadowMethod, ::testing::Values("map", "ray"));

TEST(ShadowMaps, AgreeWithShadowRaysBetterAsTheyGetFiner) {
    auto scene = [](int resolution) {
        std::string r = std::to_string(resolution);
        return sceneFileFromJson(R"({
          "image": {"width": 160, "height": 120},
          "camera": {"eye": [2, 3, 4], "target": [0, 0.4, 0]},
          "materials": {"m": {"color": [0.8, 0.8, 0.8], "ka": 0.1}},
          "lights": [{"type": "ambient"},
                     {"type": "spot", "position": [1, 4, 1], "direction": [-0.2, -1, -0.2], "angle": 40,
                      "shadow": {"resolution": )" +
                                 r + R"(, "filter": 1}},
                     {"type": "directional", "direction": [1, -1, 0.5], "color": [0.5, 0.5, 0.5],
                      "shadow": {"resolution": )" +
                                 r + R"(, "filter": 1}}],
          "objects": [{"sphere": {"segments": 48}, "material": "m", "scale": 0.5, "translate": [0, 0.8, 0]},
                      {"cube": {"size": 0.6}, "material": "m", "translate": [0.8, 0.3, -0.5], "rotate": [0, 25, 0]},
                      {"plane": {"size": 6}, "material": "m"}]
        })");
    };
    std::vector<long> differing;
    for (int resolution : {128, 512, 2048}) {
        const SceneFile s = scene(resolution);
        RenderOptions map = s.options, ray = s.options;
        map.shadows = illum::Shadows::Map;
        ray.shadows = illum::Shadows::Ray;
        differing.push_back(
            compareImages(renderScene(s.scene, map), renderScene(s.scene, ray), 0.05f)
                .differingPixels);
    }
    // Measured: 217, 49 and 11 of the 19200 pixels differ at 128, 512 and 2048 texels.
    EXPECT_GT(differing[0], differing[1]);
    EXPECT_GT(differing[1], differing[2]);
    EXPECT_LT(differing[2], 160 * 120 / 100) << "at 2048 texels fewer than 1% of pixels differ";
}

} // namespace
} // namespace illum
