// Reflection and refraction: Snell, total internal reflection and Schlick against their closed
// forms; glass of ior 1 that nothing can see; every algorithm agreeing with the z-buffer.
#include <gtest/gtest.h>

#include "image/compare.h"
#include "ray/bvh.h"
#include "shade/lighting.h"
#include "shade/surface_shader.h"
#include "test_util.h"

namespace illum {
namespace {

TEST(RayTracing, SchlickAtNormalIncidenceIsR0) {
    for (float n : {1.33f, 1.5f, 2.4f})
        EXPECT_NEAR(schlick(1, 1, n), ((n - 1) / (n + 1)) * ((n - 1) / (n + 1)), 1e-7f) << n;
    EXPECT_FLOAT_EQ(schlick(0, 1, 1.5f), 1); // grazing: everything reflects
}

TEST(RayTracing, SnellsLawAndTotalInternalReflectionAtTheCriticalAngle) {
    const Normal3 n(0, 1, 0);
    auto from = [](float degrees) { // a unit direction arriving at `degrees` from the normal
        const float a = glm::radians(degrees);
        return Vector3(std::sin(a), -std::cos(a), 0);
    };
    // Into glass at 30 degrees: sin(theta') = sin(30) / 1.5.
    const auto t = refract(from(30), n, 1 / 1.5f);
    ASSERT_TRUE(t);
    EXPECT_NEAR(glm::length(*t), 1, 1e-6f);
    EXPECT_NEAR(t->x, 0.5f / 1.5f, 1e-6f);
    // Out of glass: the critical angle asin(1 / 1.5) = 41.81 degrees.
    const float critical = glm::degrees(std::asin(1 / 1.5f));
    EXPECT_TRUE(refract(from(critical - 0.01f), n, 1.5f));
    EXPECT_FALSE(refract(from(critical + 0.01f), n, 1.5f));
}

// The same in the shader: a ray inside a glass cube meets its top face at theta from the normal;
// a hair under the critical angle it leaves (one refracted ray), a hair over it all of it
// reflects (one reflected ray, k_t added to k_r), as the ray counts say.
TEST(RayTracing, TotalInternalReflectionBeginsAtTheCriticalAngleInTheShader) {
    const SceneFile file = test::sceneFileFromJson(R"({
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "render": {"max_depth": 1},
      "materials": {"glass": {"ka": 0, "kd": 0, "transparency": 1, "ior": 1.5}},
      "objects": [{"cube": {"size": 2}, "material": "glass"}]})");
    const Bvh bvh(file.scene);
    const SurfaceShader shader(file.scene, file.options, nullptr, &bvh);
    const float critical = glm::degrees(std::asin(1 / 1.5f));
    for (const auto& [degrees, reflects] :
         {std::pair{critical - 0.01f, false}, std::pair{critical + 0.01f, true}}) {
        SCOPED_TRACE(degrees);
        const Ray ray{Point3(0),
                      Vector3(std::sin(glm::radians(degrees)), std::cos(glm::radians(degrees)), 0)};
        const std::optional<Hit> hit = bvh.intersect(ray, 0, 10);
        ASSERT_TRUE(hit);
        ASSERT_NEAR(hit->t * ray.direction.y, 1, 1e-5f); // the top face
        RayCounts rays;
        shader.shade({hit->mesh, hit->triangle, hit->bary, false, ray}, rays);
        EXPECT_EQ(rays.reflection, reflects ? 1 : 0);
        EXPECT_EQ(rays.refraction, reflects ? 0 : 1);
    }
}

// A sphere over a chequered floor, seen from above at an angle; `sphere` is its material.
SceneFile sphereOverFloor(const std::string& sphere) {
    std::string floor;
    for (int i = -3; i < 3; ++i)
        for (int j = -3; j < 3; ++j)
            floor += std::string(R"({"plane": {"size": 1}, "material": ")") +
                     ((i + j) % 2 ? "a" : "b") + R"(", "translate": [)" + std::to_string(i + 0.5) +
                     ", 0, " + std::to_string(j + 0.5) + "]},";
    return test::sceneFileFromJson(R"({
      "image": {"width": 96, "height": 72, "background": [0.2, 0.3, 0.5]},
      "camera": {"eye": [0, 2.5, 4], "target": [0, 0.3, 0], "fov": 45},
      "materials": {"a": {"color": [0.9, 0.2, 0.1]}, "b": {"color": [0.9, 0.9, 0.2]},
                    "s": )" + sphere +
                                   R"(},
      "lights": [{"type": "ambient", "color": [0.3, 0.3, 0.3]},
                 {"type": "directional", "direction": [-0.4, -1, -0.3]}],
      "objects": [)" + floor +
                                   R"({"sphere": {"radius": 0.6, "segments": 64}, "material": "s",
                                     "translate": [0, 0.7, 0]}]
    })");
}

TEST(RayTracing, GlassOfIndexOneIsInvisible) {
    // k_t = 1, ior 1, nothing local: every ray through the sphere goes on as if it were not
    // there. Only its silhouette, where a sample's ray grazes a facet, may differ.
    const SceneFile glass = sphereOverFloor(R"({"ka": 0, "kd": 0, "transparency": 1, "ior": 1})");
    const SceneFile none = sphereOverFloor(R"({"ka": 0, "kd": 0})");
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Raycast}) {
        RenderOptions options = glass.options;
        options.hsr = hsr;
        Image withGlass = test::renderScene(glass.scene, options);
        // Without the sphere: the same scene with the sphere's triangles removed.
        Scene empty = none.scene;
        empty.meshes.pop_back();
        Image without = test::renderScene(empty, options);
        const ImageDifference d = compareImages(withGlass, without, 1.0f / 255);
        EXPECT_LT(d.differingPixels, 40) << nameOf(kHsrNames, hsr) << ": " << d.largestError;
        // And the sphere is there: drawn opaque black, it differs a lot.
        EXPECT_GT(compareImages(test::renderScene(none.scene, options), without, 1.0f / 255)
                      .differingPixels,
                  300); // measured: 456 of 6912 pixels
    }
}

// Pixels that differ by more than 8 bits show, with no sample within 0.02 px of an edge in view.
int awayFromEdges(const SceneFile& file, const Image& a, const Image& b) {
    return test::differencesAwayFromEdges(a, b, test::screenTriangles(file), file.options.samples,
                                          1.5f / 255, 0.02f);
}

TEST(RayTracing, EveryAlgorithmAgreesWithTheZBuffer) {
    for (const char* material : {R"({"ka": 0.1, "kd": 0.1, "reflectivity": 0.9})",
                                 R"({"ka": 0, "kd": 0, "transparency": 0.9, "ior": 1.5,
                                     "fresnel": true})",
                                 R"({"ka": 0.1, "kd": 0.3, "translucency": 0.5})"}) {
        const SceneFile file = sphereOverFloor(material);
        const Image reference = test::renderScene(file);
        for (Hsr hsr : {Hsr::Painter, Hsr::Scanline, Hsr::Raycast}) {
            RenderOptions options = file.options;
            options.hsr = hsr;
            const Image other = test::renderScene(file.scene, options);
            const ImageDifference d = compareImages(reference, other, 1.5f / 255);
            // Edges may go either way (as in hsr_crosscheck_test); nothing else.
            EXPECT_EQ(awayFromEdges(file, reference, other), 0)
                << nameOf(kHsrNames, hsr) << " " << material;
            EXPECT_LT(d.differingPixels, 10) << nameOf(kHsrNames, hsr) << " " << material;
        }
    }
}

TEST(RayTracing, TheWhittedGallerySceneAgreesUnderEveryAlgorithm) {
    SceneFile file =
        loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/21-whitted-mirror-and-glass.json");
    file.options.width = 160;
    file.options.height = 120;
    const Image reference = test::renderScene(file);
    // Not a black picture: the mirror and the glass show the sky and the board.
    EXPECT_GT(compareImages(reference, Image(160, 120, Colour(0)), 0.1f).differingPixels, 15000);
    for (Hsr hsr : {Hsr::Painter, Hsr::PainterNaive, Hsr::Scanline, Hsr::Raycast}) {
        RenderOptions options = file.options;
        options.hsr = hsr;
        const Image other = test::renderScene(file.scene, options);
        const ImageDifference d = compareImages(reference, other, 1.5f / 255);
        EXPECT_EQ(awayFromEdges(file, reference, other), 0) << nameOf(kHsrNames, hsr);
        EXPECT_LT(d.differingPixels, 10) << nameOf(kHsrNames, hsr);
    }
}

TEST(RayTracing, SameBytesOnEveryThreadCount) {
    SceneFile file = sphereOverFloor(R"({"ka": 0.1, "kd": 0.1, "reflectivity": 0.9, "gloss": 10})");
    file.options.samples = 4;
    RenderOptions one = file.options, two = file.options;
    one.threads = 1;
    two.threads = 2;
    EXPECT_TRUE(test::renderScene(file.scene, one).pixels ==
                test::renderScene(file.scene, two).pixels);
}

// A flat mirror: what the plane y = 0 (k_r = 1, nothing local) shows of two spheres above it is a
// render of their mirrored copies, y -> -y, seen directly. The lights come in mirrored pairs, so a
// copy is lit as its original's reflection is; two spheres of two colours make the picture
// asymmetric, so a reflection upside down would not pass. The eye is lower than the spheres'
// lowest point, so every ray that goes down meets the mirror (or, in the copy, the copies) and
// every ray that goes up the originals.
TEST(RayTracing, AFlatMirrorShowsTheMirroredSceneSeenDirectly) {
    const std::string head = R"({
      "image": {"width": 128, "height": 96, "background": [0.2, 0.3, 0.5]},
      "camera": {"eye": [0, 0.08, 4], "target": [0, 0.08, 0], "fov": 40},
      "materials": {"mirror": {"ka": 0, "kd": 0, "reflectivity": 1},
                    "red": {"color": [0.9, 0.2, 0.1]}, "blue": {"color": [0.2, 0.4, 0.9]}},
      "lights": [{"type": "ambient", "color": [0.2, 0.2, 0.2]},
                 {"type": "directional", "direction": [0.5, -1, -0.4], "color": [0.9, 0.6, 0.4]},
                 {"type": "directional", "direction": [0.5, 1, -0.4], "color": [0.9, 0.6, 0.4]}],
      "objects": [{"sphere": {"segments": 48}, "material": "red", "scale": 0.45,
                   "translate": [0, 0.55, 0]},
                  {"sphere": {"segments": 48}, "material": "blue", "scale": 0.2,
                   "translate": [0.5, 1.05, 0]},)";
    const SceneFile mirrored = test::sceneFileFromJson(
        head + R"({"plane": {"size": 10}, "material": "mirror", "translate": [0, 0, 2]}]})");
    const SceneFile direct = test::sceneFileFromJson(head + R"(
                  {"sphere": {"segments": 48}, "material": "red", "scale": [0.45, -0.45, 0.45],
                   "translate": [0, -0.55, 0]},
                  {"sphere": {"segments": 48}, "material": "blue", "scale": [0.2, -0.2, 0.2],
                   "translate": [0.5, -1.05, 0]}]})");
    // Edges in view: the spheres, the copies (the reflection's edges) and the mirror's. Rays
    // leave the mirror its ray offset above it (ray/ray_offset.h: 9.5e-6 here, far below a
    // pixel), which moves the reflection by as much.
    test::ScreenTriangles edges = test::screenTriangles(direct);
    const test::ScreenTriangles mirrorEdges = test::screenTriangles(mirrored);
    edges.insert(edges.end(), mirrorEdges.begin(), mirrorEdges.end());
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Scanline, Hsr::Raycast}) {
        SCOPED_TRACE(nameOf(kHsrNames, hsr));
        RenderOptions options = mirrored.options;
        options.hsr = hsr;
        const Image reflection = test::renderScene(mirrored.scene, options);
        const Image seen = test::renderScene(direct.scene, options);
        EXPECT_EQ(test::differencesAwayFromEdges(reflection, seen, edges, options.samples,
                                                 1.0f / 255, 0.07f),
                  0);
        // Not a sky-only picture: below the horizon the copies fill many pixels.
        int below = 0;
        for (int y = 48; y < 96; ++y)
            for (int x = 0; x < 128; ++x)
                below += seen.at(x, y) != options.background;
        EXPECT_GT(below, 600) << "measured: 853";
    }
}

// A slab of glass of thickness d, its faces turned theta from the view, shifts what is behind it
// sideways by d sin(theta - theta') / cos(theta'), sin(theta) = n sin(theta') (Snell): a thin
// bright bar behind the slab, seen through it, stands that far from where it is seen past the
// slab's top. The eye is far and the view narrow (0.9 degrees), so the rays meet the slab within
// 0.5 degrees of theta. The bar's place on a row is its brightness-weighted centre, to a fraction
// of a pixel with 16 samples a pixel (measured within 0.08 px).
TEST(RayTracing, AGlassSlabShiftsALineBehindItSideways) {
    constexpr int kWidth = 240, kHeight = 160;
    constexpr float kDistance = 200, kFov = 0.9f, kThickness = 0.5f, kIor = 1.5f;
    auto centre = [](const Image& image, int y) {
        double sum = 0, weighted = 0;
        for (int x = 0; x < image.width; ++x) {
            sum += image.at(x, y).g;
            weighted += image.at(x, y).g * (x + 0.5);
        }
        return sum > 0 ? weighted / sum : -1;
    };
    for (float theta : {20.0f, 40.0f, 60.0f}) {
        SCOPED_TRACE(theta);
        const SceneFile file = test::sceneFileFromJson(R"({
          "image": {"width": 240, "height": 160},
          "render": {"samples": 16},
          "camera": {"eye": [0, 0, 200], "target": [0, 0, 0], "fov": 0.9, "far": 1000},
          "materials": {"glass": {"ka": 0, "kd": 0, "transparency": 1, "ior": 1.5},
                        "bar": {"ka": 0, "kd": 0, "ke": [0, 1, 0]}},
          "objects": [{"cube": {}, "material": "glass", "scale": [2, 1, 0.5],
                       "rotate": [0, )" + std::to_string(theta) +
                                                       R"(, 0]},
                      {"cube": {}, "material": "bar", "scale": [0.1, 4, 0.1],
                       "translate": [0, 0, -2]}]})");
        const float t = glm::radians(theta), tPrime = std::asin(std::sin(t) / kIor);
        const float shift = kThickness * std::sin(t - tPrime) / std::cos(tPrime);
        // World units to pixels at the bar's depth.
        const float perPixel =
            2 * (kDistance + 2) * std::tan(glm::radians(kFov / 2)) / float(kHeight);
        for (Hsr hsr : {Hsr::ZBuffer, Hsr::Raycast}) {
            SCOPED_TRACE(nameOf(kHsrNames, hsr));
            RenderOptions options = file.options;
            options.hsr = hsr;
            const Image image = test::renderScene(file.scene, options);
            const double direct = centre(image, 10), through = centre(image, kHeight / 2);
            ASSERT_GT(direct, 0);
            ASSERT_GT(through, 0);
            EXPECT_NEAR(direct, kWidth / 2, 0.05);
            EXPECT_NEAR(through - direct, shift / perPixel, 0.15)
                << "expected " << shift << " world units, " << shift / perPixel << " px";
        }
    }
}

// --stats counts rays by kind. Whole-screen scenes with no edge in view, so every sample takes
// the same path and the counts are known by hand, equal under every algorithm and thread count.
struct CountedRender {
    Image image;
    RayCounts rays;
};

CountedRender renderCounted(const SceneFile& file, Hsr hsr, int threads) {
    RenderOptions options = file.options;
    options.hsr = hsr;
    options.threads = threads;
    Stats stats;
    Image image = render(file.scene, options, stats);
    return {std::move(image), stats.rays};
}

TEST(RayTracing, StatsCountRaysByKindAndTheDepthReached) {
    constexpr int kWidth = 24, kHeight = 16, kSamples = 4,
                  kSamplesTotal = kWidth * kHeight * kSamples;
    auto scene = [](const std::string& render, const std::string& material,
                    const std::string& object) {
        return test::sceneFileFromJson(R"({
          "image": {"width": 24, "height": 16},
          "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 20},
          "render": {"samples": 4)" + render +
                                       R"(},
          "materials": {"m": )" + material +
                                       R"(},
          "lights": [{"type": "directional", "direction": [0, 0, -1]}],
          "objects": [)" + object + R"(]})");
    };
    // A mirror square facing the camera: each sample reflects once, straight back, into the sky;
    // with shadow rays each sample's point asks for one (the reflected rays meet nothing).
    const std::string mirror = R"({"reflectivity": 0.5})";
    const std::string square = R"({"plane": {"size": 8}, "material": "m", "rotate": [90, 0, 0]})";
    // A glass cube the camera looks into: in through the front face, out through the back.
    const std::string glass = R"({"ka": 0, "kd": 0, "transparency": 1, "ior": 1.5})";
    const std::string cube = R"({"cube": {"size": 4}, "material": "m"})";
    struct Row {
        const char* name;
        SceneFile file;
        RayCounts expected;
    };
    const Row rows[] = {
        {"mirror", scene("", mirror, square), {kSamplesTotal, kSamplesTotal, 0, 0, 1}},
        {"mirror, shadow rays",
         scene(R"(, "shadows": "ray")", mirror, square),
         {kSamplesTotal, kSamplesTotal, 0, kSamplesTotal, 1}},
        {"mirror, max_depth 0",
         scene(R"(, "max_depth": 0)", mirror, square),
         {kSamplesTotal, 0, 0, 0, 0}},
        {"glass", scene("", glass, cube), {kSamplesTotal, 0, 2 * kSamplesTotal, 0, 2}},
        {"glass, max_depth 1",
         scene(R"(, "max_depth": 1)", glass, cube),
         {kSamplesTotal, 0, kSamplesTotal, 0, 1}},
        {"nothing traced", scene("", R"({})", square), {kSamplesTotal, 0, 0, 0, 0}},
        // Flat and Gouraud colours are lit up front, once per triangle (2) or vertex (4).
        {"flat, shadow rays",
         scene(R"(, "shadows": "ray", "shading": "flat")", "{}", square),
         {kSamplesTotal, 0, 0, 2, 0}},
        {"gouraud, shadow rays",
         scene(R"(, "shadows": "ray", "shading": "gouraud")", "{}", square),
         {kSamplesTotal, 0, 0, 4, 0}},
    };
    for (const Row& row : rows) {
        for (Hsr hsr : {Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast}) {
            for (int threads : {1, 2}) {
                SCOPED_TRACE(std::string(row.name) + ", " + nameOf(kHsrNames, hsr) + ", " +
                             std::to_string(threads) + " threads");
                const RayCounts r = renderCounted(row.file, hsr, threads).rays;
                EXPECT_EQ(r.primary, row.expected.primary);
                EXPECT_EQ(r.reflection, row.expected.reflection);
                EXPECT_EQ(r.refraction, row.expected.refraction);
                EXPECT_EQ(r.shadow, row.expected.shadow);
                EXPECT_EQ(r.deepest, row.expected.deepest);
            }
        }
    }
}

} // namespace
} // namespace illum
