// Dam breaks against closed forms (Ritter, Stoker) and experiment (Martin & Moyce), coarse.
// Tolerances sit above the errors measured at these resolutions and at or below the accuracy
// anchor (DualSPHysics 5.4: L1 0.052 Ritter, 0.036 Stoker at dp = 0.02).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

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

// Buchner on mDBC walls with the paper's terms, sensors on the face. P1 at 0.16 m is out of a 2D
// flow's reach (its converged 2D load, De Courcy et al. 2024, means 0.337 over T in [3, 5] against
// the data's 0.55): measured at dx 0.02 m 0.376, its load first above 0.3 at T = 3.24 (the data's
// 2.62), no sample under -0.1 after it up to T = 5.06. P2, at 0.584 m, sees only the run-up: its
// load passes 0.1 at T = 4.61 (data 4.87), peaks at 0.263 at T = 5.33 (data 0.236 at 5.59),
// means 0.106 over T in [4.5, 6.5] (data 0.119), RMS dP 0.062. These are chaotic: with dx moved by
// up to 3e-7 of itself (six runs each) P2's impact fell at T = 4.61-4.65 in single precision and
// 4.60-4.74 in double, its peak at 0.249-0.343 and 0.256-0.322.
TEST(DamBreak, BuchnerP1AndP2OnTheFaceOfModifiedWalls) {
  Simulation sim(test::preset_case("buchner", {{"schemes.boundary", "\"mdbc-slip\""}, {"schemes.pressure", "\"central\""},
                                               {"schemes.diffusion", "\"fourtakas\""}, {"schemes.shifting", "\"none\""}, {"time.end", "1.9"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_TRUE(r.validation->pressure_fit);
  const PressureFit& f = *r.validation->pressure_fit;
  EXPECT_NEAR(f.mean_exp, 0.55, 0.02);
  EXPECT_NEAR(f.mean_sim, 0.337, 0.06);           // the converged 2D load; measured 0.376
  double lowest = INFINITY;  // up to T = 5.06; the returning plunger's second impact comes later
  for (const FrontPoint& p : r.validation->pressure)
    if (p.t_star >= f.impact_sim && p.t_star <= 5.06) lowest = std::min(lowest, p.z_star);
  EXPECT_GT(lowest, -0.1);                        // measured +0.09

  ASSERT_TRUE(r.validation->p2_fit);
  const PressureFit& p2 = *r.validation->p2_fit;
  EXPECT_EQ(p2.points, 47);  // the whole P2 record, to T = 7.52
  EXPECT_NEAR(p2.impact_exp, 4.87, 0.01);
  EXPECT_NEAR(p2.peak_exp, 0.236, 0.001);
  EXPECT_LT(std::abs(p2.impact_sim - p2.impact_exp), 0.35);
  EXPECT_NEAR(p2.peak_sim, p2.peak_exp, 0.4 * p2.peak_exp);
  EXPECT_NEAR(p2.mean_sim, p2.mean_exp, 0.3 * p2.mean_exp);
  EXPECT_LT(p2.rms_dp, 0.09);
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
