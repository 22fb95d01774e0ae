#pragma once
// One observable's recorder: it samples the state at its own times and copies what it recorded
// into the result. Each output of the table (output_table.hpp) has one.
#include <algorithm>
#include <limits>
#include <vector>

#include "engine/neighbours/cell_list.hpp"
#include "engine/observe/free_surface.hpp"
#include "engine/observe/run_result.hpp"
#include "engine/physics/sph_rates.hpp"
#include "engine/scene/scene.hpp"

namespace dambreak {

class ScheduleCursor {  // walks through the sample times of one Schedule
 public:
  explicit ScheduleCursor(Schedule s);
  double next() const;
  bool due(double t) const { return t >= next() - 1e-9 * std::max(1.0, t); }
  void advance() { ++k_; }

 private:
  Schedule s_;
  std::size_t k_ = 0;
};

struct StateView {
  ParticleStore& fluid;  // may be re-sorted into cell order before interpolating
  CellList& cells;
  const SphRates& rates;
  double t;
  double wall_work = 0;  // work the walls have done on the fluid so far
  double outflow = 0;    // energy the water over the walls has taken out of the run so far
  ThreadTeam* team = nullptr;          // the simulation's, for re-sorting the fluid into cell order
};

// What a recorder is built from: the case, its obstacles' solid boxes and the dam's position.
struct RecorderSetup {
  const CaseConfig& config;
  const std::vector<Box>& obstacle_solids;
  double x_dam = 0;  // the reservoir's downstream face [m]
};

class Recorder {
 public:
  explicit Recorder(Schedule when) : at_(std::move(when)) {}
  virtual ~Recorder() = default;
  double next_due() const { return at_.next(); }
  bool due(double t) const { return at_.due(t); }
  // Whether its samples read the free surface, which the set then indexes once for all of them.
  virtual bool reads_surface() const { return false; }
  // Whether the time step lands on its sample times (else it samples at the first step's end at or
  // past each one, and records that step's time).
  virtual bool pins_time_step() const { return true; }
  void record(const StateView& view, const FreeSurface& surface) {
    sample(view, surface);
    at_.advance();
  }
  virtual void fill(RunResult& out) const = 0;  // copies what was recorded so far

 protected:
  virtual void sample(const StateView& view, const FreeSurface& surface) = 0;

 private:
  ScheduleCursor at_;
};

}  // namespace dambreak
