#include "shadow/shadow_maps.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>

#include "core/hash.h"
#include "core/parallel.h"
#include "raster/rasterize.h"
#include "raster/tile_renderer.h"
#include "raster/vertex.h"
#include "shade/lighting.h"

namespace illum {

namespace {

Vector3 upFor(Vector3 axis) {
    return std::abs(axis.y) > 0.99f ? Vector3(0, 0, axis.y > 0 ? -1 : 1) : Vector3(0, 1, 0);
}

// A view from `origin` along the unit `axis`. In double: at the coordinates a scene may have
// (1e12) a float's origin + axis rounds back to the origin.
Matrix4 lookAlong(Point3 origin, Vector3 axis) {
    const glm::dvec3 from(origin);
    return Matrix4(glm::lookAt(from, from + glm::dvec3(axis), glm::dvec3(upFor(axis))));
}

// The i-th of a box's eight corners.
Point3 corner(const Bounds& b, int i) {
    return {(i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z};
}

// Pass 1: the scene's depth from `view`, one sample per texel, by the same rasteriser the
// z-buffer uses (an orthographic view tests NDC z; a perspective one 1/w).
DepthMap renderDepth(const Scene& scene, const ShadowView& view, int threads) {
    const int resolution = view.resolution;
    DepthMap map{view.cameraFromWorld,
                 view.clipFromWorld(),
                 view.depth.onW,
                 resolution,
                 view.texelAtUnitDistance,
                 view.origin,
                 view.axis,
                 std::vector<float>(std::size_t(resolution) * resolution, 0.0f)};
    const Viewport viewport{resolution, resolution};
    const TileGrid grid(viewport, kTileSize);
    Stats ignored;
    const auto clip = transformVertices(scene, map.clipFromWorld, threads);
    const auto centre = samplePattern(1);
    const BinnedTriangles binned = assembleTriangles(scene, clip, viewport, view.depth, grid,
                                                     threads, ignored, SampleBox::of(centre));
    const CutOuts cutOuts(scene); // a hole casts no shadow
    parallelFor(grid.count(), threads, [&](int index) {
        TileBuffer tile = TileBuffer::of(grid, index, viewport, 1);
        RasterCounters counters;
        rasterizeTile(binned, index, centre, tile, counters, &cutOuts);
        for (int y = tile.y0; y < tile.y1; ++y)
            for (int x = tile.x0; x < tile.x1; ++x)
                map.depth[std::size_t(y) * resolution + x] =
                    tile.samples[tile.index(x, y, 0)].depth;
    });
    return map;
}

// The nearest and farthest distances from `p` to a box: the perspective views' near and far.
std::pair<float, float> distanceRange(const Bounds& b, Point3 p) {
    float farthest = 0;
    for (int i = 0; i < 8; ++i)
        farthest = std::max(farthest, glm::length(corner(b, i) - p));
    float nearest = glm::length(glm::max(glm::max(b.lo - p, p - b.hi), Vector3(0)));
    farthest = std::max(farthest * 1.01f, 1e-3f);
    return {std::max(nearest * 0.99f, farthest * 1e-4f), farthest};
}

ShadowView perspectiveView(Point3 origin, Vector3 axis, float fovDegrees, const Bounds& bounds,
                           int resolution) {
    auto [near, far] = distanceRange(bounds, origin);
    float fov = glm::radians(fovDegrees);
    return {lookAlong(origin, axis),
            glm::perspective(fov, 1.0f, near, far),
            DepthPlanes::perspective(near, far),
            resolution,
            2 * std::tan(fov / 2) / float(resolution),
            origin,
            axis};
}

// An orthographic view along a directional light. Across the light it covers what the camera
// can see of the scene (the view frustum, cut at the scene's far end, meets the scene's box);
// along the light it covers the whole scene, so every caster of a visible shadow is inside.
ShadowView directionalView(const Scene& scene, const Light& light, const Bounds& bounds,
                           float aspect, int resolution) {
    const Point3 centre = bounds.centre();
    const float radius = std::max(glm::length(bounds.hi - bounds.lo) / 2, 1e-3f);
    const Matrix4 lightFromWorld =
        lookAlong(centre - 2 * radius * light.direction, light.direction);
    Bounds sceneBox, seen;
    for (int i = 0; i < 8; ++i)
        sceneBox.grow(Point3(lightFromWorld * Point4(corner(bounds, i), 1)));
    const Camera& camera = scene.camera;
    float far = camera.near;
    for (int i = 0; i < 8; ++i)
        far = std::max(far, glm::length(corner(bounds, i) - camera.eye));
    far = std::min(far, camera.far);
    const Matrix4 clipFromCamera = camera.clipFromCamera(aspect);
    const Matrix4 worldFromClip = glm::inverse(clipFromCamera * camera.cameraFromWorld());
    const Point4 farClip = clipFromCamera * Point4(0, 0, -far, 1);
    const float farNdc = farClip.z / farClip.w;
    for (int i = 0; i < 8; ++i) {
        Point4 p =
            worldFromClip * Point4((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? farNdc : -1, 1);
        seen.grow(Point3(lightFromWorld * Point4(Point3(p) / p.w, 1)));
    }
    Vector3 lo = glm::max(sceneBox.lo, seen.lo), hi = glm::min(sceneBox.hi, seen.hi);
    if (lo.x >= hi.x || lo.y >= hi.y) { // the camera sees none of the scene
        lo = sceneBox.lo;
        hi = sceneBox.hi;
    }
    const float pad = 1e-3f * radius;
    const float across = std::max(hi.x - lo.x, hi.y - lo.y) + 2 * pad;
    // Light space looks down -z: the nearest caster has the largest z.
    return {lightFromWorld,
            glm::ortho(lo.x - pad, hi.x + pad, lo.y - pad, hi.y + pad, -sceneBox.hi.z - pad,
                       -sceneBox.lo.z + pad),
            DepthPlanes::orthographic(),
            resolution,
            across / float(resolution),
            centre,
            light.direction};
}

} // namespace

std::vector<ShadowView> shadowViews(const Scene& scene, const Light& light, const Bounds& bounds,
                                    float aspect) {
    if (light.type == LightType::Ambient || bounds.empty())
        return {};
    const int filterMargin = light.shadow.filter; // texels beyond the edge, so PCF stays inside
    if (light.type == LightType::Directional) {
        const int resolution = light.shadow.resolution > 0 ? light.shadow.resolution : 2048;
        return {directionalView(scene, light, bounds, aspect, resolution)};
    }
    if (light.type == LightType::Spot) {
        const int resolution = light.shadow.resolution > 0 ? light.shadow.resolution : 2048;
        float fov = std::min(175.0f, 2 * light.angle * (1 + 2.0f * filterMargin / resolution) + 1);
        return {perspectiveView(light.position, light.direction, fov, bounds, resolution)};
    }
    if (light.type == LightType::Area) {
        // One map from the light's centre along its front normal, as wide as the scene seen from
        // there (its box's corners), at most kAreaMapFov.
        const int resolution = light.shadow.resolution > 0 ? light.shadow.resolution : 2048;
        float widest = 0;
        for (int i = 0; i < 8; ++i) {
            const Vector3 to = corner(bounds, i) - light.position;
            const float along = glm::dot(to, light.direction);
            widest = std::max(
                widest, glm::degrees(std::atan2(glm::length(to - along * light.direction), along)));
        }
        const float fov = std::min(
            kAreaMapFov, 2 * widest * (1 + 2.0f * float(filterMargin) / float(resolution)) + 1);
        return {perspectiveView(light.position, light.direction, fov, bounds, resolution)};
    }
    // A cube of six 90-degree views, a little wider so filtering at a face's edge stays inside it.
    const int resolution = light.shadow.resolution > 0 ? light.shadow.resolution : 1024;
    const float fov = 2 * glm::degrees(std::atan(1 + 2.0f * filterMargin / resolution));
    std::vector<ShadowView> faces;
    for (int face = 0; face < 6; ++face) {
        Vector3 axis(0);
        axis[face / 2] = face % 2 ? -1.0f : 1.0f;
        faces.push_back(perspectiveView(light.position, axis, fov, bounds, resolution));
    }
    return faces;
}

ShadowMaps::ShadowMaps(const Scene& scene, const RenderOptions& options) : m_scene(scene) {
    const Bounds bounds = scene.bounds();
    const float aspect = float(options.width) / float(options.height);
    for (const Light& light : scene.lights) {
        // Each map is moved into place, never copied: render_memory counts one of each.
        const std::vector<ShadowView> views = shadowViews(scene, light, bounds, aspect);
        std::vector<DepthMap>& maps = m_maps.emplace_back();
        maps.reserve(views.size());
        for (const ShadowView& view : views)
            maps.push_back(renderDepth(scene, view, threadCount(options)));
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        m_soft.push_back(scene.lights[i].type == LightType::Area && !m_maps[i].empty()
                             ? std::make_unique<SoftShadowMap>(m_maps[i][0], scene.lights[i])
                             : nullptr);
}

bool ShadowMaps::wholeLight(std::size_t light) const {
    return m_scene.lights[light].type == LightType::Area;
}

Colour ShadowMaps::visible(std::size_t index, const SurfacePoint& point,
                           const Incidence& in) const {
    const Light& light = m_scene.lights[index];
    const std::vector<DepthMap>& maps = m_maps[index];
    if (maps.empty())
        return Colour(1);
    // Pass 2: look up a point moved toward the light by the bias and along the normal by the
    // normal offset, in texels at the point's distance (larger where texels are coarse) and at
    // least half the filter's width, so the kernel's taps stay in front of the surface.
    const Vector3 toLight = in.toLight;
    auto texelAt = [&](const DepthMap& m) {
        return m.perspective ? m.texelAtUnitDistance *
                                   std::max(glm::dot(point.position - m.origin, m.axis), 0.0f)
                             : m.texelAtUnitDistance;
    };
    const float offsetTexels =
        light.shadow.normalOffset * std::max(1.0f, float(light.shadow.filter) / 3);
    auto moved = [&](const DepthMap& m) {
        return point.position + light.shadow.bias * toLight +
               offsetTexels * texelAt(m) * point.normal;
    };
    const DepthMap* map = &maps[0];
    if (maps.size() == 6) {
        // The cube face the moved point lies in (its largest coordinate), so the lookup never
        // leaves the face it is read from; faces are wide enough for the filter's margin.
        const float texel =
            maps[0].texelAtUnitDistance * glm::length(point.position - light.position);
        Vector3 d = point.position + light.shadow.bias * toLight +
                    offsetTexels * texel * point.normal - light.position;
        Vector3 a = glm::abs(d);
        int axis = a.x > a.y ? (a.x > a.z ? 0 : 2) : (a.y > a.z ? 1 : 2);
        map = &maps[axis * 2 + (d[axis] < 0)];
    }
    const Point3 p = moved(*map);
    if (m_soft[index]) // an area light: seeded apart from the other lights
        return Colour(m_soft[index]->visible(
            *map, p, point.normal,
            hashMix(point.seed ^ hashMix(std::uint32_t(index) + 0x3c6ef372u))));
    const Point4 clip = map->clipFromWorld * Point4(p, 1);
    if (clip.w <= 0)
        return Colour(1);
    const float key = map->perspective ? 1 / clip.w : (1 - clip.z / clip.w) / 2;
    const float u = (clip.x / clip.w * 0.5f + 0.5f) * float(map->resolution);
    const float v = (0.5f - clip.y / clip.w * 0.5f) * float(map->resolution);
    const int cx = int(std::floor(u)), cy = int(std::floor(v)), half = light.shadow.filter / 2;
    const int first = -half, last = light.shadow.filter - 1 - half;
    int lit = 0, total = 0;
    for (int dy = first; dy <= last; ++dy) {
        for (int dx = first; dx <= last; ++dx) {
            int x = cx + dx, y = cy + dy;
            ++total;
            if (x < 0 || y < 0 || x >= map->resolution || y >= map->resolution) {
                ++lit; // outside the map nothing was drawn, so nothing casts a shadow
                continue;
            }
            lit += key >= map->depth[std::size_t(y) * map->resolution + x];
        }
    }
    return Colour(float(lit) / float(total));
}

} // namespace illum
