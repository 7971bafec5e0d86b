// The BVH's build: a binary binned-SAH tree (its subtrees in parallel), collapsed into 4- or
// 8-wide nodes whose leaves hold packs of four triangles.
// In: the scene's meshes. Out: the tree (ray/bvh_nodes.h), the same bytes for any thread count.
#pragma once

#include "ray/bvh_nodes.h"
#include "scene/scene.h"

namespace illum {

/// Wald 2007 binned SAH (16 bins, a leaf's cost counted in packs of four), then collapsed into
/// W-wide nodes, W = 4 or 8 (Wald, Benthin & Boulos 2008), cut where the nodes' summed area is
/// least (Ylitie, Karras & Laine 2017); subtrees below the top levels are built on `threads`
/// threads, the same tree for any count.
template <int W> BvhTree<W> buildBvh(const Scene& scene, int threads);

} // namespace illum
