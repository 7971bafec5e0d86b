#include "render_memory.h"

#include "render_passes.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/parallel.h"
#include "hsr/depth_sort.h"
#include "hsr/render_shading.h"
#include "raster/assemble.h"
#include "raster/rasterize.h"
#include "raster/tile_renderer.h"
#include "ray/bvh.h"
#include "shade/bump.h"
#include "shadow/shadow_maps.h"

namespace illum {

namespace {

// Per-triangle and per-vertex costs of each stage, from the types it stores (see each term).
// Where a stage keeps a private type (the scan-line's edge table, the BVH's nodes, the
// painter's sorter), the figure was measured with tests/heap_counter and rounded up.
constexpr std::uint64_t kChunkTriangles = 8192; // raster/assemble.cpp's chunk
// Per tile per chunk, where its list starts in the chunk's array (raster/tile_lists.h): 4 bytes,
// counted at the 40 of the std::vector and heap block each tile once had, so that the limit still
// refuses what it refused. (A chunk's tile boxes, 8 bytes a triangle while it is assembled, fall
// within the second screen triangle rasterBytes counts for each.)
constexpr std::uint64_t kTileListBytes = 24 + 16;
// A bin entry is a 16-bit index in its chunk's array; counted at the 4 bytes it took while the
// lists grew by doubling.
constexpr std::uint64_t kBinEntryBytes = 2 * 2;
constexpr std::uint64_t kScanlineBytesPerTriangle = 1024; // measured about 800
constexpr std::uint64_t kBaseBytes = 1 << 20; // sample patterns, counters, thread stacks' heap

struct Counts {
    std::uint64_t vertices = 0, triangles = 0;
};

Counts countsOf(const Scene& scene) {
    Counts c;
    for (const Mesh& mesh : scene.meshes) {
        c.vertices += mesh.positions.size();
        c.triangles += mesh.triangles.size();
    }
    return c;
}

std::uint64_t tilesOf(std::uint64_t width, std::uint64_t height) {
    return ((width + kTileSize - 1) / kTileSize) * ((height + kTileSize - 1) / kTileSize);
}

// A screen box's tiles, the box taken one pixel wider on each side than setup's snapped one
// (it is taken from float corners), so never fewer than raster/assemble bins it into.
struct ScreenBox {
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;

    void add(const Point4& p, Viewport viewport) { // w > 0: clipped to the near plane
        const double x = (double(p.x) / p.w * 0.5 + 0.5) * viewport.width;
        const double y = (0.5 - double(p.y) / p.w * 0.5) * viewport.height;
        minX = std::min(minX, x), maxX = std::max(maxX, x);
        minY = std::min(minY, y), maxY = std::max(maxY, y);
    }
    void add(const ScreenBox& b) {
        minX = std::min(minX, b.minX), maxX = std::max(maxX, b.maxX);
        minY = std::min(minY, b.minY), maxY = std::max(maxY, b.maxY);
    }
    std::uint64_t tiles(Viewport viewport) const {
        const int columns = int(tilesOf(std::uint64_t(viewport.width), 1));
        const int rows = int(tilesOf(1, std::uint64_t(viewport.height)));
        auto tile = [](double pixel, int count) {
            return std::clamp(int(std::floor(pixel / kTileSize)), 0, count - 1);
        };
        if (maxX < -1 || maxY < -1 || minX > viewport.width + 1 || minY > viewport.height + 1)
            return 0;
        return std::uint64_t(tile(maxX + 1, columns) - tile(minX - 1, columns) + 1) *
               std::uint64_t(tile(maxY + 1, rows) - tile(minY - 1, rows) + 1);
    }
};

// The tiles raster/assemble bins a triangle into: every tile its screen box touches, for each
// piece clipping makes of it.
std::uint64_t tilesTouched(const ClipTriangle& triangle, Viewport viewport,
                           const DepthPlanes& depth, std::vector<ClipTriangle>& pieces) {
    pieces.clear();
    if (!clipForSetup(triangle, viewport, depth, pieces))
        return 0;
    std::uint64_t tiles = 0;
    for (const ClipTriangle& piece : pieces) {
        ScreenBox box;
        for (const ClipVertex& v : piece.corners)
            box.add(v.position, viewport);
        tiles += box.tiles(viewport);
    }
    return tiles;
}

// An upper bound on binEntries() for one mesh, from its box alone, or nullopt where the box does
// not lie inside the near and far planes and the guard band (by a margin). Each vertex's clip
// position c~ = M p, computed in float, is within s_i = 1e-5 sum_j |M_ij| max|p_j| of the exact
// M p (float's rounding of a 4-term sum is below 4 x 2^-24 of that), which lies in the hull of
// the box corners' exact clip positions. So where every corner is inside by s, every vertex's
// clip code is inside (no triangle is clipped), and its x~ / w~ is within (s_x + guard s_w) /
// (w - s_w) of the corners' range of x / w (perspective maps a hull onto the hull of the
// corners' projections): each triangle's tiles are at most those of that widened range.
std::optional<std::uint64_t> boundedBinEntries(const Mesh& mesh, const Matrix4& clipFromWorld,
                                               Viewport viewport, const DepthPlanes& depth) {
    Bounds box;
    for (const Point3& p : mesh.positions)
        box.grow(p);
    if (box.empty())
        return 0;
    const glm::dmat4 m(clipFromWorld);
    const glm::dvec4 largest(glm::max(glm::abs(glm::dvec3(box.lo)), glm::abs(glm::dvec3(box.hi))),
                             1);
    glm::dvec4 slack;
    for (int i = 0; i < 4; ++i)
        slack[i] = 1e-5 * (std::abs(m[0][i]) * largest.x + std::abs(m[1][i]) * largest.y +
                           std::abs(m[2][i]) * largest.z + std::abs(m[3][i]) * largest.w);
    // fl(guard w~ + x~) rounds guard w~ down by at most a relative 2^-24.
    const double guard = guardBand(viewport) * (1 - 1e-6);
    double lowX = 1e300, highX = -1e300, lowY = 1e300, highY = -1e300, nearestW = 1e300;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::dvec3 p(corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                           corner & 4 ? box.hi.z : box.lo.z);
        const glm::dvec4 c = m * glm::dvec4(p, 1);
        const double w = c.w - slack.w; // the least w~ of a vertex near this corner
        const bool inDepth = depth.onW ? w >= depth.near && c.w + slack.w <= depth.far
                                       : std::abs(c.z) + slack.z <= w;
        if (!inDepth || w <= 0 || std::abs(c.x) + slack.x > guard * w ||
            std::abs(c.y) + slack.y > guard * w)
            return std::nullopt;
        lowX = std::min(lowX, c.x / c.w), highX = std::max(highX, c.x / c.w);
        lowY = std::min(lowY, c.y / c.w), highY = std::max(highY, c.y / c.w);
        nearestW = std::min(nearestW, w);
    }
    // NDC to pixels as ScreenBox::add, one pixel wider for its rounding in double.
    const double widenX = (slack.x + guard * slack.w) / nearestW * 0.5 * viewport.width + 1;
    const double widenY = (slack.y + guard * slack.w) / nearestW * 0.5 * viewport.height + 1;
    ScreenBox bound;
    bound.minX = (lowX * 0.5 + 0.5) * viewport.width - widenX;
    bound.maxX = (highX * 0.5 + 0.5) * viewport.width + widenX;
    bound.minY = (0.5 - highY * 0.5) * viewport.height - widenY;
    bound.maxY = (0.5 - lowY * 0.5) * viewport.height + widenY;
    return mesh.triangles.size() * bound.tiles(viewport);
}

// The bin entries of a view (the camera's, a shadow map's): each triangle projected as assembly
// will, without setting it up or keeping anything. Each vertex is projected once; a triangle
// that needs clipping is clipped as assembly would. Vertices and triangles are taken in chunks
// over `threads` threads, each chunk counting its own; their sum does not depend on the count.
// Bounded: a mesh whose box boundedBinEntries() bounds counts that bound instead.
std::uint64_t binEntries(const Scene& scene, const Matrix4& clipFromWorld, Viewport viewport,
                         const DepthPlanes& depth, int threads, BinEntries counting) {
    constexpr std::size_t kChunk = 16384;
    auto chunksOf = [](std::size_t n) { return int((n + kChunk - 1) / kChunk); };
    const float guard = guardBand(viewport);
    std::vector<Point4> clip;
    std::vector<unsigned> codes;
    std::vector<ScreenBox> boxes;
    std::vector<std::uint64_t> entries; // per chunk of triangles
    std::uint64_t total = 0;
    if (counting == BinEntries::None)
        return total;
    for (const Mesh& mesh : scene.meshes) {
        if (counting == BinEntries::Bounded)
            if (const auto bound = boundedBinEntries(mesh, clipFromWorld, viewport, depth)) {
                total += *bound;
                continue;
            }
        const std::size_t n = mesh.positions.size();
        clip.resize(n), codes.resize(n), boxes.assign(n, ScreenBox{});
        parallelFor(chunksOf(n), threads, [&, viewport, guard](int c) {
            // A copy: the stores below are floats too, so the reference's would be reloaded.
            const Matrix4 clipFromMesh = clipFromWorld;
            const std::size_t end = std::min(n, (c + 1) * kChunk);
            for (std::size_t v = c * kChunk; v < end; ++v) {
                clip[v] = clipFromMesh * Point4(mesh.positions[v], 1);
                codes[v] = clipCode(clip[v], guard, depth);
                if (!needsClipping(codes[v], codes[v], codes[v]))
                    boxes[v].add(clip[v], viewport);
            }
        });
        const std::size_t count = mesh.triangles.size();
        entries.assign(std::size_t(chunksOf(count)), 0);
        parallelFor(chunksOf(count), threads, [&, viewport](int c) {
            std::vector<ClipTriangle> pieces;
            std::uint64_t sum = 0;
            const std::size_t end = std::min(count, (c + 1) * kChunk);
            for (std::size_t f = c * kChunk; f < end; ++f) {
                const auto& t = mesh.triangles[f];
                const unsigned a = codes[t[0]], b = codes[t[1]], d = codes[t[2]];
                if (outsideView(a, b, d))
                    continue;
                if (!needsClipping(a, b, d)) {
                    ScreenBox box = boxes[t[0]];
                    box.add(boxes[t[1]]);
                    box.add(boxes[t[2]]);
                    sum += box.tiles(viewport);
                    continue;
                }
                ClipTriangle triangle{};
                for (int i = 0; i < 3; ++i)
                    triangle.corners[i].position = clip[t[i]];
                sum += tilesTouched(triangle, viewport, depth, pieces);
            }
            entries[c] = sum;
        });
        for (std::uint64_t e : entries)
            total += e;
    }
    return total;
}

std::uint64_t cameraBinEntries(const Scene& scene, const RenderOptions& options,
                               BinEntries counting) {
    return binEntries(scene, clipFromWorld(scene, options), {options.width, options.height},
                      cameraPlanes(scene), threadCount(options), counting);
}

// raster/vertex + raster/assemble + raster/tile_renderer: clip-space vertices and, per vertex,
// assembly's clip code and projection (its MeshVertices), screen triangles (clipping can cut one
// into several), their bin entries, per chunk a list per tile, and per thread a tile's
// visibility buffer and its samples' colours.
std::uint64_t rasterBytes(const Counts& c, std::uint64_t binEntries, std::uint64_t width,
                          std::uint64_t height, std::uint64_t samples, std::uint64_t threads) {
    const std::uint64_t chunks = (c.triangles + kChunkTriangles - 1) / kChunkTriangles;
    return c.vertices * (sizeof(Point4) + sizeof(unsigned) + sizeof(ScreenVertex)) +
           c.triangles * kScreenBytesPerTriangle + binEntries * kBinEntryBytes +
           chunks * tilesOf(width, height) * kTileListBytes +
           threads * kTileSize * kTileSize * samples * (sizeof(VisibilitySample) + sizeof(Colour));
}

// shadow/shadow_maps: every light's maps stay for the whole render; one map at a time is drawn
// with the rasteriser, at one sample per texel, from the views the maps will be drawn from
// (each triangle binned as that pass will bin it: a floor under a point light covers a face).
std::uint64_t shadowMapBytes(const Scene& scene, const RenderOptions& options, const Counts& c,
                             std::uint64_t threads, BinEntries counting) {
    const Bounds bounds = scene.bounds();
    const float aspect = float(options.width) / float(options.height);
    std::uint64_t maps = 0, largestPass = 0;
    for (const Light& light : scene.lights) {
        for (const ShadowView& view : shadowViews(scene, light, bounds, aspect)) {
            const std::uint64_t side = std::uint64_t(view.resolution);
            maps += side * side * sizeof(float);
            if (light.type == LightType::Area) // percentage-closer soft shadows' pyramid
                maps += SoftShadowMap::pyramidBytes(view.resolution);
            const Viewport viewport{view.resolution, view.resolution};
            largestPass =
                std::max(largestPass, rasterBytes(c,
                                                  binEntries(scene, view.clipFromWorld(), viewport,
                                                             view.depth, int(threads), counting),
                                                  side, side, 1, threads));
        }
    }
    return maps + largestPass;
}

} // namespace

std::uint64_t estimateRenderBytes(const Scene& scene, const RenderOptions& options, bool streamed,
                                  BinEntries counting) {
    const Counts c = countsOf(scene);
    const std::uint64_t width = std::uint64_t(options.width),
                        height = std::uint64_t(options.height);
    const std::uint64_t samples = std::uint64_t(std::max(1, options.samples));
    const std::uint64_t threads = std::uint64_t(threadCount(options));
    const std::uint64_t image = streamed ? 0 : width * height * sizeof(Colour);

    // shade/surface_shader: a colour per vertex (Gouraud) or per triangle (flat), at most both.
    std::uint64_t bytes = kBaseBytes + (c.vertices + c.triangles) * sizeof(Colour);
    for (const Mesh& mesh : scene.meshes) // a bumpy material's frames (shade/bump.h)
        if (scene.materials[std::size_t(mesh.material)].maps.bumpy())
            bytes += mesh.positions.size() * sizeof(SurfaceDerivatives);
    if (options.shadows == Shadows::Map)
        bytes += shadowMapBytes(scene, options, c, threads, counting);
    if (tracesSecondaryRays(scene, options) && options.hsr != Hsr::Raycast) // it shares its own
        bytes += c.triangles * kBvhBytesPerTriangle;

    if (!options.passes.empty() || options.allPasses) {
        // render_passes: per pass a sum, an image and its picture, and the beauty's picture;
        // per pixel a hit count and an object.
        const std::uint64_t pixels = width * height;
        bytes += (3 * expandPasses(scene, options).size() + 1) * pixels * sizeof(Colour) +
                 pixels * 2 * sizeof(int);
    }
    switch (options.hsr) {
    case Hsr::ZBuffer:
        bytes += image + rasterBytes(c, cameraBinEntries(scene, options, counting), width, height,
                                     samples, threads);
        break;
    case Hsr::Painter:
    case Hsr::PainterNaive:
        // hsr/painter: the depth sort (what splits add is counted as it grows, against what the
        // limit leaves), then the same back end as the z-buffer, with a chunk more for the
        // triangles the sort leaves to the depth test.
        bytes += image + depthSortBytes(c.triangles) + tilesOf(width, height) * kTileListBytes +
                 rasterBytes(c, cameraBinEntries(scene, options, counting), width, height, samples,
                             threads);
        break;
    case Hsr::Scanline:
        // hsr/scanline: clip-space vertices, the edge table, and rows one sample high; the
        // image only where it is collected rather than streamed.
        bytes += image + c.vertices * sizeof(Point4) + c.triangles * kScanlineBytesPerTriangle +
                 width * samples * 64;
        break;
    case Hsr::Raycast: bytes += image + c.triangles * kBvhBytesPerTriangle; break;
    }
    if (options.gi == Gi::Path) // gi/path_tracer: each pixel's sum of samples, in double
        bytes += width * height * 3 * sizeof(double);
    return bytes;
}

} // namespace illum
