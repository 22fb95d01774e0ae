#pragma once
// A real server in the test process: file store, job manager, HTTP API and cpp-httplib server
// on an ephemeral loopback port, talked to with a real HTTP client.
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "server/service/http_api.hpp"
#include "server/service/local_job_manager.hpp"

namespace dambreak::test {

class TestServer {
 public:
  explicit TestServer(std::filesystem::path dir, std::size_t max_queue = 16, int workers = 1,
                      service::ServiceLimits limits = {}, service::BearerTokens tokens = {}, double memory_budget = 2e9)
      : log_(service::console_logger("test-server")),
        store_(std::move(dir), log_),
        jobs_(store_, log_, service::Admission{max_queue, memory_budget}, workers, 0.2),
        studies_(jobs_, store_.root(), log_),
        api_(jobs_, studies_, limits, log_, std::move(tokens)) {
    service::configure_http_server(server_, 16);
    api_.install(server_);
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ~TestServer() { stop(); }
  void stop() {
    if (!thread_.joinable()) return;
    server_.stop();
    thread_.join();
    jobs_.shutdown();
  }
  int port() const { return port_; }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(30);
    return c;
  }
  const service::HttpApi& api() const { return api_; }

 private:
  service::Logger log_;
  service::JobStore store_;
  service::LocalJobManager jobs_;
  service::StudyManager studies_;
  service::HttpApi api_;
  httplib::Server server_;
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
