// The relaxation of the water's lattice (engine/scene/fill_relaxation.hpp): a lattice among the
// same lattice held fixed does not move, a disturbed one goes back, the moves it is refused are not
// made, and water cut by a sloped wall is moved off it until the kernel sum is even.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/scene/fill_relaxation.hpp"

namespace dambreak {
namespace {

constexpr double kDx = 0.01, kH = 1.4 * kDx;

RelaxationSettings settings() {
  RelaxationSettings s;
  s.dx = kDx, s.h = kH;
  return s;
}

// The square lattice of cell centres over [i0, i1) x [j0, j1), split into the points inside the
// window [wi0, wi1) x [wj0, wj1) and those round it.
struct Split {
  std::vector<Point> inside, around;
};
Split lattice(int i0, int i1, int j0, int j1, int wi0, int wi1, int wj0, int wj1) {
  Split s;
  for (int i = i0; i < i1; ++i)
    for (int j = j0; j < j1; ++j) {
      const Point p{(i + 0.5) * kDx, (j + 0.5) * kDx};
      (i >= wi0 && i < wi1 && j >= wj0 && j < wj1 ? s.inside : s.around).push_back(p);
    }
  return s;
}
auto anywhere = [](std::size_t, Point, Point) { return true; };

TEST(FillRelaxation, ALatticeAmongItsOwnContinuationStaysToTheBit) {
  Split s = lattice(-4, 24, -4, 24, 0, 20, 0, 20);
  const std::vector<Point> before = s.inside;
  const RelaxationReport r = relax_fill(s.inside, s.around, settings(), anywhere);
  EXPECT_EQ(r.moved, 0u);
  EXPECT_LT(r.residual_before, 1e-12);
  for (std::size_t i = 0; i < before.size(); ++i) ASSERT_EQ(s.inside[i], before[i]) << i;
}

TEST(FillRelaxation, ADisturbedLatticeGoesBack) {
  Split s = lattice(-4, 24, -4, 24, 0, 20, 0, 20);
  const std::vector<Point> home = s.inside;
  // Every particle pushed up to 0.2 dx off its place, by a fixed pattern.
  for (std::size_t i = 0; i < s.inside.size(); ++i)
    s.inside[i] = s.inside[i] + Point{std::sin(1.7 * i), std::cos(2.3 * i)} * (0.2 * kDx);
  RelaxationSettings st = settings();
  st.iterations = 400;
  const RelaxationReport r = relax_fill(s.inside, s.around, st, anywhere);
  EXPECT_GT(r.residual_before, 0.1);
  EXPECT_LT(r.residual_after, 1e-3 * r.residual_before);
  double worst = 0;
  for (std::size_t i = 0; i < home.size(); ++i) worst = std::max(worst, norm(s.inside[i] - home[i]));
  EXPECT_LT(worst, 0.01 * kDx);
}

TEST(FillRelaxation, AMoveRefusedIsNotMade) {
  Split s = lattice(-4, 24, -4, 24, 0, 20, 0, 20);
  s.inside[0] = s.inside[0] + Point{0.3 * kDx, 0.3 * kDx};  // pushed towards its neighbours: it would move back
  const Point held = s.inside[0];
  const RelaxationReport r = relax_fill(s.inside, s.around, settings(), [&](std::size_t i, Point, Point) { return i != 0; });
  EXPECT_EQ(s.inside[0], held);
  EXPECT_GT(r.moved, 0u);  // its neighbours moved away from it
}

// Water over a floor rising 1 in 2, its walls three rows laid along the slope (as the shaped
// builder lays them), and the lattice cells whose centres lie above the slope: the cut leaves
// the first row of water at any distance from the face. Relaxed, no particle is nearer the face
// than the walls' own half spacing less a quarter, none crosses it, and the kernel sum is even.
TEST(FillRelaxation, WaterCutByASlopeIsMovedOffIt) {
  const double slope = 0.5;
  const Point along = Point{1, slope} * (1 / std::hypot(1, slope)), normal{-along.y, along.x};
  auto height = [&](Point p) { return dot(p, normal); };  // distance above the slope's line through the origin
  std::vector<Point> water, fixed;
  for (int i = -10; i < 40; ++i)
    for (int j = -30; j < 40; ++j) {
      const Point p{(i + 0.5) * kDx, (j + 0.5) * kDx};
      const bool core = i >= 0 && i < 30 && j < 30;
      if (height(p) > 0 && core) water.push_back(p);
      else if (height(p) > 0) fixed.push_back(p);  // the water's continuation round the window, held
    }
  for (int k = 0; k < 3; ++k)
    for (int n = -40; n < 60; ++n) fixed.push_back(along * (n * kDx) - normal * ((k + 0.5) * kDx));
  double nearest = 1;
  for (const Point& p : water) nearest = std::min(nearest, height(p));
  ASSERT_LT(nearest, 0.25 * kDx);  // the cut lattice leaves particles nearly on the face
  RelaxationSettings st = settings();
  const RelaxationReport r = relax_fill(water, fixed, st, [&](std::size_t, Point, Point to) { return height(to) > 0; });
  EXPECT_GT(r.moved, 0u);
  EXPECT_LT(r.residual_after, 0.1 * r.residual_before);
  nearest = 1;
  for (const Point& p : water) nearest = std::min(nearest, height(p));
  EXPECT_GT(nearest, 0.3 * kDx);
  std::printf("slope: residual %.3g -> %.3g, nearest to the face %.3f dx, largest move %.3f dx\n", r.residual_before, r.residual_after,
              nearest / kDx, r.largest_move / kDx);
}

}  // namespace
}  // namespace dambreak
