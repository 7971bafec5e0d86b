// The number types the lighting equation is written over, once: `float` for one point, and
// `Floats`, several points side by side in SIMD lanes (<experimental/simd>), for the rasteriser's
// camera samples. Each helper performs, lane for lane, the float operation its scalar twin does
// (GLM's dot, length and normalize; std::max, std::clamp, std::pow), so a lane's result is the
// scalar result to the bit.
// In: floats or lanes of floats. Out: the same operations on either.
#pragma once

#include <algorithm>
#include <cmath>
#include <experimental/simd>
#include <type_traits>

#include "core/types.h"
#include "raster/sample_lanes.h"

namespace illum {

namespace stdx = std::experimental;

// The machine's own width (4 lanes with SSE2, 16 with AVX-512), whose operations GCC inlines; a
// batch of kLanes samples (a multiple of it at any width) is lit kLanes / Floats::size()
// registers at a time.
using Floats = stdx::native_simd<float>;
using FloatMask = stdx::native_simd_mask<float>;
static_assert(kLanes % Floats::size() == 0);

/// A 3-vector of F: glm::vec3 for F = float, eight of them side by side for F = Floats.
template <class F> struct Vec3 {
    F x, y, z;
    Vec3() = default;
    Vec3(F a, F b, F c) : x(a), y(b), z(c) {}
    explicit Vec3(glm::vec3 v) : x(v.x), y(v.y), z(v.z) {}
};
template <class F> Vec3<F> operator+(const Vec3<F>& a, const Vec3<F>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class F> Vec3<F> operator-(const Vec3<F>& a, const Vec3<F>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class F> Vec3<F> operator-(const Vec3<F>& a) {
    return {-a.x, -a.y, -a.z};
}
template <class F> Vec3<F> operator*(F s, const Vec3<F>& a) {
    return {s * a.x, s * a.y, s * a.z};
}
template <class F> Vec3<F> operator*(const Vec3<F>& a, F s) {
    return {a.x * s, a.y * s, a.z * s};
}
/// Channel by channel, as GLM multiplies colours: (x x', y y', z z').
template <class F> Vec3<F> operator*(const Vec3<F>& a, const Vec3<F>& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
template <class F> Vec3<F> operator/(const Vec3<F>& a, F s) {
    return {a.x / s, a.y / s, a.z / s};
}
/// GLM's dot: (x x' + y y') + z z'.
template <class F> F dot(const Vec3<F>& a, const Vec3<F>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class F> F length(const Vec3<F>& a) {
    using std::sqrt;
    return sqrt(dot(a, a));
}
/// GLM's normalize: v times 1 / sqrt(v.v).
template <class F> Vec3<F> normalize(const Vec3<F>& a) {
    using std::sqrt;
    return a * (F(1) / sqrt(dot(a, a)));
}

inline glm::vec3 toGlm(const Vec3<float>& v) {
    return {v.x, v.y, v.z};
}

/// The colour of F: Colour (GLM's) for one point, a Vec3 of lanes (r, g, b in x, y, z) for
/// Floats; the equation's colour functions take either.
template <class F> using RgbOf = std::conditional_t<std::is_same_v<F, float>, Colour, Vec3<F>>;

/// c ? a : b, for a bool or a lane mask.
inline float select(bool c, float a, float b) {
    return c ? a : b;
}
inline Floats select(const FloatMask& c, const Floats& a, const Floats& b) {
    Floats out = b;
    stdx::where(c, out) = a;
    return out;
}
/// std::max(a, b) = a < b ? b : a, NaN included.
template <class F> F maxOf(const F& a, const F& b) {
    return select(a < b, b, a);
}
/// std::clamp(v, lo, hi) = v < lo ? lo : (hi < v ? hi : v).
template <class F> F clampOf(const F& v, float lo, float hi) {
    return select(v < F(lo), F(lo), select(F(hi) < v, F(hi), v));
}
/// std::pow, lane by lane: the scalar's result to the bit.
inline float powOf(float x, float n) {
    return std::pow(x, n);
}
inline Floats powOf(const Floats& x, float n) {
    return Floats([&](auto i) { return std::pow(float(x[i]), n); });
}

} // namespace illum
