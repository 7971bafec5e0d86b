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
#include "shade/lighting.h"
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
// 35 dB of trilinear too; that is not what isotropic mipmapping can give against a box filter
// (TrilinearIsAnisotropicWhereTheFootprintIsRound shows the gap is the footprint's anisotropy).
const std::string kGrazing =
    R"("camera": {"eye": [0, 0.6, 0], "target": [0, 0.25, -6], "fov": 45})";
Image grazingChecker(const std::string& filter, int samples, const std::string& camera = kGrazing) {
    SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 192, "height": 96}, )" +
                                             camera + R"(,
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

// Igehy 1999's transfer of a ray differential to the plane through `a` with normal `n`: the
// point's derivative, dP = dO + t dD + (dt) D, dt = -n.(dO + t dD) / n.D.
Vector3 transferred(const Ray& ray, Vector3 dOrigin, Vector3 dDirection, Point3 a, Vector3 n) {
    const float t = glm::dot(n, a - ray.origin) / glm::dot(n, ray.direction);
    const Vector3 moved = dOrigin + t * dDirection;
    return moved - (glm::dot(n, moved) / glm::dot(n, ray.direction)) * ray.direction;
}

Point3 onPlane(const Ray& ray, Point3 a, Vector3 n) {
    return ray.origin + (glm::dot(n, a - ray.origin) / glm::dot(n, ray.direction)) * ray.direction;
}

// A flat mirror y = 0: the differential a camera ray carries to a triangle of the ceiling y = 1
// after the mirror gives the footprint that the same camera ray gives, seen straight on, on the
// ceiling's mirror image y = -1 (corners y -> -y): the texture level it is seen at directly at
// the equivalent distance.
TEST(PixelFootprint, AFlatMirrorCarriesTheFootprintOfTheMirroredViewSeenDirectly) {
    const Point3 eye(0.3f, 0.5f, 6);
    const Vector3 d = glm::normalize(Vector3(0.1f, -0.3f, -1));
    const Vector3 dDx(0.0021f, 0.0003f, 0.0001f), dDy(-0.0002f, 0.0019f, 0.0006f);
    const Ray camera{eye, d};
    const Normal3 up(0, 1, 0);
    const Point3 p = onPlane(camera, Point3(0), up);
    HitDifferential hit;
    hit.dPdx = transferred(camera, Vector3(0), dDx, Point3(0), up);
    hit.dPdy = transferred(camera, Vector3(0), dDy, Point3(0), up);
    hit.dDdx = dDx;
    hit.dDdy = dDy;
    const RayDifferential reflected = reflectedDifferential(hit, d, up);
    const Ray bounce{p, mirror(d, up)};
    const Point3 a(-20, 1, -30), b(20, 1, -30), c(0, 1, 10);
    const PixelFootprint viaMirror = footprintOnTriangle(bounce, reflected, a, b, c);

    // Seen directly: the camera's own ray and differential on the ceiling's mirror image.
    auto flip = [](glm::vec3 v) { return glm::vec3(v.x, -v.y, v.z); };
    const PixelFootprint direct =
        footprintOnTriangle(camera, {Vector3(0), Vector3(0), dDx, dDy}, flip(a), flip(b), flip(c));
    ASSERT_GT(glm::length(direct.dBaryDx), 1e-5f);
    test::expectNear(viaMirror.dBaryDx, direct.dBaryDx, 1e-4f * glm::length(direct.dBaryDx));
    test::expectNear(viaMirror.dBaryDy, direct.dBaryDy, 1e-4f * glm::length(direct.dBaryDy));
}

// Through a flat interface into glass (n = 1.5) and a curved mirror (a normal that turns along
// x), the carried differential is the derivative of where neighbouring rays land, by central
// differences.
TEST(PixelFootprint, RefractionAndACurvedMirrorCarryTheDerivativeOfNeighbouringRays) {
    const Point3 eye(0.2f, 0.1f, 3);
    const Vector3 d0(0.3f, -0.2f, -1), step(0.004f, 0.001f, 0.0005f);
    const Normal3 flat(0, 0, 1);
    const Point3 far(0, 0, -2);
    // The unit normal at x on the curved mirror: tilted by 0.2 rad per unit x about y.
    auto curvedNormal = [](float x) { return Normal3(std::sin(0.2f * x), 0, std::cos(0.2f * x)); };
    for (bool refraction : {true, false}) {
        SCOPED_TRACE(refraction ? "refraction" : "curved mirror");
        // Where the ray of pixel offset s lands on the plane z = -2 after the surface z = 0.
        auto landing = [&](float s) {
            const Vector3 ds = glm::normalize(d0 + s * step);
            const Point3 p = onPlane({eye, ds}, Point3(0), flat);
            const Normal3 n = refraction ? flat : curvedNormal(p.x);
            const Vector3 out = refraction ? *refract(ds, n, 1 / 1.5f) : mirror(ds, n);
            return onPlane({p, out}, far, flat);
        };
        const float h = 1e-2f;
        const Vector3 expected = (landing(h) - landing(-h)) / (2 * h);

        const Vector3 d = glm::normalize(d0);
        const Vector3 dD = (step - glm::dot(d, step) * d) / glm::length(d0);
        const Ray camera{eye, d};
        const Point3 p = onPlane(camera, Point3(0), flat);
        HitDifferential hit;
        hit.dPdx = transferred(camera, Vector3(0), dD, Point3(0), flat);
        hit.dDdx = dD;
        Normal3 n = flat;
        if (!refraction) {
            n = curvedNormal(p.x);
            hit.dNdx = 0.2f * hit.dPdx.x * Normal3(std::cos(0.2f * p.x), 0, -std::sin(0.2f * p.x));
        }
        const RayDifferential carried = refraction ? refractedDifferential(hit, d, n, 1 / 1.5f)
                                                   : reflectedDifferential(hit, d, n);
        const Ray out{p, refraction ? *refract(d, n, 1 / 1.5f) : mirror(d, n)};
        const Vector3 dLanding =
            transferred(out, carried.dOriginDx, carried.dDirectionDx, far, flat);
        test::expectNear(dLanding, expected, 2e-3f * glm::length(expected));
    }
}

// A checker ceiling at y = 1 (facing down) over a mirror floor at y = 0, seen from y = 0.5 toward
// the horizon; or, with no mirror, the ceiling's mirror image at y = -1 (facing up) in its
// place, seen directly. `filter` is the ceiling's. Ambient light alone: a pixel is its texel.
Image ceilingOverMirror(bool mirror, const std::string& filter) {
    const std::string below =
        mirror ? R"({"plane": {"size": 8}, "material": "mirror"})"
               : R"({"plane": {"size": 8}, "translate": [0, -1, 0], "material": "ceiling"})";
    const SceneFile file = test::sceneFileFromJson(R"({
      "image": {"width": 128, "height": 64},
      "camera": {"eye": [0, 0.5, 3.9], "target": [0, 0.3, 0], "fov": 40},
      "render": {"hsr": "raycast"},
      "textures": {"t": {"checker": {"colors": [[0.9, 0.9, 0.9], [0.1, 0.1, 0.1]], "squares": 64},
                         "filter": ")" + filter + R"("}},
      "materials": {"ceiling": {"color_map": "t", "ka": 1, "kd": 0},
                    "mirror": {"ka": 0, "kd": 0, "reflectivity": 1}},
      "lights": [{"type": "ambient"}],
      "objects": [{"plane": {"size": 8}, "scale": [1, -1, 1], "translate": [0, 1, 0],
                   "material": "ceiling"}, )" + below +
                                                   R"(]
    })");
    return test::renderScene(file);
}

// The rows below the horizon (y = 0.5 seen from the eye's height: the image's lower half).
Image lowerHalf(const Image& image) {
    Image half(image.width, image.height / 2);
    for (int y = 0; y < half.height; ++y)
        for (int x = 0; x < half.width; ++x)
            half.at(x, y) = image.at(x, y + image.height - half.height);
    return half;
}

// A ceiling seen in a flat mirror is filtered as its mirror image seen directly is: the carried
// differentials pick its levels (and anisotropic probes) as the direct view's do, so the two
// pictures agree but for float noise. Read at level 0, as reflected rays did before they carried
// differentials (bilinear), the reflection aliases, far from the direct view.
TEST(PixelFootprint, ACheckerSeenInAFlatMirrorIsFilteredAsSeenDirectly) {
    for (const char* filter : {"trilinear", "anisotropic"}) {
        SCOPED_TRACE(filter);
        const Image direct = lowerHalf(ceilingOverMirror(false, filter));
        const double carried = psnr(lowerHalf(ceilingOverMirror(true, filter)), direct);
        const double levelZero = psnr(lowerHalf(ceilingOverMirror(true, "bilinear")), direct);
        std::printf("%s: in the mirror %.1f dB from the direct view; at level 0 %.1f dB\n", filter,
                    carried, levelZero);
        EXPECT_GE(carried, 40);
        EXPECT_LT(levelZero, 25);
    }
}

// Where the footprint is round (the same floor seen straight down) trilinear and anisotropic
// filtering are one filter: the ellipse is a circle, one probe at trilinear's level. So the
// grazing view's gap between them (24.2 against 35.4 dB from the reference) is the footprint's
// anisotropy alone, which a square filter sized by the footprint's long side must blur: the
// textbook result of isotropic mipmapping, not a defect of illum's. (Seen straight down both
// are 31 to 34 dB from the reference: the pyramid's kernel is wider than the pixel's box.)
TEST(PixelFootprint, TrilinearIsAnisotropicWhereTheFootprintIsRound) {
    const std::string down =
        R"("camera": {"eye": [0, 6, -10], "target": [0, 0, -10], "up": [0, 0, -1], "fov": 45})";
    const double round =
        psnr(grazingChecker("trilinear", 1, down), grazingChecker("anisotropic", 1, down));
    const double grazing = psnr(grazingChecker("trilinear", 1), grazingChecker("anisotropic", 1));
    std::printf("trilinear against anisotropic: seen straight down %.1f dB, grazing %.1f dB\n",
                round, grazing);
    EXPECT_GE(round, 60) << "measured 118.8";
    EXPECT_LT(grazing, 30) << "measured 24.6";
}

} // namespace
} // namespace illum
