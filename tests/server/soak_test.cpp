// Soak: several clients submit 200 small jobs, poll them and cancel some at random over
// loopback, within a bounded time. Every job must end in a terminal state and the server's
// memory must level off (finished results live on disk, not in memory).
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <random>
#include <set>

#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"
#include "engine/cost/case_cost.hpp"
#include "support/service_fixture.hpp"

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
  std::set<std::string> deleted;  // ended when a client deleted them
  std::string refusal;  // the first refused submission, to say why a count fell short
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
        if (!r || r->status != 201) {
          std::lock_guard lock(rss_mutex);
          if (refusal.empty()) refusal = r ? std::to_string(r->status) + " " + r->body : "no answer";
          continue;
        }
        const std::string id = body_of(r)["jobID"];
        ids[k].push_back(id);
        c.Get(("/jobs/" + id).c_str());
        if (u(gen) < 0.25) {  // dismissed while queued or running; deleted once ended
          auto d = c.Delete(("/jobs/" + id).c_str());
          if (d && d->status == 204) {
            std::lock_guard lock(rss_mutex);
            deleted.insert(id);
          }
        }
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
      if (deleted.count(id)) {  // deleted when it had ended: gone for good
        terminal += c.Get(("/jobs/" + id).c_str())->status == 404;
        continue;
      }
      const std::string s = wait_for_job(c, id, 120)["status"];
      terminal += s == "successful" || s == "failed" || s == "dismissed";
    }
  rss.push_back(resident_mib());
  EXPECT_EQ(total, static_cast<std::size_t>(kClients * kJobsPerClient)) << "first refusal: " << refusal;
  EXPECT_EQ(terminal, total);
  ASSERT_GE(rss.size(), 4u);
  const double early = rss[rss.size() / 4], late = rss.back();
  std::printf("soak: %zu jobs, all terminal; resident memory %.1f MiB after a quarter of the jobs, %.1f MiB at the end\n", total, early, late);
  EXPECT_LT(late, early * 1.25 + 8.0);  // levelled off: no growth with the number of jobs held
}

// The largest cases a budget admits, run together: the process's resident memory grows by no more
// than the budget (and than the estimates it admitted them by); one more is refused while they run.
TEST(Soak, LargestAcceptedCasesStayWithinTheMemoryBudget) {
  auto case_with = [](std::vector<std::pair<std::string, json>> set) {
    json c = api::preset("paper-obstacle-solid");
    json body{{"preset", "paper-obstacle-solid"}, {"set", json::object()}};
    for (auto& [k, v] : set) api::set_by_dotted_path(c, k, v), body["set"][k] = v;
    return std::make_pair(body, estimate_cost(api::parse_and_validate_case(c)).memory_bytes);
  };
  // Results-heavy: 31 frames of every field in 0.05 s; particle-heavy: 250k particles for a few steps.
  const auto framed = case_with({{"time.end", 0.048}, {"outputs.frames.times", nullptr}, {"outputs.frames.every", 0.0016},
                                 {"outputs.frames.fields", {"x", "y", "vx", "vy", "p", "rho"}}});
  const auto dense = case_with({{"resolution.dx", 0.0009}, {"time.end", 0.001}, {"outputs", {{"front", {{"every", 0.001}}}}}});
  // Both fit; a second results-heavy job, running beside the first on the other worker, would not.
  const double budget = framed.second + dense.second + 0.5 * dense.second;
  ASSERT_GT(2 * framed.second, budget);
  const double before = resident_mib();
  TestServer server(fresh_dir("budget"), 16, 2, {}, {}, budget);
  auto c = server.client();
  auto a = c.Post("/jobs", framed.first.dump(), "application/json");
  auto b = c.Post("/jobs", dense.first.dump(), "application/json");
  ASSERT_EQ(a->status, 201) << a->body;
  ASSERT_EQ(b->status, 201) << b->body;
  EXPECT_EQ(c.Post("/jobs", framed.first.dump(), "application/json")->status, 503);
  std::atomic<bool> done{false};
  double peak = before;
  std::thread sampler([&] {
    while (!done) {
      peak = std::max(peak, resident_mib());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  // The results-heavy job took 195 s beside the suite's other tests (ctest -j2, a 2-core AVX2
  // machine) and once ran past a 200 s wait: this test bounds memory, not time.
  const std::string sa = wait_for_job(c, body_of(a)["jobID"], 600)["status"];
  const std::string sb = wait_for_job(c, body_of(b)["jobID"], 600)["status"];
  done = true;
  sampler.join();
  EXPECT_EQ(sa, "successful");
  EXPECT_EQ(sb, "successful");
  const double grown = (peak - before) * (1 << 20), admitted = framed.second + dense.second;
  std::printf("memory budget: %.0f MB; admitted jobs' estimates %.0f + %.0f MB; resident memory grew by at most %.0f MB\n", budget / 1e6,
              framed.second / 1e6, dense.second / 1e6, grown / 1e6);
  EXPECT_LT(grown, admitted);
  EXPECT_LT(grown, budget);
}

}  // namespace
}  // namespace dambreak::test
