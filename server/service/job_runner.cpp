#include "server/service/job_runner.hpp"

#include <algorithm>
#include <memory>

#include "api/json/result_json.hpp"
#include "engine/sim/simulation.hpp"
#include "server/service/job_manager.hpp"

namespace dambreak::service {

void run_job(Job& job, double snapshot_interval, const RunHooks& hooks) {
  job.update([](JobRecord& r) {
    r.status = JobStatus::Running;
    r.started = r.updated = utc_now();
  });
  hooks.progress(job);
  std::shared_ptr<const nlohmann::json> final_results;
  try {
    Simulation sim(job.config);
    auto keep = [&](const RunResult& result) {
      auto snapshot = std::make_shared<const nlohmann::json>(api::result_json(result));
      job.set_results(snapshot);
      return snapshot;
    };
    RunControl control;
    control.progress_interval = snapshot_interval;
    control.cancel = &job.cancel;
    control.on_progress = [&](const Progress& p) {
      hooks.snapshot(job, *keep(sim.result()));
      job.update([&](JobRecord& r) {
        r.progress = p.t_end > 0 ? 100.0 * p.t / p.t_end : 100.0;
        r.simulated_time = p.t;
        r.steps = p.steps;
        r.updated = utc_now();
      });
      hooks.progress(job);
    };
    const RunResult result = sim.run(control);
    final_results = keep(result);
    if (hooks.ran) hooks.ran(job, result.stats);
    const bool stopping = hooks.server_stopping();
    job.update([&](JobRecord& r) {
      if (result.status == RunStatus::Cancelled && stopping) {  // server shutdown: run again at the next start
        r.status = JobStatus::Accepted;
        r.message = "queued again: the server stopped while this job ran";
        r.started.clear();
      } else {
        r.status = result.status == RunStatus::Completed ? JobStatus::Successful
                   : result.status == RunStatus::Cancelled ? JobStatus::Dismissed
                                                            : JobStatus::Failed;
        r.message = result.status == RunStatus::Cancelled ? "dismissed while running: " + result.message : result.message;
        r.finished = utc_now();
      }
      r.progress = result.stats.simulated_time / std::max(1e-300, job.config.time.end) * 100.0;
      r.simulated_time = result.stats.simulated_time;
      r.steps = result.stats.steps;
      r.updated = utc_now();
    });
  } catch (const StoreUnavailable&) {
    throw;  // the store, not the case: the manager decides (the job's lease lapses and it runs again)
  } catch (const std::exception& e) {
    job.update([&](JobRecord& r) {
      r.status = JobStatus::Failed;
      r.message = std::string("could not run: ") + e.what();
      r.finished = r.updated = utc_now();
    });
  }
  hooks.finish(job, final_results.get());
}

}  // namespace dambreak::service
