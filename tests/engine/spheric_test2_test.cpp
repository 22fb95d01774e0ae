// SPHERIC test 2's embedded water heights and pressures and the `spheric-test2` validation: the records match
// the file they were taken from (../shared/reference/spheric_test2_kleefsman2005.csv: every 10th
// record to 6 s; counts, first and last records and the highest, read off the file), the
// comparison scores the data against themselves as exact, and the preset runs end to end in 3D.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/reference/spheric_test2.hpp"
#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

namespace dambreak {
namespace {

struct FileFacts {
  std::string name;
  double x;
  double first, last;   // depth at the first and last records kept (t = 2.193e-05 and 5.9900554 s)
  FrontPoint highest;   // the first of the highest records
  double arrival;       // the first record 0.02 m above the first (NaN: none)
};

const FileFacts kFiles[] = {
    {"H1", 2.724, 0.0004, 0.3076, {1.6200392239, 0.3998}, 0.9200362139},
    {"H2", 2.228, 0.0005333333, 0.2138666667, {1.780019256, 0.3398}, 0.370020939},
    {"H3", 1.732, 0.0002666667, 0.1844666667, {2.2700291089, 0.3012}, 0.2200332039},
    {"H4", 0.582, 0.5466666667, 0.1854, {0.010014227, 0.5506666667}, NAN},
};

TEST(SphericTest2, EmbeddedRecordsAreTheFilesOnes) {
  const auto gauges = spheric_test2_gauges();
  ASSERT_EQ(gauges.size(), std::size(kFiles));
  for (std::size_t g = 0; g < gauges.size(); ++g) {
    const FileFacts& f = kFiles[g];
    SCOPED_TRACE(f.name);
    const DepthGauge& gauge = gauges[g];
    EXPECT_EQ(gauge.name, f.name);
    EXPECT_EQ(gauge.x, f.x);
    EXPECT_EQ(gauge.z, 0.5);  // mid-width
    ASSERT_EQ(gauge.data.size(), 600u);
    EXPECT_NEAR(gauge.data.front().t_star, 2.193e-05, 1e-12);
    EXPECT_NEAR(gauge.data.back().t_star, 5.9900554, 1e-6);
    EXPECT_NEAR(gauge.data.front().z_star, f.first, 1e-7);
    EXPECT_NEAR(gauge.data.back().z_star, f.last, 1e-7);
    const auto highest = std::max_element(gauge.data.begin(), gauge.data.end(), [](const FrontPoint& a, const FrontPoint& b) { return a.z_star < b.z_star; });
    EXPECT_NEAR(highest->t_star, f.highest.t_star, 1e-6);
    EXPECT_NEAR(highest->z_star, f.highest.z_star, 1e-7);
    // The data against themselves: exact, and arriving when they arrive.
    const std::vector<FrontPoint> same(gauge.data.begin(), gauge.data.end());
    const GaugeFit fit = compare_gauge(gauge, same, same.front().z_star, kSphericTest2Until);
    EXPECT_EQ(fit.points, 600);
    EXPECT_LT(fit.rms_depth, 1e-15);  // (interpolation at the records themselves rounds)
    if (std::isnan(f.arrival)) {
      EXPECT_TRUE(std::isnan(fit.arrival_exp));
    } else {
      EXPECT_NEAR(fit.arrival_exp, f.arrival, 1e-6);
      EXPECT_NEAR(fit.arrival_sim, f.arrival, 0.011);  // interpolated between records 0.01 s apart
    }
  }
}

// The pressure records: 4000 a sensor to 4 s, and the first load of each by load_figures, against
// the same rule applied to the file independently (numpy over every record of the CSV): P1 rises
// at 0.394 s and peaks at 11,239 Pa at 0.415 s; the top sensors first take 1 kPa at 1.44-1.49 s
// and rise on past the first peak's 0.1 s (P6's lies on the window's last record, 1.586 s).
TEST(SphericTest2, PressureRecordsAndTheirFirstLoads) {
  const auto t = spheric_test2_pressure_times();
  const auto sensors = spheric_test2_pressure_sensors();
  ASSERT_EQ(t.size(), 4000u);
  ASSERT_EQ(sensors.size(), 8u);
  struct Load { double rise, peak, peak_t, mean; };
  const Load file[] = {{0.394, 11239, 0.415, 3449}, {0.411, 8127, 0.426, 2895}, {0.424, 6564, 0.459, 2791}, {0.433, 7203, 0.455, 2421},
                       {1.480, 1593, 1.523, 1119}, {1.486, 1701, 1.586, 1129}, {1.437, 1854, 1.520, 1206}, {1.481, 1689, 1.523, 1087}};
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    SCOPED_TRACE(sensors[k].name);
    ASSERT_EQ(sensors[k].p.size(), t.size());
    const LoadFigures f = load_figures(t, sensors[k].p);
    EXPECT_NEAR(f.rise_t, file[k].rise, 6e-4);
    EXPECT_NEAR(f.peak, file[k].peak, 1.0);
    EXPECT_NEAR(f.peak_t, file[k].peak_t, 6e-4);
    EXPECT_NEAR(f.mean, file[k].mean, 1.0);
  }
  EXPECT_EQ(sensors[0].at, (Point3{2.3955, 0.021, 0.529}));  // P1 on the front face, in this engine's axes
  EXPECT_EQ(sensors[4].at, (Point3{2.4165, 0.161, 0.471}));  // P5 on the top
  // A series that never reaches the level has no load; one that ends inside the mean's span no mean.
  const std::vector<double> tt = {0, 0.5, 1.0}, low = {0, 900, 10}, short_load = {0, 2000, 3000};
  EXPECT_TRUE(std::isnan(load_figures(tt, low).rise_t));
  const LoadFigures cut = load_figures(tt, short_load);
  EXPECT_EQ(cut.rise_t, 0.5);
  EXPECT_EQ(cut.peak, 2000);  // 1.0 s lies past the 0.1 s of the first peak
  EXPECT_TRUE(std::isnan(cut.mean));
}

// The preset at a coarse spacing for its first second: every gauge scored on the records the run
// covers, the reservoir's H4 falling from 0.55 m and the front reaching H3 and H2 but not yet H1.
// Measured at this dx (0.08 m, 7 particles deep; the preset's Riemann term), on the kernel water
// level: RMS 0.018 / 0.129 / 0.077 / 0.028 m (the column depth: 0.018 / 0.139 / 0.076 / 0.032), H2
// and H3 0.10 and 0.08 s late; the bounds say the comparison is wired, the preset's figures are in
// docs/three-d.md.
TEST(SphericTest2, PresetComparesItsGaugesInThreeDimensions) {
  Simulation sim(test::preset_case("spheric-test2", {{"resolution.dx", "0.08"}, {"time.end", "1.0"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_TRUE(r.validation);
  const auto& v = *r.validation;
  ASSERT_EQ(v.gauge_fits.size(), 4u);
  for (const GaugeFit& f : v.gauge_fits) {
    EXPECT_EQ(f.points, 100);  // the records up to t = 1 s
    EXPECT_GT(f.rms_depth, 0.0);
    EXPECT_LT(f.rms_depth, 0.15);
  }
  // H4 at rest: 7 particles of 0.08 m, the column's top plus dx/2 at 0.56 m; the kernel coverage
  // falls through 0.5 within 0.1 mm of it.
  EXPECT_NEAR(v.column_series[3].front().z_star, 0.56, 1e-9);
  EXPECT_NEAR(v.gauge_series[3].front().z_star, 0.56, 0.001);
  ASSERT_EQ(v.column_fits.size(), 4u);
  EXPECT_EQ(v.column_fits[0].points, 100);
  EXPECT_LT(v.gauge_series[3].back().z_star, 0.4);
  EXPECT_NEAR(v.gauge_fits[2].arrival_sim, v.gauge_fits[2].arrival_exp, 0.15);  // H3
  EXPECT_NEAR(v.gauge_fits[1].arrival_sim, v.gauge_fits[1].arrival_exp, 0.15);  // H2
  EXPECT_TRUE(std::isnan(v.gauge_fits[0].arrival_sim));                          // H1: the front arrives there at 0.92 s, past the box
  EXPECT_EQ(r.stats.particles_lost, 0u);
  // The pressures every 1 ms, read 2h upstream of the front face and above the top: the flow
  // loads P1 (measured at this dx: 0.16 s after the records, as the front is late at H2); the top
  // stays dry before 1 s.
  ASSERT_EQ(v.load_fits.size(), 8u);
  ASSERT_EQ(v.load_series[0].size(), 1001u);
  EXPECT_NEAR(v.load_read_at[0].x, 2.3955 - 2 * 1.4 * 0.08, 1e-12);
  EXPECT_NEAR(v.load_read_at[4].y, 0.161 + 2 * 1.4 * 0.08, 1e-12);
  EXPECT_NEAR(v.load_fits[0].sim.rise_t, v.load_fits[0].exp.rise_t, 0.2);
  EXPECT_GT(v.load_fits[0].sim.peak, 2000);
  EXPECT_TRUE(std::isnan(v.load_fits[4].sim.rise_t));
}

// 2D cases and other tanks are refused the comparison before they run.
TEST(SphericTest2, ComparisonNeedsTheExperimentsTank) {
  CaseConfig c = test::preset_case("spheric-test2");
  c.obstacles[0].x_min = 2.0;
  try {
    validate_case(c);
    FAIL() << "accepted a moved box";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.field, "/validation/reference");
  }
  CaseConfig flat = test::preset_case("ritter");
  flat.validation->reference = ReferenceKind::SphericTest2;
  EXPECT_THROW(validate_case(flat), CaseError);
}

}  // namespace
}  // namespace dambreak
