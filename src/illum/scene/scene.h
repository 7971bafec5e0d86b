// The scene: everything a visibility algorithm needs, in world space, with no file left to read.
// In: scene_loader.cpp (JSON, OBJ/MTL, primitives). Out: the one input of every renderer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/bounds.h"
#include "scene/camera.h"
#include "scene/light.h"
#include "scene/material.h"
#include "scene/mesh.h"

namespace illum {

/// Depth cueing: s = sFront before zFront, sBack beyond zBack, linear between (eye-space depth).
struct Fog {
    Colour colour{0.0f};
    float zFront = 0;
    float zBack = 1;
    float sFront = 1;
    float sBack = 0;
};

struct Scene {
    Camera camera;
    std::optional<Fog> fog;
    std::vector<Material> materials; // materials[0] is the default material
    std::vector<Light> lights;
    std::vector<Mesh> meshes;
    std::vector<std::string> warnings; // worth telling the user, not worth stopping for
    std::vector<std::string> inputs;   // every file read: the scene, its OBJ and MTL files

    std::size_t triangleCount() const;
    Bounds bounds() const; ///< of every mesh vertex
};

} // namespace illum
