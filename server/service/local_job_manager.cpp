#include "server/service/local_job_manager.hpp"

#include <spdlog/logger.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <numeric>

#include "api/json/case_json.hpp"
#include "api/json/result_json.hpp"
#include "engine/observe/recorders.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/cost/case_cost.hpp"
#include "server/service/job_events.hpp"
#include "server/service/job_runner.hpp"

namespace dambreak::service {

LocalJobManager::LocalJobManager(JobStore& store, Logger log, Admission admission, int workers, double snapshot_interval)
    : store_(store), log_(std::move(log)), admission_(admission), parallel_(std::max(workers, 1)), snapshot_interval_(snapshot_interval) {
  for (StoredJob& stored : store_.load_all()) {
    JobRecord rec = stored.record;
    long number = 0;
    if (std::sscanf(rec.id.c_str(), "job-%ld", &number) == 1) next_number_ = std::max(next_number_, number + 1);
    std::shared_ptr<Job> job;
    try {
      job = job_of(rec.id, accept_case(stored.case_json));
    } catch (const std::exception& e) {
      log_->warn("job {}: stored case no longer valid ({}); skipped", rec.id, e.what());
      continue;
    }
    if (rec.status == JobStatus::Running) {
      rec.status = JobStatus::Failed;
      rec.message = "interrupted: the server stopped while this job ran";
      rec.finished = rec.updated = utc_now();
      log_job(log_, spdlog::level::info, rec.id, status_name(rec.status), fmt::format("job {} {} ({})", rec.id, status_name(rec.status), rec.message), {{"message", rec.message}});
    }
    job->update([&](JobRecord& r) { r = rec; });
    persist(*job);
    jobs_[rec.id] = job;
    if (rec.status == JobStatus::Accepted) queue_.push_back(job);
  }
  if (!jobs_.empty()) log_->info("restored {} jobs from {} ({} queued again)", jobs_.size(), store_.root().string(), queue_.size());
  const int share = threads_per_worker(workers);  // jobs running at once share the cores rather than outnumber them
  for (int i = 0; i < workers; ++i) threads_.emplace_back([this, share] {
    set_max_threads(share);
    work();
  });
}

LocalJobManager::~LocalJobManager() { shutdown(); }

std::string LocalJobManager::next_id() { return job_id(next_number_++); }

std::shared_ptr<Job> LocalJobManager::submit(AcceptedCase accepted) {
  std::shared_ptr<Job> job;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) throw QueueFull("the server is shutting down");
    if (queue_.size() >= admission_.max_queue) throw QueueFull("the queue holds " + std::to_string(queue_.size()) + " jobs, its limit");
    const double needed = accepted.cost.memory_bytes, committed = committed_locked(needed);
    if (committed > admission_.memory_budget_bytes)
      throw OverMemoryBudget("with this job (an estimated " + std::to_string(static_cast<long>(needed / 1e6)) + " MB), the " +
                             std::to_string(parallel_) + " largest open jobs, which can run at once (one a worker), would hold an estimated " +
                             std::to_string(static_cast<long>(committed / 1e6)) + " MB; the memory budget is " +
                             std::to_string(static_cast<long>(admission_.memory_budget_bytes / 1e6)) + " MB (--memory-budget)");
    const std::string id = next_id();
    job = new_job(id, std::move(accepted), utc_now());
    store_.save_case(id, job->case_json);
    // The results index is answerable from the start: each part the case asks for, still empty.
    auto empty = std::make_shared<const nlohmann::json>(empty_results(job->config));
    std::size_t no_frames = 0;
    store_.save_results(id, *empty, no_frames);
    job->set_results(std::move(empty));
    persist(*job);
    jobs_[id] = job;
    queue_.push_back(job);
  }
  log_job(log_, spdlog::level::info, job->id, "accepted", fmt::format("job {} accepted ({})", job->id, job->config.name), {{"case", job->config.name}});
  wake_.notify_one();
  return job;
}

// A queued job holds only its case; it takes its estimate when a worker runs it, and at most one
// job a worker runs at a time. So the peak is bounded by the largest `parallel_` estimates among
// the open jobs, not by their sum, which would refuse a long queue of small jobs for no reason.
double LocalJobManager::committed_locked(double extra) const {
  std::vector<double> open;
  for (const auto& [_, job] : jobs_)
    if (!is_terminal(job->record().status)) open.push_back(job->memory_bytes);
  if (extra > 0) open.push_back(extra);
  const auto take = std::min(open.size(), static_cast<std::size_t>(parallel_));
  std::partial_sort(open.begin(), open.begin() + static_cast<std::ptrdiff_t>(take), open.end(), std::greater<>());
  return std::accumulate(open.begin(), open.begin() + static_cast<std::ptrdiff_t>(take), 0.0);
}

std::shared_ptr<Job> LocalJobManager::find(const std::string& id) const {
  std::lock_guard lock(mutex_);
  auto it = jobs_.find(id);
  return it == jobs_.end() ? nullptr : it->second;
}

std::vector<std::shared_ptr<Job>> LocalJobManager::list() const {
  std::lock_guard lock(mutex_);
  std::vector<std::shared_ptr<Job>> out;
  for (const auto& [_, job] : jobs_) out.push_back(job);
  return out;
}

std::shared_ptr<const nlohmann::json> LocalJobManager::results(const Job& job) const {
  if (auto live = job.results()) return live;
  std::lock_guard lock(cache_mutex_);
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (it->first == job.id) {
      auto hit = *it;
      cache_.erase(it);
      cache_.push_front(hit);
      return hit.second;
    }
  auto loaded = store_.load_results(job.id);
  if (!loaded) return nullptr;
  auto shared = std::make_shared<const nlohmann::json>(std::move(*loaded));
  cache_.emplace_front(job.id, shared);
  if (cache_.size() > kCachedResults) cache_.pop_back();
  return shared;
}

std::size_t LocalJobManager::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

bool LocalJobManager::dismiss(const std::shared_ptr<Job>& job) {
  {
    std::lock_guard lock(mutex_);
    auto it = std::find(queue_.begin(), queue_.end(), job);
    if (it != queue_.end()) {  // never started: dismissed at once
      queue_.erase(it);
      job->update([](JobRecord& r) {
        r.status = JobStatus::Dismissed;
        r.message = "dismissed before it started";
        r.finished = r.updated = utc_now();
      });
      persist(*job);
      log_job(log_, spdlog::level::info, job->id, "dismissed", fmt::format("job {} dismissed (queued)", job->id));
      return true;
    }
  }
  if (is_terminal(job->record().status)) return false;
  job->cancel = true;  // the worker stops within one time step and records the dismissal
  return true;
}

bool LocalJobManager::remove(const std::shared_ptr<Job>& job) {
  {
    std::unique_lock lock(mutex_);
    if (!is_terminal(job->record().status)) return false;
    // Its record says it ended before its worker has written the last of it: wait for that.
    released_.wait_for(lock, std::chrono::seconds(5), [&] { return !running_.count(job->id); });
    if (running_.count(job->id) || !jobs_.erase(job->id)) return false;
    store_.remove(job->id);
  }
  {
    std::lock_guard lock(cache_mutex_);
    std::erase_if(cache_, [&](const auto& entry) { return entry.first == job->id; });
  }
  {
    std::lock_guard lock(sizes_mutex_);
    ended_bytes_.erase(job->id);
  }
  log_job(log_, spdlog::level::info, job->id, "deleted", fmt::format("job {} deleted", job->id));
  return true;
}

StoreUse LocalJobManager::store_use() const {
  std::vector<std::pair<std::shared_ptr<Job>, bool>> jobs;  // with whether it has ended, its last write done
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, job] : jobs_) jobs.emplace_back(job, is_terminal(job->record().status) && !running_.count(id));
  }
  StoreUse use;
  for (const auto& [job, ended] : jobs) {
    double bytes;
    if (ended) {
      std::lock_guard lock(sizes_mutex_);
      auto it = ended_bytes_.find(job->id);
      if (it == ended_bytes_.end()) it = ended_bytes_.emplace(job->id, store_.bytes(job->id)).first;
      bytes = it->second;
      use.ended.push_back({job->id, job->record().finished, bytes});
    } else {
      bytes = store_.bytes(job->id);
    }
    use.bytes += bytes;
  }
  std::stable_sort(use.ended.begin(), use.ended.end(), [](const EndedJob& a, const EndedJob& b) { return a.finished < b.finished; });
  return use;
}

void LocalJobManager::shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
    for (auto& [_, job] : jobs_)
      if (job->record().status == JobStatus::Running) job->cancel = true;
  }
  wake_.notify_all();
  for (auto& t : threads_) t.join();
  threads_.clear();
}

void LocalJobManager::work() {
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;  // queued jobs stay queued on disk for the next start
      job = queue_.front();
      queue_.pop_front();
      running_.insert(job->id);
    }
    run(job);
    std::lock_guard lock(mutex_);
    running_.erase(job->id);
    released_.notify_all();
  }
}

void LocalJobManager::persist(const Job& job) const { store_.save_record(job.record()); }

void LocalJobManager::run(const std::shared_ptr<Job>& job) {
  job->update([](JobRecord& r) { ++r.attempts; });
  log_job(log_, spdlog::level::info, job->id, "running", fmt::format("job {} running", job->id), {{"attempt", job->record().attempts}});
  const auto started = std::chrono::steady_clock::now();
  store_.begin_run(job->id, empty_results(job->config));  // an interrupted run's results go; this one writes its own from the first
  std::size_t frames_written = 0;
  RunHooks hooks;
  hooks.snapshot = [&](const Job& j, const nlohmann::json& results) { store_.save_results(j.id, results, frames_written); };
  hooks.progress = [&](const Job& j) { persist(j); };
  hooks.finish = [&](const Job& j, const nlohmann::json* results) {
    if (results) store_.save_results(j.id, *results, frames_written);
    persist(j);
  };
  hooks.server_stopping = [&] {
    std::lock_guard lock(mutex_);
    return stopping_;
  };
  hooks.ran = [this](const Job& j, const RunStats& stats) { tell_run_ended(j, stats); };
  try {
    run_job(*job, snapshot_interval_, hooks);
  } catch (const std::exception& e) {  // the files could not be written: the job's end is not on disk
    LogEvent("store").with("job", job->id).with("error", e.what()).write(log_, spdlog::level::err, fmt::format("job {}: {}", job->id, e.what()));
  }
  if (is_terminal(job->record().status)) job->set_results(nullptr);  // on disk now; read back on demand
  const JobRecord r = job->record();
  log_job(log_, spdlog::level::info, job->id, status_name(r.status), fmt::format("job {} {}{}{}", job->id, status_name(r.status), r.message.empty() ? "" : ": ", r.message),
          run_fields(r, std::chrono::steady_clock::now() - started));
}

}  // namespace dambreak::service
