// No fluid particle leaves the tank or enters an obstacle on the violent paper cases
// (dam break onto an obstacle, run-up and overturning at the right wall), for every wall kind.
#include <gtest/gtest.h>

#include "engine/sim/simulation.hpp"
#include "test_cases.hpp"

namespace dambreak {
namespace {

void expect_contained(const std::string& preset, const std::string& boundary, const std::string& shifting = "none") {
  Simulation sim(test::preset_case(preset, {{"resolution.dx", "0.01"}, {"schemes.boundary", "\"" + boundary + "\""},
                                            {"schemes.shifting", "\"" + shifting + "\""}}));
  const RunResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_EQ(r.stats.particles_lost, 0u);
  EXPECT_DOUBLE_EQ(r.stats.simulated_time, 1.0);
  // Independent of the guard: every particle is inside the tank and outside the obstacle. mDBC
  // walls keep no gap and stop an impact with a contact spring behind the face: within 0.1 dx.
  const ParticleStore& f = sim.fluid();
  const auto& o = sim.config().obstacles.front();
  const double tol = boundary.rfind("mdbc", 0) == 0 ? 0.1 * sim.config().resolution.dx : 0.0;
  for (Eigen::Index i = 0; i < f.x.size(); ++i) {
    ASSERT_GE(f.x[i], -tol);
    ASSERT_LE(f.x[i], 1.2 + tol);
    ASSERT_GE(f.y[i], -tol);
    const bool in_obstacle = f.x[i] > o.x_min + tol && f.x[i] < o.x_min + o.width - tol && f.y[i] < o.height - tol;
    bool in_slot = false;
    for (const auto& s : o.slots) in_slot = in_slot || (f.y[i] > s.y_min && f.y[i] < s.y_max);
    ASSERT_FALSE(in_obstacle && !in_slot) << "particle " << f.id[i] << " at " << f.x[i] << ", " << f.y[i];
  }
  EXPECT_LT(r.stats.max_density_deviation, 0.3);
}

TEST(ViolentBreak, SolidObstacleRepulsiveWalls) { expect_contained("paper-obstacle-solid", "repulsive"); }
TEST(ViolentBreak, PerforatedObstacleRepulsiveWalls) { expect_contained("paper-obstacle-perforated", "repulsive"); }
TEST(ViolentBreak, SolidObstacleDynamicWalls) { expect_contained("paper-obstacle-solid", "dynamic"); }
TEST(ViolentBreak, PerforatedObstacleDynamicWalls) { expect_contained("paper-obstacle-perforated", "dynamic"); }
TEST(ViolentBreak, SolidObstacleDynamicWallsWithShifting) { expect_contained("paper-obstacle-solid", "dynamic", "fickian"); }
TEST(ViolentBreak, SolidObstacleModifiedSlipWalls) { expect_contained("paper-obstacle-solid", "mdbc-slip"); }
TEST(ViolentBreak, SolidObstacleModifiedNoSlipWalls) { expect_contained("paper-obstacle-solid", "mdbc-no-slip"); }

}  // namespace
}  // namespace dambreak
