// Memory taken as work needs it, against what --max-memory leaves after the estimate: for work
// whose size cannot be known in advance (the painter's splits), so that it stops with a clear
// error instead of exhausting the machine.
// In: the bytes allowed, the limit they come from. Out: a UsageError naming --max-memory.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/limits.h"

namespace illum {

/// Bytes counted against an allowance as they are allocated; never given back, so what has
/// been taken bounds the peak.
class MemoryAllowance {
public:
    MemoryAllowance(std::uint64_t bytes, std::uint64_t limit, std::string what)
        : m_left(bytes), m_limit(limit), m_what(std::move(what)) {}

    /// Takes `bytes` more, or throws a UsageError naming --max-memory.
    void take(std::uint64_t bytes) {
        if (bytes > m_left)
            throw UsageError(m_what + " grew past the memory limit of " + formatBytes(m_limit) +
                             "; raise it with --max-memory");
        m_left -= bytes;
        m_taken += bytes;
    }

    /// Room for one more element in `v`: where it is full its block doubles, and the new block
    /// is taken whole (the old one is freed only once copied, so both exist for a moment).
    template <class T> void roomForOne(std::vector<T>& v) {
        if (v.size() < v.capacity())
            return;
        const std::size_t grown = std::max<std::size_t>(4, 2 * v.capacity());
        take(grown * sizeof(T));
        v.reserve(grown);
    }

    std::uint64_t taken() const { return m_taken; }

private:
    std::uint64_t m_left, m_limit, m_taken = 0;
    std::string m_what;
};

} // namespace illum
