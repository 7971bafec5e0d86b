// Path tracing (gi/path_tracer) against what it must give: the white furnace's closed form, the
// local model where the two models meet (one point light, one bounce), an error that falls as
// 1 / spp, colour bleeding in the Cornell box, and the same bytes on any thread count and
// however the samples were split by --time-limit. The many-sample checks are in the suite
// PathTraceStatistics (Release only); the cheap ones here take the same code paths.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>

#include "gi/emitters.h"
#include "gi/path_tracer.h"
#include "test_util.h"

namespace illum {
namespace {

const std::string kCornell = std::string(ILLUM_SOURCE_DIR) + "/scenes/37-cornell-box.json";

double meanOf(const Image& image, int channel = -1) {
    double sum = 0;
    for (const Colour& c : image.pixels)
        sum += channel < 0 ? (c.r + c.g + c.b) / 3 : c[channel];
    return sum / double(image.pixels.size());
}

// Scene 37's options, path traced at `side` x `side` pixels and `samples` per pixel.
RenderOptions cornellOptions(const SceneFile& file, int side, int samples) {
    RenderOptions options = file.options;
    options.gi = Gi::Path;
    options.width = options.height = side;
    options.samples = samples;
    return options;
}

Image light(const SceneFile& file, const RenderOptions& options) {
    Stats stats;
    return renderLight(file.scene, options, stats);
}

// A closed sphere of albedo rho and emission E, seen from its centre: every path gathers E at
// each vertex, rho times less each bounce, so L = E (1 + rho + ... + rho^D) =
// E (1 - rho^(D+1)) / (1 - rho) with D = max_depth (Russian roulette keeps the mean). Flat
// shading: a closed polyhedron is a furnace exactly; smooth normals would let paths leak.
SceneFile furnace(float rho, float emission, int maxDepth, int samples, int side) {
    const std::string r = std::to_string(rho), e = std::to_string(emission);
    return test::sceneFileFromJson(R"({"image": {"width": )" + std::to_string(side) +
                                   R"(, "height": )" + std::to_string(side) + R"(},
          "camera": {"eye": [0, 0, 0], "target": [0, 0, -1], "fov": 90, "near": 0.01},
          "render": {"gi": "path", "shading": "flat", "samples": )" +
                                   std::to_string(samples) + R"(, "max_depth": )" +
                                   std::to_string(maxDepth) + R"(},
          "materials": {"shell": {"color": [1, 1, 1], "ka": 0, "kd": )" +
                                   r + R"(, "ke": [)" + e + "," + e + "," + e + R"(]}},
          "objects": [{"sphere": {"radius": 1, "segments": 12}, "material": "shell"}]})");
}

double furnaceRadiance(double rho, double emission, int maxDepth) {
    return emission * (1 - std::pow(rho, maxDepth + 1)) / (1 - rho);
}

// The furnace checked: the image mean within `meanTolerance` and every 8 x 8 block's within
// `blockTolerance` of the closed form.
void expectFurnace(float rho, int maxDepth, int samples, int side, double meanTolerance,
                   double blockTolerance) {
    SCOPED_TRACE(testing::Message() << "rho " << rho << ", max_depth " << maxDepth);
    const SceneFile file = furnace(rho, 0.5f, maxDepth, samples, side);
    const Image image = light(file, file.options);
    const double expected = furnaceRadiance(rho, 0.5, maxDepth);
    EXPECT_NEAR(meanOf(image), expected, meanTolerance * expected);
    for (int by = 0; by < side; by += 8)
        for (int bx = 0; bx < side; bx += 8) {
            double sum = 0;
            for (int y = by; y < by + 8; ++y)
                for (int x = bx; x < bx + 8; ++x)
                    sum += image.at(x, y).g;
            EXPECT_NEAR(sum / 64, expected, blockTolerance * expected) << bx << ", " << by;
        }
}

// Cheap: the same furnace at a few samples, within its noise (and not black).
TEST(PathTracer, FurnaceAtFewSamples) {
    expectFurnace(0.5f, 6, 4, 8, 0.05, 0.05);
}

TEST(PathTraceStatistics, WhiteFurnace) {
    expectFurnace(0.5f, 16, 1024, 16, 0.01, 0.02);
    expectFurnace(0.9f, 8, 1024, 8, 0.01, 0.02);
}

// Where the two models are the same equation: one point light, a Lambertian floor, no ambient,
// nothing else to bounce off, and path tracing with max_depth 1 (direct light only). The local
// model's kd Ip N.L Od f_att is the path tracer's (kd Od / pi) (pi Ip f_att N.L): the light's
// power is pi Ip, so that the two agree. They differ only where a pixel's 64 samples lie
// (a lattice, and R2), which is within 1% here.
TEST(PathTracer, DirectLightEqualsTheLocalModel) {
    SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 32, "height": 24},
      "camera": {"eye": [0, 3, 3], "target": [0, 0, 0], "fov": 40},
      "render": {"samples": 64, "max_depth": 1},
      "materials": {"floor": {"color": [0.9, 0.6, 0.3], "ka": 0, "kd": 0.8}},
      "lights": [{"type": "point", "position": [0.5, 3, 0.5], "color": [4, 4, 4],
                  "attenuation": "inverse-square"}],
      "objects": [{"plane": {"size": 40}, "material": "floor"}]})");
    const Image local = light(file, file.options);
    RenderOptions path = file.options;
    path.gi = Gi::Path;
    const Image traced = light(file, path);
    ASSERT_GT(meanOf(local), 0.05);
    EXPECT_NEAR(meanOf(traced), meanOf(local), 2e-3 * meanOf(local));
    float worst = 0;
    for (std::size_t i = 0; i < local.pixels.size(); ++i)
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(traced.pixels[i][c] - local.pixels[i][c]) /
                                        std::max(0.01f, local.pixels[i][c]));
    EXPECT_LT(worst, 0.01f);
}

// The fraction of pixels whose channels are all within `tolerance` of `reference`'s (relative,
// over at least 0.01).
double fractionWithin(const Image& image, const Image& reference, float tolerance) {
    std::size_t close = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        bool all = true;
        for (int c = 0; c < 3; ++c)
            all = all && std::abs(image.pixels[i][c] - reference.pixels[i][c]) <=
                             tolerance * std::max(0.01f, reference.pixels[i][c]);
        close += all;
    }
    return double(close) / double(image.pixels.size());
}

// Maps and vertex colours modulate a path's material as they do the local model's Phong
// shading: direct light alone (max_depth 1) on a diffuse floor then gives the local picture,
// here under a checker colour map (nearest: its edge pixels differ by where their samples
// fall), a normal map tilting every normal alike, and vertex colours varying across the floor.
// Each mapped picture is far from the plain one, so a tracer reading no map fails.
TEST(PathTracer, MapsAndVertexColoursModulateAsInTheLocalModel) {
    // A diffuse floor whose material adds `maps`, naming the textures `textures` defines.
    auto floor = [](const std::string& textures, const std::string& maps) {
        return test::sceneFileFromJson(R"({
          "image": {"width": 32, "height": 24},
          "camera": {"eye": [0, 3, 3], "target": [0, 0, 0], "fov": 40},
          "render": {"samples": 32, "max_depth": 1, "shading": "phong"},
          "textures": {)" + textures + R"(},
          "materials": {"floor": {"color": [0.9, 0.6, 0.3], "ka": 0, "kd": 0.8)" +
                                       maps + R"(}},
          "lights": [{"type": "point", "position": [0.5, 3, 0.5], "color": [4, 4, 4],
                      "attenuation": "inverse-square"}],
          "objects": [{"plane": {"size": 8, "segments": 8}, "material": "floor"}]})");
    };
    SceneFile coloured = floor("", "");
    RenderOptions path = coloured.options;
    path.gi = Gi::Path;
    const Image plain = light(coloured, path);
    Mesh& mesh = coloured.scene.meshes.at(0);
    ASSERT_GT(mesh.positions.size(), 4u);
    mesh.colours.clear();
    for (const Point3& p : mesh.positions)
        mesh.colours.push_back({0.5f + p.x / 8, 1, 0.5f - p.z / 8, 1});
    const SceneFile cases[] = {
        floor(R"("checks": {"checker": {"colors": [[1, 0.2, 0.2], [0.2, 0.3, 1]], "squares": 4},
                            "filter": "nearest"})",
              R"(, "color_map": "checks")"),
        floor(R"("tilt": {"checker": {"colors": [[0.85, 0.5, 0.8], [0.85, 0.5, 0.8]],
                                      "squares": 1}})",
              R"(, "normal_map": "tilt")"),
        coloured};
    for (const SceneFile& file : cases) {
        SCOPED_TRACE(&file - cases);
        const Image local = light(file, file.options);
        const Image traced = light(file, path);
        double apart = 0;
        for (int c = 0; c < 3; ++c) {
            ASSERT_GT(meanOf(local, c), 0.02);
            EXPECT_NEAR(meanOf(traced, c), meanOf(local, c), 5e-3 * meanOf(local, c));
            apart = std::max(apart, std::abs(meanOf(plain, c) / meanOf(local, c) - 1));
        }
        EXPECT_GT(apart, 0.1);
        EXPECT_GT(fractionWithin(traced, local, 0.02f), 0.85);
    }
}

TEST(PathTracer, SameBytesOnAnyThreadCount) {
    const SceneFile file = loadScene(kCornell);
    RenderOptions options = cornellOptions(file, 20, 3);
    options.threads = 1;
    const Image one = light(file, options);
    options.threads = 3;
    const Image three = light(file, options);
    ASSERT_GT(meanOf(one), 0.01);
    EXPECT_EQ(one.pixels, three.pixels);
}

// Scene 37's area light is local_only: it lights the local model in the emissive quad's place,
// and the global methods leave it out, so the quad's light is counted once. Path tracing gives
// the same bytes without it; the same light not marked local_only adds about as much again (it
// sits where the quad is, with radiance ke / pi, pi times that under the path tracer).
TEST(PathTracer, ALocalOnlyLightLightsTheLocalModelAlone) {
    SceneFile file = loadScene(kCornell);
    ASSERT_EQ(file.scene.lights.size(), 2u);
    ASSERT_TRUE(file.scene.lights[1].localOnly);
    const RenderOptions options = cornellOptions(file, 16, 2);
    const Image with = light(file, options);
    SceneFile without = file;
    without.scene.lights.pop_back();
    EXPECT_EQ(with.pixels, light(without, options).pixels);
    SceneFile twice = file;
    twice.scene.lights[1].localOnly = false;
    const double ratio = meanOf(light(twice, options)) / meanOf(with);
    EXPECT_GT(ratio, 1.5);
    EXPECT_LT(ratio, 2.5);
    // The local model is lit by it: brighter than by the ambient light (and the quad's own ke,
    // which lights nothing) alone.
    RenderOptions local = options;
    local.gi = Gi::None;
    local.shadows = Shadows::None;
    EXPECT_GT(meanOf(light(file, local)), 1.2 * meanOf(light(without, local)));
}

// An emissive plane filling a 1 x 1 view, seen directly (max_depth 0): every sample is ke = 0.1,
// so the pixel is 0.1 at any count. A float sum of 65536 such samples drifts by 6e-5 of itself
// (each addition rounds to the sum's last bit); a double one does not.
TEST(PathTracer, ManySamplesSumWithoutDrift) {
    SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 1, "height": 1},
      "camera": {"eye": [0, 1, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 10},
      "render": {"gi": "path", "samples": 65536, "max_depth": 0},
      "materials": {"glow": {"ka": 0, "kd": 0, "ke": [0.1, 0.1, 0.1]}},
      "objects": [{"plane": {"size": 40}, "material": "glow"}]})");
    const Image image = light(file, file.options);
    EXPECT_NEAR(image.at(0, 0).g, 0.1f, 1e-7f);
}

// A Lambertian square (kd 0.5, Od (1, .5, .25)) under a white sky, no lights: every path
// gathers the sky once, so a hit sees kd Od exactly, (0.5, 0.25, 0.125). Fog of colour (0, 1, 0)
// with s = 0.5 at every depth cues it as the local model does, to 0.5 I + 0.5 (0, 1, 0); a
// camera ray past the square's edge sees the sky unfogged.
TEST(PathTracer, FogCuesWhatACameraRayBringsBack) {
    const SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 8, "height": 8, "background": [1, 1, 1]},
      "camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 60},
      "render": {"gi": "path", "samples": 2},
      "materials": {"m": {"color": [1, 0.5, 0.25], "ka": 0, "kd": 0.5}},
      "objects": [{"plane": {"size": 2}, "material": "m"}],
      "fog": {"color": [0, 1, 0], "z_front": 0, "z_back": 10, "s_front": 0.5, "s_back": 0.5}})");
    const Image image = light(file, file.options);
    test::expectNear(image.at(4, 4), {0.25f, 0.625f, 0.0625f});
    test::expectNear(image.at(0, 0), {1, 1, 1});
}

// Two emissive triangles, the second with a 1e-9 share of the power: in a float CDF the first's
// running sum rounds to 1 and the second could never be drawn, though its density says it is.
TEST(PathTracer, AnEmitterWithATinyShareIsStillDrawn) {
    Scene scene;
    Material glow;
    glow.ke = Colour(1);
    scene.materials = {glow};
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {5 + 1e-4f, 0, 0}, {5, 1e-5f, 0}};
    mesh.normals.assign(6, Normal3(0, 0, 1));
    mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
    scene.meshes = {mesh};
    const Emitters emitters(scene);
    EXPECT_LT(emitters.sampleTriangle(0.5, {0.3f, 0.3f}).point.x, 1);
    EXPECT_GT(emitters.sampleTriangle(1 - 5e-10, {0.3f, 0.3f}).point.x, 4);
}

// A sample that comes out NaN (here: a mesh whose vertex normals are NaN, so the BSDF's frame
// is) is left out of its pixel, which stays finite, and the render says how many were.
TEST(PathTracer, NonFiniteSamplesAreLeftOutAndCounted) {
    SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 4, "height": 4},
      "camera": {"eye": [0, 3, 3], "target": [0, 0, 0], "fov": 40},
      "render": {"gi": "path", "samples": 2, "max_depth": 2, "shading": "phong"},
      "materials": {"floor": {"ka": 0, "kd": 0.8}},
      "lights": [{"type": "point", "position": [0.5, 3, 0.5], "color": [4, 4, 4]}],
      "objects": [{"plane": {"size": 40}, "material": "floor"}]})");
    for (Normal3& n : file.scene.meshes[0].normals)
        n = Normal3(std::numeric_limits<float>::quiet_NaN());
    Stats stats;
    const Image image = renderLight(file.scene, file.options, stats);
    for (const Colour& c : image.pixels)
        EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
    bool said = false;
    for (const std::string& w : stats.warnings)
        said = said || w.find("were not finite") != std::string::npos;
    EXPECT_TRUE(said);
}

// A material that reflects more than arrives is named once, with the model file it comes
// from: two files each with a material "m", one of them drawn twice, give two warnings; the
// scene's own material none of a file.
TEST(PathTracer, AMaterialThatMakesEnergyIsNamedOnceWithItsFile) {
    test::TempDir dir;
    const std::string triangle = "mtllib m.mtl\nusemtl m\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    for (const char* folder : {"a", "b"}) {
        std::filesystem::create_directory(dir / folder);
        dir.write(std::string(folder) + "/m.obj", triangle);
        dir.write(std::string(folder) + "/m.mtl", "newmtl m\nKd 1 1 1\nKs 1 1 1\n");
    }
    const SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 2, "height": 2},
      "camera": {"eye": [0, 0, 3], "target": [0, 0, 0]},
      "render": {"gi": "path", "samples": 1, "max_depth": 1},
      "materials": {"s": {"kd": 1, "ks": 1}},
      "lights": [{"type": "point", "position": [0, 0, 3]}],
      "objects": [{"mesh": "a/m.obj"}, {"mesh": "a/m.obj"}, {"mesh": "b/m.obj"},
                  {"plane": {"size": 1}, "material": "s"}]})",
                                                   dir.path().string());
    Stats stats;
    renderLight(file.scene, file.options, stats);
    std::vector<std::string> said;
    for (const std::string& w : stats.warnings)
        if (w.find("exceed 1") != std::string::npos)
            said.push_back(w.substr(0, w.find(':')));
    EXPECT_EQ(said, (std::vector<std::string>{"material \"s\"",
                                              "material \"m\" of " + (dir / "a/m.obj").string(),
                                              "material \"m\" of " + (dir / "b/m.obj").string()}));
}

// --time-limit stops at a whole number of samples per pixel, and the image is the one asked for
// with that many: here the limit is past after the first, which is always taken.
TEST(PathTracer, TimeLimitStopsAtAWholeSamplePerPixelAndSaysSo) {
    const SceneFile file = loadScene(kCornell);
    RenderOptions options = cornellOptions(file, 12, 1);
    const Image one = light(file, options);
    options.samples = 50;
    options.timeLimit = 1e-9;
    Stats stats;
    const Image limited = renderLight(file.scene, options, stats);
    EXPECT_EQ(limited.pixels, one.pixels);
    ASSERT_EQ(stats.notes.size(), 1u);
    EXPECT_NE(stats.notes[0].find("1 of 50 samples per pixel"), std::string::npos)
        << stats.notes[0];
}

// Russian roulette, the glass and mirror lobes and an area light met by BSDF rays, cheaply: a
// glass ball and a mirror under a disc light in a closed room; finite, not black.
TEST(PathTracer, GlassMirrorAndAreaLightGiveFiniteLight) {
    const SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 16, "height": 12},
      "camera": {"eye": [0, 1, 1.8], "target": [0, 0.5, 0], "fov": 60},
      "render": {"gi": "path", "samples": 4, "max_depth": 6},
      "materials": {
        "wall": {"color": [0.8, 0.8, 0.8], "kd": 0.9, "ks": 0.1, "shininess": 20},
        "glass": {"kd": 0, "transparency": 1, "ior": 1.5, "fresnel": true},
        "mirror": {"kd": 0, "reflectivity": 0.9, "gloss": 5},
        "veil": {"kd": 0.2, "translucency": 0.6}},
      "lights": [{"type": "area", "position": [0, 1.9, 0], "radius": 0.3,
                  "direction": [0, -1, 0], "color": [3, 3, 3]},
                 {"type": "spot", "position": [1, 1.5, 1], "direction": [-1, -1, -1],
                  "angle": 30, "color": [1, 1, 1]}],
      "objects": [{"cube": {"size": 4}, "material": "wall"},
                  {"sphere": {"radius": 0.4, "segments": 16}, "material": "glass",
                   "translate": [-0.5, 0.4, 0]},
                  {"sphere": {"radius": 0.3, "segments": 16}, "material": "mirror",
                   "translate": [0.5, 0.3, 0]},
                  {"plane": {"size": 0.5}, "material": "veil", "rotate": [90, 0, 0],
                   "translate": [0, 0.5, 0.8]}]})");
    Stats stats;
    const Image image = renderLight(file.scene, file.options, stats);
    for (const Colour& c : image.pixels)
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
    EXPECT_GT(meanOf(image), 0.01);
    EXPECT_GT(stats.rays.refraction, 0);
    EXPECT_GT(stats.rays.shadow, 0);
}

// The mean squared error against a 4096-spp reference falls as 1 / spp: the estimator is
// unbiased. A render of N samples per pixel uses the reference's first N, so the expected error
// is sigma^2 (1 / N - 1 / 4096), whose log-log slope over 16 to 256 is -1.02.
TEST(PathTraceStatistics, ErrorFallsAsOneOverSamples) {
    SceneFile file = loadScene(kCornell);
    RenderOptions options = cornellOptions(file, 8, 4096);
    file.scene.camera.fov = 8; // the back wall beside the red wall: no edges in view
    file.scene.camera.target = {420, 420, 559.2f};
    const Image reference = light(file, options);
    ASSERT_GT(meanOf(reference), 0.01);
    std::vector<double> xs, ys;
    for (int n = 16; n <= 256; n *= 2) {
        options.samples = n;
        const Image image = light(file, options);
        double error = 0;
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            const Colour d = image.pixels[i] - reference.pixels[i];
            error += glm::dot(d, d);
        }
        xs.push_back(std::log(double(n)));
        ys.push_back(std::log(error / double(image.pixels.size())));
    }
    const double mx = std::accumulate(xs.begin(), xs.end(), 0.0) / double(xs.size());
    const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / double(ys.size());
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
        sxy += (xs[i] - mx) * (ys[i] - my);
        sxx += (xs[i] - mx) * (xs[i] - mx);
    }
    EXPECT_NEAR(sxy / sxx, -1, 0.15);
}

// Colour bleeding: the back wall near the red wall is redder than near the green wall under
// path tracing, and the same colour at both under the local model, whose ambient term knows no
// walls.
TEST(PathTraceStatistics, CornellBoxBleedsColourOntoTheWhiteWalls) {
    SceneFile file = loadScene(kCornell);
    RenderOptions options = file.options;
    options.width = options.height = 32;
    options.samples = 64;
    auto redness = [](const Image& image, int x0) { // red over green, a patch of the back wall
        double r = 0, g = 0;
        for (int y = 9; y < 13; ++y)
            for (int x = x0; x < x0 + 3; ++x) {
                r += image.at(x, y).r;
                g += image.at(x, y).g;
            }
        return r / g;
    };
    const Image local = light(file, options);
    // The local model's area light and ambient light mix in a slightly different share on
    // each side; no bounce tints either.
    EXPECT_NEAR(redness(local, 8), redness(local, 21), 1e-3 * redness(local, 21));
    options.gi = Gi::Path;
    const Image traced = light(file, options);
    ASSERT_GT(meanOf(traced), 0.01);
    EXPECT_GT(redness(traced, 8), 1.15 * redness(traced, 21));
}

} // namespace
} // namespace illum
