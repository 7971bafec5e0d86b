// Newell, Newell & Sancha's depth sort (1972), within budgets: an order of triangles far to near
// in which none hides part of one drawn before it, cyclic overlaps and interpenetrations split
// by a triangle's plane. Past a budget of steps or splits proportional to the input, what is
// still unordered is left over, for the painter to draw last with a depth test.
// In: clip-space triangles, the viewport, a budget. Out: ordered and left-over triangles.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/stats.h"
#include "raster/assemble.h"

namespace illum {

/// What the depth sort did, beyond what Stats counts.
struct DepthSortCounts {
    std::int64_t pairsTested = 0; // pairs whose screen boxes and depth ranges overlap
    std::int64_t moves = 0;       // a triangle moved ahead of the one that hid it
    std::int64_t splits = 0;      // triangles cut in pieces by another's plane
    std::int64_t steps = 0;       // grid entries read or written, stack entries walked
    std::int64_t leftOver = 0;    // triangles left to the depth test
    bool budgetSpent = false;     // steps or splits ran out (else none, or only what no cut orders)
};

/// What the depth sort may do. Its time is proportional to its steps: each reads or writes one
/// entry of the screen grid or the stack, and at most one pair test follows a read.
struct DepthSortBudget {
    std::int64_t splits = 0;
    std::int64_t steps = 0;
    /// Heap beyond depthSortBytes(triangles) (pieces, their grid entries and what drawing them
    /// takes); past it a UsageError names --max-memory and `limitBytes`.
    std::uint64_t bytes = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t limitBytes = std::numeric_limits<std::uint64_t>::max();
};

/// The budget for `triangles` input triangles, unlimited in memory: kSplitsPerTriangle splits and
/// kStepsPerTriangle steps a triangle, plus a fixed allowance for small inputs.
DepthSortBudget depthSortBudget(std::size_t triangles);

/// The sort's result: draw `ordered` in order, each over the last, then `leftOver` with a depth
/// test. No triangle of `ordered` hides part of one drawn before it; left-over triangles were
/// never ordered, and the depth test puts them right against everything.
struct DepthSorted {
    std::vector<ClipTriangle> ordered;  // clipped for setup, split where needed, far to near
    std::vector<ClipTriangle> leftOver; // unordered when a budget ran out, or no cut could help
    DepthSortCounts counts;
};

/// Newell, Newell & Sancha's depth sort of clip-space triangles (any w; they are clipped here).
/// Runs on one thread, so the order never depends on the thread count.
DepthSorted depthSort(const std::vector<ClipTriangle>& triangles, Viewport viewport,
                      const DepthPlanes& depth, const DepthSortBudget& budget, Stats& stats);

/// The heap the depth sort of `triangles` input triangles takes before any split, the input
/// and the output included (render_memory.cpp counts it in the estimate).
std::uint64_t depthSortBytes(std::uint64_t triangles);

} // namespace illum
