// A dam break down an incline against its closed form (Mangeney, Heinrich & Roche 2000): a layer
// 0.2 m deep on a 1-in-10 slope, released at rest, against the same layer on a flat floor and
// Ritter's solution. The SPH depth on the slope must match the carried-down solution as well as
// the flat run matches Ritter, and its front must run ahead of the flat one's by what the
// solution says.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/reference/shallow_water.hpp"
#include "engine/sim/simulation.hpp"

namespace dambreak {
namespace {

constexpr double kSlope = 0.1, kDepth = 0.2, kDam = 1.5, kG = 9.81;
const std::vector<double> kTimes{0.3, 0.4};

CaseConfig layer(bool sloped, BoundaryKind walls = BoundaryKind::Dynamic) {
  CaseConfig c;
  c.schemes.boundary = walls;
  c.name = sloped ? "incline" : "flat";
  const double rise = kSlope * 4.0;
  if (sloped) {
    c.tank = {4.0, 1.0, {{0, rise}, {4.0, 0}}};
    WaterBlock w;  // a layer kDepth deep (vertically) along the bed, from the back wall to the dam
    w.outline = {{0, rise}, {kDam, rise - kSlope * kDam}, {kDam, rise - kSlope * kDam + kDepth}, {0, rise + kDepth}};
    w.x_min = 0, w.x_max = kDam, w.depth = rise + kDepth;
    c.water = {w};
  } else {
    c.tank = {4.0, 1.0};
    c.water = {{0.0, kDam, kDepth}};
  }
  c.resolution.dx = 0.01;
  c.schemes.diffusion = DiffusionKind::Fourtakas;
  c.schemes.shepard_every = 0;
  c.time.end = 0.4;
  GaugeOutput gauges;
  for (double x = 0.9; x < 3.95; x += 0.02) gauges.x.push_back(x);
  gauges.when = Schedule{0, kTimes};
  c.outputs.gauges = gauges;
  return c;
}

// Where the water stands half the layer's depth, downstream: in Ritter's fan, where SPH follows
// the closed form (its thin tip lags any closed form's).
constexpr double kHalf = 0.5 * kDepth;

struct Score {
  double l1 = 0, half = 0;  // mean |h - h_exact| / h0 over the gauges; x of the last fall through kHalf [m]
};

Score score(const RunResult& r, std::size_t k, bool sloped) {
  const double theta = std::atan(kSlope), cos_t = std::cos(theta);
  const InclinedDamBreak incline(kDepth * cos_t, theta, kDam / cos_t, kG);  // s along the bed from x = 0
  const DamBreakSolution flat(kDepth, 0.0, kDam, kG);
  const double t = r.gauges->t[k];
  Score s;
  for (std::size_t i = 0; i < r.gauges->x.size(); ++i) {
    const double x = r.gauges->x[i], h = r.gauges->depth[k][i];
    // The gauge reads the depth above the bed vertically: h_normal / cos(theta).
    const double exact = sloped ? incline.depth_normal(x / cos_t, t) / cos_t : flat.depth(x, t);
    s.l1 += std::abs(h - exact);
    if (i > 0 && r.gauges->depth[k][i - 1] >= kHalf && h < kHalf) {
      const double x0 = r.gauges->x[i - 1], h0 = r.gauges->depth[k][i - 1];
      s.half = x0 + (x - x0) * (h0 - kHalf) / (h0 - h);
    }
  }
  s.l1 /= static_cast<double>(r.gauges->x.size()) * kDepth;
  return s;
}

// Measured at dx 0.01 m (L1 incline / flat; half-depth point ahead, closed forms 0.044 and 0.078 m
// at 0.3 and 0.4 s): repulsive walls 0.030 / 0.029 and 0.035 / 0.035, ahead 0.051 and 0.073 m;
// dynamic walls 0.022 / 0.022 and 0.023 / 0.023, ahead 0.045 and 0.050 m. The closed form slides
// without friction; dynamic walls drag the sliding layer through the viscous term with them, so
// the slide is checked on the slip walls, the depths on both.
void check_incline(BoundaryKind walls, bool check_slide) {
  Simulation incline_run(layer(true, walls)), flat_run(layer(false, walls));
  const RunResult incline = incline_run.run(), flat = flat_run.run();
  ASSERT_EQ(incline.status, RunStatus::Completed) << incline.message;
  ASSERT_EQ(flat.status, RunStatus::Completed) << flat.message;
  const double theta = std::atan(kSlope), cos_t = std::cos(theta);
  const InclinedDamBreak exact(kDepth * cos_t, theta, kDam / cos_t, kG);
  const DamBreakSolution ritter(kDepth, 0.0, kDam, kG);
  for (std::size_t k = 0; k < kTimes.size(); ++k) {
    const Score a = score(incline, k, true), b = score(flat, k, false);
    // The closed forms' half-depth points: xi = 2 c0 - 3 sqrt(g' h) in each, the incline's carried
    // down by m t^2 / 2 (in s, along the bed; x = s cos theta), its depth normal to the bed.
    const double t = kTimes[k], g_cos = kG * cos_t;
    const double s_half = kDam / cos_t + 0.5 * kG * std::sin(theta) * t * t +
                          (2 * std::sqrt(g_cos * kDepth * cos_t) - 3 * std::sqrt(g_cos * kHalf * cos_t)) * t;
    const double x_half_flat = kDam + (2 * std::sqrt(kG * kDepth) - 3 * std::sqrt(kG * kHalf)) * t;
    const double ahead = a.half - b.half, ahead_exact = s_half * cos_t - x_half_flat;
    std::printf("t = %.1f s: L1 incline %.4f, flat %.4f; half depth ahead by %.4f m (closed forms: %.4f m)\n", t, a.l1, b.l1, ahead,
                ahead_exact);
    EXPECT_LT(a.l1, b.l1 + 0.005);
    if (check_slide) EXPECT_NEAR(ahead, ahead_exact, 0.2 * ahead_exact);
  }
}

TEST(SlopeDamBreak, RepulsiveWallsFollowTheClosedFormCarriedDownTheIncline) { check_incline(BoundaryKind::Repulsive, true); }
TEST(SlopeDamBreak, DynamicWallsMatchItsDepthsAsWellAsRittersOnTheFlat) { check_incline(BoundaryKind::Dynamic, false); }

}  // namespace
}  // namespace dambreak
