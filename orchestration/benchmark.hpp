#pragma once
// One timed run of a case for `dambreak bench`: its result between two probes of the cores'
// cache-line round trip, and the row of figures the benchmark prints for it.
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/parallel/threads.hpp"
#include "engine/sim/simulation.hpp"

namespace dambreak::orchestration {

// The team that probes the round trip: two threads, or one on a machine of one CPU.
ThreadTeam round_trip_team();

// A run between two round-trip probes (the spell can change within a run).
struct TimedRun {
  RunResult result;
  std::optional<double> trip_before, trip_after;
};
TimedRun timed_run(const CaseConfig& config, ThreadTeam& probe_team);

// The case's schemes, its run's figures, the fluid-only throughput and the round trips.
nlohmann::json bench_row(const CaseConfig& config, const TimedRun& run);

}  // namespace dambreak::orchestration
