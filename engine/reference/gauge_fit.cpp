// A simulated depth series against a measured one (gauge_fit.hpp).
#include "engine/reference/gauge_fit.hpp"

#include <algorithm>
#include <cmath>

namespace dambreak {

namespace {
// Where a series first rises `rise` above `initial`, interpolated between samples; NaN if never.
double first_rise(const std::vector<FrontPoint>& s, double initial, double rise) {
  const double level = initial + rise;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k].z_star < level) continue;
    if (k == 0) return s[0].t_star;
    const FrontPoint a = s[k - 1], b = s[k];
    return a.t_star + (b.t_star - a.t_star) * (level - a.z_star) / (b.z_star - a.z_star);
  }
  return NAN;
}

double interpolate(const std::vector<FrontPoint>& s, double t) {
  const auto after = std::lower_bound(s.begin(), s.end(), t, [](const FrontPoint& p, double v) { return p.t_star < v; });
  if (after == s.begin()) return after->z_star;
  if (after == s.end()) return s.back().z_star;
  const FrontPoint a = *(after - 1), b = *after;
  return b.t_star == a.t_star ? b.z_star : a.z_star + (b.z_star - a.z_star) * (t - a.t_star) / (b.t_star - a.t_star);
}
}  // namespace

GaugeFit compare_gauge(const DepthGauge& gauge, const std::vector<FrontPoint>& simulated, double initial_depth, double until) {
  GaugeFit f;
  if (simulated.size() < 2) return f;
  const double covered = std::min(until, simulated.back().t_star);
  double sum = 0;
  f.arrival_exp = INFINITY;
  for (const FrontPoint& p : gauge.data) {
    if (p.z_star >= initial_depth + kArrivalRise) f.arrival_exp = std::min(f.arrival_exp, p.t_star);
    if (p.t_star > covered) continue;
    const double d = interpolate(simulated, p.t_star) - p.z_star;
    sum += d * d, ++f.points;
  }
  if (!std::isfinite(f.arrival_exp)) f.arrival_exp = NAN;
  f.rms_depth = f.points > 0 ? std::sqrt(sum / f.points) : NAN;
  f.arrival_sim = first_rise(simulated, initial_depth, kArrivalRise);
  return f;
}

}  // namespace dambreak
