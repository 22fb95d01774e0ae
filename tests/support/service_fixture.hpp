#pragma once
// A real server in the test process: a job store (files, or a PostgreSQL database shared with
// other servers), its job manager, HTTP API and cpp-httplib server on an ephemeral loopback
// port, talked to with a real HTTP client.
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "server/postgres/pg_job_manager.hpp"
#include "server/postgres/pg_study_store.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_server.hpp"
#include "server/service/local_job_manager.hpp"

namespace dambreak::test {

// Where a test server keeps its jobs and studies: a folder (the file store), or a PostgreSQL
// database shared with other servers.
struct TestStore {
  TestStore(std::filesystem::path folder) : dir(std::move(folder)) {}  // NOLINT: a folder is a file store
  TestStore(std::filesystem::path folder, std::string url) : dir(std::move(folder)), database(std::move(url)) {}
  std::filesystem::path dir;
  std::string database;  // empty: the file store in dir
};

class TestServer {
 public:
  explicit TestServer(TestStore store, std::size_t max_queue = 16, int workers = 1,
                      service::ServiceLimits limits = {}, service::BearerTokens tokens = {}, double memory_budget = 2e9)
      : log_(service::console_logger("test-server")),
        where_(std::move(store)),
        jobs_(make_jobs(service::Admission{max_queue, memory_budget}, workers)),
        study_store_(make_study_store()),
        studies_(*jobs_, *study_store_, log_),
        api_(*jobs_, studies_, limits, log_, std::move(tokens)) {
    api_.install(server_);
    port_ = server_.bind("127.0.0.1", 0);
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~TestServer() { stop(); }
  void stop() {
    if (!thread_.joinable()) return;
    server_.stop();
    thread_.join();
    jobs_->shutdown();
  }
  int port() const { return port_; }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(30);
    return c;
  }
  const service::HttpApi& api() const { return api_; }
  service::JobManager& jobs() { return *jobs_; }
  service::StudyManager& studies() { return studies_; }

 private:
  std::unique_ptr<service::JobManager> make_jobs(service::Admission admission, int workers) {
    if (where_.database.empty()) {
      files_ = std::make_unique<service::JobStore>(where_.dir, log_);
      return std::make_unique<service::LocalJobManager>(*files_, log_, admission, workers, 0.2);
    }
    static std::atomic<int> servers{0};  // each test server a name of its own, as each process has
    pg::SharedQueue shared{where_.database, "test-" + std::to_string(::getpid()) + "-" + std::to_string(++servers), 2.0, 3};
    return std::make_unique<pg::PgJobManager>(shared, log_, admission, workers, 0.2);
  }
  std::unique_ptr<service::StudyStore> make_study_store() {
    if (where_.database.empty()) return std::make_unique<service::FileStudyStore>(where_.dir, log_);
    return std::make_unique<pg::PgStudyStore>(where_.database);
  }
  service::Logger log_;
  TestStore where_;
  std::unique_ptr<service::JobStore> files_;
  std::unique_ptr<service::JobManager> jobs_;
  std::unique_ptr<service::StudyStore> study_store_;
  service::StudyManager studies_;
  service::HttpApi api_;
  service::HttpServer server_{16};
  int port_ = 0;
  std::thread thread_;
};

inline nlohmann::json body_of(const httplib::Result& r) { return nlohmann::json::parse(r->body); }

// Polls a job until it reaches a terminal status (or the deadline passes); returns its document.
inline nlohmann::json wait_for_job(httplib::Client& c, const std::string& id, double seconds = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  nlohmann::json doc;
  while (std::chrono::steady_clock::now() < deadline) {
    auto r = c.Get(("/jobs/" + id).c_str());
    doc = body_of(r);
    const std::string s = doc["status"];
    if (s == "successful" || s == "failed" || s == "dismissed") return doc;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return doc;
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("dambreak-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace dambreak::test
