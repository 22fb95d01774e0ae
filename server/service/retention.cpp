#include "server/service/retention.hpp"

#include <spdlog/fmt/fmt.h>

#include <unordered_map>

namespace dambreak::service {

std::vector<std::string> jobs_to_expire(const RetentionPolicy& policy, const StoreUse& use, std::chrono::system_clock::time_point now,
                                        const std::set<std::string>& needed) {
  std::vector<std::string> out;
  double bytes = use.bytes;
  const auto cutoff = now - std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(policy.max_age_seconds));
  for (const EndedJob& j : use.ended) {  // those that ended first first
    if (needed.count(j.id)) continue;
    const auto finished = parse_utc(j.finished);
    const bool too_old = policy.max_age_seconds > 0 && finished && *finished < cutoff;
    const bool over = policy.max_bytes > 0 && bytes > policy.max_bytes;
    if (!too_old && !over) continue;  // a later one may still be too old (ends are not ages when clocks differ)
    out.push_back(j.id);
    bytes -= j.bytes;
  }
  return out;
}

Retention::Retention(RetentionPolicy policy, JobManager& jobs, StudyManager& studies, Logger log, std::chrono::milliseconds every)
    : policy_(policy), jobs_(jobs), studies_(studies), log_(std::move(log)), every_(every) {
  thread_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait_for(lock, every_, [&] { return stopping_ || due_; });
      if (stopping_) return;
      due_ = false;
      lock.unlock();
      try {
        sweep();
      } catch (const std::exception& e) {  // the store is down, say: the next sweep tries again
        LogEvent("store").with("error", e.what()).write(log_, spdlog::level::warn, fmt::format("retention: {}", e.what()));
      }
      lock.lock();
    }
  });
  if (policy_.max_bytes > 0)
    observer_ = jobs_.observe_runs([this](const Job&, const RunStats&) {
      std::lock_guard lock(mutex_);
      due_ = true;
      wake_.notify_one();
    });
}

Retention::~Retention() {
  if (observer_) jobs_.forget_observer(observer_);
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

Retention::Sweep Retention::sweep() {
  std::lock_guard one_at_a_time(sweeping_);
  Sweep done;
  studies_.settle();
  if (policy_.max_age_seconds > 0)
    done.studies = studies_.expire(std::chrono::system_clock::now() -
                                   std::chrono::duration_cast<std::chrono::system_clock::duration>(std::chrono::duration<double>(policy_.max_age_seconds)));
  const StoreUse use = jobs_.store_use();
  done.bytes_before = done.bytes_after = use.bytes;
  const std::vector<std::string> expired = jobs_to_expire(policy_, use, std::chrono::system_clock::now(), studies_.jobs_needed());
  std::unordered_map<std::string, double> bytes_of;
  for (const EndedJob& j : use.ended) bytes_of[j.id] = j.bytes;
  for (const std::string& id : expired) {
    const auto job = jobs_.find(id);
    if (!job || !jobs_.remove(job)) continue;  // another server deleted it, or it is running again
    ++done.jobs;
    done.bytes_after -= bytes_of[id];
  }
  if (done.jobs || done.studies)
    LogEvent("retention").with("jobs", done.jobs).with("studies", done.studies).with("bytes_before", done.bytes_before).with("bytes_after", done.bytes_after)
        .write(log_, spdlog::level::info, fmt::format("retention: {} jobs and {} studies deleted; jobs take {:.0f} bytes, {:.0f} before",
                                                      done.jobs, done.studies, done.bytes_after, done.bytes_before));
  return done;
}

}  // namespace dambreak::service
