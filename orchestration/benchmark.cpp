#include "orchestration/benchmark.hpp"

#include <fstream>
#include <optional>
#include <string>
#include <thread>

#include "api/json/result_json.hpp"
#include "engine/parallel/core_round_trip.hpp"
#include "engine/scene/scheme_names.hpp"

namespace dambreak::orchestration {

namespace {
nlohmann::json json_or_null(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

// The process's peak resident memory (VmHWM in /proc/self/status, Linux), none where unreadable.
std::optional<double> peak_rss_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::stod(line.substr(6));  // in kB
  return std::nullopt;
}
}  // namespace

// The cache-line round trip between two threads of this process (core_round_trip.hpp), none on a
// machine of one CPU: which of a VM's spells a timing had, on one thread as on two.
ThreadTeam round_trip_team() { return ThreadTeam(std::thread::hardware_concurrency() >= 2 ? 2 : 1); }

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
  out["peak_rss_bytes"] = json_or_null(peak_rss_bytes());  // of the process so far: a ladder's rungs grow, so each its own
  return out;
}

}  // namespace dambreak::orchestration
