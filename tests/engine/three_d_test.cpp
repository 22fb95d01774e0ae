// The engine in 3D: a box tank at rest stays hydrostatic, and a 3D dam break across the whole
// width matches the 2D run of the same slice (the side walls only add friction at their faces).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/observe/field_samplers.hpp"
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
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const ParticleStore& f = sim.fluid();
  ASSERT_EQ(f.dimension(), 3);
  const double scale = std::sqrt(c.physics.gravity * c.water[0].depth);
  double vmax = 0;
  for (Eigen::Index i = 0; i < f.x.size(); ++i) vmax = std::max(vmax, std::sqrt(f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + f.vz[i] * f.vz[i]));
  EXPECT_LT(vmax / scale, 0.02) << "max speed " << vmax << " m/s";
  const Hydrostatic low = pressure_at(sim, 0.05), high = pressure_at(sim, 0.13);
  ASSERT_GT(low.particles, 20);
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

// A dam break across the whole width of a narrow 3D tank against the 2D run of its slice, at
// the same dx and times. The side walls are dynamic (viscous), and the 3D front is the farthest
// of ten particles across where 2D has one: measured, the 3D front ran at most 1.3 dx ahead
// (0.026 m; dx 0.02 m, 0.3 m column, to 0.35 s), the depths at two gauges within 0.4 dx (0.0085 m).
TEST(ThreeD, DamBreakAcrossTheWidthFollowsThe2DSlice) {
  CaseConfig flat;
  flat.tank = {1.0, 0.4};
  flat.water = {{0.0, 0.3, 0.3}};
  flat.resolution.dx = 0.02;
  flat.time.end = 0.35;
  flat.outputs.front = FrontOutput{Schedule{0.05, {}}};
  flat.outputs.gauges = GaugeOutput{{0.15, 0.45}, Schedule{0.05, {}}};
  CaseConfig box = flat;
  box.dimension = 3;
  box.tank.width = 0.2;
  box.outputs.gauges->z = {0.1, 0.1};
  const RunResult r2 = Simulation(flat).run(), r3 = Simulation(box).run();
  ASSERT_EQ(r2.status, RunStatus::Completed) << r2.message;
  ASSERT_EQ(r3.status, RunStatus::Completed) << r3.message;
  EXPECT_EQ(r3.stats.fluid_particles, 10 * r2.stats.fluid_particles);
  ASSERT_EQ(r2.front->x.size(), r3.front->x.size());
  double front_gap = 0, depth_gap = 0;
  for (std::size_t k = 0; k < r2.front->x.size(); ++k) {
    front_gap = std::max(front_gap, std::abs(r3.front->x[k] - r2.front->x[k]));
    for (std::size_t g = 0; g < 2; ++g) depth_gap = std::max(depth_gap, std::abs(r3.gauges->depth[k][g] - r2.gauges->depth[k][g]));
  }
  EXPECT_LT(front_gap, 0.03) << "front";
  EXPECT_LT(depth_gap, 0.02) << "depth";
  EXPECT_GT(r3.front->x.back(), 0.85);  // it did run out
  EXPECT_EQ(r3.stats.particles_lost, 0u);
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
