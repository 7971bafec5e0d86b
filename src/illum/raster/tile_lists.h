// A chunk's triangles listed per screen tile, in draw order: one array of 16-bit indices, tile
// t's list from first[t] to first[t + 1] (compressed rows). Built once the chunk is set up, from
// each triangle's box of tiles: counted per tile, then placed, so that binning allocates two
// arrays a chunk rather than growing a vector in every tile it touches.
// In: per triangle, the tiles its pixel box touches. Out: per tile, the triangles touching it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace illum {

/// The tiles a triangle's pixel box touches, inclusive: columns x0 to x1, rows y0 to y1.
struct TileBox {
    std::uint16_t x0, y0, x1, y1;
};

class TileLists {
public:
    TileLists() = default;
    /// Triangle i (of a chunk, in draw order) listed in every tile of boxes[i]; the grid has
    /// `tiles` tiles in rows `columns` wide.
    TileLists(std::span<const TileBox> boxes, int tiles, int columns);

    /// The same lists made in place: the arrays' memory kept where they need just as many
    /// entries as they hold (FrameStorage::resize), as a frame kept for the next one makes them.
    void rebuild(std::span<const TileBox> boxes, int tiles, int columns);

    /// The indices of the triangles touching tile `tile`, in draw order.
    std::span<const std::uint16_t> operator[](std::size_t tile) const {
        return {m_indices.data() + m_first[tile], m_indices.data() + m_first[tile + 1]};
    }
    bool operator==(const TileLists&) const = default;

private:
    std::vector<std::uint32_t> m_first; // per tile and one past the last: where its list starts
    std::vector<std::uint16_t> m_indices;
};

} // namespace illum
