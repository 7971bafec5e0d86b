// glTF 1.0 into glTF 2.0, as a file is read: 1.0 names its objects by strings in dictionaries
// where 2.0 numbers them in arrays, puts strides on accessors where 2.0 puts them on buffer
// views, lets a node hold several meshes, and describes materials as a technique's values.
// tinygltf reads only 2.0; this turns the JSON of a 1.0 file (the Cesium milk truck) into the
// 2.0 JSON of the same model, which tinygltf and illum's checks then read as any other.
// In: a glTF 1.0 document. Out: a glTF 2.0 document, or an InputError naming what is missing.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace illum {

/// The 2.0 form of the 1.0 `document` read from `path` (for errors). Geometry, node transforms
/// and the hierarchy carry over exactly; a material's `diffuse` (colour or texture) becomes its
/// base colour, `shininess` n the roughness that docs/scene-format.md's rule maps back to n
/// (r = (2 / (n + 2))^(1/4)), metallic 0. Techniques, shaders, skins, animations and cameras
/// are left out.
nlohmann::json upgradeGltf1(const nlohmann::json& document, const std::string& path);

} // namespace illum
