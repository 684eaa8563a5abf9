// Four floats in one register (GCC vector extensions: SSE on x86-64, NEON on ARM), for the per-point passes.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace arsurf::segment {

using V4 = float __attribute__((vector_size(16)));
using M4 = std::int32_t __attribute__((vector_size(16)));  // lane masks: −1 true, 0 false

// Four consecutive points as three lanes of x, y and z.
struct Points4 {
  V4 x, y, z;
  explicit Points4(const Eigen::Vector3f* p)
      : x{p[0].x(), p[1].x(), p[2].x(), p[3].x()}, y{p[0].y(), p[1].y(), p[2].y(), p[3].y()},
        z{p[0].z(), p[1].z(), p[2].z(), p[3].z()} {}
};

inline V4 lanes(float v) { return V4{v, v, v, v}; }
inline V4 lanesMin(V4 a, V4 b) { return a < b ? a : b; }
inline V4 lanesMax(V4 a, V4 b) { return a > b ? a : b; }
inline float horizontalMin(V4 v) { return std::min(std::min(v[0], v[1]), std::min(v[2], v[3])); }
inline float horizontalMax(V4 v) { return std::max(std::max(v[0], v[1]), std::max(v[2], v[3])); }
inline float horizontalSum(V4 v) { return (v[0] + v[1]) + (v[2] + v[3]); }
inline V4 lanesAbs(V4 v) { return v < 0.0f ? -v : v; }
// A mask's lanes as bits 0-3 (one instruction on SSE: extracting the lanes one by one costs several).
inline unsigned laneBits(M4 m) {
#if defined(__SSE__)
  return unsigned(_mm_movemask_ps(__m128(m)));
#else
  return unsigned(m[0] & 1) | unsigned(m[1] & 2) | unsigned(m[2] & 4) | unsigned(m[3] & 8);
#endif
}
inline V4 lanesSqrt(V4 v) {
#if defined(__SSE__)
  return V4(_mm_sqrt_ps(__m128(v)));
#else
  return V4{std::sqrt(v[0]), std::sqrt(v[1]), std::sqrt(v[2]), std::sqrt(v[3])};
#endif
}

}  // namespace arsurf::segment
