// The paper-reproduction observables against cases whose answer is known by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

#include "api/json/result_json.hpp"
#include "engine/observe/cavities.hpp"
#include "engine/reference/buchner.hpp"
#include "engine/reference/martin_moyce.hpp"
#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

namespace dambreak {
namespace {

ParticleStore lattice_with_hole(double dx, int n, int hole_lo, int hole_hi, bool open_to_top) {
  ParticleStore s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const bool in_hole = i >= hole_lo && i < hole_hi && j >= hole_lo && (open_to_top || j < hole_hi);
      if (!in_hole) s.add((i + 0.5) * dx, (j + 0.5) * dx, 1000, 1000 * dx * dx);
    }
  return s;
}

TEST(Cavities, EnclosedSquareHoleIsMeasured) {
  const double dx = 0.01;
  CavityFinder finder(0.4, 0.6, dx, {});
  // 40 x 40 lattice (0.4 m), a hole of 10 x 10 spacings in the middle: the water reaches 0.25 dx
  // into it from each side, so the air is 9.5 dx square = 90.25 dx^2, measured on cells of dx/2
  // (the first ring of cells sits exactly at the reach: between 81 and 100 dx^2).
  const CavitySample s = finder.measure(lattice_with_hole(dx, 40, 15, 25, false), 0.0);
  EXPECT_EQ(s.count, 1);
  EXPECT_NEAR(s.area / (dx * dx), 90.25, 0.11 * 90.25);
  EXPECT_DOUBLE_EQ(s.largest, s.area);
}

TEST(Cavities, AirOpenToTheTopIsNotEnclosed) {
  const double dx = 0.01;
  CavityFinder finder(0.4, 0.6, dx, {});
  const CavitySample s = finder.measure(lattice_with_hole(dx, 40, 15, 25, true), 0.0);
  EXPECT_EQ(s.count, 0);
  EXPECT_NEAR(s.area, 0.0, 1e-12);
}

TEST(Cavities, ObstaclesAreNotAir) {
  const double dx = 0.01;
  // The hole is filled by a solid box: nothing enclosed.
  CavityFinder finder(0.4, 0.6, dx, {Box{0.15, 0.15, 0.25, 0.25}});
  EXPECT_EQ(finder.measure(lattice_with_hole(dx, 40, 15, 25, false), 0.0).count, 0);
}

TEST(Observables, SplashRunupAndWallPressureOnThePaperCase) {
  Simulation sim(test::preset_case("paper-obstacle-solid", {{"resolution.dx", "0.02"}, {"time.end", "0.9"}, {"outputs.frames.times", "[0.25]"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  // At rest the splash window holds no water; the jet off the obstacle then rises above it (0.2 m).
  EXPECT_DOUBLE_EQ(r.splash->height.front(), 0.0);
  EXPECT_GT(*std::max_element(r.splash->height.begin(), r.splash->height.end()), 0.2);
  // Nothing at the right wall at first, water running up it later.
  EXPECT_DOUBLE_EQ(r.runup->height.front(), 0.0);
  EXPECT_GT(*std::max_element(r.runup->height.begin(), r.runup->height.end()), 0.1);
  // Wall pressure: dry (null) at t = 0, wet and positive at the foot of the wall later.
  EXPECT_FALSE(r.wall_pressure->pressure.front()[0].has_value());
  double peak = 0;
  for (const auto& row : r.wall_pressure->pressure) peak = std::max(peak, row[0].value_or(0));
  EXPECT_GT(peak, 1000.0 * 9.81 * 0.05);  // at least the weight of 5 cm of water
}

// The preset (Adami walls, Riemann pressure term, shifting; sensors on the face) at dx 0.02 m
// (H/30). P1 at 0.16 m, against the data: RMS dP 0.252; its mean over T in [3, 5] 0.384 against the
// data's 0.548, under it as every converged 2D solution is (0.337 there, the test below), and its
// load first above 0.3 at T = 3.28 against 2.62. P2 (0.584 m) on the face sees the run-up sheet,
// which the old inset sensor missed: RMS dP 0.138, impact T = 4.52 (data 4.87), peak 0.68 (0.24).
TEST(Observables, BuchnerWallPressure) {
  Simulation sim(test::preset_case("buchner"));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_TRUE(r.validation->pressure_fit);
  const PressureFit& f = *r.validation->pressure_fit;
  EXPECT_EQ(f.points, 98);
  EXPECT_LT(f.rms_dp, 0.3);
  EXPECT_LT(f.mean_sim, 0.8 * f.mean_exp);
  EXPECT_GT(f.impact_sim, f.impact_exp);  // a 2D flow's load at 0.16 m rises later than the experiment's
  ASSERT_TRUE(r.validation->p2_fit);
  EXPECT_EQ(r.validation->p2_fit->points, 47);
  EXPECT_LT(std::abs(r.validation->p2_fit->impact_sim - r.validation->p2_fit->impact_exp), 0.5);
  EXPECT_LT(r.validation->p2_fit->rms_dp, 0.2);
}

// The preset's load at each of the converged 2D solution's heights (De Courcy et al. 2024, H/400,
// 8.4 mm sensors on the face), at dx 0.02 m, means over T in [3, 4] / [4, 5], the mean of five runs
// with dx moved by k 1e-7 of itself (k = 0 .. 4): the impact is chaotic, and one run's 6 mm mean
// over [3, 4] ranges over 0.070-0.108 above the reference under such a change, before and after the
// twin-lane Riemann pass (a single run once passed 0.085 by that luck). Measured, the five runs' means
// against the reference: 6 mm +0.087 / +0.065, 30 mm +0.056 / +0.058, 60 mm +0.056 / +0.058, 160 mm
// +0.043 / +0.059 (reference 1.119 / 0.941, 1.037 / 0.879, 0.888 / 0.795, 0.251 / 0.410): 5-17 %
// over it at H/30 (at H/60 and H/120, docs/paper-reproduction.md). Each run: near the floor above the
// experiment's level, at 0.16 m under it (over T in [3, 5]: the 2D limit there).
TEST(Observables, BuchnerLoadMatchesAFinePublishedSolutionAtEachHeight) {
  constexpr int kRuns = 5;
  std::vector<WallLoadComparison> mean(4);  // of the runs, at each height
  for (int k = 0; k < kRuns; ++k) {
    SCOPED_TRACE(k);
    std::ostringstream dx;
    dx << std::setprecision(17) << 0.02 * (1 + 1e-7 * k);
    Simulation sim(test::preset_case("buchner", {{"time.end", "1.25"}, {"resolution.dx", dx.str()}}));
    const RunResult r = sim.run();
    ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
    ASSERT_EQ(r.validation->wall_load.size(), 4u);
    EXPECT_DOUBLE_EQ(r.validation->wall_load.back().y, 0.16);
    const double data_mean = r.validation->pressure_fit->mean_exp;  // over T in [3, 5]
    for (std::size_t s = 0; s < 4; ++s) {
      const WallLoadComparison& c = r.validation->wall_load[s];
      SCOPED_TRACE(c.y);
      if (c.y < 0.1) EXPECT_GT(std::min(c.sim_T3_4, c.sim_T4_5), data_mean);
      else EXPECT_LT(0.5 * (c.sim_T3_4 + c.sim_T4_5), 0.8 * data_mean);  // the 2D limit
      mean[s].y = c.y, mean[s].ref_T3_4 = c.ref_T3_4, mean[s].ref_T4_5 = c.ref_T4_5;
      mean[s].sim_T3_4 += c.sim_T3_4 / kRuns, mean[s].sim_T4_5 += c.sim_T4_5 / kRuns;
    }
  }
  for (const WallLoadComparison& c : mean) {
    SCOPED_TRACE(c.y);
    EXPECT_NEAR(c.sim_T3_4, c.ref_T3_4, 0.1);  // measured at most 0.087 over it
    EXPECT_NEAR(c.sim_T4_5, c.ref_T4_5, 0.1);
  }
}

// The impact-load measures against the converged 2D solution: its own series scores zero error and
// its stated means (the file header: 1.03, 0.96, 0.84, 0.33 over T in [3, 5]); a spike inside the
// peak window is the first peak, a dip after the rise is the lowest sample, a shift shows in the RMS.
TEST(Observables, ImpactLoadMeasuresReadTheReferenceItselfAsExact) {
  const double stated_means[] = {1.03, 0.96, 0.84, 0.33};
  for (std::size_t k = 0; k < 4; ++k) {
    SCOPED_TRACE(k);
    const auto ref = decourcy_series(k);
    std::vector<FrontPoint> same;  // the series sampled at its own times (the first point of a vertical step)
    for (const FrontPoint& p : ref)
      if (same.empty() || p.t_star > same.back().t_star) same.push_back(p);
    const ImpactLoadFit f = compare_impact_load(k, same);
    EXPECT_NEAR(f.mean_sim, f.mean_ref, 0.01);
    EXPECT_NEAR(f.mean_ref, stated_means[k], 0.01);
    EXPECT_NEAR(f.peak_sim, f.peak_ref, 0.01);
    EXPECT_NEAR(f.rise_T_sim, f.rise_T_ref, 0.01);
    EXPECT_NEAR(f.rms, 0.0, 1e-12);
  }
  // A step to 1 at T = 2.5 with a spike of 4 at 2.6 and a dip to -2 at 3.5, sampled every 0.005.
  std::vector<FrontPoint> sim;
  for (int i = 0; i <= 1100; ++i) {
    const double t = 0.005 * i;
    sim.push_back({t, i == 520 ? 4.0 : i == 700 ? -2.0 : t >= 2.5 ? 1.0 : 0.0});
  }
  const ImpactLoadFit f = compare_impact_load(0, sim);
  EXPECT_NEAR(f.rise_T_sim, 2.5, 1e-9);
  EXPECT_DOUBLE_EQ(f.peak_sim, 4.0);
  EXPECT_NEAR(f.peak_T_sim, 2.6, 1e-9);
  EXPECT_DOUBLE_EQ(f.lowest_sim, -2.0);
  EXPECT_NEAR(f.mean_sim, 1.0 - 0.015 / 2.0, 1e-6);  // the dip's triangle, 3 high and 0.01 wide, over 2 in T
  EXPECT_GT(f.rms, 0.1);
  sim.resize(900);  // ends at T = 4.5, before the mean's window does
  EXPECT_TRUE(std::isnan(compare_impact_load(0, sim).mean_sim));
  EXPECT_TRUE(std::isnan(compare_impact_load(0, sim).rms));
}

// The sustained rise ignores a first-contact spike and the rarefaction after it; the raw impact
// does not. A synthetic series: a two-sample spike at T = 2.56, then a load from T = 3.0 on.
TEST(Observables, BuchnerSustainedRiseIgnoresASpike) {
  std::vector<FrontPoint> sim;
  for (int k = 0; k <= 500; ++k) {
    const double t = 0.01 * k;
    double p = t >= 3.0 ? 0.55 : 0.0;
    if (k == 256 || k == 257) p = 0.45;
    if (k == 259) p = -0.3;
    sim.push_back({t, p});
  }
  const PressureFit f = compare_pressure(buchner_sensor_p1(), sim);
  EXPECT_NEAR(f.impact_sim, 2.56, 1e-9);
  EXPECT_NEAR(f.rise_sim, 2.97, 0.02);  // the mean over [T, T + 0.04] passes 0.3 once 0.55 covers most of it
  EXPECT_NEAR(f.rise_exp, f.impact_exp, 0.02);  // the data rise without a spike: both measures agree
  EXPECT_NEAR(f.rise_exp, 2.62, 0.02);
}

// Martin & Moyce's table: the point (4.02, 5.00) is the only one off a steady front. Each
// point's distance from the chord of its two neighbours, read off the table itself: 0.216 there,
// at most 0.075 anywhere else but at its own neighbours (whose chords run through it).
TEST(Observables, MartinMoyceTableHasOneOffTrendPoint) {
  const auto data = martin_moyce_front();
  int off_trend = -1;
  for (std::size_t k = 0; k < data.size(); ++k)
    if (data[k].t_star == kMartinMoyceOffTrendPoint.t_star && data[k].z_star == kMartinMoyceOffTrendPoint.z_star) off_trend = static_cast<int>(k);
  ASSERT_GT(off_trend, 0);
  for (std::size_t k = 1; k + 1 < data.size(); ++k) {
    const FrontPoint a = data[k - 1], p = data[k], b = data[k + 1];
    const double chord = a.z_star + (p.t_star - a.t_star) / (b.t_star - a.t_star) * (b.z_star - a.z_star);
    const int away = std::abs(static_cast<int>(k) - off_trend);
    if (away == 0) {
      EXPECT_NEAR(chord - p.z_star, 0.216, 0.001);
    } else if (away > 1) {
      EXPECT_LE(std::abs(chord - p.z_star), 0.075) << "T " << p.t_star;
    }
  }
}

// A front that runs through every table point but the off-trend one, which it passes on the chord
// of its neighbours: at the experiment's clock, no error without that point, and there the chord's
// distance from it, 4.11 + (4.02 - 3.33) / (4.44 - 3.33) (5.89 - 4.11) - 5.00 = 0.2165.
TEST(Observables, MartinMoyceFitReportsTheOffTrendPointApart) {
  std::vector<FrontPoint> table;
  for (const FrontPoint& p : martin_moyce_front())
    if (p.t_star != kMartinMoyceOffTrendPoint.t_star) table.push_back(p);
  std::vector<FrontPoint> sim{{0.0, 1.0}};
  for (int k = 1; k <= 600; ++k) {  // T up to 6.0: the table's first 19 points
    const double t = 0.01 * k;
    auto hi = std::lower_bound(table.begin(), table.end(), t, [](const FrontPoint& p, double v) { return p.t_star < v; });
    const FrontPoint lo = hi == table.begin() ? FrontPoint{0.0, 1.0} : *std::prev(hi);
    sim.push_back({t, lo.z_star + (t - lo.t_star) / (hi->t_star - lo.t_star) * (hi->z_star - lo.z_star)});
  }
  // At the experiment's own clock (no shift searched) the figures are the closed form's.
  const double chord = 4.11 + (4.02 - 3.33) / (4.44 - 3.33) * (5.89 - 4.11) - 5.00;
  const ClockFit own = fit_clock_shift(sim, 0.0);
  EXPECT_EQ(own.points, 19);
  EXPECT_DOUBLE_EQ(own.shift, 0.0);
  EXPECT_LT(own.rms_dz_without_off_trend, 1e-9);
  EXPECT_NEAR(own.dz_off_trend, chord, 1e-9);
  EXPECT_NEAR(own.rms_dz, chord / std::sqrt(19.0), 1e-9);  // the one point alone: 0.0497, over the 0.04 goal
  // The best shift may trade the off point against the rest (measured: dT 0.010, RMS 0.048, 0.013
  // without the point), never for a worse RMS than at its own clock.
  const ClockFit fit = fit_clock_shift(sim);
  EXPECT_EQ(fit.points, 19);
  EXPECT_LE(fit.rms_dz, own.rms_dz);
  EXPECT_LE(fit.shift, 0.02);
}

// P2's measures against its own data fed back as a run: no error, the data's own impact, peak and
// mean; a run that ended inside the mean's window has no mean rather than a clamped one.
TEST(Observables, BuchnerP2ReadsItsOwnDataWithoutError) {
  const BuchnerSensor& p2 = buchner_sensor_p2();
  const std::vector<FrontPoint> data(p2.data.begin(), p2.data.end());
  const PressureFit f = compare_pressure(p2, data);
  EXPECT_EQ(f.points, 47);
  EXPECT_LT(f.rms_dp, 1e-12);  // round-off of the interpolation at its own points
  EXPECT_DOUBLE_EQ(f.impact_sim, f.impact_exp);
  EXPECT_NEAR(f.impact_exp, 4.86676, 1e-9);  // the first point above 0.1
  EXPECT_NEAR(f.peak_exp, 0.235722, 1e-9);
  EXPECT_NEAR(f.peak_T_exp, 5.59126, 1e-9);
  EXPECT_DOUBLE_EQ(f.mean_sim, f.mean_exp);
  EXPECT_GT(f.mean_exp, 0.1);
  EXPECT_LT(f.mean_exp, 0.15);
  const std::vector<FrontPoint> cut(data.begin(), data.begin() + 30);  // ends at T = 5.88, inside [4.5, 6.5]
  EXPECT_TRUE(std::isnan(compare_pressure(p2, cut).mean_sim));
  EXPECT_NEAR(compare_pressure(p2, cut).peak_sim, 0.235722, 1e-9);
}

// The wall sensors as a client reads them: a face of finite diameter on mDBC walls, the raw and
// the low-passed series of the same shape, and each sensor's impact, peak and noise.
TEST(Observables, WallSensorsServeRawFilteredAndFigures) {
  Simulation sim(test::preset_case("buchner", {{"schemes.boundary", "\"mdbc-slip\""}, {"time.end", "0.8"},
                                               {"outputs.wall_pressure", R"({"wall": "right", "y": [0.05, 0.16], "every": 0.002, "diameter": 0.03, "cutoff_hz": 50})"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const nlohmann::json w = api::wall_pressure_json(*r.wall_pressure);
  EXPECT_DOUBLE_EQ(w["x"].get<double>(), 3.22);  // on the face
  EXPECT_DOUBLE_EQ(w["diameter"].get<double>(), 0.03);
  ASSERT_EQ(w["filtered"].size(), w["pressure"].size());
  ASSERT_EQ(w["sensors"].size(), 2u);
  EXPECT_EQ(w["filter"]["cutoff_hz"].get<double>(), 50.0);
  const auto& low = w["sensors"][0];
  ASSERT_TRUE(low["impact_t"].is_number());
  EXPECT_GT(low["impact_t"].get<double>(), 0.5);  // the front reaches the wall near t = 0.6 s
  EXPECT_LT(low["impact_t"].get<double>(), 0.7);
  EXPECT_GT(low["peak"].get<double>(), 0.1 * w["rho_g_H"].get<double>());
  EXPECT_GT(low["noise_rms"].get<double>(), 0.0);
  // The filter keeps the slow load and removes the spikes: its peak is not above the raw one.
  double raw_peak = 0, low_peak = 0;
  for (std::size_t s = 0; s < w["pressure"].size(); ++s) {
    if (w["pressure"][s][0].is_number()) raw_peak = std::max(raw_peak, w["pressure"][s][0].get<double>());
    if (w["filtered"][s][0].is_number()) low_peak = std::max(low_peak, w["filtered"][s][0].get<double>());
  }
  EXPECT_DOUBLE_EQ(raw_peak, low["peak"].get<double>());
  EXPECT_LE(low_peak, raw_peak);
  EXPECT_GT(low_peak, 0.0);
}

}  // namespace
}  // namespace dambreak
