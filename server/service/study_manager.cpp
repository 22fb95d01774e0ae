#include "server/service/study_manager.hpp"

#include <spdlog/logger.h>

#include <cstdio>

#include "api/json/case_json.hpp"
#include "orchestration/study/study_report.hpp"

namespace dambreak::service {

using nlohmann::json;

namespace {
bool interrupted(const Job& job) {
  const JobRecord r = job.record();
  return r.status == JobStatus::Failed && r.message.rfind("interrupted", 0) == 0;
}
}  // namespace

StudyManager::Study StudyManager::from_json(const json& j) {
  Study s{j.at("id"), j.at("created"), j.at("request"), j.at("plan"), {}, j.value("cancelled", false), std::nullopt, j.value("ended", "")};
  if (j.contains("table") && !j["table"].is_null()) s.table = j["table"];
  for (const auto& r : j.at("rungs"))
    s.rungs.push_back({r.at("variant"), r.at("dx"), r.at("predicted_seconds"), r.at("case"), r.at("job"), r.value("attempts", 1)});
  return s;
}

StudyManager::StudyManager(JobManager& jobs, StudyStore& store, Logger log) : jobs_(jobs), store_(store), log_(std::move(log)) {
  // A shared store's studies are read when asked for (another server may change them), and its
  // jobs are run again by the job store itself when a server dies: two servers resuming one
  // study would submit its rung twice. Nothing to load or resume here.
  if (store_.shared()) return;
  for (const json& j : store_.load_all()) {
    try {
      Study s = from_json(j);
      const std::string id = s.id;
      studies_[id] = std::move(s);
    } catch (const std::exception& e) {
      log_->warn("a stored study is unreadable ({}); skipped", e.what());
    }
  }
  std::lock_guard lock(mutex_);
  for (auto& [_, s] : studies_) resume(s);
  if (!studies_.empty()) log_->info("restored {} studies", studies_.size());
}

void StudyManager::persist(const Study& s) const {
  json rungs = json::array();
  for (const Rung& r : s.rungs)
    rungs.push_back({{"variant", r.variant}, {"dx", r.dx}, {"predicted_seconds", r.predicted_seconds}, {"case", r.case_json}, {"job", r.job_id}, {"attempts", r.attempts}});
  const json j{{"id", s.id}, {"created", s.created}, {"request", s.request}, {"plan", s.plan}, {"rungs", rungs},
               {"cancelled", s.cancelled}, {"table", s.table ? *s.table : json(nullptr)}, {"ended", s.ended}};
  store_.save(s.id, j);
}

StudyManager::Study* StudyManager::find_locked(const std::string& id) {
  if (store_.shared()) {  // another server may have cancelled it, built its table, or created it
    const auto j = store_.load(id);
    if (!j) return nullptr;
    studies_[id] = from_json(*j);
  }
  auto it = studies_.find(id);
  return it == studies_.end() ? nullptr : &it->second;
}

std::string StudyManager::submit_rung(const json& case_json) { return jobs_.submit(accept_case(case_json))->id; }

void StudyManager::resume(Study& s) {
  if (s.cancelled || s.table) return;
  bool changed = false;
  for (Rung& r : s.rungs) {
    const auto job = jobs_.find(r.job_id);
    if (job && !interrupted(*job)) continue;
    if (r.attempts >= kMaxAttempts) continue;  // stays failed: the study's table will say so
    try {
      r.job_id = submit_rung(r.case_json);
      ++r.attempts;
      changed = true;
      log_->info("study {}: rung dx {} submitted again as {} (attempt {})", s.id, r.dx, r.job_id, r.attempts);
    } catch (const std::exception& e) {
      log_->warn("study {}: rung dx {} not resubmitted ({})", s.id, r.dx, e.what());
    }
  }
  if (changed) persist(s);
}

std::string StudyManager::submit(const json& request, const orchestration::StudyPlan& plan) {
  std::lock_guard lock(mutex_);
  Study s{store_.next_id(), utc_now(), request, plan.summary, {}, false, std::nullopt, ""};
  std::vector<std::shared_ptr<Job>> queued;
  try {
    for (const auto& r : plan.rungs) {
      s.rungs.push_back({r.variant, r.dx, r.predicted_seconds, r.case_json, submit_rung(r.case_json), 1});
      queued.push_back(jobs_.find(s.rungs.back().job_id));
    }
  } catch (...) {
    for (const auto& job : queued)
      if (job) jobs_.dismiss(job);
    throw;
  }
  persist(s);
  log_->info("study {} accepted: {} rungs", s.id, s.rungs.size());
  const std::string id = s.id;
  studies_[id] = std::move(s);
  return id;
}

json StudyManager::document_locked(Study& s) {
  json rungs = json::array();
  std::size_t ended = 0, succeeded = 0, running = 0;
  std::vector<orchestration::StudyRun> runs;
  for (const Rung& r : s.rungs) {
    const auto job = jobs_.find(r.job_id);
    const JobRecord rec = job ? job->record() : JobRecord{};
    const std::string status = job ? status_name(rec.status) : "failed";
    ended += !job || is_terminal(rec.status), succeeded += job && rec.status == JobStatus::Successful, running += job && rec.status == JobStatus::Running;
    json row{{"variant", r.variant}, {"dx", r.dx}, {"predicted_seconds", r.predicted_seconds}, {"jobID", r.job_id}, {"status", status},
             {"progress", job ? rec.progress : 0.0}, {"attempts", r.attempts}, {"href", "/jobs/" + r.job_id}};
    if (job && !rec.message.empty()) row["message"] = rec.message;
    if (!job) row["message"] = "its job is gone from this server";
    rungs.push_back(row);
  }
  const bool all_ended = ended == s.rungs.size();
  if (all_ended && !s.table) {  // read the rungs' results once, when the last has ended, never on each poll before
    for (const Rung& r : s.rungs) {
      const auto job = jobs_.find(r.job_id);
      const auto results = job ? jobs_.results(*job) : nullptr;
      runs.push_back({r.variant, r.dx, results ? *results : json(nullptr), r.predicted_seconds});  // null: a row marked missing
    }
    s.table = orchestration::study_table(runs);  // kept: the results are never read again
    if (s.ended.empty()) s.ended = utc_now();
    persist(s);
  }
  const std::string status = s.cancelled ? "dismissed" : !all_ended ? (running > 0 || ended > 0 ? "running" : "accepted")
                                                   : succeeded == s.rungs.size() ? "successful" : "failed";
  json doc{{"studyID", s.id}, {"status", status}, {"created", s.created}, {"request", s.request}, {"plan", s.plan}, {"rungs", rungs},
           {"progress", s.rungs.empty() ? 100.0 : 100.0 * static_cast<double>(ended) / static_cast<double>(s.rungs.size())},
           {"links", {{{"href", "/studies/" + s.id}, {"rel", "self"}}, {{"href", "/studies/" + s.id + "/plot.svg"}, {"rel", "plot"}, {"type", "image/svg+xml"}}}}};
  if (status == "failed") doc["message"] = std::to_string(s.rungs.size() - succeeded) + " of " + std::to_string(s.rungs.size()) + " rungs did not succeed";
  if (s.table) doc["result"] = *s.table;
  return doc;
}

std::optional<json> StudyManager::document(const std::string& id) {
  std::lock_guard lock(mutex_);
  Study* s = find_locked(id);
  if (!s) return std::nullopt;
  return document_locked(*s);
}

std::vector<std::string> StudyManager::ids() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  if (store_.shared()) {
    for (const json& j : store_.load_all())
      if (j.contains("id") && j["id"].is_string()) out.push_back(j["id"]);
    return out;
  }
  for (const auto& [id, _] : studies_) out.push_back(id);
  return out;
}

void StudyManager::each_study_locked(const std::function<void(const Study&)>& visit) const {
  if (!store_.shared()) {
    for (const auto& [_, s] : studies_) visit(s);
    return;
  }
  for (const json& j : store_.load_all()) {  // another server may have made or changed it
    try {
      visit(from_json(j));
    } catch (const std::exception&) {  // unreadable: it cannot build a table anyway
    }
  }
}

bool StudyManager::open(const Study& s) { return !s.table && !s.cancelled; }  // its table is still to be built

std::optional<std::string> StudyManager::needing(const std::string& job_id) {
  std::optional<std::string> found;
  std::lock_guard lock(mutex_);
  each_study_locked([&](const Study& s) {
    if (found || !open(s)) return;
    for (const Rung& r : s.rungs)
      if (r.job_id == job_id) found = s.id;
  });
  return found;
}

std::set<std::string> StudyManager::jobs_needed() {
  std::set<std::string> needed;
  std::lock_guard lock(mutex_);
  each_study_locked([&](const Study& s) {
    if (open(s))
      for (const Rung& r : s.rungs) needed.insert(r.job_id);
  });
  return needed;
}

void StudyManager::settle() {
  std::vector<std::string> still_open;  // a study with its table needs no look
  {
    std::lock_guard lock(mutex_);
    each_study_locked([&](const Study& s) {
      if (open(s)) still_open.push_back(s.id);
    });
  }
  for (const std::string& id : still_open) document(id);  // builds the table once its rungs have all ended
}

std::size_t StudyManager::expire(std::chrono::system_clock::time_point cutoff) {
  std::vector<std::string> old;
  {
    std::lock_guard lock(mutex_);
    each_study_locked([&](const Study& s) {
      if (open(s)) return;
      // Studies stored before "ended" was kept: their creation stands for it.
      if (const auto ended = parse_utc(s.ended.empty() ? s.created : s.ended); ended && *ended < cutoff) old.push_back(s.id);
    });
    for (const std::string& id : old) {
      store_.remove(id);
      studies_.erase(id);
    }
  }
  for (const std::string& id : old) log_->info("study {} deleted (retention)", id);
  return old.size();
}

bool StudyManager::cancel(const std::string& id) {
  std::lock_guard lock(mutex_);
  Study* found = find_locked(id);
  if (!found) return false;
  Study& s = *found;
  if (!s.table) {
    s.cancelled = true;
    s.ended = utc_now();
    persist(s);
  }
  for (const Rung& r : s.rungs)
    if (auto job = jobs_.find(r.job_id)) jobs_.dismiss(job);
  return true;
}

}  // namespace dambreak::service
