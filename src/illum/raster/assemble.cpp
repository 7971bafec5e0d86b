#include "raster/assemble.h"

#include <algorithm>

#include "core/parallel.h"
#include "raster/clip.h"

namespace illum {

namespace {

// Clipping makes at most 7 triangles of one, so a chunk's triangles fit 16-bit indices.
constexpr std::size_t kChunk = 8192;
static_assert(kChunk * (kMaxClippedVertices - 2) <= 0x10000);

using Chunk = BinnedTriangles::Chunk;

void bin(Chunk& chunk, const ScreenTriangle& t, const TileGrid& grid) {
    auto index = std::uint16_t(chunk.triangles.size());
    chunk.triangles.push_back(t);
    for (int ty = t.minY / grid.tileSize; ty <= t.maxY / grid.tileSize; ++ty)
        for (int tx = t.minX / grid.tileSize; tx <= t.maxX / grid.tileSize; ++tx)
            chunk.tiles[std::size_t(ty) * grid.columns + tx].push_back(index);
}

// Clip-space guard band: wide enough that little is ever clipped at the sides, narrow enough
// that fixed-point screen coordinates stay below 2^29 and edge functions fit in 64 bits.
float guardBand(Viewport viewport) {
    return float((1 << 21) / std::max(viewport.width, viewport.height));
}

// Assembles `count` triangles, triangle(i) giving the i-th in draw order, in chunks of kChunk.
template <class Source>
BinnedTriangles assemble(std::size_t count, Source triangle, Viewport viewport,
                         const DepthPlanes& depth, const TileGrid& grid, int threads,
                         Stats& stats) {
    const float guard = guardBand(viewport);
    const DepthKey key = depth.onW ? DepthKey::InverseW : DepthKey::NdcZ;
    BinnedTriangles out;
    out.chunks.resize((count + kChunk - 1) / kChunk);
    parallelFor(int(out.chunks.size()), threads, [&](int c) {
        Chunk& chunk = out.chunks[c];
        chunk.tiles.resize(grid.count());
        const std::size_t first = std::size_t(c) * kChunk, end = std::min(count, first + kChunk);
        chunk.triangles.reserve(end - first);
        for (std::size_t i = first; i < end; ++i) {
            const ClipTriangle t = triangle(i);
            const auto& v = t.corners;
            if (outcode(v[0].position, depth) & outcode(v[1].position, depth) &
                outcode(v[2].position, depth)) {
                ++chunk.culled;
                continue;
            }
            bool drawn = false;
            auto emit = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& cc) {
                if (auto screen = setupTriangle(a, b, cc, viewport, t.mesh, t.triangle, key)) {
                    bin(chunk, *screen, grid);
                    drawn = true;
                }
            };
            if (!needsClipping(v[0].position, v[1].position, v[2].position, guard, depth)) {
                emit(v[0], v[1], v[2]);
            } else {
                ++chunk.clipped;
                ClippedPolygon polygon;
                int n = clipTriangle(v, guard, depth, polygon);
                for (int k = 1; k + 1 < n; ++k)
                    emit(polygon[0], polygon[k], polygon[k + 1]);
            }
            chunk.culled += !drawn;
        }
    });
    for (const Chunk& chunk : out.chunks) {
        stats.trianglesClipped += chunk.clipped;
        stats.trianglesCulled += chunk.culled;
        stats.trianglesRasterized += std::int64_t(chunk.triangles.size());
    }
    stats.trianglesIn += std::int64_t(count);
    return out;
}

ClipTriangle sceneTriangle(const Scene& scene, const std::vector<std::vector<Point4>>& clip,
                           int mesh, std::uint32_t triangle) {
    const auto& t = scene.meshes[mesh].triangles[triangle];
    return {{ClipVertex{clip[mesh][t[0]], {1, 0, 0}}, ClipVertex{clip[mesh][t[1]], {0, 1, 0}},
             ClipVertex{clip[mesh][t[2]], {0, 0, 1}}},
            mesh,
            triangle};
}

} // namespace

BinnedTriangles assembleTriangles(const Scene& scene, const std::vector<std::vector<Point4>>& clip,
                                  Viewport viewport, const DepthPlanes& depth, const TileGrid& grid,
                                  int threads, Stats& stats) {
    std::vector<std::size_t> firstOfMesh; // global index of each mesh's first triangle
    std::size_t count = 0;
    for (const Mesh& mesh : scene.meshes) {
        firstOfMesh.push_back(count);
        count += mesh.triangles.size();
    }
    auto triangle = [&](std::size_t i) {
        // The last mesh starting at or before i; an empty mesh shares its successor's start.
        int m =
            int(std::upper_bound(firstOfMesh.begin(), firstOfMesh.end(), i) - firstOfMesh.begin()) -
            1;
        return sceneTriangle(scene, clip, m, std::uint32_t(i - firstOfMesh[m]));
    };
    return assemble(count, triangle, viewport, depth, grid, threads, stats);
}

BinnedTriangles assembleTriangles(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                                  const DepthPlanes& depth, const TileGrid& grid, int threads,
                                  Stats& stats) {
    return assemble(
        triangles.size(), [&](std::size_t i) { return triangles[i]; }, viewport, depth, grid,
        threads, stats);
}

std::vector<ClipTriangle> clipTriangles(const Scene& scene,
                                        const std::vector<std::vector<Point4>>& clip) {
    std::vector<ClipTriangle> out;
    out.reserve(scene.triangleCount());
    for (std::size_t m = 0; m < scene.meshes.size(); ++m)
        for (std::size_t f = 0; f < scene.meshes[m].triangles.size(); ++f)
            out.push_back(sceneTriangle(scene, clip, int(m), std::uint32_t(f)));
    return out;
}

bool clipForSetup(const ClipTriangle& triangle, Viewport viewport, const DepthPlanes& depth,
                  std::vector<ClipTriangle>& out) {
    const auto& v = triangle.corners;
    if (outcode(v[0].position, depth) & outcode(v[1].position, depth) &
        outcode(v[2].position, depth))
        return false;
    const float guard = guardBand(viewport);
    if (!needsClipping(v[0].position, v[1].position, v[2].position, guard, depth)) {
        out.push_back(triangle);
        return true;
    }
    ClippedPolygon polygon;
    int n = clipTriangle(v, guard, depth, polygon);
    for (int k = 1; k + 1 < n; ++k)
        out.push_back({{polygon[0], polygon[k], polygon[k + 1]}, triangle.mesh, triangle.triangle});
    return n > 0;
}

void clipForSetup(const ClipTriangle& triangle, Viewport viewport, const DepthPlanes& depth,
                  std::vector<ClipTriangle>& out, Stats& stats) {
    const std::size_t before = out.size();
    if (!clipForSetup(triangle, viewport, depth, out)) {
        ++stats.trianglesCulled;
        return;
    }
    auto same = [](const ClipTriangle& a, const ClipTriangle& b) {
        for (int i = 0; i < 3; ++i)
            if (a.corners[i].position != b.corners[i].position)
                return false;
        return true;
    };
    if (out.size() != before + 1 || !same(out.back(), triangle))
        ++stats.trianglesClipped;
}

} // namespace illum
