// illum's public entry point: load a scene, render it, write the image.
// In: a scene file and options. Out: a PNG. The CLI, the tests and the benches use only this.
#pragma once

#include "core/error.h"
#include "core/limits.h"
#include "core/stats.h"
#include "image/image.h"
#include "image/png_writer.h"
#include "image/tone.h"
#include "render_options.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace illum {

/// The version the CLI reports.
inline constexpr const char* kVersion = "0.1.0";

/// Renders `scene` with the visibility algorithm `options.hsr` and applies the tone; throws
/// UsageError, before allocating anything, for options or a scene beyond `limits` (image size,
/// samples, lights, triangles, the estimated memory); an InputError at `image.width` or
/// `image.height` where the side too large for the algorithm is the scene file's.
Image render(const Scene& scene, const RenderOptions& options, Stats& stats,
             const Limits& limits = {});

/// Renders and writes the PNG; `path` is opened before rendering (UsageError if it cannot be
/// written) and is replaced only by a complete image, so a failed or killed render leaves it alone.
void renderToFile(const Scene& scene, const RenderOptions& options, const std::string& path,
                  Stats& stats, const Limits& limits = {});

} // namespace illum
