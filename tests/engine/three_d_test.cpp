// The engine in 3D: a box tank at rest stays hydrostatic, and a 3D dam break across the whole
// width matches the 2D run of the same slice (the side walls only add friction at their faces).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/observe/field_samplers.hpp"
#include "engine/physics/pair_terms.hpp"
#include "engine/scene/box_faces.hpp"
#include "engine/sim/simulation.hpp"

namespace dambreak {
namespace {

CaseConfig box_tank(double length, double width, double depth, double dx) {
  CaseConfig c;
  c.name = "box";
  c.dimension = 3;
  c.tank = {length, 0.4};
  c.tank.width = width;
  c.water = {{0.0, length, depth}};
  c.resolution.dx = dx;
  c.time.end = 1.0;
  c.outputs.energy = EnergyOutput{Schedule{0.1, {}}};
  return c;
}

// Mean pressure of the fluid particles within half a spacing of height y and 2h clear of every
// wall, against rho0 g (surface - y) with the surface at the top particle plus half a spacing.
struct Hydrostatic {
  double measured = 0, expected = 0;
  int particles = 0;
};
Hydrostatic pressure_at(const Simulation& sim, double y) {
  const ParticleStore& f = sim.fluid();
  const CaseConfig& c = sim.config();
  const double dx = c.resolution.dx, clear = 2 * smoothing_length(c);
  Hydrostatic h;
  for (Eigen::Index i = 0; i < f.x.size(); ++i) {
    if (std::abs(f.y[i] - y) > 0.5 * dx || f.x[i] < clear || f.x[i] > c.tank.length - clear || f.z[i] < clear || f.z[i] > c.tank.width - clear)
      continue;
    h.measured += f.p[i], ++h.particles;
  }
  h.measured /= std::max(1, h.particles);
  h.expected = c.physics.rho0 * c.physics.gravity * (f.y.maxCoeff() + 0.5 * dx - y);
  return h;
}

void expect_at_rest(CaseConfig c) {
  Simulation sim(c);
  // The two bands' pressures averaged over the second half of the run, every 0.02 s: a snapshot
  // carries the tank's acoustic sloshing (about +-4 % at a band of 36 particles).
  Hydrostatic low, high;  // sums over the samples, then their means; particles: the fewest a sample
  low.particles = high.particles = std::numeric_limits<int>::max();
  auto add = [](Hydrostatic& band, const Hydrostatic& sample) {
    band.measured += sample.measured, band.expected += sample.expected;
    band.particles = std::min(band.particles, sample.particles);
  };
  int samples = 0;
  double next_sample = 0.5 * c.time.end;
  while (sim.step())
    if (sim.time() >= next_sample) {
      add(low, pressure_at(sim, 0.05)), add(high, pressure_at(sim, 0.13)), ++samples;
      next_sample += 0.02;
    }
  const RunResult r = sim.result();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  ASSERT_GT(samples, 10);
  for (Hydrostatic* band : {&low, &high}) band->measured /= samples, band->expected /= samples;
  const ParticleStore& f = sim.fluid();
  ASSERT_EQ(f.dimension(), 3);
  const double scale = std::sqrt(c.physics.gravity * c.water[0].depth);
  double vmax = 0;
  for (Eigen::Index i = 0; i < f.x.size(); ++i) vmax = std::max(vmax, std::sqrt(f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i]));
  EXPECT_LT(vmax / scale, 0.02) << "max speed " << vmax << " m/s";
  ASSERT_GT(low.particles, 20);
  std::printf("3D at rest: 0.05 m up %.4f of hydrostatic, gradient %.4f of rho0 g, fastest %.2e sqrt(gH)\n", low.measured / low.expected,
              (low.measured - high.measured) / (0.08 * c.physics.rho0 * c.physics.gravity), vmax / scale);
  EXPECT_NEAR(low.measured / low.expected, 1.0, 0.02) << low.measured << " Pa against " << low.expected;
  EXPECT_NEAR((low.measured - high.measured) / (0.08 * c.physics.rho0 * c.physics.gravity), 1.0, 0.03);
  EXPECT_NEAR(f.y.maxCoeff() + 0.5 * c.resolution.dx, c.water[0].depth, 0.005);
  EXPECT_EQ(r.stats.particles_lost, 0u);
  // The water stays in the middle of the width: no drift across the tank.
  EXPECT_NEAR(f.z.mean(), 0.5 * c.tank.width, 1e-3);
}

TEST(ThreeD, BoxTankStaysAtRest) { expect_at_rest(box_tank(0.3, 0.2, 0.2, 0.02)); }
TEST(ThreeD, BoxTankStaysAtRestWithSinglePrecisionAndTheRiemannTerm) {
  CaseConfig c = box_tank(0.3, 0.2, 0.2, 0.02);
  c.schemes.pair_precision = PairPrecision::Single;
  c.schemes.pressure = PressureKind::Riemann;
  c.schemes.diffusion = DiffusionKind::None;
  c.time.cfl = 0.15;  // its 3D limit with Beeman (validate_case)
  expect_at_rest(c);
}

// Adami's pressure-extrapolated walls (slip, with the Riemann term and Fickian shifting as the
// buchner preset runs them in 2D) hold a 3D tank at rest as the dynamic walls do.
// The scheme of the buchner preset: Adami slip walls, the Riemann pressure term, shifting.
CaseConfig on_adami_slip_walls(CaseConfig c) {
  c.schemes.boundary = BoundaryKind::AdamiSlip;
  c.schemes.pressure = PressureKind::Riemann;
  c.schemes.diffusion = DiffusionKind::None;
  c.schemes.shifting = ShiftingKind::Fickian;
  c.time.cfl = 0.15;
  return c;
}

TEST(ThreeD, BoxTankStaysAtRestOnAdamiSlipWalls) { expect_at_rest(on_adami_slip_walls(box_tank(0.3, 0.2, 0.2, 0.02))); }

// mDBC's walls (English et al. 2022) in 3D: each wall particle takes the fluid's density at its
// ghost node mirrored across its face, edge or corner, from a 4 x 4 kernel-corrected system.
CaseConfig on_modified_walls(CaseConfig c, BoundaryKind walls) {
  c.schemes.boundary = walls;
  return c;
}
TEST(ThreeD, BoxTankStaysAtRestOnModifiedSlipWalls) {
  expect_at_rest(on_modified_walls(box_tank(0.3, 0.2, 0.2, 0.02), BoundaryKind::ModifiedSlip));
}
TEST(ThreeD, BoxTankStaysAtRestOnModifiedNoSlipWalls) {
  expect_at_rest(on_modified_walls(box_tank(0.3, 0.2, 0.2, 0.02), BoundaryKind::ModifiedNoSlip));
}

// Water at rest round a box on walls taken from the fluid stays at rest. Each of the box's wall
// particles in a convex edge once pointed at one of its two faces, and the contact spring and the
// no-penetration correction took the water beside the other face for water behind it: jets of
// 1.4-1.5 m/s up the box's vertical edges within 0.1 s (this case, before the builder pointed
// them at the edge; 0.004-0.015 m/s after).
TEST(ThreeD, WaterRoundABoxStaysAtRestOnAdamiSlipWalls) {
  CaseConfig c = on_adami_slip_walls(box_tank(0.4, 0.24, 0.2, 0.02));
  c.time.end = 0.2;
  Obstacle o;
  o.x_min = 0.14, o.width = 0.1, o.height = 0.1, o.z_min = 0.08, o.z_max = 0.16;
  c.obstacles = {o};
  Simulation sim(c);
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const ParticleStore& f = sim.fluid();
  double vmax = 0;
  for (Eigen::Index i = 0; i < f.x.size(); ++i) vmax = std::max(vmax, std::sqrt(f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i]));
  EXPECT_LT(vmax, 0.05) << "m/s; sqrt(g H) = " << std::sqrt(9.81 * 0.2);
  EXPECT_EQ(r.stats.no_penetration_corrections, 0u);
}

// Adami's walls mirror the fluid's velocity across the face nearest each wall particle: the
// builder gives each its offset to the nearest point of a wet face (the tank's or a box's), a
// corner or an edge where that is nearest.
TEST(ThreeD, AdamiWallParticlesPointAtTheirWetFaces) {
  CaseConfig c = box_tank(0.4, 0.2, 0.1, 0.02);
  c.water = {{0.0, 0.2, 0.1}};
  c.schemes.boundary = BoundaryKind::AdamiSlip;
  c.schemes.shifting = ShiftingKind::Fickian;  // (round a box, validate_case)
  Obstacle o;  // 4 x 3 x 4 particles: x 0.27-0.33, y 0.01-0.05, z 0.07-0.13
  o.x_min = 0.26, o.width = 0.08, o.height = 0.06, o.z_min = 0.06, o.z_max = 0.14;
  c.obstacles = {o};
  const Scene s = build_scene(c);
  const ParticleStore& w = s.walls;
  auto expect_offset = [&](Point3 at, Point3 offset) {
    Eigen::Index i = 0;
    double d2 = 1e300;
    for (Eigen::Index k = 0; k < w.x.size(); ++k) {
      const double e = (w.x[k] - at.x) * (w.x[k] - at.x) + (w.y[k] - at.y) * (w.y[k] - at.y) + (w.z[k] - at.z) * (w.z[k] - at.z);
      if (e < d2) d2 = e, i = k;
    }
    ASSERT_LT(d2, 1e-20) << "no wall particle at (" << at.x << ", " << at.y << ", " << at.z << ")";
    const Point3 n{w.nx[i], w.ny[i], w.nz[i]};
    EXPECT_NEAR(n.x, offset.x, 1e-12) << "at (" << at.x << ", " << at.y << ", " << at.z << ")";
    EXPECT_NEAR(n.y, offset.y, 1e-12) << "at (" << at.x << ", " << at.y << ", " << at.z << ")";
    EXPECT_NEAR(n.z, offset.z, 1e-12) << "at (" << at.x << ", " << at.y << ", " << at.z << ")";
  };
  expect_offset({0.11, -0.01, 0.11}, {0, 0.01, 0});          // the floor
  expect_offset({0.11, 0.05, -0.03}, {0, 0, 0.03});          // a side wall, its third layer
  expect_offset({0.41, 0.05, 0.11}, {-0.01, 0, 0});          // the far end wall
  expect_offset({-0.01, -0.01, -0.01}, {0.01, 0.01, 0.01});  // the tank's corner
  expect_offset({0.27, 0.03, 0.11}, {-0.01, 0, 0});          // the box, by its upstream face
  expect_offset({0.29, 0.05, 0.09}, {0, 0.01, 0});           // by its top
  expect_offset({0.27, 0.05, 0.09}, {-0.01, 0.01, 0});       // as near its top as its face: the edge between them
  expect_offset({0.27, 0.05, 0.07}, {-0.01, 0.01, -0.01});   // and in its corner, the corner
  expect_offset({0.27, -0.05, 0.09}, {-0.01, 0.05, 0});      // the floor under the box: to its foot
}

// The contact spring behind walls taken from the fluid (pair_terms.hpp), in 3D: a fluid particle
// behind a face is pushed back along that face's normal, A min(1, -psi / (dx/2)), past two faces
// at a concave edge along one of them at full strength, and not at all in front of a face. Over
// the wall particles within the support (2.8 dx) of the point, as the wall pass gives them.
Point3 contact_push_3d(const ContactConstants& cc, const ParticleStore& walls, Point3 at) {
  const double dx = cc.dx, support = 2.8 * dx;
  std::vector<NewParticle> near;
  for (Eigen::Index j = 0; j < walls.x.size(); ++j) {
    const double ex = walls.x[j] - at.x, ey = walls.y[j] - at.y, ez = walls.z[j] - at.z;
    if (ex * ex + ey * ey + ez * ez >= support * support) continue;
    NewParticle q{walls.x[j], walls.y[j], walls.rho[j], walls.mass[j]};
    q.z = walls.z[j], q.nx = walls.nx[j], q.ny = walls.ny[j], q.nz = walls.nz[j];
    near.push_back(q);
  }
  ParticleStore local(3);
  local.assign(near);
  ParticleI pi{at.x, at.y, 0, 0, 1000, 0, 10, 1000 * dx * dx * dx, dx * dx * dx};
  pi.z = at.z;
  ContactLanesOf<3> lanes;
  find_contact<3>(cc, pi, local, {0, static_cast<std::int32_t>(local.size())}, lanes);
  LaneSumsOf<double, 3> out;
  lanes.add_force(cc, out);
  return {out.total_ax(), out.total_ay(), out.total_az()};
}
TEST(ThreeD, ContactSpringPushesBackBehindEveryFace) {
  CaseConfig c = box_tank(0.4, 0.2, 0.1, 0.02);
  c.schemes.boundary = BoundaryKind::AdamiSlip;
  c.schemes.shifting = ShiftingKind::Fickian;  // (round a box, validate_case)
  Obstacle o;
  o.x_min = 0.26, o.width = 0.08, o.height = 0.06, o.z_min = 0.06, o.z_max = 0.14;
  c.obstacles = {o};
  const Scene s = build_scene(c);
  const double dx = c.resolution.dx;
  const ContactConstants cc = ContactConstants::for_spacing(dx, sound_speed(c));
  const Point3 floor = contact_push_3d(cc, s.walls, {0.1 + 0.3 * dx, -0.2 * dx, 0.1 + 0.1 * dx});  // between first-layer particles
  EXPECT_EQ(floor.x, 0.0);
  EXPECT_EQ(floor.z, 0.0);
  EXPECT_NEAR(floor.y, 0.4 * cc.a, 1e-9 * cc.a);
  const Point3 box = contact_push_3d(cc, s.walls, {0.26 + 0.1 * dx, 0.03, 0.1});  // behind the box's upstream face
  EXPECT_NEAR(box.x, -0.2 * cc.a, 1e-9 * cc.a);
  EXPECT_EQ(box.y, 0.0);
  EXPECT_EQ(box.z, 0.0);
  for (const double depth : {0.1, 0.3, 0.45}) {  // past the floor and the near side wall at once, on a column of the lattice
    const Point3 edge = contact_push_3d(cc, s.walls, {0.11, -depth * dx, -depth * dx});
    const double expected = cc.a * std::min(1.0, depth / 0.5);
    EXPECT_NEAR(std::sqrt(edge.x * edge.x + edge.y * edge.y + edge.z * edge.z), expected, 1e-9 * expected) << depth << " dx behind both";
    EXPECT_TRUE(edge.x == 0 && ((edge.y > 0 && edge.z == 0) || (edge.y == 0 && edge.z > 0))) << "pushed along (" << edge.x << ", " << edge.y
                                                                                            << ", " << edge.z << ")";
  }
  const Point3 wet = contact_push_3d(cc, s.walls, {0.1, 0.2 * dx, 0.1});  // in front of the floor
  EXPECT_EQ(wet.x, 0.0);
  EXPECT_EQ(wet.y, 0.0);
  EXPECT_EQ(wet.z, 0.0);
}

// A dam break across the whole width of a narrow 3D tank against the 2D run of its slice, at
// the same dx, walls and times: the largest gaps between the two fronts and between their depths
// at two gauges. The 3D front is the farthest of ten particles across where 2D has one.
struct SliceGaps {
  double front = 0, depth = 0;
};
SliceGaps gaps_to_the_2d_slice(BoundaryKind walls) {
  CaseConfig flat;
  flat.tank = {1.0, 0.4};
  flat.water = {{0.0, 0.3, 0.3}};
  flat.resolution.dx = 0.02;
  flat.time.end = 0.35;
  flat.schemes.boundary = walls;
  flat.outputs.front = FrontOutput{Schedule{0.05, {}}};
  flat.outputs.gauges = GaugeOutput{{0.15, 0.45}, Schedule{0.05, {}}};
  CaseConfig box = flat;
  box.dimension = 3;
  box.tank.width = 0.2;
  box.outputs.gauges->z = {0.1, 0.1};
  const RunResult r2 = Simulation(flat).run(), r3 = Simulation(box).run();
  EXPECT_EQ(r2.status, RunStatus::Completed) << r2.message;
  EXPECT_EQ(r3.status, RunStatus::Completed) << r3.message;
  EXPECT_EQ(r3.stats.fluid_particles, 10 * r2.stats.fluid_particles);
  EXPECT_EQ(r3.stats.particles_lost, 0u);
  if (!r2.front || !r3.front || r2.front->x.size() != r3.front->x.size()) {
    ADD_FAILURE() << "the runs' fronts differ in length";
    return {};
  }
  EXPECT_GT(r3.front->x.back(), 0.85);  // it did run out
  SliceGaps gaps;
  for (std::size_t k = 0; k < r2.front->x.size(); ++k) {
    gaps.front = std::max(gaps.front, std::abs(r3.front->x[k] - r2.front->x[k]));
    for (std::size_t g = 0; g < 2; ++g) gaps.depth = std::max(gaps.depth, std::abs(r3.gauges->depth[k][g] - r2.gauges->depth[k][g]));
  }
  std::printf("3D against its 2D slice: front within %.4f m, depths within %.4f m\n", gaps.front, gaps.depth);
  return gaps;
}

// Dynamic walls: the side walls add friction at their faces. Measured, the 3D front ran at most
// 1.3 dx ahead (0.026 m; dx 0.02 m, 0.3 m column, to 0.35 s), the depths within 0.4 dx (0.0085 m).
TEST(ThreeD, DamBreakAcrossTheWidthFollowsThe2DSlice) {
  const SliceGaps gaps = gaps_to_the_2d_slice(BoundaryKind::Dynamic);
  EXPECT_LT(gaps.front, 0.03) << "front";
  EXPECT_LT(gaps.depth, 0.02) << "depth";
}

// Adami's slip walls, in both runs: the side walls hold no friction, the 3D run is the slice's.
TEST(ThreeD, DamBreakBetweenSlipSideWallsIsThe2DSlice) {
  const SliceGaps gaps = gaps_to_the_2d_slice(BoundaryKind::AdamiSlip);
  // Measured: the front within 0.025 m (the farthest of ten particles against one), the depths
  // within 0.0014 m (0.0085 m between dynamic side walls).
  EXPECT_LT(gaps.front, 0.03) << "front";
  EXPECT_LT(gaps.depth, 0.003) << "depth";
}

// mDBC's slip walls in both runs. Measured: the front within 0.024 m, the depths within 0.0070 m,
// all of it at the far gauge at t = 0.2 s, 0.14 m behind the tongue's tip, where the depth rises
// steeply along x (0.079 m in 2D, 0.086 in 3D); elsewhere within 0.0013 m, as Adami's walls.
TEST(ThreeD, DamBreakBetweenModifiedSlipSideWallsIsThe2DSlice) {
  const SliceGaps gaps = gaps_to_the_2d_slice(BoundaryKind::ModifiedSlip);
  EXPECT_LT(gaps.front, 0.03) << "front";
  EXPECT_LT(gaps.depth, 0.01) << "depth";
}

// The scene holds what the case asks for: the fluid lattice and five wall faces as thick as the
// kernel support, with an obstacle box across part of the width.
TEST(ThreeD, SceneIsTheBoxAndItsObstacle) {
  CaseConfig c = box_tank(0.4, 0.2, 0.1, 0.02);
  c.water = {{0.0, 0.2, 0.1}};
  Obstacle o;
  o.x_min = 0.3, o.width = 0.04, o.height = 0.06, o.z_min = 0.06, o.z_max = 0.14;
  c.obstacles = {o};
  const Scene s = build_scene(c);
  ASSERT_TRUE(s.fluid.three_d());
  EXPECT_EQ(s.fluid.size(), 10u * 5u * 10u);
  EXPECT_NEAR(s.fluid.mass[0], s.fluid.rho[0] * 0.02 * 0.02 * 0.02, 1e-12);
  ASSERT_EQ(s.summary.walls.size(), 2u);
  EXPECT_EQ(s.summary.walls[1].particles, 2u * 3u * 4u);  // the obstacle: 0.04 x 0.06 x 0.08 m
  // 2h = 2.8 dx: walls 3 spacings thick. The floor 26 x 3 x 16 (it runs under the walls), the end
  // walls 3 x 20 x 16 each (across the side walls), the side walls 20 x 20 x 3 each.
  EXPECT_EQ(s.summary.wall_layers, 3);
  EXPECT_EQ(s.summary.walls[0].particles, 26u * 3u * 16u + 2u * 3u * 20u * 16u + 2u * 20u * 20u * 3u);
  EXPECT_EQ(s.walls.size(), s.summary.walls[0].particles + s.summary.walls[1].particles);
  EXPECT_EQ(s.grid.nz, static_cast<int>(std::ceil((0.2 + 2 * (0.06 + 0.056)) / 0.056)));
}

// A 3D pressure sensor sits on a face of the tank or of a box, the nearest within dx / 2 with
// water on its side; the box's underside and points in mid-water are refused at the sensor's field.
TEST(ThreeD, FaceSensorsSitOnWetFaces) {
  CaseConfig c = box_tank(0.4, 0.2, 0.2, 0.02);
  Obstacle o;
  o.x_min = 0.2, o.width = 0.06, o.height = 0.08, o.z_min = 0.06, o.z_max = 0.14;
  c.obstacles = {o};
  const FaceSite3 front = locate_box_face_sensor(c, {0.195, 0.04, 0.1}, "/s");  // 5 mm upstream of the front face
  EXPECT_EQ(front.at, (Point3{0.2, 0.04, 0.1}));
  EXPECT_EQ(front.normal, (Point3{-1, 0, 0}));
  const FaceSite3 top = locate_box_face_sensor(c, {0.23, 0.08, 0.1}, "/s");
  EXPECT_EQ(top.normal, (Point3{0, 1, 0}));
  EXPECT_EQ(locate_box_face_sensor(c, {0.1, 0.0, 0.1}, "/s").normal, (Point3{0, 1, 0}));    // the floor
  EXPECT_EQ(locate_box_face_sensor(c, {0.1, 0.1, 0.2}, "/s").normal, (Point3{0, 0, -1}));   // the far side wall
  EXPECT_EQ(locate_box_face_sensor(c, {0.23, 0.04, 0.06}, "/s").normal, (Point3{0, 0, -1}));  // the box's near side
  for (const Point3 bad : {Point3{0.1, 0.05, 0.1}, Point3{0.23, 0.0, 0.1}, Point3{0.1, 0.1, 0.25}}) {
    try {
      locate_box_face_sensor(c, bad, "/outputs/face_pressure/sensors/0");
      ADD_FAILURE() << "accepted (" << bad.x << ", " << bad.y << ", " << bad.z << ")";
    } catch (const CaseError& e) {
      EXPECT_EQ(e.field, "/outputs/face_pressure/sensors/0/point");
    }
  }
  // The case refuses an edge sensor in 3D and a 3D point in 2D, at the sensor.
  c.outputs.face_pressure = FacePressureOutput{{FaceSensorSpot{std::nullopt, -1, 0, 0.1}}, Schedule{0.1, {}}};
  try {
    validate_case(c);
    ADD_FAILURE() << "accepted an edge sensor in 3D";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.field, "/outputs/face_pressure/sensors/0/point");
  }
}

// At rest, a 3D tank's sensors on the floor, a side wall and a box's front face and top read the
// hydrostatic pressure at their reading points (2h into the water with dynamic walls).
TEST(ThreeD, FaceSensorsReadHydrostaticPressureAtRest) {
  CaseConfig c = box_tank(0.4, 0.2, 0.2, 0.02);
  Obstacle o;
  o.x_min = 0.2, o.width = 0.06, o.height = 0.08, o.z_min = 0.06, o.z_max = 0.14;
  c.obstacles = {o};
  c.time.end = 0.6;
  FacePressureOutput sensors;
  for (const Point3 p : {Point3{0.1, 0.0, 0.1}, Point3{0.1, 0.06, 0.0}, Point3{0.2, 0.04, 0.1}, Point3{0.23, 0.08, 0.1}})
    sensors.sensors.push_back(FaceSensorSpot{Point{p.x, p.y}, -1, -1, 0, "", p.z});
  sensors.when = Schedule{0.02, {}};
  sensors.diameter = 0.02;
  c.outputs.face_pressure = sensors;
  Simulation sim(c);
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const FacePressureSeries& f = *r.face_pressure;
  ASSERT_TRUE(f.three_d);
  ASSERT_EQ(f.at.size(), 4u);
  const double surface = sim.fluid().y.maxCoeff() + 0.5 * c.resolution.dx;
  for (std::size_t k = 0; k < f.at.size(); ++k) {
    double mean = 0;
    int n = 0;
    for (std::size_t i = 0; i < f.t.size(); ++i)
      if (f.t[i] >= 0.3) mean += f.pressure[i][k].value_or(0.0), ++n;
    mean /= n;
    const double expected = c.physics.rho0 * c.physics.gravity * (surface - f.read_at[k].y);
    EXPECT_NEAR(mean / expected, 1.0, 0.02) << "sensor " << k << " reading at y = " << f.read_at[k].y << ": " << mean << " Pa against " << expected;
    std::printf("3D sensor %zu at (%g, %g, %g), read at y = %g: %.0f Pa, hydrostatic %.0f (ratio %.3f)\n", k, f.at[k].x, f.at[k].y, f.at[k].z,
                f.read_at[k].y, mean, expected, mean / expected);
  }
  // The kernel water level (DualSPHysics' gauge rule) on vertical lines in the water, before and
  // past the box: the surface of the lattice (top particle plus dx/2) to a tenth of a spacing; a
  // line outside the tank reads 0.
  ParticleStore fluid = sim.fluid();
  const double h = smoothing_length(c);
  CellList cells(CellGrid::covering(-0.1, -0.1, -0.1, 0.5, 0.5, 0.3, 2 * h));
  cells.rebuild(fluid);
  const double dx = c.resolution.dx;
  EXPECT_NEAR(kernel_water_level(c.schemes.kernel, h, fluid, cells, 0.1, 0.1, c.tank.height, 0.5 * dx, 0.5), surface, 0.1 * dx);
  EXPECT_NEAR(kernel_water_level(c.schemes.kernel, h, fluid, cells, 0.35, 0.05, c.tank.height, 0.5 * dx, 0.5), surface, 0.1 * dx);
  EXPECT_EQ(kernel_water_level(c.schemes.kernel, h, fluid, cells, 0.1, 0.35, c.tank.height, 0.5 * dx, 0.5), 0.0);  // beyond the side wall
}

}  // namespace
}  // namespace dambreak
