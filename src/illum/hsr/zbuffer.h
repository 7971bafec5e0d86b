// Hidden-surface removal by the z-buffer (Catmull 1974), as a tiled rasteriser: vertex stage,
// clip, setup, bin, then per tile rasterise into a visibility buffer, shade, resolve.
// In: a Scene and RenderOptions. Out: the linear image, before tone; or the finished one, as
// floats or as an 8-bit picture.
#pragma once

#include "core/stats.h"
#include "image/eye.h"
#include "image/image.h"
#include "image/picture.h"
#include "raster/frame_storage.h"
#include "render_options.h"
#include "scene/scene.h"

namespace illum {

/// The linear image; or, given `finish`, each pixel already through the eye and clamped.
Image renderZBuffer(const Scene& scene, const RenderOptions& options, Stats& stats,
                    const ClampedThroughEye* finish = nullptr);

/// The picture, each pixel through the eye, clamped and encoded for picture.display, written
/// from the tiles into `picture` as it stands (reshape() it to the options' size first); the
/// front end's arrays written into `storage`'s, kept from the frame before.
void renderZBuffer(const Scene& scene, const RenderOptions& options, Stats& stats,
                   const ClampedThroughEye& finish, Picture& picture, FrameStorage& storage);

} // namespace illum
