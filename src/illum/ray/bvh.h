// A bounding-volume hierarchy over the scene's triangles: binned SAH build, flat node array.
// In: the scene's meshes. Out: nearest-hit and any-hit (shadow) queries for rays.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/bounds.h"
#include "ray/ray.h"
#include "scene/cut_out.h"
#include "scene/scene.h"

namespace illum {

/// The nearest hit: which triangle of which mesh, where along the ray, and where in the triangle.
struct Hit {
    float t;
    glm::vec3 bary;
    std::int32_t mesh;
    std::uint32_t triangle;
};

class Bvh {
public:
    /// Builds over every triangle of every mesh (Wald 2007 binned SAH, 16 bins, leaves of <= 4);
    /// `scene` must outlive it (its alpha maps are read at each query).
    explicit Bvh(const Scene& scene);

    /// The nearest hit with t in (tMin, tMax); a cut-out's holes (scene/cut_out.h) are not hit.
    std::optional<Hit> intersect(const Ray& ray, float tMin, float tMax) const;
    /// Whether anything is hit with t in (tMin, tMax); stops at the first hit (for shadow rays).
    /// Holes let the ray through.
    bool occluded(const Ray& ray, float tMin, float tMax) const;

    std::size_t nodeCount() const { return m_nodes.size(); }
    std::size_t triangleCount() const { return m_triangles.size(); }

private:
    struct Node {
        Bounds bounds;
        std::uint32_t first; // leaf: first triangle; inner: index of the left child (right = +1)
        std::uint32_t count; // leaf: triangle count; inner: 0
    };
    struct Triangle {
        Point3 a, b, c;
        std::int32_t mesh;
        std::uint32_t index;
        bool cutOut; // its mesh has an alpha map: a hit must ask whether it is a hole
    };
    template <bool anyHit>
    std::optional<Hit> traverse(const Ray& ray, float tMin, float tMax) const;
    void build(std::uint32_t node, std::vector<Point3>& centroids, int depth);

    std::vector<Node> m_nodes;
    std::vector<Triangle> m_triangles;
    CutOuts m_cutOuts;
};

} // namespace illum
