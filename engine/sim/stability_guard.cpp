#include "engine/sim/stability_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"

namespace dambreak {

StabilityGuard::StabilityGuard(const CaseConfig& cfg, const Scene& scene, double dt_floor, ThreadTeam* team)
    : rho0_(cfg.physics.rho0),
      rho_lo_(cfg.guard.density_min * cfg.physics.rho0),
      rho_hi_(cfg.guard.density_max * cfg.physics.rho0),
      band_lo_(cfg.guard.density_min),
      band_hi_(cfg.guard.density_max),
      dt_floor_(dt_floor),
      energy_growth_(cfg.guard.energy_growth),
      team_(team) {
  const double half = 0.5 * cfg.resolution.dx;
  x_lo_ = -half, x_hi_ = cfg.tank.length + half, y_lo_ = -half, wall_top_ = cfg.tank.height;
  z_lo_ = -half, z_hi_ = cfg.tank.width + half;
  for (const Box3& b : scene.obstacle_boxes)
    boxes_.push_back({b.x_min + half, b.y_min + half, b.z_min + half, b.x_max - half, b.y_max - half, b.z_max - half});
  for (const Box& b : scene.obstacle_solids)
    if (b.x_max - b.x_min > 2 * half && b.y_max - b.y_min > 2 * half)
      obstacles_.push_back({b.x_min + half, b.y_min + half, b.x_max - half, b.y_max - half});
  const auto& bed = scene.bed.points();
  for (std::size_t i = 0; i + 1 < bed.size(); ++i) {
    const double x1 = i + 2 == bed.size() ? x_hi_ : bed[i + 1].x, x0 = i == 0 ? x_lo_ : bed[i].x;
    const double slope = (bed[i + 1].y - bed[i].y) / (bed[i + 1].x - bed[i].x);
    bed_.push_back({x0, x1, bed[i].y - half + slope * (x0 - bed[i].x), slope});
  }
  for (const Path& o : scene.obstacle_outlines) {  // clockwise: inwards is to the right
    Inset in{offset_to_right(o, true, half), {1e300, 1e300, -1e300, -1e300}};
    for (const Point& p : in.outline)
      in.bounds = {std::min(in.bounds.x_min, p.x), std::min(in.bounds.y_min, p.y), std::max(in.bounds.x_max, p.x), std::max(in.bounds.y_max, p.y)};
    insets_.push_back(std::move(in));
  }
}

bool StabilityGuard::in_solid(double x, double y) const {
  if (std::any_of(obstacles_.begin(), obstacles_.end(), [&](const Box& b) { return b.contains(x, y); })) return true;
  if (std::any_of(bed_.begin(), bed_.end(), [&](const BedPiece& b) { return x >= b.x0 && x < b.x1 && y < b.y0 + b.slope * (x - b.x0); }))
    return true;
  return std::any_of(insets_.begin(), insets_.end(), [&](const Inset& in) { return contains(in.outline, {x, y}); });
}

// The even-odd rule, vectorised: particles in blocks, each edge toggling a block's flags where it
// crosses the horizontal ray to their right; a block wholly outside the outline's box is skipped.
DAMBREAK_VECTOR_CLONES long StabilityGuard::count_in_insets(const double* x, const double* y, std::int64_t begin, std::int64_t end) const {
  constexpr std::int64_t kBlock = 256;
  unsigned char odd[kBlock];
  long inside = 0;
  for (const Inset& in : insets_) {
    const Box& b = in.bounds;
    const Path& p = in.outline;
    for (std::int64_t c = begin; c < end; c += kBlock) {
      const std::int64_t m = std::min(kBlock, end - c);
      long near = 0;
#pragma omp simd reduction(+ : near)
      for (std::int64_t i = 0; i < m; ++i) near += b.contains(x[c + i], y[c + i]);
      if (near == 0) continue;
      std::fill(odd, odd + m, static_cast<unsigned char>(0));
      for (std::size_t e = 0, f = p.size() - 1; e < p.size(); f = e++) {
        const Point a = p[f], q = p[e];
        if (a.y == q.y) continue;  // a level edge crosses no horizontal ray
        const double run = (q.x - a.x) / (q.y - a.y);
#pragma omp simd
        for (std::int64_t i = 0; i < m; ++i) {
          const double px = x[c + i], py = y[c + i];
          odd[i] ^= static_cast<unsigned char>(((a.y > py) != (q.y > py)) & (px < a.x + (py - a.y) * run));
        }
      }
      for (std::int64_t i = 0; i < m; ++i) inside += odd[i];
    }
  }
  return inside;
}

std::string StabilityGuard::describe(const ParticleStore& f, Eigen::Index i, double t, long step) const {
  std::ostringstream s;
  s << "particle " << f.id[static_cast<std::size_t>(i)] << " at (" << f.x[i] << ", " << f.y[i];
  if (f.three_d()) s << ", " << f.z[i];
  s << ") m, t = " << t << " s (step " << step << ")";
  return s.str();
}

std::optional<std::string> StabilityGuard::check_energy(double created, double t, long step) const {
  if (!(created > energy_growth_) && std::isfinite(created)) return std::nullopt;
  std::ostringstream why;
  why << "the fluid's energy grew by " << created << " of its initial value beyond the work done by the walls (limit "
      << energy_growth_ << "): the scheme is unstable (try a smaller time.cfl) at t = " << t << " s (step " << step << ")";
  return why.str();
}

// Vector loops: the obstacles' tests, a loop over the particles for each obstacle, kept the scan
// from vectorising when they were its inner loop (measured: 3.9 % of the paper case's
// instructions).
DAMBREAK_VECTOR_CLONES StabilityGuard::Scan StabilityGuard::scan(const ParticleStore& f, std::int64_t begin, std::int64_t end) const {
  const double *x = f.x.data(), *y = f.y.data(), *vx = f.vx.data(), *vy = f.vy.data(), *rho = f.rho.data();
  const Scan none;  // the reductions' starting values (simd reductions take plain variables)
  double lo = none.rho_min, hi = none.rho_max, x_min = none.x_min, x_max = none.x_max, y_min = none.y_min;
  long in_obstacle = 0;
  // v * 0 is 0 for a finite v and NaN for an infinite or NaN one, and a NaN stays in a sum:
  // `poison` is NaN exactly when some value is not finite (check() then finds which). The values
  // are read into locals first: std::min of an array element and a local returns a reference,
  // which GCC turns into a conditional load it cannot vectorise (measured: the loop ran scalar,
  // with std::isfinite, which does not vectorise either).
  double poison = 0;
#pragma omp simd reduction(min : lo, x_min, y_min) reduction(max : hi, x_max) reduction(+ : poison)
  for (std::int64_t i = begin; i < end; ++i) {
    const double r = rho[i], px = x[i], py = y[i];
    lo = std::min(lo, r), hi = std::max(hi, r);
    x_min = std::min(x_min, px), x_max = std::max(x_max, px), y_min = std::min(y_min, py);
    poison += px * 0.0 + py * 0.0 + vx[i] * 0.0 + vy[i] * 0.0 + r * 0.0;
  }
  for (const Box& b : obstacles_) {
#pragma omp simd reduction(+ : in_obstacle)
    for (std::int64_t i = begin; i < end; ++i) in_obstacle += b.contains(x[i], y[i]);
  }
  for (const BedPiece& b : bed_) {
#pragma omp simd reduction(+ : in_obstacle)
    for (std::int64_t i = begin; i < end; ++i) {
      const double px = x[i], py = y[i];
      in_obstacle += px >= b.x0 && px < b.x1 && py < b.y0 + b.slope * (px - b.x0);
    }
  }
  if (!insets_.empty()) in_obstacle += count_in_insets(x, y, begin, end);
  Scan s{lo, hi, x_min, x_max, y_min, none.z_min, none.z_max, !std::isnan(poison), in_obstacle};
  if (f.three_d()) scan_third_axis(f, begin, end, s);
  return s;
}

DAMBREAK_VECTOR_CLONES void StabilityGuard::scan_third_axis(const ParticleStore& f, std::int64_t begin, std::int64_t end, Scan& s) const {
  const double *x = f.x.data(), *y = f.y.data(), *z = f.z.data(), *vz = f.vz.data();
  double z_min = s.z_min, z_max = s.z_max, poison = 0;
  long in_box = 0;
#pragma omp simd reduction(min : z_min) reduction(max : z_max) reduction(+ : poison)
  for (std::int64_t i = begin; i < end; ++i) {
    const double pz = z[i];
    z_min = std::min(z_min, pz), z_max = std::max(z_max, pz), poison += pz * 0.0 + vz[i] * 0.0;
  }
  for (const Box3& b : boxes_) {
#pragma omp simd reduction(+ : in_box)
    for (std::int64_t i = begin; i < end; ++i) in_box += b.contains(x[i], y[i], z[i]);
  }
  s.z_min = z_min, s.z_max = z_max, s.finite = s.finite && !std::isnan(poison), s.in_obstacle += in_box;
}

bool StabilityGuard::out_or_inside(const ParticleStore& f, Eigen::Index i, bool& out) const {
  out = f.x[i] < x_lo_ || f.x[i] > x_hi_ || f.y[i] < y_lo_;
  if (!f.three_d()) return out || in_solid(f.x[i], f.y[i]);
  out = out || f.z[i] < z_lo_ || f.z[i] > z_hi_;
  return out || std::any_of(boxes_.begin(), boxes_.end(), [&](const Box3& b) { return b.contains(f.x[i], f.y[i], f.z[i]); });
}

void StabilityGuard::Scan::merge(const Scan& o) {
  rho_min = std::min(rho_min, o.rho_min), rho_max = std::max(rho_max, o.rho_max);
  x_min = std::min(x_min, o.x_min), x_max = std::max(x_max, o.x_max), y_min = std::min(y_min, o.y_min);
  z_min = std::min(z_min, o.z_min), z_max = std::max(z_max, o.z_max);
  finite = finite && o.finite, in_obstacle += o.in_obstacle;
}

std::optional<std::string> StabilityGuard::check(const ParticleStore& f, double dt, double t, long step) {
  const auto n = static_cast<Eigen::Index>(f.size());
  // One pass in parallel over what every step checks; the culprit is looked for only on failure.
  scans_.reset(team_, Scan{});
  parallel_region(team_, n >= kParallelMin, [&](const TeamMember& member) {
    const Stretch own = own_stretch(n, member);
    scans_[member] = scan(f, own.begin, own.end);
  });
  const Scan all = scans_.fold(Scan{}, [](Scan sum, const Scan& part) { return sum.merge(part), sum; });
  const auto [lo, hi, x_min, x_max, y_min, z_min, z_max, finite, in_obstacle] = all;
  if (finite) max_deviation_ = std::max(max_deviation_, std::max(hi / rho0_ - 1.0, 1.0 - lo / rho0_));
  const bool contained = x_min >= x_lo_ && x_max <= x_hi_ && y_min >= y_lo_ && (!f.three_d() || (z_min >= z_lo_ && z_max <= z_hi_));
  const bool clear_of_obstacles = in_obstacle == 0;
  const bool in_band = lo >= rho_lo_ && hi <= rho_hi_;
  if (finite && contained && clear_of_obstacles && in_band && dt >= dt_floor_) return std::nullopt;

  // Something failed: find the first culprit and say what it is.
  std::ostringstream why;
  for (Eigen::Index i = 0; i < n; ++i) {
    const bool z_finite = !f.three_d() || (std::isfinite(f.z[i]) && std::isfinite(f.vz[i]));
    if (!std::isfinite(f.x[i]) || !std::isfinite(f.y[i]) || !std::isfinite(f.vx[i]) || !std::isfinite(f.vy[i]) || !std::isfinite(f.rho[i]) ||
        !z_finite) {
      why << "non-finite state of " << describe(f, i, t, step);
      return why.str();
    }
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    bool out = false;
    if (out_or_inside(f, i, out)) {
      lost_ = 0;
      for (Eigen::Index j = 0; j < n; ++j) {
        bool out_j = false;
        out_or_inside(f, j, out_j);
        lost_ += out_j;
      }
      if (out && f.y[i] > wall_top_)  // a run-up or a splash over an end or side wall: the tank has no roof
        why << "fluid went over the top of the tank's walls (tank.height = " << wall_top_
            << " m; a taller tank keeps it in, tank.overtopping = \"outflow\" lets it leave): ";
      else
        why << (out ? "fluid left the tank through a wall: " : "fluid entered an obstacle or the bed: ");
      why << describe(f, i, t, step);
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
