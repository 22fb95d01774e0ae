// The laminar viscous operator (Lo & Shao 2002) against the closed form nu laplacian(v): on a
// particle lattice at rest density (no pressure), a quadratic shear u = y^2 must accelerate the
// interior at 2 nu, and a linear shear not at all.
#include <gtest/gtest.h>

#include "engine/physics/sph_rates.hpp"
#include "engine/physics/sps_stress.hpp"
#include "engine/scene/scheme_names.hpp"
#include "engine/sim/simulation.hpp"

namespace dambreak {
namespace {

struct Lattice {
  ParticleStore fluid, walls;
  CellList fluid_cells, wall_cells;
};

Lattice shear_lattice(double dx, int n, double (*u)(double)) {
  Lattice l{{}, {}, CellList(CellGrid::covering(0, 0, n * dx, n * dx, 2.8 * dx)), CellList(CellGrid::covering(0, 0, n * dx, n * dx, 2.8 * dx))};
  std::vector<NewParticle> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      p.push_back({x, y, 1000.0, 1000.0 * dx * dx, u(y), 0.0});
    }
  l.fluid.assign(p);
  l.walls.assign({});
  l.wall_cells.rebuild(l.walls);
  return l;
}

CaseConfig laminar_case(double dx, double nu) {
  CaseConfig c;
  c.water = {{0, 1, 1}};
  c.resolution.dx = dx;
  c.physics.gravity = 1e-12;  // no weight: only the viscous term acts
  c.physics.viscosity = ViscosityKind::Laminar;
  c.physics.nu = nu;
  c.physics.c0 = 10.0;
  c.schemes.diffusion = DiffusionKind::None;
  return c;
}

// Largest |a_x - expected| and |a_y| over particles at least 3 h from the lattice's edges.
std::pair<double, double> interior_error(Lattice& l, const SphRates& rates, double expected, double margin, double size) {
  rates.compute(l.fluid, l.fluid_cells, l.walls, l.wall_cells, false);
  double ex = 0, ey = 0;
  for (Eigen::Index i = 0; i < l.fluid.x.size(); ++i) {
    const double x = l.fluid.x[i], y = l.fluid.y[i];
    if (x < margin || y < margin || x > size - margin || y > size - margin) continue;
    ex = std::max(ex, std::abs(l.fluid.ax[i] - expected));
    ey = std::max(ey, std::abs(l.fluid.ay[i]));
  }
  return {ex, ey};
}

TEST(LaminarViscosity, QuadraticShearGivesTwoNu) {
  const double dx = 0.01, nu = 1e-3;
  const int n = 30;
  Lattice l = shear_lattice(dx, n, [](double y) { return y * y; });
  const CaseConfig c = laminar_case(dx, nu);
  const SphRates rates(c, dx);
  const auto [ex, ey] = interior_error(l, rates, 2 * nu, 3 * 1.4 * dx, n * dx);
  EXPECT_LT(ex, 0.05 * 2 * nu) << "a_x off nu u'' = " << 2 * nu << " by " << ex;
  EXPECT_LT(ey, 1e-3 * 2 * nu);
}

TEST(LaminarViscosity, LinearShearGivesNoForce) {
  const double dx = 0.01, nu = 1e-3;
  const int n = 30;
  Lattice l = shear_lattice(dx, n, [](double y) { return 0.5 * y; });
  // The cancellation is exact up to rounding: 1e-9 in double; single-precision pair sums (the
  // default) round to about 1e-7 (measured 1.0e-7).
  CaseConfig c = laminar_case(dx, nu);
  for (const auto [precision, bound] : {std::pair{PairPrecision::Double, 1e-9}, std::pair{PairPrecision::Single, 1e-6}}) {
    c.schemes.pair_precision = precision;
    const SphRates rates(c, dx);
    const auto [ex, ey] = interior_error(l, rates, 0.0, 3 * 1.4 * dx, n * dx);
    EXPECT_LT(ex, bound) << to_name(kPairPrecisionNames, precision);
    EXPECT_LT(ey, bound) << to_name(kPairPrecisionNames, precision);
  }
}

// The SPS closure (Dalrymple & Rogers 2006) on a simple shear u = g y: S_xy = g/2, |S| = g,
// nu_t = (C_s dx)^2 g, so tau_xy / rho = nu_t g and tau_xx / rho = tau_yy / rho = -(2/3) C_I dx^2 g^2.
TEST(SpsTurbulence, SimpleShearGivesTheSmagorinskyStress) {
  const double dx = 0.01, g = 0.5;
  const int n = 30;
  Lattice l = shear_lattice(dx, n, [](double y) { return 0.5 * y; });
  l.fluid_cells.rebuild(l.fluid);
  SpsStress sps;
  sps.dx = dx;
  sps.update(KernelKind::WendlandC2, 1.4 * dx, l.fluid, l.fluid_cells, l.walls, l.wall_cells);
  const double nu_t = (sps.cs * dx) * (sps.cs * dx) * g, rho = 1000.0;
  const double margin = 3 * 1.4 * dx, size = n * dx;
  int checked = 0;
  for (Eigen::Index i = 0; i < l.fluid.x.size(); ++i) {
    const double x = l.fluid.x[i], y = l.fluid.y[i];
    if (x < margin || y < margin || x > size - margin || y > size - margin) continue;
    // The lattice sum of V (x_j - x_i) grad W is 0.99 of the identity: the gradient is 1 % low,
    // the stresses (quadratic in it) 2 % low.
    EXPECT_NEAR(sps.txy[i] * rho * rho / (nu_t * g * rho), 1.0, 0.03);
    EXPECT_NEAR(sps.txx[i] * rho * rho / (-2.0 / 3.0 * sps.ci * dx * dx * g * g * rho), 1.0, 0.03);
    EXPECT_NEAR(sps.tyy[i], sps.txx[i], 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// In 3D: a lattice of n^3 particles moving at v(x, y, z) (any of its components), no walls.
Lattice shear_cube(double dx, int n, void (*v)(double, double, double, double*)) {
  const CellGrid grid = CellGrid::covering(0, 0, 0, n * dx, n * dx, n * dx, 2.8 * dx);
  Lattice l{ParticleStore(3), ParticleStore(3), CellList(grid), CellList(grid)};
  std::vector<NewParticle> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double x = (i + 0.5) * dx, y = (j + 0.5) * dx, z = (k + 0.5) * dx;
        double u[3];
        v(x, y, z, u);
        NewParticle q{x, y, 1000.0, 1000.0 * dx * dx * dx, u[0], u[1]};
        q.z = z, q.vz = u[2];
        p.push_back(q);
      }
  l.fluid.assign(p);
  l.walls.assign({});
  l.wall_cells.rebuild(l.walls);
  return l;
}

// The 3D closure on two simple shears at once, u = g y and w = g x: S_xy = S_xz = g/2, |S| =
// sqrt(2) g, nu_t = (C_s dx)^2 sqrt(2) g, so tau_xy / rho = tau_xz / rho = nu_t g, tau_yz = 0 and
// each diagonal -(2/3) C_I dx^2 2 g^2.
TEST(SpsTurbulence, SimpleShearsGiveTheSmagorinskyStressIn3D) {
  const double dx = 0.01, g = 0.5;
  const int n = 16;
  Lattice l = shear_cube(dx, n, [](double x, double y, double, double* u) { u[0] = 0.5 * y, u[1] = 0, u[2] = 0.5 * x; });
  l.fluid_cells.rebuild(l.fluid);
  SpsStress sps;
  sps.dx = dx;
  sps.update(KernelKind::WendlandC2, 1.4 * dx, l.fluid, l.fluid_cells, l.walls, l.wall_cells);
  const double nu_t = (sps.cs * dx) * (sps.cs * dx) * std::sqrt(2.0) * g, rho = 1000.0;
  const double diagonal = -2.0 / 3.0 * sps.ci * dx * dx * 2 * g * g;
  const double margin = 3 * 1.4 * dx, size = n * dx;
  // On a lattice the SPH gradient of a linear field is c times the exact one, c = -sum_j V_j f_ij
  // (y_i - y_j)^2 about any interior particle (the same along x and z: a cubic lattice); the
  // stresses, quadratic in the gradient, are c^2 times their closed forms.
  const WendlandC2Kernel<3> kernel(1.4 * dx);
  Eigen::Index centre = 0;  // the particle nearest the middle (rebuild() re-sorted the store)
  for (Eigen::Index j = 0; j < l.fluid.x.size(); ++j) {
    auto off = [&](Eigen::Index q) { return std::abs(l.fluid.x[q] - size / 2) + std::abs(l.fluid.y[q] - size / 2) + std::abs(l.fluid.z[q] - size / 2); };
    if (off(j) < off(centre)) centre = j;
  }
  double c = 0;
  for (Eigen::Index j = 0; j < l.fluid.x.size(); ++j) {
    const double dxj = l.fluid.x[centre] - l.fluid.x[j], dyj = l.fluid.y[centre] - l.fluid.y[j], dzj = l.fluid.z[centre] - l.fluid.z[j];
    const double r2 = dxj * dxj + dyj * dyj + dzj * dzj;
    if (r2 < 4 * kernel.h * kernel.h) c -= l.fluid.volume[j] * kernel.grad_factor(r2) * dyj * dyj;
  }
  ASSERT_NEAR(c, 1.0, 0.02);  // measured 0.9914 (the stresses 0.983 of the closed forms)
  int checked = 0;
  for (Eigen::Index i = 0; i < l.fluid.x.size(); ++i) {
    const double x = l.fluid.x[i], y = l.fluid.y[i], z = l.fluid.z[i];
    if (std::min({x, y, z, size - x, size - y, size - z}) < margin) continue;
    EXPECT_NEAR(sps.txy[i] * rho * rho / (nu_t * g * rho), c * c, 1e-9);
    EXPECT_NEAR(sps.txz[i] * rho * rho / (nu_t * g * rho), c * c, 1e-9);
    EXPECT_NEAR(sps.tyz[i] * rho * rho / (nu_t * g * rho), 0.0, 1e-9);
    for (const Field* d : {&sps.txx, &sps.tyy, &sps.tzz}) EXPECT_NEAR((*d)[i] * rho * rho / (diagonal * rho), c * c, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 300);
}

// The 3D SPS force in the rates, a_i = sum_j m_j (t_i + t_j) . grad_i W_ij over the fluid pairs
// (each pair once, both particles their share), against a brute-force sum over every pair with the
// same stresses: the rates with laminar + SPS less those with laminar alone.
TEST(SpsTurbulence, ThreeDimensionalStressForceMatchesBruteForce) {
  const double dx = 0.01, h = 1.4 * dx;
  const int n = 12;
  auto flow = [](double x, double y, double z, double* u) {
    u[0] = 0.5 * y + 0.3 * std::sin(40 * z), u[1] = 0.2 * std::cos(30 * x), u[2] = 0.4 * x * y * 50;
  };
  CaseConfig c = laminar_case(dx, 1e-3);
  c.dimension = 3, c.tank.width = 0.2;
  Lattice plain = shear_cube(dx, n, flow), turbulent = shear_cube(dx, n, flow);
  SphRates(c, dx).compute(plain.fluid, plain.fluid_cells, plain.walls, plain.wall_cells, false);
  c.physics.viscosity = ViscosityKind::LaminarSps;
  SphRates(c, dx).compute(turbulent.fluid, turbulent.fluid_cells, turbulent.walls, turbulent.wall_cells, false);
  SpsStress sps;  // the same stresses, from the same (re-sorted) particles
  sps.dx = dx;
  sps.update(KernelKind::WendlandC2, h, turbulent.fluid, turbulent.fluid_cells, turbulent.walls, turbulent.wall_cells);
  const ParticleStore& f = turbulent.fluid;
  const WendlandC2Kernel<3> k(h);
  double worst = 0, largest = 0;
  for (Eigen::Index i = 0; i < f.x.size(); ++i) {
    double a[3] = {0, 0, 0};
    for (Eigen::Index j = 0; j < f.x.size(); ++j) {
      const double d[3] = {f.x[i] - f.x[j], f.y[i] - f.y[j], f.z[i] - f.z[j]}, r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (j == i || r2 >= 4 * h * h) continue;
      const double gw = k.grad_factor(r2), t[3][3] = {{sps.txx[i] + sps.txx[j], sps.txy[i] + sps.txy[j], sps.txz[i] + sps.txz[j]},
                                                      {sps.txy[i] + sps.txy[j], sps.tyy[i] + sps.tyy[j], sps.tyz[i] + sps.tyz[j]},
                                                      {sps.txz[i] + sps.txz[j], sps.tyz[i] + sps.tyz[j], sps.tzz[i] + sps.tzz[j]}};
      for (int row = 0; row < 3; ++row) a[row] += f.mass[j] * (t[row][0] * d[0] + t[row][1] * d[1] + t[row][2] * d[2]) * gw;
    }
    const double got[3] = {f.ax[i] - plain.fluid.ax[i], f.ay[i] - plain.fluid.ay[i], f.az[i] - plain.fluid.az[i]};
    for (int row = 0; row < 3; ++row) worst = std::max(worst, std::abs(got[row] - a[row])), largest = std::max(largest, std::abs(a[row]));
  }
  EXPECT_GT(largest, 1e-4);  // the stress acts: not a comparison of zeros
  // Measured 5.5e-5 of the largest: the SPS share is added into the fluid's float accumulators.
  EXPECT_LT(worst, 3e-4 * largest) << "largest SPS acceleration " << largest;
}

// A tank at rest with laminar and with laminar + SPS viscosity on no-slip walls stays at rest:
// the SPS stress of a still fluid is zero, and the time loop with it runs clean.
TEST(SpsTurbulence, RestTankStaysAtRest) {
  for (ViscosityKind v : {ViscosityKind::Laminar, ViscosityKind::LaminarSps}) {
    CaseConfig c;
    c.tank = {0.5, 0.5};
    c.water = {{0.0, 0.5, 0.3}};
    c.resolution.dx = 0.02;
    c.schemes.boundary = BoundaryKind::ModifiedNoSlip;
    c.physics.viscosity = v;
    c.time.end = 0.3;
    Simulation sim(c);
    const RunResult r = sim.run();
    ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
    double vmax = 0;
    for (Eigen::Index i = 0; i < sim.fluid().vx.size(); ++i) vmax = std::max(vmax, std::hypot(sim.fluid().vx[i], sim.fluid().vy[i]));
    EXPECT_LT(vmax / std::sqrt(9.81 * 0.3), 0.05) << "max speed " << vmax << " m/s";
    EXPECT_EQ(r.stats.particles_lost, 0u);
  }
}

}  // namespace
}  // namespace dambreak
