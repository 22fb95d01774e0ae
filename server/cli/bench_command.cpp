// Throughput benchmark: particle-steps per second on a preset (default paper-obstacle-solid),
// with its outputs switched off so only the solver is timed; --scaling runs the whole ladder.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "api/json/case_json.hpp"
#include "engine/parallel/threads.hpp"
#include "orchestration/benchmark.hpp"
#include "orchestration/scaling_ladder.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/option_values.hpp"

namespace dambreak::cli {

namespace {

std::string text_or_dash(const std::optional<double>& v) { return v ? std::to_string(std::lround(*v)) : "-"; }

int scaling_bench(double particle_steps, const Overrides& overrides) {
  nlohmann::json rows = nlohmann::json::array();
  bool all_completed = true;
  ThreadTeam probe_team = orchestration::round_trip_team();
  std::fprintf(stderr, "%-32s %9s %7s %8s %12s %9s %13s\n", "case", "particles", "steps", "wall [s]", "p-steps/s", "ns/p-step", "round trip ns");
  for (const orchestration::ScalingRung& rung : orchestration::scaling_ladder(particle_steps, overrides)) {
    const CaseConfig config = api::parse_and_validate_case(rung.case_json);
    const orchestration::TimedRun t = orchestration::timed_run(config, probe_team);
    nlohmann::json row = orchestration::bench_row(config, t);
    row["label"] = rung.label;
    const RunStats& s = t.result.stats;
    const std::string trips = text_or_dash(t.trip_before) + "/" + text_or_dash(t.trip_after);
    std::fprintf(stderr, "%-32s %9zu %7ld %8.2f %12.3g %9.1f %13s\n", rung.label.c_str(), s.fluid_particles + s.wall_particles, s.steps,
                 s.wall_seconds, s.particle_steps_per_second, row["ns_per_particle_step"].get<double>(), trips.c_str());
    all_completed = all_completed && t.result.status == RunStatus::Completed;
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
  ThreadTeam probe_team = orchestration::round_trip_team();
  const orchestration::TimedRun t = orchestration::timed_run(config, probe_team);
  nlohmann::json out = orchestration::bench_row(config, t);
  out["levers"] = orchestration::engine_levers();
  std::cout << out.dump(2) << "\n";
  return t.result.status == RunStatus::Completed ? 0 : 3;
}

}  // namespace dambreak::cli
