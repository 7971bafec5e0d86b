// glTF 2.0 models (.gltf with external or embedded buffers, .glb), parsed by Debian's tinygltf
// and checked by illum where tinygltf does not check: nesting depth, the schema's types and
// minimums (scene/gltf_schema.h), buffer views and accessors against their buffers, indices
// against their vertices, finite positions, the node hierarchy.
// Files it names are read only from the model's folder and below, size-capped; images are
// decoded by illum's image reader (PNG, JPEG; sized before decoding), never by tinygltf's
// stb_image. TEXCOORD_0 is read with v turned to illum's bottom-left origin; base colour and
// emissive textures become the colour and ke maps, with their samplers' wrap and filter.
// In: a glTF path (or its bytes) and the limits. Out: one Mesh per primitive and node, in the
// model's space (node transforms applied), and a Material per glTF material, mapped onto the
// lecture's coefficients as docs/scene-format.md says; or an InputError naming what is wrong.
#pragma once

#include <cstdint>
#include <string>

#include "core/limits.h"
#include "scene/obj_loader.h"

namespace illum {

/// Loads a .gltf (JSON) or .glb (binary) file, told apart by the GLB's magic bytes. The default
/// scene is drawn (the first where none is named; every root node where the file has no scene).
/// `trianglesBefore` and `bytesBefore` are what the scene holds so far, as for loadObj.
ObjModel loadGltf(const std::string& path, const Limits& limits = {},
                  std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

/// The same from the file's bytes already in memory; `path` names it in errors, and its folder
/// is the one the buffers and images it names are read from (only from there).
ObjModel parseGltf(const std::string& bytes, const std::string& path, const Limits& limits = {},
                   std::uint64_t trianglesBefore = 0, std::uint64_t bytesBefore = 0);

/// glTF's metallic-roughness material onto the lecture's coefficients (docs/scene-format.md).
struct PbrMaterial {
    glm::vec3 baseColour{1.0f}; // linear, baseColorFactor's rgb
    float metallic = 1, roughness = 1;
    glm::vec3 emissive{0.0f};
};
Material lectureMaterial(const PbrMaterial& pbr);

} // namespace illum
