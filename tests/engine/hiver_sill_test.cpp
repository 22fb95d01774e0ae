// The CADAM sill's embedded gauge records and the comparison the `hiver-sill` validation makes
// with them (engine/reference/hiver_sill.cpp): the records match the files they were taken from
// (../shared/reference/hiver2000_triangular_sill_G*.csv: row counts, first and last rows, the
// first of the deepest points, read off the files), and the RMS and arrival rules give what they say on series
// built from the data itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/reference/hiver_sill.hpp"
#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

namespace dambreak {
namespace {

struct FileFacts {
  std::string name;
  double x;
  std::size_t rows;
  FrontPoint first, last, deepest;
  double arrival;  // the first time the data stand 0.02 m above their first depth
};

const FileFacts kFiles[] = {
    {"G4", 19.5, 88, {1.38, 0.01}, {39.29, 0.37}, {14.85, 0.49}, 1.34},
    {"G10", 25.5, 82, {3.38, 0.01}, {39.38, 0.30}, {11.94, 0.58}, 3.42},
    {"G13", 28.5, 59, {4.51, 0.01}, {38.93, 0.01}, {12.70, 0.15}, 4.59},
    {"G20", 35.5, 86, {0.32, 0.15}, {39.64, 0.43}, {10.87, 0.53}, 7.43},
};

TEST(HiverSill, EmbeddedRecordsAreTheFilesOnes) {
  const auto gauges = hiver_sill_gauges();
  ASSERT_EQ(gauges.size(), std::size(kFiles));
  for (std::size_t g = 0; g < gauges.size(); ++g) {
    const FileFacts& f = kFiles[g];
    SCOPED_TRACE(f.name);
    EXPECT_EQ(gauges[g].name, f.name);
    EXPECT_EQ(gauges[g].x, f.x);
    ASSERT_EQ(gauges[g].data.size(), f.rows);
    EXPECT_EQ(gauges[g].data.front().t_star, f.first.t_star);
    EXPECT_EQ(gauges[g].data.front().z_star, f.first.z_star);
    EXPECT_EQ(gauges[g].data.back().t_star, f.last.t_star);
    EXPECT_EQ(gauges[g].data.back().z_star, f.last.z_star);
    const auto deepest = std::max_element(gauges[g].data.begin(), gauges[g].data.end(),
                                          [](const FrontPoint& a, const FrontPoint& b) { return a.z_star < b.z_star; });
    EXPECT_EQ(deepest->t_star, f.deepest.t_star);
    EXPECT_EQ(deepest->z_star, f.deepest.z_star);
  }
}

// The data as a time series (sorted: a digitised steep rise may step back in t), shifted by dt and
// raised by dz.
std::vector<FrontPoint> series_from_data(const DepthGauge& g, double dt, double dz) {
  std::vector<FrontPoint> s(g.data.begin(), g.data.end());
  std::stable_sort(s.begin(), s.end(), [](const FrontPoint& a, const FrontPoint& b) { return a.t_star < b.t_star; });
  for (FrontPoint& p : s) p.t_star += dt, p.z_star += dz;
  s.insert(s.begin(), FrontPoint{0.0, s.front().z_star});  // still water from t = 0 until the data begin
  return s;
}

TEST(HiverSill, RmsAndArrivalOfSeriesBuiltFromTheData) {
  const auto gauges = hiver_sill_gauges();
  for (std::size_t g = 0; g < gauges.size(); ++g) {
    const DepthGauge& gauge = gauges[g];
    SCOPED_TRACE(gauge.name);
    const double start = kFiles[g].first.z_star;  // the gauge's depth before the front (0.01 m dry, 0.15 m pool)
    const GaugeFit same = compare_gauge(gauge, series_from_data(gauge, 0, 0), start, 40.0);
    EXPECT_EQ(same.points, static_cast<int>(kFiles[g].rows));
    // Zero but where the digitised curve steps back in time (a steep rise read twice): measured
    // 0 to 0.008 m, and the interpolated rise 0 to 0.064 s before the first point that stands so high.
    EXPECT_LT(same.rms_depth, 0.01);
    EXPECT_EQ(same.arrival_exp, kFiles[g].arrival);
    EXPECT_NEAR(same.arrival_sim, same.arrival_exp, 0.07);
    // Raised by 5 cm everywhere: the RMS is the raise, but for the step-back points (0.0488-0.0500 m);
    // the front "arrives" as soon as the series starts 2 cm over the start (at t = 0).
    const GaugeFit raised = compare_gauge(gauge, series_from_data(gauge, 0, 0.05), start, 40.0);
    EXPECT_NEAR(raised.rms_depth, 0.05, 0.002);
    EXPECT_EQ(raised.arrival_sim, 0.0);
    // Late by half a second: the arrival error is the delay.
    const GaugeFit late = compare_gauge(gauge, series_from_data(gauge, 0.5, 0), start, 40.0);
    EXPECT_NEAR(late.arrival_sim - late.arrival_exp, 0.5 + (same.arrival_sim - same.arrival_exp), 1e-9);
    // A run that stops at 20 s is scored on the points it covers.
    const GaugeFit half = compare_gauge(gauge, series_from_data(gauge, 0, 0), start, 20.0);
    const auto covered = std::count_if(gauge.data.begin(), gauge.data.end(), [](const FrontPoint& p) { return p.t_star <= 20.0; });
    EXPECT_EQ(half.points, static_cast<int>(covered));
  }
}

// The preset's validation, end to end, on a coarse and short run (dx 0.08 m, 4 s): a fit a gauge,
// scored on the data points the run covers, the front reaching G4 no sooner than Ritter's and
// within a spell of the data (at this spacing 1.41 s, measured; 1.02 s at the preset's 0.02 m), and
// G20's pool not yet disturbed.
TEST(HiverSill, PresetValidationScoresEachGauge) {
  Simulation sim(test::preset_case("triangular-sill", {{"resolution.dx", "0.08"}, {"time.end", "4.0"}}));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_TRUE(r.validation);
  const auto gauges = hiver_sill_gauges();
  ASSERT_EQ(r.validation->gauge_fits.size(), gauges.size());
  ASSERT_EQ(r.validation->gauge_series.size(), gauges.size());
  for (std::size_t g = 0; g < gauges.size(); ++g) {
    SCOPED_TRACE(gauges[g].name);
    const GaugeFit& fit = r.validation->gauge_fits[g];
    const auto covered = std::count_if(gauges[g].data.begin(), gauges[g].data.end(), [](const FrontPoint& p) { return p.t_star <= 4.0; });
    EXPECT_EQ(fit.points, static_cast<int>(covered));
    EXPECT_EQ(fit.arrival_exp, kFiles[g].arrival);
  }
  const GaugeFit& g4 = r.validation->gauge_fits[0];
  EXPECT_GT(g4.arrival_sim, 0.74);  // not before Ritter's front (2 sqrt(g h0) over the 4 m to G4)
  EXPECT_LT(std::abs(g4.arrival_sim - g4.arrival_exp), 0.5);
  EXPECT_LT(g4.rms_depth, 0.1);
  EXPECT_TRUE(std::isnan(r.validation->gauge_fits[3].arrival_sim));  // G20: the front is still upstream of the sill
}

}  // namespace
}  // namespace dambreak
