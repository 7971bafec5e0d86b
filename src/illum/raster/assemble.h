// Primitive assembly: cull, clip, set up and bin every triangle into screen tiles.
// In: clip-space vertices. Out: screen triangles, and per tile the ones that touch it, in
// submission order (llvmpipe's binner), so each tile can then be rasterised on its own.
#pragma once

#include <array>
#include <bit>
#include <cassert>
#include <cstdint>
#include <vector>

#include "core/stats.h"
#include "raster/chunk_triangles.h"
#include "raster/clip.h"
#include "raster/frame_storage.h"
#include "raster/setup.h"
#include "raster/tile_lists.h"
#include "scene/scene.h"

namespace illum {

/// The screen cut into square tiles, row-major; their side a power of two.
struct TileGrid {
    int tileSize, columns, rows;
    TileGrid(Viewport viewport, int size)
        : tileSize(size), columns((viewport.width + size - 1) / size),
          rows((viewport.height + size - 1) / size), m_shift(std::countr_zero(unsigned(size))) {
        assert(std::has_single_bit(unsigned(size)));
    }
    int count() const { return columns * rows; }
    /// The column (or row) of tiles holding pixel column (or row) `pixel` >= 0.
    int tileOf(int pixel) const { return pixel >> m_shift; }

private:
    int m_shift; // log2(tileSize)
};

/// Nearer: a sample takes a triangle only if it is strictly nearer (the z-buffer; of two at equal
/// depth the first drawn wins). Always: the last drawn wins (the painter's algorithm).
enum class DepthTest { Nearer, Always };

/// Screen triangles in chunks of consecutive input triangles, each chunk with its own per-tile
/// lists; a tile draws chunk 0's list, then chunk 1's, and so on: submission order. Nothing is
/// concatenated, so no triangle is copied after setup.
struct BinnedTriangles {
    struct Chunk {
        ChunkTriangles triangles;
        TileLists tiles; // per tile, indices into triangles
        std::int64_t clipped = 0, culled = 0;
        DepthTest test = DepthTest::Nearer; // how its triangles take samples
    };
    std::vector<Chunk> chunks;

    /// A triangle's name in a visibility buffer: chunk in the high bits, index in the low 16.
    static std::uint32_t id(std::size_t chunk, std::uint16_t index) {
        return std::uint32_t(chunk) << 16 | index;
    }
    const ScreenTriangle& operator[](std::uint32_t id) const {
        return chunks[id >> 16].triangles[id & 0xFFFF];
    }
};

/// A triangle to draw: clip-space corners with their barycentrics in the scene triangle
/// `triangle` of mesh `mesh`, which it shows (all of it, or a piece cut by clipping or splitting).
struct ClipTriangle {
    std::array<ClipVertex, 3> corners;
    std::int32_t mesh;
    std::uint32_t triangle;
};

/// The clip-space guard band |x|, |y| <= guard * w: wide enough that little is ever clipped at
/// the sides, narrow enough that fixed-point screen coordinates stay below 2^29 and edge
/// functions fit in 64 bits.
float guardBand(Viewport viewport);

/// Assembles all triangles of all meshes in scene order, in parallel over fixed chunks; the
/// result does not depend on the thread count. A perspective view's depth test compares 1/w,
/// an orthographic one's NDC z. A triangle whose box holds no sample of `samples` (setupTriangle)
/// is culled.
BinnedTriangles assembleTriangles(const Scene& scene, const std::vector<std::vector<Point4>>& clip,
                                  Viewport viewport, const DepthPlanes& depth, const TileGrid& grid,
                                  int threads, Stats& stats, SampleBox samples = {});

/// The same, with each vertex's clip code and projection and the screen triangles written into
/// `storage`'s arrays, kept from the frame before (the result holds its triangle pool until it
/// is destroyed).
BinnedTriangles assembleTriangles(const Scene& scene, const std::vector<std::vector<Point4>>& clip,
                                  Viewport viewport, const DepthPlanes& depth, const TileGrid& grid,
                                  int threads, Stats& stats, SampleBox samples,
                                  FrameStorage& storage);

/// Hands the tile lists of a frame drawn with `storage` back to it, for the next frame's
/// assembly to make its own in their memory.
void keepTileLists(BinnedTriangles&& binned, FrameStorage& storage);

/// Assembles triangles in the order given (the painter's algorithm draws in this order).
BinnedTriangles assembleTriangles(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                                  const DepthPlanes& depth, const TileGrid& grid, int threads,
                                  Stats& stats, SampleBox samples = {});

/// Every clip-space triangle of the scene, in scene order, with its corners' barycentrics.
std::vector<ClipTriangle> clipTriangles(const Scene& scene,
                                        const std::vector<std::vector<Point4>>& clip);

/// Cuts a triangle against near, far and the guard band into triangles ready for setup.
/// Returns false if the triangle is wholly outside the view volume.
bool clipForSetup(const ClipTriangle& triangle, Viewport viewport, const DepthPlanes& depth,
                  std::vector<ClipTriangle>& out);

/// The same, counting the triangle in `stats` as clipped or culled as assembleTriangles would.
void clipForSetup(const ClipTriangle& triangle, Viewport viewport, const DepthPlanes& depth,
                  std::vector<ClipTriangle>& out, Stats& stats);

} // namespace illum
