// Single-precision pair sums (engine/physics/pair_source.hpp) against the double-precision ones
// they round: the rates of one disordered scene for every viscosity, diffusion and pressure
// variant, and the protocol errors of a dam break against its closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <random>
#include <vector>

#include "engine/physics/sph_rates.hpp"
#include "engine/sim/simulation.hpp"
#include "support/test_cases.hpp"

namespace dambreak {
namespace {

constexpr double kDx = 0.01;

struct Scene {
  ParticleStore fluid, walls;
  CellList fluid_cells, wall_cells;
};

// A jittered block of water, moving at random, its density off rest by up to 1 %, on three
// rows of dynamic wall particles.
Scene disordered_block(int n) {
  const double radius = 2 * 1.4 * kDx;  // the support 2h, h = 1.4 dx (the default)
  const CellGrid grid = CellGrid::covering(-0.05, -0.05, n * kDx + 0.05, n * kDx + 0.05, radius);
  Scene s{{}, {}, CellList(grid), CellList(grid, CellList::Density::Sparse)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<NewParticle> fluid, walls;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double rho = 1000 * (1 + 0.01 * u(rng));
      fluid.push_back({(i + 0.5 + 0.2 * u(rng)) * kDx, (j + 0.5 + 0.2 * u(rng)) * kDx, rho, 1000 * kDx * kDx, 0.5 * u(rng), 0.5 * u(rng)});
    }
  for (int i = -3; i < n + 3; ++i)
    for (int layer = 0; layer < 3; ++layer) walls.push_back({(i + 0.5) * kDx, -(layer + 0.5) * kDx, 1000.0, 1000 * kDx * kDx, 0.0, 0.0});
  s.fluid.assign(fluid), s.walls.assign(walls);
  s.wall_cells.rebuild(s.walls);
  return s;
}

// The same in 3D: a jittered cube of water on three layers of wall particles.
Scene disordered_cube(int n) {
  const double radius = 2 * 1.4 * kDx, span = n * kDx + 0.05;
  const CellGrid grid = CellGrid::covering(-0.05, -0.05, -0.05, span, span, span, radius);
  Scene s{ParticleStore(3), ParticleStore(3), CellList(grid), CellList(grid, CellList::Density::Sparse)};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<NewParticle> fluid, walls;
  const double volume = kDx * kDx * kDx;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        NewParticle q{(i + 0.5 + 0.2 * u(rng)) * kDx, (j + 0.5 + 0.2 * u(rng)) * kDx, 1000 * (1 + 0.01 * u(rng)), 1000 * volume, 0.5 * u(rng),
                      0.5 * u(rng)};
        q.z = (k + 0.5 + 0.2 * u(rng)) * kDx, q.vz = 0.5 * u(rng);
        fluid.push_back(q);
      }
  for (int i = -3; i < n + 3; ++i)
    for (int k = -3; k < n + 3; ++k)
      for (int layer = 0; layer < 3; ++layer) {
        NewParticle w{(i + 0.5) * kDx, -(layer + 0.5) * kDx, 1000.0, 1000 * volume};
        w.z = (k + 0.5) * kDx;
        walls.push_back(w);
      }
  s.fluid.assign(fluid), s.walls.assign(walls);
  s.wall_cells.rebuild(s.walls);
  return s;
}

struct Worst {
  double a = 0, drho = 0;  // largest difference over the largest value, of |a| and of |drho|
};

// One variant of the pair terms: the viscosity, the density diffusion and the pressure term (the
// Riemann term goes without diffusion: its pressure jump takes the diffusion's place).
struct Variant {
  ViscosityKind viscosity;
  DiffusionKind diffusion;
  PressureKind pressure = PressureKind::Central;
};
std::ostream& operator<<(std::ostream& o, const Variant& v) {
  return o << "viscosity " << static_cast<int>(v.viscosity) << " diffusion " << static_cast<int>(v.diffusion) << " pressure "
           << static_cast<int>(v.pressure);
}

// Every variant, the SPS stress's too unless without_sps.
std::vector<Variant> every_variant(bool without_sps = false) {
  std::vector<Variant> all;
  for (ViscosityKind v : {ViscosityKind::Artificial, ViscosityKind::Laminar, ViscosityKind::LaminarSps}) {
    if (without_sps && v == ViscosityKind::LaminarSps) continue;
    for (DiffusionKind d : {DiffusionKind::None, DiffusionKind::Molteni, DiffusionKind::Fourtakas}) all.push_back({v, d});
    all.push_back({v, DiffusionKind::None, PressureKind::Riemann});
  }
  return all;
}

CaseConfig variant(const Variant& v, PairPrecision precision) {
  CaseConfig c;
  c.water = {{0, 1, 1}};
  c.resolution.dx = kDx;
  c.physics.viscosity = v.viscosity;
  c.physics.nu = 1e-3;
  c.schemes.diffusion = v.diffusion;
  c.schemes.pressure = v.pressure;
  c.schemes.pair_precision = precision;
  return c;
}

// The rates of the disordered block from rates a against those from rates b.
Worst compare(const SphRates& a, const SphRates& b) {
  Scene in_double = disordered_block(24), in_single = disordered_block(24);
  a.compute(in_double.fluid, in_double.fluid_cells, in_double.walls, in_double.wall_cells, false);
  b.compute(in_single.fluid, in_single.fluid_cells, in_single.walls, in_single.wall_cells, false);
  const ParticleStore &d = in_double.fluid, &s = in_single.fluid;  // both re-sorted alike: same positions
  double a_max = 0, drho_max = 0, a_diff = 0, drho_diff = 0;
  for (Eigen::Index i = 0; i < d.x.size(); ++i) {
    EXPECT_EQ(d.x[i], s.x[i]);
    a_max = std::max(a_max, std::hypot(d.ax[i], d.ay[i])), drho_max = std::max(drho_max, std::abs(d.drho[i]));
    a_diff = std::max(a_diff, std::hypot(d.ax[i] - s.ax[i], d.ay[i] - s.ay[i]));
    drho_diff = std::max(drho_diff, std::abs(d.drho[i] - s.drho[i]));
  }
  for (Eigen::Index j = 0; j < in_double.walls.drho.size(); ++j)
    drho_diff = std::max(drho_diff, std::abs(in_double.walls.drho[j] - in_single.walls.drho[j]));
  EXPECT_GT(a_max, 10.0);  // the scene is far from rest: the sums are not small by accident
  return {a_diff / a_max, drho_diff / drho_max};
}

Worst single_against_double(const Variant& v) {
  return compare(SphRates(variant(v, PairPrecision::Double), kDx), SphRates(variant(v, PairPrecision::Single), kDx));
}

// The 3D rates of the disordered cube from rates a against those from rates b.
Worst compare_3d(const SphRates& a, const SphRates& b) {
  Scene sa = disordered_cube(12), sb = disordered_cube(12);
  a.compute(sa.fluid, sa.fluid_cells, sa.walls, sa.wall_cells, false);
  b.compute(sb.fluid, sb.fluid_cells, sb.walls, sb.wall_cells, false);
  double a_max = 0, drho_max = 0, a_diff = 0, drho_diff = 0;
  for (Eigen::Index i = 0; i < sa.fluid.x.size(); ++i) {
    EXPECT_EQ(sa.fluid.x[i], sb.fluid.x[i]);
    const ParticleStore &p = sa.fluid, &q = sb.fluid;
    a_max = std::max(a_max, std::sqrt(p.ax[i] * p.ax[i] + p.ay[i] * p.ay[i] + p.az[i] * p.az[i]));
    drho_max = std::max(drho_max, std::abs(p.drho[i]));
    const double ex = p.ax[i] - q.ax[i], ey = p.ay[i] - q.ay[i], ez = p.az[i] - q.az[i];
    a_diff = std::max(a_diff, std::sqrt(ex * ex + ey * ey + ez * ez));
    drho_diff = std::max(drho_diff, std::abs(p.drho[i] - q.drho[i]));
  }
  for (Eigen::Index j = 0; j < sa.walls.drho.size(); ++j) drho_diff = std::max(drho_diff, std::abs(sa.walls.drho[j] - sb.walls.drho[j]));
  EXPECT_GT(a_max, 10.0);
  return {a_diff / a_max, drho_diff / drho_max};
}

// Float rounds to 6e-8; a sum of some twenty pair terms, with cancellation, to about 1e-6 of
// its largest value. The bound leaves a factor of ten above what was measured.
TEST(PairPrecision, SingleRatesMatchDoubleOnEveryVariant) {
  for (const Variant& v : every_variant()) {
    const Worst w = single_against_double(v);
    EXPECT_LT(w.a, 2e-5) << v;
    EXPECT_LT(w.drho, 2e-5) << v;
    EXPECT_GT(w.a, 0.0);  // single precision did run: its rounding shows
  }
}

// Two particles a register (AVX-512, twin_pair_terms.hpp) against one on variant v, in 2D or in 3D
// (where the twin pass walks the five forward ranges of two particles of a row): the same float
// pair terms added in another order (lanes and chunks fall otherwise), so equal to float rounding.
void expect_two_a_register_match_one(const Variant& v, int dimension) {
  CaseConfig c = variant(v, PairPrecision::Single);
  if (dimension == 3) c.dimension = 3, c.tank.width = 0.2;
  const SphRates one(c, kDx, SphRates::FluidLanes::One), two(c, kDx);
  ASSERT_FALSE(one.twin_lanes());
  ASSERT_TRUE(two.twin_lanes());
  const Worst w = dimension == 3 ? compare_3d(one, two) : compare(one, two);
  EXPECT_LT(w.a, 2e-6) << v;
  EXPECT_LT(w.drho, 2e-6) << v;
  EXPECT_GT(w.a, 0.0);  // and the sums' order shows
}

// Measured: at most 3.4e-7 of the largest value, the Riemann term's 2.8e-7 (single against double:
// 1.9e-6).
TEST(PairPrecision, TwoParticlesARegisterMatchOne) {
  if (!twin_lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: one particle a register only";
  for (const Variant& v : every_variant()) expect_two_a_register_match_one(v, 2);
}

// Measured: at most 2.8e-7 of the largest value (the Riemann term's).
TEST(PairPrecision, TwoParticlesARegisterMatchOneIn3D) {
  if (!twin_lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: one particle a register only";
  for (const Variant& v : every_variant(true)) expect_two_a_register_match_one(v, 3);
}

// The bar for the single-precision lever: the protocol errors move by under 1 % of
// their values. Ritter's dam break at dx = 0.02 m (its L1 and front at t = 0.3 and 0.6 s).
TEST(PairPrecision, RitterProtocolErrorsMoveByUnderOnePercent) {
  std::vector<ProtocolComparison> by_precision[2];
  for (const char* precision : {"double", "single"}) {
    Simulation sim(test::preset_case("ritter", {{"schemes.pair_precision", precision}}));
    const RunResult r = sim.run();
    ASSERT_EQ(r.status, RunStatus::Completed) << r.message;
    EXPECT_EQ(r.stats.particles_lost, 0u);
    for (const auto& p : r.validation->profiles) by_precision[precision[0] == 's'].push_back(p.protocol);
  }
  ASSERT_EQ(by_precision[0].size(), 2u);
  ASSERT_EQ(by_precision[1].size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const ProtocolComparison &d = by_precision[0][k], &s = by_precision[1][k];
    EXPECT_NEAR(s.l1, d.l1, 0.01 * d.l1) << "profile " << k;
    EXPECT_NEAR(s.front_sim, d.front_sim, 0.01 * std::abs(d.front_sim)) << "profile " << k;
    EXPECT_NE(s.l1, d.l1) << "the two runs are the same run";
  }
}

}  // namespace
}  // namespace dambreak
