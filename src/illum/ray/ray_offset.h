// Where a secondary ray starts: a shadow ray, a reflected or refracted one, a path's next bounce.
// It leaves the surface a little off it, along the normal on the side it goes toward, so that
// it cannot meet the triangle it leaves ("shadow acne"). A flat surface needs no more than its
// float error: at 1e-4 of the scene's diagonal, a floor 10,000 units wide lifted every ray 1.4
// units off it, over a ball of radius 0.7 standing on it, whose shadow and reflection vanished.
// A smooth one (its normals interpolated) keeps that larger offset: its shading normal faces
// the light where its facets do not, and the offset keeps the facets' shadows off its lit side
// (the shadow terminator, docs/shadows.md).
// In: a scene. Out: each mesh's offset.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "scene/mesh.h"
#include "scene/scene.h"

namespace illum {

/// The float error's share of a mesh's largest coordinate: 2^-19, 32 times a float's rounding
/// at that magnitude, well beyond the error of a point interpolated from its vertices (a few
/// roundings of the largest of them) and of the watertight test's distance from there.
inline constexpr float kRayOffsetShare = 0x1p-19f;

/// A smooth mesh's offset's share of the scene's diagonal.
inline constexpr float kSmoothRayOffsetShare = 1e-4f;

/// Whether every corner's normal is its face's: nothing to interpolate, no terminator.
inline bool facesAreFlat(const Mesh& mesh) {
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        const std::optional<Normal3> face = faceNormal(mesh, i);
        for (std::uint32_t corner : mesh.triangles[i])
            if (face && glm::dot(*face, mesh.normals[corner]) < 1 - 1e-6f)
                return false;
    }
    return true;
}

/// How far off a surface of each mesh a ray leaving it starts: kRayOffsetShare times the mesh's
/// largest |coordinate| (at least the smallest normal float), and for a smooth mesh at least
/// kSmoothRayOffsetShare of the scene's diagonal.
inline std::vector<float> rayOffsets(const Scene& scene) {
    const Bounds box = scene.bounds();
    const float smooth = box.empty() ? 0 : kSmoothRayOffsetShare * glm::length(box.hi - box.lo);
    std::vector<float> offsets;
    offsets.reserve(scene.meshes.size());
    for (const Mesh& mesh : scene.meshes) {
        float largest = 0;
        for (const Point3& p : mesh.positions)
            largest = std::max({largest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
        const float own = std::max(kRayOffsetShare * largest, 0x1p-126f);
        offsets.push_back(facesAreFlat(mesh) ? own : std::max(own, smooth));
    }
    return offsets;
}

} // namespace illum
