// The painter's algorithm against the z-buffer: the complete depth sort (Newell, Newell & Sancha)
// draws the z-buffer's picture, with and without cyclic overlap and interpenetration; the naive
// centroid sort fails exactly where it is known to; splits keep each piece's facing and area.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "heap_counter.h"
#include "hsr/painter.h"
#include "image/compare.h"
#include "raster/sample_pattern.h"
#include "raster/tile_renderer.h"
#include "raster/vertex.h"
#include "shade/surface_shader.h"
#include "test_util.h"

namespace illum {
namespace {

using test::renderScene;
using test::sceneFileFromJson;

constexpr float kColourThreshold = 1.5f / 255; // what shows in 8 bits
constexpr float kEdgeDistance = 0.02f;         // pixels; 5 units of the 1/256 snapping grid

Image renderWith(const SceneFile& file, Hsr hsr, int threads = 0) {
    RenderOptions options = file.options;
    options.hsr = hsr;
    options.threads = threads;
    return renderScene(file.scene, options);
}

long differingPixels(const Image& a, const Image& b) {
    return compareImages(a, b, kColourThreshold).differingPixels;
}

// The scene's triangles in clip space, as the painter's algorithms receive them.
std::vector<ClipTriangle> sceneClipTriangles(const SceneFile& file) {
    const Scene& scene = file.scene;
    return clipTriangles(scene, transformVertices(scene, clipFromWorld(scene, file.options), 1));
}

DepthSorted sortScene(const SceneFile& file) {
    Stats stats;
    return depthSort(sceneClipTriangles(file), {file.options.width, file.options.height},
                     cameraPlanes(file.scene), depthSortBudget(file.scene.triangleCount()), stats);
}

// Screen positions (pixels) of the corners of every triangle a depth sort draws: the scene's
// triangles and, where it split them, their pieces.
test::ScreenTriangles drawnTriangles(const SceneFile& file, const DepthSorted& sorted) {
    test::ScreenTriangles out;
    for (const auto* list : {&sorted.ordered, &sorted.leftOver}) {
        for (const ClipTriangle& t : *list) {
            std::array<glm::vec2, 3> s;
            for (int i = 0; i < 3; ++i)
                s[i] =
                    test::toScreen(t.corners[i].position, file.options.width, file.options.height);
            out.push_back(s);
        }
    }
    return out;
}

// Pixels that differ visibly and whose every sample is farther than kEdgeDistance from every
// edge the depth sort drew. Two kinds of edge may go either way by a hair:
// - a scene triangle's edge where a split put a new corner on it: snapped to 1/256 pixel, the
//   corner leaves the edge by up to 1/256 pixel and can open a hairline gap (or overlap) along
//   it, in which a sample shows what is behind;
// - a cut along the line where two triangles cross: there they are at the same depth, and the
//   z-buffer's float 1/w and the cut's rounding may decide a sample next to it differently.
// Away from those edges nothing may differ.
int differencesAwayFromEdges(const SceneFile& file, const DepthSorted& sorted, const Image& a,
                             const Image& b) {
    return test::differencesAwayFromEdges(a, b, drawnTriangles(file, sorted), file.options.samples,
                                          kColourThreshold, kEdgeDistance);
}
int differencesAwayFromEdges(const SceneFile& file, const Image& a, const Image& b) {
    return differencesAwayFromEdges(file, sortScene(file), a, b);
}

// Spheres that overlap on screen at different depths, a cube in front of one and behind another,
// just above a floor (two large triangles, which the naive sort paints over the spheres' lower
// halves): no two surfaces cross or coincide, nothing reaches the near plane. Phong, fog, a spot.
const char* kSpheresScene = R"({
  "image": {"width": 200, "height": 150, "background": [0.1, 0.1, 0.2]},
  "camera": {"eye": [0.5, 1.2, 5], "target": [0, 0.5, 0], "fov": 45},
  "fog": {"color": [0.5, 0.5, 0.6], "z_front": 3, "z_back": 12},
  "render": {"shading": "phong"},
  "materials": {"red": {"color": [0.9, 0.3, 0.2], "ks": 0.6, "shininess": 30},
                "blue": {"color": [0.2, 0.5, 0.9], "ks": 0.3, "specular": "blinn"},
                "grey": {"color": [0.7, 0.7, 0.6]}},
  "lights": [{"type": "ambient", "color": [0.15, 0.15, 0.15]},
             {"type": "point", "position": [2, 3, 2], "attenuation": [1, 0.05, 0.02]},
             {"type": "spot", "position": [-1, 3, 1], "direction": [0.3, -1, -0.3], "angle": 35, "penumbra": 10}],
  "objects": [{"sphere": {"segments": 40}, "material": "red", "scale": 0.6, "translate": [0, 0.62, 0]},
              {"sphere": {"segments": 32}, "material": "blue", "scale": 0.5, "translate": [-0.6, 0.52, -1.5]},
              {"sphere": {"segments": 24}, "material": "red", "scale": 0.4, "translate": [0.7, 0.42, -3]},
              {"sphere": {"segments": 12}, "material": "blue", "scale": 0.3, "translate": [0.4, 0.5, 1.2], "shading": "flat"},
              {"cube": {"size": 0.6}, "material": "blue", "translate": [0.75, 0.32, -0.9], "rotate": [0, 30, 0], "shading": "gouraud"},
              {"plane": {"size": 6}, "material": "grey"}]
})";

TEST(Painter, MatchesTheZBufferBitForBitWhereNothingCrosses) {
    // The same triangles through the same rasteriser: where a visibility order exists the last
    // triangle painted over a sample is the nearest one, so every sample sees what the z-buffer's
    // sees, and shades it with the same barycentrics. Measured: 0 of 30000 pixels differ, at 1
    // and at 4 samples; no threshold is needed. (Where a triangle crosses the near plane the
    // painter's clipped pieces are clipped again in assembly, which moves corners by float
    // rounding: colours then differ by ~1e-7, so this scene keeps clear of the near plane.)
    for (int samples : {1, 4}) {
        SceneFile scene = sceneFileFromJson(kSpheresScene);
        scene.options.samples = samples;
        Image zbuffer = renderWith(scene, Hsr::ZBuffer);
        Image painter = renderWith(scene, Hsr::Painter);
        EXPECT_EQ(compareImages(zbuffer, painter, 0).differingPixels, 0) << samples << " samples";
        // The scene must be one where order matters, or the comparison proves nothing
        // (measured: the naive sort gets 384 pixels wrong at 1 sample, 438 at 4).
        EXPECT_GT(differingPixels(zbuffer, renderWith(scene, Hsr::PainterNaive)), 100);
        // Nothing crosses, so moves (back faces ahead of front faces) settle every conflict.
        DepthSorted sorted = sortScene(scene);
        EXPECT_GT(sorted.counts.moves, 0);
        EXPECT_EQ(sorted.counts.splits, 0);
        EXPECT_EQ(sorted.counts.leftOver, 0);
    }
}

// Three emissive planks along the sides of a triangle, each tilted so that it passes over the
// next at one corner and under the one before at the other (gallery scene 14, smaller).
const char* kCyclicScene = R"({
  "image": {"width": 200, "height": 150, "background": [0, 0, 0]},
  "camera": {"eye": [0, -0.5, 6], "target": [0, 0, 0], "fov": 36},
  "materials": {"red": {"ka": 0, "kd": 0, "ke": [1, 0, 0]},
                "green": {"ka": 0, "kd": 0, "ke": [0, 1, 0]},
                "blue": {"ka": 0, "kd": 0, "ke": [0, 0, 1]}},
  "objects": [
    {"plane": {"size": 1}, "material": "red",   "scale": [3.6, 1, 0.6], "rotate": [90, 15, 0],   "translate": [0, -0.7, 0]},
    {"plane": {"size": 1}, "material": "green", "scale": [3.6, 1, 0.6], "rotate": [90, 15, 120], "translate": [0.6062, 0.35, 0]},
    {"plane": {"size": 1}, "material": "blue",  "scale": [3.6, 1, 0.6], "rotate": [90, 15, 240], "translate": [-0.6062, 0.35, 0]}]
})";

// Draws whole meshes in the order given, each over the ones before.
Image paintMeshesInOrder(const SceneFile& file, const std::vector<int>& order) {
    std::vector<ClipTriangle> all = sceneClipTriangles(file), ordered;
    for (int mesh : order)
        for (const ClipTriangle& t : all)
            if (t.mesh == mesh)
                ordered.push_back(t);
    const RenderOptions& options = file.options;
    const Viewport viewport{options.width, options.height};
    const TileGrid grid(viewport, kTileSize);
    Stats stats;
    const SurfaceShader shader(file.scene, options, nullptr);
    BinnedTriangles binned =
        assembleTriangles(ordered, viewport, cameraPlanes(file.scene), grid, 1, stats);
    for (BinnedTriangles::Chunk& chunk : binned.chunks)
        chunk.test = DepthTest::Always;
    return renderTiles(binned, grid, CameraRays(file.scene.camera, options.width, options.height),
                       shader, nullptr, options, stats);
}

TEST(Painter, NoOrderOfTheCyclicPlanksIsRightButTheDepthSortIs) {
    SceneFile scene = sceneFileFromJson(kCyclicScene);
    Image zbuffer = renderWith(scene, Hsr::ZBuffer);
    // The scene really is cyclic: painting the planks whole, in any of the 6 orders, gets at
    // least one crossing wrong (a crossing is some hundreds of pixels here).
    std::vector<int> order = {0, 1, 2};
    do {
        EXPECT_GT(differingPixels(zbuffer, paintMeshesInOrder(scene, order)), 200)
            << "planks in order " << order[0] << order[1] << order[2];
    } while (std::next_permutation(order.begin(), order.end()));

    // Measured: 218 pixels wrong.
    EXPECT_GT(differingPixels(zbuffer, renderWith(scene, Hsr::PainterNaive)), 100);

    Image painter = renderWith(scene, Hsr::Painter);
    EXPECT_EQ(differencesAwayFromEdges(scene, zbuffer, painter), 0);
    // Near edges only hairline gaps where a cut meets a plank's outline (see
    // differencesAwayFromEdges): measured 0 here, 1 of 480000 in the 800 x 600 gallery scene.
    EXPECT_LE(differingPixels(zbuffer, painter), 2);

    DepthSorted sorted = sortScene(scene);
    EXPECT_GE(sorted.counts.splits, 1) << "a cycle can only be broken by a split";
    EXPECT_EQ(sorted.counts.leftOver, 0);
}

// Two lit triangles that pass through each other along a line, and a third seen from behind
// (back faces are lit one-sidedly, so a piece whose winding flipped would shade differently).
std::string interpenetratingScene(const test::TempDir& dir) {
    dir.write("crossing.obj", R"(
v -1.5 -1 -1
v 1.5 -1 1
v 0 1.2 0
v -1.5 -0.8 1
v 1.5 -0.8 -1
v 0.2 1.0 0.3
v -0.5 -1.5 -0.6
v 0.3 0.9 0.9
v 1.3 -1.4 -0.4
f 1 2 3
f 4 5 6
f 7 8 9
)");
    return R"({
      "image": {"width": 200, "height": 150, "background": [0, 0, 0]},
      "camera": {"eye": [0, 0.3, 5], "target": [0, 0, 0], "fov": 45},
      "materials": {"m": {"color": [0.8, 0.6, 0.3], "ka": 0.2, "kd": 0.8, "ks": 0.4, "shininess": 20}},
      "lights": [{"type": "ambient", "color": [0.3, 0.3, 0.3]},
                 {"type": "directional", "direction": [-0.4, -0.5, -1]}],
      "objects": [{"mesh": "crossing.obj", "material": "m"}]
    })";
}

TEST(Painter, CutsInterpenetratingTrianglesAlongTheirCrossing) {
    test::TempDir dir;
    SceneFile scene = sceneFileFromJson(interpenetratingScene(dir), dir.path().string());
    Image zbuffer = renderWith(scene, Hsr::ZBuffer);
    // Sorting whole triangles paints one over the other on both sides of the crossing lines
    // (measured: 1491 pixels wrong).
    EXPECT_GT(differingPixels(zbuffer, renderWith(scene, Hsr::PainterNaive)), 200);

    Image painter = renderWith(scene, Hsr::Painter);
    EXPECT_EQ(differencesAwayFromEdges(scene, zbuffer, painter), 0);
    // Measured: no pixel differs visibly (728 by up to 6e-8: the pieces' corners carry rounded
    // barycentrics). Along a crossing line the two surfaces are at the same depth, where the
    // z-buffer's float 1/w and the cut's rounding may decide a sample either way.
    EXPECT_LE(differingPixels(zbuffer, painter), 2);

    DepthSorted sorted = sortScene(scene);
    EXPECT_GE(sorted.counts.splits, 2) << "each crossing needs a cut";
    EXPECT_EQ(sorted.counts.leftOver, 0);
}

TEST(Painter, SplitsOnlyWhatOverlapsOnScreen) {
    // Two triangles whose planes cut each other and whose screen boxes overlap, but which lie on
    // either side of a gap along the square's diagonal: test 5 (the projections themselves)
    // tells them apart, so nothing needs moving or cutting.
    test::TempDir dir;
    dir.write("apart.obj", R"(
v -1 -1 -0.5
v 0.9 -1 0.45
v -1 0.9 -0.5
v 1 1 -0.5
v -0.9 1 0.45
v 1 -0.9 -0.5
f 1 2 3
f 4 5 6
)");
    SceneFile scene = sceneFileFromJson(R"({
      "image": {"width": 100, "height": 100},
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 50},
      "materials": {"glow": {"ka": 0, "kd": 0, "ke": [1, 1, 1]}},
      "objects": [{"mesh": "apart.obj", "material": "glow"}]
    })",
                                        dir.path().string());
    DepthSorted sorted = sortScene(scene);
    EXPECT_EQ(sorted.ordered.size(), 2u);
    EXPECT_EQ(sorted.counts.pairsTested, 1);
    EXPECT_EQ(sorted.counts.splits, 0);
    EXPECT_EQ(sorted.counts.moves, 0);
}

// Signed area of a clip-space triangle on screen (NDC), positive counter-clockwise.
double screenArea(const ClipTriangle& t) {
    glm::dvec2 p[3];
    for (int i = 0; i < 3; ++i)
        p[i] = glm::dvec2(t.corners[i].position) / double(t.corners[i].position.w);
    glm::dvec2 a = p[1] - p[0], b = p[2] - p[0];
    return (a.x * b.y - a.y * b.x) / 2;
}

TEST(Painter, SplitPiecesKeepTheirTrianglesFacingAndCoverItExactly) {
    test::TempDir dir;
    SceneFile scene = sceneFileFromJson(interpenetratingScene(dir), dir.path().string());
    std::map<std::pair<int, std::uint32_t>, double> original, pieces;
    for (const ClipTriangle& t : sceneClipTriangles(scene))
        original[{t.mesh, t.triangle}] = screenArea(t);
    DepthSorted sorted = sortScene(scene);
    ASSERT_GT(sorted.ordered.size(), original.size()) << "nothing was split";
    for (const ClipTriangle& t : sorted.ordered) {
        double area = screenArea(t), parent = original.at({t.mesh, t.triangle});
        // Facing comes from the winding: a piece must turn the way its triangle does.
        EXPECT_GT(area * parent, 0)
            << "triangle " << t.triangle << " has a piece wound the other way";
        pieces[{t.mesh, t.triangle}] += area;
        // Barycentrics stay inside the triangle, so pieces shade as parts of it.
        for (const ClipVertex& v : t.corners) {
            EXPECT_GE(std::min({v.bary.x, v.bary.y, v.bary.z}), -1e-6f);
            EXPECT_NEAR(v.bary.x + v.bary.y + v.bary.z, 1.0f, 1e-5f);
        }
    }
    for (const auto& [key, area] : original)
        EXPECT_NEAR(pieces[key], area, 1e-6 * std::abs(area)) << "triangle " << key.second;
}

// A soup of large random triangles that cross one another everywhere: cycles of every length,
// interpenetration, slivers. Each triangle has its own constant colour (MTL "illum 0": ke = Kd).
SceneFile triangleSoup(const test::TempDir& dir, unsigned seed, int count) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> centre(-1, 1), corner(-1.2f, 1.2f);
    std::string obj = "mtllib soup.mtl\n", mtl;
    for (int i = 0; i < count; ++i) {
        Point3 c(centre(random), centre(random), centre(random));
        for (int k = 0; k < 3; ++k)
            obj += "v " + std::to_string(c.x + corner(random)) + " " +
                   std::to_string(c.y + corner(random)) + " " +
                   std::to_string(c.z + corner(random)) + "\n";
        obj += "usemtl m" + std::to_string(i) + "\nf " + std::to_string(3 * i + 1) + " " +
               std::to_string(3 * i + 2) + " " + std::to_string(3 * i + 3) + "\n";
        mtl += "newmtl m" + std::to_string(i) + "\nKd " + std::to_string((i * 37 % 11) / 10.0) +
               " " + std::to_string((i * 53 % 13) / 12.0) + " " +
               std::to_string((i * 71 % 7) / 6.0) + "\nillum 0\n";
    }
    dir.write("soup.obj", obj);
    dir.write("soup.mtl", mtl);
    return sceneFileFromJson(R"({
      "image": {"width": 120, "height": 90},
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "fov": 50},
      "objects": [{"mesh": "soup.obj"}]
    })",
                             dir.path().string());
}

TEST(Painter, AgreesWithTheZBufferOnRandomTriangleSoups) {
    // Measured over these 40 soups of 20: 0 pixels differ away from edges, 11 in all (of 432000)
    // near them, at most 2 in one soup; the naive sort gets 4735 wrong; nothing left over.
    test::TempDir dir;
    long nearEdges = 0, mostInOne = 0, naiveWrong = 0;
    for (unsigned seed = 0; seed < 40; ++seed) {
        SceneFile scene = triangleSoup(dir, seed, 20);
        ASSERT_TRUE(scene.scene.warnings.empty()) << scene.scene.warnings.front();
        ASSERT_EQ(scene.scene.materials.size(), 21u); // the default and one per triangle
        Image zbuffer = renderWith(scene, Hsr::ZBuffer);
        naiveWrong += differingPixels(zbuffer, renderWith(scene, Hsr::PainterNaive));
        Image painter = renderWith(scene, Hsr::Painter);
        EXPECT_EQ(differencesAwayFromEdges(scene, zbuffer, painter), 0) << "seed " << seed;
        long differing = differingPixels(zbuffer, painter);
        nearEdges += differing;
        mostInOne = std::max(mostInOne, differing);
        DepthSorted sorted = sortScene(scene);
        EXPECT_EQ(sorted.counts.leftOver, 0) << "seed " << seed;
    }
    // The soups must be ones where order matters, or agreement proves nothing.
    EXPECT_GT(naiveWrong, 2000);
    EXPECT_LE(nearEdges, 25);
    EXPECT_LE(mostInOne, 3);
}

// The gallery's two scenes show what they say: the naive painter is visibly wrong, the depth
// sort is right.
TEST(Painter, GalleryScenesShowTheNaivePaintersFailures) {
    for (const char* name :
         {"14-painter-cyclic-overlap.json", "15-painter-interpenetrating.json"}) {
        SceneFile scene = loadScene(std::string(ILLUM_SOURCE_DIR) + "/scenes/" + name);
        scene.options.width = 400;
        scene.options.height = 300;
        Image zbuffer = renderWith(scene, Hsr::ZBuffer);
        EXPECT_GT(differingPixels(zbuffer, renderWith(scene, Hsr::PainterNaive)), 500) << name;
        Image painter = renderWith(scene, Hsr::Painter);
        EXPECT_EQ(differencesAwayFromEdges(scene, zbuffer, painter), 0) << name;
        EXPECT_LE(differingPixels(zbuffer, painter), 2) << name;
    }
}

// Large lit triangles through one point, each in its own plane: every pair crosses, and the
// pieces of each split cross the rest again (issue 12: 60 such triangles took 48 s of CPU).
SceneFile crossingTriangles(const test::TempDir& dir, int count) {
    dir.write("crossing.obj", test::crossingTrianglesObj(count));
    return sceneFileFromJson(R"({
      "image": {"width": 120, "height": 90},
      "camera": {"eye": [0, 0, 8], "target": [0, 0, 0], "fov": 40},
      "materials": {"m": {"color": [0.8, 0.6, 0.3], "ka": 0.2, "kd": 0.8}},
      "lights": [{"type": "ambient", "color": [0.3, 0.3, 0.3]},
                 {"type": "directional", "direction": [-0.3, -0.4, -1]}],
      "objects": [{"mesh": "crossing.obj", "material": "m"}]
    })",
                             dir.path().string());
}

DepthSorted sortScene(const SceneFile& file, const DepthSortBudget& budget) {
    Stats stats;
    return depthSort(sceneClipTriangles(file), {file.options.width, file.options.height},
                     cameraPlanes(file.scene), budget, stats);
}

TEST(Painter, MutuallyCrossingTrianglesSpendTheBudgetAndStillDrawTheZBuffersPicture) {
    test::TempDir dir;
    const int count = 60;
    SceneFile scene = crossingTriangles(dir, count);
    const DepthSortBudget budget = depthSortBudget(count);
    DepthSorted sorted = sortScene(scene, budget);
    // Measured: 1627 splits and 4.26 million steps, then 2042 of 2793 triangles left over.
    EXPECT_TRUE(sorted.counts.budgetSpent);
    EXPECT_GT(sorted.counts.leftOver, 0);
    EXPECT_LE(sorted.counts.splits, budget.splits);
    // A scan stops at a cell's start, so the steps pass the budget by at most one cell's list,
    // which holds at most every triangle there ever was (each split adds at most 3).
    EXPECT_LE(sorted.counts.steps, budget.steps + count + 3 * sorted.counts.splits);

    Image zbuffer = renderWith(scene, Hsr::ZBuffer);
    EXPECT_GT(differingPixels(zbuffer, renderWith(scene, Hsr::PainterNaive)), 1000);
    Stats stats;
    RenderOptions options = scene.options;
    options.hsr = Hsr::Painter;
    Image painter = render(scene.scene, options, stats);
    // Measured: no pixel differs. Drawn out of order instead of left over, as the depth sort
    // once drew what no cut could order and what it reached past its budget, 2197 of the 10800
    // differ (the naive sort: 1561).
    EXPECT_EQ(differencesAwayFromEdges(scene, sorted, zbuffer, painter), 0);
    EXPECT_LE(differingPixels(zbuffer, painter), 20);
    ASSERT_EQ(stats.warnings.size(), 1u);
    EXPECT_NE(stats.warnings[0].find("left " + std::to_string(sorted.counts.leftOver) + " of"),
              std::string::npos)
        << stats.warnings[0];
    EXPECT_EQ(stats.depthSortLeftOver, sorted.counts.leftOver);
}

TEST(Painter, AnyBudgetDrawsTheZBuffersPicture) {
    // Whatever the budget, what was ordered is painted in order and the rest is depth-tested
    // against it: from nothing ordered (a z-buffer) to everything. Measured: at most 1 pixel
    // differs, next to an edge; 20 crossing triangles leave 136 pieces that no cut orders even
    // with the whole budget.
    test::TempDir dir;
    std::vector<SceneFile> scenes = {crossingTriangles(dir, 20)};
    for (unsigned seed = 0; seed < 3; ++seed)
        scenes.push_back(triangleSoup(dir, seed, 20));
    for (const SceneFile& scene : scenes) {
        Image zbuffer = renderWith(scene, Hsr::ZBuffer);
        for (std::int64_t steps : {0, 100, 1000, 10000, 1 << 22}) {
            for (std::int64_t splits : {0, 5, 50, 4096}) {
                DepthSorted sorted = sortScene(scene, {splits, steps});
                Stats stats;
                Image painter = drawDepthSorted(scene.scene, scene.options, sorted, stats);
                const std::string budget =
                    std::to_string(steps) + " steps, " + std::to_string(splits) + " splits";
                EXPECT_EQ(differencesAwayFromEdges(scene, sorted, zbuffer, painter), 0) << budget;
                EXPECT_LE(differingPixels(zbuffer, painter), 12) << budget;
            }
        }
    }
}

TEST(Painter, PiecesPastTheMemoryLimitStopNamingTheFlag) {
    test::TempDir dir;
    SceneFile scene = crossingTriangles(dir, 60);
    DepthSortBudget budget = depthSortBudget(60);
    budget.bytes = 64 << 10;
    budget.limitBytes = 64 * kMiB;
    try {
        sortScene(scene, budget);
        ADD_FAILURE() << "no error";
    } catch (const UsageError& e) {
        EXPECT_STREQ(e.what(), "the painter's depth sort grew past the memory limit of 64 MiB; "
                               "raise it with --max-memory");
    }
}

TEST(Painter, APileOfScreenCoveringTrianglesTakesMemoryLinearInItsSize) {
    // Every pair overlaps and none crosses. The screen grid used to list each triangle in each
    // of its n / 2 cells (20,000 reached 2 GB); now its entries are at most 8 a triangle, and
    // the depth sort takes no more than depthSortBytes, which the memory estimate counts.
    const int count = 2000;
    test::TempDir dir;
    std::string obj = "v -10 -10 0\nv 10 -10 0\nv 0 10 0\n";
    for (int i = 0; i < count; ++i)
        obj += "f 1 2 3\n";
    dir.write("pile.obj", obj);
    SceneFile scene = sceneFileFromJson(R"({"image": {"width": 64, "height": 48},
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]}, "objects": [{"mesh": "pile.obj"}]})",
                                        dir.path().string());
    const std::vector<ClipTriangle> triangles = sceneClipTriangles(scene);
    const std::size_t before = test::resetHeapPeak();
    Stats stats;
    DepthSorted sorted =
        depthSort(triangles, {64, 48}, cameraPlanes(scene.scene), depthSortBudget(count), stats);
    const std::size_t peak = test::heapPeak() - before;
    // The input is the caller's here; depthSortBytes counts it too.
    EXPECT_LE(peak, depthSortBytes(count)) << "peak " << peak;
    EXPECT_EQ(sorted.ordered.size() + sorted.leftOver.size(), std::size_t(count));
    EXPECT_EQ(sorted.counts.splits, 0);
}

TEST(Painter, ThreadCountDoesNotChangeEitherVariant) {
    test::TempDir dir;
    SceneFile crossing = sceneFileFromJson(interpenetratingScene(dir), dir.path().string());
    SceneFile spheres = sceneFileFromJson(kSpheresScene);
    spheres.options.samples = 4;
    for (const SceneFile* scene : {&crossing, &spheres}) {
        for (Hsr hsr : {Hsr::Painter, Hsr::PainterNaive}) {
            Image one = renderWith(*scene, hsr, 1);
            EXPECT_TRUE(one.pixels == renderWith(*scene, hsr, 2).pixels);
            EXPECT_TRUE(one.pixels == renderWith(*scene, hsr, 3).pixels);
        }
    }
}

} // namespace
} // namespace illum
