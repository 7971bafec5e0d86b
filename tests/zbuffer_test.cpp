// The z-buffer renderer against closed-form answers: a tessellated sphere against the exact
// ray-sphere hit, clipping at and behind the eye, perspective-correct interpolation, the shading
// modes against each other, anti-aliasing coverage, and determinism across thread counts.
#include <gtest/gtest.h>

#include <optional>

#include "raster/sample_pattern.h"
#include "raster/tile_renderer.h"
#include "shade/lighting.h"
#include "test_util.h"

namespace illum {
namespace {

using test::renderScene;
using test::sceneFileFromJson;

// The world-space ray through the centre of pixel (x, y) for a scene's camera.
struct Ray {
    Point3 origin;
    Vector3 direction; // unit
};
Ray pixelRay(const SceneFile& scene, float x, float y) {
    const Camera& c = scene.scene.camera;
    float aspect = float(scene.options.width) / float(scene.options.height);
    float t = std::tan(glm::radians(c.fov) / 2);
    float ndcX = 2 * x / scene.options.width - 1, ndcY = 1 - 2 * y / scene.options.height;
    Vector3 forward = glm::normalize(c.target - c.eye);
    Vector3 right = glm::normalize(glm::cross(forward, c.up));
    Vector3 up = glm::cross(right, forward);
    return {c.eye, glm::normalize(forward + ndcX * t * aspect * right + ndcY * t * up)};
}

// Nearest hit of a ray with a sphere at `centre`, if any.
std::optional<Point3> hitSphere(const Ray& ray, Point3 centre, float radius) {
    Vector3 oc = ray.origin - centre;
    float b = glm::dot(oc, ray.direction), c = glm::dot(oc, oc) - radius * radius;
    float disc = b * b - c;
    if (disc < 0)
        return std::nullopt;
    float t = -b - std::sqrt(disc);
    return t > 0 ? std::optional(ray.origin + t * ray.direction) : std::nullopt;
}

const char* kSphereScene = R"({
  "image": {"width": 160, "height": 120},
  "camera": {"eye": [0, 0.5, 5], "target": [0, 0, 0], "fov": 40},
  "render": {"shading": "phong"},
  "materials": {"white": {"color": [1, 1, 1], "ka": 0, "kd": 1, "ks": 0}},
  "lights": [{"type": "directional", "direction": [-1, -2, -1.5]}],
  "objects": [{"sphere": {"radius": 1, "segments": 400}, "material": "white"}]
})";

TEST(ZBuffer, TessellatedSphereMatchesTheExactRaySphereAnswer) {
    SceneFile scene = sceneFileFromJson(kSphereScene);
    Image image = renderScene(scene);
    const Vector3 toLight = -scene.scene.lights[0].direction;
    // A pixel is 2 * 5 * tan(20 deg) / 120 = 0.03 units across at the sphere; pixels whose ray
    // passes within two of them of the silhouette are partly covered by the polygonal outline.
    const float pixel = 2 * 5 * std::tan(glm::radians(20.0f)) / 120;
    double worst = 0;
    int compared = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            Ray ray = pixelRay(scene, x + 0.5f, y + 0.5f);
            float miss = glm::length(glm::cross(-ray.origin, ray.direction)); // distance to centre
            if (std::abs(miss - 1) < 2 * pixel)
                continue;
            auto hit = hitSphere(ray, Point3(0), 1);
            float expected = hit ? lambert(glm::normalize(*hit), toLight) : 0.0f;
            worst = std::max(worst, double(std::abs(image.at(x, y).g - expected)));
            ++compared;
        }
    }
    // 400 x 200 facets: a facet spans 0.9 degrees, so the surface point and the interpolated
    // normal are off by at most 1 - cos(0.45 deg) ~ 3e-5 in position and ~1e-4 rad in angle:
    // the shaded value differs from the exact cosine by well under 1e-3.
    EXPECT_LT(worst, 1e-3) << "largest difference";
    EXPECT_GT(compared, 160 * 120 * 9 / 10);
}

TEST(ZBuffer, CoarseSphereSilhouetteLiesInsideTheExactOne) {
    SceneFile scene = sceneFileFromJson(kSphereScene);
    Image image = renderScene(scene);
    // Coverage: a sample is lit (or at least ambient-black but covered) exactly where the ray
    // meets the sphere, up to the facets' inset at the silhouette.
    const float pixel = 2 * 5 * std::tan(glm::radians(20.0f)) / 120;
    int wrong = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            Ray ray = pixelRay(scene, x + 0.5f, y + 0.5f);
            float miss = glm::length(glm::cross(-ray.origin, ray.direction));
            if (miss > 1 + 2 * pixel)
                wrong += image.at(x, y) != Colour(0); // background must stay untouched
        }
    }
    EXPECT_EQ(wrong, 0);
}

// An emissive-only material makes a pixel's value say "covered by this triangle" exactly.
std::string emissiveScene(const std::string& camera, const std::string& objects, int w = 64,
                          int h = 48) {
    return R"({"image": {"width": )" + std::to_string(w) + R"(, "height": )" + std::to_string(h) +
           R"(}, "camera": )" + camera +
           R"(, "materials": {"glow": {"ka": 0, "kd": 0, "ke": [1, 1, 1]}}, "objects": )" +
           objects + "}";
}

TEST(ZBuffer, CameraInsideACubeSeesItEverywhere) {
    // Every pixel looks at a wall from inside; the near plane cuts the walls that pass the eye.
    SceneFile scene = sceneFileFromJson(
        emissiveScene(R"({"eye": [0.3, -0.2, 0.1], "target": [1, 0.4, -1], "fov": 100})",
                      R"([{"cube": {"size": 2}, "material": "glow"}])"));
    Image image = renderScene(scene);
    for (const Colour& c : image.pixels)
        ASSERT_EQ(c, Colour(1));
}

TEST(ZBuffer, NothingBehindTheEyeAppears) {
    // A large cube entirely behind the camera: its projection through the eye would fill the
    // screen if w < 0 were not clipped away.
    SceneFile scene = sceneFileFromJson(
        emissiveScene(R"({"eye": [0, 0, 0], "target": [0, 0, -1]})",
                      R"([{"cube": {"size": 4}, "material": "glow", "translate": [0, 0, 5]}])"));
    Image image = renderScene(scene);
    for (const Colour& c : image.pixels)
        ASSERT_EQ(c, Colour(0));
}

// The tile renderer does not fill the image before drawing (Image::unset), since each pixel is
// written by the one tile that holds it: over an image whose sides are no multiple of the tile's,
// every pixel lies in exactly one tile that rasterizeTiles resolves, a tile's samples one per
// pixel of its box; and what it renders is every pixel drawn.
TEST(ZBuffer, TilesCoverEveryPixelExactlyOnce) {
    RenderOptions options;
    options.width = 150;
    options.height = 70;
    options.threads = 1;
    const TileGrid grid({options.width, options.height}, kTileSize);
    std::vector<int> writes(std::size_t(options.width) * options.height);
    Stats stats;
    rasterizeTiles(BinnedTriangles{}, grid, samplePattern(1), nullptr, options, stats,
                   [&](const TileBuffer& tile, int) {
                       EXPECT_EQ(tile.samples.size(),
                                 std::size_t(tile.width()) * (tile.y1 - tile.y0));
                       for (int y = tile.y0; y < tile.y1; ++y)
                           for (int x = tile.x0; x < tile.x1; ++x)
                               ++writes[std::size_t(y) * options.width + x];
                   });
    for (int w : writes)
        ASSERT_EQ(w, 1);
    // And end to end: an empty scene's every pixel is the background, at 1 and 4 samples, with
    // the clamp tone (done in the tile's pass) and with normalize (a pass of its own).
    for (const char* render :
         {R"("samples": 1)", R"("samples": 4)", R"("samples": 4, "tone": "normalize")"}) {
        SCOPED_TRACE(render);
        const Image image = renderScene(sceneFileFromJson(
            R"({"image": {"width": 150, "height": 70, "background": [0.25, 0.5, 0.75]},
                "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
                "render": {)" +
            std::string(render) + R"(}, "objects": []})"));
        const Colour background = image.at(0, 0);
        ASSERT_GT(background.b, 0);
        for (const Colour& c : image.pixels)
            ASSERT_EQ(c, background);
    }
}

// Ray against triangle (Moller-Trumbore), for the exact coverage of a clipped triangle.
std::optional<float> hitTriangle(const Ray& ray, Point3 a, Point3 b, Point3 c) {
    Vector3 e1 = b - a, e2 = c - a, p = glm::cross(ray.direction, e2);
    float det = glm::dot(e1, p);
    if (std::abs(det) < 1e-12f)
        return std::nullopt;
    Vector3 s = ray.origin - a;
    float u = glm::dot(s, p) / det;
    Vector3 q = glm::cross(s, e1);
    float v = glm::dot(ray.direction, q) / det;
    float t = glm::dot(e2, q) / det;
    if (u < 0 || v < 0 || u + v > 1 || t <= 0)
        return std::nullopt;
    return t;
}

TEST(ZBuffer, TriangleThroughTheEyePlaneCoversExactlyItsVisiblePart) {
    // A ground plane far wider than the view, passing under and behind the eye: the near plane
    // cuts it. Each pixel is covered exactly when its ray hits the plane in front of the eye.
    SceneFile scene = sceneFileFromJson(emissiveScene(
        R"({"eye": [0, 1, 0], "target": [0.3, 0.6, -1], "fov": 60, "near": 0.05})",
        R"([{"plane": {"size": 400}, "material": "glow", "rotate": [0, 17, 0]}])", 96, 72));
    Image image = renderScene(scene);
    const Mesh& plane = scene.scene.meshes[0];
    int wrong = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            bool expected = false;
            Ray ray = pixelRay(scene, x + 0.5f, y + 0.5f);
            for (const auto& t : plane.triangles)
                expected |= hitTriangle(ray, plane.positions[t[0]], plane.positions[t[1]],
                                        plane.positions[t[2]])
                                .has_value();
            // Far-away parts near the horizon fall beyond the far plane (1000) only past 200 units.
            wrong += (image.at(x, y) == Colour(1)) != expected;
        }
    }
    // The horizon is a sub-pixel sliver the exact test may see on either side: allow one row.
    EXPECT_LE(wrong, image.width);
}

TEST(ZBuffer, PerspectiveCorrectInterpolationMatchesTheRayHit) {
    // A receding floor with Gouraud shading under a point light: vertex colours are linear in
    // world space across each triangle, so the pixel value at a hit point is the barycentric
    // blend at the hit, which only perspective-correct interpolation reproduces.
    SceneFile scene = sceneFileFromJson(R"({
      "image": {"width": 80, "height": 60},
      "camera": {"eye": [0, 1, 3], "target": [0, 0, -4], "fov": 60},
      "render": {"shading": "gouraud"},
      "materials": {"m": {"ka": 0, "kd": 1}},
      "lights": [{"type": "point", "position": [2, 3, -6], "attenuation": [0, 0.2, 0]}],
      "objects": [{"plane": {"size": 12}, "material": "m", "translate": [0, 0, -3]}]
    })");
    Image image = renderScene(scene);
    const Mesh& floor = scene.scene.meshes[0];
    std::vector<Colour> vertexColour;
    for (std::size_t v = 0; v < floor.positions.size(); ++v)
        vertexColour.push_back(illuminate(
            {floor.positions[v], floor.normals[v], true}, scene.scene.materials[floor.material],
            SpecularModel::Phong, scene.scene.lights, scene.scene.camera.eye));
    double worst = 0;
    int compared = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            Ray ray = pixelRay(scene, x + 0.5f, y + 0.5f);
            for (const auto& t : floor.triangles) {
                Point3 a = floor.positions[t[0]], b = floor.positions[t[1]],
                       c = floor.positions[t[2]];
                if (auto hit = hitTriangle(ray, a, b, c)) {
                    Point3 p = ray.origin + *hit * ray.direction;
                    // Barycentrics of p by areas.
                    Vector3 n = glm::cross(b - a, c - a);
                    float area = glm::dot(n, n);
                    float wa = glm::dot(glm::cross(c - b, p - b), n) / area;
                    float wb = glm::dot(glm::cross(a - c, p - c), n) / area;
                    float wc = 1 - wa - wb;
                    if (std::min({wa, wb, wc}) < 0.01f)
                        continue; // too near an edge to say which triangle the sample took
                    Colour expected =
                        wa * vertexColour[t[0]] + wb * vertexColour[t[1]] + wc * vertexColour[t[2]];
                    worst = std::max(worst, double(glm::length(glm::clamp(expected, 0.0f, 1.0f) -
                                                               image.at(x, y))));
                    ++compared;
                }
            }
        }
    }
    // Vertices snap to 1/256 pixel, which moves the interpolated value by up to half a unit of
    // its screen gradient (~2.5e-4 here); affine interpolation in screen space is off by 0.2.
    EXPECT_GT(compared, 1000);
    EXPECT_LT(worst, 1e-3);
}

const char* kLinearScene = R"({
  "image": {"width": 64, "height": 48},
  "camera": {"eye": [0, 2, 4], "target": [0, 0, -2]},
  "render": {"shading": "%s"},
  "fog": {"color": [0.2, 0.3, 0.4], "z_front": 2, "z_back": 12, "s_front": 1, "s_back": 0.1},
  "materials": {"m": {"color": [0.9, 0.5, 0.2], "ka": 0.3, "kd": 0.7, "ke": [0.05, 0, 0]}},
  "lights": [{"type": "ambient", "color": [0.3, 0.3, 0.3]},
             {"type": "directional", "direction": [-1, -3, -2]}],
  "objects": [{"plane": {"size": 20, "segments": 3}, "material": "m", "rotate": [0, 30, 0]}]
})";

std::string withShading(const char* shading) {
    std::string text = kLinearScene;
    text.replace(text.find("%s"), 2, shading);
    return text;
}

TEST(ZBuffer, GouraudEqualsPhongWhereLightingIsLinear) {
    // A plane under a directional light, no specular: the lit colour is the same at every point,
    // so Gouraud's interpolated vertex colours equal Phong's per-pixel lighting; fog still varies
    // per pixel in both. Flat shading agrees too.
    Image phong = renderScene(sceneFileFromJson(withShading("phong")));
    Image gouraud = renderScene(sceneFileFromJson(withShading("gouraud")));
    Image flat = renderScene(sceneFileFromJson(withShading("flat")));
    float worst = 0, worstFlat = 0;
    for (std::size_t i = 0; i < phong.pixels.size(); ++i) {
        worst = std::max(worst, glm::length(phong.pixels[i] - gouraud.pixels[i]));
        worstFlat = std::max(worstFlat, glm::length(phong.pixels[i] - flat.pixels[i]));
    }
    EXPECT_LT(worst, 1e-5f);
    EXPECT_LT(worstFlat, 1e-5f);
    EXPECT_NE(phong.pixels.front(), phong.pixels[phong.pixels.size() / 2]) << "fog must vary";
}

TEST(ZBuffer, FlatShadingLightsOnceAtTheCentroid) {
    SceneFile scene = sceneFileFromJson(R"({
      "image": {"width": 40, "height": 40},
      "camera": {"eye": [0, 5, 0.01], "target": [0, 0, 0], "fov": 30},
      "render": {"shading": "flat"},
      "materials": {"m": {"ka": 0, "kd": 1, "ks": 0.5, "shininess": 8}},
      "lights": [{"type": "point", "position": [0.6, 1, 0.3], "attenuation": [1, 0, 1]}],
      "objects": [{"cube": {"size": 1}, "material": "m", "translate": [0, -0.5, 0]}]
    })");
    Image image = renderScene(scene);
    // The cube's top face is two triangles; each pixel of one shows that triangle's centroid
    // colour.
    const Mesh& cube = scene.scene.meshes[0];
    std::set<std::array<float, 3>> expected;
    for (const auto& t : cube.triangles) {
        Point3 a = cube.positions[t[0]], b = cube.positions[t[1]], c = cube.positions[t[2]];
        Normal3 n = glm::normalize(glm::cross(b - a, c - a));
        if (n.y < 0.5f)
            continue;
        Colour col = glm::clamp(
            illuminate({(a + b + c) / 3.0f, n, true}, scene.scene.materials[cube.material],
                       SpecularModel::Phong, scene.scene.lights, scene.scene.camera.eye),
            0.0f, 1.0f);
        expected.insert({col.r, col.g, col.b});
    }
    ASSERT_EQ(expected.size(), 2u);
    std::set<std::array<float, 3>> seen;
    for (const Colour& c : image.pixels)
        if (c != Colour(0))
            seen.insert({c.r, c.g, c.b});
    EXPECT_EQ(seen, expected);
}

TEST(ZBuffer, SupersamplingAveragesCoverageOfTheFixedPattern) {
    // A square covering the left part of the view with its right edge at x = 20 + 80/256
    // pixels: pixel 20 is covered by exactly the samples whose x offset is below 80/256 (a
    // sample on a right edge belongs to the neighbour).
    for (int samples : {4, 16, 5}) {
        SceneFile scene = sceneFileFromJson(emissiveScene(
            R"({"eye": [0, 0, 1], "target": [0, 0, 0], "fov": 90})",
            R"([{"plane": {"size": 2}, "material": "glow", "rotate": [90, 0, 0], "translate": [-1.365234375, 0, 0]}])",
            64, 64));
        scene.options.samples = samples;
        Image image = renderScene(scene);
        // The plane spans x in [-2.365234375, -0.365234375]; at depth 1 with fov 90 the view
        // spans [-1, 1] over 64 pixels, so its right edge is at (1 - 0.365234375) * 32 pixels.
        int expectedCovered = 0;
        for (SampleOffset offset : samplePattern(samples))
            expectedCovered += offset.x < 80;
        EXPECT_FLOAT_EQ(image.at(20, 32).r, float(expectedCovered) / samples) << samples;
        EXPECT_EQ(image.at(19, 32), Colour(1));
        EXPECT_EQ(image.at(21, 32), Colour(0));
    }
}

TEST(ZBuffer, SameImageForEveryThreadCount) {
    std::string bunny = std::string(ILLUM_SOURCE_DIR) + "/scenes/models";
    SceneFile scene = sceneFileFromJson(R"({
      "image": {"width": 203, "height": 150},
      "camera": {"eye": [0.5, 1.2, 3], "target": [0, 0.4, 0]},
      "render": {"samples": 4},
      "fog": {"color": [0.5, 0.5, 0.6], "z_front": 2, "z_back": 6},
      "materials": {"a": {"color": [0.8, 0.3, 0.2], "ks": 0.6, "shininess": 40},
                    "b": {"color": [0.3, 0.6, 0.8], "ks": 0.2}},
      "lights": [{"type": "ambient", "color": [0.1, 0.1, 0.1]},
                 {"type": "spot", "position": [1, 3, 1], "direction": [-0.3, -1, -0.3], "angle": 30, "penumbra": 8},
                 {"type": "point", "position": [-2, 2, 2], "attenuation": "inverse-square", "color": [4, 4, 4]}],
      "objects": [{"mesh": "bunny.obj", "material": "a", "scale": 0.1, "shading": "gouraud"},
                  {"sphere": {"segments": 24}, "material": "b", "scale": 0.4, "translate": [1, 0.4, 0], "shading": "flat"},
                  {"plane": {"size": 6}, "material": "b"}]
    })",
                                        bunny);
    RenderOptions one = scene.options, two = scene.options, three = scene.options;
    one.threads = 1;
    two.threads = 2;
    three.threads = 3;
    Image a = renderScene(scene.scene, one), b = renderScene(scene.scene, two),
          c = renderScene(scene.scene, three);
    EXPECT_TRUE(a.pixels == b.pixels);
    EXPECT_TRUE(a.pixels == c.pixels);
}

} // namespace
} // namespace illum
