// The large arrays a z-buffer frame's front end fills, kept by a caller that draws frame after
// frame (as a Picture keeps the frame itself), so that their pages are faulted in and zeroed by
// the kernel once rather than every frame: each vertex's clip-space position, its clip code and
// projection, a slot for each screen triangle, the tiles' lists. A one-shot render takes a fresh
// one.
// In: nothing; each stage sizes its array to the frame. Out: the arrays, as the frame left them.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/types.h"
#include "raster/chunk_triangles.h"
#include "raster/setup.h"
#include "raster/tile_lists.h"

namespace illum {

/// A mesh's vertices as assembly reads them: each one's clip code, and where it needs no
/// clipping its projection, once per vertex rather than once per triangle that shares it.
struct MeshVertices {
    std::vector<unsigned> codes;
    std::vector<ScreenVertex> screen;
};

/// What one frame's vertex stage and assembly write, kept for the next. Each array holds exactly
/// what the last frame asked of it: one of another size is freed before its replacement is
/// allocated, so between frames the storage holds no more than the frame just drawn needed
/// (what estimateRenderBytes counts). Within a frame of another scene, the arrays its earlier
/// stages have not yet resized are still the last frame's, so the peak can reach both frames'
/// estimates together: the memory limit is an honest bound for a run of frames of one scene
/// (as bench/peers draws), not for frames of different large scenes through one storage.
/// Its contents are the renderer's: a caller only keeps it, for one thread's frames at a time.
struct FrameStorage {
    std::vector<std::vector<Point4>> clip; // the vertex stage's, per mesh and vertex
    std::vector<MeshVertices> vertices;    // assembly's, per mesh
    std::shared_ptr<TrianglePool> triangles;
    // Assembly's, per chunk: handed back once the frame is drawn (keepTileLists, assemble.h).
    std::vector<TileLists> tileLists;

    /// `v` resized to n elements, its memory kept only where it holds exactly n (the elements
    /// then as the last frame left them, each stage writing every one it reads).
    template <class T, class A> static void resize(std::vector<T, A>& v, std::size_t n) {
        if (v.capacity() != n)
            v = std::vector<T, A>();
        v.resize(n);
    }

    /// A pool of `count` slots: the kept one where it has exactly that many and no assembly holds
    /// it still, else a new one (the kept one let go of first).
    std::shared_ptr<TrianglePool> trianglePool(std::size_t count) {
        if (!triangles || triangles->count != count || triangles.use_count() != 1) {
            triangles.reset();
            triangles = std::make_shared<TrianglePool>(count);
        }
        return triangles;
    }
};

} // namespace illum
