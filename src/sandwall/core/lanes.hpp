// Lanes: several contacts computed side by side, one per SIMD lane.
// The contact law is written once, generic over its number type: `double` with
// `Vec3` for one contact, `LaneReal` with `Vec3Lanes` for kLanes contacts at once.
// Every operation on lanes is the same IEEE operation, in the same order, as on one
// double (no FMA contraction anywhere, CMakeLists.txt), so a contact gives the same
// bits whichever way it was computed — and results stay independent of how the
// contact table is split into lane blocks and threads.
// The branches of the scalar law (Coulomb and rolling limits) become masked
// assignments: a lane that is not limited keeps its value untouched.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
// GCC 12 warns, falsely, that the placeholder operand of the AVX-512 square root and
// gather in its own intrinsics header is uninitialised wherever a kernel inlines them.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif
#include <experimental/simd>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "sandwall/core/cache_line_allocator.hpp"
#include "sandwall/core/lane_inline.hpp"
#include "sandwall/core/vec3.hpp"
#include "sandwall/core/vec3_columns.hpp"

namespace sandwall {

namespace stdx = std::experimental;

using LaneReal = stdx::native_simd<double>;
using LaneMask = LaneReal::mask_type;
inline constexpr std::size_t kLanes = LaneReal::size();

struct Vec3Lanes {
  LaneReal x = 0.0;
  LaneReal y = 0.0;
  LaneReal z = 0.0;

  SANDWALL_LANE_INLINE Vec3Lanes& operator+=(const Vec3Lanes& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  SANDWALL_LANE_INLINE Vec3Lanes& operator-=(const Vec3Lanes& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  SANDWALL_LANE_INLINE Vec3Lanes& operator*=(const LaneReal& s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

// The operations of vec3.hpp, term for term.
SANDWALL_LANE_INLINE Vec3Lanes operator+(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
SANDWALL_LANE_INLINE Vec3Lanes operator-(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
SANDWALL_LANE_INLINE Vec3Lanes operator-(const Vec3Lanes& a) { return {-a.x, -a.y, -a.z}; }
SANDWALL_LANE_INLINE Vec3Lanes operator*(const LaneReal& s, const Vec3Lanes& a) { return {s * a.x, s * a.y, s * a.z}; }
SANDWALL_LANE_INLINE Vec3Lanes operator*(const Vec3Lanes& a, const LaneReal& s) { return {s * a.x, s * a.y, s * a.z}; }
SANDWALL_LANE_INLINE LaneReal dot(const Vec3Lanes& a, const Vec3Lanes& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
SANDWALL_LANE_INLINE Vec3Lanes cross(const Vec3Lanes& a, const Vec3Lanes& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
SANDWALL_LANE_INLINE LaneReal norm2(const Vec3Lanes& a) { return dot(a, a); }
SANDWALL_LANE_INLINE Vec3Lanes tangential_part(const Vec3Lanes& v, const Vec3Lanes& n) { return v - dot(v, n) * n; }

// The lane versions of limit_length and limit_magnitude (vec3.hpp).
SANDWALL_LANE_INLINE void limit_length(Vec3Lanes& v, const LaneReal& limit) {
  const LaneReal magnitude2 = norm2(v);
  const LaneMask over = magnitude2 > limit * limit;
  if (stdx::none_of(over)) return;
  const LaneReal scale = limit / stdx::sqrt(magnitude2);
  stdx::where(over, v.x) = v.x * scale;
  stdx::where(over, v.y) = v.y * scale;
  stdx::where(over, v.z) = v.z * scale;
}

SANDWALL_LANE_INLINE void limit_magnitude(LaneReal& value, const LaneReal& limit) {
  stdx::where(stdx::abs(value) > limit, value) = stdx::copysign(limit, value);
}

SANDWALL_LANE_INLINE LaneReal select(const LaneMask& m, const LaneReal& a, const LaneReal& b) {
  LaneReal r = b;
  stdx::where(m, r) = a;
  return r;
}
SANDWALL_LANE_INLINE Vec3Lanes select(const LaneMask& m, const Vec3Lanes& a, const Vec3Lanes& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

// Lanes out of arrays of Vec3 (rows) and per-sphere arrays: element i of the result
// is row index[i], or row i of `rows`. Loads are one gather instruction per
// component with AVX-512, element by element otherwise; stores element by element. The gather's offsets are
// signed 32-bit element counts: rows up to 2³¹/3 ≈ 7e8 spheres (700 GB of state).
#if defined(__AVX512F__)
static_assert(kLanes == 8, "the AVX-512 gathers below fill 8 lanes");
SANDWALL_LANE_INLINE LaneReal gather_lanes(const double* base, const std::uint32_t* index, int stride) {
  const __m256i rows = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(index));
  return LaneReal(_mm512_i32gather_pd(_mm256_mullo_epi32(rows, _mm256_set1_epi32(stride)), base, 8));
}
SANDWALL_LANE_INLINE LaneReal load_strided(const double* base) {
  return LaneReal(_mm512_i32gather_pd(_mm256_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21), base, 8));
}
#else
SANDWALL_LANE_INLINE LaneReal gather_lanes(const double* base, const std::uint32_t* index, int stride) {
  return LaneReal([&](auto i) { return base[std::size_t{index[i]} * stride]; });
}
SANDWALL_LANE_INLINE LaneReal load_strided(const double* base) {
  return LaneReal([&](auto i) { return base[3 * i]; });
}
#endif
// Scattered element by element: measured faster than AVX-512's scatter instruction.
SANDWALL_LANE_INLINE void store_strided(const LaneReal& v, double* base) {
  for (std::size_t i = 0; i < kLanes; ++i) base[3 * i] = v[i];
}
SANDWALL_LANE_INLINE Vec3Lanes gather_lanes(const std::vector<Vec3>& rows, const std::uint32_t* index) {
  const double* base = &rows.data()->x;
  return {gather_lanes(base, index, 3), gather_lanes(base + 1, index, 3), gather_lanes(base + 2, index, 3)};
}
// Rows of a small table by byte-sized indices (the periodic image shifts).
SANDWALL_LANE_INLINE Vec3Lanes gather_lanes(const Vec3* rows, const std::uint8_t* index) {
  std::uint32_t wide[kLanes];
  for (std::size_t i = 0; i < kLanes; ++i) wide[i] = index[i];
  const double* base = &rows->x;
  return {gather_lanes(base, wide, 3), gather_lanes(base + 1, wide, 3), gather_lanes(base + 2, wide, 3)};
}
SANDWALL_LANE_INLINE LaneReal gather_lanes(const std::vector<double>& column, const std::uint32_t* index) {
  return gather_lanes(column.data(), index, 1);
}
// kLanes consecutive rows, transposed into lanes and back.
#if defined(__AVX512F__)
// Eight rows are 24 doubles, three vector loads a, b, c:
//   a = x0 y0 z0 x1 y1 z1 x2 y2 | b = z2 x3 y3 z3 x4 y4 z4 x5 | c = y5 z5 x6 y6 z6 x7 y7 z7
// and each component is two two-source permutes of them (indices 0–7 pick from the
// first source, 8–15 from the second); the stores run the permutes backwards. A
// third of the instructions of strided gathers and element stores.
SANDWALL_LANE_INLINE Vec3Lanes load_rows(const Vec3* rows) {
  const double* base = &rows->x;
  const __m512d a = _mm512_loadu_pd(base), b = _mm512_loadu_pd(base + 8), c = _mm512_loadu_pd(base + 16);
  const auto pick = [&](__m512i from_ab, __m512i with_c) __attribute__((always_inline)) {
    return LaneReal(_mm512_permutex2var_pd(_mm512_permutex2var_pd(a, from_ab, b), with_c, c));
  };
  return {pick(_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13)),
          pick(_mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14)),
          pick(_mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15))};
}
// The 8 rows of v as three vectors of 8 consecutive doubles:
// a: x0 y0 z0 x1 y1 z1 x2 y2; b: z2 x3 y3 z3 x4 y4 z4 x5; c: y5 z5 x6 y6 z6 x7 y7 z7.
struct RowBlocks {
  __m512d a, b, c;
};
SANDWALL_LANE_INLINE RowBlocks row_blocks(const Vec3Lanes& v) {
  const __m512d x = static_cast<__m512d>(v.x), y = static_cast<__m512d>(v.y), z = static_cast<__m512d>(v.z);
  const auto row_block = [&](__m512i from_xy, __m512i with_z) __attribute__((always_inline)) {
    return _mm512_permutex2var_pd(_mm512_permutex2var_pd(x, from_xy, y), with_z, z);
  };
  return {row_block(_mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10), _mm512_setr_epi64(0, 1, 8, 3, 4, 9, 6, 7)),
          row_block(_mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5), _mm512_setr_epi64(10, 1, 2, 11, 4, 5, 12, 7)),
          row_block(_mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0), _mm512_setr_epi64(0, 13, 2, 3, 14, 5, 6, 15))};
}
SANDWALL_LANE_INLINE void store_rows(const Vec3Lanes& v, Vec3* rows) {
  double* base = &rows->x;
  const RowBlocks r = row_blocks(v);
  _mm512_storeu_pd(base, r.a);
  _mm512_storeu_pd(base + 8, r.b);
  _mm512_storeu_pd(base + 16, r.c);
}
// store_rows past the caches (non-temporal stores) where `rows` starts a cache line:
// rows written in a pass over a table far larger than the caches are read back only
// in the next pass, and a plain store first reads each line from memory (the
// write-allocate), a third of the rows' traffic. Other addresses store plainly. The
// writing thread issues a store fence (stream_fence) before others read the rows.
SANDWALL_LANE_INLINE void stream_rows(const Vec3Lanes& v, Vec3* rows) {
  double* base = &rows->x;
  if (reinterpret_cast<std::uintptr_t>(base) % kCacheLine != 0) return store_rows(v, rows);
  const RowBlocks r = row_blocks(v);
  _mm512_stream_pd(base, r.a);
  _mm512_stream_pd(base + 8, r.b);
  _mm512_stream_pd(base + 16, r.c);
}
inline void stream_fence() { _mm_sfence(); }
#else
SANDWALL_LANE_INLINE Vec3Lanes load_rows(const Vec3* rows) {
  const double* base = &rows->x;
  return {load_strided(base), load_strided(base + 1), load_strided(base + 2)};
}
SANDWALL_LANE_INLINE void store_rows(const Vec3Lanes& v, Vec3* rows) {
  double* base = &rows->x;
  store_strided(v.x, base);
  store_strided(v.y, base + 1);
  store_strided(v.z, base + 2);
}
SANDWALL_LANE_INLINE void stream_rows(const Vec3Lanes& v, Vec3* rows) { store_rows(v, rows); }
inline void stream_fence() {}
#endif

// Loads and stores of lanes [p, p + kLanes) of structure-of-arrays columns.
SANDWALL_LANE_INLINE LaneReal load_lanes(const double* column, std::size_t p) {
  return LaneReal(column + p, stdx::element_aligned);
}
SANDWALL_LANE_INLINE void store_lanes(const LaneReal& v, double* column, std::size_t p) {
  v.copy_to(column + p, stdx::element_aligned);
}

SANDWALL_LANE_INLINE Vec3Lanes load_lanes(const Vec3Columns& c, std::size_t p) {
  return {load_lanes(c.x.data(), p), load_lanes(c.y.data(), p), load_lanes(c.z.data(), p)};
}
SANDWALL_LANE_INLINE void store_lanes(const Vec3Lanes& v, Vec3Columns& c, std::size_t p) {
  store_lanes(v.x, c.x.data(), p);
  store_lanes(v.y, c.y.data(), p);
  store_lanes(v.z, c.z.data(), p);
}

}  // namespace sandwall
