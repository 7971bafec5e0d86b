#include "ray/bvh.h"

#include <algorithm>
#include <cmath>
#include <experimental/simd>
#include <limits>

#include "ray/bvh_build.h"

namespace illum {

namespace {

namespace stdx = std::experimental;
// One lane per child of a node, or per triangle of a pack: the machine's own 4-wide type, whose
// operations GCC inlines (fixed_size's it calls out of line).
using Floats = stdx::simd<float, stdx::simd_abi::deduce_t<float, 4>>;
using Mask = Floats::mask_type;
static_assert(Floats::size() == 4);

// The tree is at most 60 deep (the build's limit), and a 4-wide node pushes at most 3 entries
// more than it pops.
constexpr int kStackSize = 3 * 60 + 4;

// Bit i set where lane i of `mask` is (GCC's extension of the simd TS; one movemask).
int bitsOf(const Mask& mask) {
    return int(mask.__to_bitset().to_ulong());
}

// A ray prepared for the slab test (Kay & Kajiya 1986): its origin and inverse direction in
// every lane, and for each axis the side of a box (BvhNode::box[side]) the ray enters by, so
// that the test needs no min / max to order each slab's two distances.
struct SlabRay {
    Floats origin[3], inverse[3];
    int nearSide[3];
    explicit SlabRay(const Ray& ray) {
        const Vector3 inverseDirection = 1.0f / ray.direction;
        for (int axis = 0; axis < 3; ++axis) {
            origin[axis] = Floats(ray.origin[axis]);
            inverse[axis] = Floats(inverseDirection[axis]);
            // A direction of -0 gives -inf, which enters by the high side.
            nearSide[axis] = std::signbit(inverseDirection[axis]) ? 1 : 0;
        }
    }
};

// The children of `node` that the ray enters with t in [tMin, tMax], as bits; `near` gets each
// child's entry distance. A slot not in use has an empty box, which no ray enters. Inlined into
// the traversal, as the pack test is (GCC would call both, once per node and pack).
[[gnu::always_inline]] inline int enteredChildren(const BvhNode& node, const SlabRay& r, float tMin,
                                                  float tMax, Floats& near) {
    auto distance = [&](int side, int axis) {
        return (Floats(node.box[side][axis], stdx::vector_aligned) - r.origin[axis]) *
               r.inverse[axis];
    };
    const int nx = r.nearSide[0], ny = r.nearSide[1], nz = r.nearSide[2];
    near = stdx::max(stdx::max(distance(nx, 0), distance(ny, 1)),
                     stdx::max(distance(nz, 2), Floats(tMin)));
    const Floats far = stdx::min(stdx::min(distance(1 - nx, 0), distance(1 - ny, 1)),
                                 stdx::min(distance(1 - nz, 2), Floats(tMax)));
    return bitsOf(near <= far);
}

// A pack's hits, lane by lane: t and the barycentrics (weights of corners a, b, c).
struct PackHits {
    float t[4], u[4], v[4], w[4];
};

// The watertight test (ray/ray.h's intersectTriangle) on a pack's four triangles at once: lane
// for lane the same float operations in the same order, so that each lane's answer is the
// scalar test's to the bit; a lane where an edge function is exactly zero takes the scalar test
// itself, for its redo in double. A lane not in use has NaN corners: no comparison holds there.
// Answers a bit per lane hit with t in (tMin, tMax); `out` gets their t and, with `weights`, their
// barycentrics.
[[gnu::always_inline]] inline int intersectPack(const ShearedRay& r, const BvhPack& pack,
                                                float tMin, float tMax, bool weights,
                                                PackHits& out) {
    auto load = [&](int vertex, int axis) {
        return Floats(pack.corner[vertex][axis], stdx::vector_aligned);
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
    const Mask edge = u == zero || v == zero || w == zero;
    const Mask outside = (u < zero || v < zero || w < zero) && (u > zero || v > zero || w > zero);
    const Floats det = u + v + w;
    const Floats t = (u * sz * z[0] + v * sz * z[1] + w * sz * z[2]) / det;
    const Mask hit = !edge && !outside && det != zero && t > Floats(tMin) && t < Floats(tMax);
    int bits = bitsOf(hit);
    if (bits) {
        t.copy_to(out.t, stdx::element_aligned);
        if (weights) {
            (u / det).copy_to(out.u, stdx::element_aligned);
            (v / det).copy_to(out.v, stdx::element_aligned);
            (w / det).copy_to(out.w, stdx::element_aligned);
        }
    }
    for (int edges = bitsOf(edge); edges; edges &= edges - 1) {
        const int lane = __builtin_ctz(unsigned(edges));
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
    return bits;
}

// What the traversal's stack holds: a node, or a leaf's packs, and where the ray enters it.
struct Entry {
    std::uint32_t index; // a node, or a leaf's first pack
    std::uint32_t count; // a leaf's packs; 0 for a node
    float tEnter;
};

} // namespace

Bvh::Bvh(const Scene& scene, int threads) : m_tree(buildBvh(scene, threads)), m_cutOuts(scene) {
    m_triangleCount = scene.triangleCount();
}

template <bool anyHit>
std::optional<Hit> Bvh::traverse(const Ray& ray, float tMin, float tMax) const {
    if (m_tree.packs.empty())
        return std::nullopt;
    const ShearedRay sheared(ray);
    const SlabRay slab(ray);
    const std::vector<std::uint32_t>& meshStart = m_tree.meshStart;
    auto meshOf = [&](std::uint32_t triangle) {
        return std::int32_t(std::upper_bound(meshStart.begin(), meshStart.end(), triangle) -
                            meshStart.begin() - 1);
    };
    const bool cutOuts = m_cutOuts.any();
    const bool weights = !anyHit || cutOuts; // a shadow ray needs a hit's weights for holes only
    // The nearest hit so far; its scene-wide triangle number decides between equally near ones.
    bool found = false;
    float bestT = 0;
    glm::vec3 bestBary{};
    std::uint32_t bestTriangle = 0;

    Entry stack[kStackSize];
    int top = 0;
    Entry current{0, 0, tMin};
    for (;;) {
        if (current.count == 0) {
            const BvhNode& node = m_tree.nodes[current.index];
            Floats near;
            int entered = enteredChildren(node, slab, tMin, tMax, near);
            if (entered) {
                alignas(16) float nears[4];
                near.copy_to(nears, stdx::vector_aligned);
                auto entry = [&](int i) { return Entry{node.child[i], node.count[i], nears[i]}; };
                int i = __builtin_ctz(unsigned(entered));
                entered &= entered - 1;
                current = entry(i);
                if (!entered)
                    continue; // one child: no stack, no ordering
                if (anyHit) { // the rest in stored order, no ordering work
                    for (; entered; entered &= entered - 1)
                        stack[top++] = entry(__builtin_ctz(unsigned(entered)));
                    continue;
                }
                // Nearest hit: visit the nearest child next and push the others farthest first,
                // ordering only the children entered.
                Entry more[4];
                int n = 0;
                more[n++] = current;
                for (; entered; entered &= entered - 1)
                    more[n++] = entry(__builtin_ctz(unsigned(entered)));
                for (int a = 1; a < n; ++a)
                    for (int b = a; b > 0 && more[b - 1].tEnter < more[b].tEnter; --b)
                        std::swap(more[b - 1], more[b]);
                for (int a = 0; a < n - 1; ++a)
                    stack[top++] = more[a];
                current = more[n - 1];
                continue;
            }
        } else {
            // Past the first hit, an equally near one is still looked at, for the tie rule.
            const float limit =
                found ? std::nextafter(tMax, std::numeric_limits<float>::infinity()) : tMax;
            for (std::uint32_t p = current.index; p < current.index + current.count; ++p) {
                const BvhPack& pack = m_tree.packs[p];
                PackHits hits;
                for (int bits = intersectPack(sheared, pack, tMin, limit, weights, hits); bits;
                     bits &= bits - 1) {
                    const int i = __builtin_ctz(unsigned(bits));
                    const float t = hits.t[i];
                    const std::uint32_t triangle = pack.triangle[i];
                    if (found && (t > bestT || (t == bestT && triangle > bestTriangle)))
                        continue;
                    const glm::vec3 bary(hits.u[i], hits.v[i], hits.w[i]);
                    if (cutOuts) {
                        const std::int32_t mesh = meshOf(triangle);
                        if (m_cutOuts.cutsOut(mesh) &&
                            m_cutOuts.hole(mesh, triangle - meshStart[std::size_t(mesh)], bary))
                            continue;
                    }
                    found = true;
                    bestT = t;
                    bestBary = bary;
                    bestTriangle = triangle;
                    if (anyHit)
                        return Hit{t, bary, 0, 0}; // whether, not which
                    tMax = t;
                }
            }
        }
        // The next entry that a nearer hit has not ruled out since it was pushed.
        do {
            if (top == 0) {
                if (!found)
                    return std::nullopt;
                const std::int32_t mesh = meshOf(bestTriangle);
                return Hit{bestT, bestBary, mesh, bestTriangle - meshStart[std::size_t(mesh)]};
            }
            current = stack[--top];
        } while (current.tEnter > tMax);
    }
}

std::optional<Hit> Bvh::intersect(const Ray& ray, float tMin, float tMax) const {
    return traverse<false>(ray, tMin, tMax);
}

bool Bvh::occluded(const Ray& ray, float tMin, float tMax) const {
    return traverse<true>(ray, tMin, tMax).has_value();
}

} // namespace illum
