// A run pushed past stability stops with a precise reason, keeping what it recorded.
#include <gtest/gtest.h>

#include <chrono>
#include <limits>
#include <thread>

#include "engine/parallel/threads.hpp"
#include "engine/scene/scene.hpp"
#include "engine/sim/simulation.hpp"
#include "engine/sim/stability_guard.hpp"
#include "support/test_cases.hpp"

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

// The scan flags any infinite or NaN value among x, y, vx, vy and rho, on a stretch of more
// particles than the parallel threshold, and names the first culprit.
TEST(Guard, EveryKindOfNonFiniteValueIsCaught) {
  const CaseConfig cfg = test::preset_case("paper-obstacle-solid");
  const Scene scene = build_scene(cfg);
  ASSERT_GT(scene.fluid.size(), static_cast<std::size_t>(kParallelMin));
  {
    StabilityGuard clean(cfg, scene, 0.0);
    EXPECT_FALSE(clean.check(scene.fluid, 1e-5, 0.0, 1)) << "the initial state is sound";
  }
  const Eigen::Index last = static_cast<Eigen::Index>(scene.fluid.size()) - 1;
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()})
    for (Field ParticleStore::*field : {&ParticleStore::x, &ParticleStore::y, &ParticleStore::vx, &ParticleStore::vy, &ParticleStore::rho}) {
      ParticleStore fluid = scene.fluid;
      (fluid.*field)[last] = bad;
      StabilityGuard guard(cfg, scene, 0.0);
      const auto why = guard.check(fluid, 1e-5, 0.25, 7);
      ASSERT_TRUE(why) << bad;
      EXPECT_NE(why->find("non-finite state of particle " + std::to_string(fluid.id[static_cast<std::size_t>(last)])), std::string::npos) << *why;
    }
}

// Fluid out of the tank is named by where it went: through a wall, or over the top of the walls
// (the tank is open above tank.height; a run-up on slip walls can pass it).
TEST(Guard, FluidOverTheWallsIsToldFromFluidThroughThem) {
  const CaseConfig cfg = test::preset_case("paper-obstacle-solid");
  const Scene scene = build_scene(cfg);
  const Eigen::Index last = static_cast<Eigen::Index>(scene.fluid.size()) - 1;
  const double dx = cfg.resolution.dx;
  auto why_at = [&](double x, double y) {
    ParticleStore fluid = scene.fluid;
    fluid.x[last] = x, fluid.y[last] = y;
    return StabilityGuard(cfg, scene, 0.0).check(fluid, 1e-5, 0.5, 9).value_or("");
  };
  EXPECT_NE(why_at(cfg.tank.length + dx, cfg.tank.height + dx).find("over the top of the tank's walls"), std::string::npos);
  EXPECT_NE(why_at(-dx, cfg.tank.height + 0.1).find("over the top of the tank's walls"), std::string::npos);
  EXPECT_NE(why_at(cfg.tank.length + dx, 0.5 * cfg.tank.height).find("left the tank through a wall"), std::string::npos);
  EXPECT_EQ(why_at(0.5 * cfg.tank.length, cfg.tank.height + 0.1), "");  // above the water, inside the walls: no fault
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
