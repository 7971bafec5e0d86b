// Image files for textures: PNG (libpng) and JPEG (libjpeg-turbo), 8 or 16 bits a channel, grey,
// grey and alpha, RGB or RGBA, each size checked before anything is allocated for its texels.
// In: a file's bytes. Out: a Texture of linear values (sRGB-decoded for colour, else as stored),
// or an InputError naming the file.
#pragma once

#include <cstdint>
#include <string>

#include "texture/texture.h"

namespace illum {

/// How a texture's values are read: a colour map's are sRGB-encoded and decoded to linear
/// (alpha never is); a data map's (bump, normal, gloss) are taken as stored.
enum class TextureValues { Srgb, AsStored };

/// The most texels a side an image texture may have.
inline constexpr int kMaxTextureSide = 16384;

/// Decodes `bytes` (a PNG or a JPEG, told by their signatures) named `name` in errors. An
/// image whose texture would take more than `maxBytes` (Texture::bytes) is refused before it is
/// decoded.
Texture decodeTexture(const std::string& bytes, const std::string& name, TextureValues values,
                      std::uint64_t maxBytes);

/// The sRGB transfer function's inverse (IEC 61966-2-1): linear from an encoded value in [0, 1].
float srgbToLinear(float encoded);

} // namespace illum
