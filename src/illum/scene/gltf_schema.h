// glTF 2.0's schema, for the properties illum reads: each one's JSON type, its minimum (and
// maximum, where the schema gives one) and whether it is required. tinygltf 2.7.0 reads a value
// of the wrong type as if it were absent ("scene": "hello" as no scene, an array for
// pbrMetallicRoughness as the defaults) and a negative byteOffset as 0, without a word.
// In: the glTF's JSON. Out: nothing, or an InputError at the value's file:line:col and JSON path.
#pragma once

#include "scene/json_reader.h"

namespace illum {

/// Checks `document`, a glTF 2.0 file's JSON (a .glb's JSON chunk), against the schema for what
/// illum reads of it: the scene, nodes, meshes, accessors, buffer views, buffers, materials,
/// textures, images and samplers, and KHR_texture_transform. Names, extras, cameras, skins and
/// animations are left to tinygltf.
void checkGltfSchema(const JsonDocument& document);

} // namespace illum
