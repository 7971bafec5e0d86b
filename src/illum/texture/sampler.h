// Texture filtering: nearest, bilinear, trilinear (Williams 1983) and anisotropic (a probe line
// along the footprint's major axis), with repeat, clamp or mirror wrapping.
// In: a texture, a texture coordinate and its screen-space derivatives. Out: a filtered RGBA.
#pragma once

#include "texture/texture.h"

namespace illum {

enum class TextureFilter { Nearest, Bilinear, Trilinear, Anisotropic };
enum class TextureWrap { Repeat, Clamp, Mirror };

/// The wrap along u (glTF's s) and along v (t); one wrap converts to both.
struct TextureWraps {
    TextureWrap u = TextureWrap::Repeat, v = TextureWrap::Repeat;

    TextureWraps() = default;
    TextureWraps(TextureWrap both) : u(both), v(both) {} // NOLINT: one wrap is both
    TextureWraps(TextureWrap alongU, TextureWrap alongV) : u(alongU), v(alongV) {}
    bool operator==(const TextureWraps&) const = default;
};

/// How a texture is looked up.
struct TextureSampling {
    TextureFilter filter = TextureFilter::Trilinear;
    TextureWraps wrap;
};

/// A sample's footprint in texture space: the texture coordinate's derivatives along the screen's
/// x and y, one pixel each; zero where nothing is known (the finest level is used).
struct UvFootprint {
    glm::vec2 dx{0}, dy{0};
};

/// The most probes an anisotropic lookup takes, so the most anisotropy it filters fully.
inline constexpr int kMaxAnisotropy = 16;

/// The texel (x, y) of `level` that texture coordinate `uv` falls in, wrapped.
glm::vec4 nearest(const TextureLevel& level, TextureWraps wrap, TexCoord uv);

/// The bilinear interpolation of the four texels around `uv`: texel (x, y) has its centre at
/// u = (x + 1/2) / width, v = 1 - (y + 1/2) / height, and at a centre the texel itself is returned.
glm::vec4 bilinear(const TextureLevel& level, TextureWraps wrap, TexCoord uv);

/// Williams 1983: the level of detail lambda = log2(rho), rho the longer of the footprint's two
/// sides measured in texels of level 0 (rho = 1: one texel a pixel, level 0; rho = 2: level 1).
float mipLevel(const Texture& texture, UvFootprint footprint);

/// Heckbert 1989: a pixel's footprint in texture space as an ellipse, the image of the pixel
/// under J = [dx dy]. Its axes are J's singular values, the square roots of the eigenvalues
/// (a + c) / 2 +- sqrt(((a - c) / 2)^2 + b^2) of J J^T = [[a, b], [b, c]] (in texels of level 0),
/// so a sheared footprint is as thin as its area says.
struct FootprintEllipse {
    glm::vec2 majorAxis; // the major axis, end to end, in texture coordinates
    float major, minor;  // the axes' lengths in texels of level 0
};
FootprintEllipse footprintEllipse(const Texture& texture, UvFootprint footprint);

/// The filtered texel at `uv` for a sample whose footprint is `footprint`.
glm::vec4 sampleTexture(const Texture& texture, TextureSampling sampling, TexCoord uv,
                        UvFootprint footprint);

} // namespace illum
