#include "texture/texture.h"

#include <algorithm>

namespace illum {

namespace {

// Williams 1983: the next level, each texel the mean of the 2 x 2 above it; where a side is odd,
// the last texel of the level above joins the mean of its neighbour, so no texel is dropped.
TextureLevel halve(const TextureLevel& above) {
    TextureLevel level;
    level.width = std::max(1, above.width / 2);
    level.height = std::max(1, above.height / 2);
    level.texels.resize(std::size_t(level.width) * std::size_t(level.height));
    for (int y = 0; y < level.height; ++y) {
        const int y0 = 2 * y,
                  y1 = std::min(above.height, y == level.height - 1 ? above.height : 2 * y + 2);
        for (int x = 0; x < level.width; ++x) {
            const int x0 = 2 * x,
                      x1 = std::min(above.width, x == level.width - 1 ? above.width : 2 * x + 2);
            glm::vec4 sum(0);
            for (int j = y0; j < y1; ++j)
                for (int i = x0; i < x1; ++i)
                    sum += above.at(i, j);
            level.texels[std::size_t(y) * std::size_t(level.width) + x] =
                sum / float((x1 - x0) * (y1 - y0));
        }
    }
    return level;
}

} // namespace

Texture::Texture(int width, int height, std::vector<glm::vec4> texels, int channels,
                 std::string name)
    : m_channels(channels), m_name(std::move(name)) {
    m_levels.push_back({width, height, std::move(texels)});
    while (m_levels.back().width > 1 || m_levels.back().height > 1)
        m_levels.push_back(halve(m_levels.back()));
}

std::uint64_t Texture::bytes(std::uint64_t width, std::uint64_t height) {
    // The levels below the first add at most a third of it, plus a row and a column a level.
    return (width * height * 4 / 3 + 2 * (width + height) + 64) * sizeof(glm::vec4);
}

namespace {

int texelsPerSquare(int squares) {
    return std::max(4, 2 * ((512 / squares + 1) / 2));
}

} // namespace

int checkerSide(int squares) {
    squares = std::clamp(squares, 1, kMaxCheckerSquares);
    return squares * texelsPerSquare(squares);
}

Texture makeChecker(Colour first, Colour second, int squares) {
    squares = std::clamp(squares, 1, kMaxCheckerSquares);
    const int perSquare = texelsPerSquare(squares);
    const int side = squares * perSquare;
    std::vector<glm::vec4> texels(std::size_t(side) * std::size_t(side));
    for (int y = 0; y < side; ++y) {
        const int row = (side - 1 - y) / perSquare; // squares counted from the bottom (v = 0)
        for (int x = 0; x < side; ++x)
            texels[std::size_t(y) * std::size_t(side) + x] =
                glm::vec4((row + x / perSquare) % 2 == 0 ? first : second, 1);
    }
    return Texture(side, side, std::move(texels), 3, "checker");
}

} // namespace illum
