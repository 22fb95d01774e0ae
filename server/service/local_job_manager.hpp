#pragma once
// The jobs of one server: a bounded FIFO queue in memory feeding worker threads that run the
// engine, one independent Simulation per job, every job kept in the file store. HTTP threads
// only submit, read snapshots and cancel.
#include <condition_variable>
#include <deque>
#include <set>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "server/service/job.hpp"
#include "server/service/job_manager.hpp"
#include "server/service/job_store.hpp"
#include "server/service/logger.hpp"

namespace dambreak::service {

class LocalJobManager final : public JobManager {
 public:
  // Loads the jobs kept in the store: queued ones are queued again, running ones failed as
  // interrupted. Starts `workers` threads.
  LocalJobManager(JobStore& store, Logger log, Admission admission, int workers, double snapshot_interval = 1.0);
  ~LocalJobManager() override;
  LocalJobManager(const LocalJobManager&) = delete;
  LocalJobManager& operator=(const LocalJobManager&) = delete;

  // Queues a validated case; throws QueueFull when max_queue jobs are waiting, OverMemoryBudget
  // when the largest open jobs that can run at once (one a worker), this one among them, would
  // together exceed the memory budget.
  std::shared_ptr<Job> submit(AcceptedCase accepted) override;
  std::shared_ptr<Job> find(const std::string& id) const override;
  std::vector<std::shared_ptr<Job>> list() const override;  // oldest first
  // Dismisses a queued job at once, or asks a running one to stop within one time step.
  // Returns false for a job that had already ended.
  bool dismiss(const std::shared_ptr<Job>& job) override;
  bool remove(const std::shared_ptr<Job>& job) override;
  StoreUse store_use() const override;
  void shutdown() override;  // stops accepting, cancels running jobs (kept queued for the next start), joins workers
  std::size_t queued() const override;
  // The job's results so far: the live snapshot while it runs, else read from the store
  // (the last few kept in memory), so memory does not grow with the number of finished jobs.
  std::shared_ptr<const nlohmann::json> results(const Job& job) const override;
  int workers() const override { return static_cast<int>(threads_.size()); }
  double memory_budget() const override { return admission_.memory_budget_bytes; }
  std::size_t max_queue() const override { return admission_.max_queue; }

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
  std::set<std::string> running_;  // jobs a worker holds, until its last write
  std::condition_variable released_;  // a worker let go of a job
  long next_number_ = 1;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
  static constexpr std::size_t kCachedResults = 8;
  mutable std::mutex sizes_mutex_;
  mutable std::map<std::string, double> ended_bytes_;  // an ended job's files no longer change
  mutable std::mutex cache_mutex_;
  mutable std::deque<std::pair<std::string, std::shared_ptr<const nlohmann::json>>> cache_;  // most recent first
};

}  // namespace dambreak::service
