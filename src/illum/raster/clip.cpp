#include "raster/clip.h"

namespace illum {

namespace {

// Signed distance-like value of p to plane `plane`: >= 0 is inside.
float planeDistance(const Point4& p, int plane, float guard, const DepthPlanes& depth) {
    switch (plane) {
    case 0: return depth.onW ? p.w - depth.near : p.z + p.w;
    case 1: return depth.onW ? depth.far - p.w : p.w - p.z;
    case 2: return guard * p.w + p.x;
    case 3: return guard * p.w - p.x;
    case 4: return guard * p.w + p.y;
    default: return guard * p.w - p.y;
    }
}

ClipVertex cut(const ClipVertex& inside, const ClipVertex& outside, float dInside, float dOutside) {
    float t = dInside / (dInside - dOutside);
    return {inside.position + t * (outside.position - inside.position),
            inside.bary + t * (outside.bary - inside.bary)};
}

} // namespace

unsigned outcode(Point4 p, const DepthPlanes& depth) {
    return unsigned(p.x < -p.w) | unsigned(p.x > p.w) << 1 | unsigned(p.y < -p.w) << 2 |
           unsigned(p.y > p.w) << 3 | unsigned(planeDistance(p, 0, 0, depth) < 0) << 4 |
           unsigned(planeDistance(p, 1, 0, depth) < 0) << 5;
}

unsigned clipCode(Point4 p, float guard, const DepthPlanes& depth) {
    unsigned code = outcode(p, depth);
    for (int plane = 2; plane < 6; ++plane)
        code |= unsigned(planeDistance(p, plane, guard, depth) < 0) << (4 + plane);
    return code;
}

bool needsClipping(const Point4& a, const Point4& b, const Point4& c, float guard,
                   const DepthPlanes& depth) {
    for (int plane = 0; plane < 6; ++plane)
        if (planeDistance(a, plane, guard, depth) < 0 ||
            planeDistance(b, plane, guard, depth) < 0 || planeDistance(c, plane, guard, depth) < 0)
            return true;
    return false;
}

int clipTriangle(const std::array<ClipVertex, 3>& triangle, float guard, const DepthPlanes& depth,
                 ClippedPolygon& out) {
    ClippedPolygon buffer;
    ClipVertex* from = out.data();
    ClipVertex* to = buffer.data();
    int count = 3;
    std::copy(triangle.begin(), triangle.end(), from);
    for (int plane = 0; plane < 6 && count > 0; ++plane) {
        int kept = 0;
        for (int i = 0; i < count; ++i) {
            const ClipVertex& a = from[i];
            const ClipVertex& b = from[(i + 1) % count];
            float da = planeDistance(a.position, plane, guard, depth);
            float db = planeDistance(b.position, plane, guard, depth);
            if (da >= 0)
                to[kept++] = a;
            if (da >= 0 && db < 0)
                to[kept++] = cut(a, b, da, db);
            else if (da < 0 && db >= 0)
                to[kept++] = cut(b, a, db, da);
        }
        count = kept;
        std::swap(from, to);
    }
    if (from != out.data())
        std::copy(from, from + count, out.data());
    return count;
}

} // namespace illum
