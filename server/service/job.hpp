#pragma once
// A simulation job as the service sees it (statuses of OGC API - Processes).
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/scene/case_config.hpp"

namespace dambreak::service {

enum class JobStatus { Accepted, Running, Successful, Failed, Dismissed };

const char* status_name(JobStatus s);
std::optional<JobStatus> status_from_name(const std::string& name);
bool is_terminal(JobStatus s);

struct JobRecord {  // the persisted status document, less its links
  std::string id;
  std::string case_name;
  JobStatus status = JobStatus::Accepted;
  double progress = 0;        // percent of simulated time
  double simulated_time = 0;  // [s]
  double end_time = 0;        // [s]
  long steps = 0;
  std::string created, started, finished, updated;  // ISO 8601 UTC; empty: not yet
  std::string message;        // the reason when failed or dismissed
  std::string server;         // the server that runs it or ran it last (shared stores); empty: none
  int attempts = 0;           // runs started, counting those a dead server left unfinished
};

nlohmann::json record_json(const JobRecord& r);
JobRecord record_from_json(const nlohmann::json& j);

struct Job {
  // memory_bytes: estimate_cost(case_config).memory_bytes, which the manager has computed to admit it.
  Job(std::string job_id, nlohmann::json case_body, CaseConfig case_config, double memory_estimate)
      : id(std::move(job_id)), case_json(std::move(case_body)), config(std::move(case_config)), memory_bytes(memory_estimate) {}
  const std::string id;
  const nlohmann::json case_json;  // the case as accepted (presets expanded)
  const CaseConfig config;
  const double memory_bytes;       // estimated peak, counted against the memory budget while open
  std::atomic<bool> cancel{false};

  JobRecord record() const {
    std::lock_guard lock(mutex_);
    return record_;
  }
  std::shared_ptr<const nlohmann::json> results() const {  // what exists so far; may be null
    std::lock_guard lock(mutex_);
    return results_;
  }
  template <class F>
  void update(F&& change) {  // change(JobRecord&) under the lock
    std::lock_guard lock(mutex_);
    change(record_);
  }
  void set_results(std::shared_ptr<const nlohmann::json> r) {
    std::lock_guard lock(mutex_);
    results_ = std::move(r);
  }

 private:
  mutable std::mutex mutex_;
  JobRecord record_;
  std::shared_ptr<const nlohmann::json> results_;
};

std::string utc_now();
// A time utc_now() wrote (or without its milliseconds); nullopt for anything else.
std::optional<std::chrono::system_clock::time_point> parse_utc(const std::string& text);
std::string numbered_id(const std::string& prefix, long number);  // prefix + at least 6 digits: job-000001
std::string job_id(long number);  // job-000001: both stores number jobs so
// True for `prefix` followed by 1 to 20 digits (job-000001, study-000001): what a store can hold.
bool is_numbered_id(const std::string& id, const std::string& prefix);

}  // namespace dambreak::service
