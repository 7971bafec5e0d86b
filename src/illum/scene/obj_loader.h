// OBJ and MTL files, read by illum itself: every number, index and face checked where it stands,
// polygons split by ear clipping, material files confined to the model's folder and size-capped.
// In: an OBJ path (or its text) and the limits. Out: one Mesh per material, in object space,
// and the MTL's materials; or an InputError at the OBJ's (or MTL's) line and column.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/limits.h"
#include "scene/material.h"
#include "scene/mesh.h"
#include "scene/triangulate.h" // kMaxTriangulationTests

namespace illum {

struct ObjModel {
    std::vector<Mesh> meshes;          // Mesh::material indexes `materials`, or is -1 for none
    std::vector<Material> materials;   // from the MTL files, mapped as docs/scene-format.md says
    std::vector<std::string> warnings; // "FILE:LINE: what", e.g. a missing MTL file
    std::vector<std::string> files;    // the OBJ and every MTL and texture file read, as opened
    std::uint64_t textureBytes = 0;    // what the materials' decoded textures hold
};

/// Loads an OBJ; polygons are triangulated by ear clipping in their own plane (so concave ones
/// keep their notches); missing normals are computed (area-weighted).
/// `trianglesBefore` are the scene's triangles so far, which count against limits.maxTriangles,
/// and `bytesBefore` what loading the scene holds so far, which counts with this file's loading
/// against limits.maxMemoryBytes.
ObjModel loadObj(const std::string& path, const Limits& limits = {},
                 std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

/// The same from text already in memory: `path` names it in errors, and its folder is the one
/// MTL files are read from (only from there).
ObjModel parseObj(std::string text, const std::string& path, const Limits& limits = {},
                  std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

} // namespace illum
