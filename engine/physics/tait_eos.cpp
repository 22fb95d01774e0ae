#include "engine/physics/tait_eos.hpp"

#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"

namespace dambreak {

// Built for each vector ISA where the build dispatches by CPU.
DAMBREAK_VECTOR_CLONES void TaitEos::update_stretch(ParticleStore& s, std::int64_t lo, std::int64_t hi) const {
  const double bb = b(), inv_rho0 = 1.0 / rho0, sound0 = c0, exponent = gamma;  // locals: none reloaded in the loops
  double* __restrict p = s.p.data();
  double* __restrict c = s.c.data();
  double* __restrict pr2 = s.p_rho2.data();
  double* __restrict vol = s.volume.data();
  const double* __restrict rho = s.rho.data();
  const double* __restrict m = s.mass.data();
  if (exponent == 7.0) {
#pragma omp simd
    for (std::int64_t i = lo; i < hi; ++i) {
      const double r = rho[i] * inv_rho0, r2 = r * r, r3 = r2 * r;
      p[i] = bb * (r3 * r3 * r - 1.0);
      c[i] = sound0 * r3;
      const double inv = 1.0 / rho[i];
      pr2[i] = p[i] * inv * inv;
      vol[i] = m[i] * inv;
    }
  } else {
    for (std::int64_t i = lo; i < hi; ++i) {
      const double r = rho[i] * inv_rho0;
      p[i] = bb * (std::pow(r, exponent) - 1.0);
      c[i] = sound0 * std::pow(r, 0.5 * (exponent - 1.0));
      pr2[i] = p[i] / (rho[i] * rho[i]);
      vol[i] = m[i] / rho[i];
    }
  }
}

void TaitEos::update(ParticleStore& s, ThreadTeam* team) const {
  for_each_stretch(team, static_cast<std::int64_t>(s.size()), [&](std::int64_t lo, std::int64_t hi) { update_stretch(s, lo, hi); });
}

}  // namespace dambreak
