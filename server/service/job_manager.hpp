#pragma once
// Owns the jobs: a bounded FIFO queue feeding worker threads that run the engine, one
// independent Simulation per job. HTTP threads only submit, read snapshots and cancel.
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "server/service/job.hpp"
#include "server/service/job_store.hpp"
#include "server/service/logger.hpp"

namespace dambreak::service {

struct QueueFull : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The open jobs' estimated memory and this one's would exceed the budget (try again later).
struct OverMemoryBudget : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What the manager admits.
struct Admission {
  std::size_t max_queue = 64;        // jobs waiting
  double memory_budget_bytes = 2e9;  // estimated peak memory (CaseCost::memory_bytes) of the open jobs that can run at once
};

class JobManager {
 public:
  // Loads the jobs kept in the store: queued ones are queued again, running ones failed as
  // interrupted. Starts `workers` threads.
  JobManager(JobStore& store, Logger log, Admission admission, int workers, double snapshot_interval = 1.0);
  ~JobManager();
  JobManager(const JobManager&) = delete;
  JobManager& operator=(const JobManager&) = delete;

  // Queues a validated case; throws QueueFull when max_queue jobs are waiting, OverMemoryBudget
  // when the largest open jobs that can run at once (one a worker), this one among them, would
  // together exceed the memory budget.
  std::shared_ptr<Job> submit(nlohmann::json case_json, CaseConfig config);
  std::shared_ptr<Job> find(const std::string& id) const;
  std::vector<std::shared_ptr<Job>> list() const;  // oldest first
  // Dismisses a queued job at once, or asks a running one to stop within one time step.
  // Returns false for a job that had already ended.
  bool dismiss(const std::shared_ptr<Job>& job);
  void shutdown();  // stops accepting, cancels running jobs (kept queued for the next start), joins workers
  std::size_t queued() const;
  // The job's results so far: the live snapshot while it runs, else read from the store
  // (the last few kept in memory), so memory does not grow with the number of finished jobs.
  std::shared_ptr<const nlohmann::json> results(const Job& job) const;
  int workers() const { return static_cast<int>(threads_.size()); }
  double memory_budget() const { return admission_.memory_budget_bytes; }
  std::size_t max_queue() const { return admission_.max_queue; }

 private:
  void work();
  void run(const std::shared_ptr<Job>& job);
  void persist(const Job& job) const;
  std::string next_id();
  // Summed estimates of the largest open jobs, one a worker, with a job of `extra` bytes among
  // them; mutex_ held.
  double committed_locked(double extra) const;

  JobStore& store_;
  Logger log_;
  const Admission admission_;
  const int parallel_;  // jobs that can run at once: the workers (at least one)
  const double snapshot_interval_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::map<std::string, std::shared_ptr<Job>> jobs_;
  long next_number_ = 1;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
  static constexpr std::size_t kCachedResults = 8;
  mutable std::mutex cache_mutex_;
  mutable std::deque<std::pair<std::string, std::shared_ptr<const nlohmann::json>>> cache_;  // most recent first
};

}  // namespace dambreak::service
