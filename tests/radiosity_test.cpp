// Radiosity: hemicube form factors against closed forms, the white furnace, lights' power
// against the integrals it stands for, colour bleeding, determinism.
#include <cmath>
#include <numeric>
#include <optional>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include "gi/hemicube.h"
#include "gi/patches.h"
#include "gi/radiosity.h"
#include "image/compare.h"
#include "scene/primitives.h"
#include "test_util.h"

namespace illum {
namespace {

// A quad from corner `o` along edges u and v, facing u x v.
Mesh quad(Point3 o, Vector3 u, Vector3 v, int material) {
    Mesh m;
    m.positions = {o, o + u, o + u + v, o + v};
    const Normal3 n = glm::normalize(glm::cross(u, v));
    m.normals.assign(4, n);
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    m.material = material;
    return m;
}

Material diffuse(Colour rho, Colour ke = Colour(0)) {
    Material m;
    m.colour = Colour(1);
    m.kd = rho;
    m.ka = Colour(0);
    m.ke = ke;
    return m;
}

// Howell's catalogue of configuration factors, C-11 (http://www.thermalradiation.net/sectionc/
// C-11.html): two directly opposed parallel rectangles a x b at distance c, X = a/c, Y = b/c:
// F = 2/(pi X Y) { ln sqrt[(1+X^2)(1+Y^2)/(1+X^2+Y^2)] + X sqrt(1+Y^2) atan(X/sqrt(1+Y^2))
//                  + Y sqrt(1+X^2) atan(Y/sqrt(1+X^2)) - X atan X - Y atan Y }
double parallelRectangles(double a, double b, double c) {
    const double x = a / c, y = b / c;
    return 2 / (glm::pi<double>() * x * y) *
           (std::log(std::sqrt((1 + x * x) * (1 + y * y) / (1 + x * x + y * y))) +
            x * std::sqrt(1 + y * y) * std::atan(x / std::sqrt(1 + y * y)) +
            y * std::sqrt(1 + x * x) * std::atan(y / std::sqrt(1 + x * x)) - x * std::atan(x) -
            y * std::atan(y));
}

// The area-weighted form factor from the patches of mesh `from` to those of mesh `to`:
// F_IJ = sum over i in I of A_i sum over j in J of F_ij / A_I, each row by a hemicube.
double meshFormFactor(const Patches& p, const Hemicube& hemicube, int from, int to) {
    const std::size_t n = p.count();
    const auto begin = [&](int m) { return p.firstPatch[std::size_t(m)]; };
    const auto end = [&](int m) { return p.endOf(std::size_t(m)); };
    double weighted = 0, area = 0;
    std::vector<float> row(n);
    for (std::uint32_t i = begin(from); i < end(from); ++i) {
        std::fill(row.begin(), row.end(), 0.0f);
        hemicube.formFactors(p, nullptr, p.centre[i], p.normal[i], i, row.data());
        double f = 0;
        for (std::uint32_t j = begin(to); j < end(to); ++j)
            f += row[j];
        weighted += p.area[i] * f;
        area += p.area[i];
    }
    return weighted / area;
}

TEST(Radiosity, HowellParallelRectanglesFormula) {
    // The catalogue's own figure for unit squares a unit apart.
    EXPECT_NEAR(parallelRectangles(1, 1, 1), 0.1998, 1e-4);
}

TEST(RadiosityStatistics, ParallelSquaresMatchHowell) {
    // Unit squares facing each other at distances 1 and 0.5 (X = Y = 1 and 2).
    for (const float c : {1.0f, 0.5f}) {
        Scene scene;
        scene.materials = {diffuse(Colour(0.5f))};
        scene.meshes = {quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0),
                        quad({0, 0, c}, {0, 1, 0}, {1, 0, 0}, 0)};
        const Patches p = makePatches(scene, 0.15f);
        ASSERT_EQ(p.count(), 2u * 2 * 10 * 10);
        const double exact = parallelRectangles(1, 1, c);
        const double f = meshFormFactor(p, Hemicube(128), 0, 1);
        EXPECT_NEAR(f, exact, 0.01 * exact) << "distance " << c;
    }
}

// The inside of the unit cube, each wall its own mesh facing in.
Scene closedBox(int materialOf(int wall), std::vector<Material> materials) {
    Scene scene;
    scene.materials = std::move(materials);
    const Vector3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    scene.meshes = {quad({0, 0, 0}, z, x, materialOf(0)),  // floor, facing +y
                    quad({0, 1, 0}, x, z, materialOf(1)),  // ceiling, -y
                    quad({0, 0, 0}, y, z, materialOf(2)),  // x = 0, +x
                    quad({1, 0, 0}, z, y, materialOf(3)),  // x = 1, -x
                    quad({0, 0, 0}, x, y, materialOf(4)),  // z = 0, +z
                    quad({0, 0, 1}, y, x, materialOf(5))}; // z = 1, -z
    return scene;
}

TEST(Radiosity, ClosedBoxRowsSumToOneAndAreReciprocal) {
    const Scene scene = closedBox([](int) { return 0; }, {diffuse(Colour(0.5f))});
    const Patches p = makePatches(scene, 0.5f); // 3 x 3 grids: 18 patches a wall
    const Hemicube hemicube(64);
    const std::size_t n = p.count();
    ASSERT_EQ(n, 6u * 18);
    std::vector<std::vector<float>> f(n, std::vector<float>(n, 0.0f));
    for (std::uint32_t i = 0; i < n; ++i) {
        const float sky =
            hemicube.formFactors(p, nullptr, p.centre[i], p.normal[i], i, f[i].data());
        // Nothing leaks out of a closed box through its edges or corners.
        EXPECT_NEAR(std::accumulate(f[i].begin(), f[i].end(), 0.0), 1.0, 1e-4) << i;
        EXPECT_EQ(sky, 0.0f) << i;
        EXPECT_EQ(f[i][i], 0.0f);
    }
    // Reciprocity A_I F_IJ = A_J F_JI, wall by wall (each F by 18 hemicubes), and the walls'
    // own figures: opposite 0.1998 (Howell C-11), adjacent (1 - 0.1998) / 4.
    const double opposite = parallelRectangles(1, 1, 1), adjacent = (1 - opposite) / 4;
    auto wallToWall = [&](int a, int b) {
        double sum = 0;
        for (std::uint32_t i = p.firstPatch[a]; i < p.firstPatch[a] + 18; ++i)
            for (std::uint32_t j = p.firstPatch[b]; j < p.firstPatch[b] + 18; ++j)
                sum += p.area[i] * f[i][j];
        return sum; // A_I F_IJ, A_I = 1
    };
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b) {
            if (a == b)
                continue;
            const double expected = (a / 2 == b / 2) ? opposite : adjacent;
            EXPECT_NEAR(wallToWall(a, b), wallToWall(b, a), 0.02 * expected) << a << " " << b;
            EXPECT_NEAR(wallToWall(a, b), expected, 0.03 * expected) << a << " " << b;
        }
}

// The sky (image.background, L from every direction where no surface is, the path tracer's) is
// received as L F_sky: a plane alone under it takes all of it, B = rho L; the floor of a box open
// at the top, its walls black, takes what its opening's form factor lets in, the mean B = rho L
// F(floor -> opening) = rho L 0.1998 (Howell C-11, unit squares a unit apart).
TEST(Radiosity, TheSkyLightsWhatSeesIt) {
    const Colour sky(1.0f, 0.5f, 0.25f);
    RadiositySettings settings;
    settings.sky = sky;
    Scene open;
    open.materials = {diffuse(Colour(0.8f))};
    open.meshes = {quad({-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, 0)};
    const Patches plane = makePatches(open, 0.5f);
    const RadiositySolution lit = solveRadiosity(plane, settings);
    for (std::size_t i = 0; i < plane.count(); ++i)
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(lit.radiosity[i][c], 0.8f * sky[c], 1e-5f) << i;
    Scene box = closedBox([](int wall) { return wall == 0 ? 0 : 1; },
                          {diffuse(Colour(0.5f)), diffuse(Colour(0))});
    box.meshes.erase(box.meshes.begin() + 1); // the ceiling
    const Patches p = makePatches(box, 0.5f);
    const RadiositySolution s = solveRadiosity(p, settings);
    double weighted = 0, area = 0;
    for (std::uint32_t i = p.firstPatch[0]; i < p.endOf(0); ++i) {
        weighted += p.area[i] * s.radiosity[i].r;
        area += p.area[i];
    }
    const double exact = 0.5 * parallelRectangles(1, 1, 1);
    EXPECT_NEAR(weighted / area, exact, 0.02 * exact);
}

// A sphere seen from inside: its triangles wound to face the centre.
Scene insideSphere(float rho, Colour emission, int segments) {
    Scene scene;
    scene.materials = {diffuse(Colour(rho), emission)};
    Mesh sphere = makeSphere(1, segments);
    for (auto& t : sphere.triangles)
        std::swap(t[1], t[2]);
    for (Normal3& n : sphere.normals)
        n = -n;
    scene.meshes = {std::move(sphere)};
    return scene;
}

// Every patch of a closed sphere emitting E with albedo rho: B = E / (1 - rho), but for the
// unshot tail, at most rho * tolerance of it.
void expectFurnace(float rho, int segments, int side, double within) {
    const Colour e(0.2f, 0.4f, 0.1f);
    const Patches p = makePatches(insideSphere(rho, e, segments), 100.0f); // one patch a triangle
    RadiositySettings settings;
    settings.hemicubeSide = side;
    const RadiositySolution s = solveRadiosity(p, settings);
    EXPECT_TRUE(s.converged);
    EXPECT_LE(s.residual, settings.tolerance);
    EXPECT_GT(s.iterations, std::int64_t(p.count()));
    for (std::size_t i = 0; i < p.count(); ++i)
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR(s.radiosity[i][c], e[c] / (1 - rho), within * e[c] / (1 - rho))
                << "patch " << i << " channel " << c << " rho " << rho;
}

TEST(Radiosity, WhiteFurnaceCoarse) {
    expectFurnace(0.5f, 8, 32, 0.03);
}

TEST(RadiosityStatistics, WhiteFurnace) {
    expectFurnace(0.5f, 16, 128, 0.01);
    expectFurnace(0.9f, 16, 128, 0.01);
}

// The mean over patch `i` of f(point), by a 24 x 24 barycentric grid of its triangle.
template <class F> double patchMean(const Patches& p, std::uint32_t i, F f) {
    const Mesh& mesh = p.scene.meshes[0];
    const auto& t = mesh.triangles[i - p.firstPatch[0]];
    const Point3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
    const int n = 24;
    double sum = 0;
    int count = 0;
    for (int j = 0; j < n; ++j)
        for (int k = 0; k + j < n; ++k)
            for (int up = 0; up < 2; ++up) {
                if (up && j + k + 1 >= n)
                    continue;
                // The centroid of each small triangle of the grid.
                const float u = (float(j) + (up ? 2.0f : 1.0f) / 3) / n,
                            v = (float(k) + (up ? 2.0f : 1.0f) / 3) / n;
                sum += f(a + u * (b - a) + v * (c - a));
                ++count;
            }
    return sum / count;
}

// A 2 x 2 floor facing up, alone (nothing to bounce to), lit by `light`.
Patches litFloor(const Light& light, float rho) {
    Scene scene;
    scene.materials = {diffuse(Colour(rho))};
    scene.meshes = {quad({-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, 0)};
    scene.lights = {light};
    return makePatches(scene, 0.4f);
}

// B = rho Ip f_att N.L averaged over each patch, inverse-square from (0.3, 1, 0.2): each patch
// within 0.5% (its 64 points against the 24 x 24 grid of patchMean), the total within 0.5%.
TEST(Radiosity, PointLightIrradianceIsTheLocalModels) {
    Light light;
    light.type = LightType::Point;
    light.position = {0.3f, 1, 0.2f};
    light.colour = Colour(1, 0.5f, 2);
    light.attenuation.kind = Attenuation::Kind::InverseSquare;
    const float rho = 0.5f;
    const Patches p = litFloor(light, rho);
    const RadiositySolution s = solveRadiosity(p, {});
    // Each patch shoots once, into nothing (the floor sees no other patch).
    EXPECT_EQ(s.iterations, std::int64_t(p.count()));
    double total = 0, exactTotal = 0;
    for (std::uint32_t i = 0; i < p.count(); ++i) {
        const double exact = rho * patchMean(p, i, [&](Point3 x) {
                                 const Vector3 d = light.position - x;
                                 const double r = glm::length(d);
                                 return std::min(1.0, 1 / (r * r)) * d.y / r;
                             });
        EXPECT_NEAR(s.radiosity[i].r, exact, 0.005 * exact) << i;
        EXPECT_NEAR(s.radiosity[i].b, 2 * exact, 0.01 * exact) << i;
        EXPECT_NEAR(s.radiosity[i].g, 0.5 * exact, 0.0025 * exact) << i;
        total += p.area[i] * s.radiosity[i].r;
        exactTotal += p.area[i] * exact;
    }
    EXPECT_NEAR(total, exactTotal, 0.005 * exactTotal);
}

// rho Ip cos theta on every patch, whatever the angle: the item buffer these lights were drawn
// through before gave each patch its pixel count's light, off by up to its outline in pixels
// (each patch within 6% at 45 degrees; stripes to black at 89, where a patch is a sliver on it).
TEST(Radiosity, DirectionalLightIrradianceIsIpCosTheta) {
    for (const float degrees : {45.0f, 89.0f}) {
        SCOPED_TRACE(degrees);
        const float theta = glm::radians(degrees);
        Light light;
        light.type = LightType::Directional;
        light.direction = Vector3(0, -std::cos(theta), -std::sin(theta));
        light.colour = Colour(1);
        const Patches p = litFloor(light, 0.8f);
        const RadiositySolution s = solveRadiosity(p, {});
        const double exact = 0.8 * std::cos(double(theta));
        for (std::uint32_t i = 0; i < p.count(); ++i)
            EXPECT_NEAR(s.radiosity[i].g, exact, 1e-4 * exact) << i;
    }
}

// A square cut out in a 2 x 2 checker (half of it holes) over a floor, lit from straight above:
// the square receives the light of its solid half only (its holes receive nothing), and the
// floor all of it but the solid half's shadow.
TEST(Radiosity, ACutOutsHolesReceiveNoLightAndLetItThrough) {
    const Scene scene = test::sceneFromJson(R"({
      "camera": {"eye": [0, 5, 0], "target": [0, 0, 0], "up": [0, 0, -1]},
      "textures": {"holes": {"checker": {"colors": [[1, 1, 1], [0, 0, 0]], "squares": 2},
                             "filter": "nearest"}},
      "materials": {"cut": {"kd": 0.5, "alpha_map": "holes"}, "floor": {"kd": 0.5}},
      "lights": [{"type": "directional", "direction": [0, -1, 0]}],
      "objects": [{"plane": {"size": 2}, "translate": [0, 1, 0], "material": "cut"},
                  {"plane": {"size": 8}, "material": "floor"}]})");
    const Patches p = makePatches(scene, 1);
    RadiositySettings settings;
    settings.hemicubeSide = 32;
    settings.maxIterations = 1; // the lights' light is in before any patch shoots
    const RadiositySolution s = solveRadiosity(p, settings);
    auto received = [&](std::size_t mesh) {
        double sum = 0;
        for (std::uint32_t i = p.firstPatch[mesh]; i < p.endOf(mesh); ++i)
            sum += double(p.area[i]) * s.arriving[i].g;
        return sum;
    };
    EXPECT_NEAR(received(0), 2, 0.04);      // half of the square's 4
    EXPECT_NEAR(received(1), 64 - 2, 0.04); // the floor's 64 less the solid half's shadow
}

// Patches far smaller than the scene (a 0.2-wide square cut into 0.05 patches, and a speck 100
// away) each get their own light: a view of the whole scene had pixels larger than them, and
// most got none.
TEST(Radiosity, PatchesMuchSmallerThanTheSceneGetTheirLight) {
    Scene scene;
    scene.materials = {diffuse(Colour(0.8f))};
    scene.meshes = {quad({100, 0, 0}, {0, 0, 0.01f}, {0.01f, 0, 0}, 0),
                    quad({-0.1f, 1, -0.1f}, {0, 0, 0.2f}, {0.2f, 0, 0}, 0)};
    Light light;
    light.type = LightType::Directional;
    light.direction = {0, -1, 0};
    light.colour = Colour(1);
    scene.lights = {light};
    const Patches p = makePatches(scene, 0.05f);
    RadiositySettings settings;
    settings.hemicubeSide = 32;
    const RadiositySolution s = solveRadiosity(p, settings);
    ASSERT_GE(p.endOf(1) - p.firstPatch[1], 16u);
    for (std::uint32_t i = p.firstPatch[1]; i < p.endOf(1); ++i)
        EXPECT_NEAR(s.radiosity[i].g, 0.8, 1e-4) << i;
}

// A square area light of side `side` at `height` over the origin, facing down, its floor patches
// of reflectance 0.5 and their solution on a 64-pixel hemicube.
struct LitFloor {
    Light light;
    Patches patches;
    RadiositySolution solution;
};
LitFloor squareLightOverTheFloor(float height, float side, float radiance, int samples) {
    LitFloor out;
    Light& light = out.light;
    light.type = LightType::Area;
    light.position = {0, height, 0};
    light.u = {side, 0, 0};
    light.v = {0, 0, side};
    light.direction = {0, -1, 0};
    light.colour = Colour(radiance);
    light.samples = samples;
    out.patches = litFloor(light, 0.5f);
    RadiositySettings settings;
    settings.hemicubeSide = 64;
    out.solution = solveRadiosity(out.patches, settings);
    return out;
}

TEST(Radiosity, AreaLightIrradianceIsTheIntegral) {
    // A 0.5 x 0.5 light at height 1 facing down: E = integral of L cos cos' / d^2 over it.
    const LitFloor lit = squareLightOverTheFloor(1, 0.5f, 2, 32);
    const Light& light = lit.light;
    const Patches& p = lit.patches;
    const RadiositySolution& s = lit.solution;
    double total = 0, exactTotal = 0;
    for (std::uint32_t i = 0; i < p.count(); ++i) {
        const double exact = 0.5 * patchMean(p, i, [&](Point3 x) {
                                 double e = 0;
                                 const int n = 16;
                                 for (int a = 0; a < n; ++a)
                                     for (int b = 0; b < n; ++b) {
                                         const Point3 y = light.position +
                                                          ((a + 0.5f) / n - 0.5f) * light.u +
                                                          ((b + 0.5f) / n - 0.5f) * light.v;
                                         const Vector3 d = y - x;
                                         const double r2 = glm::dot(d, d);
                                         e += 2.0 * (d.y * d.y / r2) / r2;
                                     }
                                 return e * light.area() / (n * n);
                             });
        // A 64-pixel hemicube's pixels alias at the patches' edges: each within 6%, the total
        // within 1%.
        EXPECT_NEAR(s.radiosity[i].r, exact, 0.06 * exact) << i;
        total += p.area[i] * s.radiosity[i].r;
        exactTotal += p.area[i] * exact;
    }
    EXPECT_NEAR(total, exactTotal, 0.01 * exactTotal);
}

TEST(Radiosity, AFarAreaLightStillReachesTheFloor) {
    // A small light 8 above the 2 x 2 floor, farther than twice the scene's diagonal (2.8): the
    // hemicube's far plane must still hold the floor. Small beside its distance, it lights each
    // patch as a point of power L A would: E = L A cos^2 / d^2.
    const LitFloor lit = squareLightOverTheFloor(8, 0.2f, 100, 1);
    const Light& light = lit.light;
    const Patches& p = lit.patches;
    const RadiositySolution& s = lit.solution;
    double total = 0, exactTotal = 0;
    for (std::uint32_t i = 0; i < p.count(); ++i) {
        const Vector3 d = light.position - p.centre[i];
        const double r2 = glm::dot(d, d);
        exactTotal += p.area[i] * 0.5 * 100 * light.area() * (d.y * d.y / r2) / r2;
        total += p.area[i] * s.radiosity[i].r;
    }
    ASSERT_GT(exactTotal, 0.1);
    EXPECT_NEAR(total, exactTotal, 0.02 * exactTotal);
}

// The unit box, its x = 0 wall red, the rest white, lit by a point light under the ceiling.
Scene redWallBox() {
    Scene scene = closedBox([](int wall) { return wall == 2 ? 1 : 0; },
                            {diffuse(Colour(0.75f)), diffuse(Colour(0.75f, 0.1f, 0.1f))});
    Light light;
    light.type = LightType::Point;
    light.position = {0.5f, 0.9f, 0.5f};
    light.colour = Colour(0.3f);
    light.attenuation.kind = Attenuation::Kind::InverseSquare;
    scene.lights = {light};
    scene.camera.eye = {0.5f, 0.5f, 0.99f};
    scene.camera.target = {0.5f, 0.5f, 0.0f};
    scene.camera.fov = 90;
    scene.camera.near = 0.01f;
    return scene;
}

TEST(Radiosity, RedWallBleedsOntoTheFloor) {
    const Patches p = makePatches(redWallBox(), 0.25f);
    RadiositySettings settings;
    settings.hemicubeSide = 32;
    const RadiositySolution s = solveRadiosity(p, settings);
    EXPECT_LE(s.residual, 1e-3);
    // The floor's patches: redder than green near the red wall, less so far from it.
    double nearRatio = 0, farRatio = 0;
    int nearCount = 0, farCount = 0;
    for (std::uint32_t i = p.firstPatch[0]; i < p.firstPatch[1]; ++i) {
        const Colour b = s.radiosity[i];
        ASSERT_GT(b.g, 0);
        if (p.centre[i].x < 0.25f) {
            nearRatio += b.r / b.g;
            ++nearCount;
        } else if (p.centre[i].x > 0.75f) {
            farRatio += b.r / b.g;
            ++farCount;
        }
    }
    ASSERT_GT(nearCount, 0);
    ASSERT_GT(farCount, 0);
    EXPECT_GT(nearRatio / nearCount, 1.05);
    EXPECT_GT(nearRatio / nearCount, farRatio / farCount + 0.03);
}

// Maps and vertex colours enter the solution as each patch's mean: a uniform colour map c and
// ke map k on the white walls make their rho kd Od c and E ke k; vertex colours varying
// linearly across the floor (x, 1 - x, 1) multiply each floor patch's rho by the colour at its
// centroid, which is their mean over it. The red wall keeps its own.
TEST(Radiosity, MapsAndVertexColoursTintEachPatch) {
    Scene plain = redWallBox();
    plain.materials[0].ke = Colour(0.5f);
    Scene mapped = plain;
    auto uniform = [](Colour c) {
        TextureMap map;
        map.texture = std::make_shared<const Texture>(1, 1, std::vector<glm::vec4>{glm::vec4(c, 1)},
                                                      3, "uniform");
        return map;
    };
    const Colour c(0.5f, 1, 0.25f), k(0.2f, 0.4f, 0.6f);
    mapped.materials[0].maps.colour = uniform(c);
    mapped.materials[0].maps.ke = uniform(k);
    Mesh& floor = mapped.meshes[0];
    for (const Point3& q : floor.positions)
        floor.colours.push_back({q.x, 1 - q.x, 1, 1});
    const Patches a = makePatches(plain, 0.25f), b = makePatches(mapped, 0.25f);
    ASSERT_EQ(a.count(), b.count());
    for (std::size_t m = 0; m < b.scene.meshes.size(); ++m) {
        const std::uint32_t end = b.endOf(m);
        const bool white = b.scene.meshes[m].material == 0;
        for (std::uint32_t i = b.firstPatch[m]; i < end; ++i) {
            SCOPED_TRACE(i);
            const float x = b.centre[i].x;
            const Colour tint = !white ? Colour(1) : m == 0 ? c * Colour(x, 1 - x, 1) : c;
            test::expectNear(b.reflectance[i], a.reflectance[i] * tint, 1e-5f);
            test::expectNear(b.emission[i], white ? Colour(0.5f) * k : a.emission[i], 1e-5f);
        }
    }
}

// A patch takes the mean of the texels it spans, whatever its map's filter: one quad spanning a
// 2 x 2 map (red, green; blue, white) cut into its two triangles, each spanning the whole map,
// has rho = kd times the map's mean (1/2, 1/2, 1/2), read bilinearly at the centroid it would
// not be.
TEST(Radiosity, APatchTakesTheMeanOfTheTexelsItSpans) {
    Scene scene;
    scene.materials = {diffuse(Colour(0.5f))};
    TextureMap& map = scene.materials[0].maps.colour;
    map.texture = std::make_shared<const Texture>(
        2, 2, std::vector<glm::vec4>{{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}, {1, 1, 1, 1}}, 3,
        "four");
    map.sampling.filter = TextureFilter::Bilinear;
    Mesh square = quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
    square.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    scene.meshes = {square};
    const Patches p = makePatches(scene, 10);
    ASSERT_EQ(p.count(), 2u);
    for (std::uint32_t i = 0; i < p.count(); ++i)
        test::expectNear(p.reflectance[i], Colour(0.25f), 1e-4f);
}

TEST(Radiosity, SameBytesAtAnyThreadCount) {
    const Patches p = makePatches(redWallBox(), 0.3f);
    RadiositySettings settings;
    settings.hemicubeSide = 32;
    settings.threads = 1;
    const RadiositySolution one = solveRadiosity(p, settings);
    settings.threads = 3;
    const RadiositySolution three = solveRadiosity(p, settings);
    EXPECT_EQ(one.iterations, three.iterations);
    ASSERT_EQ(one.radiosity.size(), three.radiosity.size());
    EXPECT_EQ(0, std::memcmp(one.radiosity.data(), three.radiosity.data(),
                             one.radiosity.size() * sizeof(Colour)));
}

TEST(Radiosity, PatchesShareTheMeshesVertices) {
    // Two triangles sharing an edge, cut 4 x 4: (4 + 1)(4 + 2)/2 grid points each, the edge's
    // 5 once: 15 + 15 - 5 = 25 vertices, as one 4 x 4 grid of a square has.
    Scene scene;
    scene.materials = {diffuse(Colour(0.5f))};
    scene.meshes = {quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0)};
    const Patches p = makePatches(scene, 0.36f); // the diagonal, 1.414, in 4
    ASSERT_EQ(p.count(), 32u);
    EXPECT_EQ(p.scene.meshes[0].positions.size(), 25u);
    EXPECT_NEAR(std::accumulate(p.area.begin(), p.area.end(), 0.0), 1.0, 1e-6);
    // A vertex mean of a linear field is that field where the patches around it are symmetric.
    std::vector<Colour> values(p.count());
    for (std::size_t i = 0; i < p.count(); ++i)
        values[i] = Colour(p.centre[i].x);
    const auto at = vertexValues(p, values);
    EXPECT_EQ(at[0].size(), 25u);
}

TEST(Radiosity, EachConnectedPieceIsCutByItsOwnLongestEdge) {
    // One mesh of two unconnected squares, sides 1 and 0.25: the large one cut 4 x 4 (32
    // patches), the small one 1 x 1 (2), not 4 x 4 as the mesh's longest edge would have it.
    Scene scene;
    scene.materials = {diffuse(Colour(0.5f))};
    Mesh mesh = quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
    const Mesh small = quad({2, 0, 0}, {0.25f, 0, 0}, {0, 0.25f, 0}, 0);
    for (auto t : small.triangles) {
        for (auto& v : t)
            v += std::uint32_t(mesh.positions.size());
        mesh.triangles.push_back(t);
    }
    mesh.positions.insert(mesh.positions.end(), small.positions.begin(), small.positions.end());
    mesh.normals.insert(mesh.normals.end(), small.normals.begin(), small.normals.end());
    scene.meshes = {mesh};
    EXPECT_EQ(subdivisions(mesh, 0.36f), (std::vector<std::uint32_t>{4, 4, 1, 1}));
    EXPECT_EQ(patchCount(scene, 0.36f), 34u);
    const Patches p = makePatches(scene, 0.36f);
    ASSERT_EQ(p.count(), 34u);
    EXPECT_EQ(p.scene.meshes[0].positions.size(), 25u + 4u);
    EXPECT_NEAR(std::accumulate(p.area.begin(), p.area.end(), 0.0), 1.0625, 1e-6);
}

TEST(Radiosity, ALocalOnlyLightIsLeftOut) {
    // The red-wall box lit by an area light marked local_only: radiosity leaves it out (the
    // emissive surface it would stand in for emits by itself), so the solution is the same as
    // without it; not marked, it lights the box.
    Scene scene = redWallBox();
    Light area;
    area.type = LightType::Area;
    area.position = {0.5f, 0.9f, 0.5f};
    area.u = {0.2f, 0, 0};
    area.v = {0, 0, -0.2f};
    area.direction = {0, -1, 0};
    area.colour = Colour(3);
    area.samples = 4;
    area.localOnly = true;
    scene.lights.push_back(area);
    RadiositySettings settings;
    settings.hemicubeSide = 32;
    const RadiositySolution with = solveRadiosity(makePatches(scene, 0.5f), settings);
    Scene without = scene;
    without.lights.pop_back();
    const RadiositySolution none = solveRadiosity(makePatches(without, 0.5f), settings);
    EXPECT_EQ(with.radiosity, none.radiosity);
    scene.lights.back().localOnly = false;
    const RadiositySolution lit = solveRadiosity(makePatches(scene, 0.5f), settings);
    double sumWith = 0, sumLit = 0;
    for (std::size_t i = 0; i < lit.radiosity.size(); ++i) {
        sumWith += with.radiosity[i].g;
        sumLit += lit.radiosity[i].g;
    }
    EXPECT_GT(sumLit, sumWith + 0.1);
}

// The red-wall box as --gi radiosity shows it, at 48 x 48.
RenderOptions smallRender() {
    RenderOptions options;
    options.width = options.height = 48;
    options.patchSize = 0.25f;
    options.shading = Shading::Gouraud;
    return options;
}

// Texture detail finer than a patch shows: one quad facing a point light, in two patches, its
// colour map a 4 x 4 checker of white and a tint, read nearest. A planar quad reflects no light
// onto itself, so the light arriving at it is the same whatever its colour: each texel's pixels are
// those of the same quad coloured all white or all tint, not the checker's mean.
TEST(Radiosity, TextureDetailFinerThanAPatchShows) {
    const Colour white(1), tint(0.2f, 0.5f, 0.8f);
    auto quadScene = [](Colour od) {
        Scene scene;
        scene.materials = {diffuse(Colour(0.8f))};
        scene.materials[0].colour = od;
        Mesh square = quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
        square.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        scene.meshes = {square};
        Light light;
        light.type = LightType::Point;
        light.position = {0.3f, 0.6f, 0.8f};
        light.colour = Colour(0.5f);
        scene.lights = {light};
        scene.camera.eye = {0.5f, 0.5f, 1};
        scene.camera.target = {0.5f, 0.5f, 0};
        scene.camera.fov = 90;
        return scene;
    };
    Scene checker = quadScene(white);
    std::vector<glm::vec4> texels;
    for (int i = 0; i < 16; ++i)
        texels.emplace_back((i / 4 + i) % 2 ? tint : white, 1);
    checker.materials[0].maps.colour.texture =
        std::make_shared<const Texture>(4, 4, std::move(texels), 3, "checker");
    checker.materials[0].maps.colour.sampling.filter = TextureFilter::Nearest;
    RenderOptions options = smallRender();
    options.patchSize = 10;
    options.gi = Gi::Radiosity;
    const Image mapped = test::renderScene(checker, options);
    const Image allWhite = test::renderScene(quadScene(white), options),
                allTint = test::renderScene(quadScene(tint), options);
    int whites = 0, tints = 0;
    for (int texel = 0; texel < 16; ++texel) { // the quad spans pixels 12 to 36, 6 a texel
        const int x = 15 + 6 * (texel % 4), y = 15 + 6 * (texel / 4);
        SCOPED_TRACE(testing::Message() << x << ", " << y);
        const Colour c = mapped.at(x, y), w = allWhite.at(x, y), t = allTint.at(x, y);
        ASSERT_GT(w.g, 0.05f);
        const bool isWhite = glm::length(c - w) < glm::length(c - t);
        test::expectNear(c, isWhite ? w : t, 1e-4f);
        (isWhite ? whites : tints) += 1;
    }
    EXPECT_EQ(whites, 8);
    EXPECT_EQ(tints, 8);
}

// A black patch reflects nothing, but light still arrives at it: its vertices' arriving light is
// what arrives, not pulled toward 0 by it. One quad under a point light, two patches, one black
// by its vertex colours: the light at each vertex is the all-white quad's B / rho there.
TEST(Radiosity, ABlackPatchStillShowsTheLightArrivingAtItsVertices) {
    Scene white;
    white.materials = {diffuse(Colour(0.8f))};
    white.meshes = {quad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0)};
    Light light;
    light.type = LightType::Point;
    light.position = {0.3f, 0.6f, 0.8f};
    light.colour = Colour(0.5f);
    white.lights = {light};
    Scene blackPatch = white;
    blackPatch.meshes[0].colours = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {1, 1, 1, 1}};
    RenderOptions options = smallRender();
    options.patchSize = 10;
    Stats stats;
    const Scene a = radiosityScene(white, options, stats, {}),
                b = radiosityScene(blackPatch, options, stats, {});
    ASSERT_EQ(b.meshes[0].radiositySurface, 1); // the arriving light, shown through its surface
    ASSERT_EQ(a.meshes[0].radiosity.size(), 4u);
    for (std::size_t v = 0; v < 4; ++v) {
        SCOPED_TRACE(v);
        EXPECT_GT(a.meshes[0].radiosity[v].g, 0.01f);
        test::expectNear(b.meshes[0].radiosity[v], a.meshes[0].radiosity[v] / 0.8f, 1e-5f);
    }
}

// A cube of 8 shared vertices (a welded OBJ without smoothing groups) lit from straight above:
// Gouraud's vertex means spread the top's light over the sides' top corners; flat shading shows
// each patch's own value, the top's 0.8 to its edges.
TEST(Radiosity, FlatShadingShowsEachPatchsOwnValue) {
    Scene scene;
    scene.materials = {diffuse(Colour(0.8f))};
    Mesh& cube = scene.meshes.emplace_back();
    for (int i = 0; i < 8; ++i)
        cube.positions.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    cube.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                      {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    cube.normals = vertexNormals(cube.positions, cube.triangles);
    Light light;
    light.type = LightType::Directional;
    light.direction = {0, -1, 0};
    light.colour = Colour(1);
    scene.lights = {light};
    RenderOptions options = smallRender();
    options.patchSize = 10;
    for (const Shading shading : {Shading::Gouraud, Shading::Flat}) {
        options.shading = shading;
        Stats stats;
        const Mesh shown = radiosityScene(scene, options, stats, {}).meshes[0];
        float leastOnTop = 1;
        for (std::uint32_t t = 0; t < shown.triangles.size(); ++t)
            if (faceNormal(shown, t)->y > 0.5f)
                for (const std::uint32_t corner : shown.triangles[t])
                    leastOnTop = std::min(leastOnTop, shown.radiosity[corner].g);
        if (shading == Shading::Flat)
            EXPECT_NEAR(leastOnTop, 0.8f, 1e-5f);
        else
            EXPECT_LT(leastOnTop, 0.6f);
    }
}

TEST(Radiosity, ShownAlikeByEveryAlgorithmWithTheBleeding) {
    const Scene scene = redWallBox();
    RenderOptions options = smallRender();
    Stats stats;
    const Scene shown = radiosityScene(scene, options, stats, {});
    ASSERT_EQ(stats.notes.size(), 1u);
    EXPECT_NE(stats.notes[0].find("radiosity: 432 patches"), std::string::npos) << stats.notes[0];
    ASSERT_EQ(shown.meshes.size(), scene.meshes.size());
    for (const Mesh& mesh : shown.meshes)
        EXPECT_EQ(mesh.radiosity.size(), mesh.positions.size());
    const Image reference = test::renderScene(shown, options);
    // Not black: the floor is lit, and redder toward the red wall: pixels (12, 44) and (35, 44)
    // see the floor at x = 0.22 and 0.78 (z = 0.4).
    const Colour left = reference.at(12, 44), right = reference.at(35, 44);
    EXPECT_GT(left.g, 0.02f);
    EXPECT_GT(left.r / left.g, 1.05f * (right.r / right.g));
    for (const auto& [name, hsr] : kHsrNames) {
        if (hsr == Hsr::ZBuffer || hsr == Hsr::PainterNaive)
            continue;
        options.hsr = hsr;
        const ImageDifference d =
            compareImages(reference, test::renderScene(shown, options), 1.5f / 255);
        EXPECT_LT(d.differingPixels, 48 * 48 / 20) << name << ": largest " << d.largestError;
    }
    // The local model lights the white floor white: no red near the red wall.
    RenderOptions local = smallRender();
    const Image plain = test::renderScene(scene, local);
    const Colour localLeft = plain.at(12, 44);
    EXPECT_GT(localLeft.g, 0.02f);
    EXPECT_NEAR(localLeft.r, localLeft.g, 1e-4f);
}

// A light nearer to a patch than the patches are long is lit unevenly over it, and a patch holds
// the mean: said, with a size that would show it. The red-wall box's light is 0.1 under its
// ceiling; at the box's centre it is half a side from every wall.
TEST(Radiosity, ALightNearerThanThePatchesAreLongIsWarnedOf) {
    RenderOptions options = smallRender();
    options.patchSize = 0.4f;
    Scene scene = redWallBox();
    Stats near;
    (void)radiosityScene(scene, options, near, {});
    ASSERT_EQ(near.warnings.size(), 1u);
    EXPECT_NE(near.warnings[0].find("radiosity: light 0 is 0."), std::string::npos)
        << near.warnings[0];
    EXPECT_NE(near.warnings[0].find("nearer than the patches are long (0.4)"), std::string::npos)
        << near.warnings[0];
    scene.lights[0].position = {0.5f, 0.5f, 0.5f};
    Stats centred;
    (void)radiosityScene(scene, options, centred, {});
    EXPECT_TRUE(centred.warnings.empty()) << centred.warnings[0];
}

// A patch is one-sided: a two-sided surface's back, which the local model lights, is said to be
// black under radiosity, once for the object.
TEST(Radiosity, ATwoSidedSurfaceIsWarnedOf) {
    Scene scene;
    scene.materials = {diffuse(Colour(0.5f))};
    scene.materials[0].twoSided = true;
    scene.meshes = {quad({-1, 0, -1}, {0, 0, 2}, {2, 0, 0}, 0)};
    scene.meshes[0].object = 3;
    scene.lights = {Light{}};
    scene.lights[0].position = {0, 5, 0};
    RenderOptions options = smallRender();
    options.patchSize = 1;
    Stats stats;
    (void)radiosityScene(scene, options, stats, {});
    ASSERT_EQ(stats.warnings.size(), 1u);
    EXPECT_NE(stats.warnings[0].find("radiosity: objects[3] is two-sided"), std::string::npos)
        << stats.warnings[0];
}

TEST(Radiosity, HighlightsOnlyWhereAsked) {
    Scene scene = redWallBox();
    for (Material& m : scene.materials) {
        m.ks = Colour(0.5f);
        m.shininess = 20;
    }
    RenderOptions options = smallRender();
    options.shading = Shading::Phong;
    Stats stats;
    const Image matte = test::renderScene(radiosityScene(scene, options, stats, {}), options);
    options.radiositySpecular = true;
    const Image shiny = test::renderScene(radiosityScene(scene, options, stats, {}), options);
    double added = 0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
            const Colour d = shiny.at(x, y) - matte.at(x, y);
            EXPECT_GE(std::min({d.r, d.g, d.b}), -1e-6f) << x << " " << y;
            added += d.r + d.g + d.b;
        }
    EXPECT_GT(added, 0.5);
}

TEST(Radiosity, PatchLimitIsAUsageError) {
    RenderOptions options = smallRender();
    options.patchSize = 0.01f;
    Limits limits;
    limits.maxPatches = 1000;
    Stats stats;
    try {
        (void)radiosityScene(redWallBox(), options, stats, limits);
        FAIL() << "no error";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("more than the limit of 1000"), std::string::npos)
            << e.what();
    }
    // With more triangles than the limit, a larger patch size would not help: not advised.
    limits.maxPatches = 10; // the box has 12
    options.patchSize = 100;
    try {
        (void)radiosityScene(redWallBox(), options, stats, limits);
        FAIL() << "no error";
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "radiosity: the scene's 12 triangles are a patch each at least, more than the "
                  "limit of 10; raise --max-patches");
    }
}

// The memory estimate counts the patch meshes as well as the rows of form factors: it bounds
// what makePatches() makes, and a limit that holds the rows alone refuses the render.
TEST(Radiosity, MemoryEstimateCountsThePatchMeshes) {
    Scene scene = redWallBox();
    for (const Point3& q : scene.meshes[0].positions) // a floor with vertex colours, subdivided
        scene.meshes[0].colours.push_back({q.x, q.y, q.z, 1});
    const float size = 0.25f;
    const Patches p = makePatches(scene, size);
    std::uint64_t made = 0;
    for (Mesh mesh : p.scene.meshes) {
        mesh.radiosity.resize(mesh.positions.size());
        made += sizeOf(mesh).bytes();
    }
    EXPECT_GE(patchMeshBytes(scene, size), made);
    EXPECT_LE(patchMeshBytes(scene, size), 3 * made);
    RenderOptions options = smallRender();
    options.patchSize = size;
    Limits limits;
    limits.maxMemoryBytes = radiosityBytes(p.count()) + made / 2;
    Stats stats;
    EXPECT_THROW((void)radiosityScene(scene, options, stats, limits), UsageError);
}

// The Cornell box (scene 37), each object's meshes given an emission of its index + 1 and
// nothing else: the local model's picture of which object each pixel sees.
Image objectIds(const SceneFile& file, const RenderOptions& options) {
    Scene ids = file.scene;
    ids.lights.clear();
    for (Mesh& mesh : ids.meshes) {
        Material m;
        m.ka = m.kd = m.ks = Colour(0);
        m.ke = Colour(float(mesh.object + 1));
        ids.materials.push_back(m);
        mesh.material = int(ids.materials.size() - 1);
    }
    RenderOptions o = options;
    o.gi = Gi::None;
    o.samples = 1;
    Stats stats;
    return renderLight(ids, o, stats);
}

// The mean colour of the 4 x 4 block at (bx, by), or nothing where the block and the pixels
// around it do not all see object `id` (1: the white walls, 2: red, 3: green).
std::optional<Colour> blockOn(const Image& image, const Image& ids, int bx, int by, float id) {
    for (int y = std::max(0, by * 4 - 1); y < std::min(ids.height, by * 4 + 5); ++y)
        for (int x = std::max(0, bx * 4 - 1); x < std::min(ids.width, bx * 4 + 5); ++x)
            if (ids.at(x, y).r != id)
                return std::nullopt;
    Colour sum(0);
    for (int y = by * 4; y < by * 4 + 4; ++y)
        for (int x = bx * 4; x < bx * 4 + 4; ++x)
            sum += image.at(x, y);
    return sum / 16.0f;
}

// The white walls' redness, R / G, in the image's left and right thirds (the red wall is on
// the left).
std::pair<double, double> whiteRedness(const Image& image, const Image& ids) {
    double r[2] = {0, 0}, g[2] = {0, 0};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const int third = 3 * x / image.width;
            if (third == 1 || ids.at(x, y).r != 1)
                continue;
            r[third / 2] += image.at(x, y).r;
            g[third / 2] += image.at(x, y).g;
        }
    return {r[0] / g[0], r[1] / g[1]};
}

// Scene 37 seen through a band of 8 rows of its view at 48 x 48, across the back wall between
// the tall block's top and the ceiling (y = 450 on the wall), the red and green walls at its ends.
// The camera is turned up to look at that height and its field of view narrowed to the band, so
// each pixel is as wide as in the 48 x 48 view.
SceneFile cornellBand() {
    SceneFile file = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/37-cornell-box.json", {});
    Camera& camera = file.scene.camera;
    constexpr int kRows = 8, kWidth = 48;
    constexpr float kBackWall = 559.2f, kHeight = 450;
    camera.fov =
        2 * glm::degrees(std::atan(std::tan(glm::radians(camera.fov / 2)) * kRows / kWidth));
    camera.target.y = camera.eye.y + (kHeight - camera.eye.y) * (camera.target.z - camera.eye.z) /
                                         (kBackWall - camera.eye.z);
    file.options.width = kWidth;
    file.options.height = kRows;
    return file;
}

// Radiosity's error here falls as the patch size squared (1.9% at patch_size 55, 1.5% at 50,
// 0.8% at 35, against 4096-spp paths), so it converges on the paths' answer; 55 keeps it under
// 3% with the paths' noise at 512 spp (0.3%) on top. Halving the green wall's reflectance for
// radiosity alone makes it 8%, the white walls' 55%.
TEST(RadiosityStatistics, CornellBoxAgreesWithThePathTracer) {
    const SceneFile file = cornellBand();
    RenderOptions options = file.options;
    options.samples = 1;
    const Image ids = objectIds(file, options);
    RenderOptions radiosity = options;
    radiosity.gi = Gi::Radiosity;
    radiosity.patchSize = 55;
    radiosity.samples = 4;
    RenderOptions path = options;
    path.gi = Gi::Path;
    path.samples = 512;
    Stats stats;
    const Image byRadiosity = renderLight(file.scene, radiosity, stats);
    const Image byPaths = renderLight(file.scene, path, stats);
    const Image local = renderLight(file.scene, options, stats);
    // 4 x 4 blocks wholly on one diffuse wall: mean absolute difference over the mean.
    double difference = 0, total = 0;
    int blocks = 0, perWall[3] = {0, 0, 0};
    for (float id : {1.0f, 2.0f, 3.0f})
        for (int by = 0; by < ids.height / 4; ++by)
            for (int bx = 0; bx < ids.width / 4; ++bx) {
                const auto a = blockOn(byRadiosity, ids, bx, by, id);
                const auto b = blockOn(byPaths, ids, bx, by, id);
                if (!a || !b)
                    continue;
                ++blocks;
                ++perWall[int(id) - 1];
                const Colour d = glm::abs(*a - *b);
                difference += d.r + d.g + d.b;
                total += b->r + b->g + b->b;
            }
    EXPECT_GE(perWall[0], 8) << "white";
    EXPECT_GE(perWall[1], 2) << "red";
    EXPECT_GE(perWall[2], 2) << "green";
    ASSERT_GT(total, 0.05 * blocks) << "black";
    EXPECT_LT(difference / total, 0.03) << blocks << " blocks";
    // Colour bleeding: the white walls redder beside the red wall than beside the green one, by
    // both methods (by 65%); not by the local model, whose area light and ambient grey mix in a
    // share that differs a little from side to side (under 1%).
    for (const Image* image : {&byRadiosity, &byPaths}) {
        const auto [left, right] = whiteRedness(*image, ids);
        EXPECT_GT(left, 1.1 * right) << (image == &byPaths ? "path" : "radiosity");
    }
    const auto [localLeft, localRight] = whiteRedness(local, ids);
    EXPECT_NEAR(localLeft, localRight, 1e-2 * localRight);
}

} // namespace
} // namespace illum
