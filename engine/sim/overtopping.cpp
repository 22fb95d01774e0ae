#include "engine/sim/overtopping.hpp"

#include <numeric>

namespace dambreak {

Overtopping::Overtopping(const CaseConfig& c) : top_(c.tank.height), gravity_(c.physics.gravity) {
  const double half = 0.5 * c.resolution.dx;  // the guard's containment (stability_guard.cpp)
  x_lo_ = -half, x_hi_ = c.tank.length + half, z_lo_ = -half, z_hi_ = c.tank.width + half;
}

bool Overtopping::over(const ParticleStore& f, Eigen::Index i) const {
  if (f.y[i] <= top_) return false;
  const bool beyond = f.x[i] < x_lo_ || f.x[i] > x_hi_;
  return f.three_d() ? beyond || f.z[i] < z_lo_ || f.z[i] > z_hi_ : beyond;
}

Overtopping::Outcome Overtopping::remove(ParticleStore& f, const TaitEos& eos) {
  Outcome out;
  const auto n = static_cast<Eigen::Index>(f.size());
  // Most steps nothing is over the top: one test a particle, no copy.
  Eigen::Index first = 0;
  while (first < n && !over(f, first)) ++first;
  if (first == n) return out;
  kept_.resize(static_cast<std::size_t>(first));
  std::iota(kept_.begin(), kept_.end(), 0);
  for (Eigen::Index i = first; i < n; ++i) {
    if (!over(f, i)) {
      kept_.push_back(static_cast<std::int32_t>(i));
      continue;
    }
    ++out.removed, out.mass += f.mass[i];
    add_particle_energy(out.energy, f, i, eos, gravity_);
  }
  f.keep(kept_);
  return out;
}

}  // namespace dambreak
