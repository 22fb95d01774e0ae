#pragma once
// Runs one job's simulation and keeps its record and results current: the one run loop behind
// every job manager, which differ only in where a record and its results are written.
#include <functional>
#include <nlohmann/json.hpp>

#include "engine/observe/run_stats.hpp"
#include "server/service/job.hpp"

namespace dambreak::service {

struct RunHooks {
  std::function<void(const Job&, const nlohmann::json& results)> snapshot;  // results so far, while it runs
  std::function<void(const Job&)> progress;                                 // the record changed while it runs
  // The run ended: its final record, and its final results (null when it could not start, so the
  // last snapshot stands). Written together where the store allows.
  std::function<void(const Job&, const nlohmann::json* results)> finish;
  std::function<bool()> server_stopping;  // a cancelled run is then queued again, not dismissed
  std::function<void(const Job&, const RunStats&)> ran;  // the simulation ended (any status), before finish
};

// Marks the job running, runs it (stopping within a step once job.cancel is set), then records
// how it ended. Exceptions from the simulation fail the job; those from the hooks propagate.
void run_job(Job& job, double snapshot_interval, const RunHooks& hooks);

}  // namespace dambreak::service
