// The per-term images: the linear passes sum to the beauty image within 1e-5 under every
// algorithm, shading mode and shadow method; per-light passes sum to the whole; the data passes
// hold what they say; the files come out as PNGs beside the beauty or as one multi-layer EXR.
#include <gtest/gtest.h>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <filesystem>

#include "render_memory.h"
#include "render_passes.h"
#include "test_util.h"

namespace illum {
namespace {

namespace fs = std::filesystem;

// Every term the equation has: emission, ambient, a point, a spot and an area light, a mirror
// and a glass ball (reflection, refraction), a translucent card lit from behind, fog, and a
// background the samples at the balls' edges and the sky see.
const char* kScene = R"({
  "image": { "width": 64, "height": 64, "background": [0.1, 0.2, 0.3] },
  "camera": { "eye": [0, 1.6, 5], "target": [0, 0.4, 0], "fov": 50 },
  "render": { "samples": 2, "max_depth": 2 },
  "fog": { "color": [0.5, 0.5, 0.6], "z_front": 3, "z_back": 9, "s_front": 1, "s_back": 0.3 },
  "materials": {
    "floor":  { "color": [0.8, 0.7, 0.6], "ka": 0.2, "kd": 0.7, "ks": 0.3, "shininess": 20 },
    "mirror": { "color": [0.3, 0.3, 0.3], "ka": 0.1, "kd": 0.3, "ks": 0.6, "shininess": 50,
                "reflectivity": 0.5 },
    "glass":  { "color": [1, 1, 1], "ka": 0, "kd": 0.1, "ks": 0.5, "shininess": 80,
                "transparency": 0.7, "ior": 1.5 },
    "glow":   { "color": [1, 1, 1], "ka": 0, "kd": 0.2, "ke": [0.3, 0.1, 0.05] },
    "card":   { "color": [0.9, 0.8, 0.6], "ka": 0.1, "kd": 0.5, "translucency": [0.4, 0.3, 0.2] }
  },
  "lights": [
    { "type": "ambient", "color": [0.2, 0.2, 0.2] },
    { "type": "point", "position": [-2, 4, 3], "color": [0.8, 0.8, 0.8],
      "shadow": { "resolution": 128 } },
    { "type": "spot", "position": [1, 4, 0], "direction": [0, -1, 0], "color": [0.7, 0.6, 0.5],
      "angle": 30, "penumbra": 5, "shadow": { "resolution": 128 } },
    { "type": "area", "position": [0, 3, -2], "u": [0.6, 0, 0], "v": [0, 0, 0.6],
      "color": [4, 4, 4], "samples": 4, "shadow": { "resolution": 128 } }
  ],
  "objects": [
    { "plane": { "size": 6 }, "material": "floor" },
    { "sphere": { "radius": 0.5, "segments": 12 }, "material": "mirror", "translate": [-1, 0.5, 0] },
    { "sphere": { "radius": 0.5, "segments": 12 }, "material": "glass", "translate": [0.4, 0.5, 0.8] },
    { "cube": { "size": 0.5 }, "material": "glow", "translate": [1.4, 0.25, -0.5] },
    { "plane": { "size": 1 }, "material": "card", "translate": [-0.2, 1.2, -1.2], "rotate": [80, 0, 0] }
  ]
})";

Colour linearSum(const PassRender& render, std::size_t pixel) {
    Colour sum(0);
    for (const PassImage& pass : render.passes)
        if (isLinear(pass.pass.kind))
            sum += pass.image.pixels[pixel];
    return sum;
}

const PassImage& passOf(const PassRender& render, Pass pass) {
    for (const PassImage& p : render.passes)
        if (p.pass == pass)
            return p;
    throw std::logic_error("no such pass " + passName(pass));
}

class EveryAlgorithm : public testing::TestWithParam<Hsr> {};

TEST_P(EveryAlgorithm, TheLinearPassesSumToTheBeautyUnderEveryModeAndShadow) {
    SceneFile file = test::sceneFileFromJson(kScene);
    file.options.allPasses = true;
    const Hsr hsr = GetParam();
    for (Shading shading : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        for (Shadows shadows : {Shadows::Map, Shadows::Ray}) {
            RenderOptions options = file.options;
            options.hsr = hsr;
            options.shading = shading;
            options.shadows = shadows;
            SCOPED_TRACE(nameOf(kHsrNames, hsr) + " " + nameOf(kShadingNames, shading) + " " +
                         nameOf(kShadowNames, shadows));
            Stats stats;
            const PassRender render = renderPasses(file.scene, options, stats);
            // Every linear pass there is, each of them not black somewhere.
            std::vector<std::string> names;
            for (const PassImage& pass : render.passes)
                if (isLinear(pass.pass.kind)) {
                    names.push_back(passName(pass.pass));
                    EXPECT_GT(largestChannel(pass.image), 0.01f) << passName(pass.pass);
                }
            EXPECT_EQ(names, (std::vector<std::string>{"emissive", "ambient", "diffuse", "specular",
                                                       "reflection", "refraction", "background",
                                                       "fog_light"}));
            float worst = 0;
            for (std::size_t i = 0; i < render.beauty.pixels.size(); ++i) {
                const Colour d = glm::abs(linearSum(render, i) - render.beauty.pixels[i]);
                worst = std::max({worst, d.r, d.g, d.b});
            }
            EXPECT_LE(worst, 1e-5f);
            // And the beauty is the image render() tones, unchanged by watching it.
            if (shading == Shading::Gouraud) {
                Stats plain;
                ASSERT_EQ(renderLight(file.scene, options, plain).pixels, render.beauty.pixels);
            }
        }
}

INSTANTIATE_TEST_SUITE_P(RenderPasses, EveryAlgorithm,
                         testing::Values(Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast),
                         [](const auto& p) { return nameOf(kHsrNames, p.param); });

TEST(RenderPasses, EachLightsPassesSumToTheWholeAndShadowsAreEachLights) {
    SceneFile file = test::sceneFileFromJson(kScene);
    RenderOptions options = file.options;
    options.shadows = Shadows::Ray;
    options.passes = {{PassKind::Diffuse},     {PassKind::Diffuse, 1},  {PassKind::Diffuse, 2},
                      {PassKind::Diffuse, 3},  {PassKind::Specular},    {PassKind::Specular, 1},
                      {PassKind::Specular, 2}, {PassKind::Specular, 3}, {PassKind::Shadow}};
    Stats stats;
    const PassRender render = renderPasses(file.scene, options, stats);
    // shadow: one image for each light that is not ambient.
    std::vector<std::string> names;
    for (const PassImage& pass : render.passes)
        names.push_back(passName(pass.pass));
    EXPECT_EQ(names.back(), "shadow_3");
    EXPECT_EQ(names[names.size() - 3], "shadow_1");
    for (PassKind kind : {PassKind::Diffuse, PassKind::Specular}) {
        const Image& whole = passOf(render, {kind}).image;
        for (std::size_t i = 0; i < whole.pixels.size(); ++i) {
            Colour sum(0);
            for (int light = 1; light <= 3; ++light)
                sum += passOf(render, {kind, light}).image.pixels[i];
            const Colour d = glm::abs(sum - whole.pixels[i]);
            ASSERT_LE(std::max({d.r, d.g, d.b}), 1e-6f) << "pixel " << i;
        }
    }
    // Visibility is a fraction; the floor under the balls is in the point light's shadow.
    const Image& shadow = passOf(render, {PassKind::Shadow, 1}).image;
    float least = 1;
    for (const Colour& c : shadow.pixels) {
        EXPECT_GE(c.r, 0.0f);
        EXPECT_LE(c.r, 1.0f);
        least = std::min(least, c.r);
    }
    EXPECT_EQ(least, 0.0f);
    EXPECT_EQ(largestChannel(shadow), 1.0f);
}

TEST(RenderPasses, DataPassesHoldTheirValues) {
    // A plane facing the eye head on at eye distance 4, fog from z 2 to 6: z = 4, s halfway.
    SceneFile file = test::sceneFileFromJson(R"({
      "image": { "width": 16, "height": 16 },
      "camera": { "eye": [0, 0, 4], "target": [0, 0, 0], "fov": 30 },
      "fog": { "color": [1, 1, 1], "z_front": 2, "z_back": 6, "s_front": 1, "s_back": 0 },
      "materials": { "m": { "color": [0.5, 0.25, 1], "kd": 0.8 } },
      "lights": [ { "type": "directional", "direction": [0, 0, -1], "color": [1, 1, 1] } ],
      "objects": [ { "plane": { "size": 10 }, "material": "m", "rotate": [90, 0, 0] } ]
    })");
    RenderOptions options = file.options;
    options.allPasses = true;
    for (Hsr hsr : {Hsr::ZBuffer, Hsr::Raycast}) {
        options.hsr = hsr;
        Stats stats;
        const PassRender render = renderPasses(file.scene, options, stats);
        const Colour depth = passOf(render, {PassKind::Depth}).image.at(8, 8);
        const Colour fog = passOf(render, {PassKind::Fog}).image.at(8, 8);
        const Colour normal = passOf(render, {PassKind::Normal}).image.at(8, 8);
        const Colour albedo = passOf(render, {PassKind::Albedo}).image.at(8, 8);
        const Colour object = passOf(render, {PassKind::Object}).image.at(8, 8);
        EXPECT_NEAR(depth.r, 4.0f, 0.05f);
        EXPECT_NEAR(fog.r, 0.5f, 0.02f);
        EXPECT_NEAR(normal.z, 1.0f, 1e-5f);
        EXPECT_NEAR(albedo.r, 0.4f, 1e-6f);
        EXPECT_NEAR(albedo.g, 0.2f, 1e-6f);
        EXPECT_GT(object.r + object.g + object.b, 0.5f);
        // The fog's share and the diffuse, fogged: s kd Od + (1 - s) I_fog.
        const Colour diffuse = passOf(render, {PassKind::Diffuse}).image.at(8, 8);
        const Colour fogLight = passOf(render, {PassKind::FogLight}).image.at(8, 8);
        EXPECT_NEAR(diffuse.r, fog.r * 0.4f, 1e-5f);
        EXPECT_NEAR(fogLight.g, 1 - fog.r, 1e-5f);
    }
}

TEST(RenderPasses, PassListsParseAndNameBadEntries) {
    bool all = false;
    std::vector<Pass> passes = parsePassList("diffuse:1,normal", all);
    EXPECT_FALSE(all);
    EXPECT_EQ(passes, (std::vector<Pass>{{PassKind::Diffuse, 1}, {PassKind::Normal}}));
    EXPECT_TRUE(parsePassList("all", all).empty());
    EXPECT_TRUE(all);
    EXPECT_THROW(parsePassList("difuse", all), UsageError);
    EXPECT_THROW(parsePassList("depth:1", all), UsageError);
    EXPECT_THROW(parsePassList("diffuse:x", all), UsageError);
    for (const char* empty : {"", "diffuse,", ",diffuse", "diffuse,,normal"})
        EXPECT_THROW(parsePassList(empty, all), UsageError) << empty;
    std::vector<Light> lights(2);
    lights[0].type = LightType::Ambient;
    lights[1].type = LightType::Point;
    EXPECT_EQ(passLightProblem({PassKind::Diffuse, 2}, lights),
              "the pass diffuse:2 names light 2, but the scene has 2 lights (0 to 1)");
    EXPECT_EQ(passLightProblem({PassKind::Diffuse, 1}, lights), "");
    EXPECT_EQ(passLightProblem({PassKind::Shadow, 0}, lights),
              "the pass shadow:0 names light 0, an ambient light: its term is the pass ambient");
    EXPECT_EQ(passPath("out/a.PNG", {PassKind::Shadow, 0}), "out/a.shadow_0.png");
    EXPECT_EQ(passPath("a", {PassKind::Depth}), "a.depth.png");
}

TEST(RenderPasses, PngsBesideTheBeautyWhichIsUnchanged) {
    test::TempDir dir;
    SceneFile file = test::sceneFileFromJson(kScene);
    file.options.width = file.options.height = 24;
    file.options.passes = {{PassKind::Diffuse}, {PassKind::Depth}, {PassKind::Object}};
    Stats stats;
    renderToFile(file.scene, file.options, (dir / "out.png").string(), stats);
    RenderOptions plain = file.options;
    plain.passes.clear();
    renderToFile(file.scene, plain, (dir / "plain.png").string(), stats);
    EXPECT_EQ(test::readFile(dir / "out.png"), test::readFile(dir / "plain.png"));
    for (const char* name : {"out.diffuse.png", "out.depth.png", "out.object.png"})
        EXPECT_TRUE(fs::exists(dir / name)) << name;
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 5);
}

TEST(RenderPasses, APassImageNeverOverwritesTheScenesInputs) {
    test::TempDir dir;
    // The scene file is named as -o out.png's diffuse pass would be.
    const std::string scenePath = dir.write("out.diffuse.png", kScene);
    SceneFile file = loadScene(scenePath);
    file.options.width = file.options.height = 8;
    file.options.passes = {{PassKind::Depth}, {PassKind::Diffuse}};
    Stats stats;
    EXPECT_THROW(renderToFile(file.scene, file.options, (dir / "out.png").string(), stats),
                 UsageError);
    EXPECT_EQ(test::readFile(scenePath), kScene);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(RenderPasses, OneMultiLayerExrReadBackWithOpenExr) {
    test::TempDir dir;
    SceneFile file = test::sceneFileFromJson(kScene);
    file.options.width = file.options.height = 24;
    file.options.passes = {{PassKind::Diffuse, 1}, {PassKind::Depth}, {PassKind::Specular}};
    const std::string path = (dir / "out.exr").string();
    Stats stats;
    renderToFile(file.scene, file.options, path, stats);
    const PassRender render = renderPasses(file.scene, file.options, stats);

    Imf::InputFile exr(path.c_str());
    const Imf::ChannelList& channels = exr.header().channels();
    std::vector<std::string> names;
    for (auto c = channels.begin(); c != channels.end(); ++c) {
        names.push_back(c.name());
        EXPECT_EQ(c.channel().type, Imf::FLOAT) << c.name();
    }
    // OpenEXR keeps channels sorted by name.
    EXPECT_EQ(names,
              (std::vector<std::string>{"B", "G", "R", "depth.Y", "diffuse_1.B", "diffuse_1.G",
                                        "diffuse_1.R", "specular.B", "specular.G", "specular.R"}));
    const std::size_t n = 24 * 24;
    std::vector<float> r(n), depth(n), diffuseG(n), specularB(n);
    const Imath::Box2i window = exr.header().dataWindow();
    Imf::FrameBuffer frame;
    frame.insert("R", Imf::Slice::Make(Imf::FLOAT, r.data(), window));
    frame.insert("depth.Y", Imf::Slice::Make(Imf::FLOAT, depth.data(), window));
    frame.insert("diffuse_1.G", Imf::Slice::Make(Imf::FLOAT, diffuseG.data(), window));
    frame.insert("specular.B", Imf::Slice::Make(Imf::FLOAT, specularB.data(), window));
    exr.setFrameBuffer(frame);
    exr.readPixels(window.min.y, window.max.y);
    for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(r[i], render.beauty.pixels[i].r) << i;
        ASSERT_EQ(depth[i], render.passes[1].image.pixels[i].r) << i;
        ASSERT_EQ(diffuseG[i], render.passes[0].image.pixels[i].g) << i;
        ASSERT_EQ(specularB[i], render.passes[2].image.pixels[i].b) << i;
    }
}

TEST(RenderPasses, TheMemoryEstimateCountsThePassBuffers) {
    SceneFile file = test::sceneFileFromJson(kScene);
    const std::uint64_t without = estimateRenderBytes(file.scene, file.options);
    file.options.passes = {{PassKind::Diffuse}, {PassKind::Normal}};
    const std::uint64_t with = estimateRenderBytes(file.scene, file.options);
    EXPECT_GE(with - without, 2 * 3 * 64 * 64 * sizeof(Colour));
}

} // namespace
} // namespace illum
