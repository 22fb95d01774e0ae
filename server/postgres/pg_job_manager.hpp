#pragma once
// The jobs of several servers sharing one queue and one store in PostgreSQL. Each server's
// workers claim queued jobs (FOR UPDATE SKIP LOCKED, so no two take the same one), hold a lease
// the server's keeper renews while they run, and write every record and snapshot fenced by
// (server, attempt): a server that lost its lease cannot overwrite the job's next run. A job
// whose server died goes back to the queue when its lease expires, up to max_attempts runs,
// then fails as interrupted. Cancelling sets the job's row and notifies (LISTEN/NOTIFY) the
// server running it. Any server answers any GET from the database.
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "server/postgres/connection.hpp"
#include "server/service/job_manager.hpp"
#include "server/service/logger.hpp"

namespace dambreak::pg {

struct SharedQueue {
  std::string conninfo;      // a libpq connection string or postgresql:// URL
  std::string server_name;   // unique among the servers sharing the database (default: host/pid)
  double lease_seconds = 5;  // a running job's lease, renewed every fifth of it
  int max_attempts = 3;      // runs a job may start; a death after the last fails it as interrupted
};

std::string default_server_name();  // hostname/pid

class PgJobManager final : public service::JobManager {
 public:
  // Connects, creates or upgrades the schema, and starts `workers` workers and the keeper.
  PgJobManager(SharedQueue queue, service::Logger log, service::Admission admission, int workers, double snapshot_interval = 1.0);
  ~PgJobManager() override;
  PgJobManager(const PgJobManager&) = delete;
  PgJobManager& operator=(const PgJobManager&) = delete;

  std::shared_ptr<service::Job> submit(service::AcceptedCase accepted) override;
  std::shared_ptr<service::Job> find(const std::string& id) const override;
  std::vector<std::shared_ptr<service::Job>> list() const override;
  bool dismiss(const std::shared_ptr<service::Job>& job) override;
  bool remove(const std::shared_ptr<service::Job>& job) override;
  service::StoreUse store_use() const override;
  void shutdown() override;
  std::size_t queued() const override;
  std::shared_ptr<const nlohmann::json> results(const service::Job& job) const override;
  int workers() const override { return worker_count_; }
  double memory_budget() const override { return admission_.memory_budget_bytes; }
  std::size_t max_queue() const override { return admission_.max_queue; }
  int schema_version() const { return schema_version_; }
  const std::string& server_name() const { return queue_.server_name; }

 private:
  struct Running {
    std::shared_ptr<service::Job> job;
    long attempt;  // with the server's name, the fence on every write of this run
  };
  void work();
  void keep();
  void renew_and_reap(Connection& c);
  std::shared_ptr<service::Job> claim();
  void run(const std::shared_ptr<service::Job>& job, long attempt);
  // A row of kColumns as a job; its case parsed once per id. Throws CaseError for a stored case
  // this server no longer accepts.
  std::shared_ptr<service::Job> job_from_row(const Result& r, int row) const;
  std::shared_ptr<service::Job> running_here(const std::string& id) const;  // a job this server runs, or null
  std::shared_ptr<service::Job> live_job(const std::string& id) const;      // ... and whose run has not ended
  bool write_record(Connection& c, const service::JobRecord& rec, long attempt) const;  // false: lease lost
  void wake_workers();

  const SharedQueue queue_;
  service::Logger log_;
  const service::Admission admission_;
  const int worker_count_;
  const double snapshot_interval_;
  mutable Pool pool_;
  int schema_version_ = 0;

  mutable std::mutex mutex_;  // stopping_, running_, signal_
  std::condition_variable wake_;
  bool stopping_ = false;
  bool keeper_stopping_ = false;
  long signal_ = 0;  // bumped when a job may be waiting: workers then try a claim at once
  std::map<std::string, Running> running_;
  std::mutex claim_mutex_;  // one claim at a time, so two workers cannot both spend the free budget

  mutable std::mutex cases_mutex_;
  mutable std::map<std::string, std::shared_ptr<const service::AcceptedCase>> cases_;
  static constexpr std::size_t kCachedResults = 8;
  mutable std::mutex results_mutex_;
  mutable std::vector<std::tuple<std::string, long, std::shared_ptr<const nlohmann::json>>> results_cache_;  // most recent last

  std::vector<std::thread> workers_;
  std::thread keeper_;
};

}  // namespace dambreak::pg
