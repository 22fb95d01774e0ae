#pragma once
// Samples each observable the case asks for, at its own times, and nothing else.
#include <limits>
#include <optional>

#include "engine/neighbours/cell_list.hpp"
#include "engine/observe/field_samplers.hpp"
#include "engine/observe/free_surface.hpp"
#include "engine/physics/sph_rates.hpp"
#include "engine/reference/shallow_water.hpp"
#include "engine/scene/scene.hpp"
#include "engine/observe/run_result.hpp"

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
  ThreadTeam* team = nullptr;          // the simulation's, for re-sorting the fluid into cell order
};

class Recorders {
 public:
  Recorders(const CaseConfig& config, const std::vector<Box>& obstacle_solids);
  double next_due() const;         // the earliest upcoming sample time; +inf if none
  bool any_due(double t) const;    // something is to be sampled at time t
  void record_due(const StateView& view);
  void fill(RunResult& out) const;  // copies what was recorded so far

 private:
  void compare_profile(const StateView& view);
  ProtocolComparison protocol_comparison(double t) const;  // after surface_.index()

  const CaseConfig& cfg_;
  FreeSurface surface_;
  double x_dam_ = 0;
  std::optional<ScheduleCursor> front_at_, gauges_at_, probes_at_, frames_at_, energy_at_, validation_at_;
  std::optional<ScheduleCursor> splash_at_, runup_at_, wall_pressure_at_, cavities_at_;
  std::optional<HeightSeries> splash_, runup_;
  std::optional<WallPressureSeries> wall_pressure_;
  std::optional<CavitySeries> cavities_;
  std::optional<CavityFinder> cavity_finder_;
  std::optional<FrontSeries> front_;
  std::optional<GaugeSeries> gauges_;
  std::optional<ProbeSeries> probes_;
  std::vector<Frame> frames_;
  std::optional<EnergySeries> energy_;
  std::optional<ValidationResult> validation_;
  std::optional<DamBreakSolution> exact_;
};

// The result of a case before its first step: the parts it will produce, still empty.
RunResult initial_result(const CaseConfig& config);

}  // namespace dambreak
