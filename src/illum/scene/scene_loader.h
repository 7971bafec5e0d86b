// The scene loader's entry points: a JSON scene file and every mesh it names.
// In: the file (or its text) and the limits. Out: the Scene, and the render settings it asks for.
#pragma once

#include <string>

#include "core/limits.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// What a scene file holds: the scene, and how it asks to be rendered (its "image" and "render"
/// settings), which the command line's flags override field by field.
struct SceneFile {
    Scene scene;
    RenderOptions options;
};

/// Reads a JSON scene and every mesh it names; throws InputError on any bad input, and on any
/// input that asks for more than `limits` allow, before the work it bounds is done.
SceneFile loadScene(const std::string& path, const Limits& limits = {});
/// The same, from text already in memory; relative paths resolve against `directory`.
SceneFile parseScene(const std::string& text, const std::string& fileName,
                     const std::string& directory, const Limits& limits = {});

} // namespace illum
