// The closed forms against independent facts: the published Stoker middle state for h1/h0 = 0.5,
// the Rankine-Hugoniot conditions at the bore, and conservation of water volume.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/reference/shallow_water.hpp"

namespace dambreak {
namespace {

const double g = 9.81;

TEST(Stoker, MiddleStateForHalfDepthTailwater) {
  const DamBreakSolution s(1.0, 0.5, 0.0, g);
  EXPECT_NEAR(s.middle_depth(), 0.7269, 1e-4);            // hm / h0 (../shared/reference/README.md)
  EXPECT_NEAR(s.bore_speed() / std::sqrt(g), 0.9444, 1e-4);  // S / c0
}

TEST(Stoker, BoreSatisfiesRankineHugoniot) {
  const double h0 = 0.5, h1 = 0.1;
  const DamBreakSolution s(h0, h1, 0.0, g);
  const double hm = s.middle_depth(), S = s.bore_speed(), um = 2 * (std::sqrt(g * h0) - std::sqrt(g * hm));
  // mass: S (hm - h1) = hm um; momentum: S (hm um) = hm um^2 + g (hm^2 - h1^2) / 2
  EXPECT_NEAR(S * (hm - h1), hm * um, 1e-9);
  EXPECT_NEAR(S * hm * um, hm * um * um + 0.5 * g * (hm * hm - h1 * h1), 1e-9);
}

double volume(const DamBreakSolution& s, double t, double x0, double x1) {
  double v = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) v += s.depth(x0 + (i + 0.5) * (x1 - x0) / n, t) * (x1 - x0) / n;
  return v;
}

TEST(Ritter, ConservesWaterVolume) {
  const double h0 = 0.5, x_dam = 2.0, t = 0.4;
  const DamBreakSolution s(h0, 0.0, x_dam, g);
  EXPECT_NEAR(volume(s, t, 0, 10), h0 * x_dam, 1e-5);
  EXPECT_DOUBLE_EQ(s.front(t), x_dam + 2 * std::sqrt(g * h0) * t);
  EXPECT_NEAR(s.depth(x_dam, t), 4.0 / 9.0 * h0, 1e-12);  // the depth at the dam is 4/9 h0
}

TEST(Stoker, ConservesWaterVolume) {
  const double h0 = 0.5, h1 = 0.25, x_dam = 2.0, t = 0.3;
  const DamBreakSolution s(h0, h1, x_dam, g);
  EXPECT_NEAR(volume(s, t, 0, 6), h0 * x_dam + h1 * 4.0, 1e-5);
}

// Flat, Mangeney's solution is Ritter's; on an incline it is Ritter's (with g cos theta) moved
// downhill by g sin(theta) t^2 / 2, and the layer's volume is kept.
TEST(InclinedDamBreak, IsRitterCarriedDownThePlane) {
  const double g = 9.81, h0 = 0.2, theta = std::atan(0.1);
  const InclinedDamBreak flat(h0, 0.0, 1.5, g);
  const DamBreakSolution ritter(h0, 0.0, 1.5, g);
  const InclinedDamBreak slope(h0, theta, 1.5, g);
  const DamBreakSolution ritter_cos(h0, 0.0, 1.5, g * std::cos(theta));
  for (double t : {0.1, 0.3, 0.5})
    for (double s = 0.5; s < 4.0; s += 0.05) {
      EXPECT_NEAR(flat.depth_normal(s, t), ritter.depth(s, t), 1e-12);
      EXPECT_NEAR(slope.depth_normal(s + 0.5 * g * std::sin(theta) * t * t, t), ritter_cos.depth(s, t), 1e-12);
    }
  EXPECT_NEAR(slope.front(0.4) - flat.front(0.4), 0.5 * g * std::sin(theta) * 0.16 - 2 * 0.4 * (std::sqrt(g * h0) - std::sqrt(g * std::cos(theta) * h0)), 1e-12);
  double volume = 0;
  for (double s = 0.0; s < 6.0; s += 1e-4) volume += 1e-4 * slope.depth_normal(s + 0.5e-4, 0.5);
  // The solution's layer runs on upstream without end, moved downhill with the rest: from s = 0
  // it holds the layer to the dam and the stretch it has moved.
  EXPECT_NEAR(volume, h0 * (1.5 + 0.5 * g * std::sin(theta) * 0.25), 1e-4);
}

}  // namespace
}  // namespace dambreak
