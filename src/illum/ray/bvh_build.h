// The BVH's build: a binary binned-SAH tree (its subtrees in parallel), collapsed into 4- or
// 8-wide nodes whose leaves hold packs of four triangles.
// In: the scene's meshes. Out: the tree (ray/bvh_nodes.h), the same bytes for any thread count.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ray/bvh_nodes.h"
#include "scene/scene.h"

namespace illum {

/// Below this many triangles a build runs on the calling thread whatever its `threads`: the
/// bunny's whole build (3,674 triangles) takes 0.45 ms, of which the top levels, the collapse and
/// the packs stay on one thread, and on two threads it was no faster even at its best (starting
/// a thread costs about 23 us, waiting for a busy second core far more); at 16k triangles (a 6 ms
/// build) two threads were still no faster than one (docs/performance.md, stops 24 and 26).
inline constexpr std::size_t kBvhParallelFrom = 32768;

/// Wald 2007 binned SAH (16 bins, a leaf's cost counted in packs of four), then collapsed into
/// W-wide nodes, W = 4 or 8 (Wald, Benthin & Boulos 2008), cut where the nodes' summed area is
/// least (Ylitie, Karras & Laine 2017); subtrees below the top levels are built on `threads`
/// threads from `parallelFrom` triangles up, the same tree for any count.
template <int W>
BvhTree<W> buildBvh(const Scene& scene, int threads, std::size_t parallelFrom = kBvhParallelFrom);

/// A hash of every node's and pack's fields: equal for equal trees.
template <int W> std::uint64_t fingerprintOf(const BvhTree<W>& tree);

} // namespace illum
