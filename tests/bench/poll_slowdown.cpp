// Benchmark (not a test): how much 8 clients polling a running job's status and results slow
// the simulation down. Runs the same job alone, with 8 clients polling back to back, alone
// again, and with 8 clients polling every 100 ms; prints the simulation's wall time for each.
#include <atomic>
#include <cstdio>
#include <thread>

#include "../service_fixture.hpp"

using namespace dambreak::test;
using nlohmann::json;

namespace {

struct Outcome {
  double sim_seconds = 0;
  long requests = 0;
};

Outcome run(TestServer& server, int clients, int pause_ms, bool nice_clients = false) {
  auto c = server.client();
  const json body{{"preset", "paper-obstacle-solid"}, {"set", {{"resolution.dx", 0.01}}}};
  auto r = c.Post("/jobs", body.dump(), "application/json");
  const std::string id = body_of(r)["jobID"];
  std::atomic<bool> done{false};
  std::atomic<long> requests{0};
  std::vector<std::thread> pollers;
  for (int k = 0; k < clients; ++k)
    pollers.emplace_back([&, k] {
      if (nice_clients) dambreak::service::lower_thread_priority(19);  // as a low-priority client process would be
      auto pc = server.client();
      const char* parts[] = {"", "/results/front", "/results/wall_pressure", "/results/energy"};
      for (int n = 0; !done; ++n) {
        pc.Get(("/jobs/" + id + parts[(n + k) % 4]).c_str());
        ++requests;
        if (pause_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms));
      }
    });
  const json doc = wait_for_job(c, id, 600);
  done = true;
  for (auto& t : pollers) t.join();
  const json stats = body_of(c.Get(("/jobs/" + id + "/results/stats").c_str()));
  return {stats["wall_seconds"].get<double>(), requests.load()};
}

}  // namespace

int main() {
  TestServer server(fresh_dir("poll-bench"), 16, 1);
  const Outcome alone = run(server, 0, 0);
  const Outcome busy = run(server, 8, 0);
  const Outcome alone2 = run(server, 0, 0);
  const Outcome paced = run(server, 8, 100);
  const Outcome nice_busy = run(server, 8, 0, true);
  const double base = 0.5 * (alone.sim_seconds + alone2.sim_seconds);
  std::printf("alone: %.2f s and %.2f s\n", alone.sim_seconds, alone2.sim_seconds);
  std::printf("8 clients back to back: %.2f s (%+.1f %%), %ld requests (%.0f/s)\n", busy.sim_seconds,
              100 * (busy.sim_seconds / base - 1), busy.requests, busy.requests / busy.sim_seconds);
  std::printf("8 clients every 100 ms: %.2f s (%+.1f %%), %ld requests (%.0f/s)\n", paced.sim_seconds,
              100 * (paced.sim_seconds / base - 1), paced.requests, paced.requests / paced.sim_seconds);
  std::printf("8 clients back to back, clients at nice 19: %.2f s (%+.1f %%), %ld requests (%.0f/s)\n", nice_busy.sim_seconds,
              100 * (nice_busy.sim_seconds / base - 1), nice_busy.requests, nice_busy.requests / nice_busy.sim_seconds);
}
