// Benchmark (not a test): how much 8 clients polling a running job's status and results slow
// the simulation down. Runs the same job alone, with 8 clients polling back to back, alone
// again, and with 8 clients polling every 100 ms; prints the simulation's wall time for each, and
// the answer times the clients saw (what a server that yields to the physics makes them wait).
// `poll_slowdown_bench [REQUESTS_PER_SECOND]` sets the server's pacing of each client address
// (--client-rate; 0 turns it off); without it, the service's default.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "../support/service_fixture.hpp"

using namespace dambreak::test;
using nlohmann::json;

namespace {

struct Outcome {
  double sim_seconds = 0;
  long requests = 0;
  double median_ms = 0, p99_ms = 0;  // answer times the pollers saw
};

// The q-quantile (0..1) of a sample, in place; 0 for none.
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::ptrdiff_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[static_cast<std::size_t>(k)];
}

Outcome run(TestServer& server, int clients, int pause_ms, bool nice_clients = false) {
  auto c = server.client();
  const json body{{"preset", "paper-obstacle-solid"}, {"set", {{"resolution.dx", 0.01}}}};
  auto r = c.Post("/jobs", body.dump(), "application/json");
  const std::string id = body_of(r)["jobID"];
  std::atomic<bool> done{false};
  std::atomic<long> requests{0};
  std::vector<std::thread> pollers;
  std::vector<std::vector<double>> answer_ms(static_cast<std::size_t>(clients));
  for (int k = 0; k < clients; ++k)
    pollers.emplace_back([&, k] {
      if (nice_clients) dambreak::service::lower_thread_priority(19);  // as a low-priority client process would be
      auto pc = server.client();
      const char* parts[] = {"", "/results/front", "/results/wall_pressure", "/results/energy"};
      for (int n = 0; !done; ++n) {
        const auto t0 = std::chrono::steady_clock::now();
        pc.Get(("/jobs/" + id + parts[(n + k) % 4]).c_str());
        if (!done) answer_ms[static_cast<std::size_t>(k)].push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        ++requests;
        if (pause_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms));
      }
    });
  const json doc = wait_for_job(c, id, 600);
  done = true;
  for (auto& t : pollers) t.join();
  const json stats = body_of(c.Get(("/jobs/" + id + "/results/stats").c_str()));
  std::vector<double> all;
  for (const auto& a : answer_ms) all.insert(all.end(), a.begin(), a.end());
  const double median = quantile(all, 0.5), p99 = quantile(all, 0.99);
  return {stats["wall_seconds"].get<double>(), requests.load(), median, p99};
}

}  // namespace

int main(int argc, char** argv) {
  dambreak::service::ServiceLimits limits;
  if (argc > 1) limits.pacing.rate = std::atof(argv[1]);
  std::printf("client pacing: %g requests a second per address after a burst of %g\n", limits.pacing.rate, limits.pacing.burst);
  TestServer server(fresh_dir("poll-bench"), 16, 1, limits);
  const Outcome alone = run(server, 0, 0);
  const Outcome busy = run(server, 8, 0);
  const Outcome alone2 = run(server, 0, 0);
  const Outcome paced = run(server, 8, 100);
  const Outcome nice_busy = run(server, 8, 0, true);
  const double base = 0.5 * (alone.sim_seconds + alone2.sim_seconds);
  std::printf("alone: %.2f s and %.2f s\n", alone.sim_seconds, alone2.sim_seconds);
  auto print = [base](const char* what, const Outcome& o) {
    std::printf("8 clients %s: %.2f s (%+.1f %%), %ld requests (%.0f/s), answered in %.2f ms (median), %.1f ms (99th percentile)\n",
                what, o.sim_seconds, 100 * (o.sim_seconds / base - 1), o.requests, o.requests / o.sim_seconds, o.median_ms, o.p99_ms);
  };
  print("back to back", busy);
  print("every 100 ms", paced);
  print("back to back, clients at nice 19", nice_busy);
}
