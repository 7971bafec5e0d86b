#include "ray/bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <experimental/simd>
#include <limits>

#include "core/parallel.h"

namespace illum {

namespace {

namespace stdx = std::experimental;
using Floats = stdx::fixed_size_simd<float, 4>; // one lane per child of a node
using Mask = stdx::fixed_size_simd_mask<float, 4>;

constexpr int kBins = 16;
constexpr std::uint32_t kLeafSize = 4;
constexpr int kMaxDepth = 60;
constexpr int kHalvings = 24;
// The build splits the top levels on one thread, then builds the (up to) 2^kParallelDepth
// subtrees below them in parallel, each on its own range of triangles.
constexpr int kParallelDepth = 4;
// A 4-wide node pushes at most 3 entries more than it pops, and the tree is at most kMaxDepth
// deep: 3 * 60 + 1 entries.
constexpr int kStackSize = 3 * kMaxDepth + 4;

// The binary tree the build makes, before it is collapsed.
struct BinaryNode {
    Bounds bounds;
    std::uint32_t first = 0; // leaf: its first reference; inner: its left child
    std::uint32_t right = 0; // inner: its right child
    std::uint32_t count = 0; // leaf: its triangles (1 or more); inner: 0
};

// What the build sorts: a triangle's box, centroid and index, side by side so that the
// partitions move them together through memory.
struct Reference {
    Bounds box;
    Point3 centroid;
    std::uint32_t triangle;
};

// A subtree left for the parallel phase: the placeholder node it replaces and its range.
struct Subtree {
    std::uint32_t node, first, count;
};

// Binned SAH (Wald 2007) over refs[first, first + count): partitions the range at the cheapest
// of the kBins - 1 planes along its centroids' longest axis and answers where the right half
// starts, or 0 where the range stays a leaf. `bounds` gets the range's box, padded by a hair so
// that rays grazing a box face, where 0 * inf is NaN, stay inside it.
std::uint32_t split(std::vector<Reference>& refs, std::uint32_t first, std::uint32_t count,
                    int depth, Bounds& bounds) {
    Bounds box, centroidBounds;
    for (std::uint32_t i = first; i < first + count; ++i) {
        box.grow(refs[i].box);
        centroidBounds.grow(refs[i].centroid);
    }
    const Vector3 pad = 1e-6f * (glm::max(glm::abs(box.lo), glm::abs(box.hi)) + Vector3(1e-6f));
    bounds = {box.lo - pad, box.hi + pad};
    if (count <= kLeafSize || depth >= kMaxDepth)
        return 0;

    const Vector3 extent = centroidBounds.hi - centroidBounds.lo;
    const int axis =
        extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
    const std::uint32_t median = first + count / 2;
    // Near the depth limit, halves: then no leaf there holds more than 2^32 / 2^kHalvings
    // triangles, however lopsided the splits above it were.
    if (!(extent[axis] > 0) || depth >= kMaxDepth - kHalvings)
        return median;
    // Cost of a split = area(left) packs(left) + area(right) packs(right), a pack being the
    // four triangles a leaf tests at once.
    auto packs = [](std::uint32_t n) { return float((n + 3) / 4); };
    std::array<Bounds, kBins> binBounds;
    std::array<std::uint32_t, kBins> binCount{};
    const float lo = centroidBounds.lo[axis], scale = kBins / extent[axis];
    auto binOf = [&](const Reference& r) {
        return std::min(kBins - 1, int((r.centroid[axis] - lo) * scale));
    };
    for (std::uint32_t i = first; i < first + count; ++i) {
        const int b = binOf(refs[i]);
        ++binCount[b];
        binBounds[b].grow(refs[i].box);
    }
    std::array<float, kBins - 1> leftCost{};
    Bounds left, right;
    std::uint32_t n = 0;
    for (int b = 0; b < kBins - 1; ++b) {
        left.grow(binBounds[b]);
        n += binCount[b];
        leftCost[b] = left.area() * packs(n);
    }
    float bestCost = 1e30f;
    int bestSplit = -1;
    n = 0;
    for (int b = kBins - 1; b > 0; --b) {
        right.grow(binBounds[b]);
        n += binCount[b];
        const float cost = leftCost[b - 1] + right.area() * packs(n);
        if (cost < bestCost) {
            bestCost = cost;
            bestSplit = b;
        }
    }
    // Splitting costs one more box test; a leaf costs a pack test per pack.
    if (bestCost >= box.area() * packs(count) && count <= 4 * kLeafSize)
        return 0;
    const auto middle = std::partition(refs.begin() + first, refs.begin() + first + count,
                                       [&](const Reference& r) { return binOf(r) < bestSplit; });
    const auto i = std::uint32_t(middle - refs.begin());
    return i != first && i != first + count ? i : median;
}

// Builds refs[first, first + count) into `nodes` as node `index` and its descendants. With
// `subtrees`, a node at kParallelDepth is left as a placeholder and recorded there instead.
void buildBinary(std::vector<Reference>& refs, std::vector<BinaryNode>& nodes, std::uint32_t index,
                 std::uint32_t first, std::uint32_t count, int depth,
                 std::vector<Subtree>* subtrees) {
    if (subtrees && depth == kParallelDepth) {
        subtrees->push_back({index, first, count});
        return;
    }
    Bounds bounds;
    const std::uint32_t middle = split(refs, first, count, depth, bounds);
    nodes[index].bounds = bounds;
    if (middle == 0) {
        nodes[index].first = first;
        nodes[index].count = count;
        return;
    }
    const auto left = std::uint32_t(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[index].first = left;
    nodes[index].right = left + 1;
    buildBinary(refs, nodes, left, first, middle - first, depth + 1, subtrees);
    buildBinary(refs, nodes, left + 1, middle, first + count - middle, depth + 1, subtrees);
}

// The binary tree over `refs`: the top levels on this thread, the subtrees below them on
// `threads` threads, each into its own nodes, then appended in order, so that the tree is the
// same for any thread count.
std::vector<BinaryNode> buildBinary(std::vector<Reference>& refs, int threads) {
    std::vector<BinaryNode> nodes(1);
    std::vector<Subtree> subtrees;
    buildBinary(refs, nodes, 0, 0, std::uint32_t(refs.size()), 0, &subtrees);
    std::vector<std::vector<BinaryNode>> built(subtrees.size());
    parallelFor(int(subtrees.size()), threads, [&](int s) {
        built[s].reserve(subtrees[s].count); // about 0.8 nodes a triangle
        built[s].resize(1);
        buildBinary(refs, built[s], 0, subtrees[s].first, subtrees[s].count, kParallelDepth,
                    nullptr);
    });
    std::size_t total = nodes.size();
    for (const auto& b : built)
        total += b.size() - 1;
    nodes.reserve(total);
    for (std::size_t s = 0; s < subtrees.size(); ++s) {
        const auto base = std::uint32_t(nodes.size());
        auto place = [&](std::uint32_t i) { return i == 0 ? subtrees[s].node : base + i - 1; };
        for (std::size_t i = 0; i < built[s].size(); ++i) {
            BinaryNode node = built[s][i];
            if (node.count == 0) {
                node.first = place(node.first);
                node.right = place(node.right);
            }
            if (i == 0)
                nodes[subtrees[s].node] = node;
            else
                nodes.push_back(node);
        }
        built[s] = {};
    }
    return nodes;
}

// The lanes' numbers, 0 to 3.
Floats laneNumbers() {
    return Floats([](int i) { return float(i); });
}

// A pack's hits, lane by lane: t and the barycentrics (weights of corners a, b, c).
struct PackHits {
    float t[4], u[4], v[4], w[4];
};

// The watertight test (ray/ray.h's intersectTriangle) on a pack's four triangles at once: lane
// for lane the same float operations in the same order, so that each lane's answer is the
// scalar test's to the bit; a lane where an edge function is exactly zero takes the scalar test
// itself, for its redo in double. Answers a bit per lane hit with t in (tMin, tMax).
template <class Pack>
int intersectPack(const ShearedRay& r, const Pack& pack, float tMin, float tMax, PackHits& out) {
    auto load = [&](int vertex, int axis) {
        return Floats(pack.corner[vertex][axis], stdx::element_aligned);
    };
    const Floats ox(r.origin[r.kx]), oy(r.origin[r.ky]), oz(r.origin[r.kz]);
    const Floats sx(r.sx), sy(r.sy), sz(r.sz), zero(0);
    Floats x[3], y[3], z[3];
    for (int v = 0; v < 3; ++v) {
        z[v] = load(v, r.kz) - oz;
        x[v] = (load(v, r.kx) - ox) - sx * z[v];
        y[v] = (load(v, r.ky) - oy) - sy * z[v];
    }
    const Floats u = x[2] * y[1] - y[2] * x[1];
    const Floats v = x[0] * y[2] - y[0] * x[2];
    const Floats w = x[1] * y[0] - y[1] * x[0];
    const Mask inUse = laneNumbers() < Floats(float(pack.count));
    const Mask edge = (u == zero || v == zero || w == zero) && inUse;
    const Mask outside = (u < zero || v < zero || w < zero) && (u > zero || v > zero || w > zero);
    const Floats det = u + v + w;
    const Floats t = (u * sz * z[0] + v * sz * z[1] + w * sz * z[2]) / det;
    const Mask hit =
        inUse && !edge && !outside && det != zero && t > Floats(tMin) && t < Floats(tMax);
    int bits = 0;
    if (stdx::any_of(hit)) {
        t.copy_to(out.t, stdx::element_aligned);
        (u / det).copy_to(out.u, stdx::element_aligned);
        (v / det).copy_to(out.v, stdx::element_aligned);
        (w / det).copy_to(out.w, stdx::element_aligned);
        for (int lane = 0; lane < 4; ++lane)
            bits |= int(hit[lane]) << lane;
    }
    if (stdx::any_of(edge)) {
        for (int lane = 0; lane < 4; ++lane) {
            if (!edge[lane])
                continue;
            auto corner = [&](int vertex) {
                return Point3(pack.corner[vertex][0][lane], pack.corner[vertex][1][lane],
                              pack.corner[vertex][2][lane]);
            };
            if (auto h = intersectTriangle(r, corner(0), corner(1), corner(2), tMin, tMax)) {
                out.t[lane] = h->t;
                out.u[lane] = h->bary[0];
                out.v[lane] = h->bary[1];
                out.w[lane] = h->bary[2];
                bits |= 1 << lane;
            }
        }
    }
    return bits;
}

} // namespace

Bvh::Bvh(const Scene& scene, int threads) : m_cutOuts(scene) {
    static_assert(sizeof(Node) == 128, "a node is two cache lines");
    // Triangles are numbered through the meshes in order; meshStart[m] is mesh m's first.
    std::vector<std::uint32_t> meshStart;
    std::uint32_t count = 0;
    for (const Mesh& mesh : scene.meshes) {
        meshStart.push_back(count);
        count += std::uint32_t(mesh.triangles.size());
    }
    if (count == 0)
        return;
    m_triangleCount = count;
    std::vector<BinaryNode> binary;
    std::vector<std::uint32_t> order(count); // the triangles in the leaves' order
    {
        std::vector<Reference> refs(count);
        for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
            const Mesh& mesh = scene.meshes[m];
            for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
                const auto& t = mesh.triangles[f];
                const Point3 a = mesh.positions[t[0]], b = mesh.positions[t[1]],
                             c = mesh.positions[t[2]];
                Reference& r = refs[meshStart[m] + f];
                r.box.grow(a);
                r.box.grow(b);
                r.box.grow(c);
                r.centroid = (a + b + c) / 3.0f;
                r.triangle = meshStart[m] + std::uint32_t(f);
            }
        }
        binary = buildBinary(refs, threads);
        for (std::uint32_t i = 0; i < count; ++i)
            order[i] = refs[i].triangle;
    }

    // Collapse: each 4-wide node takes a binary node's children, then opens the largest inner
    // one among them until it holds four.
    auto collapse = [&](auto& self, std::uint32_t index) -> std::uint32_t {
        const auto at = std::uint32_t(m_nodes.size());
        m_nodes.emplace_back();
        std::array<std::uint32_t, 4> slots{};
        int n = 0;
        if (binary[index].count > 0) {
            slots[n++] = index; // a root that is a leaf
        } else {
            slots[n++] = binary[index].first;
            slots[n++] = binary[index].right;
            while (n < 4) {
                int widest = -1;
                float area = -1;
                for (int i = 0; i < n; ++i)
                    if (binary[slots[i]].count == 0 && binary[slots[i]].bounds.area() > area) {
                        widest = i;
                        area = binary[slots[i]].bounds.area();
                    }
                if (widest < 0)
                    break;
                const BinaryNode& open = binary[slots[widest]];
                slots[widest] = open.first;
                slots[n++] = open.right;
            }
        }
        Node node{};
        node.children = std::uint32_t(n);
        for (int i = 0; i < n; ++i) {
            const BinaryNode& child = binary[slots[i]];
            for (int axis = 0; axis < 3; ++axis) {
                node.lo[axis][i] = child.bounds.lo[axis];
                node.hi[axis][i] = child.bounds.hi[axis];
            }
            // A leaf keeps its binary node until its triangles are packed below.
            node.count[i] = child.count > 0 ? 1 : 0;
            node.child[i] = child.count > 0 ? slots[i] : self(self, slots[i]);
        }
        m_nodes[at] = node;
        return at;
    };
    collapse(collapse, 0);

    // Each leaf's triangles into packs of four, in the nodes' order.
    std::size_t packs = 0;
    for (const Node& node : m_nodes)
        for (std::uint32_t slot = 0; slot < node.children; ++slot)
            if (node.count[slot] > 0)
                packs += (binary[node.child[slot]].count + 3u) / 4;
    m_packs.reserve(packs);
    for (Node& node : m_nodes) {
        for (std::uint32_t slot = 0; slot < node.children; ++slot) {
            if (node.count[slot] == 0)
                continue;
            const BinaryNode& leaf = binary[node.child[slot]];
            const std::uint32_t first = leaf.first, end = first + leaf.count;
            node.child[slot] = std::uint32_t(m_packs.size());
            node.count[slot] = std::uint16_t((end - first + 3) / 4);
            for (std::uint32_t i = first; i < end; i += 4) {
                TrianglePack& pack = m_packs.emplace_back();
                pack.count = std::min(4u, end - i);
                for (std::uint32_t lane = 0; lane < pack.count; ++lane) {
                    const std::uint32_t triangle = order[i + lane];
                    const auto m = std::uint32_t(
                        std::upper_bound(meshStart.begin(), meshStart.end(), triangle) -
                        meshStart.begin() - 1);
                    const Mesh& mesh = scene.meshes[m];
                    const auto& t = mesh.triangles[triangle - meshStart[m]];
                    for (int v = 0; v < 3; ++v)
                        for (int axis = 0; axis < 3; ++axis)
                            pack.corner[v][axis][lane] = mesh.positions[t[v]][axis];
                    pack.mesh[lane] = std::int32_t(m);
                    pack.index[lane] = triangle - meshStart[m];
                    pack.cutOut |= std::uint32_t(m_cutOuts.cutsOut(std::int32_t(m))) << lane;
                }
            }
        }
    }
}

template <bool anyHit>
std::optional<Hit> Bvh::traverse(const Ray& ray, float tMin, float tMax) const {
    if (m_packs.empty())
        return std::nullopt;
    const ShearedRay sheared(ray);
    const Vector3 inverse = 1.0f / ray.direction;
    const Floats ox(ray.origin.x), oy(ray.origin.y), oz(ray.origin.z);
    const Floats ix(inverse.x), iy(inverse.y), iz(inverse.z);
    const Floats lane = laneNumbers();
    std::optional<Hit> best;
    std::uint64_t bestKey = 0; // mesh, then triangle: which of equally near hits is taken
    struct Entry {
        std::uint32_t index; // a node, or a leaf's first triangle
        std::uint32_t count; // a leaf's triangles; 0 for a node
        float tEnter;
    } stack[kStackSize];
    int top = 0;
    stack[top++] = {0, 0, tMin};
    while (top > 0) {
        const Entry entry = stack[--top];
        if (entry.tEnter > tMax) // a nearer hit was found since this box was pushed
            continue;
        if (entry.count > 0) {
            for (std::uint32_t p = entry.index; p < entry.index + entry.count; ++p) {
                const TrianglePack& pack = m_packs[p];
                // Past the first hit, an equally near one is still looked at, for the tie rule.
                const float limit =
                    best ? std::nextafter(tMax, std::numeric_limits<float>::infinity()) : tMax;
                PackHits hits;
                const int found = intersectPack(sheared, pack, tMin, limit, hits);
                for (int i = 0; i < 4 && found; ++i) {
                    if (!(found >> i & 1))
                        continue;
                    const float t = hits.t[i];
                    const std::uint64_t key =
                        std::uint64_t(std::uint32_t(pack.mesh[i])) << 32 | pack.index[i];
                    if (best && (t > best->t || (t == best->t && key > bestKey)))
                        continue;
                    const glm::vec3 bary(hits.u[i], hits.v[i], hits.w[i]);
                    if ((pack.cutOut >> i & 1) && m_cutOuts.hole(pack.mesh[i], pack.index[i], bary))
                        continue;
                    best = Hit{t, bary, pack.mesh[i], pack.index[i]};
                    bestKey = key;
                    if (anyHit)
                        return best;
                    tMax = t;
                }
            }
            continue;
        }
        // The slab test (Kay & Kajiya 1986) on the node's four boxes at once.
        const Node& node = m_nodes[entry.index];
        const Floats x0 = (Floats(node.lo[0], stdx::element_aligned) - ox) * ix;
        const Floats x1 = (Floats(node.hi[0], stdx::element_aligned) - ox) * ix;
        const Floats y0 = (Floats(node.lo[1], stdx::element_aligned) - oy) * iy;
        const Floats y1 = (Floats(node.hi[1], stdx::element_aligned) - oy) * iy;
        const Floats z0 = (Floats(node.lo[2], stdx::element_aligned) - oz) * iz;
        const Floats z1 = (Floats(node.hi[2], stdx::element_aligned) - oz) * iz;
        const Floats near = stdx::max(stdx::max(stdx::min(x0, x1), stdx::min(y0, y1)),
                                      stdx::max(stdx::min(z0, z1), Floats(tMin)));
        const Floats far = stdx::min(stdx::min(stdx::max(x0, x1), stdx::max(y0, y1)),
                                     stdx::min(stdx::max(z0, z1), Floats(tMax)));
        const Mask entered = near <= far && lane < Floats(float(node.children));
        if (stdx::none_of(entered))
            continue;
        float nears[4];
        near.copy_to(nears, stdx::element_aligned);
        Entry found[4];
        int n = 0;
        for (int i = 0; i < 4; ++i)
            if (entered[i])
                found[n++] = {node.child[i], node.count[i], nears[i]};
        if (!anyHit) // farthest first onto the stack, so that the nearest is visited first
            for (int i = 1; i < n; ++i)
                for (int j = i; j > 0 && found[j - 1].tEnter < found[j].tEnter; --j)
                    std::swap(found[j - 1], found[j]);
        for (int i = 0; i < n; ++i)
            stack[top++] = found[i];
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
