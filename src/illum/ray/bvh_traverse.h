// The BVH's traversal, compiled once per instruction set (core/isa.h): nearest-hit and any-hit
// walks of a 4- or 8-wide tree, its nodes tested by one SIMD slab test, its packs by a SIMD
// watertight test that is the scalar one lane for lane.
// In: a tree, a prepared ray and its interval. Out: the nearest (or any) hit's raw numbers.
#pragma once

#include <cstddef>
#include <cstdint>

#include "ray/bvh_nodes.h"
#include "ray/ray.h"
#include "scene/cut_out.h"

namespace illum {

/// A hit as the kernels report it: t, the barycentrics and the scene-wide triangle number.
struct RawHit {
    float t, u, v, w;
    std::uint32_t triangle;
};

/// What a walk needs besides the tree: the ray twice prepared (by baseline code, ray/bvh.cpp),
/// its interval, and the scene's cut-outs (null where none is cut out).
struct BvhQuery {
    const ShearedRay* sheared;
    float origin[3], direction[3];
    float tMin, tMax;
    const CutOuts* cutOuts;
};

/// Whether the point (u, v, w) of scene-wide triangle `triangle` is a cut-out's hole.
bool isHole(const CutOuts& cutOuts, const std::uint32_t* meshStart, std::size_t meshes,
            std::uint32_t triangle, float u, float v, float w);

/// A tree as the kernels see it: its arrays as raw pointers and counts, so that a variant calls
/// none of std::vector's inline functions, which baseline code instantiates too (core/isa.h).
template <int W> struct BvhArrays {
    const BvhNode<W>* nodes;
    const BvhPack* packs;
    std::size_t packCount;          // 0: an empty scene, no node to walk
    const std::uint32_t* meshStart; // BvhTree::meshStart
    std::size_t meshCount;
};

/// The arrays of `tree`. For baseline code only: it calls std::vector's functions.
template <int W> BvhArrays<W> arraysOf(const BvhTree<W>& tree) {
    return {tree.nodes.data(), tree.packs.data(), tree.packs.size(), tree.meshStart.data(),
            tree.meshStart.size()};
}

/// One instruction set's walks, for both widths.
struct BvhKernels {
    bool (*intersect4)(const BvhArrays<4>& tree, const BvhQuery& query, RawHit& hit);
    bool (*occluded4)(const BvhArrays<4>& tree, const BvhQuery& query);
    bool (*intersect8)(const BvhArrays<8>& tree, const BvhQuery& query, RawHit& hit);
    bool (*occluded8)(const BvhArrays<8>& tree, const BvhQuery& query);
};

namespace baseline {
extern const BvhKernels kBvhKernels;
}
namespace avx2 {
extern const BvhKernels kBvhKernels;
}

} // namespace illum
