// OBJ and MTL through tinyobjloader, with the guards its Debian version lacks: index bounds,
// non-finite numbers, confined and size-capped material files.
// In: an OBJ path (or its text) and the limits. Out: one Mesh per material, in object space,
// and the MTL's materials; or an InputError at the OBJ's line and column.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/limits.h"
#include "scene/material.h"
#include "scene/mesh.h"

namespace illum {

struct ObjModel {
    std::vector<Mesh> meshes;          // Mesh::material indexes `materials`, or is -1 for none
    std::vector<Material> materials;   // from the MTL files, mapped as docs/scene-format.md says
    std::vector<std::string> warnings; // e.g. a missing MTL file
    std::vector<std::string> files;    // the OBJ and every MTL file read, as opened
};

/// Loads an OBJ; polygons are fan-triangulated; missing normals are computed (area-weighted).
/// `trianglesBefore` are the scene's triangles so far, which count against limits.maxTriangles,
/// and `bytesBefore` what loading the scene holds so far, which counts with this file's loading
/// against limits.maxMemoryBytes.
ObjModel loadObj(const std::string& path, const Limits& limits = {},
                 std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

/// The same from text already in memory: `path` names it in errors, and its folder is the one
/// MTL files are read from (only from there).
ObjModel parseObj(std::string text, const std::string& path, const Limits& limits = {},
                  std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

/// The illum material for an MTL material (Kd -> colour, Ka -> ka, Ks, Ke, Ns, illum 0/1/2).
Material materialFromMtl(const std::string& name, const float Ka[3], const float Kd[3],
                         const float Ks[3], const float Ke[3], float Ns, int illum);

} // namespace illum
