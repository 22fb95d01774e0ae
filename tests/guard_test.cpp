// A run pushed past stability stops with a precise reason, keeping what it recorded.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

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

TEST(RunControlTest, ASlowCallbackIsFollowedByNineTimesItsLengthOfStepping) {
  RunControl control;
  control.progress_interval = 0.2;
  EXPECT_DOUBLE_EQ(control.wait_after(0.001), 0.2);  // a quick callback keeps the interval
  EXPECT_NEAR(control.wait_after(1.0), 9.0, 1e-12);   // a slow one takes at most a tenth of the run
}

TEST(RunControlTest, ASlowProgressCallbackIsNotCalledAfterEveryStep) {
  // Asked for a report after every step, a 20 ms callback (as the service's snapshots of many
  // frames once were) is called only after 180 ms of stepping each time.
  Simulation sim(test::preset_case("martin-moyce", {{"time.end", "0.05"}}));
  RunControl control;
  control.progress_interval = 0;
  int calls = 0;
  control.on_progress = [&](const Progress&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ++calls;
  };
  const RunResult r = sim.run(control);
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_GE(calls, 2);                  // one while running, one at the end
  EXPECT_LT(calls, r.stats.steps / 4);  // the old rule called it after every step
}

}  // namespace
}  // namespace dambreak
