// Area lights against closed forms: the diffuse term under a rectangle light is Lambert's
// irradiance from a polygonal luminaire (the edge-angle formula), under a disc the on-axis
// closed form; the penumbra a sphere casts on a plane lies where the tangent lines between the
// light's rim and the sphere (similar triangles) put it; the sample mean is the same on any
// thread count.
#include <gtest/gtest.h>

#include <glm/gtc/constants.hpp>

#include "image/compare.h"
#include "shade/lighting.h"
#include "test_util.h"

namespace illum {
namespace {

using test::renderScene;
using test::sceneFileFromJson;

// A white Lambertian surface (kd = 1, Od = 1, nothing else), so that illuminate() gives the
// irradiance E times the light's radiance L.
Material lambertian() {
    Material m;
    m.colour = Colour(1);
    m.ka = Colour(0);
    m.kd = Colour(1);
    m.ks = Colour(0);
    return m;
}

// Lambert 1760 for a polygon (Baum, Rushmeier & Winget 1989; Arvo 1995): the irradiance at x
// with unit normal n from a polygon of radiance L wholly above x's horizon is
//     E = (L / 2) sum over edges i of Theta_i (Gamma_i . n),
// Theta_i the angle the edge (p_i, p_i+1) subtends at x, Gamma_i the unit normal of the plane
// through x and the edge.
double polygonIrradiance(const std::vector<glm::dvec3>& corners, glm::dvec3 x, glm::dvec3 n) {
    double sum = 0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::dvec3 a = glm::normalize(corners[i] - x);
        const glm::dvec3 b = glm::normalize(corners[(i + 1) % corners.size()] - x);
        const double theta = std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0));
        sum += theta * glm::dot(glm::normalize(glm::cross(a, b)), n);
    }
    return std::abs(sum) / 2;
}

Light rectangle(Point3 centre, Vector3 u, Vector3 v, int samples) {
    Light light;
    light.type = LightType::Area;
    light.position = centre;
    light.u = u;
    light.v = v;
    light.direction = glm::normalize(glm::cross(u, v));
    light.samples = samples;
    return light;
}

TEST(AreaLight, RectangleConvergesToLambertsPolygonFormula) {
    // A 1.5 x 1 rectangle 2 above the origin, facing down, radiance 1; points on and off its
    // axis, and tilted, each with the whole light above its horizon.
    const Light light = rectangle({0, 2, 0}, {1.5f, 0, 0}, {0, 0, 1}, 1024);
    ASSERT_LT(light.direction.y, -0.99f); // u x v faces down, toward the points
    std::vector<glm::dvec3> corners;
    for (auto [s, t] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        corners.push_back(glm::dvec3(light.position) + 0.5 * s * glm::dvec3(light.u) +
                          0.5 * t * glm::dvec3(light.v));
    const struct {
        Point3 x;
        Normal3 n;
    } points[] = {{{0, 0, 0}, {0, 1, 0}},
                  {{1.7f, 0.3f, -0.8f}, {0, 1, 0}},
                  {{0.5f, 0, 0.5f}, glm::normalize(Vector3(0.3f, 1, -0.2f))},
                  {{-2.5f, 0.5f, 1.0f}, glm::normalize(Vector3(0.8f, 1, -0.3f))},
                  {{0.2f, 1.2f, 0.1f}, glm::normalize(Vector3(-0.5f, 1, 0.4f))}};
    const Material white = lambertian();
    for (const auto& p : points) {
        const double exact = polygonIrradiance(corners, p.x, p.n);
        ASSERT_GT(exact, 0.05); // a real amount of light
        for (std::uint32_t seed : {0u, 7u, 123456u}) {
            const Colour e =
                illuminate({p.x, p.n, true, seed}, white, SpecularModel::Phong, {light}, p.x + p.n);
            EXPECT_NEAR(e.g, exact, 0.01 * exact) << p.x.x << ", " << p.x.y << ", " << p.x.z;
        }
    }
}

TEST(AreaLight, DiscOnItsAxisGivesTheClosedForm) {
    // A disc of radius r at height h facing the point: E = pi L r^2 / (r^2 + h^2).
    Light disc;
    disc.type = LightType::Area;
    disc.shape = AreaShape::Disc;
    disc.position = {0, 1.5f, 0};
    disc.direction = {0, -1, 0};
    disc.radius = 0.8f;
    disc.samples = 1024;
    disc.colour = Colour(2);
    const double exact = glm::pi<double>() * 2 * 0.64 / (0.64 + 2.25);
    const Colour e = illuminate({{0, 0, 0}, {0, 1, 0}, true, 5}, lambertian(), SpecularModel::Phong,
                                {disc}, {0, 1, 0});
    EXPECT_NEAR(e.g, exact, 0.01 * exact);
    // Behind the light (one-sided): nothing.
    const Colour behind = illuminate({{0, 3, 0}, {0, -1, 0}, true, 5}, lambertian(),
                                     SpecularModel::Phong, {disc}, {0, 2, 0});
    EXPECT_EQ(behind, Colour(0));
}

TEST(AreaLight, ASmallFarLightIsAPointLightOfIntensityLA) {
    // Seen from far away a light of area A and radiance L, facing the point, gives
    // E = L A cos(theta) / d^2: a point light of colour L A with inverse-square attenuation.
    const Light small = rectangle({0, 10, 0}, {0.01f, 0, 0}, {0, 0, 0.01f}, 16);
    const Point3 x(3, 0, 0);
    const Normal3 n(0, 1, 0);
    const Vector3 to = small.position - x;
    const float d = glm::length(to), cosine = to.y / d; // cos(theta) = cos(theta') here
    const float expected = 1e-4f * cosine * cosine / (d * d);
    const Colour e =
        illuminate({x, n, true, 1}, lambertian(), SpecularModel::Phong, {small}, x + n);
    EXPECT_NEAR(e.g, expected, 1e-4f * expected);
}

// The penumbra: a disc light of radius 0.5 at (-3, 3, 0) facing down lights a sphere of radius
// 0.4 at height 0.9 over the floor; the camera looks straight down, image x along world x.
constexpr float kLightX = -3, kLightHeight = 3, kLightRadius = 0.5f;
constexpr float kSphereHeight = 0.9f, kSphereRadius = 0.4f;
constexpr int kSide = 200;
const float kHalfView = 8 * std::tan(glm::radians(22.5f)); // half the floor the camera sees

// Looking straight down from 8 above the origin, 45 degrees across, screen up along -z. Only the
// image's middle row is measured, so only a band of `rows` rows about it is rendered: the
// vertical field of view shrinks with them, so each pixel is the ray it is in the whole
// 200 x 200 view, and row rows/2 is that view's row 100.
SceneFile penumbraScene(const std::string& shadows, float sphereHeight, int samples = 256,
                        int rows = 2) {
    const float fov = 2 * glm::degrees(std::atan(std::tan(glm::radians(22.5f)) * rows / kSide));
    return sceneFileFromJson(R"({"render": {"shadows": ")" + shadows + R"("},
      "image": {"width": 200, "height": )" +
                             std::to_string(rows) + R"(},
      "materials": {"white": {"ka": 0, "kd": 1}},
      "camera": {"fov": )" + std::to_string(fov) +
                             R"(, "eye": [0, 8, 0], "target": [0, 0, 0],
                 "up": [0, 0, -1]},
      "lights": [{"type": "area", "position": [-3, 3, 0], "radius": 0.5, "direction": [0, -1, 0],
                  "color": [10, 10, 10], "samples": )" +
                             std::to_string(samples) + R"(}],
      "objects": [{"sphere": {"radius": 0.4, "segments": 128}, "material": "white",
                   "translate": [0, )" +
                             std::to_string(sphereHeight) + R"(, 0]},
                  {"plane": {"size": 12}, "material": "white"}]
    })");
}

[[maybe_unused]] float worldX(int px) {
    return (2 * (float(px) + 0.5f) / kSide - 1) * kHalfView;
}

// In the plane through the light's centre and the sphere's (the scene's plane of symmetry), the
// part of the light a floor point (x, 0) cannot see: the sphere's shadow, seen from x, on the
// light's line y = kLightHeight, between the two tangents from x to the circle. Similar
// triangles carry it up to the light.
std::pair<float, float> hiddenPart(float x, float sphereHeight) {
    const float dx = -x, dy = sphereHeight;
    const float toCentre = std::atan2(dy, dx), half = std::asin(kSphereRadius / std::hypot(dx, dy));
    float a = x + kLightHeight / std::tan(toCentre - half);
    float b = x + kLightHeight / std::tan(toCentre + half);
    return {std::min(a, b), std::max(a, b)};
}

// Where the far edge of the shadow (away from the light) passes from umbra to penumbra and from
// penumbra to full light, found by bisection: the rim points x_L -+ r are the last to hide.
std::pair<float, float> predictedFarEdge(float sphereHeight) {
    auto bisect = [&](auto inside, float lo, float hi) {
        for (int i = 0; i < 60; ++i) {
            const float mid = (lo + hi) / 2;
            (inside(mid) ? lo : hi) = mid;
        }
        return lo;
    };
    const float umbraEnds = bisect(
        [&](float x) { return hiddenPart(x, sphereHeight).second >= kLightX + kLightRadius; }, 0.5f,
        4);
    const float penumbraEnds = bisect(
        [&](float x) { return hiddenPart(x, sphereHeight).second >= kLightX - kLightRadius; }, 0.5f,
        4);
    return {umbraEnds, penumbraEnds};
}

// The share of the light a floor pixel sees, on the row through the plane of symmetry: the
// shadowed render over the unshadowed one (the same points on the light, so the same weights).
std::vector<float> visibleShare(const Image& shadowed, const Image& open) {
    std::vector<float> share(kSide);
    const int row = open.height / 2;
    for (int x = 0; x < kSide; ++x)
        share[x] = open.at(x, row).g > 0 ? shadowed.at(x, row).g / open.at(x, row).g : 1.0f;
    return share;
}

// From the shadow's middle outward, the first pixel that sees any of the light and the first
// that sees all of it.
std::pair<int, int> measuredFarEdge(const std::vector<float>& share, int from) {
    int umbraEnds = -1, penumbraEnds = -1;
    for (int x = from; x < kSide; ++x) {
        if (umbraEnds < 0 && share[x] > 1e-3f)
            umbraEnds = x;
        if (penumbraEnds < 0 && share[x] > 0.999f)
            penumbraEnds = x;
    }
    return {umbraEnds, penumbraEnds};
}

int pixelOf(float worldXValue) {
    return int(std::floor((worldXValue / kHalfView + 1) / 2 * kSide));
}

TEST(AreaLight, ShadowRaysPutThePenumbraWhereSimilarTrianglesDo) {
    const SceneFile shadowed = penumbraScene("ray", kSphereHeight);
    const SceneFile open = penumbraScene("none", kSphereHeight);
    const std::vector<float> share = visibleShare(renderScene(shadowed), renderScene(open));
    const auto [umbra, penumbra] = predictedFarEdge(kSphereHeight);
    ASSERT_GT(penumbra - umbra, 0.5f); // a penumbra of 15 pixels or more
    const auto [umbraPx, penumbraPx] = measuredFarEdge(share, pixelOf(1.5f));
    EXPECT_NEAR(umbraPx, pixelOf(umbra), 2) << "umbra ends at x = " << umbra;
    EXPECT_NEAR(penumbraPx, pixelOf(penumbra), 2) << "penumbra ends at x = " << penumbra;
    // In between the share rises steadily: not a black picture, not a hard edge.
    EXPECT_NEAR(share[(pixelOf(umbra) + pixelOf(penumbra)) / 2], 0.5f, 0.2f);
    EXPECT_EQ(share[pixelOf(1.8f)], 0.0f);
}

// Percentage-closer soft shadows: the penumbra's far edge from one map at the light's centre, at
// three heights of the sphere, where similar triangles put it (and the shadow rays find it, in
// the test above): within 2 pixels, as the shadow rays are held to, and wider the higher the
// sphere. (Measured: within 1 pixel of the prediction and of the shadow rays at each height,
// penumbrae 12, 16 and 21 pixels wide.)
TEST(AreaLight, ShadowMapsWidenThePenumbraAsSimilarTrianglesDo) {
    int narrower = 0;
    for (float height : {0.5f, 0.7f, 0.9f}) {
        SCOPED_TRACE(height);
        const Image open = renderScene(penumbraScene("none", height, 64));
        const std::vector<float> map =
            visibleShare(renderScene(penumbraScene("map", height, 64)), open);
        const std::vector<float> ray =
            visibleShare(renderScene(penumbraScene("ray", height)), open);
        const auto [umbra, penumbra] = predictedFarEdge(height);
        const auto [mapUmbra, mapPenumbra] = measuredFarEdge(map, pixelOf(1.2f));
        ASSERT_EQ(map[pixelOf(1.2f)], 0.0f) << "the search starts in the umbra";
        EXPECT_NEAR(mapUmbra, pixelOf(umbra), 2) << "umbra ends at x = " << umbra;
        EXPECT_NEAR(mapPenumbra, pixelOf(penumbra), 2) << "penumbra ends at x = " << penumbra;
        EXPECT_NEAR(map[(pixelOf(umbra) + pixelOf(penumbra)) / 2], 0.5f, 0.2f);
        EXPECT_GT(mapPenumbra - mapUmbra, narrower + 2) << "wider than at the height below";
        narrower = mapPenumbra - mapUmbra;
    }
}

// Against the shadow rays, which are exact in expectation: scenes 22 and 23 under both methods
// at 160 x 120 and one sample a pixel (the light's 32 points), the pixels that differ by more
// than 0.05 (a twentieth of full white), noise in both and the map's single layer of blockers.
// (Measured: 338 and 368 of 19,200, 1.9%; at 4 samples a pixel 346 and 354.)
TEST(AreaLight, SoftShadowMapsAgreeWithShadowRaysButForAFewPixels) {
    for (const char* name : {"22-area-light-soft-shadows.json", "23-soft-shadow-maps.json"}) {
        SceneFile file = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/" + name);
        file.options.width = 160;
        file.options.height = 120;
        file.options.samples = 1;
        RenderOptions map = file.options, ray = file.options;
        map.shadows = Shadows::Map;
        ray.shadows = Shadows::Ray;
        const ImageDifference d =
            compareImages(renderScene(file.scene, map), renderScene(file.scene, ray), 0.05f);
        EXPECT_LT(d.differingPixels, 160 * 120 / 40) << name; // 2.5%
    }
}

TEST(AreaLight, SameBytesOnEveryThreadCount) {
    SceneFile file = penumbraScene("ray", kSphereHeight, 16, 48);
    file.options.samples = 4;
    RenderOptions one = file.options, two = file.options;
    one.threads = 1;
    two.threads = 2;
    const Image a = renderScene(file.scene, one);
    EXPECT_TRUE(a.pixels == renderScene(file.scene, two).pixels);
    EXPECT_GT(compareImages(a, Image(kSide, 48, Colour(0)), 0.1f).differingPixels, kSide * 48 / 2);
}

// The gallery's area-light scenes under every algorithm: the same picture, edges aside.
void expectGallerySceneAgrees(const std::string& name) {
    SceneFile file = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/" + name);
    file.options.width = 160;
    file.options.height = 120;
    file.options.samples = 1; // every algorithm draws the same points on the light per pixel
    const Image reference = renderScene(file);
    EXPECT_GT(compareImages(reference, Image(160, 120, Colour(0)), 0.1f).differingPixels, 8000)
        << name << ": lit, not black";
    for (Hsr hsr : {Hsr::Painter, Hsr::PainterNaive, Hsr::Scanline, Hsr::Raycast}) {
        RenderOptions options = file.options;
        options.hsr = hsr;
        const ImageDifference d =
            compareImages(reference, renderScene(file.scene, options), 1.5f / 255);
        EXPECT_LT(d.differingPixels, 160 * 120 / 50) << name << " " << nameOf(kHsrNames, hsr);
    }
}

TEST(AreaLight, TheSoftShadowGallerySceneAgreesUnderEveryAlgorithm) {
    expectGallerySceneAgrees("22-area-light-soft-shadows.json");
}

TEST(AreaLight, TheSoftShadowMapGallerySceneAgreesUnderEveryAlgorithm) {
    expectGallerySceneAgrees("23-soft-shadow-maps.json");
}

} // namespace
} // namespace illum
