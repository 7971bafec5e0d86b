#include "ray/bvh_build.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <experimental/simd>
#include <limits>

#include "core/bounds.h"
#include "core/parallel.h"

namespace illum {

namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kLeafSize = 4;
constexpr int kMaxDepth = 60;
constexpr int kHalvings = 24;
// The build splits the top levels on one thread, then builds the (up to) 2^kParallelDepth
// subtrees below them in parallel, each on its own range of triangles.
constexpr int kParallelDepth = 4;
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
static_assert(offsetof(Reference, centroid) == sizeof(Bounds) &&
                  offsetof(Reference, triangle) == sizeof(Bounds) + sizeof(Point3),
              "RangeBounds::grow reads a reference's rows four floats at a time");

namespace stdx = std::experimental;
using Lanes = stdx::simd<float, stdx::simd_abi::deduce_t<float, 4>>;

// A box as two rows of four lanes, x, y, z and one never read, so that growing it is one min and
// one max (Bounds grows a coordinate at a time). The same values as Bounds: min and max are exact.
struct LaneBox {
    Lanes lo = 1e30f, hi = -1e30f;
    [[gnu::always_inline]] void grow(const Lanes& l, const Lanes& h) {
        lo = stdx::min(lo, l);
        hi = stdx::max(hi, h);
    }
    [[gnu::always_inline]] void grow(const LaneBox& b) { grow(b.lo, b.hi); }
    // Bounds::area()'s equation, in its order.
    [[gnu::always_inline]] float area() const {
        const Lanes d = stdx::max(hi - lo, Lanes(0));
        return 2 * (d[0] * d[1] + d[1] * d[2] + d[2] * d[0]);
    }
    Bounds bounds() const { return {Point3(lo[0], lo[1], lo[2]), Point3(hi[0], hi[1], hi[2])}; }
};

// A range of references' boxes: of their triangles' boxes, and of their centroids.
struct RangeBounds {
    LaneBox box, centroids;
    // Grows both by r's. Its box's rows are read as lanes: lo from its own x, y, z and hi's x; hi
    // from hi's x, y, z and the centroid's x; the centroid from its x, y, z and the triangle's
    // number (Reference lays them out one after the other); the fourth lanes are never read.
    [[gnu::always_inline]] void grow(const Reference& r) {
        box.grow(Lanes(&r.box.lo.x, stdx::element_aligned),
                 Lanes(&r.box.hi.x, stdx::element_aligned));
        const Lanes centroid(&r.centroid.x, stdx::element_aligned);
        centroids.grow(centroid, centroid);
    }
    [[gnu::always_inline]] void grow(const RangeBounds& b) {
        box.grow(b.box);
        centroids.grow(b.centroids);
    }
};

// The bounds of refs[first, first + count).
RangeBounds boundsOf(const LargeVector<Reference>& refs, std::uint32_t first, std::uint32_t count) {
    RangeBounds bounds;
    for (std::uint32_t i = first; i < first + count; ++i)
        bounds.grow(refs[i]);
    return bounds;
}

// A subtree left for the parallel phase: the placeholder node it replaces, its range and the
// range's bounds.
struct Subtree {
    std::uint32_t node, first, count;
    RangeBounds bounds;
};

// How a range splits: where its right half starts (0: it stays a leaf) and each half's bounds.
struct Split {
    std::uint32_t middle = 0;
    std::array<RangeBounds, 2> halves;
};

// The split of refs[first, first + count) at `middle`, its halves' bounds measured.
Split splitAt(const LargeVector<Reference>& refs, std::uint32_t first, std::uint32_t count,
              std::uint32_t middle) {
    return {
        middle,
        {boundsOf(refs, first, middle - first), boundsOf(refs, middle, first + count - middle)}};
}

// Moves the references of refs[first, last) for which `left` holds, `middle - first` of them,
// before the others, in the order that std::partition (libstdc++'s, for random access) leaves:
// the k-th reference before `middle` that belongs after it swaps with the k-th from the end of
// those after it that belong before. Both lists are found without a branch on `left`, whose
// outcome std::partition's branches mispredicted. `misplaced` has a slot for each reference.
template <class Left>
void partitionAt(LargeVector<Reference>& refs, std::uint32_t first, std::uint32_t middle,
                 std::uint32_t last, const Left& left, std::uint32_t* misplaced) {
    std::uint32_t before = 0, after = 0;
    for (std::uint32_t i = first; i < middle; ++i) {
        misplaced[first + before] = i;
        before += left(refs[i]) ? 0 : 1;
    }
    for (std::uint32_t i = last; i-- > middle;) {
        misplaced[middle + after] = i;
        after += left(refs[i]) ? 1 : 0;
    }
    for (std::uint32_t k = 0; k < before; ++k)
        std::swap(refs[misplaced[first + k]], refs[misplaced[middle + k]]);
}

// Binned SAH (Wald 2007) over refs[first, first + count), whose bounds are `range`: partitions
// the range at the cheapest of the kBins - 1 planes along its centroids' longest axis and
// answers where the right half starts, with each half's bounds from its bins, or 0 where the
// range stays a leaf. `misplaced`: partitionAt's.
Split split(LargeVector<Reference>& refs, std::uint32_t first, std::uint32_t count, int depth,
            const RangeBounds& range, std::uint32_t* misplaced) {
    if (count <= kLeafSize || depth >= kMaxDepth)
        return {};
    const Bounds centroidBounds = range.centroids.bounds();
    const Vector3 extent = centroidBounds.hi - centroidBounds.lo;
    const int axis =
        extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
    const std::uint32_t median = first + count / 2;
    // Near the depth limit, halves: then no leaf there holds more than 2^32 / 2^kHalvings
    // triangles, however lopsided the splits above it were.
    if (!(extent[axis] > 0) || depth >= kMaxDepth - kHalvings)
        return splitAt(refs, first, count, median);
    // Cost of a split = area(left) packs(left) + area(right) packs(right), a pack being the
    // four triangles a leaf tests at once.
    auto packs = [](std::uint32_t n) { return float((n + 3) / 4); };
    std::array<RangeBounds, kBins> binBounds;
    std::array<std::uint32_t, kBins> binCount{};
    const float lo = centroidBounds.lo[axis], scale = kBins / extent[axis];
    // (&x)[axis], not Point3's operator[], which GLM answers with a switch.
    auto binOf = [&](const Reference& r) {
        return std::min(kBins - 1, int(((&r.centroid.x)[axis] - lo) * scale));
    };
    // From 64 references, two sets of bins, for even and odd references, merged after:
    // neighbouring references mostly fall in the same bin, and one set makes each grow wait on
    // the last one's store. Below, clearing and merging the second set costs more.
    if (count < 64) {
        for (std::uint32_t i = first; i < first + count; ++i) {
            const int b = binOf(refs[i]);
            ++binCount[b];
            binBounds[b].grow(refs[i]);
        }
    } else {
        std::array<RangeBounds, kBins> oddBounds;
        std::array<std::uint32_t, kBins> oddCount{};
        std::uint32_t i = first;
        for (; i + 1 < first + count; i += 2) {
            const int b = binOf(refs[i]), c = binOf(refs[i + 1]);
            ++binCount[b];
            binBounds[b].grow(refs[i]);
            ++oddCount[c];
            oddBounds[c].grow(refs[i + 1]);
        }
        if (i < first + count) {
            const int b = binOf(refs[i]);
            ++binCount[b];
            binBounds[b].grow(refs[i]);
        }
        for (int b = 0; b < kBins; ++b) {
            binCount[b] += oddCount[b];
            binBounds[b].grow(oddBounds[b]);
        }
    }
    // An empty bin changes neither the box nor the count swept so far: its plane costs what the
    // last one's side did, with no area to take.
    std::array<float, kBins - 1> leftCost{};
    LaneBox left, right;
    std::uint32_t n = 0;
    float leftSide = 0;
    for (int b = 0; b < kBins - 1; ++b) {
        if (binCount[b] > 0) {
            left.grow(binBounds[b].box);
            n += binCount[b];
            leftSide = left.area() * packs(n);
        }
        leftCost[b] = leftSide;
    }
    float bestCost = 1e30f;
    int bestSplit = -1;
    n = 0;
    float rightSide = 0;
    for (int b = kBins - 1; b > 0; --b) {
        if (binCount[b] > 0) {
            right.grow(binBounds[b].box);
            n += binCount[b];
            rightSide = right.area() * packs(n);
        }
        const float cost = leftCost[b - 1] + rightSide;
        if (cost < bestCost) {
            bestCost = cost;
            bestSplit = b;
        }
    }
    // Splitting costs one more box test; a leaf costs a pack test per pack.
    if (bestCost >= range.box.area() * packs(count) && count <= 4 * kLeafSize)
        return {};
    std::uint32_t i = first;
    for (int b = 0; b < bestSplit; ++b)
        i += binCount[b];
    if (i == first || i == first + count)
        return splitAt(refs, first, count, median);
    partitionAt(
        refs, first, i, first + count, [&](const Reference& r) { return binOf(r) < bestSplit; },
        misplaced);
    Split halves{i, {}};
    for (int b = 0; b < kBins; ++b)
        if (binCount[b] > 0)
            halves.halves[b < bestSplit ? 0 : 1].grow(binBounds[b]);
    return halves;
}

// The box a node of references `range` keeps, padded by a hair so that rays grazing a box face,
// where 0 * inf is NaN, stay inside it.
Bounds paddedBox(const RangeBounds& range) {
    const Bounds box = range.box.bounds();
    const Vector3 pad = 1e-6f * (glm::max(glm::abs(box.lo), glm::abs(box.hi)) + Vector3(1e-6f));
    return {box.lo - pad, box.hi + pad};
}

// Builds refs[first, first + count), whose bounds are `range`, into `nodes` as node `index` and
// its descendants (`misplaced`: partitionAt's). With `subtrees`, a node at kParallelDepth is
// left as a placeholder and recorded there instead.
void buildBinary(LargeVector<Reference>& refs, std::uint32_t* misplaced,
                 LargeVector<BinaryNode>& nodes, std::uint32_t index, std::uint32_t first,
                 std::uint32_t count, int depth, const RangeBounds& range,
                 std::vector<Subtree>* subtrees) {
    if (subtrees && depth == kParallelDepth) {
        subtrees->push_back({index, first, count, range});
        return;
    }
    nodes[index].bounds = paddedBox(range);
    const Split halves = split(refs, first, count, depth, range, misplaced);
    if (halves.middle == 0) {
        nodes[index].first = first;
        nodes[index].count = count;
        return;
    }
    const std::uint32_t middle = halves.middle;
    const auto left = std::uint32_t(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[index].first = left;
    nodes[index].right = left + 1;
    buildBinary(refs, misplaced, nodes, left, first, middle - first, depth + 1, halves.halves[0],
                subtrees);
    buildBinary(refs, misplaced, nodes, left + 1, middle, first + count - middle, depth + 1,
                halves.halves[1], subtrees);
}

// The binary tree over `refs`: the top levels on this thread, the subtrees below them on
// `threads` threads (one below `parallelFrom` triangles), each into its own nodes, then appended
// in order, so that the tree is the same for any thread count.
LargeVector<BinaryNode> buildBinary(LargeVector<Reference>& refs, int threads,
                                    std::size_t parallelFrom) {
    LargeVector<BinaryNode> nodes(1);
    std::vector<Subtree> subtrees;
    LargeVector<std::uint32_t> misplaced(refs.size()); // each subtree's range of it its own
    buildBinary(refs, misplaced.data(), nodes, 0, 0, std::uint32_t(refs.size()), 0,
                boundsOf(refs, 0, std::uint32_t(refs.size())), &subtrees);
    std::vector<LargeVector<BinaryNode>> built(subtrees.size());
    const int workers = refs.size() < parallelFrom ? 1 : threads;
    parallelFor(int(subtrees.size()), workers, [&](int s) {
        built[s].reserve(subtrees[s].count); // about 0.8 nodes a triangle
        built[s].resize(1);
        buildBinary(refs, misplaced.data(), built[s], 0, subtrees[s].first, subtrees[s].count,
                    kParallelDepth, subtrees[s].bounds, nullptr);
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

// Each triangle's box, centroid and scene-wide number (meshes in order, then their triangles;
// meshStart[m] is mesh m's first). In lanes, each lane the arithmetic of Bounds::grow and of
// (a + b + c) / 3 on its coordinate.
LargeVector<Reference> referencesOf(const Scene& scene, const std::vector<std::uint32_t>& meshStart,
                                    std::uint32_t count) {
    LargeVector<Reference> refs(count);
    for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
            const auto& t = mesh.triangles[f];
            auto corner = [&](int v) {
                const Point3& p = mesh.positions[t[v]];
                return Lanes([&](int i) { return i < 3 ? p[i] : 0.0f; });
            };
            const Lanes a = corner(0), b = corner(1), c = corner(2);
            LaneBox box;
            box.grow(a, a);
            box.grow(b, b);
            box.grow(c, c);
            const Lanes centroid = (a + b + c) / 3.0f;
            Reference& r = refs[meshStart[m] + f];
            r.box = box.bounds();
            r.centroid = Point3(centroid[0], centroid[1], centroid[2]);
            r.triangle = meshStart[m] + std::uint32_t(f);
        }
    }
    return refs;
}

// How each binary subtree is best cut into the slots of the W-wide node above it (Ylitie,
// Karras & Laine 2017, with the binary tree's leaves kept as they are): by the surface area
// heuristic a W-wide node costs its box's area (the chance that a ray enters it), and the
// cheapest tree is the one whose nodes' areas sum least. For binary node n and j = 1 to W,
// cost(n, j) is the least that n's subtree costs as at most j slots: a leaf, 0; an inner node as
// one slot, the node of its own, area(n) + cut(n, W); as j > 1 slots, the cheaper of that and
// cut(n, j) = min over k of cost(left, k) + cost(right, j - k). The greedy collapse (open the
// widest inner child until there are W) left many nodes of two leaves at the bottom.
template <int W> struct CollapsePlan {
    // slots[n][j - 1]: the slots that the cheapest cut of node n into at most j gives its left
    // and right children; {0, 0} where n is one slot itself. slots[n][W - 1] is the cut of n as
    // a node of its own.
    LargeVector<std::array<std::array<std::uint8_t, 2>, W>> slots;
};

template <int W> CollapsePlan<W> planCollapse(const LargeVector<BinaryNode>& binary) {
    CollapsePlan<W> plan;
    plan.slots.resize(binary.size());
    LargeVector<std::array<float, W>> cost(binary.size());
    // A node's children come after it: each is planned before its parent.
    for (std::size_t n = binary.size(); n-- > 0;) {
        const BinaryNode& node = binary[n];
        if (node.count > 0) {
            cost[n].fill(0);
            plan.slots[n].fill({0, 0});
            continue;
        }
        const std::array<float, W>& left = cost[node.first];
        const std::array<float, W>& right = cost[node.right];
        std::array<float, W + 1> cut{};
        std::array<std::uint8_t, W + 1> leftSlots{};
        // Seeded with k = 1, so that there is a cut however the costs compare: boxes so large
        // that their areas overflow to infinity (or make a NaN) still split.
        for (int j = 2; j <= W; ++j) {
            cut[j] = left[0] + right[j - 2];
            leftSlots[j] = 1;
            for (int k = 2; k < j; ++k)
                if (left[k - 1] + right[j - k - 1] < cut[j]) {
                    cut[j] = left[k - 1] + right[j - k - 1];
                    leftSlots[j] = std::uint8_t(k);
                }
        }
        const float own = node.bounds.area() + cut[W];
        cost[n][0] = own;
        plan.slots[n][0] = {0, 0};
        for (int j = 2; j <= W; ++j) {
            const bool split = cut[j] < own || j == W;
            cost[n][j - 1] = split ? cut[j] : own;
            plan.slots[n][j - 1] =
                split ? std::array<std::uint8_t, 2>{leftSlots[j], std::uint8_t(j - leftSlots[j])}
                      : std::array<std::uint8_t, 2>{0, 0};
        }
    }
    return plan;
}

// Appends to `out` the slots that `plan` cuts binary node `index` into, given at most `j`.
template <int W>
void slotsOf(const LargeVector<BinaryNode>& binary, const CollapsePlan<W>& plan,
             std::uint32_t index, int j, std::array<std::uint32_t, W>& out, int& n) {
    const auto [left, right] = plan.slots[index][j - 1];
    if (left == 0) {
        out[n++] = index;
        return;
    }
    slotsOf<W>(binary, plan, binary[index].first, left, out, n);
    slotsOf<W>(binary, plan, binary[index].right, right, out, n);
}

// The binary nodes that become a W-wide node's children, for binary node `index`, as `plan`
// cuts it. A root that is a leaf is its own only child. Answers how many.
template <int W>
int childrenOf(const LargeVector<BinaryNode>& binary, const CollapsePlan<W>& plan,
               std::uint32_t index, std::array<std::uint32_t, W>& slots) {
    int n = 0;
    if (binary[index].count > 0)
        slots[n++] = index;
    else
        slotsOf<W>(binary, plan, index, W, slots, n);
    return n;
}

// Collapses binary node `index` and its descendants into W-wide nodes appended to `nodes`, as
// `plan` cuts them, and answers the first one's index. A leaf's slot holds its binary node until
// packLeaves.
template <int W>
std::uint32_t collapse(const LargeVector<BinaryNode>& binary, const CollapsePlan<W>& plan,
                       std::uint32_t index, LargeVector<BvhNode<W>>& nodes) {
    const auto at = std::uint32_t(nodes.size());
    nodes.emplace_back();
    std::array<std::uint32_t, W> slots{};
    const int n = childrenOf<W>(binary, plan, index, slots);
    BvhNode<W> node{};
    node.children = std::uint32_t(n);
    for (int i = 0; i < W; ++i) {
        for (int axis = 0; axis < 3; ++axis) {
            node.box[0][axis][i] = std::numeric_limits<float>::infinity();
            node.box[1][axis][i] = -std::numeric_limits<float>::infinity();
        }
    }
    for (int i = 0; i < n; ++i) {
        const BinaryNode& child = binary[slots[i]];
        for (int axis = 0; axis < 3; ++axis) {
            node.box[0][axis][i] = child.bounds.lo[axis];
            node.box[1][axis][i] = child.bounds.hi[axis];
        }
        node.count[i] = child.count > 0 ? 1 : 0;
        node.child[i] = child.count > 0 ? slots[i] : collapse<W>(binary, plan, slots[i], nodes);
    }
    nodes[at] = node;
    return at;
}

// A pack of `count` (1 to 4) triangles, scene-wide numbers triangles[0, count); its unused lanes
// have NaN corners.
BvhPack packOf(const Scene& scene, const std::vector<std::uint32_t>& meshStart,
               const std::uint32_t* triangles, std::uint32_t count) {
    BvhPack pack{};
    for (auto& vertex : pack.corner)
        for (auto& axis : vertex)
            for (float& lane : axis)
                lane = std::numeric_limits<float>::quiet_NaN();
    for (std::uint32_t lane = 0; lane < count; ++lane) {
        const std::uint32_t triangle = triangles[lane];
        const auto m = std::uint32_t(
            std::upper_bound(meshStart.begin(), meshStart.end(), triangle) - meshStart.begin() - 1);
        const Mesh& mesh = scene.meshes[m];
        const auto& t = mesh.triangles[triangle - meshStart[m]];
        for (int v = 0; v < 3; ++v)
            for (int axis = 0; axis < 3; ++axis)
                pack.corner[v][axis][lane] = mesh.positions[t[v]][axis];
        pack.triangle[lane] = triangle;
    }
    return pack;
}

// Each leaf's triangles (`order`: the triangles in the leaves' order) into packs of four, in the
// nodes' order; each leaf slot then names its first pack and counts its packs.
template <int W>
void packLeaves(const Scene& scene, const LargeVector<BinaryNode>& binary,
                const LargeVector<std::uint32_t>& order, BvhTree<W>& tree) {
    std::size_t packs = 0;
    for (const BvhNode<W>& node : tree.nodes)
        for (std::uint32_t slot = 0; slot < node.children; ++slot)
            if (node.count[slot] > 0)
                packs += (binary[node.child[slot]].count + 3u) / 4;
    tree.packs.reserve(packs);
    for (BvhNode<W>& node : tree.nodes) {
        for (std::uint32_t slot = 0; slot < node.children; ++slot) {
            if (node.count[slot] == 0)
                continue;
            const BinaryNode& leaf = binary[node.child[slot]];
            node.child[slot] = std::uint32_t(tree.packs.size());
            node.count[slot] = std::uint16_t((leaf.count + 3) / 4);
            for (std::uint32_t i = 0; i < leaf.count; i += 4)
                tree.packs.push_back(packOf(scene, tree.meshStart, &order[leaf.first + i],
                                            std::min(4u, leaf.count - i)));
        }
    }
}

} // namespace

template <int W> BvhTree<W> buildBvh(const Scene& scene, int threads, std::size_t parallelFrom) {
    BvhTree<W> tree;
    std::uint32_t count = 0;
    for (const Mesh& mesh : scene.meshes) {
        tree.meshStart.push_back(count);
        count += std::uint32_t(mesh.triangles.size());
    }
    if (count == 0)
        return tree;
    LargeVector<BinaryNode> binary;
    LargeVector<std::uint32_t> order(count); // the triangles in the leaves' order
    {
        LargeVector<Reference> refs = referencesOf(scene, tree.meshStart, count);
        binary = buildBinary(refs, threads, parallelFrom);
        for (std::uint32_t i = 0; i < count; ++i)
            order[i] = refs[i].triangle;
    }
    collapse<W>(binary, planCollapse<W>(binary), 0, tree.nodes);
    packLeaves(scene, binary, order, tree);
    return tree;
}

namespace {

// FNV-1a over a value's bytes.
template <class T> void hashInto(std::uint64_t& hash, const T& value) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
    for (std::size_t i = 0; i < sizeof(T); ++i)
        hash = (hash ^ bytes[i]) * 0x100000001b3ull;
}

} // namespace

template <int W> std::uint64_t fingerprintOf(const BvhTree<W>& tree) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (const BvhNode<W>& node : tree.nodes) {
        hashInto(hash, node.box);
        hashInto(hash, node.child);
        hashInto(hash, node.count);
        hashInto(hash, node.children);
    }
    for (const BvhPack& pack : tree.packs) {
        hashInto(hash, pack.corner);
        hashInto(hash, pack.triangle);
    }
    return hash;
}

template BvhTree<4> buildBvh<4>(const Scene&, int, std::size_t);
template BvhTree<8> buildBvh<8>(const Scene&, int, std::size_t);
template std::uint64_t fingerprintOf(const BvhTree<4>&);
template std::uint64_t fingerprintOf(const BvhTree<8>&);

} // namespace illum
