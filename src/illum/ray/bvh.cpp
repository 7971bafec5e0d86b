#include "ray/bvh.h"

#include <algorithm>
#include <array>

namespace illum {

namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kLeafSize = 4;

// The slab test (Kay & Kajiya 1986): the entry distance into the box, or +inf for a miss.
float enter(const Bounds& b, Point3 origin, Vector3 inverseDirection, float tMin, float tMax) {
    Vector3 t0 = (b.lo - origin) * inverseDirection, t1 = (b.hi - origin) * inverseDirection;
    Vector3 near = glm::min(t0, t1), far = glm::max(t0, t1);
    float tEnter = std::max({tMin, near.x, near.y, near.z});
    float tExit = std::min({tMax, far.x, far.y, far.z});
    return tEnter <= tExit ? tEnter : 1e30f;
}

} // namespace

Bvh::Bvh(const Scene& scene) : m_cutOuts(scene) {
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        const bool cutOut = m_cutOuts.cutsOut(std::int32_t(m));
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
            const auto& t = mesh.triangles[f];
            m_triangles.push_back({mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]],
                                   std::int32_t(m), std::uint32_t(f), cutOut});
        }
    }
    std::vector<Point3> centroids;
    centroids.reserve(m_triangles.size());
    for (const Triangle& t : m_triangles)
        centroids.push_back((t.a + t.b + t.c) / 3.0f);
    m_nodes.reserve(2 * m_triangles.size() / kLeafSize + 1);
    m_nodes.push_back({{}, 0, std::uint32_t(m_triangles.size())});
    build(0, centroids, 0);
}

void Bvh::build(std::uint32_t index, std::vector<Point3>& centroids, int depth) {
    const std::uint32_t first = m_nodes[index].first, count = m_nodes[index].count;
    Bounds bounds, centroidBounds;
    for (std::uint32_t i = first; i < first + count; ++i) {
        const Triangle& t = m_triangles[i];
        bounds.grow(t.a);
        bounds.grow(t.b);
        bounds.grow(t.c);
        centroidBounds.grow(centroids[i]);
    }
    // A hair of padding keeps rays that graze a box face, where 0 * inf is NaN, inside it.
    Vector3 pad = 1e-6f * (glm::max(glm::abs(bounds.lo), glm::abs(bounds.hi)) + Vector3(1e-6f));
    m_nodes[index].bounds = {bounds.lo - pad, bounds.hi + pad};
    if (count <= kLeafSize || depth >= 60)
        return;

    Vector3 extent = centroidBounds.hi - centroidBounds.lo;
    int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
    std::uint32_t middle = first + count / 2;
    if (extent[axis] > 0) {
        // Binned SAH: cost of a split = area(left) n(left) + area(right) n(right).
        std::array<Bounds, kBins> binBounds;
        std::array<std::uint32_t, kBins> binCount{};
        const float scale = kBins / extent[axis];
        auto binOf = [&](std::uint32_t i) {
            return std::min(kBins - 1, int((centroids[i][axis] - centroidBounds.lo[axis]) * scale));
        };
        for (std::uint32_t i = first; i < first + count; ++i) {
            int b = binOf(i);
            ++binCount[b];
            binBounds[b].grow(m_triangles[i].a);
            binBounds[b].grow(m_triangles[i].b);
            binBounds[b].grow(m_triangles[i].c);
        }
        std::array<float, kBins - 1> leftCost{};
        Bounds left, right;
        std::uint32_t n = 0;
        for (int b = 0; b < kBins - 1; ++b) {
            left.grow(binBounds[b]);
            n += binCount[b];
            leftCost[b] = left.area() * float(n);
        }
        float bestCost = 1e30f;
        int bestSplit = -1;
        n = 0;
        for (int b = kBins - 1; b > 0; --b) {
            right.grow(binBounds[b]);
            n += binCount[b];
            float cost = leftCost[b - 1] + right.area() * float(n);
            if (cost < bestCost) {
                bestCost = cost;
                bestSplit = b;
            }
        }
        // Splitting costs one more box test; a leaf costs a triangle test per triangle.
        float leafCost = bounds.area() * float(count);
        if (bestCost >= leafCost && count <= 4 * kLeafSize)
            return;
        std::uint32_t i = first, j = first + count;
        while (i < j) { // partition triangles (and their centroids) by the chosen bin
            if (binOf(i) < bestSplit) {
                ++i;
            } else {
                --j;
                std::swap(m_triangles[i], m_triangles[j]);
                std::swap(centroids[i], centroids[j]);
            }
        }
        if (i != first && i != first + count)
            middle = i;
    }
    auto leftIndex = std::uint32_t(m_nodes.size());
    m_nodes.push_back({{}, first, middle - first});
    m_nodes.push_back({{}, middle, first + count - middle});
    m_nodes[index].first = leftIndex;
    m_nodes[index].count = 0;
    build(leftIndex, centroids, depth + 1);
    build(leftIndex + 1, centroids, depth + 1);
}

template <bool anyHit>
std::optional<Hit> Bvh::traverse(const Ray& ray, float tMin, float tMax) const {
    if (m_triangles.empty())
        return std::nullopt;
    const ShearedRay sheared(ray);
    const Vector3 inverse = 1.0f / ray.direction;
    std::optional<Hit> best;
    struct Entry {
        std::uint32_t node;
        float tEnter;
    } stack[64];
    int top = 0;
    if (float t = enter(m_nodes[0].bounds, ray.origin, inverse, tMin, tMax); t < 1e30f)
        stack[top++] = {0, t};
    while (top > 0) {
        const Entry entry = stack[--top];
        if (entry.tEnter > tMax) // a nearer hit was found since this box was pushed
            continue;
        const Node& node = m_nodes[entry.node];
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const Triangle& t = m_triangles[i];
                if (auto hit = intersectTriangle(sheared, t.a, t.b, t.c, tMin, tMax)) {
                    if (t.cutOut && m_cutOuts.hole(t.mesh, t.index, hit->bary))
                        continue;
                    best = Hit{hit->t, hit->bary, t.mesh, t.index};
                    if (anyHit)
                        return best;
                    tMax = hit->t;
                }
            }
            continue;
        }
        float nearLeft = enter(m_nodes[node.first].bounds, ray.origin, inverse, tMin, tMax);
        float nearRight = enter(m_nodes[node.first + 1].bounds, ray.origin, inverse, tMin, tMax);
        std::uint32_t first = node.first, second = node.first + 1;
        if (nearRight < nearLeft) {
            std::swap(first, second);
            std::swap(nearLeft, nearRight);
        }
        // Push the farther child first, so the nearer one is visited first.
        if (nearRight < 1e30f)
            stack[top++] = {second, nearRight};
        if (nearLeft < 1e30f)
            stack[top++] = {first, nearLeft};
    }
    return best;
}

std::optional<Hit> Bvh::intersect(const Ray& ray, float tMin, float tMax) const {
    return traverse<false>(ray, tMin, tMax);
}

bool Bvh::occluded(const Ray& ray, float tMin, float tMax) const {
    return traverse<true>(ray, tMin, tMax).has_value();
}

} // namespace illum
