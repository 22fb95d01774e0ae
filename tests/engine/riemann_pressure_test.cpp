// The Riemann pressure term (Zhang, Hu & Adams 2017, pair_terms.hpp) on one pair of particles,
// against its closed form: 2 P* = p_i + p_j + rho0 c0 beta U, beta = min(1, 3 max(U, 0) / c0),
// U the closing speed; and the interface velocity's pressure jump in the continuity equation.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/kernels/wendland_c2.hpp"
#include "engine/physics/pair_terms.hpp"

namespace dambreak {
namespace {

constexpr double kRho0 = 1000, kC0 = 30, kDx = 0.01, kH = 1.4 * kDx;

PairConstants riemann_constants() {
  PairConstants pc{kH, 4 * kH * kH, 0.01 * kH * kH, 0.1, 0.0};
  pc.eta = 0.1 * kH;
  pc.rho0_c0 = kRho0 * kC0, pc.inv_rho0_c0 = 1 / pc.rho0_c0, pc.inv_c0 = 1 / kC0;
  pc.rho0_g = kRho0 * 9.81;
  return pc;
}

struct Particle {
  double x, y, vx, vy, rho, p;
};

struct PairResult {
  double ax_i, ay_i, drho_i;  // what particle i collects
  double ax_j, ay_j, drho_j;  // and j
};

// Particle i against a store holding j alone.
template <Diffusion kDiffusion, bool kRiemann>
PairResult pair(const Particle& a, const Particle& b) {
  const double m = kRho0 * kDx * kDx;
  double x[] = {b.x}, y[] = {b.y}, vx[] = {b.vx}, vy[] = {b.vy}, rho[] = {b.rho}, pr2[] = {b.p / (b.rho * b.rho)};
  double vol[] = {m / b.rho}, c[] = {kC0}, mass[] = {m};
  const PairSource<double> s{x, y, vx, vy, rho, pr2, vol, c, mass, 1};
  double acc_ax[] = {0}, acc_ay[] = {0}, acc_drho[] = {0};
  const RateAccumulators acc{acc_ax, acc_ay, acc_drho};
  const ParticleI pi{a.x, a.y, a.vx, a.vy, a.rho, a.p / (a.rho * a.rho), kC0, m, m / a.rho};
  LaneSums out;
  add_pair_terms<kDiffusion, true, false, kRiemann>(WendlandC2{kH}, riemann_constants(), pi, s, {0, 1}, out, acc);
  return {out.total_ax(), out.total_ay(), out.total_drho(), acc_ax[0], acc_ay[0], acc_drho[0]};
}

double grad_factor(double r) { return WendlandC2{kH}.grad_factor(r * r); }

TEST(RiemannPressure, ApproachingPairFeelsTheLimitedAcousticPressure) {
  const double r = 0.8 * kDx, closing = 0.5;  // U = 0.5 m/s: beta = 3 U / c0 = 0.05
  const Particle a{0, 0, closing / 2, 0, 1001, 2000}, b{r, 0, -closing / 2, 0, 999, 1000};
  const PairResult got = pair<Diffusion::Off, true>(a, b);
  const double beta = 3 * closing / kC0, m = kRho0 * kDx * kDx;
  const double two_p_star = a.p + b.p + kRho0 * kC0 * beta * closing;
  // a_i = -m_j 2 P* / (rho_i rho_j) grad_i W_ij, grad_i W_ij = f (x_i - x_j)
  const double expected = -m * two_p_star / (a.rho * b.rho) * grad_factor(r) * (a.x - b.x);
  EXPECT_NEAR(got.ax_i, expected, 1e-9 * std::abs(expected));
  EXPECT_LT(got.ax_i, 0);  // pushed apart
  EXPECT_NEAR(got.ax_j, -got.ax_i, 1e-12 * std::abs(expected));  // equal masses: momentum kept
  EXPECT_NEAR(got.ay_i, 0, 1e-12);
}

TEST(RiemannPressure, SeparatingPairFeelsOnlyTheMeanPressureAndTheLimiterSaturates) {
  const double r = 0.8 * kDx, m = kRho0 * kDx * kDx;
  const Particle a{0, 0, -1, 0, 1000, 1500}, b{r, 0, 1, 0, 1000, 500};  // separating: no dissipation
  const double central = -m * (a.p + b.p) / (a.rho * b.rho) * grad_factor(r) * (a.x - b.x);
  EXPECT_NEAR((pair<Diffusion::Off, true>(a, b).ax_i), central, 1e-9 * std::abs(central));
  const double fast = 20;  // 3 U / c0 = 2: beta = 1
  const Particle c{0, 0, fast / 2, 0, 1000, 1500}, d{r, 0, -fast / 2, 0, 1000, 500};
  const double limited = -m * (c.p + d.p + kRho0 * kC0 * fast) / (c.rho * d.rho) * grad_factor(r) * (c.x - d.x);
  EXPECT_NEAR((pair<Diffusion::Off, true>(c, d).ax_i), limited, 1e-9 * std::abs(limited));
}

TEST(RiemannPressure, PressureJumpMovesDensityFromTheHighSideToTheLow) {
  const double r = 0.9 * kDx, m = kRho0 * kDx * kDx;
  const Particle a{0, 0, 0, 0, 1000, 3000}, b{0, r, 0, 0, 1000, 1000};  // at rest, p_i > p_j
  const PairResult got = pair<Diffusion::Riemann, true>(a, b);
  // drho_i = rho_i V_j (p_i - p_j - rho0 g (y_j - y_i)) / (rho0 c0) f r: the jump beyond the hydrostatic one
  const double expected = a.rho * (m / b.rho) * (a.p - b.p - kRho0 * 9.81 * r) / (kRho0 * kC0) * grad_factor(r) * r;
  EXPECT_NEAR(got.drho_i, expected, 1e-9 * std::abs(expected));
  EXPECT_LT(got.drho_i, 0);
  EXPECT_NEAR(got.drho_j, -got.drho_i, 1e-12 * std::abs(expected));  // equal volumes: mass of density kept
  // Without the jump (the walls' pairs) nothing moves at rest; nor does a hydrostatic column.
  EXPECT_DOUBLE_EQ((pair<Diffusion::Off, true>(a, b).drho_i), 0.0);
  const Particle low{0, 0, 0, 0, 1000, 1000 + kRho0 * 9.81 * r};
  EXPECT_NEAR((pair<Diffusion::Riemann, true>(low, b).drho_i), 0.0, 1e-12);
}

}  // namespace
}  // namespace dambreak
