// Scenes of any shape (engine/scene/scene_geometry, the shaped builder): the wall particles cover
// every wet face to the depth the walls need, with no gap and no double; the water stands clear of
// every face; a rectangle given as a polygon is the lattice of the rectangle; bad shapes are refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/scene/scene.hpp"
#include "engine/scene/scene_geometry.hpp"

namespace dambreak {
namespace {

CaseConfig sill_basin(BoundaryKind walls = BoundaryKind::Dynamic) {
  CaseConfig c;
  c.tank = {4.0, 1.0, {{0, 0}, {1.5, 0}, {2.0, 0.3}, {2.5, 0}, {4.0, 0.1}}};
  c.water = {{0.0, 1.5, 0.4}, {2.0, 4.0, 0.2}};
  Obstacle wedge;
  wedge.outline = {{3.0, 0.02}, {3.4, 0.02}, {3.2, 0.45}};  // a triangle standing in the pool, buried at its foot
  c.obstacles = {wedge};
  c.resolution.dx = 0.02;
  c.schemes.boundary = walls;
  return c;
}

double nearest(const ParticleStore& p, Point q) {
  double best = 1e300;
  for (Eigen::Index i = 0; i < p.x.size(); ++i) best = std::min(best, std::hypot(p.x[i] - q.x, p.y[i] - q.y));
  return best;
}

// Where the segment from a to b first leaves the water (bisection on the bed).
Point meets_bed(const BedProfile& bed, Point a, Point b) {
  double lo = 0, hi = 1;
  for (int k = 0; k < 80; ++k) {
    const double m = 0.5 * (lo + hi);
    const Point p = a + (b - a) * m;
    (p.y > bed.height(p.x) ? lo : hi) = m;
  }
  return a + (b - a) * lo;
}

TEST(ShapedScene, WetFacesAreTheOutlineThatTouchesWater) {
  const CaseConfig c = sill_basin();
  const SceneGeometry g(c);
  double length = 0;
  for (const Face& f : g.wet_faces()) length += norm(f.b - f.a);
  // The walls above the bed, the bed but where the wedge stands on it, and the wedge's two
  // slopes down to the bed (its foot line y = 0.02 is buried: the bed is 0.033-0.06 m there).
  const BedProfile bed(c.tank.bed);
  double bed_length = 0;
  for (std::size_t i = 0; i + 1 < c.tank.bed.size(); ++i) bed_length += norm(c.tank.bed[i + 1] - c.tank.bed[i]);
  const Point apex{3.2, 0.45}, left = meets_bed(bed, apex, {3.0, 0.02}), right = meets_bed(bed, apex, {3.4, 0.02});
  const double expected = 1.0 + 0.9 + bed_length - norm(right - left) + norm(left - apex) + norm(right - apex);
  EXPECT_NEAR(length, expected, 1e-9);
}

// The corners of the solids that point into the water: the sill's crest and the wedge's tip, not
// the bed's concave toes, nor where the wedge's sides meet the bed, nor the open tank's wall tops.
TEST(ShapedScene, ConvexCornersAreTheCrestAndTheTip) {
  const SceneGeometry g(sill_basin());
  ASSERT_EQ(g.convex_corners().size(), 2u);
  std::vector<Point> corners = g.convex_corners();
  std::sort(corners.begin(), corners.end(), [](Point a, Point b) { return a.x < b.x; });
  EXPECT_NEAR(corners[0].x, 2.0, 1e-12);
  EXPECT_NEAR(corners[0].y, 0.3, 1e-12);
  EXPECT_NEAR(corners[1].x, 3.2, 1e-12);
  EXPECT_NEAR(corners[1].y, 0.45, 1e-12);
}

TEST(ShapedScene, WallsCoverEveryFaceToTheirDepthWithoutDoubles) {
  for (BoundaryKind walls : {BoundaryKind::Dynamic, BoundaryKind::Repulsive}) {
    SCOPED_TRACE(static_cast<int>(walls));
    const CaseConfig c = sill_basin(walls);
    const Scene s = build_scene(c);
    const SceneGeometry g(c);
    const double dx = c.resolution.dx;
    const int layers = walls == BoundaryKind::Dynamic ? 3 : 1;  // ceil(2h / dx) at h = 1.4 dx
    // No two wall particles closer than 0.6 dx, each inside the solid within the layers' depth.
    for (Eigen::Index i = 0; i < s.walls.x.size(); ++i) {
      const Point p{s.walls.x[i], s.walls.y[i]};
      ASSERT_FALSE(g.in_water_region(p)) << p.x << ", " << p.y;
      const double d = g.distance_to_wet_face(p);
      ASSERT_GE(d, 0.25 * dx);
      ASSERT_LE(d, layers * dx + 1e-12);
    }
    double closest = 1e300;
    for (Eigen::Index i = 0; i < s.walls.x.size(); ++i)
      for (Eigen::Index j = i + 1; j < s.walls.x.size(); ++j)
        closest = std::min(closest, std::hypot(s.walls.x[i] - s.walls.x[j], s.walls.y[i] - s.walls.y[j]));
    EXPECT_GE(closest, 0.6 * dx);
    // No gap: behind every point of every wet face, at the depth of each layer, a particle lies
    // within a spacing (0.71 dx on a lattice; more where a slope meets another face).
    double worst = 0;
    for (const Face& f : g.wet_faces()) {
      const Point along = f.b - f.a, inward = right_of(along * (1.0 / norm(along)));
      const int n = static_cast<int>(std::ceil(norm(along) / (0.25 * dx)));
      for (int k = 0; k <= n; ++k)
        for (int layer = 0; layer < layers; ++layer) {
          const Point q = f.a + along * (static_cast<double>(k) / n) + inward * ((layer + 0.5) * dx);
          if (g.in_water_region(q) || g.distance_to_wet_face(q) < (layer + 0.5) * dx - 1e-9) continue;  // past a corner
          worst = std::max(worst, nearest(s.walls, q));
        }
    }
    EXPECT_LT(worst, 1.0 * dx);
    // Repulsive walls carry the unit normal of their face.
    if (walls == BoundaryKind::Repulsive)
      for (Eigen::Index i = 0; i < s.walls.x.size(); ++i) ASSERT_NEAR(std::hypot(s.walls.nx[i], s.walls.ny[i]), 1.0, 1e-12);
  }
}

TEST(ShapedScene, WaterStandsClearOfEveryFace) {
  const CaseConfig c = sill_basin();
  const Scene s = build_scene(c);
  const SceneGeometry g(c);
  const double dx = c.resolution.dx;
  ASSERT_GT(s.fluid.size(), 0u);
  std::size_t pool = 0;
  for (Eigen::Index i = 0; i < s.fluid.x.size(); ++i) {
    const Point p{s.fluid.x[i], s.fluid.y[i]};
    ASSERT_TRUE(g.in_water_region(p));
    ASSERT_GE(g.distance_to_wet_face(p), 0.5 * dx - 1e-9);
    EXPECT_LT(p.y, p.x < 1.5 ? 0.4 : 0.2);
    pool += p.x > 2.0;
  }
  // The pool fills the basin below 0.2 m beyond the sill, round the wedge: about its area over dx^2.
  double area = 0;
  for (double x = 2.0 + 0.0005; x < 4.0; x += 0.001)
    for (double y = 0.0005; y < 0.2; y += 0.001) area += g.in_water_region({x, y}) ? 1e-6 : 0.0;
  EXPECT_NEAR(static_cast<double>(pool) * dx * dx / area, 1.0, 0.1);
}

// The rectangles of today, given as a polygon over an explicit flat bed, take the shaped
// builder: each of the obstacle's particles is a point of the rectangle's lattice (fill_box).
// A 0.1 x 0.2 m rectangle given as a polygon on a flat bed given as a polyline, water beside it.
CaseConfig block_on_a_flat_floor(const std::string& name) {
  CaseConfig c;
  c.tank = {1.0, 0.6, {{0, 0}, {1.0, 0}}};
  c.water = {{0.0, 0.3, 0.3}};
  Obstacle box;
  box.outline = {{0.5, 0}, {0.6, 0}, {0.6, 0.2}, {0.5, 0.2}};
  box.name = name;
  c.obstacles = {box};
  c.resolution.dx = 0.02;
  return c;
}

TEST(ShapedScene, ARectangleAsAPolygonIsItsLattice) {
  const CaseConfig c = block_on_a_flat_floor("");
  const Scene s = build_scene(c);
  int inside = 0;
  for (Eigen::Index i = 0; i < s.walls.x.size(); ++i) {
    const double x = s.walls.x[i], y = s.walls.y[i];
    if (x < 0.5 || x > 0.6 || y < 0) continue;
    ++inside;
    const double i_x = (x - 0.5) / 0.02 - 0.5, j_y = y / 0.02 - 0.5;
    EXPECT_NEAR(i_x, std::round(i_x), 1e-9) << x;
    EXPECT_NEAR(j_y, std::round(j_y), 1e-9) << y;
  }
  EXPECT_EQ(inside, 5 * 10);  // 5 x 10 cells, all within the three layers of a face
}

std::size_t total(const std::vector<ScenePart>& parts) {
  std::size_t n = 0;
  for (const ScenePart& p : parts) n += p.particles;
  return n;
}

// The summary the result carries says what the builder laid, part by part, summing to the stores.
TEST(ShapedScene, SummarySaysWhatWasGenerated) {
  const CaseConfig c = block_on_a_flat_floor("block");
  const Scene s = build_scene(c);
  const SceneSummary& m = s.summary;
  EXPECT_TRUE(m.shaped);
  EXPECT_EQ(m.wall_layers, static_cast<int>(std::ceil(2 * smoothing_length(c) / c.resolution.dx - 1e-9)));
  EXPECT_EQ(m.wall_spacing, 0.02);
  EXPECT_EQ(m.wet_faces, SceneGeometry(c).wet_faces().size());
  ASSERT_EQ(m.water.size(), 1u);
  EXPECT_EQ(m.water[0].particles, s.fluid.size());
  EXPECT_EQ(m.water[0].particles, 15u * 15u);  // 0.3 m x 0.3 m at 0.02 m, clear of the left wall and floor
  ASSERT_EQ(m.walls.size(), 2u);
  EXPECT_EQ(m.walls[0].name, "tank");
  EXPECT_EQ(m.walls[1].name, "block");
  EXPECT_EQ(m.walls[1].particles, 5u * 10u);  // the block's own cells (ARectangleAsAPolygonIsItsLattice)
  EXPECT_EQ(total(m.walls), s.walls.size());

  // Rectangles on the lattice: a slotted obstacle (two parts, one entry) and a lifted gate.
  CaseConfig r;
  r.tank = {1.0, 0.6};
  r.water = {{0.0, 0.3, 0.3}};
  Obstacle slotted;
  slotted.x_min = 0.6, slotted.width = 0.04, slotted.height = 0.2, slotted.slots = {{0.08, 0.12}};
  r.obstacles = {slotted};
  r.gate = Gate{1.0};
  r.resolution.dx = 0.02;
  const Scene g = build_scene(r);
  EXPECT_FALSE(g.summary.shaped);
  EXPECT_EQ(g.summary.wet_faces, 0u);
  ASSERT_EQ(g.summary.walls.size(), 3u);
  EXPECT_EQ(g.summary.walls[1].name, "obstacle 0");
  EXPECT_EQ(g.summary.walls[1].particles, 2u * 4u + 2u * 4u);  // 0.04 x (0.08 + 0.08) m at 0.02 m, dynamic layers fill it
  EXPECT_EQ(g.summary.walls[2].name, "gate");
  EXPECT_EQ(total(g.summary.walls), g.walls.size());
  EXPECT_EQ(total(g.summary.water), g.fluid.size());
}

TEST(ShapedScene, RefusesShapesItCannotBuild) {
  auto refused = [](CaseConfig c, const std::string& field) {
    try {
      build_scene(c);
      ADD_FAILURE() << "accepted; expected a refusal at " << field;
    } catch (const CaseError& e) {
      EXPECT_EQ(e.field, field) << e.what();
    }
  };
  CaseConfig c = sill_basin();
  c.tank.bed[2].x = 1.4;  // back before the point before it
  refused(c, "/tank/bed/2");
  c = sill_basin();
  c.tank.bed.back().x = 3.9;
  refused(c, "/tank/bed/4");
  c = sill_basin();
  c.obstacles[0].outline = {{3.0, 0.1}, {3.4, 0.4}, {3.4, 0.1}, {3.0, 0.4}};  // a bow tie
  refused(c, "/obstacles/0/polygon/0");
  c = sill_basin();
  c.obstacles[0].outline = {{3.0, 0.1}, {3.4, 0.1}, {3.4, 0.11}, {3.0, 0.11}};  // 0.01 m thick at dx 0.02
  EXPECT_THROW(build_scene(c), CaseError);
  c = sill_basin();
  c.water[1] = {3.1, 3.3, 0.3};  // inside the wedge only
  c.obstacles[0].outline = {{3.0, 0.02}, {3.4, 0.02}, {3.4, 0.5}, {3.0, 0.5}};
  refused(c, "/water/1");
  c = sill_basin();
  c.water[1] = {1.9, 2.1, 0.25};  // under the sill's crest (0.24-0.3 m there)
  refused(c, "/water/1");
}

}  // namespace
}  // namespace dambreak
