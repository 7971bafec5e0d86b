#include "raster/tile_lists.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>

#include "raster/frame_storage.h"

namespace illum {

TileLists::TileLists(std::span<const TileBox> boxes, int tiles, int columns) {
    rebuild(boxes, tiles, columns);
}

void TileLists::rebuild(std::span<const TileBox> boxes, int tiles, int columns) {
    FrameStorage::resize(m_first, std::size_t(tiles) + 1);
    std::fill(m_first.begin(), m_first.end(), 0);
    auto eachTile = [&](const TileBox& box, auto visit) {
        if (box.x0 == box.x1 && box.y0 == box.y1) { // most of a fine mesh's triangles
            visit(std::size_t(box.y0) * columns + box.x0);
            return;
        }
        for (int ty = box.y0; ty <= box.y1; ++ty)
            for (int tx = box.x0; tx <= box.x1; ++tx)
                visit(std::size_t(ty) * columns + tx);
    };
    // Counts into first[t + 1], then sums them: first[t] is the count of the tiles before t.
    for (const TileBox& box : boxes)
        eachTile(box, [&](std::size_t tile) { ++m_first[tile + 1]; });
    for (std::size_t t = 0; t < std::size_t(tiles); ++t) {
        // 8192 triangles, each clipped into up to 7, in every tile of a 16384² image stay
        // under 2^32 entries, but only by 12%: a larger chunk or image must not wrap.
        if (m_first[t + 1] > UINT32_MAX - m_first[t])
            throw std::length_error("a chunk's tile lists hold more than 2^32 entries");
        m_first[t + 1] += m_first[t];
    }
    FrameStorage::resize(m_indices, m_first[std::size_t(tiles)]);
    std::vector<std::uint32_t> next(m_first.begin(), m_first.end() - 1);
    for (std::size_t i = 0; i < boxes.size(); ++i)
        eachTile(boxes[i], [&](std::size_t tile) { m_indices[next[tile]++] = std::uint16_t(i); });
}

} // namespace illum
