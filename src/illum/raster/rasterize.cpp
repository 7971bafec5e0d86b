#include "raster/rasterize.h"

#include <algorithm>
#include <array>

#include "raster/box_lanes.h"

namespace illum {

namespace {

// What one covered sample does, at depth `depth` and edge values e0, e1, e2 (each less its
// edge's bias): the depth test, then (`cutOut`: the triangle's mesh has an alpha map) the hole
// test, then the write. The scalar paths below come here for every covered sample; the lanes
// (raster/box_lanes.h) do the same without the hole test, which keeps a cut-out's boxes here.
template <DepthTest test, bool cutOut>
void coverSample(const ScreenTriangle& t, std::uint32_t id, float depth, std::int64_t e0,
                 std::int64_t e1, std::int64_t e2, VisibilitySample& out, RasterCounters& counters,
                 const CutOuts* cutOuts) {
    ++counters.fragments;
    if (test == DepthTest::Always || depth > out.depth) {
        if (cutOut &&
            cutOuts->hole(t.mesh, t.triangle,
                          interpolate(t, e0 + t.bias[0], e1 + t.bias[1], e2 + t.bias[2]).bary))
            return;
        out = {depth, id};
        ++counters.depthTestPasses;
    }
}

// The depth key = sum e_i * depth_i / area2 is linear in the edge functions: its weights.
void depthWeights(const ScreenTriangle& t, float weight[3]) {
    const double inverseArea = 1.0 / double(t.area2());
    for (int i = 0; i < 3; ++i)
        weight[i] = float(t.depth[i] * inverseArea);
}

// The depth at a sample from its edge values, each less its bias (the bias moved the edge by one
// unit for the fill rule; depth uses the true values), summed left to right: every scalar path
// computes it so, and the lanes lane for lane.
float depthAt(const ScreenTriangle& t, const float weight[3], std::int64_t e0, std::int64_t e1,
              std::int64_t e2) {
    return float(e0 + t.bias[0]) * weight[0] + float(e1 + t.bias[1]) * weight[1] +
           float(e2 + t.bias[2]) * weight[2];
}

// A triangle's terms over its box within one tile: the box, the edge functions' steps per pixel,
// their values at the box's first pixel's corner and at each sample relative to a pixel's corner
// (bias included), and the depth's weights.
struct BoxInTile {
    int x0, x1, y0, y1; // inclusive
    std::int64_t stepX[3], stepY[3];
    std::int64_t rowStart[3];     // at (x0, y0)'s corner
    const std::int64_t* offsets;  // [s * 3 + i]: edge i at sample s, less its bias
    std::int64_t lowest, highest; // of the offsets
    float depthWeight[3];
};

// The triangle's box within the tile and its terms; false if the box is empty.
bool boxInTile(const ScreenTriangle& t, const TileBuffer& tile,
               const std::vector<SampleOffset>& pattern, std::vector<std::int64_t>& offsets,
               BoxInTile& box) {
    box.x0 = std::max(int(t.minX), tile.x0), box.x1 = std::min(int(t.maxX), tile.x1 - 1);
    box.y0 = std::max(int(t.minY), tile.y0), box.y1 = std::min(int(t.maxY), tile.y1 - 1);
    if (box.x0 > box.x1 || box.y0 > box.y1)
        return false;
    const int n = int(pattern.size());
    box.lowest = 0, box.highest = 0;
    for (int i = 0; i < 3; ++i) {
        box.stepX[i] = t.stepX(i) * kSubpixel;
        box.stepY[i] = t.stepY(i) * kSubpixel;
        for (int s = 0; s < n; ++s) { // edge value at sample s relative to the pixel's corner
            const std::int64_t o =
                t.stepX(i) * pattern[s].x + t.stepY(i) * pattern[s].y - t.bias[i];
            offsets[s * 3 + i] = o;
            box.lowest = std::min(box.lowest, o), box.highest = std::max(box.highest, o);
        }
        box.rowStart[i] =
            t.edge(i, std::int64_t(box.x0) * kSubpixel, std::int64_t(box.y0) * kSubpixel);
    }
    box.offsets = offsets.data();
    depthWeights(t, box.depthWeight);
    return true;
}

// Whether lanes `width` pixels wide take the box: edge values are linear, so over the box,
// widened to whole groups of `width` pixels, they are largest and smallest at its corners; where
// those fit in 32 bits, so does every value the lanes step through, and `width` pixels are tested
// at once, exactly. (A box of one or two pixels, as most of a fine mesh's are, is quicker tested
// one sample at a time.)
bool fitsInLanes(const BoxInTile& box, int width) {
    if ((box.x1 - box.x0 + 1) * (box.y1 - box.y0 + 1) <= 2)
        return false;
    const int groups = (box.x1 - box.x0) / width + 1;
    for (int i = 0; i < 3; ++i) {
        const std::int64_t right = box.stepX[i] * (groups * width - 1),
                           down = box.stepY[i] * (box.y1 - box.y0);
        const std::int64_t lo = box.rowStart[i] + std::min<std::int64_t>(0, right) +
                                std::min<std::int64_t>(0, down) + box.lowest;
        const std::int64_t hi = box.rowStart[i] + std::max<std::int64_t>(0, right) +
                                std::max<std::int64_t>(0, down) + box.highest;
        const std::int64_t groupStep = std::abs(box.stepX[i]) * width;
        if (lo < std::numeric_limits<std::int32_t>::min() ||
            hi >= std::numeric_limits<std::int32_t>::max() || // plus a bias of 1
            groupStep > std::numeric_limits<std::int32_t>::max())
            return false;
    }
    return true;
}

// The box through `lanes` (raster/box_lanes.h), which fitsInLanes() allowed: its numbers, each
// sample's edge values at the box's first pixel in `starts`.
void rasterizeInLanes(const ScreenTriangle& t, std::uint32_t id, DepthTest test,
                      const BoxInTile& box, int n, const BoxLanes& lanes,
                      std::vector<std::int64_t>& starts, TileBuffer& tile,
                      RasterCounters& counters) {
    LaneBox in{};
    in.first = &tile.samples[tile.index(box.x0, box.y0, 0)];
    in.rowStride = tile.width() * n;
    in.samplesPerPixel = n;
    in.width = box.x1 - box.x0 + 1, in.height = box.y1 - box.y0 + 1;
    in.room = tile.x1 - box.x0;
    for (int s = 0; s < n; ++s)
        for (int i = 0; i < 3; ++i)
            starts[std::size_t(s) * 3 + i] = box.rowStart[i] + box.offsets[s * 3 + i];
    in.start = starts.data();
    for (int i = 0; i < 3; ++i) {
        in.stepY[i] = box.stepY[i];
        in.stepX[i] = std::int32_t(box.stepX[i]);
        in.bias[i] = t.bias[i];
        in.depthWeight[i] = box.depthWeight[i];
    }
    in.id = id;
    in.always = test == DepthTest::Always;
    lanes.cover(in, counters);
}

// The box one sample at a time, in 64 bits.
template <DepthTest test, bool cutOut>
void rasterizeSampleBySample(const ScreenTriangle& t, std::uint32_t id, BoxInTile box, int n,
                             TileBuffer& tile, RasterCounters& counters, const CutOuts* cutOuts) {
    const std::int64_t* offsets = box.offsets;
    for (int y = box.y0; y <= box.y1; ++y) {
        std::int64_t e[3] = {box.rowStart[0], box.rowStart[1], box.rowStart[2]};
        for (int x = box.x0; x <= box.x1; ++x) {
            VisibilitySample* out = &tile.samples[tile.index(x, y, 0)];
            for (int s = 0; s < n; ++s) {
                std::int64_t e0 = e[0] + offsets[s * 3], e1 = e[1] + offsets[s * 3 + 1],
                             e2 = e[2] + offsets[s * 3 + 2];
                if ((e0 | e1 | e2) < 0)
                    continue;
                coverSample<test, cutOut>(t, id, depthAt(t, box.depthWeight, e0, e1, e2), e0, e1,
                                          e2, out[s], counters, cutOuts);
            }
            for (int i = 0; i < 3; ++i)
                e[i] += box.stepX[i];
        }
        for (int i = 0; i < 3; ++i)
            box.rowStart[i] += box.stepY[i];
    }
}

// A triangle whose box is one pixel (x, y), as most of a fine mesh's are once setup has shrunk
// their boxes to the pixels they cover: its samples tested directly, each edge value and the
// depth as rasterizeSampleBySample computes them (the edge functions are linear, so the value at
// a sample is the value at the pixel's corner plus the sample's offset, exactly).
template <DepthTest test, bool cutOut>
void rasterizePixel(const ScreenTriangle& t, std::uint32_t id,
                    const std::vector<SampleOffset>& pattern, TileBuffer& tile,
                    RasterCounters& counters, const CutOuts* cutOuts) {
    const int x = t.minX, y = t.minY;
    if (x < tile.x0 || x >= tile.x1 || y < tile.y0 || y >= tile.y1)
        return;
    tile.open(x, x, y, y);
    float weight[3];
    depthWeights(t, weight);
    VisibilitySample* out = &tile.samples[tile.index(x, y, 0)];
    for (std::size_t s = 0; s < pattern.size(); ++s) {
        const std::int64_t px = std::int64_t(x) * kSubpixel + pattern[s].x,
                           py = std::int64_t(y) * kSubpixel + pattern[s].y;
        const std::int64_t e0 = t.edge(0, px, py) - t.bias[0], e1 = t.edge(1, px, py) - t.bias[1],
                           e2 = t.edge(2, px, py) - t.bias[2];
        if ((e0 | e1 | e2) < 0)
            continue;
        coverSample<test, cutOut>(t, id, depthAt(t, weight, e0, e1, e2), e0, e1, e2, out[s],
                                  counters, cutOuts);
    }
}

// At one sample a pixel (at `sample`), a box of at most kSmallBoxSide pixels a side (as a fine
// mesh's are, setup having shrunk them to the pixels they cover): each pixel's edge values stepped
// exactly from the box's first sample within the tile, and each covered sample's depth, as
// rasterizeSampleBySample computes them, without the per-sample terms and the lanes' set-up a
// larger box or a pattern of several samples needs.
template <DepthTest test, bool cutOut>
void rasterizeSmallBox(const ScreenTriangle& t, std::uint32_t id, SampleOffset sample,
                       TileBuffer& tile, RasterCounters& counters, const CutOuts* cutOuts) {
    const int x0 = std::max(int(t.minX), tile.x0), x1 = std::min(int(t.maxX), tile.x1 - 1);
    const int y0 = std::max(int(t.minY), tile.y0), y1 = std::min(int(t.maxY), tile.y1 - 1);
    if (x0 > x1 || y0 > y1)
        return;
    tile.open(x0, x1, y0, y1);
    float weight[3];
    depthWeights(t, weight);
    forEachPixelsEdges(t, x0, x1, y0, y1, sample.x, sample.y,
                       [&](int x, int y, std::int64_t e0, std::int64_t e1, std::int64_t e2) {
                           if ((e0 | e1 | e2) >= 0)
                               coverSample<test, cutOut>(t, id, depthAt(t, weight, e0, e1, e2), e0,
                                                         e1, e2, tile.samples[tile.index(x, y, 0)],
                                                         counters, cutOuts);
                       });
}

// What a triangle's box needs besides the triangle: the sample pattern, the lanes, and room for
// the per-sample edge terms (3 a sample each).
struct TriangleScratch {
    const std::vector<SampleOffset>& pattern;
    const BoxLanes& lanes;
    std::vector<std::int64_t> offsets, starts;
};

// A box that may have a cut-out's holes goes sample by sample (the hole test is baseline code).
template <DepthTest test, bool cutOut>
void rasterizeTriangle(const ScreenTriangle& t, std::uint32_t id, TriangleScratch& scratch,
                       TileBuffer& tile, RasterCounters& counters, const CutOuts* cutOuts) {
    if (t.minX == t.maxX && t.minY == t.maxY)
        return rasterizePixel<test, cutOut>(t, id, scratch.pattern, tile, counters, cutOuts);
    if (scratch.pattern.size() == 1 && t.maxX - t.minX < kSmallBoxSide &&
        t.maxY - t.minY < kSmallBoxSide)
        return rasterizeSmallBox<test, cutOut>(t, id, scratch.pattern[0], tile, counters, cutOuts);
    BoxInTile box;
    if (!boxInTile(t, tile, scratch.pattern, scratch.offsets, box))
        return;
    tile.open(box.x0, box.x1, box.y0, box.y1);
    const int n = int(scratch.pattern.size());
    if (!cutOut && fitsInLanes(box, scratch.lanes.width))
        rasterizeInLanes(t, id, test, box, n, scratch.lanes, scratch.starts, tile, counters);
    else
        rasterizeSampleBySample<test, cutOut>(t, id, box, n, tile, counters, cutOuts);
}

} // namespace

TileBuffer::TileBuffer(int left, int top, int right, int bottom, int perPixel, bool kept)
    : x0(left), y0(top), x1(right), y1(bottom), samplesPerPixel(perPixel) {
    samples.resize(std::size_t(width()) * (y1 - y0) * samplesPerPixel); // unset
    m_spans.assign(std::size_t(y1 - y0), kept ? RowSpan{x0, x1} : RowSpan{x0, x0});
    if (kept)
        std::fill(samples.begin(), samples.end(), kEmptySample);
}

TileBuffer::TileBuffer(int left, int top, int right, int bottom, int perPixel)
    : TileBuffer(left, top, right, bottom, perPixel, true) {}

namespace {

// Tile `index` of `grid`'s pixels, clipped to `viewport`: x0, y0, x1, y1.
std::array<int, 4> tileRect(const TileGrid& grid, int index, Viewport viewport) {
    const int tx = index % grid.columns, ty = index / grid.columns;
    return {tx * grid.tileSize, ty * grid.tileSize,
            std::min(viewport.width, (tx + 1) * grid.tileSize),
            std::min(viewport.height, (ty + 1) * grid.tileSize)};
}

} // namespace

TileBuffer TileBuffer::of(const TileGrid& grid, int index, Viewport viewport, int samplesPerPixel) {
    const auto [left, top, right, bottom] = tileRect(grid, index, viewport);
    return {left, top, right, bottom, samplesPerPixel, true};
}

TileBuffer TileBuffer::unopened(const TileGrid& grid, int index, Viewport viewport,
                                int samplesPerPixel) {
    const auto [left, top, right, bottom] = tileRect(grid, index, viewport);
    return {left, top, right, bottom, samplesPerPixel, false};
}

void TileBuffer::widen(RowSpan& row, int y, int first, int end) {
    auto clear = [&](int from, int to) {
        std::fill(samples.begin() + std::ptrdiff_t(index(from, y, 0)),
                  samples.begin() + std::ptrdiff_t(index(to, y, 0)), kEmptySample);
    };
    if (row.first >= row.end) { // empty
        clear(first, end);
        row = {first, end};
        return;
    }
    if (first < row.first)
        clear(first, row.first), row.first = first;
    if (end > row.end)
        clear(row.end, end), row.end = end;
}

void rasterizeTile(const BinnedTriangles& binned, int tileIndex,
                   const std::vector<SampleOffset>& pattern, TileBuffer& tile,
                   RasterCounters& counters, const CutOuts* cutOuts, Isa isa) {
    TriangleScratch scratch{pattern, boxLanesFor(isa),
                            std::vector<std::int64_t>(pattern.size() * 3),
                            std::vector<std::int64_t>(pattern.size() * 3)};
    for (std::size_t c = 0; c < binned.chunks.size(); ++c) {
        const BinnedTriangles::Chunk& chunk = binned.chunks[c];
        const bool nearer = chunk.test == DepthTest::Nearer;
        auto solid = nearer ? rasterizeTriangle<DepthTest::Nearer, false>
                            : rasterizeTriangle<DepthTest::Always, false>;
        auto cut = nearer ? rasterizeTriangle<DepthTest::Nearer, true>
                          : rasterizeTriangle<DepthTest::Always, true>;
        for (std::uint16_t index : chunk.tiles[tileIndex]) {
            const ScreenTriangle& t = chunk.triangles[index];
            (cutOuts && cutOuts->any() && cutOuts->cutsOut(t.mesh) ? cut : solid)(
                t, BinnedTriangles::id(c, index), scratch, tile, counters, cutOuts);
        }
    }
}

} // namespace illum
