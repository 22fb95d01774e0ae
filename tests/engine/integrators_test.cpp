// Order of each integrator on problems with exact answers: a harmonic oscillator
// (x'' = -w^2 x) for positions and velocities, and exponential decay (rho' = -k rho) for density.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/integrators/integrator.hpp"

namespace dambreak {
namespace {

struct Errors {
  double position, velocity, density;
};

// Integrates one period with n steps; with `wobble` the steps alternate between
// (1 - wobble) dt and (1 + wobble) dt, to exercise the variable-step formulas.
Errors integrate(IntegratorKind kind, int n, double wobble = 0) {
  const double w = 2.0, k = 1.5, period = 2 * std::numbers::pi / w;
  ParticleStore s;
  s.add(1.0, 0.0, 1.0, 1.0);
  s.vy[0] = w;  // y = sin(w t)
  ParticleStore* stores[] = {&s};
  const RatesFn rates = [&] {
    s.ax[0] = -w * w * s.x[0];
    s.ay[0] = -w * w * s.y[0];
    s.drho[0] = -k * s.rho[0];
  };
  auto integrator = make_integrator(kind);
  integrator->start(stores, rates);
  const double dt = period / n;
  double t = 0;
  for (int i = 0; i < n; ++i) {
    const double step = dt * (1 + (i % 2 == 0 ? -wobble : wobble));
    integrator->step(step, stores, rates);
    t += step;
  }
  return {std::hypot(s.x[0] - std::cos(w * t), s.y[0] - std::sin(w * t)),
          std::hypot(s.vx[0] + w * std::sin(w * t), s.vy[0] - w * std::cos(w * t)),
          std::abs(s.rho[0] - std::exp(-k * t))};
}

struct Orders {
  double position, velocity, density;
};
Orders observed_orders(IntegratorKind kind, double wobble) {
  const Errors coarse = integrate(kind, 200, wobble), fine = integrate(kind, 400, wobble);
  EXPECT_LT(fine.position, 1e-3);
  return {std::log2(coarse.position / fine.position), std::log2(coarse.velocity / fine.velocity),
          std::log2(coarse.density / fine.density)};
}

// Beeman's position formula is third order on the oscillator (measured 3.00), its velocity
// and density second (2.00 and 2.23); SPHysics's variant, which moves particles with the predicted
// velocity, would be first order in position.
TEST(Integrators, BeemanOrders) {
  const Orders o = observed_orders(IntegratorKind::Beeman, 0.0);
  EXPECT_NEAR(o.position, 3.0, 0.15);
  EXPECT_NEAR(o.velocity, 2.0, 0.15);
  EXPECT_GT(o.density, 1.85);  // measured 2.23
}
// Alternating steps of 0.7 dt and 1.3 dt: the variable-step coefficients keep the orders
// (measured 3.00 and 1.79: the error constant changes with the step pattern at these n).
TEST(Integrators, BeemanKeepsOrderWithVaryingSteps) {
  const Orders o = observed_orders(IntegratorKind::Beeman, 0.3);
  EXPECT_GT(o.position, 2.8);
  EXPECT_GT(o.velocity, 1.7);
  EXPECT_GT(o.density, 1.7);
}
TEST(Integrators, SymplecticIsSecondOrder) {
  const Orders o = observed_orders(IntegratorKind::Symplectic, 0.0);
  EXPECT_NEAR(o.position, 2.0, 0.15);
  EXPECT_NEAR(o.velocity, 2.0, 0.15);
  EXPECT_NEAR(o.density, 2.0, 0.15);
}

TEST(Integrators, SymplecticConservesOscillatorEnergyOverManyPeriods) {
  // 50 periods: a symplectic scheme's energy error stays bounded instead of drifting.
  const double w = 2.0, dt = 2 * std::numbers::pi / w / 100;
  ParticleStore s;
  s.add(1.0, 0.0, 1.0, 1.0);
  ParticleStore* stores[] = {&s};
  const RatesFn rates = [&] { s.ax[0] = -w * w * s.x[0], s.ay[0] = 0, s.drho[0] = 0; };
  auto integrator = make_integrator(IntegratorKind::Symplectic);
  integrator->start(stores, rates);
  double worst = 0;
  for (int i = 0; i < 5000; ++i) {
    integrator->step(dt, stores, rates);
    const double e = 0.5 * s.vx[0] * s.vx[0] + 0.5 * w * w * s.x[0] * s.x[0];
    worst = std::max(worst, std::abs(e / (0.5 * w * w) - 1));
  }
  EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace dambreak
