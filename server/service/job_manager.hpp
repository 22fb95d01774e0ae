#pragma once
// What the HTTP API and the study manager ask of the jobs, whichever store keeps them: the
// LocalJobManager (one server, its queue in memory, its jobs in files) or the PgJobManager
// (several servers sharing one queue and one store in PostgreSQL).
#include <cstddef>
#include <functional>
#include <map>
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

// What the store holds, for retention (retention.hpp): its jobs' bytes in all, and the ended jobs
// with their bytes and end times, those that ended first first.
struct EndedJob {
  std::string id;
  std::string finished;  // utc_now()'s form
  double bytes = 0;
};
struct StoreUse {
  double bytes = 0;  // every job's, ended or not
  std::vector<EndedJob> ended;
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
  // What the jobs take in the store (files' sizes; PostgreSQL's stored sizes of their rows).
  virtual StoreUse store_use() const = 0;
  // Stops accepting, stops the running jobs and queues them again for the next start, joins the workers.
  virtual void shutdown() = 0;
  virtual std::size_t queued() const = 0;
  // The job's results so far; null when none were kept.
  virtual std::shared_ptr<const nlohmann::json> results(const Job& job) const = 0;
  virtual int workers() const = 0;
  virtual double memory_budget() const = 0;
  virtual std::size_t max_queue() const = 0;

  // Told of each run this server ends, with its final figures, from the worker that ran it (the
  // metrics' job histograms, retention's sweep). One call at a time. Returns the key that
  // forget_observer takes, which waits for a call in progress.
  using RunObserver = std::function<void(const Job& job, const RunStats& stats)>;
  int observe_runs(RunObserver observer) {
    std::lock_guard lock(observer_mutex_);
    observers_.emplace(++last_observer_, std::move(observer));
    return last_observer_;
  }
  void forget_observer(int key) {
    std::lock_guard lock(observer_mutex_);
    observers_.erase(key);
  }

 protected:
  void tell_run_ended(const Job& job, const RunStats& stats) const {
    std::lock_guard lock(observer_mutex_);  // held while told: forget_observer waits for it
    for (const auto& [_, observer] : observers_) observer(job, stats);
  }

 private:
  mutable std::mutex observer_mutex_;
  std::map<int, RunObserver> observers_;
  int last_observer_ = 0;
};

}  // namespace dambreak::service
