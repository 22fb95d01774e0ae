// The engine's thread team: every member runs each region once, the barrier holds every member
// until all have arrived, and threads that went to sleep (past their spin) are woken, at the
// start of a region and at a barrier.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "engine/parallel/threads.hpp"

namespace dambreak {
namespace {

TEST(ThreadTeam, EveryMemberRunsEachRegionOnce) {
  for (const int threads : {1, 2, 3, 5}) {
    ThreadTeam team(threads);
    EXPECT_EQ(team.size(), threads);
    std::vector<long> calls(static_cast<std::size_t>(threads), 0);  // each member writes only its own
    for (int region = 0; region < 2000; ++region) team.run([&](int index) { ++calls[static_cast<std::size_t>(index)]; });
    for (int m = 0; m < threads; ++m) EXPECT_EQ(calls[static_cast<std::size_t>(m)], 2000) << m << " of " << threads;
  }
  EXPECT_THROW(ThreadTeam(0), std::invalid_argument);
}

// Each member writes its slot, waits at the barrier, then reads every other member's slot: a
// barrier that let one through early would show a slot still at the phase before.
TEST(ThreadTeam, NoMemberPassesTheBarrierBeforeAllHaveArrived) {
  for (const int threads : {2, 3, 5}) {
    ThreadTeam team(threads);
    std::vector<std::atomic<int>> phase(static_cast<std::size_t>(threads));
    std::atomic<int> early{0};
    for (int region = 0; region < 200; ++region)
      team.run([&](int index) {
        const TeamMember me(team, index);
        for (int k = 1; k <= 10; ++k) {
          phase[static_cast<std::size_t>(index)].store(region * 10 + k);
          me.barrier();
          for (const auto& p : phase) early += p.load() < region * 10 + k;
          me.barrier();  // nobody writes the next phase before everyone has read this one
        }
      });
    EXPECT_EQ(early.load(), 0) << threads << " threads";
  }
}

// Past their spin (50 us) waiting threads sleep on a futex: a region started after a pause, and a
// barrier whose last member comes late, must wake them.
TEST(ThreadTeam, SleepingMembersAreWokenByARegionAndByABarrier) {
  ThreadTeam team(3);
  std::atomic<int> ran{0}, after_barrier{0};
  for (int round = 0; round < 5; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the helpers fall asleep
    team.run([&](int index) {
      ++ran;
      if (index == 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the others fall asleep at the barrier
      team.barrier();
      ++after_barrier;
    });
  }
  EXPECT_EQ(ran.load(), 15);
  EXPECT_EQ(after_barrier.load(), 15);
}

// Destroying a team wakes its sleeping helpers and joins them (a lost wake-up would hang here:
// ctest's timeout for this file is 60 s).
TEST(ThreadTeam, ATeamWhoseHelpersSleepIsDestroyed) {
  int regions = 0;
  for (int k = 0; k < 5; ++k) {
    ThreadTeam team(3);
    team.run([&](int index) {
      if (index == 0) ++regions;
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // past the spin: asleep
  }
  EXPECT_EQ(regions, 5);
}

// Writes made by one member before the barrier are seen by the others after it, and the
// caller sees every member's writes once run() returns.
TEST(ThreadTeam, WritesBeforeTheBarrierAreSeenAfterIt) {
  ThreadTeam team(2);
  std::vector<double> a(100000), b(100000);
  for (int round = 0; round < 20; ++round) {
    parallel_region(&team, true, [&](const TeamMember& m) {
      const Stretch own = own_stretch(static_cast<std::int64_t>(a.size()), m);
      for (std::int64_t i = own.begin; i < own.end; ++i) a[static_cast<std::size_t>(i)] = round + i;
      m.barrier();
      // Each member reads the other's stretch, reversed.
      const Stretch other = own_stretch(static_cast<std::int64_t>(a.size()), TeamMember(team, 1 - m.index()));
      for (std::int64_t i = other.begin; i < other.end; ++i) b[static_cast<std::size_t>(i)] = a[static_cast<std::size_t>(i)];
    });
    for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(b[i], round + static_cast<double>(i)) << i;
  }
}

}  // namespace
}  // namespace dambreak
