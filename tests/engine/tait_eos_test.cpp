// The Tait equation of state against its own thermodynamics: the internal energy per unit mass
// is the integral of p / rho^2 from rest density, so it is zero at rho0 and its derivative is
// p / rho^2, checked by central differences on the pow-free path (gamma = 7) and the general one.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/physics/tait_eos.hpp"

namespace dambreak {
namespace {

void expect_energy_is_integral_of_pressure(double gamma) {
  const TaitEos eos{1000.0, 30.0, gamma};
  EXPECT_NEAR(eos.internal_energy(1000.0), 0.0, 1e-9) << "gamma " << gamma;
  for (const double rho : {950.0, 990.0, 1000.0, 1013.0, 1080.0}) {
    const double d = 1e-3;
    const double slope = (eos.internal_energy(rho + d) - eos.internal_energy(rho - d)) / (2 * d);
    const double p_over_rho2 = eos.pressure(rho) / (rho * rho);
    EXPECT_NEAR(slope, p_over_rho2, 1e-6 * (1.0 + std::abs(p_over_rho2))) << "gamma " << gamma << ", rho " << rho;
  }
}

TEST(TaitEos, InternalEnergyIsTheIntegralOfPressureOverDensitySquared) {
  expect_energy_is_integral_of_pressure(7.0);   // the paper's exponent: the pow-free path
  expect_energy_is_integral_of_pressure(7.15);  // any other: std::pow
}

// The pow-free path against std::pow's, which an exponent one unit in the last place above 7 takes.
TEST(TaitEos, ThePowFreePathAgreesWithPowToRounding) {
  const TaitEos paper{1000.0, 30.0, 7.0}, general{1000.0, 30.0, std::nextafter(7.0, 8.0)};
  for (const double rho : {900.0, 999.0, 1000.5, 1100.0})
    EXPECT_NEAR(paper.internal_energy(rho), general.internal_energy(rho), 1e-12 * paper.b() / 1000.0) << rho;
}

}  // namespace
}  // namespace dambreak
