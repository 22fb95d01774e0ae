// A run pushed past stability stops with a precise reason, keeping what it recorded.
#include <gtest/gtest.h>

#include "engine/sim/simulation.hpp"
#include "test_cases.hpp"

namespace dambreak {
namespace {

TEST(Guard, TooSlowSoundSpeedTripsTheDensityBand) {
  // c0 = 1.5 sqrt(g H): far too compressible; the falling column squeezes the water near the
  // corner past 1.3 rho0 (measured: 1.31 rho0 at t = 0.098 s, step 458).
  Simulation sim(test::preset_case("martin-moyce", {{"physics.c0", "1.6"}, {"time.end", "0.3"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Failed);
  EXPECT_NE(r.message.find("density"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("rho0"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("step"), std::string::npos) << r.message;
  EXPECT_LT(r.stats.simulated_time, 0.3);
  ASSERT_TRUE(r.front);
  EXPECT_FALSE(r.front->t.empty());  // results up to the failure stay readable
}

TEST(Guard, NarrowBandIsEnforced) {
  Simulation sim(test::preset_case("martin-moyce", {{"guard.density_band", "[0.999, 1.001]"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Failed);
  EXPECT_NE(r.message.find("left [0.999, 1.001] rho0"), std::string::npos) << r.message;
}

TEST(Guard, CancelStopsARun) {
  Simulation sim(test::preset_case("martin-moyce"));
  std::atomic<bool> cancel{true};
  RunControl control;
  control.cancel = &cancel;
  const RunResult r = sim.run(control);
  EXPECT_EQ(r.status, RunStatus::Cancelled);
  EXPECT_EQ(r.stats.steps, 0);
}

}  // namespace
}  // namespace dambreak
