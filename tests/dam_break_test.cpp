// Dam breaks against closed forms (Ritter, Stoker) and experiment (Martin & Moyce), coarse.
// Tolerances sit above the errors measured at these resolutions and at or below the accuracy
// anchor (DualSPHysics 5.4: L1 0.052 Ritter, 0.036 Stoker at dp = 0.02).
#include <gtest/gtest.h>

#include "engine/sim/simulation.hpp"
#include "test_cases.hpp"

namespace dambreak {
namespace {

struct Errors {
  double mean_l1 = 0, worst_front = 0;
  std::vector<ProtocolComparison> protocol;  // at each compared time
};

Errors run_errors(const std::string& preset, double dx) {
  Simulation sim(test::preset_case(preset, {{"resolution.dx", std::to_string(dx)}}));
  const RunResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_EQ(r.stats.particles_lost, 0u);
  Errors e;
  for (const auto& p : r.validation->profiles) {
    e.mean_l1 += p.l1 / r.validation->profiles.size();
    e.worst_front = std::max(e.worst_front, std::abs(p.front_error));
    e.protocol.push_back(p.protocol);
  }
  return e;
}

TEST(DamBreak, RitterErrorsAreSmallAndFallWithSpacing) {
  const Errors coarse = run_errors("ritter", 0.04), fine = run_errors("ritter", 0.02);
  EXPECT_LT(coarse.mean_l1, 0.052);  // measured 0.044
  EXPECT_LT(fine.mean_l1, 0.036);    // measured 0.030
  EXPECT_LT(fine.mean_l1, coarse.mean_l1);
  // The leading edge is thinner than a particle and lags 2 c0 t (anchor: 0.6-1.0 m at 0.6 s).
  EXPECT_LT(fine.worst_front, 2.2);  // / h0: 1.0 m measured
  EXPECT_LT(fine.worst_front, coarse.worst_front);
  // On the DualSPHysics protocol, beside its published figures at dp = 0.02 m (L1 0.0524 at
  // 0.3 s, front -1.04 m at 0.6 s): measured 0.0519 and -1.01 m.
  ASSERT_EQ(fine.protocol.size(), 2u);
  EXPECT_NEAR(fine.protocol[0].l1, 0.052, 0.004);
  EXPECT_NEAR(fine.protocol[1].front_error, -1.0, 0.15);
}

TEST(DamBreak, StokerErrorsAreSmallAndFallWithSpacing) {
  const Errors coarse = run_errors("stoker", 0.04), fine = run_errors("stoker", 0.02);
  EXPECT_LT(coarse.mean_l1, 0.042);  // measured 0.037
  EXPECT_LT(fine.mean_l1, 0.036);    // measured 0.034
  EXPECT_LT(fine.mean_l1, coarse.mean_l1);
  EXPECT_LT(fine.worst_front, 0.4);  // bore within 0.2 m of the closed form (anchor 0.14-0.19 m)
  // On the protocol at 0.3 s (DualSPHysics at dp = 0.02 m: L1 0.0363, bore -0.14 m): 0.0370, -0.13 m.
  ASSERT_EQ(fine.protocol.size(), 2u);
  EXPECT_NEAR(fine.protocol[1].l1, 0.037, 0.004);
  EXPECT_NEAR(fine.protocol[1].front_error, -0.13, 0.1);
}

// Buchner P1 read half the experiment after the impact with dynamic walls: their gap keeps the
// run-up sheet off the wall and a probe 2h from the face sits at its edge (dx = 0.02 m: mean
// P over T in [3, 5] 0.33 against the data's 0.55). mDBC walls with the sensor on the face
// read 0.47 with no negative sample after the impact; this guards both.
TEST(DamBreak, BuchnerP1OnTheFaceOfModifiedWalls) {
  Simulation sim(test::preset_case("buchner", {{"schemes.boundary", "\"mdbc-slip\""}, {"time.end", "1.25"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_TRUE(r.validation->pressure_fit);
  const PressureFit& f = *r.validation->pressure_fit;
  EXPECT_NEAR(f.mean_exp, 0.55, 0.02);
  EXPECT_GT(f.mean_sim, 0.42);                    // measured 0.466
  EXPECT_GT(f.lowest_after_impact_sim, -0.1);     // measured +0.09
  EXPECT_LT(std::abs(f.impact_sim - f.impact_exp), 0.35);  // measured 2.89 against 2.62: still late
}

TEST(DamBreak, MartinMoyceFrontAfterClockShift) {
  Simulation sim(test::preset_case("martin-moyce"));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_TRUE(r.validation->clock_fit);
  EXPECT_GE(r.validation->clock_fit->points, 15);
  EXPECT_LT(r.validation->clock_fit->rms_dz, 0.1);  // measured 0.074 at a/20
  EXPECT_GE(r.validation->clock_fit->shift, 0.0);   // an instant release leads the experiment
}

}  // namespace
}  // namespace dambreak
