#pragma once
// Neighbour ranges visited as whole SIMD vectors. A row of cells holds a few dozen particles,
// so a plain loop over it spends as long in its scalar remainder as in its vectors (measured:
// most of the pair loop's samples). Here every range is cut into chunks of kLanes consecutive
// indices; a chunk that would run past the store's end is shifted back to end there, and the
// lanes outside the range are dead (the caller zeroes what they contribute). A store smaller
// than one chunk is visited one index at a time.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>
#if (defined(__AVX2__) && defined(__FMA__)) || (defined(__AVX512F__) && defined(__AVX512VL__))
#include <immintrin.h>
#endif

#include "engine/neighbours/cell_list.hpp"

namespace dambreak {

inline constexpr int kLanes = 8;  // doubles in one AVX-512 register; two AVX2 or four SSE2 registers

// Zeroes per-lane arrays with plain vector stores. GCC turns a `= {}` of these 192- and 256-byte
// structs into a call to memset, once per particle i (measured: 6 % of the paper case's instructions).
template <class... Lanes>
[[gnu::always_inline]] inline void zero_lanes(Lanes&... lanes) {
#pragma GCC unroll 8
  for (int l = 0; l < kLanes; ++l) ((lanes[l] = 0.0), ...);
}

// Per-lane partial sums of what particle i collects; added up once, in lane order, at the end of i.
// Real: the precision of the pair arithmetic (engine/physics/pair_source.hpp).
// D: the dimension; az is summed (and zeroed) in 3D only.
template <class Real, int D = 2>
struct LaneSumsOf {
  Real ax[kLanes], ay[kLanes], drho[kLanes], mu_max[kLanes];
  Real az[D == 3 ? kLanes : 1];
  LaneSumsOf() {
    zero_lanes(ax, ay, drho, mu_max);
    if constexpr (D == 3) zero_lanes(az);
  }
  double total_ax() const { return total(ax); }
  double total_ay() const { return total(ay); }
  double total_az() const { return D == 3 ? total(az) : 0.0; }
  double total_drho() const { return total(drho); }
  double max_mu() const { return *std::max_element(mu_max, mu_max + kLanes); }

 private:
  template <std::size_t N>
  static double total(const Real (&a)[N]) {
    Real s = 0;
    for (Real v : a) s += v;
    return s;
  }
};
using LaneSums = LaneSumsOf<double>;

// Calls lane(l, j, live) for every index j of r, a chunk of kLanes at a time (indices first + l),
// in the chunks for which keep(first) is true: l is the lane (0 <= l < kLanes), live is false for
// the dead lanes of a chunk, whose j is a valid index of the store (of size n) but not of r.
// LaneIndex: the width of the live lanes' compares, that of the lanes' values (64 bits for
// doubles, 32 for floats): other widths cost the packing or widening of their masks (measured).
// Always inlined, and so must the lane be (the callers mark theirs): a lane called as a function
// cannot be vectorised, and GCC stops inlining in the large rate functions (measured:
// docs/performance.md).
template <class LaneIndex = std::int64_t, class Keep, class Lane>
[[gnu::always_inline]] inline void for_each_kept_chunk(IndexRange r, std::int32_t n, Keep&& keep, Lane&& lane) {
  if (n < kLanes) {
    for (std::int32_t j = r.begin; j < r.end; ++j) lane(0, j, true);
    return;
  }
  for (std::int32_t b = r.begin; b < r.end; b += kLanes) {
    const std::int32_t first = std::min(b, n - kLanes), end = std::min(r.end, b + kLanes);
    if (!keep(first)) continue;
    const LaneIndex live_lo = b - first, live_hi = end - first;
#pragma omp simd
    for (LaneIndex l = 0; l < kLanes; ++l) lane(static_cast<int>(l), first + static_cast<std::int32_t>(l), l >= live_lo && l < live_hi);
  }
}

// Every chunk of r.
template <class Lane>
[[gnu::always_inline]] inline void for_each_lane(IndexRange r, std::int32_t n, Lane&& lane) {
  for_each_kept_chunk(r, n, [](std::int32_t) __attribute__((always_inline)) { return true; }, lane);
}

// For lanes that contribute only within radius2 of (xi, yi) (the pair terms, whose kernel gradient
// is zero beyond the support): a chunk with no lane that close is skipped whole. Measured on a
// jittered lattice with this cell list (rows 2h tall, columns h/2 wide), 29 % of the chunks a
// particle visits have no neighbour within 2h.
// Whether any of the 8 points (x[l], y[l]) lies closer to (xi, yi) than sqrt(radius2). Dead lanes
// count as live here: only a range's last chunk (or one shifted back at the store's end) has any,
// and testing them costs more (the index masks' shuffles: measured, 2.4 % of the pair sums'
// instructions) than evaluating the rare chunk they would have let it skip.
#if defined(__AVX2__) && defined(__FMA__) && !defined(__AVX512F__)
// A native AVX2 build: the compares tested at once (vtestpd), which GCC does not find for the
// generic test's reduction (measured: 3.7 % of all the instructions). r^2 is fma(dx, dx, dy dy),
// the form GCC gives the lanes' own r^2, so that it shares this one with the chunks kept (results
// bit-identical to the generic test's). Doubles: two vectors, their compares ORed first.
[[gnu::always_inline]] inline bool any_within(const double* x, const double* y, double xi, double yi, double radius2) {
  static_assert(kLanes == 8, "two AVX2 vectors a chunk");
  const __m256d px = _mm256_set1_pd(xi), py = _mm256_set1_pd(yi), limit = _mm256_set1_pd(radius2);
  auto close = [&](int half) __attribute__((always_inline)) {
    const __m256d dx = _mm256_sub_pd(px, _mm256_loadu_pd(x + 4 * half)), dy = _mm256_sub_pd(py, _mm256_loadu_pd(y + 4 * half));
    return _mm256_cmp_pd(_mm256_fmadd_pd(dx, dx, _mm256_mul_pd(dy, dy)), limit, _CMP_LT_OQ);
  };
  const __m256d either = _mm256_or_pd(close(0), close(1));
  return !_mm256_testz_pd(either, either);
}
// Floats (single-precision pair sums): one vector (vtestps); GCC gives the lanes fma(dy, dy, dx dx).
[[gnu::always_inline]] inline bool any_within(const float* x, const float* y, float xi, float yi, float radius2) {
  static_assert(kLanes == 8, "one AVX2 vector a chunk");
  const __m256 dx = _mm256_sub_ps(_mm256_set1_ps(xi), _mm256_loadu_ps(x)), dy = _mm256_sub_ps(_mm256_set1_ps(yi), _mm256_loadu_ps(y));
  const __m256 close = _mm256_cmp_ps(_mm256_fmadd_ps(dy, dy, _mm256_mul_ps(dx, dx)), _mm256_set1_ps(radius2), _CMP_LT_OQ);
  return !_mm256_testz_ps(close, close);
}
#elif defined(__AVX512F__) && defined(__AVX512VL__)
// A native AVX-512 build: the compare writes a mask register, tested at once (GCC's code for the
// generic test's reduction below: a blend, an extract and three min-and-shuffle folds a chunk).
// r^2 is fma(dx, dx, dy dy) in both precisions, the form GCC gives the lanes' own r^2 in this build
// (with fma(dy, dy, dx dx) for floats, the AVX2 form, every result moved by about 1e-9: measured).
[[gnu::always_inline]] inline bool any_within(const double* x, const double* y, double xi, double yi, double radius2) {
  static_assert(kLanes == 8, "one AVX-512 vector a chunk");
  const __m512d dx = _mm512_sub_pd(_mm512_set1_pd(xi), _mm512_loadu_pd(x)), dy = _mm512_sub_pd(_mm512_set1_pd(yi), _mm512_loadu_pd(y));
  return _mm512_cmp_pd_mask(_mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)), _mm512_set1_pd(radius2), _CMP_LT_OQ) != 0;
}
[[gnu::always_inline]] inline bool any_within(const float* x, const float* y, float xi, float yi, float radius2) {
  static_assert(kLanes == 8, "one AVX-512VL vector a chunk");
  const __m256 dx = _mm256_sub_ps(_mm256_set1_ps(xi), _mm256_loadu_ps(x)), dy = _mm256_sub_ps(_mm256_set1_ps(yi), _mm256_loadu_ps(y));
  return _mm256_cmp_ps_mask(_mm256_fmadd_ps(dx, dx, _mm256_mul_ps(dy, dy)), _mm256_set1_ps(radius2), _CMP_LT_OQ) != 0;
}
#else
// The nearest lane's r^2 as a min reduction: a vector min and two folds, where an "any lane close"
// flag cost the packing of eight 64-bit masks into ints (measured, 1.8 % of all the instructions).
template <class Real>
[[gnu::always_inline]] inline bool any_within(const Real* __restrict x, const Real* __restrict y, Real xi, Real yi, Real radius2) {
  Real nearest2 = HUGE_VAL;
#pragma omp simd reduction(min : nearest2)
  for (int l = 0; l < kLanes; ++l) {
    const Real dx = xi - x[l], dy = yi - y[l];
    nearest2 = std::min(nearest2, dx * dx + dy * dy);
  }
  return nearest2 < radius2;
}
#endif

// Real: double, or float for single-precision pair sums (engine/physics/pair_source.hpp).
template <class Real, class Lane>
[[gnu::always_inline]] inline void for_each_lane_within(IndexRange r, std::int32_t n, const Real* __restrict x, const Real* __restrict y,
                                                        Real xi, Real yi, Real radius2, Lane&& lane) {
  // A hair wider than the lanes' own cut-off: the test's r^2 may round (or contract into an FMA)
  // otherwise than a lane's, and a chunk is skipped only when every lane is surely beyond it
  // (float's epsilon is 1.2e-7). A NaN position may hide a chunk; the guard stops that run at this step.
  const Real skip_beyond2 = radius2 * (Real(1) + (sizeof(Real) == sizeof(double) ? Real(1e-12) : Real(1e-6)));
  auto near = [&](std::int32_t first) __attribute__((always_inline)) { return any_within(x + first, y + first, xi, yi, skip_beyond2); };
  // The live lanes' compares as wide as the lanes' values.
  using LaneIndex = std::conditional_t<sizeof(Real) == sizeof(double), std::int64_t, std::int32_t>;
  for_each_kept_chunk<LaneIndex>(r, n, near, lane);
}

// 3D: a chunk is skipped when none of its points (x, y, z)[l] lies within sqrt(radius2) of
// (xi, yi, zi). A native AVX-512 build tests the compare's mask register, as in 2D (the generic
// reduction's folds were 8 % of the 3D wall pairs' samples: measured, docs/three-d.md); other
// builds the generic test, the nearest lane's r^2 as a min reduction.
#if defined(__AVX512F__) && defined(__AVX512VL__)
[[gnu::always_inline]] inline bool any_within(const double* x, const double* y, const double* z, double xi, double yi, double zi, double radius2) {
  const __m512d dx = _mm512_sub_pd(_mm512_set1_pd(xi), _mm512_loadu_pd(x)), dy = _mm512_sub_pd(_mm512_set1_pd(yi), _mm512_loadu_pd(y));
  const __m512d dz = _mm512_sub_pd(_mm512_set1_pd(zi), _mm512_loadu_pd(z));
  const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy)));
  return _mm512_cmp_pd_mask(r2, _mm512_set1_pd(radius2), _CMP_LT_OQ) != 0;
}
[[gnu::always_inline]] inline bool any_within(const float* x, const float* y, const float* z, float xi, float yi, float zi, float radius2) {
  const __m256 dx = _mm256_sub_ps(_mm256_set1_ps(xi), _mm256_loadu_ps(x)), dy = _mm256_sub_ps(_mm256_set1_ps(yi), _mm256_loadu_ps(y));
  const __m256 dz = _mm256_sub_ps(_mm256_set1_ps(zi), _mm256_loadu_ps(z));
  const __m256 r2 = _mm256_fmadd_ps(dz, dz, _mm256_fmadd_ps(dx, dx, _mm256_mul_ps(dy, dy)));
  return _mm256_cmp_ps_mask(r2, _mm256_set1_ps(radius2), _CMP_LT_OQ) != 0;
}
#else
template <class Real>
[[gnu::always_inline]] inline bool any_within(const Real* __restrict x, const Real* __restrict y, const Real* __restrict z, Real xi, Real yi,
                                              Real zi, Real radius2) {
  Real nearest2 = HUGE_VAL;
#pragma omp simd reduction(min : nearest2)
  for (int l = 0; l < kLanes; ++l) {
    const Real dx = xi - x[l], dy = yi - y[l], dz = zi - z[l];
    nearest2 = std::min(nearest2, dx * dx + dy * dy + dz * dz);
  }
  return nearest2 < radius2;
}
#endif

template <class Real, class Lane>
[[gnu::always_inline]] inline void for_each_lane_within(IndexRange r, std::int32_t n, const Real* __restrict x, const Real* __restrict y,
                                                        const Real* __restrict z, Real xi, Real yi, Real zi, Real radius2, Lane&& lane) {
  const Real skip_beyond2 = radius2 * (Real(1) + (sizeof(Real) == sizeof(double) ? Real(1e-12) : Real(1e-6)));  // as in 2D
  auto near = [&](std::int32_t first) __attribute__((always_inline)) { return any_within(x + first, y + first, z + first, xi, yi, zi, skip_beyond2); };
  using LaneIndex = std::conditional_t<sizeof(Real) == sizeof(double), std::int64_t, std::int32_t>;
  for_each_kept_chunk<LaneIndex>(r, n, near, lane);
}

}  // namespace dambreak
