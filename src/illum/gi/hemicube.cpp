#include "gi/hemicube.h"

#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/frame.h"
#include "core/parallel.h"
#include "raster/assemble.h"
#include "raster/rasterize.h"
#include "raster/sample_pattern.h"
#include "raster/vertex.h"
#include "shade/lighting.h"

namespace illum {

namespace {

constexpr int kTile = 64;

// What one view of the patches shows: per pixel, row-major, the patch whose front is nearest
// (kNoPatch: nothing, or a back face) and its depth key (1/w; NDC z for an orthographic view).
// Where asked for, per patch, `scale`: its front's exact area on the view / the pixels it covers
// unoccluded (exactOverCovered).
struct ItemBuffer {
    Viewport viewport;
    std::vector<std::uint32_t> patch;
    std::vector<float> depth;
    std::vector<float> scale;
};

// The area in pixels of t's part inside the viewport: t clipped to each of the viewport's sides
// in turn (Sutherland & Hodgman 1974), then the shoelace formula.
double areaInside(const ScreenTriangle& t, Viewport viewport) {
    std::vector<glm::dvec2> polygon;
    for (int i = 0; i < 3; ++i)
        polygon.emplace_back(double(t.x[i]) / kSubpixel, double(t.y[i]) / kSubpixel);
    const auto keep = [&polygon](int axis, double bound, double side) {
        std::vector<glm::dvec2> kept;
        for (std::size_t i = 0; i < polygon.size(); ++i) {
            const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
            const double da = side * (a[axis] - bound), db = side * (b[axis] - bound);
            if (da >= 0)
                kept.push_back(a);
            if ((da >= 0) != (db >= 0))
                kept.push_back(a + (b - a) * (da / (da - db)));
        }
        polygon = std::move(kept);
    };
    keep(0, 0, 1), keep(0, viewport.width, -1), keep(1, 0, 1), keep(1, viewport.height, -1);
    double twice = 0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::dvec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        twice += a.x * b.y - a.y * b.x;
    }
    return std::abs(twice) / 2;
}

// The pixel centres t covers, by the rasteriser's own rule (every edge function at least its
// bias), whatever else is drawn there.
std::int64_t pixelsCovered(const ScreenTriangle& t, SampleOffset centre) {
    std::int64_t covered = 0;
    std::int64_t e[3];
    for (int y = t.minY; y <= t.maxY; ++y)
        for (int x = t.minX; x <= t.maxX; ++x) {
            edgesAt(t, x, y, centre, e);
            covered += e[0] >= t.bias[0] && e[1] >= t.bias[1] && e[2] >= t.bias[2];
        }
    return covered;
}

// Per patch, its front's exact area on the view over the pixel centres its triangles cover. A
// patch's count of pixels is off by up to its outline's length in pixels, which aliases into a
// moire where patches and pixels do not line up; its visible pixels times this are its visible
// area, exactly its area where nothing hides it. 1 where it covers no pixel centre.
std::vector<float> exactOverCovered(const Patches& patches, const BinnedTriangles& binned,
                                    Viewport viewport, SampleOffset centre, int threads) {
    std::vector<std::vector<std::int64_t>> covered(binned.chunks.size());
    parallelFor(int(binned.chunks.size()), threads, [&](int c) {
        const ChunkTriangles& triangles = binned.chunks[std::size_t(c)].triangles;
        covered[std::size_t(c)].resize(triangles.size());
        for (std::size_t i = 0; i < triangles.size(); ++i)
            if (triangles[i].frontFacing)
                covered[std::size_t(c)][i] = pixelsCovered(triangles[i], centre);
    });
    std::vector<double> area(patches.count(), 0.0);
    std::vector<std::int64_t> pixels(patches.count(), 0);
    for (std::size_t c = 0; c < binned.chunks.size(); ++c) {
        const ChunkTriangles& triangles = binned.chunks[c].triangles;
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            const ScreenTriangle& t = triangles[i];
            if (!t.frontFacing)
                continue;
            const std::uint32_t j = patches.of(t.mesh, t.triangle);
            area[j] += areaInside(t, viewport);
            pixels[j] += covered[c][i];
        }
    }
    std::vector<float> out(patches.count(), 1.0f);
    for (std::size_t j = 0; j < out.size(); ++j)
        if (pixels[j] > 0)
            out[j] = float(area[j] / double(pixels[j]));
    return out;
}

// The z-buffer's item buffer of the patches through clipFromWorld: the rasteriser's own stages,
// one sample per pixel at its centre, each tile on its own thread; with each patch's `scale`
// where `measured`.
ItemBuffer drawPatches(const Patches& patches, const CutOuts* cutOuts, const Matrix4& clipFromWorld,
                       const DepthPlanes& planes, Viewport viewport, int threads,
                       bool measured = false) {
    ItemBuffer out{
        viewport,
        std::vector<std::uint32_t>(std::size_t(viewport.width) * viewport.height, kNoPatch),
        std::vector<float>(std::size_t(viewport.width) * viewport.height, 0.0f),
        {}};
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
                if (!t.frontFacing)
                    continue;
                const std::size_t pixel = std::size_t(y) * viewport.width + x;
                out.patch[pixel] = patches.of(t.mesh, t.triangle);
                out.depth[pixel] = s.depth;
            }
    });
    if (measured)
        out.scale = exactOverCovered(patches, binned, viewport, centre[0], threads);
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

void Hemicube::formFactors(const Patches& patches, const CutOuts* cutOuts, Point3 origin,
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
    auto add = [&](const ItemBuffer& seen, const std::vector<float>& factors) {
        for (std::size_t i = 0; i < seen.patch.size(); ++i) {
            const std::uint32_t j = seen.patch[i];
            if (j != kNoPatch && j != self)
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
}

void lightPower(const Patches& patches, const CutOuts* cutOuts, const Light& light, int side,
                int threads, std::vector<Colour>& power) {
    const float size = diagonal(patches);
    const float pixel = 2.0f / float(side);
    if (light.type == LightType::Point || light.type == LightType::Spot) {
        const float near = 1e-5f * size;
        const float far = farPlane(patches, light.position, size);
        const Matrix4 face = glm::frustum(-near, near, -near, near, near, far);
        const Vector3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                 {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        for (const Vector3 axis : axes) {
            const Vector3 up = std::abs(axis.y) > 0.5f ? Vector3(0, 0, 1) : Vector3(0, 1, 0);
            const Vector3 right = glm::normalize(glm::cross(axis, up));
            const Vector3 trueUp = glm::cross(right, axis);
            const ItemBuffer seen =
                drawPatches(patches, cutOuts, face * lookAlong(light.position, axis, up),
                            DepthPlanes::perspective(near, far), {side, side}, threads, true);
            for (int py = 0; py < side; ++py)
                for (int px = 0; px < side; ++px) {
                    const std::size_t i = std::size_t(py) * side + px;
                    const std::uint32_t j = seen.patch[i];
                    if (j == kNoPatch)
                        continue;
                    const float x = -1 + (float(px) + 0.5f) * pixel;
                    const float y = 1 - (float(py) + 0.5f) * pixel;
                    const float r2 = x * x + y * y + 1;
                    // Solid angle of the pixel; distance along its ray from w = 1 / depth.
                    const float solidAngle = pixel * pixel / (r2 * std::sqrt(r2));
                    const float d = std::sqrt(r2) / seen.depth[i];
                    const Vector3 toward = glm::normalize(x * right + y * trueUp + axis);
                    const float spot =
                        light.type == LightType::Spot ? spotFactor(light, toward) : 1.0f;
                    power[j] += light.colour * (attenuation(light.attenuation, d) * spot * d * d *
                                                solidAngle * seen.scale[j]);
                }
        }
    } else if (light.type == LightType::Directional) {
        const Bounds b = patches.scene.bounds();
        const Point3 centre = (b.lo + b.hi) * 0.5f;
        const float radius = 0.5f * size * 1.01f;
        const Vector3 axis = light.direction;
        const Vector3 up = std::abs(axis.y) > 0.5f ? Vector3(0, 0, 1) : Vector3(0, 1, 0);
        const Matrix4 view = lookAlong(centre - 2 * radius * axis, axis, up);
        const Matrix4 ortho =
            glm::ortho(-radius, radius, -radius, radius, 0.5f * radius, 3.5f * radius);
        const ItemBuffer seen =
            drawPatches(patches, cutOuts, ortho * view, DepthPlanes::orthographic(), {side, side},
                        threads, true);
        const float texel = (2 * radius / float(side)) * (2 * radius / float(side));
        for (std::uint32_t j : seen.patch)
            if (j != kNoPatch)
                power[j] += light.colour * (texel * seen.scale[j]);
    }
}

} // namespace illum
