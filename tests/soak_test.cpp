// Soak: several clients submit 200 small jobs, poll them and cancel some at random over
// loopback, within a bounded time. Every job must end in a terminal state and the server's
// memory must level off (finished results live on disk, not in memory).
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "service_fixture.hpp"

namespace dambreak::test {
namespace {

using nlohmann::json;

double resident_mib() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}

TEST(Soak, TwoHundredJobsEndAndMemoryLevelsOff) {
  TestServer server(fresh_dir("soak"), 256, 2);
  constexpr int kClients = 4, kJobsPerClient = 50;
  std::vector<std::vector<std::string>> ids(kClients);
  std::vector<double> rss;
  std::mutex rss_mutex;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  std::vector<std::thread> clients;
  for (int k = 0; k < kClients; ++k)
    clients.emplace_back([&, k] {
      auto c = server.client();
      std::mt19937 gen(100 + k);
      std::uniform_real_distribution<double> u(0, 1);
      for (int n = 0; n < kJobsPerClient && std::chrono::steady_clock::now() < deadline; ++n) {
        const json body{{"preset", "martin-moyce"}, {"set", {{"time.end", 0.01 + 0.04 * u(gen)}, {"resolution.dx", 0.005715}}}};
        auto r = c.Post("/jobs", body.dump(), "application/json");
        if (!r || r->status != 201) continue;
        const std::string id = body_of(r)["jobID"];
        ids[k].push_back(id);
        c.Get(("/jobs/" + id).c_str());
        if (u(gen) < 0.25) c.Delete(("/jobs/" + id).c_str());
        c.Get(("/jobs/" + id + "/results/front").c_str());
        if (n % 10 == 9) {
          std::lock_guard lock(rss_mutex);
          rss.push_back(resident_mib());
        }
      }
    });
  for (auto& t : clients) t.join();
  auto c = server.client();
  std::size_t total = 0, terminal = 0;
  for (const auto& list : ids)
    for (const auto& id : list) {
      ++total;
      const std::string s = wait_for_job(c, id, 120)["status"];
      terminal += s == "successful" || s == "failed" || s == "dismissed";
    }
  rss.push_back(resident_mib());
  EXPECT_EQ(total, static_cast<std::size_t>(kClients * kJobsPerClient));
  EXPECT_EQ(terminal, total);
  ASSERT_GE(rss.size(), 4u);
  const double early = rss[rss.size() / 4], late = rss.back();
  std::printf("soak: %zu jobs, all terminal; resident memory %.1f MiB after a quarter of the jobs, %.1f MiB at the end\n", total, early, late);
  EXPECT_LT(late, early * 1.25 + 8.0);  // levelled off: no growth with the number of jobs held
}

}  // namespace
}  // namespace dambreak::test
