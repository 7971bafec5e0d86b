// Compiled once per instruction set (cmake/isa.cmake): ILLUM_ISA_NAMESPACE is its namespace.
#include "ray/bvh_traverse.h"

#include <experimental/simd>

namespace illum::ILLUM_ISA_NAMESPACE {

namespace {

namespace stdx = std::experimental;
// W floats side by side: one lane per child of a node (W = 4 or 8), or per triangle of a pack
// (4). deduce_t picks the machine's own vectors where they are that wide (SSE2's 4, AVX2's 8),
// whose operations GCC inlines.
template <int W> using Floats = stdx::simd<float, stdx::simd_abi::deduce_t<float, W>>;
using Pack4 = Floats<4>;
using Mask4 = Pack4::mask_type;
using Doubles4 = stdx::simd<double, stdx::simd_abi::deduce_t<double, 4>>;

// The tree is at most 60 deep (the build's limit), and a W-wide node pushes at most W - 1
// entries more than it pops.
template <int W> constexpr int kStackSize = (W - 1) * 60 + W;

// Bit i set where lane i of `mask` is (GCC's extension of the simd TS; one movemask). Its
// std::bitset is inlined away: the IsaSymbols test fails where the variant's object keeps a copy
// of std::bitset's functions, which baseline code instantiates too (core/isa.h). A loop over the
// lanes instead makes the walk about a fifth slower (docs/performance.md).
template <class M> [[gnu::always_inline]] inline int bitsOf(const M& mask) {
    return int(mask.__to_bitset().to_ulong());
}

int lowestBit(int bits) {
    return __builtin_ctz(unsigned(bits));
}

// A ray prepared for the slab test (Kay & Kajiya 1986): its inverse direction and its origin
// times it in every lane, so that a plane's distance is one multiply-subtract, box x inverse -
// origin x inverse (fused under AVX2 with FMA, Embree's form; the baseline rounds the product
// first), and for each axis the side of a box (BvhNode::box[side]) the ray enters by, so that
// the test needs no min / max to order each slab's two distances. A direction component smaller
// than 2^-60 (zero included) is taken as 2^-60 of its sign, so that a ray parallel to a slab
// gets distances of about +-2^60 x its offset from the planes, never inf x 0 or inf - inf.
// The boxes are padded by about 8 ulp of their coordinates (ray/bvh_build.cpp), more than the
// difference between this form's rounding and (box - origin) x inverse's where the ray's origin
// is within a few times the box's coordinates; the pack test, exact, decides every hit.
template <int W> struct SlabRay {
    Floats<W> inverse[3], originOffset[3]; // 1 / direction, -origin / direction
    int nearSide[3];
    explicit SlabRay(const BvhQuery& q) {
        constexpr float kSmallest = 0x1p-60f;
        for (int axis = 0; axis < 3; ++axis) {
            const float d = q.direction[axis];
            const float inverseDirection =
                1.0f / (__builtin_fabsf(d) < kSmallest ? __builtin_copysignf(kSmallest, d) : d);
            inverse[axis] = Floats<W>(inverseDirection);
            originOffset[axis] = Floats<W>(-(q.origin[axis] * inverseDirection));
            // A direction of -0 gives -2^60, which enters by the high side.
            nearSide[axis] = __builtin_signbit(inverseDirection) ? 1 : 0;
        }
    }
};

// box x inverse + originOffset: one plane's distances along the ray (SlabRay).
template <class F>
[[gnu::always_inline]] inline F planeDistance(const F& box, const F& inverse,
                                              const F& originOffset) {
#ifdef __FMA__
    return stdx::fma(box, inverse, originOffset);
#else
    return box * inverse + originOffset;
#endif
}

// The children of `node` that the ray enters with t in [tMin, tMax], as bits; `near` gets each
// child's entry distance. A slot not in use has an empty box, which no ray enters. Inlined into
// the traversal, as the pack test is (GCC would call both, once per node and pack).
template <int W>
[[gnu::always_inline]] inline int enteredChildren(const BvhNode<W>& node, const SlabRay<W>& r,
                                                  float tMin, float tMax, Floats<W>& near) {
    auto distance = [&](int side, int axis) {
        return planeDistance(Floats<W>(node.box[side][axis], stdx::vector_aligned), r.inverse[axis],
                             r.originOffset[axis]);
    };
    const int nx = r.nearSide[0], ny = r.nearSide[1], nz = r.nearSide[2];
    near = stdx::max(stdx::max(distance(nx, 0), distance(ny, 1)),
                     stdx::max(distance(nz, 2), Floats<W>(tMin)));
    const Floats<W> far = stdx::min(stdx::min(distance(1 - nx, 0), distance(1 - ny, 1)),
                                    stdx::min(distance(1 - nz, 2), Floats<W>(tMax)));
    return bitsOf(near <= far);
}

// A pack's hits, lane by lane: t and the barycentrics (weights of corners a, b, c).
struct PackHits {
    float t[4], u[4], v[4], w[4];
};

// The edge functions u, v and w of a pack's four triangles redone in double, as the scalar test
// redoes them where one is exactly zero: double(cx) * by - double(cy) * bx and so on, each
// product exact, the difference rounded once in double and once to float.
[[gnu::always_inline]] inline void redoInDouble(const Pack4 (&x)[3], const Pack4 (&y)[3], Pack4& u,
                                                Pack4& v, Pack4& w) {
    auto wide = [](const Pack4& f) { return stdx::static_simd_cast<Doubles4>(f); };
    auto cross = [&](int a, int b) {
        return stdx::static_simd_cast<Pack4>(wide(x[a]) * wide(y[b]) - wide(y[a]) * wide(x[b]));
    };
    u = cross(2, 1);
    v = cross(0, 2);
    w = cross(1, 0);
}

// The watertight test (ray/ray.h's intersectTriangle) on a pack's four triangles at once: lane
// for lane the same float operations in the same order, and in a lane where an edge function is
// exactly zero the same redo in double, so that each lane's answer is the scalar test's to the
// bit. A lane not in use has NaN corners: no comparison holds there. Answers a bit per lane hit
// with t in (tMin, tMax); `out` gets their t and, with `weights`, their barycentrics.
[[gnu::always_inline]] inline int intersectPack(const ShearedRay& r, const BvhPack& pack,
                                                float tMin, float tMax, bool weights,
                                                PackHits& out) {
    auto load = [&](int vertex, int axis) {
        return Pack4(pack.corner[vertex][axis], stdx::vector_aligned);
    };
    const float o[3] = {r.origin.x, r.origin.y, r.origin.z};
    const Pack4 ox(o[r.kx]), oy(o[r.ky]), oz(o[r.kz]);
    const Pack4 sx(r.sx), sy(r.sy), sz(r.sz), zero(0);
    Pack4 x[3], y[3], z[3];
    for (int v = 0; v < 3; ++v) {
        z[v] = load(v, r.kz) - oz;
        x[v] = (load(v, r.kx) - ox) - sx * z[v];
        y[v] = (load(v, r.ky) - oy) - sy * z[v];
    }
    Pack4 u = x[2] * y[1] - y[2] * x[1];
    Pack4 v = x[0] * y[2] - y[0] * x[2];
    Pack4 w = x[1] * y[0] - y[1] * x[0];
    const Mask4 edge = u == zero || v == zero || w == zero;
    if (stdx::any_of(edge)) [[unlikely]] {
        Pack4 ud, vd, wd;
        redoInDouble(x, y, ud, vd, wd);
        stdx::where(edge, u) = ud;
        stdx::where(edge, v) = vd;
        stdx::where(edge, w) = wd;
    }
    const Mask4 outside = (u < zero || v < zero || w < zero) && (u > zero || v > zero || w > zero);
    const Pack4 det = u + v + w;
    const Pack4 t = (u * sz * z[0] + v * sz * z[1] + w * sz * z[2]) / det;
    const int bits = bitsOf(!outside && det != zero && t > Pack4(tMin) && t < Pack4(tMax));
    if (bits) {
        t.copy_to(out.t, stdx::element_aligned);
        if (weights) {
            (u / det).copy_to(out.u, stdx::element_aligned);
            (v / det).copy_to(out.v, stdx::element_aligned);
            (w / det).copy_to(out.w, stdx::element_aligned);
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

// Orders entries farthest first (insertion sort, stable: there are at most W).
[[gnu::always_inline]] inline void sortFarthestFirst(Entry* entries, int n) {
    for (int a = 1; a < n; ++a)
        for (int b = a; b > 0 && entries[b - 1].tEnter < entries[b].tEnter; --b) {
            const Entry swap = entries[b - 1];
            entries[b - 1] = entries[b];
            entries[b] = swap;
        }
}

// Asks for the cache lines of what `entry` names (a node, or a leaf's first pack) before the walk
// reaches it, so that the children a nearest-hit walk pushes load side by side rather than one
// miss at a time (a tenth less time on the bunny and the 1M sphere; for shadow rays, which
// mostly stop before they pop what they pushed, no gain).
template <int W>
[[gnu::always_inline]] inline void prefetch(const BvhArrays<W>& tree, const Entry& entry) {
    const char* at = entry.count == 0 ? reinterpret_cast<const char*>(tree.nodes + entry.index)
                                      : reinterpret_cast<const char*>(tree.packs + entry.index);
    const int bytes = entry.count == 0 ? int(sizeof(BvhNode<W>)) : int(sizeof(BvhPack));
    for (int line = 0; line < bytes; line += 64)
        __builtin_prefetch(at + line);
}

// The next entry to visit among the children of `node` whose bits `entered` holds (not 0), the
// others pushed onto the stack. For a nearest hit: the nearest next and the others farthest
// first, prefetched. For any hit, no sorting: the children the ray enters past tMin before those
// it starts in (entered at tMin): next the first of the former in stored order, the rest pushed
// so that they pop the former first, each group last stored first. A shadow ray leaves a surface,
// and the boxes around its origin hold that surface, which tMin's offset excludes; what occludes it
// lies farther along.
template <int W, bool anyHit>
[[gnu::always_inline]] inline Entry visitChildren(const BvhArrays<W>& tree, const BvhNode<W>& node,
                                                  int entered, const Floats<W>& near, float tMin,
                                                  Entry* stack, int& top) {
    alignas(32) float nears[W];
    near.copy_to(nears, stdx::vector_aligned);
    auto entry = [&](int i) { return Entry{node.child[i], node.count[i], nears[i]}; };
    if (anyHit) {
        const int later = entered & bitsOf(near > Floats<W>(tMin));
        const int next = lowestBit(later ? later : entered);
        const int others = entered & ~(1 << next);
        for (int start = others & ~later; start; start &= start - 1)
            stack[top++] = entry(lowestBit(start));
        for (int rest = others & later; rest; rest &= rest - 1)
            stack[top++] = entry(lowestBit(rest));
        return entry(next);
    }
    const Entry first = entry(lowestBit(entered));
    entered &= entered - 1;
    if (!entered)
        return first; // one child: no stack, no ordering
    Entry more[W];
    int n = 0;
    more[n++] = first;
    for (; entered; entered &= entered - 1)
        more[n++] = entry(lowestBit(entered));
    sortFarthestFirst(more, n);
    for (int a = 0; a < n - 1; ++a) {
        prefetch(tree, more[a]);
        stack[top++] = more[a];
    }
    return more[n - 1];
}

// The nearest hit so far and the interval still open to a nearer one.
struct NearestSoFar {
    bool found = false;
    float tMax;
    RawHit& best;
};

// Tests a leaf's packs against the ray and takes each hit that beats `nearest` (anyHit: answers
// true at the first hit). Past the first hit, an equally near one is still looked at, for the tie
// rule: equally near hits go to the lowest scene-wide triangle number. `holes`: the scene has
// cut-outs (q.cutOuts), whose holes a hit must miss.
template <int W, bool anyHit, bool holes>
[[gnu::always_inline]] inline bool testLeaf(const BvhArrays<W>& tree, const BvhQuery& q,
                                            const Entry& leaf, NearestSoFar& nearest) {
    const bool weights = !anyHit || holes; // a shadow ray needs a hit's weights for holes only
    const float limit =
        nearest.found ? __builtin_nextafterf(nearest.tMax, __builtin_inff()) : nearest.tMax;
    // Answers true at a shadow ray's first hit.
    auto testPack = [&](const BvhPack& pack) __attribute__((always_inline)) {
        PackHits hits;
        for (int bits = intersectPack(*q.sheared, pack, q.tMin, limit, weights, hits); bits;
             bits &= bits - 1) {
            const int i = lowestBit(bits);
            const float t = hits.t[i];
            const std::uint32_t triangle = pack.triangle[i];
            const RawHit& best = nearest.best;
            if (nearest.found && (t > best.t || (t == best.t && triangle > best.triangle)))
                continue;
            if (holes && isHole(*q.cutOuts, tree.meshStart, tree.meshCount, triangle, hits.u[i],
                                hits.v[i], hits.w[i]))
                continue;
            if (anyHit)
                return true; // without cut-outs, hits.u, v and w were never written
            nearest.found = true;
            nearest.best = {t, hits.u[i], hits.v[i], hits.w[i], triangle};
            nearest.tMax = t;
        }
        return false;
    };
    // A leaf is one pack but at the build's depth limit: the first outside the loop over the
    // others, so that GCC does not hoist the pack test's broadcasts to every leaf's start.
    const BvhPack* packs = tree.packs + leaf.index;
    if (testPack(packs[0]))
        return true;
    for (std::uint32_t p = 1; p < leaf.count; ++p)
        if (testPack(packs[p]))
            return true;
    return false;
}

// The nearest hit (anyHit: any hit) in (tMin, tMax), depth first: at a node, the nearest child
// entered next and the others onto the stack, farthest first (anyHit: in no particular order).
// Compiled apart for scenes with and without cut-outs (`holes`), so that the walk of a scene
// without them calls no function at all and keeps the ray in registers throughout.
template <int W, bool anyHit, bool holes>
bool traverse(const BvhArrays<W>& tree, const BvhQuery& q, RawHit& best) {
    const SlabRay<W> slab(q);
    NearestSoFar nearest{false, q.tMax, best};

    Entry stack[kStackSize<W>];
    int top = 0;
    Entry current{0, 0, q.tMin};
    for (;;) {
        if (current.count == 0) [[likely]] { // nodes outnumber leaves on a walk
            Floats<W> near;
            const int entered =
                enteredChildren(tree.nodes[current.index], slab, q.tMin, nearest.tMax, near);
            if (entered) {
                current = visitChildren<W, anyHit>(tree, tree.nodes[current.index], entered, near,
                                                   q.tMin, stack, top);
                continue;
            }
        } else if (testLeaf<W, anyHit, holes>(tree, q, current, nearest)) {
            return true;
        }
        // The next entry that a nearer hit has not ruled out since it was pushed.
        do {
            if (top == 0)
                return nearest.found;
            current = stack[--top];
        } while (current.tEnter > nearest.tMax);
    }
}

// The walk compiled for `q`'s scene: with cut-outs or without.
template <int W, bool anyHit> bool walk(const BvhArrays<W>& tree, const BvhQuery& q, RawHit& hit) {
    if (tree.packCount == 0)
        return false;
    return q.cutOuts ? traverse<W, anyHit, true>(tree, q, hit)
                     : traverse<W, anyHit, false>(tree, q, hit);
}

template <int W> bool intersect(const BvhArrays<W>& tree, const BvhQuery& query, RawHit& hit) {
    return walk<W, false>(tree, query, hit);
}

template <int W> bool occluded(const BvhArrays<W>& tree, const BvhQuery& query) {
    RawHit hit;
    return walk<W, true>(tree, query, hit);
}

} // namespace

const BvhKernels kBvhKernels = {intersect<4>, occluded<4>, intersect<8>, occluded<8>};

} // namespace illum::ILLUM_ISA_NAMESPACE
