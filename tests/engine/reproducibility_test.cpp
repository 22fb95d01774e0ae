// The same case gives the same result, byte for byte (wall time and throughput aside), on every
// run and on any number of threads: the pair sums are kept per block of particles, not per
// thread, and added in block order, whichever thread ran which block (each its own share first,
// then what is left of the others': engine/parallel/block_claims.hpp). A
// violent case, so that a difference in the last bit of one sum grows into a visible one.
#include <gtest/gtest.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include <atomic>
#include <thread>
#include <vector>

#include "api/json/result_json.hpp"
#include "engine/parallel/block_claims.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

namespace dambreak {
namespace {

std::string result_bytes(const CaseConfig& config) {
  Simulation sim(config);
  nlohmann::json r = api::result_json(sim.run());
  r["stats"].erase("wall_seconds");
  r["stats"].erase("particle_steps_per_second");
  r["stats"].erase("threads");  // the team the run had, which is what the thread test changes
  if (r.contains("validation")) r["validation"]["cost"].erase("wall_seconds");
  return r.dump();
}

CaseConfig violent_case(const std::string& end = "0.45") {
  return test::preset_case("paper-obstacle-solid", {{"resolution.dx", "0.01"}, {"time.end", end},
                                                    {"outputs.frames", "{\"times\": [" + end + "]}"},
                                                    {"outputs.energy", R"({"every": 0.05})"}});
}

TEST(Reproducibility, TwoRunsOfAViolentCaseAreBitIdentical) {
  ASSERT_GE(max_threads(), 1);
  const CaseConfig c = violent_case();
  const std::string first = result_bytes(c), second = result_bytes(c);
  EXPECT_GT(first.size(), 10000u);
  EXPECT_TRUE(first == second) << "results differ between two runs on " << max_threads() << " threads";
}

void expect_one_thread_and_three_give_the_same_bytes([[maybe_unused]] const CaseConfig& c) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP: one thread only";
#else
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const std::string one = result_bytes(c);
  omp_set_num_threads(3);  // more threads than this machine's cores, and an odd number
  const std::string three = result_bytes(c);
  omp_set_num_threads(threads);
  EXPECT_GT(one.size(), 10000u);
  EXPECT_TRUE(one == three) << "results differ between one thread and three";
#endif
}

// Any last-bit difference shows in the frame's positions.
TEST(Reproducibility, OneThreadAndThreeGiveTheSameBytes) { expect_one_thread_and_three_give_the_same_bytes(violent_case("0.25")); }

// Buchner's impact-load schemes (Adami walls, the Riemann pressure term, shifting), through the
// impact and with sensors on the face: their extrapolation and the shifting pass too.
TEST(Reproducibility, ImpactLoadSchemesGiveTheSameBytesOnOneThreadAndThree) {
  expect_one_thread_and_three_give_the_same_bytes(test::preset_case(
      "buchner", {{"resolution.dx", "0.04"}, {"time.end", "0.7"}, {"outputs.frames", R"({"times": [0.7]})"},
                  {"outputs.wall_pressure", R"({"y": [0.006, 0.06], "every": 0.005, "diameter": 0.0084})"}}));
}

// Double-precision pair sums (the default is single): their partial sums too are added in block order.
TEST(Reproducibility, OneThreadAndThreeGiveTheSameBytesWithDoublePrecisionPairs) {
  CaseConfig c = violent_case("0.15");
  c.schemes.pair_precision = PairPrecision::Double;
  expect_one_thread_and_three_give_the_same_bytes(c);
}

// Every block runs exactly once, on teams of one to five threads and with as many blocks as
// threads or fewer, and a thread that arrives only after all the others have finished finds its
// whole share taken by them (it waits on a count, not a clock: the same on a loaded machine).
TEST(BlockClaims, EveryBlockRunsOnceAndALateThreadsShareIsTakenByTheOthers) {
  BlockClaims claims;
  for (const bool late : {false, true}) {
    for (const int threads : {1, 2, 3, 5}) {
      ThreadTeam team(threads);
      for (const std::size_t count : {0, 1, 3, 5, 16, 101}) {
        std::vector<std::atomic<int>> runs(count), runner(count);
        std::atomic<int> finished = 0;
        claims.reset(count);
        team.run([&](int index) {
          if (late && index == 0)
            while (finished.load() < threads - 1) std::this_thread::yield();
          claims.run(TeamMember(team, index), [&](std::size_t b) { ++runs[b], runner[b] = index; });
          ++finished;
        });
        const std::string where = std::to_string(count) + " blocks, " + std::to_string(threads) + " threads" + (late ? ", thread 0 late" : "");
        for (std::size_t b = 0; b < count; ++b) ASSERT_EQ(runs[b], 1) << "block " << b << ": " << where;
        if (late && threads > 1)
          for (std::size_t b = 0; b < count; ++b) EXPECT_NE(runner[b], 0) << "block " << b << ": " << where;
      }
    }
  }
}

}  // namespace
}  // namespace dambreak
