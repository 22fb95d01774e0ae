#pragma once
// Tait equation of state (paper eqs. 11-12): p = B ((rho/rho0)^gamma - 1), B = rho0 c0^2 / gamma,
// local sound speed c = c0 (rho/rho0)^((gamma-1)/2).
#include <cmath>

#include "engine/particles/particle_store.hpp"

namespace dambreak {

struct TaitEos {
  double rho0, c0, gamma;
  double b() const { return rho0 * c0 * c0 / gamma; }

  double pressure(double rho) const { return b() * (std::pow(rho / rho0, gamma) - 1.0); }
  // Internal energy per unit mass, e = integral of p / rho^2 d rho from rho0 (zero at rest density).
  // gamma = 7 (the paper's) without pow: the guard sums this over the fluid every tenth step
  // (measured: two pow calls a particle were 1.2 % of the paper case's instructions).
  double internal_energy(double rho) const {
    const double bb = b(), r = rho / rho0, r3 = r * r * r;
    const double r_gamma_1 = gamma == 7.0 ? r3 * r3 : std::pow(r, gamma - 1.0);
    return bb / rho0 * (r_gamma_1 / (gamma - 1.0) + rho0 / rho) - bb / rho0 * (1.0 / (gamma - 1.0) + 1.0);
  }
  // Fills p, c, p/rho^2 and m/rho for every particle; gamma = 7 (the paper's) takes a pow-free path.
  // On the team's threads from kParallelMin particles (on this one without a team).
  void update(ParticleStore& s, ThreadTeam* team = nullptr) const;
  // The same for particles [lo, hi) only, on the calling thread (a stretch of a team's pass).
  void update_stretch(ParticleStore& s, std::int64_t lo, std::int64_t hi) const;
};

}  // namespace dambreak
