// The same case on the same number of threads gives the same result, byte for byte (wall time
// and throughput aside): the parallel sums are added in a fixed order. A violent case, so that
// a difference in the last bit of one sum grows into a visible one within the run.
#include <gtest/gtest.h>

#include "api/result_json.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/sim/simulation.hpp"
#include "test_cases.hpp"

namespace dambreak {
namespace {

std::string result_bytes(const CaseConfig& config) {
  Simulation sim(config);
  nlohmann::json r = api::result_json(sim.run(), config.resolution.dx);
  r["stats"].erase("wall_seconds");
  r["stats"].erase("particle_steps_per_second");
  if (r.contains("validation")) r["validation"]["cost"].erase("wall_seconds");
  return r.dump();
}

TEST(Reproducibility, TwoRunsOfAViolentCaseAreBitIdentical) {
  ASSERT_GE(max_threads(), 1);
  const CaseConfig c = test::preset_case("paper-obstacle-solid", {{"resolution.dx", "0.01"}, {"time.end", "0.45"},
                                                                 {"outputs.frames", R"({"times": [0.45]})"},
                                                                 {"outputs.energy", R"({"every": 0.05})"}});
  const std::string first = result_bytes(c), second = result_bytes(c);
  EXPECT_GT(first.size(), 10000u);
  EXPECT_TRUE(first == second) << "results differ between two runs on " << max_threads() << " threads";
}

}  // namespace
}  // namespace dambreak
