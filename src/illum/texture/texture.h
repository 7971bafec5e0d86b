// Textures: an image of linear RGBA texels and its mip pyramid (Williams 1983), made once.
// In: a decoded image file, or the procedural checker. Out: the levels texture/sampler filters.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"

namespace illum {

/// One level of a pyramid: width x height texels, row 0 the image's top row.
struct TextureLevel {
    int width = 0, height = 0;
    std::vector<glm::vec4> texels;

    glm::vec4 at(int x, int y) const { return texels[std::size_t(y) * std::size_t(width) + x]; }
};

/// An image texture with every mip level down to 1 x 1, each the 2 x 2 box filter of the one
/// above (an odd side's last row or column is folded into its neighbour's texel).
class Texture {
public:
    /// `texels`: width x height, row 0 the top; `channels`: what the source held (1 grey,
    /// 2 grey and alpha, 3 RGB, 4 RGBA), so that a map can tell an alpha channel from none.
    Texture(int width, int height, std::vector<glm::vec4> texels, int channels, std::string name);

    int levels() const { return int(m_levels.size()); }
    const TextureLevel& level(int i) const { return m_levels[std::size_t(i)]; }
    int width() const { return m_levels[0].width; }
    int height() const { return m_levels[0].height; }
    int channels() const { return m_channels; }
    bool hasAlpha() const { return m_channels == 2 || m_channels == 4; }
    /// Where it came from (a file's path, or "checker"), for messages.
    const std::string& name() const { return m_name; }

    /// The heap bytes of a texture of this size with its pyramid: what the limits count.
    static std::uint64_t bytes(std::uint64_t width, std::uint64_t height);

private:
    std::vector<TextureLevel> m_levels;
    int m_channels;
    std::string m_name;
};

/// The procedural checker: `squares` x `squares` squares over [0, 1]^2 in two colours, `first`
/// at the bottom-left (u = v = 0); each square is an even number of texels a side (at least 4,
/// the image at least 512 texels a side up to 128 squares), so that every filter sees the same
/// kind of image a file gives.
Texture makeChecker(Colour first, Colour second, int squares);
/// The side in texels of makeChecker's image, known before it is made (limits).
int checkerSide(int squares);

/// The most squares a checker may have a side (its image is then 4 x 256 = 1024 texels a side).
inline constexpr int kMaxCheckerSquares = 256;

} // namespace illum
