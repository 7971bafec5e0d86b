// The image file an output path asks for: OpenEXR for linear light, PNG for a toned picture.
// In: a path and an image. Out: the file, complete, or no change to what was there.
#pragma once

#include <optional>
#include <string>

#include "image/image.h"
#include "image/tone.h"

namespace illum {

enum class ImageFormat { Png, Exr };

/// The format a path's name ends in: ".exr" or ".png", in any case; nothing for another.
std::optional<ImageFormat> formatNamedBy(const std::string& path);

/// OpenEXR where the path ends in ".exr" (in any case), else PNG.
ImageFormat formatOf(const std::string& path);

/// Writes a whole image to `path` in formatOf(path): an EXR holds the values as they are, a PNG
/// holds them clamped to [0, 1] and encoded for `display`.
void writeImage(const Image& image, const std::string& path, Display display = Display::Linear);

} // namespace illum
