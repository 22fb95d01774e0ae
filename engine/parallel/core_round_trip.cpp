#include "engine/parallel/core_round_trip.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace dambreak {

namespace {
constexpr std::int64_t kStop = -1;

// One batch: member 0 serves 2r - 1, member 1 answers 2r; the other members of a larger team
// wait out the region. Past the budget member 0 swaps in kStop, which member 1's exchange sees,
// so neither waits for a value that never comes. Returns member 0's time a round trip answered.
double one_batch(ThreadTeam& team, const RoundTripProbe& probe) {
  struct alignas(64) Ball {
    std::atomic<std::int64_t> value{0};
  } ball;
  double ns = 0;
  team.run([&](int member) {
    if (member == 0) {
      using clock = std::chrono::steady_clock;
      const auto start = clock::now(), deadline = start + probe.batch_budget;
      // True once member 1 has answered `want`, false past the deadline.
      auto answered_by_deadline = [&](std::int64_t want) {
        for (std::int64_t spins = 1; ball.value.load(std::memory_order_acquire) != want; ++spins)
          if (spins % 1024 == 0 && clock::now() > deadline) return false;
        return true;
      };
      std::int64_t answered = 0;
      while (answered < probe.rounds) {
        const std::int64_t r = answered + 1;
        ball.value.store(2 * r - 1, std::memory_order_release);
        if (!answered_by_deadline(2 * r)) break;
        answered = r;
      }
      // Stops member 1 either way; an answer that came in just before counts.
      if (ball.value.exchange(kStop, std::memory_order_acq_rel) == 2 * (answered + 1)) ++answered;
      ns = std::chrono::duration<double, std::nano>(clock::now() - start).count() / static_cast<double>(std::max<std::int64_t>(1, answered));
    } else if (member == 1) {
      for (std::int64_t r = 1;; ++r) {
        std::int64_t v;
        while ((v = ball.value.load(std::memory_order_acquire)) != 2 * r - 1)
          if (v == kStop) return;
        std::int64_t expected = 2 * r - 1;
        if (!ball.value.compare_exchange_strong(expected, 2 * r, std::memory_order_acq_rel)) return;  // stopped meanwhile
      }
    }
  });
  return ns;
}
}  // namespace

std::optional<double> core_round_trip_ns(ThreadTeam& team, const RoundTripProbe& probe) {
  if (probe.rounds < 1 || probe.batches < 1 || probe.batch_budget.count() < 1)
    throw std::invalid_argument("a round-trip probe needs at least one round, one batch and a budget of 1 us, not " +
                                std::to_string(probe.rounds) + ", " + std::to_string(probe.batches) + " and " +
                                std::to_string(probe.batch_budget.count()) + " us");
  if (team.size() < 2) return std::nullopt;
  std::vector<double> times;
  for (int b = 0; b < probe.batches; ++b) times.push_back(one_batch(team, probe));
  const auto middle = times.begin() + probe.batches / 2;
  std::nth_element(times.begin(), middle, times.end());
  return *middle;
}

}  // namespace dambreak
