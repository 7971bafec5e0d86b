// A chunk's screen triangles, where assembly writes them: first into the chunk's slice of one
// block that holds a slot for every input triangle of the assembly (in huge pages, so that setup's
// first store into fresh memory faults once per 2 MiB rather than once per 4 KiB), then, past the
// slice (clipping made more triangles than the chunk had), into a vector of the chunk's own; the
// pieces' corners (a piece of a triangle points at them) into a store of its own.
// In: screen triangles in draw order. Out: the same, by index.
#pragma once

#include <cassert>
#include <cstddef>
#include <memory>
#include <vector>

#include "core/huge_pages.h"
#include "raster/setup.h"

namespace illum {

/// Slots for a whole assembly's triangles, in huge pages, written in place (never zero-filled).
/// Shared by its chunks, each of which keeps it alive wherever it is moved.
struct TrianglePool {
    explicit TrianglePool(std::size_t n)
        : slots(static_cast<ScreenTriangle*>(allocateLarge(n * sizeof(ScreenTriangle)))), count(n) {
    }
    TrianglePool(const TrianglePool&) = delete;
    TrianglePool& operator=(const TrianglePool&) = delete;
    ~TrianglePool() { freeLarge(slots); }
    ScreenTriangle* slots;
    std::size_t count; // slots
};

class ChunkTriangles {
public:
    ChunkTriangles() = default;
    /// The chunk's first `capacity` triangles go to `first`, slots of `pool`.
    ChunkTriangles(std::shared_ptr<TrianglePool> pool, ScreenTriangle* first, std::size_t capacity)
        : m_pool(std::move(pool)), m_slice(first), m_capacity(capacity) {}
    // Moved, never copied: a copy would write into the same slots.
    ChunkTriangles(ChunkTriangles&&) = default;
    ChunkTriangles& operator=(ChunkTriangles&&) = default;

    void push_back(const ScreenTriangle& t) {
        const ScreenTriangle copy = t; // t may be one of m_rest's, which next() can move
        next() = copy;
        keep();
    }
    /// Where the next triangle goes, for setup to write it in place; it is one of the chunk's
    /// only once kept. Until then a second next() gives the same place.
    ScreenTriangle& next() {
        if (m_size < m_capacity)
            return *::new (static_cast<void*>(m_slice + m_size)) ScreenTriangle; // not zeroed
        if (m_rest.size() == m_size - m_capacity)
            m_rest.emplace_back();
        return m_rest.back();
    }
    void keep() { ++m_size; }
    /// Triangle i < size(); past it, the slice's slots were never written (asserted where
    /// NDEBUG is not defined: Debug builds; Release and the sanitizer build define it).
    const ScreenTriangle& operator[](std::size_t i) const {
        assert(i < m_size);
        return i < m_capacity ? m_slice[i] : m_rest[i - m_capacity];
    }
    std::size_t size() const { return m_size; }
    /// Where the chunk's pieces keep their corners (ScreenTriangle::piece points into it).
    PieceStore& pieces() { return m_pieces; }

private:
    std::shared_ptr<TrianglePool> m_pool; // null where the chunk has no slice
    ScreenTriangle* m_slice = nullptr;
    std::size_t m_capacity = 0, m_size = 0;
    std::vector<ScreenTriangle> m_rest;
    PieceStore m_pieces;
};

} // namespace illum
