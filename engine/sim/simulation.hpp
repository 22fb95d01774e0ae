#pragma once
// One dam-break simulation: owns its particles, neighbour lists, integrator and recorders, and
// nothing global, so one process runs many at once. Throws CaseError from the constructor on a
// case that cannot run; a run that goes unstable ends with status Failed and the reason.
#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>

#include "engine/integrators/integrator.hpp"
#include "engine/neighbours/cell_list.hpp"
#include "engine/observe/recorders.hpp"
#include "engine/physics/bed_friction.hpp"
#include "engine/physics/no_penetration.hpp"
#include "engine/physics/particle_shifting.hpp"
#include "engine/physics/sph_rates.hpp"
#include "engine/scene/scene.hpp"
#include "engine/observe/run_result.hpp"
#include "engine/sim/overtopping.hpp"
#include "engine/sim/stability_guard.hpp"

namespace dambreak {

struct Progress {
  double t = 0, t_end = 0;
  long steps = 0;
  double wall_seconds = 0;
};

struct RunControl {
  // Called from the simulating thread every `progress_interval` wall seconds (and at the end);
  // the simulation may be read (result()) from inside it. A slow callback is called less often:
  // the next call waits for kProgressShare's worth of stepping (a service snapshot of many frames
  // once took longer than the interval, and then ran after every step: 2.2 s of work took 126 s).
  std::function<void(const Progress&)> on_progress;
  double progress_interval = 0.5;
  static constexpr double kProgressShare = 0.1;  // most of the wall time the callback may take
  const std::atomic<bool>* cancel = nullptr;  // checked every step
  // Seconds of stepping after a callback that took `took` seconds, before the next one.
  double wait_after(double took) const { return std::max(progress_interval, took * (1 - kProgressShare) / kProgressShare); }
};

class Simulation {
 public:
  explicit Simulation(CaseConfig config);

  RunResult run(const RunControl& control = {});
  // One time step; false once the run is over (end time, failure or cancellation).
  bool step();
  RunResult result() const;  // everything recorded so far
  double time() const { return t_; }
  long steps() const { return steps_; }
  const CaseConfig& config() const { return cfg_; }
  const ParticleStore& fluid() const { return scene_.fluid; }
  const ParticleStore& walls() const { return scene_.walls; }

 private:
  double next_time_step() const;
  void compute_rates();
  void after_step(double dt);
  void let_out_overtopping();
  void record();
  void finish(RunStatus status, std::string message);

  // The threads of every parallel pass, as many as the OpenMP setting (OMP_NUM_THREADS,
  // omp_set_num_threads) of the thread that built the simulation; first, so that the parts
  // below that keep a pointer to it are destroyed before it.
  ThreadTeam team_;
  CaseConfig cfg_;
  Scene scene_;
  CellList fluid_cells_, wall_cells_;
  SphRates rates_;
  std::optional<ParticleShifting> shifting_;
  std::optional<NoPenetration> no_penetration_;  // walls that take their state from the fluid
  std::optional<BedFriction> bed_friction_;  // where physics.manning_n > 0
  std::optional<Overtopping> overtopping_;  // where tank.overtopping = "outflow"
  std::unique_ptr<Integrator> integrator_;
  Recorders recorders_;
  StabilityGuard guard_;
  RatesFn rates_fn_;
  ParticleStore* stores_[2];
  Field scratch_;
  RateSummary last_rates_;
  static constexpr long kEnergyCheckEvery = 10;  // steps between energy-budget checks (an O(N) pass)
  std::size_t no_penetration_corrections_ = 0;
  std::size_t initial_fluid_ = 0;
  RunStats::Overtopped overtopped_;
  double outflow_energy_ = 0;  // what the water over the walls took out of the run [J]
  double t_ = 0, dt_min_ = 0, dt_max_ = 0, wall_seconds_ = 0, wall_work_ = 0, initial_energy_ = 0;
  long steps_ = 0, evaluations_ = 0;
  RunStatus status_ = RunStatus::Running;
  std::string message_;
};

}  // namespace dambreak
