// Throughput benchmark: particle-steps per second on a preset (default paper-obstacle-solid),
// with its outputs switched off so only the solver is timed.
#include <iostream>

#include "api/case_json.hpp"
#include "api/result_json.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "engine/scene/scheme_names.hpp"
#include "engine/sim/simulation.hpp"

namespace dambreak::cli {

int bench_command(const Args& given) {
  Args args = given;
  bool has_source = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--set") ++i;  // skip its key=value
    else has_source = has_source || args[i] == "--preset" || (!args[i].empty() && args[i][0] != '-');
  }
  if (!has_source) args.insert(args.begin(), {"--preset", "paper-obstacle-solid"});
  const CaseSource source = take_case_source(args);
  if (!args.empty()) throw std::invalid_argument("unknown option '" + args.front() + "'");
  nlohmann::json body = load_case_json(source);
  body.erase("outputs");
  body.erase("validation");
  const CaseConfig config = api::parse_and_validate_case(body);
  Simulation sim(config);
  const RunResult r = sim.run();
  const RunStats& s = r.stats;
  nlohmann::json out{{"case", config.name},
                     {"status", status_name(r.status)},
                     {"message", r.message},
                     {"integrator", to_name(kIntegratorNames, config.schemes.integrator)},
                     {"boundary", to_name(kBoundaryNames, config.schemes.boundary)}};
  out.update(api::stats_json(r.stats));
  // Fluid-only throughput too: wall particles cost less than fluid ones.
  out["fluid_particle_steps_per_second"] = s.wall_seconds > 0 ? static_cast<double>(s.fluid_particles) * s.steps / s.wall_seconds : 0.0;
  std::cout << out.dump(2) << "\n";
  return r.status == RunStatus::Completed ? 0 : 3;
}

}  // namespace dambreak::cli
