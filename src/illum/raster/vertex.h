// The vertex stage: world-space positions to clip space.
// In: the scene's meshes and clipFromWorld. Out: one clip-space position per vertex.
#pragma once

#include <vector>

#include "core/types.h"
#include "scene/scene.h"

namespace illum {

/// clipPositions[m][v] = clipFromWorld * (meshes[m].positions[v], 1).
std::vector<std::vector<Point4>> transformVertices(const Scene& scene, const Matrix4& clipFromWorld,
                                                   int threads);

/// The same, into `clip`, whose arrays are kept where they already have their mesh's size
/// (FrameStorage::resize).
void transformVertices(const Scene& scene, const Matrix4& clipFromWorld, int threads,
                       std::vector<std::vector<Point4>>& clip);

} // namespace illum
