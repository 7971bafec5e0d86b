// Rasterisation of one screen tile: edge functions at every sample, top-left fill rule,
// depth test on 1/w. Writes a visibility buffer (which triangle each sample sees); shading
// happens after, once per visible sample, so hidden surfaces are never shaded.
// In: the tile's binned triangles in draw order. Out: nearest triangle and depth per sample.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/isa.h"
#include "core/unset_allocator.h"
#include "raster/assemble.h"
#include "raster/sample_pattern.h"
#include "scene/cut_out.h"

namespace illum {

inline constexpr std::uint32_t kNoTriangle = std::numeric_limits<std::uint32_t>::max();

/// One sample of the visibility buffer. depth is 1/w: larger is nearer, 0 is the far end.
struct VisibilitySample {
    float depth;
    std::uint32_t triangle;
};

/// A sample no triangle covers.
inline constexpr VisibilitySample kEmptySample{0, kNoTriangle};

/// Pixels [first, end) of one row.
struct RowSpan {
    int first, end;
    bool holds(int x) const { return x >= first && x < end; }
};

/// A tile's pixels [x0, x1) x [y0, y1) and their samples, sample s of pixel (x, y) at
/// ((y - y0) * width + (x - x0)) * samplesPerPixel + s. Only the samples of a row's span (`span`)
/// are kept in `samples`: every sample outside it is empty, kEmptySample, and its memory unset.
/// The rasteriser widens a row's span, clearing the samples it takes in, before it draws there,
/// so a tile's untouched pixels are never cleared and a reader may skip them.
class TileBuffer {
public:
    int x0, y0, x1, y1;
    int samplesPerPixel;
    std::vector<VisibilitySample, UnsetAllocator<VisibilitySample>> samples;

    /// Pixels [x0, x1) x [y0, y1), every sample kEmptySample and kept (each span its whole row).
    TileBuffer(int x0, int y0, int x1, int y1, int samplesPerPixel);
    /// Tile `index` of `grid` over `viewport`, every sample kEmptySample and kept.
    static TileBuffer of(const TileGrid& grid, int index, Viewport viewport, int samplesPerPixel);
    /// Tile `index` of `grid` over `viewport`, every span empty: nothing written yet.
    static TileBuffer unopened(const TileGrid& grid, int index, Viewport viewport,
                               int samplesPerPixel);

    int width() const { return x1 - x0; }
    std::size_t index(int x, int y, int s) const {
        return (std::size_t(y - y0) * width() + (x - x0)) * samplesPerPixel + s;
    }
    /// The pixels of row y whose samples `samples` keeps.
    RowSpan span(int y) const { return m_spans[std::size_t(y - y0)]; }
    /// Widens the spans of rows [top, bottom] to take in pixels [left, right] (inclusive, inside
    /// the tile), each sample newly taken in set to kEmptySample.
    void open(int left, int right, int top, int bottom) {
        for (int y = top; y <= bottom; ++y) {
            RowSpan& row = m_spans[std::size_t(y - y0)];
            if (row.first <= left && right < row.end)
                continue;
            widen(row, y, left, right + 1);
        }
    }

private:
    std::vector<RowSpan> m_spans;
    TileBuffer(int x0, int y0, int x1, int y1, int samplesPerPixel, bool kept);
    void widen(RowSpan& row, int y, int first, int end);
};

struct RasterCounters {
    std::int64_t fragments = 0, depthTestPasses = 0;
};

/// Rasterises the triangles binned to tile `tileIndex`, in submission order, into `tile`, each
/// chunk's under its own depth test. A sample on a hole of `cutOuts` (null: none; tested where it
/// would pass the depth test, at its perspective-correct barycentrics) is left as it was. Boxes
/// of more than two pixels whose edge values fit 32 bits go through `isa`'s lanes
/// (raster/box_lanes.h; the same samples whatever the set), except at one sample a pixel those of
/// at most kSmallBoxSide pixels a side, which are tested pixel by pixel.
void rasterizeTile(const BinnedTriangles& binned, int tileIndex,
                   const std::vector<SampleOffset>& pattern, TileBuffer& tile,
                   RasterCounters& counters, const CutOuts* cutOuts = nullptr, Isa isa = hostIsa());

/// Edge function values of triangle t at sample s of pixel (x, y).
inline void edgesAt(const ScreenTriangle& t, int x, int y, SampleOffset s, std::int64_t e[3]) {
    std::int64_t px = std::int64_t(x) * kSubpixel + s.x, py = std::int64_t(y) * kSubpixel + s.y;
    for (int i = 0; i < 3; ++i)
        e[i] = t.edge(i, px, py);
}

/// Edge i's change from a sample to the sample at the same offset in the pixel to its right:
/// edgesAt(t, x + 1, y, s, .)[i] - edgesAt(t, x, y, s, .)[i], the same at every pixel (the
/// functions are linear with integer steps, so a row's values are its first plus whole steps,
/// exactly).
inline void pixelSteps(const ScreenTriangle& t, std::int64_t step[3]) {
    for (int i = 0; i < 3; ++i)
        step[i] = t.stepX(i) * kSubpixel;
}

} // namespace illum
