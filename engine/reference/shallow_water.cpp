#include "engine/reference/shallow_water.hpp"

#include <cmath>
#include <stdexcept>

namespace dambreak {

DamBreakSolution::DamBreakSolution(double h0, double h1, double x_dam, double gravity)
    : h0_(h0), h1_(h1), x_dam_(x_dam), g_(gravity), c0_(std::sqrt(gravity * h0)) {
  if (!(h0 > 0) || h1 < 0 || h1 >= h0) throw std::invalid_argument("dam break needs 0 <= h1 < h0");
  if (h1 == 0) {
    s_ = 2 * c0_;  // Ritter: the front moves at 2 c0
    return;
  }
  // Bisection on hm in (h1, h0): residual changes sign once.
  auto residual = [&](double hm) {
    return 2 * (c0_ - std::sqrt(g_ * hm)) - (hm - h1_) * std::sqrt(g_ * (hm + h1_) / (2 * hm * h1_));
  };
  double lo = h1_, hi = h0_;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  hm_ = 0.5 * (lo + hi);
  cm_ = std::sqrt(g_ * hm_);
  um_ = 2 * (c0_ - cm_);
  s_ = hm_ * um_ / (hm_ - h1_);
}

double DamBreakSolution::depth(double x, double t) const {
  if (t <= 0) return x <= x_dam_ ? h0_ : h1_;
  const double xi = (x - x_dam_) / t;
  if (xi <= -c0_) return h0_;
  const double fan = (2 * c0_ - xi) * (2 * c0_ - xi) / (9 * g_);
  if (h1_ == 0) return xi < 2 * c0_ ? fan : 0.0;
  if (xi <= um_ - cm_) return fan;
  return xi <= s_ ? hm_ : h1_;
}

double DamBreakSolution::front(double t) const { return x_dam_ + s_ * t; }

InclinedDamBreak::InclinedDamBreak(double h0, double theta, double s_dam, double gravity)
    : h0_(h0), s_dam_(s_dam), g_cos_(gravity * std::cos(theta)), m_(gravity * std::sin(theta)), c0_(std::sqrt(g_cos_ * h0)) {
  if (!(h0 > 0) || !(std::abs(theta) < 0.5 * M_PI)) throw std::invalid_argument("an inclined dam break needs h0 > 0 and |theta| < 90 degrees");
}

double InclinedDamBreak::depth_normal(double s, double t) const {
  if (t <= 0) return s <= s_dam_ ? h0_ : 0.0;
  const double xi = (s - s_dam_ - 0.5 * m_ * t * t) / t;
  if (xi <= -c0_) return h0_;
  return xi < 2 * c0_ ? (2 * c0_ - xi) * (2 * c0_ - xi) / (9 * g_cos_) : 0.0;
}

double InclinedDamBreak::front(double t) const { return s_dam_ + 2 * c0_ * t + 0.5 * m_ * t * t; }

}  // namespace dambreak
