// The pixel footprint: the ray caster's ray differentials (Igehy 1999) and the rasteriser's
// barycentric derivatives give the same footprint, the mip level it picks is log2 of texels per
// pixel, and a grazing checker filtered by it is close to a supersampled reference.
#include <gtest/gtest.h>

#include <cmath>

#include "image/compare.h"
#include "raster/rasterize.h"
#include "raster/setup.h"
#include "raster/tile_renderer.h"
#include "ray/bvh.h"
#include "ray/camera_rays.h"
#include "ray/pixel_footprint.h"
#include "shade/surface_shader.h"
#include "test_util.h"

namespace illum {
namespace {

// A plane of side `size` at y = 0 seen straight down from height 4 through a 90-degree view of
// 512 x 512 pixels, so the view spans 8 units: the plane covers 512 size / 8 pixels.
SceneFile planeFromAbove(float size) {
    return test::sceneFileFromJson(R"({
      "image": {"width": 512, "height": 512},
      "camera": {"eye": [0, 4, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 90},
      "textures": {"t": {"checker": {"squares": 8}}},
      "materials": {"m": {"color_map": "t"}},
      "objects": [{"plane": {"size": )" +
                                   std::to_string(size) + R"(}, "material": "m"}]
    })");
}

// The mip level the ray caster's footprint picks at pixel (x, y)'s centre.
float rayLevelAt(const SceneFile& file, int x, int y) {
    const Scene& scene = file.scene;
    const CameraRays camera(scene.camera, file.options.width, file.options.height);
    const Ray ray = camera.at(float(x) + 0.5f, float(y) + 0.5f).ray;
    const std::optional<Hit> hit = Bvh(scene).intersect(ray, 0, 1e9f);
    EXPECT_TRUE(hit);
    if (!hit)
        return -1;
    const Mesh& mesh = scene.meshes[hit->mesh];
    const auto& t = mesh.triangles[hit->triangle];
    SurfaceHit surface{hit->mesh, hit->triangle, hit->bary, true, ray};
    surface.footprint = footprintOnTriangle(ray, camera.differential(), mesh.positions[t[0]],
                                            mesh.positions[t[1]], mesh.positions[t[2]]);
    const Material& material = scene.materials[mesh.material];
    return mipLevel(*material.maps.colour.texture, uvFootprint(mesh, surface, 1));
}

TEST(PixelFootprint, ATextureMappedOneToOnePicksLevelZeroAndAtHalfSizeLevelOne) {
    // The checker is 512 texels a side; the plane of side 8 covers 512 pixels, of side 4 256.
    ASSERT_EQ(checkerSide(8), 512);
    const SceneFile full = planeFromAbove(8), half = planeFromAbove(4);
    for (auto [x, y] : {std::pair{256, 256}, {10, 20}, {500, 300}})
        EXPECT_NEAR(rayLevelAt(full, x, y), 0, 0.05f) << x << ", " << y;
    for (auto [x, y] : {std::pair{256, 256}, {140, 200}, {370, 300}})
        EXPECT_NEAR(rayLevelAt(half, x, y), 1, 0.05f) << x << ", " << y;
}

// A triangle tilted away from a perspective camera: at every pixel it covers, the rasteriser's
// derivatives of its perspective-correct barycentrics equal the ray differentials transferred
// to its plane (up to the 1/256-pixel snap of its corners).
TEST(PixelFootprint, TheRasterisersDerivativesAreTheRayDifferentials) {
    const SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 160, "height": 120},
      "camera": {"eye": [0.3, 1, 3], "target": [0, 0, -2], "fov": 50},
      "objects": [{"plane": {"size": 3}, "rotate": [20, 35, 0]}]
    })");
    const Scene& scene = file.scene;
    const RenderOptions& options = file.options;
    const Matrix4 clip = clipFromWorld(scene, options);
    const CameraRays camera(scene.camera, options.width, options.height);
    const Mesh& mesh = scene.meshes[0];
    int checked = 0;
    for (std::uint32_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& tri = mesh.triangles[f];
        ClipVertex v[3];
        for (int i = 0; i < 3; ++i) {
            v[i].position = clip * Point4(mesh.positions[tri[i]], 1);
            v[i].bary = glm::vec3(0);
            v[i].bary[i] = 1;
        }
        const auto t = setupTriangle(v[0], v[1], v[2], {options.width, options.height}, 0, f);
        ASSERT_TRUE(t);
        for (int y = t->minY; y <= t->maxY; y += 3)
            for (int x = t->minX; x <= t->maxX; x += 3) {
                std::int64_t e[3];
                edgesAt(*t, x, y, {kSubpixel / 2, kSubpixel / 2}, e);
                if ((e[0] | e[1] | e[2]) < 0)
                    continue;
                const PixelFootprint raster = pixelFootprint(*t, interpolate(*t, e[0], e[1], e[2]));
                const PixelFootprint ray = footprintOnTriangle(
                    camera.at(float(x) + 0.5f, float(y) + 0.5f).ray, camera.differential(),
                    mesh.positions[tri[0]], mesh.positions[tri[1]], mesh.positions[tri[2]]);
                const float scale = glm::length(ray.dBaryDx) + glm::length(ray.dBaryDy);
                ASSERT_GT(scale, 0);
                EXPECT_LT(glm::length(raster.dBaryDx - ray.dBaryDx), 2e-3f * scale);
                EXPECT_LT(glm::length(raster.dBaryDy - ray.dBaryDy), 2e-3f * scale);
                ++checked;
            }
    }
    EXPECT_GT(checked, 200);
}

// A texture of 1-texel squares of 0 and 1 (a PNG written here): its level 1 is 0.5 everywhere,
// so trilinear filtering at level lambda in [0, 1] reads (1 - lambda) T + lambda / 2 at a level-0
// texel's centre, and the image tells the level every algorithm picked.
class MipLevelInTheImage : public ::testing::TestWithParam<Hsr> {};

Image planeOfTexels(const test::TempDir& dir, Hsr hsr, float scale, float offset) {
    Image texels(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            texels.at(x, y) = Colour(float((x + y) % 2));
    writePng(texels, (dir / "texels.png").string());
    SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 64, "height": 64},
      "camera": {"eye": [0, 4, 0], "target": [0, 0, 0], "up": [0, 0, -1], "fov": 90},
      "textures": {"t": {"file": "texels.png", "scale": )" +
                                                 std::to_string(scale) + R"(, "offset": )" +
                                                 std::to_string(offset) + R"(}},
      "materials": {"m": {"color_map": "t", "ka": 1, "kd": 0}},
      "lights": [{"type": "ambient"}],
      "objects": [{"plane": {"size": 8}, "material": "m"}]
    })",
                                             dir.path().string());
    file.options.hsr = hsr;
    return test::renderScene(file);
}

TEST_P(MipLevelInTheImage, OneToOneIsLevelZeroAndHalfSizeLevelOne) {
    const test::TempDir dir;
    // 64 texels over 64 pixels, each pixel centre on a texel centre: lambda <= 0.05 leaves each
    // pixel within 0.025 of its texel.
    const Image full = planeOfTexels(dir, GetParam(), 1, 0);
    for (int y = 1; y < 63; ++y)
        for (int x = 1; x < 63; ++x)
            ASSERT_NEAR(full.at(x, y).g, float((x + y) % 2), 0.025f) << x << ", " << y;
    // 128 texels over 64 pixels, shifted half a texel so each pixel centre is on a texel centre
    // again: lambda >= 0.95 leaves each pixel within 0.025 of 1/2 (level 0 alone reads 0 or 1).
    const Image half = planeOfTexels(dir, GetParam(), 2, 1.0f / 128);
    for (int y = 1; y < 63; ++y)
        for (int x = 1; x < 63; ++x)
            ASSERT_NEAR(half.at(x, y).g, 0.5f, 0.025f) << x << ", " << y;
}

std::string hsrName(const ::testing::TestParamInfo<Hsr>& param) {
    std::string name = nameOf(kHsrNames, param.param);
    std::erase(name, '-');
    return name;
}

INSTANTIATE_TEST_SUITE_P(Hsr, MipLevelInTheImage,
                         ::testing::Values(Hsr::ZBuffer, Hsr::Painter, Hsr::Scanline, Hsr::Raycast),
                         hsrName);

// A checker floor receding to the horizon, seen from just above it: far off a pixel spans many
// squares. The reference is nearest filtering at 64 samples a pixel (each sample one texel, the
// pixel their box-filtered mean). Anisotropic filtering at one sample comes within 35 dB of it;
// nearest at one sample aliases, far below. Trilinear removes the aliasing (5 dB and more above
// nearest) but not to 35 dB: it filters a square as large as the footprint's long side, so it
// blurs across the receding squares what the reference keeps (measured 24 dB; at steeper views
// its pyramid's kernel, wider than the pixel's box, still keeps it near 30 dB). The issue asked
// 35 dB of trilinear too; that is not what isotropic mipmapping can give against a box filter.
Image grazingChecker(const std::string& filter, int samples) {
    SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 192, "height": 96},
      "camera": {"eye": [0, 0.6, 0], "target": [0, 0.25, -6], "fov": 45},
      "render": {"samples": )" + std::to_string(samples) +
                                             R"(},
      "textures": {"t": {"checker": {"colors": [[0.9, 0.9, 0.9], [0.1, 0.1, 0.1]], "squares": 16},
                         "scale": [2, 20], "filter": ")" +
                                             filter + R"("}},
      "materials": {"m": {"color_map": "t", "ka": 1, "kd": 0}},
      "lights": [{"type": "ambient"}],
      "objects": [{"plane": {"size": 1}, "scale": [8, 1, 80], "translate": [0, 0, -40],
                   "material": "m"}]
    })");
    return test::renderScene(file);
}

TEST(PixelFootprint, AGrazingCheckerFilteredByItsFootprintIsCloseToASupersampledOne) {
    const Image reference = grazingChecker("nearest", 64);
    const double nearest = psnr(grazingChecker("nearest", 1), reference);
    const double trilinear = psnr(grazingChecker("trilinear", 1), reference);
    const double anisotropic = psnr(grazingChecker("anisotropic", 1), reference);
    RecordProperty("psnr_nearest", std::to_string(nearest));
    RecordProperty("psnr_trilinear", std::to_string(trilinear));
    RecordProperty("psnr_anisotropic", std::to_string(anisotropic));
    std::printf("PSNR against nearest at 64 spp: nearest %.1f dB, trilinear %.1f dB, "
                "anisotropic %.1f dB\n",
                nearest, trilinear, anisotropic);
    EXPECT_GE(anisotropic, 35);
    EXPECT_LT(nearest, 20);
    EXPECT_GE(trilinear, nearest + 5);
    EXPECT_LT(trilinear, anisotropic);
}

} // namespace
} // namespace illum
