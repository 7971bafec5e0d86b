#include "raster/assemble.h"

#include <algorithm>

#include "core/error.h"
#include "core/parallel.h"
#include "raster/clip.h"

namespace illum {

namespace {

// Clipping makes at most 7 triangles of one, so a chunk's triangles fit 16-bit indices.
constexpr std::size_t kChunk = 8192;
static_assert(kChunk * (kMaxClippedVertices - 2) <= 0x10000);

// A chunk while it is assembled: its triangles so far, and each one's box of tiles, from which
// its tile lists are made once all are set up.
struct Chunk {
    BinnedTriangles::Chunk& binned;
    std::vector<TileBox> boxes;
};

// Sets up a triangle in the chunk's next slot and, unless setup drops it, keeps it there (`bary`,
// its corners' barycentrics, where it may be a piece or its depth key not 1/w: attachPiece) and
// notes the tiles its pixel box touches.
bool setUpInChunk(Chunk& chunk, const ScreenVertex (&corners)[3], const glm::vec3 (*bary)[3],
                  Viewport viewport, std::int32_t mesh, std::uint32_t triangle, SampleBox samples,
                  const TileGrid& grid) {
    ScreenTriangle& t = chunk.binned.triangles.next();
    if (!setupTriangle(t, corners, viewport, mesh, triangle, samples))
        return false;
    if (bary)
        attachPiece(t, corners, *bary, chunk.binned.triangles.pieces());
    chunk.binned.triangles.keep();
    chunk.boxes.push_back({std::uint16_t(grid.tileOf(t.minX)), std::uint16_t(grid.tileOf(t.minY)),
                           std::uint16_t(grid.tileOf(t.maxX)), std::uint16_t(grid.tileOf(t.maxY))});
    return true;
}

// The viewport, which a screen triangle's 16-bit pixel box must cover.
Viewport checked(Viewport viewport) {
    ILLUM_CHECK(viewport.width <= 0x10000 && viewport.height <= 0x10000);
    return viewport;
}

// What every triangle of one assembly is set up and binned against.
struct Assembly {
    Viewport viewport;
    DepthPlanes depth;
    const TileGrid& grid;
    SampleBox samples;
    float guard = guardBand(viewport);
    DepthKey key = depth.onW ? DepthKey::InverseW : DepthKey::NdcZ;

    // Culls, clips, sets up and bins a clip-space triangle.
    void clipSetUpAndBin(Chunk& chunk, const ClipTriangle& t) const {
        const auto& v = t.corners;
        if (outcode(v[0].position, depth) & outcode(v[1].position, depth) &
            outcode(v[2].position, depth)) {
            ++chunk.binned.culled;
            return;
        }
        bool drawn = false;
        auto emit = [&](const ClipVertex& a, const ClipVertex& b, const ClipVertex& c) {
            const ScreenVertex corners[3] = {projectVertex(a.position, viewport, key),
                                             projectVertex(b.position, viewport, key),
                                             projectVertex(c.position, viewport, key)};
            const glm::vec3 bary[3] = {a.bary, b.bary, c.bary};
            drawn |=
                setUpInChunk(chunk, corners, &bary, viewport, t.mesh, t.triangle, samples, grid);
        };
        if (!needsClipping(v[0].position, v[1].position, v[2].position, guard, depth)) {
            emit(v[0], v[1], v[2]);
        } else {
            ++chunk.binned.clipped;
            ClippedPolygon polygon;
            int n = clipTriangle(v, guard, depth, polygon);
            for (int k = 1; k + 1 < n; ++k)
                emit(polygon[0], polygon[k], polygon[k + 1]);
        }
        chunk.binned.culled += !drawn;
    }

    // Sets up and bins a whole triangle that needs no clipping, its corners projected already
    // (with the depth key 1/w it needs no piece).
    void setUpAndBin(Chunk& chunk, const ScreenVertex (&corners)[3], std::int32_t mesh,
                     std::uint32_t triangle) const {
        static const glm::vec3 kCorners[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        const glm::vec3(*bary)[3] = key == DepthKey::InverseW ? nullptr : &kCorners;
        if (!setUpInChunk(chunk, corners, bary, viewport, mesh, triangle, samples, grid))
            ++chunk.binned.culled;
    }
};

// Assembles `count` triangles in chunks of kChunk, draw(chunk, first, end) drawing the
// [first, end)-th in draw order. Their screen triangles go to `pool`'s slots, one for each; chunk
// c's tile lists into the memory of kept[c], where there is one (kept is then emptied).
template <class Draw>
BinnedTriangles assemble(std::size_t count, Draw draw, const TileGrid& grid, int threads,
                         Stats& stats, const std::shared_ptr<TrianglePool>& pool,
                         std::vector<TileLists>& kept) {
    BinnedTriangles out;
    out.chunks.resize((count + kChunk - 1) / kChunk);
    parallelFor(int(out.chunks.size()), threads, [&](int c) {
        Chunk chunk{out.chunks[c], {}};
        const std::size_t first = std::size_t(c) * kChunk, end = std::min(count, first + kChunk);
        chunk.binned.triangles = ChunkTriangles(pool, pool->slots + first, end - first);
        chunk.boxes.reserve(end - first);
        draw(chunk, first, end);
        if (std::size_t(c) < kept.size())
            chunk.binned.tiles = std::move(kept[std::size_t(c)]);
        chunk.binned.tiles.rebuild(chunk.boxes, grid.count(), grid.columns);
    });
    kept.clear();
    for (const BinnedTriangles::Chunk& chunk : out.chunks) {
        stats.trianglesClipped += chunk.clipped;
        stats.trianglesCulled += chunk.culled;
        stats.trianglesRasterized += std::int64_t(chunk.triangles.size());
    }
    stats.trianglesIn += std::int64_t(count);
    return out;
}

// Each mesh's vertices as assembly reads them, into `out`.
void projectVertices(const std::vector<std::vector<Point4>>& clip, const Assembly& assembly,
                     int threads, std::vector<MeshVertices>& out) {
    constexpr std::size_t kVertexChunk = 16384;
    out.resize(clip.size());
    for (std::size_t m = 0; m < clip.size(); ++m) {
        const std::vector<Point4>& positions = clip[m];
        MeshVertices& mesh = out[m];
        FrameStorage::resize(mesh.codes, positions.size());
        FrameStorage::resize(mesh.screen, positions.size());
        const int chunks = int((positions.size() + kVertexChunk - 1) / kVertexChunk);
        parallelFor(chunks, threads, [&](int c) {
            const std::size_t end = std::min(positions.size(), (c + 1) * kVertexChunk);
            for (std::size_t v = c * kVertexChunk; v < end; ++v) {
                const unsigned code = clipCode(positions[v], assembly.guard, assembly.depth);
                mesh.codes[v] = code;
                if (!needsClipping(code, code, code))
                    mesh.screen[v] = projectVertex(positions[v], assembly.viewport, assembly.key);
            }
        });
    }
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

float guardBand(Viewport viewport) {
    return float((1 << 21) / std::max(viewport.width, viewport.height));
}

BinnedTriangles assembleTriangles(const Scene& scene, const std::vector<std::vector<Point4>>& clip,
                                  Viewport viewport, const DepthPlanes& depth, const TileGrid& grid,
                                  int threads, Stats& stats, SampleBox samples) {
    FrameStorage storage;
    return assembleTriangles(scene, clip, viewport, depth, grid, threads, stats, samples, storage);
}

BinnedTriangles assembleTriangles(const Scene& scene, const std::vector<std::vector<Point4>>& clip,
                                  Viewport viewport, const DepthPlanes& depth, const TileGrid& grid,
                                  int threads, Stats& stats, SampleBox samples,
                                  FrameStorage& storage) {
    std::vector<std::size_t> firstOfMesh; // global index of each mesh's first triangle
    std::size_t count = 0;
    for (const Mesh& mesh : scene.meshes) {
        firstOfMesh.push_back(count);
        count += mesh.triangles.size();
    }
    const Assembly assembly{checked(viewport), depth, grid, samples};
    projectVertices(clip, assembly, threads, storage.vertices);
    const std::vector<MeshVertices>& vertices = storage.vertices;
    // Mesh by mesh, what each needs looked up once rather than once a triangle.
    auto draw = [&](Chunk& chunk, std::size_t first, std::size_t end) {
        // The last mesh starting at or before first; an empty mesh shares its successor's start.
        int m = int(std::upper_bound(firstOfMesh.begin(), firstOfMesh.end(), first) -
                    firstOfMesh.begin()) -
                1;
        for (; first < end; ++m) {
            const auto& triangles = scene.meshes[m].triangles;
            const std::size_t meshEnd = std::min(end, firstOfMesh[m] + triangles.size());
            const unsigned* codes = vertices[m].codes.data();
            const ScreenVertex* projected = vertices[m].screen.data();
            for (auto triangle = std::uint32_t(first - firstOfMesh[m]); first < meshEnd;
                 ++first, ++triangle) {
                const auto& corners = triangles[triangle];
                const unsigned a = codes[corners[0]], b = codes[corners[1]], c = codes[corners[2]];
                if (outsideView(a, b, c)) {
                    ++chunk.binned.culled;
                } else if (!needsClipping(a, b, c)) {
                    const ScreenVertex screen[3] = {projected[corners[0]], projected[corners[1]],
                                                    projected[corners[2]]};
                    assembly.setUpAndBin(chunk, screen, m, triangle);
                } else {
                    assembly.clipSetUpAndBin(chunk, sceneTriangle(scene, clip, m, triangle));
                }
            }
        }
    };
    return assemble(count, draw, grid, threads, stats, storage.trianglePool(count),
                    storage.tileLists);
}

void keepTileLists(BinnedTriangles&& binned, FrameStorage& storage) {
    storage.tileLists.resize(binned.chunks.size());
    for (std::size_t c = 0; c < binned.chunks.size(); ++c)
        storage.tileLists[c] = std::move(binned.chunks[c].tiles);
}

BinnedTriangles assembleTriangles(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                                  const DepthPlanes& depth, const TileGrid& grid, int threads,
                                  Stats& stats, SampleBox samples) {
    const Assembly assembly{checked(viewport), depth, grid, samples};
    std::vector<TileLists> none;
    return assemble(
        triangles.size(),
        [&](Chunk& chunk, std::size_t first, std::size_t end) {
            for (std::size_t i = first; i < end; ++i)
                assembly.clipSetUpAndBin(chunk, triangles[i]);
        },
        grid, threads, stats, std::make_shared<TrianglePool>(triangles.size()), none);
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
