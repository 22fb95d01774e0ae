#pragma once
// Studies over HTTP: each rung of a planned study is submitted to the JobManager as an ordinary
// job (so rungs spread over the workers and show under /jobs); the study keeps their ids, reads
// their statuses, and once every rung has ended builds its table once from their results. Kept
// in a StudyStore (files under <data>/studies/, or the database servers share), so a restart
// resumes it: with the file store, rungs the stop interrupted are submitted again.
#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "orchestration/study/study_plan.hpp"
#include "server/service/job_manager.hpp"
#include "server/service/logger.hpp"
#include "server/service/study_store.hpp"

namespace dambreak::service {

class StudyManager {
 public:
  // Loads the studies kept in `store` and, unless the store is shared, resubmits their interrupted rungs.
  StudyManager(JobManager& jobs, StudyStore& store, Logger log);
  StudyManager(const StudyManager&) = delete;
  StudyManager& operator=(const StudyManager&) = delete;

  // Submits every rung as a job; if one is refused (QueueFull, OverMemoryBudget) dismisses those
  // already queued and rethrows, so a study starts whole or not at all. Returns its id.
  std::string submit(const nlohmann::json& request, const orchestration::StudyPlan& plan);
  // The status document: status, plan, rungs with their jobs, and the table once every rung ended.
  std::optional<nlohmann::json> document(const std::string& id);
  std::vector<std::string> ids() const;  // oldest first
  // Dismisses the rungs still queued or running. False for an unknown id.
  bool cancel(const std::string& id);
  // The study that still needs this job (one of its rungs, not cancelled, its table not yet built); none if none.
  std::optional<std::string> needing(const std::string& job_id);

  // For retention (retention.hpp): the jobs the studies still need, all at once; the tables of the
  // studies whose rungs have all ended, built now (a study nobody polls would hold its rungs for
  // ever); and the studies that ended before `cutoff`, deleted (their jobs are left to the jobs'
  // own retention). Returns how many were deleted.
  std::set<std::string> jobs_needed();
  void settle();
  std::size_t expire(std::chrono::system_clock::time_point cutoff);

 private:
  struct Rung {
    nlohmann::json variant;
    double dx = 0, predicted_seconds = 0;
    nlohmann::json case_json;
    std::string job_id;
    int attempts = 1;
  };
  struct Study {
    std::string id, created;
    nlohmann::json request, plan;
    std::vector<Rung> rungs;
    bool cancelled = false;
    std::optional<nlohmann::json> table;  // built once, when every rung has ended
    std::string ended;                    // when its table was built or it was cancelled (utc_now); empty: not yet
  };
  static constexpr int kMaxAttempts = 3;  // submissions of one rung across restarts

  static Study from_json(const nlohmann::json& j);  // throws for a document missing a field
  void persist(const Study& s) const;
  // Every study, read again from a shared store (unreadable ones left out); with mutex_ held.
  void each_study_locked(const std::function<void(const Study&)>& visit) const;
  static bool open(const Study& s);
  Study* find_locked(const std::string& id);  // read again from a shared store; null when unknown (mutex_ held)
  void resume(Study& s);  // resubmits interrupted rungs (mutex_ held)
  nlohmann::json document_locked(Study& s);
  std::string submit_rung(const nlohmann::json& case_json);  // the job id

  JobManager& jobs_;
  StudyStore& store_;
  Logger log_;
  mutable std::mutex mutex_;
  std::map<std::string, Study> studies_;
};

}  // namespace dambreak::service
