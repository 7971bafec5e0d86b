// The BVH's memory layout, shared by its build (ray/bvh_build.cpp) and its traversal
// (ray/bvh_traverse.cpp): nodes of W children's boxes side by side, and leaves of triangle packs.
// In: nothing. Out: the two record types and the tree that holds them.
#pragma once

#include <cstdint>
#include <vector>

#include "core/huge_pages.h"

namespace illum {

/// W children's boxes side by side (structure of arrays: box[side][axis][child], side 0 the low
/// corner, 1 the high one), so that one SIMD slab test covers all W; 4 wide: 128 bytes, two
/// cache lines; 8 wide: 256 bytes. A slot not in use has an empty box (lo +inf, hi -inf) that no
/// ray enters.
template <int W> struct alignas(64) BvhNode {
    float box[2][3][W];
    std::uint32_t child[W]; // leaf: its first pack; inner: its node
    std::uint16_t count[W]; // leaf: its packs (1 or more); inner: 0
    std::uint32_t children; // slots in use, 1 to W
};
static_assert(sizeof(BvhNode<4>) == 128 && sizeof(BvhNode<8>) == 256);

/// A leaf's triangles four at a time, side by side (corner[vertex][axis][lane]), so that one
/// SIMD watertight test covers four; a lane not in use has NaN corners, which no ray hits.
/// `triangle` is the scene-wide number (meshes in order, then their triangles), which gives
/// both the mesh and the tie order; 160 bytes.
struct alignas(16) BvhPack {
    float corner[3][3][4];
    std::uint32_t triangle[4];
};
static_assert(sizeof(BvhPack) == 160);

/// The built tree: node 0 is the root.
template <int W> struct BvhTree {
    LargeVector<BvhNode<W>> nodes;
    LargeVector<BvhPack> packs;
    std::vector<std::uint32_t> meshStart; // the scene-wide number of each mesh's first triangle
};

} // namespace illum
