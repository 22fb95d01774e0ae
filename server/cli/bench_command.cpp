// Throughput benchmark: particle-steps per second on a preset (default paper-obstacle-solid),
// with its outputs switched off so only the solver is timed; --scaling runs the whole ladder.
#include <cstdio>
#include <iostream>

#include "api/case_json.hpp"
#include "api/result_json.hpp"
#include "engine/scene/scheme_names.hpp"
#include "engine/sim/simulation.hpp"
#include "orchestration/scaling_ladder.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/option_values.hpp"

namespace dambreak::cli {

namespace {

nlohmann::json bench_row(const CaseConfig& config, const RunResult& r) {
  const RunStats& s = r.stats;
  const double particles = static_cast<double>(s.fluid_particles + s.wall_particles);
  nlohmann::json out{{"case", config.name},
                     {"status", status_name(r.status)},
                     {"message", r.message},
                     {"integrator", to_name(kIntegratorNames, config.schemes.integrator)},
                     {"boundary", to_name(kBoundaryNames, config.schemes.boundary)},
                     {"pair_precision", to_name(kPairPrecisionNames, config.schemes.pair_precision)},  // a lever of the case's
                     {"dx", config.resolution.dx}};
  out.update(api::stats_json(s));
  // Fluid-only throughput too: wall particles cost less than fluid ones.
  out["fluid_particle_steps_per_second"] = s.wall_seconds > 0 ? static_cast<double>(s.fluid_particles) * s.steps / s.wall_seconds : 0.0;
  out["ns_per_particle_step"] = s.steps > 0 ? 1e9 * s.wall_seconds / (particles * s.steps) : 0.0;
  return out;
}

int scaling_bench(double particle_steps, const Overrides& overrides) {
  nlohmann::json rows = nlohmann::json::array();
  bool all_completed = true;
  std::fprintf(stderr, "%-32s %9s %7s %8s %12s %9s\n", "case", "particles", "steps", "wall [s]", "p-steps/s", "ns/p-step");
  for (const orchestration::ScalingRung& rung : orchestration::scaling_ladder(particle_steps, overrides)) {
    const CaseConfig config = api::parse_and_validate_case(rung.case_json);
    Simulation sim(config);
    const RunResult r = sim.run();
    nlohmann::json row = bench_row(config, r);
    row["label"] = rung.label;
    const RunStats& s = r.stats;
    std::fprintf(stderr, "%-32s %9zu %7ld %8.2f %12.3g %9.1f\n", rung.label.c_str(), s.fluid_particles + s.wall_particles, s.steps,
                 s.wall_seconds, s.particle_steps_per_second, row["ns_per_particle_step"].get<double>());
    all_completed = all_completed && r.status == RunStatus::Completed;
    rows.push_back(std::move(row));
  }
  std::cout << nlohmann::json{{"levers", orchestration::engine_levers()}, {"particle_steps_per_rung", particle_steps}, {"rows", rows}}.dump(2)
            << "\n";
  return all_completed ? 0 : 3;
}

}  // namespace

int bench_command(const Args& given) {
  Args args = given;
  double scaling = 0;  // particle-steps per rung; 0: no ladder
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--scaling") continue;
    scaling = 1e8;
    if (i + 1 < args.size() && !args[i + 1].empty() && args[i + 1][0] != '-') {
      scaling = number_option("--scaling", args[i + 1], 1e5, 1e12);
      args.erase(args.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    }
    args.erase(args.begin() + static_cast<std::ptrdiff_t>(i));
    const Overrides overrides = take_overrides(args);  // e.g. schemes.pair_precision=single, on every rung
    if (!args.empty()) throw std::invalid_argument("--scaling runs its own ladder: no case or option besides it but --set");
    return scaling_bench(scaling, overrides);
  }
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
  nlohmann::json out = bench_row(config, r);
  out["levers"] = orchestration::engine_levers();
  std::cout << out.dump(2) << "\n";
  return r.status == RunStatus::Completed ? 0 : 3;
}

}  // namespace dambreak::cli
