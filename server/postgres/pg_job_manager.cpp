#include "server/postgres/pg_job_manager.hpp"

#include <spdlog/logger.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "api/json/case_json.hpp"
#include "api/json/result_json.hpp"
#include "engine/observe/recorders.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/cost/case_cost.hpp"
#include "server/postgres/migrations.hpp"
#include "server/service/job_events.hpp"
#include "server/service/job_runner.hpp"
#include "server/service/stored_results.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::pg {

using service::Job;
using service::JobRecord;
using service::JobStatus;

namespace {

constexpr const char* kColumns =
    "id, case_json::text AS case_json, case_name, status, progress, simulated_time, end_time, steps, created, started, finished, updated, "
    "message, server, attempts";

std::string number(double v) {  // round-trips a double through PostgreSQL's text form
  return printf_string("%.17g", v);
}
Param text_or_null(const std::string& s) { return s.empty() ? Param() : Param(s); }
std::string text_or_empty(const Result& r, int row, const char* col) {
  const int c = r.column(col);
  return r.null(row, c) ? std::string() : r.text(row, c);
}

JobRecord record_from_row(const Result& r, int row) {
  JobRecord rec;
  rec.id = r.text(row, r.column("id"));
  rec.case_name = r.text(row, r.column("case_name"));
  rec.status = service::status_from_name(r.text(row, r.column("status"))).value_or(JobStatus::Failed);
  rec.progress = r.number(row, r.column("progress"));
  rec.simulated_time = r.number(row, r.column("simulated_time"));
  rec.end_time = r.number(row, r.column("end_time"));
  rec.steps = r.integer(row, r.column("steps"));
  rec.created = text_or_empty(r, row, "created");
  rec.started = text_or_empty(r, row, "started");
  rec.finished = text_or_empty(r, row, "finished");
  rec.updated = text_or_empty(r, row, "updated");
  rec.message = text_or_empty(r, row, "message");
  rec.server = text_or_empty(r, row, "server");
  rec.attempts = static_cast<int>(r.integer(row, r.column("attempts")));
  return rec;
}

// A running job's lease expired (its server died, or could not reach the database to renew it):
// queued again with an attempt left, else failed as interrupted; dismissed if its cancellation
// was asked for.
constexpr const char* kReapExpired = R"sql(
UPDATE dambreak_jobs SET
  status = CASE WHEN cancel_requested THEN 'dismissed' WHEN attempts >= $1 THEN 'failed' ELSE 'accepted' END,
  message = CASE WHEN cancel_requested THEN 'dismissed: its server stopped, or lost the database, while it ran'
                 WHEN attempts >= $1 THEN 'interrupted: server ' || coalesce(server, '?') || ' stopped, or lost the database, while this job ran (attempt ' || attempts || ' of ' || $1 || ')'
                 ELSE 'queued again: server ' || coalesce(server, '?') || ' stopped, or lost the database, while this job ran (attempt ' || attempts || ' of ' || $1 || ')' END,
  finished = CASE WHEN cancel_requested OR attempts >= $1 THEN $2 END,
  started = CASE WHEN cancel_requested OR attempts >= $1 THEN started END,
  server = CASE WHEN cancel_requested OR attempts >= $1 THEN server END,
  updated = $2, lease_until = NULL, cancel_requested = false
WHERE status = 'running' AND lease_until < now()
RETURNING id, status, message)sql";

}  // namespace

std::string default_server_name() {
  char host[256] = "localhost";
  gethostname(host, sizeof host - 1);
  return std::string(host) + "/" + std::to_string(::getpid());
}

PgJobManager::PgJobManager(SharedQueue queue, service::Logger log, service::Admission admission, int workers, double snapshot_interval)
    : queue_(std::move(queue)),
      log_(std::move(log)),
      admission_(admission),
      worker_count_(std::max(workers, 0)),
      snapshot_interval_(snapshot_interval),
      pool_(queue_.conninfo, static_cast<std::size_t>(worker_count_) + 6) {
  if (queue_.server_name.empty()) throw std::invalid_argument("a shared queue needs a server name");
  if (!(queue_.lease_seconds > 0)) throw std::invalid_argument("the lease must be longer than zero seconds");
  {
    auto c = pool_.acquire();
    schema_version_ = migrate(*c);
  }
  log_->info("shared store {} (schema version {}), server {}, leases of {} s, {} attempts a job", redacted(queue_.conninfo), schema_version_,
             queue_.server_name, queue_.lease_seconds, queue_.max_attempts);
  keeper_ = std::thread([this] { keep(); });
  const int share = threads_per_worker(worker_count_);  // jobs running at once share the cores rather than outnumber them
  for (int i = 0; i < worker_count_; ++i) workers_.emplace_back([this, share] {
    set_max_threads(share);
    work();
  });
}

PgJobManager::~PgJobManager() { shutdown(); }

std::shared_ptr<Job> PgJobManager::job_from_row(const Result& r, int row) const {
  JobRecord rec = record_from_row(r, row);
  std::shared_ptr<const service::AcceptedCase> parsed;
  {
    std::lock_guard lock(cases_mutex_);
    if (auto it = cases_.find(rec.id); it != cases_.end()) parsed = it->second;
  }
  if (!parsed) {
    parsed = std::make_shared<const service::AcceptedCase>(service::accept_case(nlohmann::json::parse(r.text(row, r.column("case_json")))));
    std::lock_guard lock(cases_mutex_);
    cases_.emplace(rec.id, parsed);
  }
  auto job = service::job_of(rec.id, *parsed);
  job->update([&](JobRecord& r) { r = std::move(rec); });
  return job;
}

std::shared_ptr<Job> PgJobManager::submit(service::AcceptedCase accepted) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) throw service::QueueFull("the server is shutting down");
  }
  const double memory = accepted.cost.memory_bytes;
  const auto empty = service::empty_results(accepted.config);
  const std::string now = service::utc_now();
  auto c = pool_.acquire();
  Transaction t(*c);
  const long waiting = c->exec("SELECT count(*) FROM dambreak_jobs WHERE status = 'accepted'").integer(0, 0);
  if (waiting >= static_cast<long>(admission_.max_queue))
    throw service::QueueFull("the shared queue holds " + std::to_string(waiting) + " jobs, its limit");
  const long n = c->exec("SELECT nextval('dambreak_job_number')").integer(0, 0);
  const std::string id = service::job_id(n);
  c->exec("INSERT INTO dambreak_jobs (number, id, case_json, case_name, memory_bytes, status, end_time, created, updated) "
          "VALUES ($1, $2, $3::jsonb, $4, $5, 'accepted', $6, $7, $7)",
          {std::to_string(n), id, accepted.case_json.dump(), accepted.config.name, number(memory), number(accepted.config.time.end), now});
  c->exec("INSERT INTO dambreak_results (id, body) VALUES ($1, $2)", {id, empty.dump()});
  c->exec("SELECT pg_notify('dambreak_queue', $1)", {id});
  t.commit();
  service::log_job(log_, spdlog::level::info, id, "accepted", fmt::format("job {} accepted ({})", id, accepted.config.name), {{"case", accepted.config.name}});
  return service::new_job(id, std::move(accepted), now);
}

std::shared_ptr<Job> PgJobManager::find(const std::string& id) const {
  // Only job-<digits> can name a job; anything else (invalid UTF-8 from a URL, say) is unknown
  // without asking the database, which would refuse such text as an error.
  if (!service::is_numbered_id(id, "job-")) return nullptr;
  if (auto live = live_job(id)) return live;
  auto c = pool_.acquire();
  const Result r = c->exec(std::string("SELECT ") + kColumns + " FROM dambreak_jobs WHERE id = $1", {id});
  return r.rows() ? job_from_row(r, 0) : nullptr;
}

std::vector<std::shared_ptr<Job>> PgJobManager::list() const {
  Result r = [&] {
    auto c = pool_.acquire();
    return c->exec(std::string("SELECT ") + kColumns + " FROM dambreak_jobs ORDER BY number");
  }();
  std::vector<std::shared_ptr<Job>> out;
  for (int i = 0; i < r.rows(); ++i) {
    if (auto live = live_job(r.text(i, 0))) {
      out.push_back(live);
      continue;
    }
    try {
      out.push_back(job_from_row(r, i));
    } catch (const std::exception& e) {
      log_->warn("job {}: stored case not readable ({}); left out of the list", r.text(i, 0), e.what());
    }
  }
  return out;
}

std::shared_ptr<Job> PgJobManager::running_here(const std::string& id) const {
  std::lock_guard lock(mutex_);
  const auto it = running_.find(id);
  return it == running_.end() ? nullptr : it->second.job;
}

std::shared_ptr<Job> PgJobManager::live_job(const std::string& id) const {
  // A run that has ended sets its record before its last write commits the row: until the row
  // says so, this server tells what the row tells, as every other server does, lest one answer
  // "successful" while another still answers "running".
  auto job = running_here(id);
  return job && !service::is_terminal(job->record().status) ? job : nullptr;
}

std::size_t PgJobManager::queued() const {
  auto c = pool_.acquire();
  return static_cast<std::size_t>(c->exec("SELECT count(*) FROM dambreak_jobs WHERE status = 'accepted'").integer(0, 0));
}

bool PgJobManager::dismiss(const std::shared_ptr<Job>& job) {
  auto c = pool_.acquire();
  const std::string now = service::utc_now();
  if (c->exec("UPDATE dambreak_jobs SET status = 'dismissed', message = 'dismissed before it started', finished = $2, updated = $2 "
              "WHERE id = $1 AND status = 'accepted' RETURNING id",
              {job->id, now})
          .rows()) {
    service::log_job(log_, spdlog::level::info, job->id, "dismissed", fmt::format("job {} dismissed (queued)", job->id));
    return true;
  }
  // Ours and already ended: its record says so before the run's last write reaches the row.
  // Reads answer "running" from the row until that write commits; the run cannot be stopped.
  if (auto mine = running_here(job->id); mine && service::is_terminal(mine->record().status)) return false;
  const Result r = c->exec("UPDATE dambreak_jobs SET cancel_requested = true WHERE id = $1 AND status = 'running' RETURNING server", {job->id});
  if (!r.rows()) return false;
  c->exec("SELECT pg_notify('dambreak_cancel', $1)", {job->id});  // reaches the server running it at once
  if (auto mine = running_here(job->id)) mine->cancel = true;
  service::log_job(log_, spdlog::level::info, job->id, "cancelling", fmt::format("job {}: cancellation asked of server {}", job->id, r.text(0, 0)), {{"runner", r.text(0, 0)}});
  return true;
}

bool PgJobManager::remove(const std::shared_ptr<Job>& job) {
  // Ended here, its last write not yet committed: wait for it (a few milliseconds).
  for (int i = 0; i < 500 && running_here(job->id); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  {
    auto c = pool_.acquire();
    // Its results go with it (ON DELETE CASCADE); a job another server still runs stays.
    if (!c->exec("DELETE FROM dambreak_jobs WHERE id = $1 AND status IN ('successful', 'failed', 'dismissed') RETURNING id", {job->id}).rows())
      return false;
  }
  {
    std::lock_guard lock(cases_mutex_);
    cases_.erase(job->id);
  }
  {
    std::lock_guard lock(results_mutex_);
    std::erase_if(results_cache_, [&](const auto& entry) { return std::get<0>(entry) == job->id; });
  }
  service::log_job(log_, spdlog::level::info, job->id, "deleted", fmt::format("job {} deleted", job->id));
  return true;
}

namespace {
// What job j takes as stored: pg_column_size is the bytes a value takes after TOAST's compression.
constexpr const char* kStoredBytes =
    "(pg_column_size(j.*)::bigint + coalesce((SELECT pg_column_size(r.body) FROM dambreak_results r WHERE r.id = j.id), 0)::bigint + "
    "coalesce((SELECT sum(pg_column_size(f.body)) FROM dambreak_frames f WHERE f.id = j.id), 0)::bigint)";
}  // namespace

service::StoreUse PgJobManager::store_use() const {
  // An ended run's bytes were kept when it ended (COALESCE stops at them); the rest are summed now.
  auto c = pool_.acquire();
  const Result r = c->exec(std::string("SELECT j.id, coalesce(j.finished, ''), j.status IN ('successful', 'failed', 'dismissed'), "
                                       "coalesce(j.stored_bytes, ") + kStoredBytes + ") FROM dambreak_jobs j ORDER BY j.finished NULLS LAST, j.number");
  service::StoreUse use;
  for (int i = 0; i < r.rows(); ++i) {
    const double bytes = r.number(i, 3);
    use.bytes += bytes;
    if (r.boolean(i, 2)) use.ended.push_back({r.text(i, 0), r.text(i, 1), bytes});
  }
  return use;
}

std::shared_ptr<const nlohmann::json> PgJobManager::results(const Job& job) const {
  if (auto mine = running_here(job.id))
    if (auto live = mine->results()) return live;
  auto c = pool_.acquire();
  const Result v = c->exec("SELECT version FROM dambreak_results WHERE id = $1", {job.id});
  if (!v.rows()) return nullptr;
  const long version = v.integer(0, 0);
  {
    std::lock_guard lock(results_mutex_);
    for (const auto& [id, cached_version, body] : results_cache_)
      if (id == job.id && cached_version == version) return body;
  }
  // One snapshot of the database for the rest and its frames: a run inserts a snapshot's frames
  // before the rest that counts them.
  Transaction t(*c, "REPEATABLE READ");
  const Result b = c->exec("SELECT body, version FROM dambreak_results WHERE id = $1", {job.id});
  if (!b.rows()) return nullptr;
  nlohmann::json rest = nlohmann::json::parse(b.text(0, 0));
  std::vector<nlohmann::json> frames;
  if (const std::size_t n = service::frames_kept_apart(rest); n > 0) {
    const Result f = c->exec("SELECT body FROM dambreak_frames WHERE id = $1 AND k < $2 ORDER BY k", {job.id, std::to_string(n)});
    if (static_cast<std::size_t>(f.rows()) != n) return nullptr;  // a new attempt began meanwhile
    for (int i = 0; i < f.rows(); ++i) frames.push_back(nlohmann::json::parse(f.text(i, 0)));
  }
  t.commit();
  auto body = std::make_shared<const nlohmann::json>(service::results_with_frames(std::move(rest), std::move(frames)));
  std::lock_guard lock(results_mutex_);
  std::erase_if(results_cache_, [&](const auto& e) { return std::get<0>(e) == job.id; });
  results_cache_.emplace_back(job.id, b.integer(0, 1), body);
  if (results_cache_.size() > kCachedResults) results_cache_.erase(results_cache_.begin());
  return body;
}

void PgJobManager::wake_workers() {
  {
    std::lock_guard lock(mutex_);
    ++signal_;
  }
  wake_.notify_all();
}

std::shared_ptr<Job> PgJobManager::claim() {
  std::lock_guard one_at_a_time(claim_mutex_);
  double free = admission_.memory_budget_bytes;
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return nullptr;
    for (const auto& [_, r] : running_) free -= r.job->memory_bytes;
  }
  if (free <= 0) return nullptr;
  auto c = pool_.acquire();
  const std::string now = service::utc_now();
  const Result r = c->exec(std::string("UPDATE dambreak_jobs SET status = 'running', server = $1, attempts = attempts + 1, "
                                       "lease_until = now() + make_interval(secs => $2), started = $3, updated = $3 "
                                       "WHERE number = (SELECT number FROM dambreak_jobs WHERE status = 'accepted' AND memory_bytes <= $4 "
                                       "ORDER BY number LIMIT 1 FOR UPDATE SKIP LOCKED) RETURNING ") +
                               kColumns,
                           {queue_.server_name, number(queue_.lease_seconds), now, number(free)});
  if (!r.rows()) return nullptr;
  std::shared_ptr<Job> job;
  try {
    job = job_from_row(r, 0);
  } catch (const std::exception& e) {  // a case an older server accepted and this one refuses
    const std::string id = r.text(0, 0);
    c->exec("UPDATE dambreak_jobs SET status = 'failed', message = $2, finished = $3, updated = $3, lease_until = NULL WHERE id = $1",
            {id, std::string("could not run: the stored case is no longer valid: ") + e.what(), now});
    service::log_job(log_, spdlog::level::warn, id, "failed", fmt::format("job {}: stored case no longer valid ({}); failed", id, e.what()), {{"message", e.what()}});
    return nullptr;
  }
  std::lock_guard lock(mutex_);
  running_[job->id] = {job, job->record().attempts};
  if (stopping_) job->cancel = true;  // shutdown began during the claim: queued again at once, not run to the end
  return job;
}

void PgJobManager::work() {
  long seen = -1;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      if (stopping_) return;
      seen = signal_;
    }
    std::shared_ptr<Job> job;
    try {
      job = claim();
    } catch (const std::exception& e) {
      service::LogEvent("store").with("error", e.what()).write(log_, spdlog::level::warn, fmt::format("cannot claim a job: {}", e.what()));
    }
    if (job) {
      long attempt;
      {
        std::lock_guard lock(mutex_);
        attempt = running_.at(job->id).attempt;
      }
      run(job, attempt);
      continue;
    }
    // Nothing to claim: wait for a notification of a new job, or poll again within a lease.
    std::unique_lock lock(mutex_);
    wake_.wait_for(lock, std::chrono::duration<double>(std::min(1.0, queue_.lease_seconds)), [&] { return stopping_ || signal_ != seen; });
  }
}

// Every write of a run is fenced: it lands only while this server still holds this attempt.
bool PgJobManager::write_record(Connection& c, const JobRecord& rec, long attempt) const {
  return c.exec("UPDATE dambreak_jobs SET status = $3, progress = $4, simulated_time = $5, steps = $6, started = $7, finished = $8, updated = $9, "
                "message = $10, "
                "lease_until = CASE WHEN $3 = 'running' THEN lease_until END, "
                "server = CASE WHEN $3 = 'accepted' THEN NULL ELSE server END, "
                "attempts = CASE WHEN $3 = 'accepted' THEN attempts - 1 ELSE attempts END, "  // a clean stop costs no attempt
                "cancel_requested = CASE WHEN $3 = 'running' THEN cancel_requested ELSE false END "
                "WHERE id = $1 AND server = $2 AND attempts = $11 AND status = 'running' RETURNING id",
                {rec.id, queue_.server_name, std::string(service::status_name(rec.status)), number(rec.progress), number(rec.simulated_time),
                 std::to_string(rec.steps), text_or_null(rec.started), text_or_null(rec.finished), rec.updated, rec.message,
                 std::to_string(attempt)})
             .rows() == 1;
}

void PgJobManager::run(const std::shared_ptr<Job>& job, long attempt) {
  service::log_job(log_, spdlog::level::info, job->id, "running", fmt::format("job {} running (attempt {})", job->id, attempt), {{"attempt", attempt}});
  const auto started = std::chrono::steady_clock::now();
  bool lost = false;
  auto lose = [&] {
    if (!lost) log_->warn("job {}: this server no longer holds its lease (attempt {}); stopping this run", job->id, attempt);
    lost = true;
    job->cancel = true;
  };
  const std::string fence = "EXISTS (SELECT 1 FROM dambreak_jobs WHERE id = $1 AND server = $3 AND attempts = $4 AND status = 'running')";
  // Each frame once, then the rest (stored_results.hpp); false once the lease is lost.
  std::size_t frames_written = 0;
  auto write_results = [&](Connection& c, const nlohmann::json& results) {
    const nlohmann::json& frames = service::frames_of(results);
    for (; frames_written < frames.size(); ++frames_written)
      if (c.exec("INSERT INTO dambreak_frames (id, k, body) SELECT $1, $5, $2 WHERE " + fence +
                     " ON CONFLICT (id, k) DO UPDATE SET body = EXCLUDED.body RETURNING id",
                 {job->id, frames[frames_written].dump(), queue_.server_name, std::to_string(attempt), std::to_string(frames_written)})
              .rows() != 1)
        return false;
    return c.exec("UPDATE dambreak_results SET body = $2, version = version + 1 WHERE id = $1 AND " + fence + " RETURNING id",
                  {job->id, service::results_without_frames(results), queue_.server_name, std::to_string(attempt)})
               .rows() == 1;
  };
  {  // an interrupted attempt's frames and results go; this one writes its own from the first
    auto c = pool_.acquire();
    Transaction t(*c);
    c->exec("DELETE FROM dambreak_frames WHERE id = $1 AND EXISTS (SELECT 1 FROM dambreak_jobs WHERE id = $1 AND server = $2 AND attempts = $3 "
            "AND status = 'running')", {job->id, queue_.server_name, std::to_string(attempt)});
    c->exec("UPDATE dambreak_results SET body = $2, version = version + 1 WHERE id = $1 AND " + fence,
            {job->id, service::empty_results(job->config).dump(), queue_.server_name, std::to_string(attempt)});
    t.commit();
  }
  service::RunHooks hooks;
  hooks.snapshot = [&](const Job&, const nlohmann::json& results) {
    auto c = pool_.acquire();
    if (!write_results(*c, results)) lose();
  };
  hooks.progress = [&](const Job& j) {
    auto c = pool_.acquire();
    if (!write_record(*c, j.record(), attempt)) lose();
  };
  hooks.finish = [&](const Job& j, const nlohmann::json* results) {
    auto c = pool_.acquire();
    Transaction t(*c);
    if (results && !write_results(*c, *results)) return lose();
    if (!write_record(*c, j.record(), attempt)) return lose();  // rolled back: the job is another run's now
    if (j.record().status == JobStatus::Accepted) c->exec("SELECT pg_notify('dambreak_queue', $1)", {j.id});
    else c->exec(std::string("UPDATE dambreak_jobs j SET stored_bytes = ") + kStoredBytes + " WHERE j.id = $1", {j.id});
    t.commit();
  };
  hooks.server_stopping = [&] {
    std::lock_guard lock(mutex_);
    return stopping_;
  };
  hooks.ran = [this](const Job& j, const RunStats& stats) { tell_run_ended(j, stats); };
  try {
    run_job(*job, snapshot_interval_, hooks);
    const JobRecord r = job->record();
    if (lost) log_->warn("job {}: attempt {} ended after its lease was lost; what it wrote last was discarded", job->id, attempt);
    else
      service::log_job(log_, spdlog::level::info, job->id, service::status_name(r.status),
                       fmt::format("job {} {}{}{}", job->id, service::status_name(r.status), r.message.empty() ? "" : ": ", r.message),
                       service::run_fields(r, std::chrono::steady_clock::now() - started));
  } catch (const std::exception& e) {  // the store failed mid-run: the lease lapses and a server runs the job again
    service::LogEvent("store").with("job", job->id).with("error", e.what())
        .write(log_, spdlog::level::err, fmt::format("job {}: {}; its lease will lapse and it will run again", job->id, e.what()));
  }
  std::lock_guard lock(mutex_);
  running_.erase(job->id);
}

void PgJobManager::renew_and_reap(Connection& c) {
  std::map<std::string, long> mine;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [id, r] : running_) mine[id] = r.attempt;
  }
  if (!mine.empty()) {
    const Result r = c.exec("UPDATE dambreak_jobs SET lease_until = now() + make_interval(secs => $2) WHERE server = $1 AND status = 'running' "
                            "RETURNING id, attempts, cancel_requested",
                            {queue_.server_name, number(queue_.lease_seconds)});
    std::set<std::string> held, cancelled;
    for (int i = 0; i < r.rows(); ++i) {
      const std::string id = r.text(i, 0);
      if (auto it = mine.find(id); it != mine.end() && it->second == r.integer(i, 1)) held.insert(id);
      if (r.boolean(i, 2)) cancelled.insert(id);
    }
    std::lock_guard lock(mutex_);
    for (auto& [id, run] : running_) {
      if (!mine.count(id)) continue;  // claimed after the renewal began
      if (!held.count(id) || cancelled.count(id)) run.job->cancel = true;  // lost (the run's next write says so) or cancelled
    }
  }
  const Result reaped = c.exec(kReapExpired, {std::to_string(queue_.max_attempts), service::utc_now()});
  bool queued_again = false;
  for (int i = 0; i < reaped.rows(); ++i) {
    service::log_job(log_, spdlog::level::info, reaped.text(i, 0), reaped.text(i, 1), fmt::format("job {} {} ({})", reaped.text(i, 0), reaped.text(i, 1), reaped.text(i, 2)),
                     {{"message", reaped.text(i, 2)}});
    queued_again |= reaped.text(i, 1) == "accepted";
  }
  if (queued_again) wake_workers();
}

void PgJobManager::keep() {
  const auto renew_every = std::chrono::duration<double>(queue_.lease_seconds / 5);
  auto last = std::chrono::steady_clock::now() - std::chrono::hours(1);
  std::unique_ptr<Connection> c;
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (keeper_stopping_) return;
    }
    try {
      if (!c) {
        c = std::make_unique<Connection>(queue_.conninfo);
        c->exec("LISTEN dambreak_queue; LISTEN dambreak_cancel");
      }
      c->wait_readable(0.1);
      for (const auto& [channel, payload] : c->notifications()) {
        if (channel == "dambreak_queue") {
          wake_workers();
        } else if (channel == "dambreak_cancel") {
          if (auto mine = running_here(payload)) mine->cancel = true;
        }
      }
      if (std::chrono::steady_clock::now() - last >= renew_every) {
        last = std::chrono::steady_clock::now();
        renew_and_reap(*c);
      }
    } catch (const std::exception& e) {
      service::LogEvent("store").with("error", e.what()).write(log_, spdlog::level::warn, fmt::format("keeper: {}; connecting again", e.what()));
      c.reset();
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, std::chrono::seconds(1), [&] { return keeper_stopping_; });
    }
  }
}

void PgJobManager::shutdown() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
    for (auto& [_, r] : running_) r.job->cancel = true;  // each run writes itself back to the queue
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
  workers_.clear();
  {
    std::lock_guard lock(mutex_);
    keeper_stopping_ = true;  // only now: the keeper renewed the leases while the runs wound up
  }
  wake_.notify_all();
  if (keeper_.joinable()) keeper_.join();
}

}  // namespace dambreak::pg
