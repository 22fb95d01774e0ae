// Throughput benchmark: particle-steps per second on a preset (default paper-obstacle-solid),
// with its outputs switched off so only the solver is timed; --scaling runs the whole ladder.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "api/json/case_json.hpp"
#include "api/json/result_json.hpp"
#include "engine/parallel/core_round_trip.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/scene/scheme_names.hpp"
#include "engine/sim/simulation.hpp"
#include "orchestration/scaling_ladder.hpp"
#include "server/cli/case_source.hpp"
#include "server/cli/commands.hpp"
#include "server/cli/option_values.hpp"

namespace dambreak::cli {

namespace {

// The cache-line round trip between two threads of this process (core_round_trip.hpp), none on a
// machine of one CPU: which of a VM's spells a timing had, on one thread as on two.
ThreadTeam round_trip_team() { return ThreadTeam(std::thread::hardware_concurrency() >= 2 ? 2 : 1); }
nlohmann::json json_or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
std::string text_or_dash(const std::optional<double>& v) { return v ? std::to_string(std::lround(*v)) : "-"; }

// A run between two round-trip probes (the spell can change within a run).
struct TimedRun {
  RunResult result;
  std::optional<double> trip_before, trip_after;
};
TimedRun timed_run(const CaseConfig& config, ThreadTeam& probe_team) {
  TimedRun t;
  t.trip_before = core_round_trip_ns(probe_team);
  t.result = Simulation(config).run();
  t.trip_after = core_round_trip_ns(probe_team);
  return t;
}

nlohmann::json bench_row(const CaseConfig& config, const TimedRun& t) {
  const RunResult& r = t.result;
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
  out["core_round_trip_ns"] = {{"before", json_or_null(t.trip_before)}, {"after", json_or_null(t.trip_after)}};
  return out;
}

int scaling_bench(double particle_steps, const Overrides& overrides) {
  nlohmann::json rows = nlohmann::json::array();
  bool all_completed = true;
  ThreadTeam probe_team = round_trip_team();
  std::fprintf(stderr, "%-32s %9s %7s %8s %12s %9s %13s\n", "case", "particles", "steps", "wall [s]", "p-steps/s", "ns/p-step", "round trip ns");
  for (const orchestration::ScalingRung& rung : orchestration::scaling_ladder(particle_steps, overrides)) {
    const CaseConfig config = api::parse_and_validate_case(rung.case_json);
    const TimedRun t = timed_run(config, probe_team);
    nlohmann::json row = bench_row(config, t);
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
  ThreadTeam probe_team = round_trip_team();
  const TimedRun t = timed_run(config, probe_team);
  nlohmann::json out = bench_row(config, t);
  out["levers"] = orchestration::engine_levers();
  std::cout << out.dump(2) << "\n";
  return t.result.status == RunStatus::Completed ? 0 : 3;
}

}  // namespace dambreak::cli
