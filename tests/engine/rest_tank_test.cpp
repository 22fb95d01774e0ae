// A tank at rest stays at rest: hydrostatic start, no spurious flow, floor pressure rho g H.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/kernels/wendland_c2.hpp"
#include "engine/sim/simulation.hpp"

namespace dambreak {
namespace {

CaseConfig rest_tank(BoundaryKind boundary, ShiftingKind shifting = ShiftingKind::None, PairPrecision precision = PairPrecision::Double,
                     PressureKind pressure = PressureKind::Central) {
  CaseConfig c;
  c.name = "rest";
  c.tank = {0.5, 0.5};
  c.water = {{0.0, 0.5, 0.3}};
  c.resolution.dx = 0.02;
  c.schemes.boundary = boundary;
  c.schemes.shifting = shifting;
  c.schemes.pair_precision = precision;
  c.schemes.pressure = pressure;
  if (pressure == PressureKind::Riemann) c.schemes.diffusion = DiffusionKind::None;  // it has its own
  c.time.end = 1.0;
  c.outputs.probes = ProbeOutput{{{0.25, 0.10}, {0.25, 0.22}}, Schedule{0.05, {}}};
  c.outputs.energy = EnergyOutput{Schedule{0.1, {}}};
  return c;
}

// Repulsive walls first push the water off the floor until the repulsion balances its weight:
// the column then stands on a gap of one to two spacings.
double repulsive_gap_allowance(BoundaryKind b) { return b == BoundaryKind::Repulsive ? 0.04 : 0.005; }

void expect_at_rest(BoundaryKind boundary, double speed_tol, double pressure_tol, double gradient_tol,
                    ShiftingKind shifting = ShiftingKind::None, PairPrecision precision = PairPrecision::Double,
                    PressureKind pressure = PressureKind::Central) {
  Simulation sim(rest_tank(boundary, shifting, precision, pressure));
  const RunResult r = sim.run();
  ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
  const double g = 9.81, H = 0.3, scale = std::sqrt(g * H);
  double vmax = 0;
  for (Eigen::Index i = 0; i < sim.fluid().vx.size(); ++i) vmax = std::max(vmax, std::hypot(sim.fluid().vx[i], sim.fluid().vy[i]));
  EXPECT_LT(vmax / scale, speed_tol) << "max speed " << vmax << " m/s";
  // Pressure near the floor and its vertical gradient, averaged over the last half second.
  double low = 0, high = 0;
  int n = 0;
  for (std::size_t k = 0; k < r.probes->t.size(); ++k)
    if (r.probes->t[k] >= 0.5) low += r.probes->pressure[k][0].value(), high += r.probes->pressure[k][1].value(), ++n;
  low /= n, high /= n;
  // Against the column as it stands (its surface: the top particle plus half a spacing).
  const double surface = sim.fluid().y.maxCoeff() + 0.01;
  EXPECT_NEAR(surface, H, repulsive_gap_allowance(boundary));
  const double expected = 1000 * g * (surface - 0.10);
  EXPECT_NEAR(low / expected, 1.0, pressure_tol) << "mean " << low << " Pa, hydrostatic " << expected << " Pa";
  EXPECT_NEAR((low - high) / 0.12 / (1000 * g), 1.0, gradient_tol) << "dp/dy " << (low - high) / 0.12 << " Pa/m";
  EXPECT_EQ(r.stats.particles_lost, 0u);
}

// Tolerances: dynamic walls start in equilibrium, so the residual flow is a small acoustic
// ripple; repulsive walls start with the settling described above.
TEST(RestTank, DynamicWallsStayAtRest) { expect_at_rest(BoundaryKind::Dynamic, 0.02, 0.03, 0.03); }
// Single-precision pair sums (pair_source.hpp), to the same tolerances: the hydrostatic balance
// is a near-cancellation of pressure terms, where rounding would show first.
TEST(RestTank, DynamicWallsStayAtRestWithSinglePrecisionPairs) {
  expect_at_rest(BoundaryKind::Dynamic, 0.02, 0.03, 0.03, ShiftingKind::None, PairPrecision::Single);
}
TEST(RestTank, RepulsiveWallsStayAtRest) { expect_at_rest(BoundaryKind::Repulsive, 0.05, 0.05, 0.05); }

// Shifting moves particles by |v| dt: at rest it must not stir the water up.
TEST(RestTank, DynamicWallsWithShiftingStayAtRest) { expect_at_rest(BoundaryKind::Dynamic, 0.02, 0.03, 0.03, ShiftingKind::Fickian); }

TEST(RestTank, ModifiedSlipWallsStayAtRest) { expect_at_rest(BoundaryKind::ModifiedSlip, 0.02, 0.03, 0.03); }
TEST(RestTank, ModifiedNoSlipWallsStayAtRest) { expect_at_rest(BoundaryKind::ModifiedNoSlip, 0.02, 0.03, 0.03); }
TEST(RestTank, AdamiSlipWallsStayAtRest) { expect_at_rest(BoundaryKind::AdamiSlip, 0.02, 0.03, 0.03); }
TEST(RestTank, AdamiNoSlipWallsStayAtRest) { expect_at_rest(BoundaryKind::AdamiNoSlip, 0.02, 0.03, 0.03); }
// The Riemann pressure term (Zhang, Hu & Adams 2017) dissipates only where pairs close in: at rest
// it must leave the hydrostatic balance alone, on the walls of Buchner's preset and on dynamic ones.
TEST(RestTank, RiemannPressureTermStaysAtRest) {
  for (BoundaryKind b : {BoundaryKind::AdamiSlip, BoundaryKind::Dynamic}) {
    SCOPED_TRACE(static_cast<int>(b));
    expect_at_rest(b, 0.02, 0.03, 0.03, ShiftingKind::Fickian, PairPrecision::Single, PressureKind::Riemann);
  }
}

// mDBC (English et al. 2022) and Adami's walls leave no gap: after 1 s the first fluid layer still
// sits half a spacing from the floor and the side walls (within 0.1 dx). (Their face sensor: below.)
// Water at rest beside a box stays at rest on walls taken from the fluid. The box's wall particle
// in each convex corner once pointed at one of the two faces, and the contact spring and the
// no-penetration correction took the water beside the other face for water behind its own: jets
// of about 3 m/s up the box's sides (this basin at dx 0.01 m, 0.35 m deep, before the builder
// pointed them at the corner; 0.001 m/s after, with no correction made).
TEST(RestTank, WaterBesideABoxStaysAtRestOnWallsTakenFromTheFluid) {
  for (BoundaryKind walls : {BoundaryKind::ModifiedSlip, BoundaryKind::AdamiSlip, BoundaryKind::AdamiNoSlip}) {
    CaseConfig c = rest_tank(walls);
    c.resolution.dx = 0.01;
    c.time.end = 0.5;
    c.obstacles = {{0.1, 0.16, 0.1}};
    c.outputs.probes.reset();
    Simulation sim(c);
    const RunResult r = sim.run();
    ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
    const ParticleStore& f = sim.fluid();
    double vmax = 0;
    for (Eigen::Index i = 0; i < f.x.size(); ++i) vmax = std::max(vmax, std::hypot(f.vx[i], f.vy[i]));
    EXPECT_LT(vmax, 0.02) << "m/s, boundary " << static_cast<int>(walls);
    EXPECT_EQ(r.stats.no_penetration_corrections, 0u) << "boundary " << static_cast<int>(walls);
  }
}

TEST(RestTank, WallsTakenFromTheFluidKeepNoGap) {
  for (BoundaryKind b : {BoundaryKind::ModifiedSlip, BoundaryKind::ModifiedNoSlip, BoundaryKind::AdamiSlip, BoundaryKind::AdamiNoSlip}) {
    SCOPED_TRACE(static_cast<int>(b));
    CaseConfig c = rest_tank(b);
    Simulation sim(c);
    const RunResult r = sim.run();
    ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
    const ParticleStore& f = sim.fluid();
    const double dx = c.resolution.dx;
    double floor_layer = 0, left_layer = 0, right_layer = 0;
    int nf = 0, nl = 0, nr = 0;
    for (Eigen::Index i = 0; i < f.x.size(); ++i) {
      if (f.y[i] < dx) floor_layer += f.y[i], ++nf;
      if (f.x[i] < dx) left_layer += f.x[i], ++nl;
      if (f.x[i] > c.tank.length - dx) right_layer += c.tank.length - f.x[i], ++nr;
    }
    ASSERT_GT(nf, 0);
    ASSERT_GT(nl, 0);
    ASSERT_GT(nr, 0);
    EXPECT_NEAR(floor_layer / nf, 0.5 * dx, 0.1 * dx);
    EXPECT_NEAR(left_layer / nl, 0.5 * dx, 0.1 * dx);
    EXPECT_NEAR(right_layer / nr, 0.5 * dx, 0.1 * dx);
  }
}

// SPH's pressure gradient on the square lattice the water starts on, sum_j V_j (y_j - y_i) dW/dy
// over a full support: -1 for an exact gradient. At h = 1.4 dx with Wendland C2 it is -0.9905, so
// the water at rest holds its weight with a pressure 0.95 % above it.
double lattice_gradient(const CaseConfig& c) {
  const double dx = c.resolution.dx, h = smoothing_length(c);
  const WendlandC2 k{h};
  double sum = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const double r2 = (i * i + j * j) * dx * dx;
      if (r2 > 0 && r2 < 4 * h * h) sum += dx * dx * (j * dx) * k.grad_factor(r2) * (j * dx);  // V (y_j - y_i) dW/dy
    }
  return -sum;
}

// The face sensor (the fluid's pressure extrapolated to the wall with the hydrostatic head,
// Adami et al. 2012 eq. 27) on every kind of layered wall, at two heights between particle layers,
// averaged over the last half second, against the weight of the water above it: measured +0.74 to
// +1.26 % (dynamic +0.81, +0.82; mDBC +0.74 to +1.14; Adami +0.90 to +1.26), the same at dx 0.01.
// That is the lattice's pressure gradient above (+0.95 %), not the sensor: against the weight over
// it, each reading is within 0.4 %. Repulsive walls stand the column on a gap: the face then is
// not where the water is.
TEST(RestTank, FaceSensorReadsHydrostaticPressureOnEveryLayeredWall) {
  for (BoundaryKind b : {BoundaryKind::Dynamic, BoundaryKind::ModifiedSlip, BoundaryKind::ModifiedNoSlip, BoundaryKind::AdamiSlip,
                         BoundaryKind::AdamiNoSlip}) {
    SCOPED_TRACE(static_cast<int>(b));
    CaseConfig c = rest_tank(b);
    c.outputs.wall_pressure = WallPressureOutput{WallSide::Right, {0.10, 0.16}, Schedule{0.01, {}}, 0.0084, 0.0, SensorPlacement::Face};
    Simulation sim(c);
    const RunResult r = sim.run();
    ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
    ASSERT_TRUE(r.wall_pressure);
    EXPECT_DOUBLE_EQ(r.wall_pressure->x, c.tank.length);  // on the face
    const ParticleStore& f = sim.fluid();
    for (std::size_t k = 0; k < 2; ++k) {
      double mean = 0;
      int n = 0;
      for (std::size_t s = 0; s < r.wall_pressure->t.size(); ++s)
        if (r.wall_pressure->t[s] >= 0.5) mean += r.wall_pressure->pressure[s][k].value(), ++n;
      mean /= n;
      double above = 0;
      for (Eigen::Index i = 0; i < f.x.size(); ++i)
        if (f.y[i] > r.wall_pressure->y[k]) above += f.mass[i];
      const double expected = 9.81 * above / c.tank.length;
      // mDBC slip's bias (the test above): +1.14 % at 0.10 m here.
      EXPECT_NEAR(mean / expected, 1.0, 0.015) << "y = " << r.wall_pressure->y[k];
      EXPECT_NEAR(mean * lattice_gradient(c) / expected, 1.0, 0.004) << "y = " << r.wall_pressure->y[k] << ": " << mean << " Pa against " << expected;
    }
  }
}

TEST(RestTank, InsideSensorSitsTwoSmoothingLengthsIntoTheWater) {
  CaseConfig c = rest_tank(BoundaryKind::Dynamic);
  c.time.end = 0.1;
  c.outputs.wall_pressure = WallPressureOutput{WallSide::Right, {0.10}, Schedule{0.05, {}}, 0.0, 0.0, SensorPlacement::Inside};
  Simulation sim(c);
  const RunResult r = sim.run();
  ASSERT_TRUE(r.wall_pressure);
  EXPECT_DOUBLE_EQ(r.wall_pressure->x, c.tank.length - 2 * smoothing_length(c));
  EXPECT_EQ(r.wall_pressure->placement, SensorPlacement::Inside);
  EXPECT_NEAR(r.wall_pressure->pressure.back()[0].value() / (1000 * 9.81 * 0.2), 1.0, 0.03);
}

TEST(RestTank, MassIsConservedExactly) {
  CaseConfig c = rest_tank(BoundaryKind::Dynamic);
  c.time.end = 0.2;
  Simulation sim(c);
  const double before = sim.fluid().mass.sum();
  const std::size_t count = sim.fluid().size();
  sim.run();
  EXPECT_EQ(sim.fluid().size(), count);
  EXPECT_DOUBLE_EQ(sim.fluid().mass.sum(), before);
}

}  // namespace
}  // namespace dambreak
