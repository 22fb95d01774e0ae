#include <algorithm>

#include "api/json/case_json.hpp"
#include "engine/sim/simulation.hpp"
#include "orchestration/stability/stability_report.hpp"

namespace dambreak::orchestration {

StabilityRow run_stability_case(const StabilityCase& sc) {
  StabilityRow row{sc.group, sc.name, expect_name(sc.expect)};
  const CaseConfig config = api::parse_and_validate_case(sc.case_json);
  Simulation sim(config);
  const RunResult r = sim.run();
  row.particles = r.stats.fluid_particles + r.stats.wall_particles;
  row.status = status_name(r.status);
  row.reason = r.message;
  row.wall_seconds = r.stats.wall_seconds;
  row.steps = r.stats.steps;
  row.simulated = r.stats.simulated_time;
  row.max_density_deviation = r.stats.max_density_deviation;
  row.lost = r.stats.particles_lost;
  if (r.energy && !r.energy->samples.empty()) {
    const double e0 = r.energy->initial_total;
    row.energy_drift = r.energy->samples.back().total() / e0 - 1;
    // Growth beyond the work the walls did: energy created by the scheme itself.
    for (const auto& s : r.energy->samples) row.energy_growth = std::max(row.energy_growth, (s.total() - s.wall_work) / e0 - 1);
    row.wall_work = r.energy->samples.back().wall_work / e0;
  }
  row.as_expected = sc.expect == Expect::Either || (sc.expect == Expect::Completes) == (r.status == RunStatus::Completed);
  return row;
}

}  // namespace dambreak::orchestration
