// Fine-resolution validation (label `validation`, built with -DDAMBREAK_VALIDATION=ON): errors
// against the closed forms at dx = 0.01 and 0.005 m with their self-convergence, Martin & Moyce
// at a/40, and the full paper presets for 1.0 s with no particle lost. Each test prints its
// figures with their run times.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

namespace dambreak {
namespace {

RunResult run_preset(const std::string& name, const std::vector<std::pair<std::string, std::string>>& set = {}) {
  Simulation sim(test::preset_case(name, set));
  RunResult r = sim.run();
  EXPECT_EQ(r.status, RunStatus::Completed) << r.message;
  EXPECT_EQ(r.stats.particles_lost, 0u);
  return r;
}

// Mean |h_a - h_b| / h0 at the points the two profiles share (the coarse grid is inside the fine one).
double self_convergence(const ProfileComparison& coarse, const ProfileComparison& fine, double h0) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < coarse.x.size(); ++i)
    for (std::size_t j = 0; j < fine.x.size(); ++j)
      if (std::abs(fine.x[j] - coarse.x[i]) < 1e-9) sum += std::abs(fine.depth_sim[j] - coarse.depth_sim[i]), ++n;
  return n > 0 ? sum / n / h0 : 1.0;
}

void closed_form_ladder(const std::string& preset, double l1_fine_max) {
  const RunResult a = run_preset(preset, {{"resolution.dx", "0.01"}});
  const RunResult b = run_preset(preset, {{"resolution.dx", "0.005"}});
  const auto& pa = a.validation->profiles;
  const auto& pb = b.validation->profiles;
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t k = 0; k < pa.size(); ++k) {
    const double self = self_convergence(pa[k], pb[k], a.validation->h0);
    std::printf("%s t = %.2f s: L1 %.4f (dx 0.01, %.1f s) %.4f (dx 0.005, %.1f s); Linf %.3f %.3f; front %+.3f %+.3f m; self-convergence %.4f\n",
                preset.c_str(), pa[k].t, pa[k].l1, a.stats.wall_seconds, pb[k].l1, b.stats.wall_seconds, pa[k].linf, pb[k].linf,
                pa[k].front_sim - pa[k].front_exact, pb[k].front_sim - pb[k].front_exact, self);
    EXPECT_LT(pb[k].l1, l1_fine_max);
    EXPECT_LT(self, pb[k].l1);  // the two resolutions agree better than either agrees with shallow-water theory
  }
}

TEST(Validation, RitterAtTwoFineResolutions) { closed_form_ladder("ritter", 0.046); }
TEST(Validation, StokerAtTwoFineResolutions) { closed_form_ladder("stoker", 0.036); }

TEST(Validation, MartinMoyceAtFortyParticlesPerWidth) {
  const RunResult r = run_preset("martin-moyce", {{"resolution.dx", "0.00142875"}});
  const ClockFit fit = *r.validation->clock_fit;
  std::printf("martin-moyce a/40: rms dZ %.3f after clock shift dT = %.3f (%d points), %.1f s\n", fit.rms_dz, fit.shift, fit.points, r.stats.wall_seconds);
  EXPECT_LT(fit.rms_dz, 0.08);
  EXPECT_GT(fit.shift, 0.1);  // literature: an instant release leads by dT of 0.2-0.27
}

TEST(Validation, PaperPresetsRunOneSecondWithNoParticleLost) {
  for (const char* name : {"paper-obstacle-solid", "paper-obstacle-perforated"}) {
    const RunResult r = run_preset(name);
    EXPECT_DOUBLE_EQ(r.stats.simulated_time, 1.0);
    const auto& e = r.energy->samples;
    std::printf("%s: %zu fluid + %zu wall particles, %ld steps, %.1f s, energy left at 1 s %.3f of initial, max density deviation %.3f\n",
                name, r.stats.fluid_particles, r.stats.wall_particles, r.stats.steps, r.stats.wall_seconds,
                e.back().total() / r.energy->initial_total, r.stats.max_density_deviation);
    EXPECT_LT(e.back().total(), r.energy->initial_total);  // dissipative: energy never created
  }
}

// Buchner at dx = 0.01 m on mDBC slip walls: the impact corner once let a particle through the
// floor (t = 0.94 s) before the contact spring; P1 on the face against the data. (No-slip with
// artificial viscosity fails here: the density at the impact corner leaves the guard's band.)
TEST(Validation, BuchnerOnModifiedWallsAtOneCentimetre) {
  for (const char* b : {"mdbc-slip"}) {
    const RunResult r = run_preset("buchner", {{"resolution.dx", "0.01"}, {"time.end", "1.25"}, {"schemes.boundary", std::string("\"") + b + "\""}});
    ASSERT_TRUE(r.validation && r.validation->pressure_fit);
    const PressureFit& f = *r.validation->pressure_fit;
    std::printf("buchner dx 0.01 %s: impact T %.3f (data %.3f), peak %.3f (%.3f), mean T3-5 %.3f (%.3f), lowest %.3f, %.1f s\n", b,
                f.impact_sim, f.impact_exp, f.peak_sim, f.peak_exp, f.mean_sim, f.mean_exp, f.lowest_after_impact_sim, r.stats.wall_seconds);
    EXPECT_GT(f.lowest_after_impact_sim, -0.1);
  }
}

}  // namespace
}  // namespace dambreak
