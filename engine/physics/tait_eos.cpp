#include "engine/physics/tait_eos.hpp"
#include "engine/parallel/threads.hpp"

namespace dambreak {

void TaitEos::update(ParticleStore& s) const {
  const auto n = static_cast<Eigen::Index>(s.size());
  const double bb = b(), inv_rho0 = 1.0 / rho0;
  double* __restrict p = s.p.data();
  double* __restrict c = s.c.data();
  double* __restrict pr2 = s.p_rho2.data();
  double* __restrict vol = s.volume.data();
  const double* __restrict rho = s.rho.data();
  const double* __restrict m = s.mass.data();
  if (gamma == 7.0) {
#pragma omp parallel for simd schedule(static) if (n >= kParallelMin)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double r = rho[i] * inv_rho0, r2 = r * r, r3 = r2 * r;
      p[i] = bb * (r3 * r3 * r - 1.0);
      c[i] = c0 * r3;
      const double inv = 1.0 / rho[i];
      pr2[i] = p[i] * inv * inv;
      vol[i] = m[i] * inv;
    }
  } else {
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
    for (Eigen::Index i = 0; i < n; ++i) {
      const double r = rho[i] * inv_rho0;
      p[i] = bb * (std::pow(r, gamma) - 1.0);
      c[i] = c0 * std::pow(r, 0.5 * (gamma - 1.0));
      pr2[i] = p[i] / (rho[i] * rho[i]);
      vol[i] = m[i] / rho[i];
    }
  }
}

}  // namespace dambreak
