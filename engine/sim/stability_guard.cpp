#include "engine/sim/stability_guard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dambreak {

StabilityGuard::StabilityGuard(const CaseConfig& cfg, const Scene& scene, double dt_floor)
    : rho0_(cfg.physics.rho0),
      rho_lo_(cfg.guard.density_min * cfg.physics.rho0),
      rho_hi_(cfg.guard.density_max * cfg.physics.rho0),
      band_lo_(cfg.guard.density_min),
      band_hi_(cfg.guard.density_max),
      dt_floor_(dt_floor),
      energy_growth_(cfg.guard.energy_growth) {
  const double half = 0.5 * cfg.resolution.dx;
  x_lo_ = -half, x_hi_ = cfg.tank.length + half, y_lo_ = -half;
  for (const Box& b : scene.obstacle_solids)
    if (b.x_max - b.x_min > 2 * half && b.y_max - b.y_min > 2 * half)
      obstacles_.push_back({b.x_min + half, b.y_min + half, b.x_max - half, b.y_max - half});
}

std::string StabilityGuard::describe(const ParticleStore& f, Eigen::Index i, double t, long step) const {
  std::ostringstream s;
  s << "particle " << f.id[static_cast<std::size_t>(i)] << " at (" << f.x[i] << ", " << f.y[i] << ") m, t = " << t
    << " s (step " << step << ")";
  return s.str();
}

std::optional<std::string> StabilityGuard::check_energy(double created, double t, long step) const {
  if (!(created > energy_growth_) && std::isfinite(created)) return std::nullopt;
  std::ostringstream why;
  why << "the fluid's energy grew by " << created << " of its initial value beyond the work done by the walls (limit "
      << energy_growth_ << "): the scheme is unstable (try a smaller time.cfl) at t = " << t << " s (step " << step << ")";
  return why.str();
}

std::optional<std::string> StabilityGuard::check(const ParticleStore& f, double dt, double t, long step) {
  const auto n = static_cast<Eigen::Index>(f.size());
  double lo = f.rho.minCoeff(), hi = f.rho.maxCoeff();
  if (std::isfinite(lo) && std::isfinite(hi))
    max_deviation_ = std::max(max_deviation_, std::max(hi / rho0_ - 1.0, 1.0 - lo / rho0_));
  const bool finite = f.x.allFinite() && f.y.allFinite() && f.vx.allFinite() && f.vy.allFinite() && f.rho.allFinite();
  const bool contained = f.x.minCoeff() >= x_lo_ && f.x.maxCoeff() <= x_hi_ && f.y.minCoeff() >= y_lo_;
  bool clear_of_obstacles = true;
  for (const Box& b : obstacles_)
    clear_of_obstacles = clear_of_obstacles && !((f.x > b.x_min) && (f.x < b.x_max) && (f.y > b.y_min) && (f.y < b.y_max)).any();
  const bool in_band = lo >= rho_lo_ && hi <= rho_hi_;
  if (finite && contained && clear_of_obstacles && in_band && dt >= dt_floor_) return std::nullopt;

  // Something failed: find the first culprit and say what it is.
  std::ostringstream why;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(f.x[i]) || !std::isfinite(f.y[i]) || !std::isfinite(f.vx[i]) || !std::isfinite(f.vy[i]) || !std::isfinite(f.rho[i])) {
      why << "non-finite state of " << describe(f, i, t, step);
      return why.str();
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool out = f.x[i] < x_lo_ || f.x[i] > x_hi_ || f.y[i] < y_lo_;
    const bool inside = std::any_of(obstacles_.begin(), obstacles_.end(), [&](const Box& b) { return b.contains(f.x[i], f.y[i]); });
    if (out || inside) {
      lost_ = static_cast<std::size_t>((f.x < x_lo_ || f.x > x_hi_ || f.y < y_lo_).count());
      why << (out ? "fluid left the tank through a wall: " : "fluid entered an obstacle: ") << describe(f, i, t, step);
      return why.str();
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (f.rho[i] < rho_lo_ || f.rho[i] > rho_hi_) {
      why << "density " << f.rho[i] / rho0_ << " rho0 of " << describe(f, i, t, step) << " left [" << band_lo_ << ", " << band_hi_ << "] rho0";
      return why.str();
    }
  }
  why << "time step " << dt << " s fell below its floor " << dt_floor_ << " s at t = " << t << " s (step " << step << ")";
  return why.str();
}

}  // namespace dambreak
