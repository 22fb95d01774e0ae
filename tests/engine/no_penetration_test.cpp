// The no-penetration correction of walls taken from the fluid (engine/physics/no_penetration.hpp):
// a fluid particle behind a face loses the part of its velocity that carries it deeper, relative
// to the wall; its other components, and every particle in front of the face or moving back out,
// are left as they are. On the walls the scene builder makes.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/physics/no_penetration.hpp"
#include "engine/scene/scene.hpp"
#include "support/acute_tip.hpp"

namespace dambreak {
namespace {

constexpr double kDx = 0.02;

CaseConfig tank(int dimension) {
  CaseConfig c;
  c.dimension = dimension;
  c.tank = {0.4, 0.3};
  if (dimension == 3) c.tank.width = 0.2;
  c.water = {{0.0, 0.2, 0.1}};
  c.resolution.dx = kDx;
  c.schemes.boundary = BoundaryKind::AdamiSlip;
  return c;
}

struct Probe {
  Point3 at, v;
};

// The velocity of one fluid particle after the correction, by the walls of `c`'s scene moving at (wall_vx, wall_vy).
Point3 corrected(const CaseConfig& c, Probe p, double wall_vx = 0, double wall_vy = 0, std::size_t* count = nullptr) {
  Scene s = build_scene(c);
  CellList wall_cells(s.grid, CellList::Density::Sparse);
  wall_cells.rebuild(s.walls);
  ParticleStore fluid(c.dimension);
  NewParticle q{p.at.x, p.at.y, 1000, 1};
  q.z = p.at.z, q.vx = p.v.x, q.vy = p.v.y, q.vz = p.v.z;
  fluid.assign({q});
  const auto n = static_cast<Eigen::Index>(s.walls.size());
  const Field vx = Field::Constant(n, wall_vx), vy = Field::Constant(n, wall_vy);
  const double v2 = p.v.x * p.v.x + p.v.y * p.v.y + p.v.z * p.v.z;
  const NoPenetration::Outcome o = NoPenetration(kDx).apply(fluid, s.walls, wall_cells, vx, vy, nullptr);
  if (count) *count = o.corrected;
  const Point3 v{fluid.vx[0], fluid.vy[0], c.dimension == 3 ? fluid.vz[0] : 0.0};
  EXPECT_NEAR(o.work, 0.5 * (v.x * v.x + v.y * v.y + v.z * v.z - v2), 1e-15);  // unit mass: the energy it took
  return v;
}

TEST(NoPenetration, StopsTheNormalApproachIntoTheFloorOnly) {
  const CaseConfig c = tank(2);
  std::size_t count = 0;
  Point3 v = corrected(c, {{0.1 + 0.3 * kDx, -0.1 * kDx, 0}, {0.5, -1.0, 0}}, 0, 0, &count);  // between two wall particles
  EXPECT_EQ(count, 1u);
  EXPECT_DOUBLE_EQ(v.x, 0.5);  // along the face: kept
  EXPECT_NEAR(v.y, 0.0, 1e-15);
  v = corrected(c, {{0.1, -0.45 * kDx, 0}, {0, -0.3, 0}});  // nearly on the first wall row
  EXPECT_NEAR(v.y, 0.0, 1e-15);
  v = corrected(c, {{0.1, 0.05 * kDx, 0}, {0, -1.0, 0}}, 0, 0, &count);  // in front of the face: the flow's own
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(v.y, -1.0);
  v = corrected(c, {{0.1, -0.1 * kDx, 0}, {0, 1.0, 0}}, 0, 0, &count);  // on its way back out
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(v.y, 1.0);
}

// Beside a solid's acute tip the water by one face lies behind the other face's line: squarely in
// front of a face (a fifth of a spacing off it, near its first first-layer particle) it is in the
// water and keeps its velocity, though face 1 alone would stop it. The tip of
// support/acute_tip.hpp, as pair_terms' contact spring is checked on (violent_break_test.cpp).
TEST(NoPenetration, LeavesWaterSquarelyInFrontOfAFaceAlone) {
  const Scene s = build_scene(tank(2));  // for its grid
  const test::AcuteTip t{{0.2, 0.25}, kDx};
  const Point at = t.tip + t.down2 * (1.2 * kDx) + t.out2 * (0.2 * kDx);
  const Point v0 = t.out1 * -1.0;  // towards face 1's solid side
  auto after = [&](const std::vector<NewParticle>& ws) {
    ParticleStore walls;
    walls.assign(ws);
    CellList cells(s.grid, CellList::Density::Sparse);
    cells.rebuild(walls);
    ParticleStore fluid;
    NewParticle q{at.x, at.y, 1000, 1};
    q.vx = v0.x, q.vy = v0.y;
    fluid.assign({q});
    const auto n = static_cast<Eigen::Index>(walls.size());
    NoPenetration(kDx).apply(fluid, walls, cells, Field::Zero(n), Field::Zero(n), nullptr);
    return Point{fluid.vx[0], fluid.vy[0]};
  };
  const Point by_one = after(t.face1(1));
  EXPECT_NEAR(dot(by_one, t.out1), 0.0, 1e-12) << "face 1 alone takes it for water behind it";
  const Point by_both = after(t.both_faces(1));
  EXPECT_EQ(by_both.x, v0.x);
  EXPECT_EQ(by_both.y, v0.y);
}

TEST(NoPenetration, IsRelativeToAMovingWall) {
  const CaseConfig c = tank(2);
  // Just behind the left end wall's face (x = 0, normal +x) moving at +0.4 m/s: fluid at rest is carried along.
  const Point3 v = corrected(c, {{-0.1 * kDx, 0.05, 0}, {0, 0.2, 0}}, 0.4, 0);
  EXPECT_NEAR(v.x, 0.4, 1e-15);
  EXPECT_DOUBLE_EQ(v.y, 0.2);
}

TEST(NoPenetration, StopsBothApproachesIntoA3DEdge) {
  const CaseConfig c = tank(3);
  // Behind the floor and the side wall z = 0 at once, moving down, across and along.
  Point3 v = corrected(c, {{0.11, -0.1 * kDx, -0.15 * kDx}, {0.7, -0.5, -0.3}});
  EXPECT_DOUBLE_EQ(v.x, 0.7);
  EXPECT_NEAR(v.y, 0.0, 1e-15);
  EXPECT_NEAR(v.z, 0.0, 1e-15);
  // Behind the side wall z = 0.2 (normal -z), the way the film on test 2's side wall went: stopped there.
  v = corrected(c, {{0.11, 0.05, 0.2 + 0.25 * kDx}, {-1.3, -0.7, 0.25}});
  EXPECT_DOUBLE_EQ(v.x, -1.3);
  EXPECT_DOUBLE_EQ(v.y, -0.7);
  EXPECT_NEAR(v.z, 0.0, 1e-15);
  // In the middle of the tank nothing is near a wall.
  std::size_t count = 1;
  v = corrected(c, {{0.2, 0.05, 0.1}, {0, -1, 0}}, 0, 0, &count);
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(v.y, -1.0);
}

}  // namespace
}  // namespace dambreak
