#pragma once
// Samples each observable the case asks for, at its own times, and nothing else: one recorder
// for each row of the output table that the case requests.
#include <memory>
#include <vector>

#include "engine/observe/free_surface.hpp"
#include "engine/observe/recorder.hpp"

namespace dambreak {

class Recorders {
 public:
  Recorders(const CaseConfig& config, const std::vector<Box>& obstacle_solids);
  double next_due() const;         // the earliest upcoming sample time; +inf if none
  double next_pinned() const;      // the same over the recorders that the time step lands on
  bool any_due(double t) const;    // something is to be sampled at time t
  void record_due(const StateView& view);
  void fill(RunResult& out) const;  // copies what was recorded so far

 private:
  FreeSurface surface_;
  std::vector<std::unique_ptr<Recorder>> recorders_;  // in the output table's order
};

// The result of a case before its first step: the parts it will produce, still empty.
RunResult initial_result(const CaseConfig& config);

}  // namespace dambreak
