// illum's public entry point: load a scene, render it, write the image.
// In: a scene file and options. Out: a PNG or an OpenEXR file. The CLI, the tests and the benches
// use only this.
#pragma once

#include "core/error.h"
#include "core/limits.h"
#include "core/stats.h"
#include "image/image.h"
#include "image/image_writer.h"
#include "image/output_file.h"
#include "image/picture.h"
#include "image/png_writer.h"
#include "image/tone.h"
#include "raster/frame_storage.h"
#include "render_options.h"
#include "scene/scene.h"
#include "scene/scene_loader.h"

namespace illum {

/// The version the CLI reports.
inline constexpr const char* kVersion = "0.1.0";

/// Renders `scene` with the visibility algorithm `options.hsr` and applies the tone; throws
/// UsageError, before allocating anything, for options or a scene beyond `limits` (image size,
/// samples, lights, triangles, the estimated memory, a material's ray tree); an InputError at
/// `image.width` or `image.height` where the side too large for the algorithm is the scene file's.
Image render(const Scene& scene, const RenderOptions& options, Stats& stats,
             const Limits& limits = {});

/// Throws what render() throws for options or a scene beyond `limits`, allocating nothing: for
/// a caller that allocates for the render before it starts (the passes' buffers).
void checkLimits(const Scene& scene, const RenderOptions& options, const Limits& limits = {});

/// render()'s image as 8-bit codes for `options.display`, the bytes a PNG of it holds, into
/// `picture`, reshaped to the options' size: a caller who renders frame after frame into one
/// picture keeps its memory. A clamped z-buffer render writes the codes from its tiles, with no
/// float image between (a third of the memory to write); any other encodes render()'s image.
void renderPicture(const Scene& scene, const RenderOptions& options, Picture& picture, Stats& stats,
                   const Limits& limits = {});

/// The same, the z-buffer's front end writing its large arrays (the vertices' clip positions and
/// projections, the screen triangles) into `storage`'s, kept from the frame before as the
/// picture is: a caller who renders frame after frame with one storage faults their pages once.
void renderPicture(const Scene& scene, const RenderOptions& options, Picture& picture,
                   FrameStorage& storage, Stats& stats, const Limits& limits = {});

/// As render, but without the tone: the light arriving at the eye, through its filter and its
/// vision, linear and unclamped (what an EXR output holds).
Image renderLight(const Scene& scene, const RenderOptions& options, Stats& stats,
                  const Limits& limits = {});

/// Renders and writes the image: an OpenEXR file of renderLight's values where `path` ends in
/// ".exr", else a PNG of render's. `path` is opened before rendering (UsageError if it cannot be
/// written) and is replaced only by a complete image, so a failed or killed render leaves it alone.
void renderToFile(const Scene& scene, const RenderOptions& options, const std::string& path,
                  Stats& stats, const Limits& limits = {});

} // namespace illum
