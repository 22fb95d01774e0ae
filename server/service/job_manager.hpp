#pragma once
// What the HTTP API and the study manager ask of the jobs, whichever store keeps them: the
// LocalJobManager (one server, its queue in memory, its jobs in files) or the PgJobManager
// (several servers sharing one queue and one store in PostgreSQL).
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/observe/run_stats.hpp"
#include "server/service/accepted_case.hpp"
#include "server/service/job.hpp"

namespace dambreak::service {

struct QueueFull : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The open jobs' estimated memory and this one's would exceed the budget (try again later).
struct OverMemoryBudget : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The store cannot be reached or refused the operation (the database is down, say): try again later.
struct StoreUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the manager admits.
struct Admission {
  std::size_t max_queue = 64;        // jobs waiting
  double memory_budget_bytes = 2e9;  // estimated peak memory (CaseCost::memory_bytes) of the jobs this server runs at once
};

class JobManager {
 public:
  virtual ~JobManager() = default;
  // Queues an accepted case; throws QueueFull when max_queue jobs are waiting, OverMemoryBudget
  // when the jobs that could run beside it would exceed the memory budget.
  virtual std::shared_ptr<Job> submit(AcceptedCase accepted) = 0;
  virtual std::shared_ptr<Job> find(const std::string& id) const = 0;  // null when unknown
  virtual std::vector<std::shared_ptr<Job>> list() const = 0;          // oldest first
  // Dismisses a queued job at once, or asks a running one to stop within one time step (or, on
  // another server, within one lease renewal). Returns false for a job that had already ended.
  virtual bool dismiss(const std::shared_ptr<Job>& job) = 0;
  // Deletes an ended job and its results from the store (gone for every server sharing it).
  // Returns false, deleting nothing, for a job that is queued or running.
  virtual bool remove(const std::shared_ptr<Job>& job) = 0;
  // Stops accepting, stops the running jobs and queues them again for the next start, joins the workers.
  virtual void shutdown() = 0;
  virtual std::size_t queued() const = 0;
  // The job's results so far; null when none were kept.
  virtual std::shared_ptr<const nlohmann::json> results(const Job& job) const = 0;
  virtual int workers() const = 0;
  virtual double memory_budget() const = 0;
  virtual std::size_t max_queue() const = 0;

  // Told of each run this server ends, with its final figures, from the worker that ran it (the
  // metrics' job histograms). One at a time; nullptr: none.
  using RunObserver = std::function<void(const Job& job, const RunStats& stats)>;
  void observe_runs(RunObserver observer) {
    std::lock_guard lock(observer_mutex_);
    observer_ = std::move(observer);
  }

 protected:
  void tell_run_ended(const Job& job, const RunStats& stats) const {
    std::lock_guard lock(observer_mutex_);  // held while told: observe_runs(nullptr) waits for it
    if (observer_) observer_(job, stats);
  }

 private:
  mutable std::mutex observer_mutex_;
  RunObserver observer_;
};

}  // namespace dambreak::service
