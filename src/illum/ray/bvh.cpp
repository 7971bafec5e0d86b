#include "ray/bvh.h"

#include <algorithm>

#include "ray/bvh_build.h"

namespace illum {

namespace {

// The mesh that scene-wide triangle `triangle` belongs to.
std::int32_t meshOf(const std::uint32_t* meshStart, std::size_t meshes, std::uint32_t triangle) {
    return std::int32_t(std::upper_bound(meshStart, meshStart + meshes, triangle) - meshStart - 1);
}

} // namespace

bool isHole(const CutOuts& cutOuts, const std::uint32_t* meshStart, std::size_t meshes,
            std::uint32_t triangle, float u, float v, float w) {
    const std::int32_t mesh = meshOf(meshStart, meshes, triangle);
    return cutOuts.cutsOut(mesh) &&
           cutOuts.hole(mesh, triangle - meshStart[mesh], glm::vec3(u, v, w));
}

Bvh::Bvh(const Scene& scene, int threads, BvhLayout layout) : m_cutOuts(scene) {
    if (!cpuRuns(layout.isa))
        layout.isa = Isa::Baseline;
    if (layout.width != 4 && layout.width != 8)
        layout.width = layout.isa == Isa::Avx2 ? 8 : 4;
    m_layout = layout;
    m_kernels = layout.isa == Isa::Avx2 ? &avx2::kBvhKernels : &baseline::kBvhKernels;
    if (layout.width == 8)
        m_tree8 = buildBvh<8>(scene, threads);
    else
        m_tree4 = buildBvh<4>(scene, threads);
    m_triangleCount = scene.triangleCount();
}

std::size_t Bvh::nodeCount() const {
    return m_layout.width == 8 ? m_tree8.nodes.size() : m_tree4.nodes.size();
}

std::uint64_t Bvh::fingerprint() const {
    return m_layout.width == 8 ? fingerprintOf(m_tree8) : fingerprintOf(m_tree4);
}

BvhQuery Bvh::query(const ShearedRay& sheared, const Ray& ray, float tMin, float tMax) const {
    return {&sheared,
            {ray.origin.x, ray.origin.y, ray.origin.z},
            {ray.direction.x, ray.direction.y, ray.direction.z},
            tMin,
            tMax,
            m_cutOuts.any() ? &m_cutOuts : nullptr};
}

std::optional<Hit> Bvh::intersect(const Ray& ray, float tMin, float tMax) const {
    const ShearedRay sheared(ray);
    const BvhQuery query = this->query(sheared, ray, tMin, tMax);
    RawHit hit;
    const bool found = m_layout.width == 8 ? m_kernels->intersect8(arraysOf(m_tree8), query, hit)
                                           : m_kernels->intersect4(arraysOf(m_tree4), query, hit);
    if (!found)
        return std::nullopt;
    const std::vector<std::uint32_t>& meshStart =
        m_layout.width == 8 ? m_tree8.meshStart : m_tree4.meshStart;
    const std::int32_t mesh = meshOf(meshStart.data(), meshStart.size(), hit.triangle);
    return Hit{hit.t, glm::vec3(hit.u, hit.v, hit.w), mesh,
               hit.triangle - meshStart[std::size_t(mesh)]};
}

bool Bvh::occluded(const Ray& ray, float tMin, float tMax) const {
    const ShearedRay sheared(ray);
    const BvhQuery query = this->query(sheared, ray, tMin, tMax);
    return m_layout.width == 8 ? m_kernels->occluded8(arraysOf(m_tree8), query)
                               : m_kernels->occluded4(arraysOf(m_tree4), query);
}

} // namespace illum
