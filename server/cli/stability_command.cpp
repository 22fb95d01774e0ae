// dambreak stability [--fast] [--out docs/stability.md]: runs the stiff and extreme cases and
// publishes, for each, whether it completed or what stopped it, its cost, its worst density
// deviation, energy drift and particles lost.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "api/case_json.hpp"
#include "api/stability_suite.hpp"
#include "engine/sim/simulation.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/stability_report.hpp"

namespace dambreak::cli {

StabilityRow run_stability_case(const api::StabilityCase& sc) {
  StabilityRow row{sc.group, sc.name, api::expect_name(sc.expect)};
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
  row.as_expected = sc.expect == api::Expect::Either || (sc.expect == api::Expect::Completes) == (r.status == RunStatus::Completed);
  return row;
}

int stability_command(const Args& args) {
  bool fast = false;
  std::string out = "docs/stability.md";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--fast") fast = true;
    else if (args[i] == "--out" && i + 1 < args.size()) out = args[++i];
    else throw std::invalid_argument("unknown option '" + args[i] + "'");
  }
  std::vector<StabilityRow> rows;
  for (const auto& sc : api::stability_suite(fast)) {
    std::fprintf(stderr, "%-22s %-55s ", sc.group.c_str(), sc.name.c_str());
    rows.push_back(run_stability_case(sc));
    const StabilityRow& r = rows.back();
    std::fprintf(stderr, "%s in %.1f s%s%s\n", r.status.c_str(), r.wall_seconds, r.reason.empty() ? "" : ": ", r.reason.c_str());
  }
  std::ofstream(out) << stability_markdown(rows, fast);
  std::cerr << "wrote " << out << "\n";
  int unexpected = 0;
  for (const auto& r : rows) unexpected += !r.as_expected || (r.status == "completed" && r.lost > 0);
  return unexpected == 0 ? 0 : 3;
}

}  // namespace dambreak::cli
