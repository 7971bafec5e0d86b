// The built-in shapes, tessellated in object space, centred at the origin.
// In: the scene's "sphere", "plane", "cube". Out: Meshes with exact normals and texture
// coordinates (sphere: longitude and latitude; plane: its extent; cube: [0, 1]^2 on each face).
#pragma once

#include <cstdint>

#include "scene/mesh.h"

namespace illum {

/// A UV sphere: `segments` slices around y, segments / 2 stacks; normals point outward exactly.
Mesh makeSphere(float radius, int segments);
/// A size x size square in the y = 0 plane facing +y, cut into segments x segments quads.
Mesh makePlane(float size, int segments);
/// The vertices and triangles makeSphere and makePlane will make, known before they are made
/// (limits); the meshes are made to exactly this size, with no spare room in their vectors.
MeshSize sphereSize(int segments);
MeshSize planeSize(int segments);
MeshSize cubeSize();
/// An axis-aligned cube with edge `size`, one flat normal per face.
Mesh makeCube(float size);

} // namespace illum
