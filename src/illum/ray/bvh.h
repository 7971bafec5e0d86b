// A bounding-volume hierarchy over the scene's triangles: a binary binned-SAH build (its subtrees
// in parallel), collapsed into nodes of four or eight children that a ray tests at once in SIMD,
// walked by the traversal compiled for the CPU's instruction set (AVX2: 8-wide nodes).
// In: the scene's meshes. Out: nearest-hit and any-hit (shadow) queries for rays.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/bounds.h"
#include "core/isa.h"
#include "ray/bvh_nodes.h"
#include "ray/bvh_traverse.h"
#include "ray/ray.h"
#include "scene/cut_out.h"
#include "scene/scene.h"

namespace illum {

/// The bytes a Bvh holds a triangle, at most: packs of four triangles (160 bytes: 40 a
/// triangle), its 4- or 8-wide nodes, and at the build's peak its 40-byte references and binary
/// nodes; measured 139 to 140 bytes a triangle at its peak with the earlier 48-byte triangle
/// records (spheres of 9,800 to 159,200 triangles); tests/render_memory_test.cpp checks that the
/// figure still bounds the peak.
inline constexpr std::uint64_t kBvhBytesPerTriangle = 160;

/// The nearest hit: which triangle of which mesh, where along the ray, and where in the triangle.
struct Hit {
    float t;
    glm::vec3 bary;
    std::int32_t mesh;
    std::uint32_t triangle;
};

/// How a BVH is laid out and which compiled traversal (core/isa.h) walks it.
struct BvhLayout {
    Isa isa = hostIsa(); // a set this CPU does not run falls back to the baseline
    int width = 0;       // children per node, 4 or 8; 0: the set's own (baseline 4, AVX2 8)
};

class Bvh {
public:
    /// Builds over every triangle of every mesh (Wald 2007 binned SAH, 16 bins, leaves in packs
    /// of four), then collapses the binary tree into 4- or 8-wide nodes, cut where their summed
    /// area is least (Ylitie, Karras & Laine 2017); subtrees below the top levels are built on
    /// `threads` threads, the same tree for any count. `scene` must outlive it (its alpha maps
    /// are read at each query).
    explicit Bvh(const Scene& scene, int threads = 1, BvhLayout layout = {});

    /// The nearest hit with t in (tMin, tMax); a cut-out's holes (scene/cut_out.h) are not hit.
    /// Where several triangles are hit at the same nearest t (a shared edge or vertex), the one
    /// first in the scene (lowest mesh, then triangle) is the hit, however the tree is shaped.
    std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax) const;
    /// Whether anything is hit with t in (tMin, tMax); stops at the first hit, visiting children
    /// in no particular order (for shadow rays). Holes let the ray through.
    bool occluded(const Ray& ray, float tMin, float tMax) const;

    std::size_t nodeCount() const;
    std::size_t triangleCount() const { return m_triangleCount; }
    /// The layout used: the instruction set and width actually chosen.
    BvhLayout layout() const { return m_layout; }
    /// A hash of every node's and pack's fields: equal for equal trees.
    std::uint64_t fingerprint() const;

private:
    /// What the kernels need to walk the tree with `ray` (prepared as `sheared`).
    BvhQuery query(const ShearedRay& sheared, const Ray& ray, float tMin, float tMax) const;

    BvhLayout m_layout;
    const BvhKernels* m_kernels;
    BvhTree<4> m_tree4; // the one of the two trees that the width chose
    BvhTree<8> m_tree8;
    std::size_t m_triangleCount = 0;
    CutOuts m_cutOuts;
};

} // namespace illum
