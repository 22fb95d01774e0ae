#include "engine/physics/sph_rates.hpp"

#include "engine/parallel/threads.hpp"

#include <cmath>

namespace dambreak {

SphRates::SphRates(const CaseConfig& cfg, double wall_spacing)
    : kernel_(cfg.schemes.kernel),
      boundary_(cfg.schemes.boundary),
      diffusion_(cfg.schemes.delta > 0 ? cfg.schemes.diffusion : DiffusionKind::None),
      laminar_(cfg.physics.viscosity != ViscosityKind::Artificial),
      turbulent_(cfg.physics.viscosity == ViscosityKind::LaminarSps),
      eos_{cfg.physics.rho0, sound_speed(cfg), cfg.physics.gamma},
      gravity_(cfg.physics.gravity) {
  const double h = smoothing_length(cfg), c0 = sound_speed(cfg);
  pair_ = PairConstants{h, 4 * h * h, 0.01 * h * h, cfg.physics.alpha, cfg.physics.beta,
                        cfg.schemes.delta * h * c0, cfg.physics.rho0 * cfg.physics.gravity / (c0 * c0)};
  if (laminar_) pair_.alpha = pair_.beta = 0, pair_.four_nu = 4 * cfg.physics.nu;  // laminar replaces Pi_ij
  slip_pair_ = pair_;
  slip_pair_.alpha = slip_pair_.beta = 0;  // repulsive walls are slip walls (paper sec. 2.3)
  repulsive_ = RepulsiveConstants{h, wall_spacing, c0, highest_water_level(cfg)};
  contact_ = ContactConstants::for_spacing(cfg.resolution.dx, c0);
  sps_.dx = cfg.resolution.dx;
  modified_ = ModifiedBoundary{boundary_ == BoundaryKind::ModifiedNoSlip, cfg.physics.rho0};
}

namespace {
void ensure_partials(std::vector<Field>& partials, std::size_t count, Eigen::Index n) {
  partials.resize(count);
  for (Field& f : partials)
    if (f.size() != n) f.resize(n);
}
}  // namespace

template <class Kernel, Diffusion kDiffusion, bool kRepulsive, bool kLaminar>
RateSummary SphRates::compute_with(const Kernel& k, ParticleStore& fluid, const CellList& fluid_cells, ParticleStore& walls,
                                   const CellList& wall_cells) const {
  const auto nf = static_cast<Eigen::Index>(fluid.size()), nw = static_cast<Eigen::Index>(walls.size());
  const auto threads = static_cast<std::size_t>(max_threads());
  ensure_partials(fluid_partials_, 3 * threads, nf);
  ensure_partials(wall_partials_, threads, nw);
  // Reproducible sums: a static schedule gives each thread the same particles every run, the
  // partial arrays and the per-thread wall power are added in thread order (an OpenMP '+'
  // reduction combines in arrival order). Maxima are exact in any order.
  std::vector<double>& wall_power_by_thread = wall_power_partials_;
  wall_power_by_thread.assign(threads, 0.0);  // sized once: no allocation in the time step
  double max_accel2 = 0, max_mu = 0, max_c = 0;
  const bool push_only_walls = modified_walls(boundary_);
#pragma omp parallel reduction(max : max_accel2, max_mu, max_c)
  {
    const auto t = static_cast<std::size_t>(thread_index());
    const RateAccumulators fa{fluid_partials_[3 * t].setZero().data(), fluid_partials_[3 * t + 1].setZero().data(),
                              fluid_partials_[3 * t + 2].setZero().data()};
    const RateAccumulators wa{nullptr, nullptr, wall_partials_[t].setZero().data()};
    double wall_power = 0;
#pragma omp for schedule(static, 64)
    for (Eigen::Index i = 0; i < nf; ++i) {
      const ParticleI pi{fluid.x[i], fluid.y[i], fluid.vx[i], fluid.vy[i], fluid.rho[i],
                         fluid.p_rho2[i], fluid.c[i], fluid.mass[i], fluid.volume[i]};
      LaneSums sums;
      fluid_cells.for_each_forward_range(static_cast<std::int32_t>(i), pi.x, pi.y, [&](IndexRange r) {
        add_pair_terms<kDiffusion, true, kLaminar>(k, pair_, pi, fluid, r, sums, fa);
      });
      LaneSums by_walls;  // kept apart to account for the work the walls do on the fluid
      // Modified walls push and never pull: a fluid particle in tension (p < 0, the stretched
      // tongue of a dam break) is not drawn into the wall, whose own pressure is >= 0.
      ParticleI pw = pi;
      if (push_only_walls) pw.p_over_rho2 = std::max(0.0, pi.p_over_rho2);
      wall_cells.for_each_neighbour_range(pi.x, pi.y, [&](IndexRange r) {
        // Repulsive walls are slip walls: no viscous term of either kind.
        add_pair_terms<Diffusion::Off, false, kLaminar && !kRepulsive>(k, kRepulsive ? slip_pair_ : pair_, pw, walls, r, by_walls, wa);
        if constexpr (kRepulsive) add_repulsive_force(repulsive_, pi, walls, r, by_walls);
        else if (push_only_walls) add_contact_force(contact_, pi, walls, r, by_walls);
      });
      const double wall_ax = by_walls.total_ax(), wall_ay = by_walls.total_ay();
      wall_power += pi.mass * (wall_ax * pi.vx + wall_ay * pi.vy);
      fa.ax[i] += sums.total_ax() + wall_ax, fa.ay[i] += sums.total_ay() + wall_ay;
      fa.drho[i] += sums.total_drho() + by_walls.total_drho();
      max_mu = std::max({max_mu, sums.max_mu(), by_walls.max_mu()});
      max_c = std::max(max_c, pi.c);
    }  // implied barrier
    wall_power_by_thread[t] = wall_power;
    // Laminar + SPS: the SPS stress over the same pairs, a pass of its own (not one more variant
    // of the pass above: that would compile every combination once more).
    if (turbulent_) {
#pragma omp for schedule(static, 64)
      for (Eigen::Index i = 0; i < nf; ++i) {
        const ParticleI pi{fluid.x[i], fluid.y[i], fluid.vx[i], fluid.vy[i], fluid.rho[i],
                           fluid.p_rho2[i], fluid.c[i], fluid.mass[i], fluid.volume[i]};
        const StressI ti{sps_.txx[i], sps_.txy[i], sps_.tyy[i]};
        LaneSums sums;
        fluid_cells.for_each_forward_range(static_cast<std::int32_t>(i), pi.x, pi.y, [&](IndexRange r) {
          add_sps_terms(k, pair_.support2, pi, ti, fluid, sps_.txx.data(), sps_.txy.data(), sps_.tyy.data(), r, sums, fa);
        });
        fa.ax[i] += sums.total_ax(), fa.ay[i] += sums.total_ay();
      }  // implied barrier: all partial sums are complete
    }
#pragma omp for schedule(static)
    for (Eigen::Index i = 0; i < nf; ++i) {
      double ax = 0, ay = -gravity_, drho = 0;
      for (std::size_t u = 0; u < threads; ++u)
        ax += fluid_partials_[3 * u][i], ay += fluid_partials_[3 * u + 1][i], drho += fluid_partials_[3 * u + 2][i];
      fluid.ax[i] = ax, fluid.ay[i] = ay, fluid.drho[i] = drho;
      max_accel2 = std::max(max_accel2, ax * ax + ay * ay);
    }
#pragma omp for schedule(static)
    for (Eigen::Index i = 0; i < nw; ++i) {
      double drho = 0;
      for (std::size_t u = 0; u < threads; ++u) drho += wall_partials_[u][i];
      walls.drho[i] = drho;
    }
  }
  double wall_power = 0;
  for (double w : wall_power_by_thread) wall_power += w;
  return {std::sqrt(max_accel2), max_mu, max_c, wall_power};
}

RateSummary SphRates::compute(ParticleStore& fluid, CellList& fluid_cells, ParticleStore& walls, CellList& wall_cells,
                              bool walls_move) const {
  fluid_cells.rebuild(fluid);
  if (walls_move) wall_cells.rebuild(walls);
  eos_.update(fluid);
  const bool modified = modified_walls(boundary_);
  if (modified) {
    motion_vx_ = walls.vx, motion_vy_ = walls.vy;
    modified_.extrapolate(kernel_, pair_.h, fluid, fluid_cells, walls, motion_vx_, motion_vy_);
  }
  eos_.update(walls);
  if (turbulent_) sps_.update(kernel_, pair_.h, fluid, fluid_cells, walls, wall_cells);
  const RateSummary summary = with_kernel(kernel_, pair_.h, [&](const auto& k) {
    using K = std::decay_t<decltype(k)>;
    auto by_viscosity = [&]<Diffusion kD, bool kRepulsive>() {
      return laminar_ ? compute_with<K, kD, kRepulsive, true>(k, fluid, fluid_cells, walls, wall_cells)
                      : compute_with<K, kD, kRepulsive, false>(k, fluid, fluid_cells, walls, wall_cells);
    };
    auto by_boundary = [&]<Diffusion kD>() {
      return boundary_ == BoundaryKind::Repulsive ? by_viscosity.template operator()<kD, true>()
                                                  : by_viscosity.template operator()<kD, false>();
    };
    switch (diffusion_) {
      case DiffusionKind::Molteni: return by_boundary.template operator()<Diffusion::Plain>();
      case DiffusionKind::Fourtakas: return by_boundary.template operator()<Diffusion::Hydrostatic>();
      case DiffusionKind::None: break;
    }
    return by_boundary.template operator()<Diffusion::Off>();
  });
  if (modified) {  // their density comes from the fluid, not from continuity; their motion is their own
    walls.drho.setZero();
    walls.vx.swap(motion_vx_), walls.vy.swap(motion_vy_);
  }
  return summary;
}

void SphRates::shepard(ParticleStore& fluid, CellList& fluid_cells, Field& scratch) const {
  fluid_cells.rebuild(fluid);
  const auto n = static_cast<std::int64_t>(fluid.size());
  if (scratch.size() != fluid.rho.size()) scratch.resize(fluid.rho.size());
  with_kernel(kernel_, pair_.h, [&](const auto& k) {
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      double num = 0, den = 0;
      fluid_cells.for_each_neighbour_range(fluid.x[i], fluid.y[i], [&](IndexRange r) {
        const double* __restrict x = fluid.x.data();
        const double* __restrict y = fluid.y.data();
        const double* __restrict m = fluid.mass.data();
        const double* __restrict rho = fluid.rho.data();
        const double xi = x[i], yi = y[i];
        double n = 0, d = 0;
#pragma omp simd reduction(+ : n, d)
        for (std::int32_t j = r.begin; j < r.end; ++j) {
          const double dx = xi - x[j], dy = yi - y[j];
          const double w = k.w(std::sqrt(dx * dx + dy * dy));
          n += m[j] * w;
          d += m[j] / rho[j] * w;
        }
        num += n, den += d;
      });
      scratch[i] = num / den;  // den > 0: the self term W(0) V_i is always in the sum
    }
  });
  fluid.rho.swap(scratch);
}

}  // namespace dambreak
