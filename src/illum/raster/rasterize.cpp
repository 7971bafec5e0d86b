#include "raster/rasterize.h"

#include <algorithm>

namespace illum {

namespace {

// `cutOut`: the triangle's mesh has an alpha map, so a sample that passes the depth test is
// asked whether it is a hole before it is taken.
template <DepthTest test, bool cutOut>
void rasterizeTriangle(const ScreenTriangle& t, std::uint32_t id,
                       const std::vector<SampleOffset>& pattern, std::vector<std::int64_t>& offsets,
                       TileBuffer& tile, RasterCounters& counters, const CutOuts* cutOuts) {
    const int n = int(pattern.size());
    const int x0 = std::max(t.minX, tile.x0), x1 = std::min(t.maxX, tile.x1 - 1);
    const int y0 = std::max(t.minY, tile.y0), y1 = std::min(t.maxY, tile.y1 - 1);
    if (x0 > x1 || y0 > y1)
        return;
    std::int64_t stepX[3], stepY[3];
    for (int i = 0; i < 3; ++i) {
        stepX[i] = t.stepX(i) * kSubpixel;
        stepY[i] = t.stepY(i) * kSubpixel;
        for (int s = 0; s < n; ++s) // edge value at sample s relative to the pixel's corner
            offsets[s * 3 + i] = t.stepX(i) * pattern[s].x + t.stepY(i) * pattern[s].y - t.bias[i];
    }
    // The depth key = sum e_i * depth_i / area2 is linear in the edge functions.
    const double inverseArea = 1.0 / double(t.area2);
    const float depthWeight[3] = {float(t.depth[0] * inverseArea), float(t.depth[1] * inverseArea),
                                  float(t.depth[2] * inverseArea)};
    std::int64_t rowStart[3];
    for (int i = 0; i < 3; ++i)
        rowStart[i] = t.edge(i, std::int64_t(x0) * kSubpixel, std::int64_t(y0) * kSubpixel);
    for (int y = y0; y <= y1; ++y) {
        std::int64_t e[3] = {rowStart[0], rowStart[1], rowStart[2]};
        for (int x = x0; x <= x1; ++x) {
            VisibilitySample* out = &tile.samples[tile.index(x, y, 0)];
            for (int s = 0; s < n; ++s) {
                std::int64_t e0 = e[0] + offsets[s * 3], e1 = e[1] + offsets[s * 3 + 1],
                             e2 = e[2] + offsets[s * 3 + 2];
                if ((e0 | e1 | e2) < 0)
                    continue;
                ++counters.fragments;
                // The bias moved the edge by one unit for the rule; depth uses true values.
                float depth = float(e0 + t.bias[0]) * depthWeight[0] +
                              float(e1 + t.bias[1]) * depthWeight[1] +
                              float(e2 + t.bias[2]) * depthWeight[2];
                if (test == DepthTest::Always || depth > out[s].depth) {
                    if (cutOut &&
                        cutOuts->hole(
                            t.mesh, t.triangle,
                            interpolate(t, e0 + t.bias[0], e1 + t.bias[1], e2 + t.bias[2]).bary))
                        continue;
                    out[s] = {depth, id};
                    ++counters.depthTestPasses;
                }
            }
            for (int i = 0; i < 3; ++i)
                e[i] += stepX[i];
        }
        for (int i = 0; i < 3; ++i)
            rowStart[i] += stepY[i];
    }
}

} // namespace

TileBuffer TileBuffer::of(const TileGrid& grid, int index, Viewport viewport, int samplesPerPixel) {
    const int tx = index % grid.columns, ty = index / grid.columns;
    TileBuffer tile{tx * grid.tileSize,
                    ty * grid.tileSize,
                    std::min(viewport.width, (tx + 1) * grid.tileSize),
                    std::min(viewport.height, (ty + 1) * grid.tileSize),
                    samplesPerPixel,
                    {}};
    tile.samples.resize(std::size_t(tile.width()) * (tile.y1 - tile.y0) * samplesPerPixel);
    return tile;
}

void rasterizeTile(const BinnedTriangles& binned, int tileIndex,
                   const std::vector<SampleOffset>& pattern, TileBuffer& tile,
                   RasterCounters& counters, const CutOuts* cutOuts) {
    std::vector<std::int64_t> offsets(pattern.size() * 3);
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
                t, BinnedTriangles::id(c, index), pattern, offsets, tile, counters, cutOuts);
        }
    }
}

} // namespace illum
