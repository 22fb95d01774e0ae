#pragma once
// The fluid pair terms of pair_terms.hpp for two particles i at once, in single precision on
// AVX-512: the 8 particles j of a chunk are loaded once into both halves of a 16-float register,
// the low half paired with particle i0 and the high half with i1, the next particle of the same
// row, over the union of their neighbour ranges. One particle's 8 float lanes fill half an AVX-512
// register (16 consecutive j for one i instead ran slower, most of the extra lanes dead: measured,
// docs/performance.md), and
// a row's consecutive particles, in one or two neighbouring cells, have nearly the same ranges.
// Each pair of particles also shares the ranges' lookups and the per-particle sums (a tree of
// the lanes, where LaneSumsOf adds them in lane order): measured, about half the pair loop's time
// went to them with one particle a register.
//
// Built for AVX-512 whatever the build's own flags (a function attribute), and called only where
// the CPU has it (twin_lanes_available()). Same formulas, term for term, as add_pair_terms.
#include <algorithm>
#include <cassert>
#include <cstdint>

#include "engine/neighbours/lane_chunks.hpp"
#include "engine/physics/pair_terms.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define DAMBREAK_TWIN_LANES 1
#define DAMBREAK_TWIN_ISA "avx512f,avx512vl,avx512dq,avx512bw,avx2,fma"
#define DAMBREAK_TWIN_TARGET __attribute__((target(DAMBREAK_TWIN_ISA)))
#define DAMBREAK_TWIN_INLINE __attribute__((target(DAMBREAK_TWIN_ISA), always_inline)) inline
#else
#define DAMBREAK_TWIN_LANES 0
#endif

namespace dambreak {

// Whether this CPU runs the twin kernel (AVX-512 F, VL, DQ and BW: x86-64-v4's vector set).
inline bool twin_lanes_available() {
#if DAMBREAK_TWIN_LANES
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512bw");
#else
  return false;
#endif
}

#if DAMBREAK_TWIN_LANES
// Particles i0 (lanes 0-7) and i1 (lanes 8-15), each field in the half of its particle.
struct TwinI {
  __m512 x, y, vx, vy, rho, p_over_rho2, c, mass, volume;
  __m512 z, vz;  // 3D (zero in 2D)
};

// Per-lane sums of both particles (LaneSumsOf, two at a time).
struct TwinSums {
  __m512 ax, ay, drho, mu_max;
  __m512 az;  // 3D
};

DAMBREAK_TWIN_INLINE __m512 twin_field(const float* f, std::int32_t i0, std::int32_t i1) {
  return _mm512_mask_broadcastss_ps(_mm512_set1_ps(f[i0]), 0xFF00, _mm_load_ss(f + i1));
}
// Particles i0 and i1 of s (i1 = i0 for i0 alone) into the halves; D: the dimension.
template <int D>
DAMBREAK_TWIN_INLINE TwinI twin_particles(const PairSource<float>& s, std::int32_t i0, std::int32_t i1) {
  const __m512 z = D == 3 ? twin_field(s.z, i0, i1) : _mm512_setzero_ps(), vz = D == 3 ? twin_field(s.vz, i0, i1) : _mm512_setzero_ps();
  return {twin_field(s.x, i0, i1),      twin_field(s.y, i0, i1),   twin_field(s.vx, i0, i1),
          twin_field(s.vy, i0, i1),     twin_field(s.rho, i0, i1), twin_field(s.p_rho2, i0, i1),
          twin_field(s.c, i0, i1),      twin_field(s.mass, i0, i1), twin_field(s.volume, i0, i1),
          z,                            vz};
}

DAMBREAK_TWIN_INLINE TwinSums zero_twin_sums() {
  return {_mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps(), _mm512_setzero_ps()};
}

// The 8 floats at p in both halves.
DAMBREAK_TWIN_INLINE __m512 load_twice(const float* p) {
  const __m512 v = _mm512_castps256_ps512(_mm256_loadu_ps(p));
  return _mm512_shuffle_f32x4(v, v, _MM_SHUFFLE(1, 0, 1, 0));
}

// a[j] += (low half + high half) of v for the 8 j from p: both particles' shares of each j.
DAMBREAK_TWIN_INLINE void add_both_halves(float* p, __m512 v) {
  const __m256 sum = _mm256_add_ps(_mm512_castps512_ps256(v), _mm512_extractf32x8_ps(v, 1));
  _mm256_storeu_ps(p, _mm256_add_ps(_mm256_loadu_ps(p), sum));
}

// Each half's lanes combined by a tree (three steps), into lanes 0 and 8 of the result: added
// up, or their maximum. (No lambdas here: they would not take this function's target.)
template <bool kMax>
DAMBREAK_TWIN_INLINE __m512 combine(__m512 a, __m512 b) {
  if constexpr (kMax) return _mm512_max_ps(a, b);
  else return _mm512_add_ps(a, b);
}
template <bool kMax>
DAMBREAK_TWIN_INLINE void fold_halves(__m512 v, float (&out)[2]) {
  v = combine<kMax>(v, _mm512_shuffle_f32x4(v, v, _MM_SHUFFLE(2, 3, 0, 1)));  // 128-bit blocks 0 with 1, 2 with 3
  v = combine<kMax>(v, _mm512_permute_ps(v, _MM_SHUFFLE(1, 0, 3, 2)));
  v = combine<kMax>(v, _mm512_permute_ps(v, _MM_SHUFFLE(2, 3, 0, 1)));
  out[0] = _mm512_cvtss_f32(v), out[1] = _mm_cvtss_f32(_mm512_extractf32x4_ps(v, 2));
}
struct TwinTotals {
  float ax[2], ay[2], drho[2], mu_max[2];  // of i0 and i1
  float az[2] = {0, 0};                     // 3D
};
template <int D>
DAMBREAK_TWIN_INLINE TwinTotals twin_totals(const TwinSums& s) {
  TwinTotals t;
  fold_halves<false>(s.ax, t.ax), fold_halves<false>(s.ay, t.ay), fold_halves<false>(s.drho, t.drho);
  fold_halves<true>(s.mu_max, t.mu_max);
  if constexpr (D == 3) fold_halves<false>(s.az, t.az);
  return t;
}

// The pairs (i0, j) for j in r and (i1, j) for j in [max(r.begin, i1_from), r.end), in chunks of 8
// j from r.begin (a chunk past the store's end, of s.n >= 8 particles, shifted back to end there,
// as in for_each_kept_chunk); i1_from = INT32_MAX leaves the high half dead. Wendland C2 kernel,
// in D dimensions (in 3D every vector has its z component, as in add_pair_terms).
// The terms of add_pair_terms (pair_terms.hpp): continuity and momentum (paper eqs. 7-8), Monaghan's
// viscosity (eq. 6) or the laminar term (Lo & Shao 2002), and the density diffusion (Molteni &
// Colagrossi 2009; Fourtakas et al. 2019 less the hydrostatic part); with Diffusion::Riemann the
// Riemann solver's momentum term and pressure jump (Zhang, Hu & Adams 2017) in place of the
// viscosity and the diffusion, as add_pair_terms has them with kRiemann.
template <Diffusion kDiffusion, bool kLaminar, int D>
DAMBREAK_TWIN_INLINE void add_twin_pair_terms(const WendlandC2Kernel<D>& k, const PairConstantsOf<float>& pc, const TwinI& pi,
                                              const PairSource<float>& s, IndexRange r, std::int32_t i1_from, TwinSums& out,
                                              const RateAccumulatorsOf<float>& acc) {
  assert(s.n >= kLanes);
  const __m512i lane_j = _mm512_set_epi32(7, 6, 5, 4, 3, 2, 1, 0, 7, 6, 5, 4, 3, 2, 1, 0);
  const __m512i from = _mm512_inserti32x8(_mm512_set1_epi32(r.begin), _mm256_set1_epi32(std::max(r.begin, i1_from)), 1);
  const __m512i end = _mm512_set1_epi32(r.end);
  const __m512 support2 = _mm512_set1_ps(pc.support2), skip_beyond2 = _mm512_set1_ps(pc.support2 * (1.0f + 1e-6f));
  const __m512 one = _mm512_set1_ps(1.0f), zero = _mm512_setzero_ps();
  const __m512 half_inv_h = _mm512_set1_ps(static_cast<float>(k.half_inv_h)), grad_scale = _mm512_set1_ps(static_cast<float>(k.grad_scale));
  const __m512 eta2 = _mm512_set1_ps(pc.eta2), h = _mm512_set1_ps(pc.h);
  constexpr bool kRiemann = kDiffusion == Diffusion::Riemann;
  [[maybe_unused]] const __m512 p_i = _mm512_mul_ps(pi.p_over_rho2, _mm512_mul_ps(pi.rho, pi.rho));  // kRiemann: p_i
  for (std::int32_t b = r.begin; b < r.end; b += kLanes) {
    const std::int32_t first = std::min(b, s.n - kLanes);
    const __m512 dx = _mm512_sub_ps(pi.x, load_twice(s.x + first)), dy = _mm512_sub_ps(pi.y, load_twice(s.y + first));
    __m512 dz = zero, r2 = _mm512_fmadd_ps(dx, dx, _mm512_mul_ps(dy, dy));
    if constexpr (D == 3) dz = _mm512_sub_ps(pi.z, load_twice(s.z + first)), r2 = _mm512_fmadd_ps(dz, dz, r2);
    // Lanes live from max(b, from) (a shifted chunk's first lanes are the previous chunk's) to r.end.
    const __m512i j = _mm512_add_epi32(_mm512_set1_epi32(first), lane_j);
    const __mmask16 live = _mm512_cmpge_epi32_mask(j, _mm512_max_epi32(from, _mm512_set1_epi32(b))) & _mm512_cmplt_epi32_mask(j, end);
    // The skip test needs no margin here (it is the lanes' own r^2) but keeps one: with the lanes'
    // own compare as the test the results were bit-identical but the paper case ran slower
    // (measured: docs/performance.md).
    if ((_mm512_cmp_ps_mask(r2, skip_beyond2, _CMP_LT_OQ) & live) == 0) continue;  // no neighbour of either in this chunk
    const __mmask16 inside = live & _mm512_cmp_ps_mask(r2, support2, _CMP_LT_OQ);
    // grad_i W_ij = f (x_i - x_j), f = grad_scale (1 - q/2)^3 (wendland_c2.hpp), zero outside.
    const __m512 r = _mm512_sqrt_ps(_mm512_min_ps(r2, support2));  // r where f is not zero
    const __m512 sk = _mm512_fnmadd_ps(half_inv_h, r, one);
    const __m512 f = _mm512_maskz_mul_ps(inside, _mm512_mul_ps(grad_scale, sk), _mm512_mul_ps(sk, sk));
    const __m512 dvx = _mm512_sub_ps(pi.vx, load_twice(s.vx + first)), dvy = _mm512_sub_ps(pi.vy, load_twice(s.vy + first));
    __m512 vr = _mm512_fmadd_ps(dvx, dx, _mm512_mul_ps(dvy, dy)), dvz = zero;
    if constexpr (D == 3) dvz = _mm512_sub_ps(pi.vz, load_twice(s.vz + first)), vr = _mm512_fmadd_ps(dvz, dz, vr);
    const __m512 rho_j = load_twice(s.rho + first);
    const __m512 r2e = _mm512_add_ps(r2, eta2), rho_sum = _mm512_add_ps(pi.rho, rho_j);
    const __m512 inv = _mm512_div_ps(one, _mm512_mul_ps(r2e, rho_sum)), inv_r2e = _mm512_mul_ps(inv, rho_sum);
    const __m512 mu = _mm512_mul_ps(_mm512_mul_ps(h, vr), inv_r2e);
    [[maybe_unused]] __m512 visc = zero, lam = zero;
    if constexpr (kLaminar) {
      lam = _mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(pc.four_nu), f), _mm512_mul_ps(r2, inv));
    } else if constexpr (!kRiemann) {  // Pi_ij where the pair approaches (v_ij . x_ij < 0)
      const __m512 c_mean = _mm512_mul_ps(_mm512_set1_ps(0.5f), _mm512_add_ps(pi.c, load_twice(s.c + first)));
      const __m512 alpha_c_mu = _mm512_mul_ps(_mm512_set1_ps(pc.alpha), _mm512_mul_ps(c_mean, mu));
      const __m512 pi_ij = _mm512_fmsub_ps(_mm512_set1_ps(pc.beta), _mm512_mul_ps(mu, mu), alpha_c_mu);  // beta mu^2 - alpha c mu
      visc = _mm512_maskz_mul_ps(_mm512_cmp_ps_mask(vr, zero, _CMP_LT_OQ), _mm512_mul_ps(pi_ij, _mm512_set1_ps(2.0f)), _mm512_mul_ps(inv, r2e));
    }
    __m512 force, p_j = zero;  // a_i -= m_j force x_ij, a_j += m_i force x_ij
    if constexpr (kRiemann) {  // 2 P* / (rho_i rho_j), 2 P* = p_i + p_j + rho0 c0 beta U
      p_j = _mm512_mul_ps(load_twice(s.p_rho2 + first), _mm512_mul_ps(rho_j, rho_j));
      const __m512 closing = _mm512_div_ps(_mm512_sub_ps(zero, vr), _mm512_max_ps(r, _mm512_set1_ps(pc.eta)));
      const __m512 limiter =
          _mm512_min_ps(one, _mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(3.0f), _mm512_max_ps(closing, zero)), _mm512_set1_ps(pc.inv_c0)));
      const __m512 p_star2 = _mm512_fmadd_ps(_mm512_mul_ps(_mm512_set1_ps(pc.rho0_c0), limiter), closing, _mm512_add_ps(p_i, p_j));
      force = _mm512_mul_ps(_mm512_div_ps(p_star2, _mm512_mul_ps(pi.rho, rho_j)), f);
    } else {
      force = _mm512_mul_ps(_mm512_add_ps(_mm512_add_ps(pi.p_over_rho2, load_twice(s.p_rho2 + first)), visc), f);
    }
    const __m512 m_j = load_twice(s.mass + first), vol_j = load_twice(s.volume + first);
    const __m512 mf_j = _mm512_mul_ps(m_j, force);
    out.ax = _mm512_fnmadd_ps(mf_j, dx, out.ax);
    out.ay = _mm512_fnmadd_ps(mf_j, dy, out.ay);
    __m512 i_ax = _mm512_mul_ps(_mm512_mul_ps(pi.mass, force), dx), i_ay = _mm512_mul_ps(_mm512_mul_ps(pi.mass, force), dy), i_az = zero;
    if constexpr (D == 3) out.az = _mm512_fnmadd_ps(mf_j, dz, out.az), i_az = _mm512_mul_ps(_mm512_mul_ps(pi.mass, force), dz);
    if constexpr (kLaminar) {
      const __m512 ml_j = _mm512_mul_ps(m_j, lam), ml_i = _mm512_mul_ps(pi.mass, lam);
      out.ax = _mm512_fmadd_ps(ml_j, dvx, out.ax), out.ay = _mm512_fmadd_ps(ml_j, dvy, out.ay);
      i_ax = _mm512_fnmadd_ps(ml_i, dvx, i_ax), i_ay = _mm512_fnmadd_ps(ml_i, dvy, i_ay);
      if constexpr (D == 3) out.az = _mm512_fmadd_ps(ml_j, dvz, out.az), i_az = _mm512_fnmadd_ps(ml_i, dvz, i_az);
    }
    const __m512 fvr = _mm512_mul_ps(f, vr);
    out.drho = _mm512_fmadd_ps(_mm512_mul_ps(pi.rho, vol_j), fvr, out.drho);
    __m512 drho_j = _mm512_mul_ps(_mm512_mul_ps(rho_j, pi.volume), fvr);
    out.mu_max = _mm512_max_ps(out.mu_max, _mm512_maskz_mov_ps(inside, _mm512_abs_ps(mu)));
    if constexpr (kRiemann) {  // the pressure jump, less its hydrostatic part, times rho V of the other particle
      const __m512 dp = _mm512_fmadd_ps(_mm512_set1_ps(pc.rho0_g), dy, _mm512_sub_ps(p_i, p_j));  // p_i - p_j - p^H_ij
      const __m512 jump = _mm512_mul_ps(_mm512_mul_ps(dp, _mm512_set1_ps(pc.inv_rho0_c0)), _mm512_mul_ps(f, r));
      out.drho = _mm512_fmadd_ps(_mm512_mul_ps(pi.rho, vol_j), jump, out.drho);
      drho_j = _mm512_fnmadd_ps(_mm512_mul_ps(rho_j, pi.volume), jump, drho_j);
    } else if constexpr (kDiffusion != Diffusion::Off) {
      __m512 drho_ji = _mm512_sub_ps(rho_j, pi.rho);
      if constexpr (kDiffusion == Diffusion::Hydrostatic) drho_ji = _mm512_fnmadd_ps(_mm512_set1_ps(pc.hydrostatic_drho), dy, drho_ji);
      // d = delta h c0 2 (rho_j - rho_i - rho^H_ji) (-f r^2) / (r^2 + eta^2)
      const __m512 d = _mm512_mul_ps(_mm512_mul_ps(_mm512_set1_ps(-2.0f * pc.delta_h_c0), drho_ji), _mm512_mul_ps(_mm512_mul_ps(f, r2), inv_r2e));
      out.drho = _mm512_fmadd_ps(d, vol_j, out.drho);
      drho_j = _mm512_fnmadd_ps(d, pi.volume, drho_j);
    }
    add_both_halves(acc.ax + first, i_ax);
    add_both_halves(acc.ay + first, i_ay);
    add_both_halves(acc.drho + first, drho_j);
    if constexpr (D == 3) add_both_halves(acc.az + first, i_az);
  }
}
#endif

}  // namespace dambreak
