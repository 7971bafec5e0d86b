#include "gi/hemicube.h"

#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/frame.h"
#include "core/parallel.h"
#include "raster/assemble.h"
#include "raster/rasterize.h"
#include "raster/sample_pattern.h"
#include "raster/vertex.h"

namespace illum {

namespace {

constexpr int kTile = 64;

// A pixel of an item buffer that sees no surface: the sky.
constexpr std::uint32_t kSky = kNoPatch - 1;

// What one view of the patches shows: per pixel, row-major, the patch whose front is nearest
// (kNoPatch: a back face; kSky: nothing).
struct ItemBuffer {
    Viewport viewport;
    std::vector<std::uint32_t> patch;
};

// The z-buffer's item buffer of the patches through clipFromWorld: the rasteriser's own stages,
// one sample per pixel at its centre, each tile on its own thread.
ItemBuffer drawPatches(const Patches& patches, const CutOuts* cutOuts, const Matrix4& clipFromWorld,
                       const DepthPlanes& planes, Viewport viewport, int threads) {
    ItemBuffer out{viewport,
                   std::vector<std::uint32_t>(std::size_t(viewport.width) * viewport.height, kSky)};
    const TileGrid grid(viewport, kTile);
    Stats ignored;
    const auto clip = transformVertices(patches.scene, clipFromWorld, threads);
    const BinnedTriangles binned =
        assembleTriangles(patches.scene, clip, viewport, planes, grid, threads, ignored);
    const std::vector<SampleOffset> centre = samplePattern(1);
    parallelFor(grid.count(), threads, [&](int index) {
        TileBuffer tile = TileBuffer::of(grid, index, viewport, 1);
        RasterCounters counters;
        rasterizeTile(binned, index, centre, tile, counters, cutOuts);
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x) {
                const VisibilitySample& s = tile.samples[tile.index(x, y, 0)];
                if (s.triangle == kNoTriangle)
                    continue;
                const ScreenTriangle& t = binned[s.triangle];
                const std::size_t pixel = std::size_t(y) * viewport.width + x;
                out.patch[pixel] = t.frontFacing ? patches.of(t.mesh, t.triangle) : kNoPatch;
            }
    });
    return out;
}

// A view from `origin` along `axis` with `up`, in double as the shadow maps' is: at the
// coordinates a scene may have a float's origin + axis rounds back to the origin.
Matrix4 lookAlong(Point3 origin, Vector3 axis, Vector3 up) {
    const glm::dvec3 from(origin);
    return Matrix4(glm::lookAt(from, from + glm::dvec3(axis), glm::dvec3(up)));
}

// The scene's size, for the views' near and far planes.
float diagonal(const Patches& patches) {
    const Bounds b = patches.scene.bounds();
    return b.empty() ? 1.0f : std::max(glm::length(b.hi - b.lo), 1e-6f);
}

// A far plane for views from `eye` that holds every patch: past the farthest corner of the
// scene's bounds (the eye may be outside them: an area light's point, far off), and never
// nearer than 2 `size`.
float farPlane(const Patches& patches, Point3 eye, float size) {
    const Bounds b = patches.scene.bounds();
    float farthest = 0;
    if (!b.empty())
        for (int corner = 0; corner < 8; ++corner) {
            const Point3 c((corner & 1) ? b.hi.x : b.lo.x, (corner & 2) ? b.hi.y : b.lo.y,
                           (corner & 4) ? b.hi.z : b.lo.z);
            farthest = std::max(farthest, glm::length(c - eye));
        }
    return std::max(2 * size, 1.01f * farthest);
}

} // namespace

Hemicube::Hemicube(int side) : m_side(side) {
    ILLUM_CHECK(side >= 2 && side % 2 == 0);
    const int half = side / 2;
    const float pixel = 2.0f / float(side), dA = pixel * pixel;
    m_top.resize(std::size_t(side) * side);
    m_wall.resize(std::size_t(side) * half);
    double sum = 0;
    for (int py = 0; py < side; ++py)
        for (int px = 0; px < side; ++px) {
            const float x = -1 + (float(px) + 0.5f) * pixel, y = -1 + (float(py) + 0.5f) * pixel;
            const float r = x * x + y * y + 1;
            sum += m_top[std::size_t(py) * side + px] = dA / (glm::pi<float>() * r * r);
        }
    for (int py = 0; py < half; ++py)
        for (int px = 0; px < side; ++px) {
            // Row 0 is the wall's top, z near 1; the last row meets the horizon.
            const float x = -1 + (float(px) + 0.5f) * pixel, z = 1 - (float(py) + 0.5f) * pixel;
            const float r = x * x + z * z + 1;
            const float f = z * dA / (glm::pi<float>() * r * r);
            m_wall[std::size_t(py) * side + px] = f;
            sum += 4.0 * f;
        }
    for (float& f : m_top)
        f = float(f / sum);
    for (float& f : m_wall)
        f = float(f / sum);
}

float Hemicube::formFactors(const Patches& patches, const CutOuts* cutOuts, Point3 origin,
                            Normal3 normal, std::uint32_t self, float* row) const {
    Vector3 t, b;
    orthonormalFrame(normal, t, b);
    // Lifted off the surface a little, so that the patch's coplanar neighbours lie below the
    // horizon instead of on it.
    const float size = diagonal(patches);
    const float near = 1e-5f * size;
    const Point3 eye = origin + near * normal;
    const float far = farPlane(patches, eye, size);
    const DepthPlanes planes = DepthPlanes::perspective(near, far);
    float sky = 0;
    auto add = [&](const ItemBuffer& seen, const std::vector<float>& factors) {
        for (std::size_t i = 0; i < seen.patch.size(); ++i) {
            const std::uint32_t j = seen.patch[i];
            if (j == kSky)
                sky += factors[i];
            else if (j != kNoPatch && j != self)
                row[j] += factors[i];
        }
    };
    const Matrix4 top = glm::frustum(-near, near, -near, near, near, far);
    add(drawPatches(patches, cutOuts, top * lookAlong(eye, normal, t), planes, {m_side, m_side}, 1),
        m_top);
    const Matrix4 wall = glm::frustum(-near, near, 0.0f, near, near, far);
    for (const Vector3 axis : {t, -t, b, -b})
        add(drawPatches(patches, cutOuts, wall * lookAlong(eye, axis, normal), planes,
                        {m_side, m_side / 2}, 1),
            m_wall);
    return sky;
}

} // namespace illum
