// The rasteriser's promises: a mesh that tiles the screen covers every sample exactly once
// (top-left rule, sub-pixel snapping), and coverage is exact at the sample positions.
#include <gtest/gtest.h>

#include <random>

#include "raster/rasterize.h"
#include "raster/sample_pattern.h"
#include "raster/setup.h"

namespace illum {
namespace {

// A (cells+1)^2 grid of vertices over the whole viewport, interior ones jittered by up to a fifth
// of a cell (so every quad stays convex and no triangle folds over), border ones on the border,
// cut into triangles along alternating diagonals.
std::vector<ScreenTriangle> tilingMesh(Viewport viewport, int cells, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> jitter(-0.2f, 0.2f);
    auto ndc = [&](int i, int j) {
        float x = float(i) / cells, y = float(j) / cells;
        if (i > 0 && i < cells)
            x += jitter(random) / cells;
        if (j > 0 && j < cells)
            y += jitter(random) / cells;
        return Point4(2 * x - 1, 2 * y - 1, 0, 1);
    };
    std::vector<Point4> grid;
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i)
            grid.push_back(ndc(i, j));
    auto at = [&](int i, int j) {
        return ClipVertex{grid[std::size_t(j) * (cells + 1) + i], {1, 0, 0}};
    };
    std::vector<ScreenTriangle> triangles;
    PieceStore pieces; // each corner's barycentrics (1, 0, 0): pieces
    auto add = [&](ClipVertex a, ClipVertex b, ClipVertex c) {
        if (auto t = setupTriangle(a, b, c, viewport, 0, std::uint32_t(triangles.size()),
                                   DepthKey::InverseW, {}, &pieces))
            triangles.push_back(*t);
    };
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            if ((i + j) % 2) {
                add(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                add(at(i, j), at(i + 1, j + 1), at(i, j + 1));
            } else {
                add(at(i, j), at(i + 1, j), at(i, j + 1));
                add(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            }
        }
    }
    return triangles;
}

// All triangles in one chunk, all binned to one tile (tile 0) that is the whole viewport.
BinnedTriangles oneTile(const std::vector<ScreenTriangle>& triangles) {
    BinnedTriangles binned;
    BinnedTriangles::Chunk& chunk = binned.chunks.emplace_back();
    for (const ScreenTriangle& t : triangles)
        chunk.triangles.push_back(t);
    chunk.tiles = TileLists(std::vector<TileBox>(triangles.size(), {0, 0, 0, 0}), 1, 1);
    return binned;
}

void expectCoveredExactlyOnce(Viewport viewport, int cells, int samples, unsigned seed) {
    std::vector<ScreenTriangle> triangles = tilingMesh(viewport, cells, seed);
    auto pattern = samplePattern(samples);
    TileBuffer tile(0, 0, viewport.width, viewport.height, samples);
    for (const ScreenTriangle& t : triangles)
        ASSERT_EQ(t.frontFacing, triangles[0].frontFacing) << "the test mesh folded over";
    RasterCounters counters;
    rasterizeTile(oneTile(triangles), 0, pattern, tile, counters);
    // Every sample covered, and no sample covered twice: the fragment count is exact.
    EXPECT_EQ(counters.fragments, std::int64_t(tile.samples.size()));
    std::size_t uncovered = 0;
    for (const VisibilitySample& s : tile.samples)
        uncovered += s.triangle == kNoTriangle;
    EXPECT_EQ(uncovered, 0u);
}

TEST(Rasterize, JitteredGridCoversEverySampleExactlyOnce) {
    for (unsigned seed = 1; seed <= 20; ++seed)
        expectCoveredExactlyOnce({97, 61}, 7, 1, seed);
}

TEST(Rasterize, FineGridWithManySamplesCoversEverySampleExactlyOnce) {
    expectCoveredExactlyOnce({64, 64}, 40, 4, 7);
    expectCoveredExactlyOnce({50, 30}, 13, 16, 8);
    expectCoveredExactlyOnce({31, 17}, 9, 5, 9);
}

TEST(Rasterize, EdgesThroughSampleCentresGoToOneSideOnly) {
    // Vertices exactly on pixel centres: edges pass through sample points, where only the
    // top-left rule decides. Unjittered grid: cells = width / 4 puts vertices on pixel borders
    // for even sizes, and on centres for the half-pixel offset below.
    Viewport viewport{33, 33};
    std::vector<ScreenTriangle> triangles;
    PieceStore pieces; // each corner's barycentrics (1, 0, 0): pieces
    auto v = [&](float px, float py) {
        return ClipVertex{Point4(2 * px / viewport.width - 1, 1 - 2 * py / viewport.height, 0, 1),
                          {}};
    };
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            float x0 = 0.5f + 8 * i, y0 = 0.5f + 8 * j, x1 = x0 + 8, y1 = y0 + 8;
            for (auto [a, b, c] : {std::array{v(x0, y0), v(x1, y0), v(x1, y1)},
                                   std::array{v(x0, y0), v(x1, y1), v(x0, y1)}})
                if (auto t =
                        setupTriangle(a, b, c, viewport, 0, 0, DepthKey::InverseW, {}, &pieces))
                    triangles.push_back(*t);
        }
    }
    TileBuffer tile(0, 0, 33, 33, 1);
    RasterCounters counters;
    rasterizeTile(oneTile(triangles), 0, samplePattern(1), tile, counters);
    // The grid spans centres 0.5 .. 32.5: pixels 0..31 in each axis have their centre inside
    // the half-open span, or on its top/left border. Exactly 32 x 32 samples.
    EXPECT_EQ(counters.fragments, 32 * 32);
}

// Triangles reaching far into the guard band have edge values beyond 32 bits inside the
// viewport, so they take the rasteriser's 64-bit path (small ones take its 32-bit lanes): a fan
// of them around a point inside the viewport, and a small quad cut out of the fan's middle,
// still covers each sample exactly once, with several samples a pixel too.
TEST(Rasterize, GuardBandFanAndSmallTrianglesCoverEverySampleExactlyOnce) {
    for (int samples : {1, 4}) {
        const Viewport viewport{70, 45};
        auto at = [](float x, float y) { return ClipVertex{Point4(x, y, 0, 1), {1, 0, 0}}; };
        const float far = 3000; // NDC: about 10^5 pixels out, inside the guard band
        const ClipVertex outer[4] = {at(-far, -far), at(far, -far), at(far, far), at(-far, far)};
        // The quad (-0.3, -0.2) .. (0.4, 0.5) is cut out; the fan joins its corners to outer's.
        const ClipVertex inner[4] = {at(-0.3f, -0.2f), at(0.4f, -0.2f), at(0.4f, 0.5f),
                                     at(-0.3f, 0.5f)};
        std::vector<ScreenTriangle> triangles;
        PieceStore pieces; // each corner's barycentrics (1, 0, 0): pieces
        auto add = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
            if (auto t = setupTriangle(a, b, c, viewport, 0, std::uint32_t(triangles.size()),
                                       DepthKey::InverseW, {}, &pieces))
                triangles.push_back(*t);
        };
        for (int i = 0; i < 4; ++i) {
            const int j = (i + 1) % 4;
            add(inner[i], outer[i], outer[j]);
            add(inner[i], outer[j], inner[j]);
        }
        add(inner[0], inner[1], inner[2]);
        add(inner[0], inner[2], inner[3]);
        TileBuffer tile(0, 0, viewport.width, viewport.height, samples);
        RasterCounters counters;
        rasterizeTile(oneTile(triangles), 0, samplePattern(samples), tile, counters);
        EXPECT_EQ(counters.fragments, std::int64_t(tile.samples.size())) << samples;
        for (const VisibilitySample& s : tile.samples)
            ASSERT_NE(s.triangle, kNoTriangle);
    }
}

// At the lanes' 32-bit bound: a thin wedge through a 64 x 64 tile, its apex far out in the
// guard band, so that its edge values over the box (up to about 2^31, linear in the apex's
// distance) fall just below 2^31 for the nearer apexes (the 32-bit lanes take it) and just above
// for the farther (the 64-bit path does). Either way each sample's coverage and depth are the
// scalar arithmetic's: covered where every edge value is at least its bias, depth the sum of
// each value, as float, times its corner's depth over twice the area, left to right.
TEST(Rasterize, LanesAndScalarPathAgreeAtTheThirtyTwoBitBound) {
    const Viewport viewport{64, 64};
    const glm::vec3 bary[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    double smallest = 1e300, largest = 0; // of the largest edge value over each wedge's samples
    for (int samples : {1, 4}) {
        const std::vector<SampleOffset> pattern = samplePattern(samples);
        for (std::int32_t apex = 800000; apex <= 1100000; apex += 10000) {
            const ScreenVertex corners[3] = {{-apex, 8192 + 37, 0.5f, 0.5f},
                                             {16684, 8192 - 1024, 0.25f, 0.25f},
                                             {16684, 8192 + 1075, 0.125f, 0.125f}};
            const std::optional<ScreenTriangle> t = setupTriangle(corners, bary, viewport, 0, 0);
            ASSERT_TRUE(t);
            TileBuffer tile(0, 0, 64, 64, samples);
            RasterCounters counters;
            rasterizeTile(oneTile({*t}), 0, pattern, tile, counters);
            const float weight[3] = {float(t->depth[0] * (1.0 / double(t->area2()))),
                                     float(t->depth[1] * (1.0 / double(t->area2()))),
                                     float(t->depth[2] * (1.0 / double(t->area2())))};
            double most = 0;
            for (int y = 0; y < 64; ++y) {
                for (int x = 0; x < 64; ++x) {
                    for (int s = 0; s < samples; ++s) {
                        std::int64_t e[3];
                        edgesAt(*t, x, y, pattern[s], e);
                        const bool inBox =
                            x >= t->minX && x <= t->maxX && y >= t->minY && y <= t->maxY;
                        bool covered = inBox;
                        for (int i = 0; i < 3; ++i) {
                            covered = covered && e[i] >= t->bias[i];
                            if (inBox)
                                most = std::max(most, std::abs(double(e[i])));
                        }
                        const VisibilitySample& got = tile.samples[tile.index(x, y, s)];
                        if (!covered) {
                            ASSERT_EQ(got.triangle, kNoTriangle) << apex << " " << x << " " << y;
                            continue;
                        }
                        const float depth = float(e[0]) * weight[0] + float(e[1]) * weight[1] +
                                            float(e[2]) * weight[2];
                        ASSERT_EQ(got.triangle, 0u) << apex << " " << x << " " << y;
                        ASSERT_EQ(got.depth, depth) << apex << " " << x << " " << y;
                    }
                }
            }
            EXPECT_GT(counters.fragments, 64);
            smallest = std::min(smallest, most), largest = std::max(largest, most);
        }
    }
    EXPECT_LT(smallest, 0.9 * 2147483648.0); // both sides of the bound are tested
    EXPECT_GT(largest, 1.1 * 2147483648.0);
}

// A tile drawn unopened keeps only its rows' spans, unset memory elsewhere: inside the spans its
// samples are those of a tile cleared whole; outside them the cleared tile's are all empty. Small
// triangles (one-pixel boxes among them) and larger ones over the tile's middle rows only, at 1
// and 4 samples, into an unopened tile whose memory holds junk.
TEST(Rasterize, AnUnopenedTileKeepsWhatATileClearedWholeKeepsInsideItsSpans) {
    const Viewport viewport{64, 64};
    std::mt19937 random(11);
    std::uniform_real_distribution<float> x(-0.9f, 0.9f), y(-0.5f, 0.3f), size(0.005f, 0.3f);
    std::vector<ScreenTriangle> triangles;
    PieceStore pieces; // each corner's barycentrics (1, 0, 0): pieces
    for (int i = 0; i < 40; ++i) {
        const float cx = x(random), cy = y(random), r = size(random);
        auto at = [&](float dx, float dy) {
            return ClipVertex{Point4(cx + dx * r, cy + dy * r, 0, 1 + 0.1f * float(i)), {1, 0, 0}};
        };
        if (auto t = setupTriangle(at(0, 0), at(1, 0.2f), at(0.3f, 1), viewport, 0,
                                   std::uint32_t(i), DepthKey::InverseW, {}, &pieces))
            triangles.push_back(*t);
    }
    ASSERT_GT(triangles.size(), 30u);
    for (int samples : {1, 4}) {
        const std::vector<SampleOffset> pattern = samplePattern(samples);
        const TileGrid grid(viewport, 64);
        TileBuffer whole = TileBuffer::of(grid, 0, viewport, samples);
        TileBuffer spans = TileBuffer::unopened(grid, 0, viewport, samples);
        std::fill(spans.samples.begin(), spans.samples.end(), VisibilitySample{1e30f, 12345});
        RasterCounters a, b;
        rasterizeTile(oneTile(triangles), 0, pattern, whole, a);
        rasterizeTile(oneTile(triangles), 0, pattern, spans, b);
        EXPECT_EQ(a.fragments, b.fragments);
        int outside = 0;
        for (int py = 0; py < 64; ++py)
            for (int px = 0; px < 64; ++px)
                for (int s = 0; s < samples; ++s) {
                    const VisibilitySample& w = whole.samples[whole.index(px, py, s)];
                    if (!spans.span(py).holds(px)) {
                        ASSERT_EQ(w.triangle, kNoTriangle) << px << " " << py;
                        ++outside;
                        continue;
                    }
                    const VisibilitySample& got = spans.samples[spans.index(px, py, s)];
                    ASSERT_EQ(got.triangle, w.triangle) << px << " " << py << " " << s;
                    ASSERT_EQ(got.depth, w.depth) << px << " " << py << " " << s;
                }
        EXPECT_GT(outside, 64 * 8 * samples); // rows above and below the triangles, at least
    }
}

// Along a row, a run's first edgesAt() plus whole pixelSteps() are edgesAt() at each pixel (one
// sample and four), for a triangle far enough into the guard band that its values need 64 bits.
TEST(Rasterize, PixelStepsAlongARowGiveEdgesAt) {
    const ScreenVertex corners[3] = {
        {-900000 * 256, 100, 0.5f, 0.5f}, {5000, 3000, 0.25f, 0.25f}, {9000, 90000, 1, 1}};
    const glm::vec3 bary[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const std::optional<ScreenTriangle> t = setupTriangle(corners, bary, {1 << 20, 1 << 20}, 0, 0);
    ASSERT_TRUE(t);
    std::int64_t step[3];
    pixelSteps(*t, step);
    for (int samples : {1, 4})
        for (const SampleOffset s : samplePattern(samples))
            for (int y : {-7, 20, 3000}) {
                std::int64_t e[3];
                edgesAt(*t, -50, y, s, e);
                for (int x = -50; x < 200; ++x) {
                    std::int64_t expected[3];
                    edgesAt(*t, x, y, s, expected);
                    for (int k = 0; k < 3; ++k) {
                        ASSERT_EQ(e[k], expected[k]) << x << " " << y << " " << s.x;
                        e[k] += step[k];
                    }
                }
            }
}

TEST(Rasterize, SetupRejectsZeroAreaAndOffscreen) {
    Viewport viewport{16, 16};
    ClipVertex a{{0, 0, 0, 1}, {}}, b{{0.5f, 0, 0, 1}, {}}, c{{1, 0, 0, 1}, {}};
    EXPECT_FALSE(setupTriangle(a, b, c, viewport, 0, 0)); // collinear
    ClipVertex d{{3, 3, 0, 1}, {}}, e{{4, 3, 0, 1}, {}}, f{{3, 4, 0, 1}, {}};
    EXPECT_FALSE(setupTriangle(d, e, f, viewport, 0, 0)); // right of and above the viewport
}

TEST(SamplePattern, PatternsAreInsideThePixelAndNRooks) {
    for (int n : {1, 2, 3, 4, 5, 8, 9, 16, 32}) {
        auto pattern = samplePattern(n);
        ASSERT_EQ(int(pattern.size()), n);
        std::set<int> xs, ys;
        for (SampleOffset s : pattern) {
            EXPECT_GE(s.x, 0);
            EXPECT_LT(s.x, kSubpixel);
            EXPECT_GE(s.y, 0);
            EXPECT_LT(s.y, kSubpixel);
            xs.insert(s.x);
            ys.insert(s.y);
        }
        // No two samples share a column or a row (n-rooks), so edges at any angle are resolved.
        EXPECT_EQ(int(xs.size()), n) << n;
        EXPECT_EQ(int(ys.size()), n) << n;
    }
    EXPECT_EQ(samplePattern(1)[0].x, kSubpixel / 2); // the pixel centre
}

// Setup snaps to 1/256 pixel as std::llround does, halves away from zero: corners placed at
// exact halves of a sub-pixel, on both sides of the viewport's left edge (the guard band), and
// at random positions, against llround of the same double.
TEST(Setup, SnapsCornersAsLlroundDoes) {
    const Viewport viewport{256, 256};
    std::mt19937 random(5);
    std::uniform_real_distribution<float> anywhere(-3, 3), onScreen(-0.9f, 0.9f);
    int tested = 0;
    for (int m = 0; m < 200; ++m) {
        // sx * 256 = (x / 2 + 1 / 2) * 65536 = m + 1/2 for x = (2m + 1) / 65536 - 1, and
        // -(m + 1/2) for x = -1 - (2m + 1) / 65536.
        const float half = float(2 * m + 1) / 65536;
        for (float x : {half - 1, -1 - half, anywhere(random)}) {
            const float y = onScreen(random);
            const ClipVertex a{{x, y, 0, 1}, {1, 0, 0}}, b{{x + 0.5f, y, 0, 1}, {0, 1, 0}},
                c{{x, y + 0.5f, 0, 1}, {0, 0, 1}};
            const std::optional<ScreenTriangle> t = setupTriangle(a, b, c, viewport, 0, 0);
            if (!t)
                continue; // wholly off screen
            ++tested;
            const double sx = (double(x) * 1.0f * 0.5 + 0.5) * viewport.width;
            EXPECT_EQ(t->x[0], std::int32_t(std::llround(sx * kSubpixel))) << x;
        }
    }
    EXPECT_GT(tested, 400); // the halves left of the viewport reach it through their corner b
}

} // namespace
} // namespace illum
