#include "engine/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "engine/parallel/threads.hpp"

namespace dambreak {

Simulation::Simulation(CaseConfig config)
    : team_(max_threads()),
      cfg_(std::move(config)),
      scene_(build_scene(cfg_)),
      fluid_cells_(scene_.grid),
      wall_cells_(scene_.grid, CellList::Density::Sparse),
      rates_(cfg_, scene_.wall_spacing, SphRates::FluidLanes::TwoWhereAvailable, &team_),
      integrator_(make_integrator(cfg_.schemes.integrator, &team_)),
      recorders_(cfg_, scene_.obstacle_solids),
      guard_(cfg_, scene_, cfg_.guard.dt_floor_ratio * acoustic_time_step(cfg_), &team_),
      stores_{&scene_.fluid, &scene_.walls} {
  wall_cells_.rebuild(scene_.walls, {}, &team_);
  if (walls_from_fluid(cfg_.schemes.boundary)) no_penetration_.emplace(cfg_.resolution.dx);
  if (cfg_.schemes.shifting == ShiftingKind::Fickian) shifting_.emplace(cfg_.schemes.kernel, smoothing_length(cfg_), &team_);
  if (cfg_.tank.overtopping == OvertoppingKind::Outflow) overtopping_.emplace(cfg_);
  initial_fluid_ = scene_.fluid.size();
  if (cfg_.physics.manning_n > 0)
    bed_friction_.emplace(cfg_.physics.manning_n, cfg_.physics.gravity, cfg_.resolution.dx, cfg_.tank.length);
  rates_fn_ = [this] { compute_rates(); };
  initial_energy_ = fluid_energy(scene_.fluid, rates_.eos(), cfg_.physics.gravity, 0).total();
  integrator_->start(stores_, rates_fn_);
  record();
}

void Simulation::compute_rates() {
  last_rates_ = rates_.compute(scene_.fluid, fluid_cells_, scene_.walls, wall_cells_, scene_.walls_move);
  if (bed_friction_) bed_friction_->add(scene_.fluid, &team_);
  ++evaluations_;
}

// Monaghan & Kos (1999): dt = CFL min(min_i sqrt(h / |a_i|), min_i h / (c_i + max_j |mu_ij|)),
// and the viscous limit with laminar viscosity,
// shortened to land exactly on the next sample time or the end.
double Simulation::next_time_step() const {
  const double h = rates_.h();
  const double by_force = last_rates_.max_accel > 0 ? std::sqrt(h / last_rates_.max_accel) : std::numeric_limits<double>::infinity();
  const double by_sound = h / (std::max(last_rates_.max_c, rates_.eos().c0) + last_rates_.max_mu);
  double dt = cfg_.time.cfl * std::min(by_force, by_sound);
  // Laminar viscosity: the explicit diffusion limit dt <= 0.125 h^2 / nu (Morris et al. 1997).
  if (cfg_.physics.viscosity != ViscosityKind::Artificial) dt = std::min(dt, 0.125 * h * h / cfg_.physics.nu);
  const double next_stop = std::min(recorders_.next_pinned(), cfg_.time.end);
  if (t_ + dt > next_stop) dt = next_stop - t_;
  else if (t_ + 1.5 * dt > next_stop) dt = 0.5 * (next_stop - t_);  // avoid a sliver step after this one
  return dt;
}

bool Simulation::step() {
  if (status_ != RunStatus::Running) return false;
  const double dt = next_time_step();
  integrator_->step(dt, stores_, rates_fn_);        // predictor, rates (re-sorted), corrector
  t_ += dt, ++steps_;
  wall_work_ += last_rates_.wall_power * dt;  // power at the step's (last) evaluation
  dt_min_ = steps_ == 1 ? dt : std::min(dt_min_, dt);
  dt_max_ = std::max(dt_max_, dt);
  after_step(dt);                                   // wall density floor, no-penetration, shifting, Shepard filter
  if (overtopping_) let_out_overtopping();
  auto failure = guard_.check(scene_.fluid, dt, t_, steps_);
  if (!failure && steps_ % kEnergyCheckEvery == 0) {
    const double e = fluid_energy(scene_.fluid, rates_.eos(), cfg_.physics.gravity, t_).total();
    failure = guard_.check_energy((e + outflow_energy_ - wall_work_ - initial_energy_) / initial_energy_, t_, steps_);
  }
  if (failure) {
    finish(RunStatus::Failed, *failure);
    return false;
  }
  record();
  if (t_ >= cfg_.time.end - 1e-12) {
    finish(RunStatus::Completed, "");
    return false;
  }
  return true;
}

void Simulation::after_step(double dt) {
  // Walls never pull on the fluid: their density is kept at or above rho0 (as DualSPHysics does).
  scene_.walls.rho = scene_.walls.rho.max(cfg_.physics.rho0);
  if (no_penetration_) {
    const NoPenetration::Outcome o =
        no_penetration_->apply(scene_.fluid, scene_.walls, wall_cells_, scene_.walls.vx, scene_.walls.vy, &team_);  // (their own motion)
    no_penetration_corrections_ += o.corrected;
    wall_work_ += o.work;  // the walls stopped that motion: their work, or the energy check would count it as made
  }
  if (shifting_) shifting_->apply(dt, scene_.fluid, fluid_cells_, scene_.walls, wall_cells_);
  if (cfg_.schemes.shepard_every > 0 && steps_ % cfg_.schemes.shepard_every == 0) rates_.shepard(scene_.fluid, fluid_cells_, scratch_);
}

void Simulation::let_out_overtopping() {
  const Overtopping::Outcome o = overtopping_->remove(scene_.fluid, rates_.eos());
  if (o.removed == 0) return;
  if (overtopped_.particles == 0) overtopped_.first_t = t_;
  overtopped_.particles += o.removed;
  overtopped_.volume += o.mass / cfg_.physics.rho0;
  outflow_energy_ += o.energy.total();
  // The store lost particles: index it again before anything samples it (the sort keeps the order).
  fluid_cells_.rebuild(scene_.fluid, {}, &team_);
}

void Simulation::record() {
  if (!recorders_.any_due(t_)) return;  // most steps sample nothing: skip the equation-of-state pass
  rates_.eos().update(scene_.fluid, &team_);   // pressures of the state being sampled
  recorders_.record_due({scene_.fluid, fluid_cells_, rates_, t_, wall_work_, outflow_energy_, &team_});
}

void Simulation::finish(RunStatus status, std::string message) {
  status_ = status;
  message_ = std::move(message);
}

RunResult Simulation::run(const RunControl& control) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const double wall_before = wall_seconds_;
  auto after = [](clock::time_point t, double seconds) { return t + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(seconds)); };
  auto next_report = after(start, control.progress_interval);
  auto report = [&] {
    if (control.on_progress) control.on_progress({t_, cfg_.time.end, steps_, wall_seconds_});
  };
  while (status_ == RunStatus::Running) {
    if (control.cancel && control.cancel->load(std::memory_order_relaxed)) {
      finish(RunStatus::Cancelled, "cancelled at t = " + std::to_string(t_) + " s");
      break;
    }
    step();
    const auto now = clock::now();
    wall_seconds_ = wall_before + std::chrono::duration<double>(now - start).count();
    if (now >= next_report) {
      report();
      const auto done = clock::now();
      next_report = after(done, control.wait_after(std::chrono::duration<double>(done - now).count()));
    }
  }
  wall_seconds_ = wall_before + std::chrono::duration<double>(clock::now() - start).count();
  report();
  return result();
}

RunResult Simulation::result() const {
  RunResult r;
  r.status = status_;
  r.message = message_;
  RunStats& s = r.stats;
  s.dx = cfg_.resolution.dx, s.h = smoothing_length(cfg_);
  s.fluid_particles = initial_fluid_;  // at the start (water over the walls leaves: stats.overtopped)
  s.wall_particles = scene_.walls.size();
  s.steps = steps_;
  s.rate_evaluations = evaluations_;
  s.simulated_time = t_;
  s.wall_seconds = wall_seconds_;
  s.threads = team_.size();
  s.particle_steps_per_second = wall_seconds_ > 0 ? static_cast<double>(s.fluid_particles + s.wall_particles) * steps_ / wall_seconds_ : 0;
  s.dt_min = dt_min_, s.dt_max = dt_max_;
  s.max_density_deviation = guard_.max_density_deviation();
  s.particles_lost = guard_.particles_lost();
  s.no_penetration_corrections = no_penetration_corrections_;
  if (overtopping_) s.overtopped = overtopped_;
  s.scene = scene_.summary;
  recorders_.fill(r);
  return r;
}

}  // namespace dambreak
