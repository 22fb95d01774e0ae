// The cache-line round trip between a team's first two threads (what `dambreak bench` prints):
// a number for any team of two or more, none for one thread alone, and a probe whose partner
// cannot keep up stops at its budget instead of waiting for it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>

#include "engine/parallel/core_round_trip.hpp"

namespace dambreak {
namespace {

TEST(CoreRoundTrip, ATeamOfOneHasNone) {
  ThreadTeam team(1);
  EXPECT_FALSE(core_round_trip_ns(team).has_value());
}

TEST(CoreRoundTrip, TwoOrMoreThreadsGiveAPositiveTime) {
  for (const int threads : {2, 3}) {
    ThreadTeam team(threads);
    const auto start = std::chrono::steady_clock::now();
    const std::optional<double> ns = core_round_trip_ns(team, {.rounds = 500, .batches = 1});
    const double call_ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(ns.has_value()) << threads;
    EXPECT_GT(*ns, 0) << threads;
    // A round trip (per answered round, at least one) lies inside the call that measured it: a
    // figure in the wrong unit or divided by the wrong count would not.
    EXPECT_LE(*ns, call_ns) << threads;
    // The team is still whole: a later region runs on every member.
    std::atomic<int> ran{0};
    team.run([&](int) { ran.fetch_add(1, std::memory_order_relaxed); });
    EXPECT_EQ(ran.load(), threads);
  }
}

// A budget shorter than the batch: member 0 stops early, member 1 sees it, and the region ends
// (a probe that waited for its partner's next answer would hang here, ctest's timeout failing it).
TEST(CoreRoundTrip, ABatchPastItsBudgetStopsBothThreads) {
  ThreadTeam team(2);
  for (int k = 0; k < 50; ++k) {
    const std::optional<double> ns = core_round_trip_ns(team, {.rounds = 1000000000, .batches = 1, .batch_budget = std::chrono::microseconds{200}});
    ASSERT_TRUE(ns.has_value());
    EXPECT_GT(*ns, 0);
  }
}

TEST(CoreRoundTrip, AProbeOfNothingIsRefused) {
  ThreadTeam team(2);
  EXPECT_THROW(core_round_trip_ns(team, {.rounds = 0}), std::invalid_argument);
  EXPECT_THROW(core_round_trip_ns(team, {.batches = 0}), std::invalid_argument);
  EXPECT_THROW(core_round_trip_ns(team, {.batch_budget = std::chrono::microseconds{0}}), std::invalid_argument);
}

}  // namespace
}  // namespace dambreak
