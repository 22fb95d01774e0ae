#include "engine/reference/buchner.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dambreak {

std::span<const FrontPoint> buchner_p1() {
  static constexpr FrontPoint data[] = {{2.02512,-0.01792}, {2.06281,0.02087}, {2.12405,-0.02169}, {2.16801,0.01112}, {2.24966,-0.02026}, {2.27165,0.01033}, {2.42553,-0.01511}, {2.47263,0.07666}, {2.49148,0.15352}, {2.55271,0.26544}, {2.61552,0.37138}, {2.62337,0.46317}, {2.65007,0.56241}, {2.67205,0.60494}, {2.68932,0.66239}, {2.77411,0.68698}, {2.83535,0.67203}, {2.90287,0.66081}, {2.96097,0.64586}, {3.02221,0.64285}, {3.02535,0.60106}, {3.13212,0.57862}, {3.19336,0.56367}, {3.23105,0.54574}, {3.36765,0.54121}, {3.51996,0.54487}, {3.67856,0.54108}, {3.90467,0.54396}, {4.06012,0.55584}, {4.22342,0.55801}, {4.35532,0.55497}, {4.45267,0.55119}, {4.57044,0.54293}, {4.71961,0.53765}, {4.81696,0.51746}, {4.91745,0.51293}, {5.03836,0.51438}, {5.15926,0.51358}, {5.30372,0.5262}, {5.34141,0.54335}, {5.44504,0.54928}, {5.53454,0.56939}, {5.58636,0.58802}, {5.61463,0.60741}, {5.69157,0.6335}, {5.74966,0.65586}, {5.78107,0.67451}, {5.78735,0.69092}, {5.80619,0.71554}, {5.81404,0.83196}, {5.81561,0.7424}, {5.82503,0.76479}, {5.83288,0.87672}, {5.83603,0.85956}, {5.869,0.83939}, {5.88156,0.7976}, {5.90354,0.76475}, {5.92082,0.72445}, {5.93652,0.67892}, {5.96792,0.64756}, {6.04172,0.60947}, {6.05114,0.57887}, {6.10296,0.55721}, {6.15007,0.54301}, {6.2223,0.55641}, {6.28039,0.58101}, {6.31494,0.60562}, {6.31965,0.61831}, {6.36048,0.56232}, {6.3699,0.59441}, {6.38874,0.54589}, {6.41072,0.51901}, {6.42328,0.49662}, {6.5175,0.48539}, {6.56146,0.4682}, {6.6227,0.49206}, {6.6541,0.50249}, {6.70749,0.52187}, {6.74204,0.53902}, {6.75774,0.47633}, {6.77187,0.54797}, {6.79385,0.51139}, {6.8127,0.47257}, {6.88022,0.41732}, {6.88807,0.45762}, {6.91162,0.43223}, {6.93517,0.40461}, {7.00112,0.43817}, {7.02467,0.44786}, {7.06079,0.46799}, {7.10947,0.4926}, {7.12674,0.50453}, {7.14715,0.45228}, {7.15814,0.47616}, {7.18327,0.43958}, {7.23194,0.43732}, {7.25707,0.41641}, {7.29946,0.41565}};
  return data;
}

std::span<const FrontPoint> buchner_p2() {
  static constexpr FrontPoint data[] = {{3.06662,-0.009371}, {3.10965,0.006076}, {3.17904,-0.015926}, {3.29146,0.002483}, {3.3789,-0.018927}, {3.49688,-0.000817}, {3.60514,-0.010937}, {3.79251,0.015187}, {3.82998,-0.007999}, {4.01041,0.019612}, {4.02568,-0.002976}, {4.21582,0.019284}, {4.28522,0.004712}, {4.37405,0.028473}, {4.47536,0.024595}, {4.64885,0.043589}, {4.77932,0.081013}, {4.86676,0.103586}, {4.9889,0.133583}, {5.1263,0.167738}, {5.20541,0.182882}, {5.24566,0.195357}, {5.31922,0.218229}, {5.46912,0.22415}, {5.59126,0.235722}, {5.69674,0.224116}, {5.73838,0.174779}, {5.74115,0.194392}, {5.81055,0.156046}, {5.85496,0.141181}, {5.88272,0.114431}, {5.88966,0.154548}, {6.00208,0.091827}, {6.0118,0.067755}, {6.07425,0.057641}, {6.15892,0.033557}, {6.26718,0.020466}, {6.34351,0.003218}, {6.49757,0.012705}, {6.57252,0.005561}, {6.65441,0.01179}, {6.76544,0.005235}, {6.90978,0.010563}, {6.9542,0.002236}, {7.06523,0.00846}, {7.30951,0.000994}, {7.52047,0.011364}};
  return data;
}

const BuchnerSensor& buchner_sensor_p1() {
  static const BuchnerSensor s{"P1", 0.16, buchner_p1(), 0.3, 3.5, 3.0, 5.0};
  return s;
}

const BuchnerSensor& buchner_sensor_p2() {
  static const BuchnerSensor s{"P2", 0.584, buchner_p2(), 0.1, 7.0, 4.5, 6.5};
  return s;
}

namespace {
double interpolate(const std::vector<FrontPoint>& s, double t) {
  auto hi = std::lower_bound(s.begin(), s.end(), t, [](const FrontPoint& p, double v) { return p.t_star < v; });
  if (hi == s.begin()) return hi->z_star;
  if (hi == s.end()) return s.back().z_star;
  const auto lo = std::prev(hi);
  const double w = hi->t_star > lo->t_star ? (t - lo->t_star) / (hi->t_star - lo->t_star) : 0.0;
  return lo->z_star + w * (hi->z_star - lo->z_star);
}
struct ImpactAndPeak {
  double impact = NAN, peak = 0, peak_t = NAN;
};
template <class Range>
ImpactAndPeak impact_and_peak(const BuchnerSensor& sensor, const Range& r) {
  ImpactAndPeak out;
  for (const FrontPoint& p : r) {
    if (std::isnan(out.impact) && p.z_star > sensor.level) out.impact = p.t_star;
    if (p.t_star < sensor.peak_until && p.z_star > out.peak) out.peak = p.z_star, out.peak_t = p.t_star;
  }
  return out;
}
// Time average of the piecewise-linear series over [t0, t1] (trapezoids on a grid of n intervals).
double mean_of(const std::vector<FrontPoint>& s, double t0, double t1, int n) {
  if (s.empty()) return NAN;
  double sum = 0;
  for (int k = 0; k <= n; ++k) sum += (k == 0 || k == n ? 0.5 : 1.0) * interpolate(s, t0 + (t1 - t0) * k / n);
  return sum / n;
}
template <class Range>
double mean_over(const Range& r, double t0, double t1) {
  const std::vector<FrontPoint> s(std::begin(r), std::end(r));
  return !s.empty() && s.back().t_star >= t1 ? mean_of(s, t0, t1, 2000) : NAN;  // no mean of a window the run did not reach
}
// The first sample time from which the series' mean over the next `window` exceeds `level`.
template <class Range>
double sustained_rise(const Range& r, double level, double window) {
  const std::vector<FrontPoint> s(std::begin(r), std::end(r));
  for (const FrontPoint& p : s)
    if (p.t_star + window <= s.back().t_star && mean_of(s, p.t_star, p.t_star + window, 40) > level) return p.t_star;
  return NAN;
}
}  // namespace

PressureFit compare_pressure(const BuchnerSensor& sensor, const std::vector<FrontPoint>& sim) {
  PressureFit fit;
  if (sim.size() < 2) return fit;
  double sum = 0;
  for (const FrontPoint& e : sensor.data) {
    if (e.t_star < sim.front().t_star || e.t_star > sim.back().t_star) continue;
    const double d = interpolate(sim, e.t_star) - e.z_star;
    sum += d * d;
    ++fit.points;
  }
  fit.rms_dp = fit.points > 0 ? std::sqrt(sum / fit.points) : INFINITY;
  const ImpactAndPeak s = impact_and_peak(sensor, sim), e = impact_and_peak(sensor, sensor.data);
  fit.impact_sim = s.impact, fit.peak_sim = s.peak, fit.peak_T_sim = s.peak_t;
  fit.impact_exp = e.impact, fit.peak_exp = e.peak, fit.peak_T_exp = e.peak_t;
  fit.rise_sim = sustained_rise(sim, sensor.level, 0.04);
  fit.rise_exp = sustained_rise(sensor.data, sensor.level, 0.04);
  fit.mean_sim = mean_over(sim, sensor.mean_from, sensor.mean_to);
  fit.mean_exp = mean_over(sensor.data, sensor.mean_from, sensor.mean_to);
  fit.lowest_after_impact_sim = INFINITY;
  for (const FrontPoint& p : sim)
    if (p.t_star >= fit.impact_sim) fit.lowest_after_impact_sim = std::min(fit.lowest_after_impact_sim, p.z_star);
  if (std::isnan(fit.impact_sim)) fit.lowest_after_impact_sim = NAN;
  return fit;
}

std::span<const WallLoadReference> decourcy_wall_load() {
  static constexpr WallLoadReference data[] = {{0.006, 1.119, 0.941}, {0.030, 1.037, 0.879}, {0.060, 0.888, 0.795}, {0.160, 0.251, 0.410}};
  return data;
}

namespace {
struct RiseAndPeak {
  double rise_T = NAN, peak = NAN, peak_T = NAN, lowest = NAN;
};
template <class Range>
RiseAndPeak rise_and_peak(const Range& r) {
  constexpr double kLevel = 0.3, kPeakWindow = 0.3;
  RiseAndPeak out;
  for (const FrontPoint& p : r) {
    if (std::isnan(out.rise_T) && p.z_star > kLevel) out.rise_T = p.t_star;
    if (std::isnan(out.rise_T)) continue;
    if (p.t_star <= out.rise_T + kPeakWindow && !(p.z_star <= out.peak)) out.peak = p.z_star, out.peak_T = p.t_star;
    out.lowest = std::isnan(out.lowest) ? p.z_star : std::min(out.lowest, p.z_star);
  }
  return out;
}
}  // namespace

ImpactLoadFit compare_impact_load(std::size_t sensor, const std::vector<FrontPoint>& sim) {
  const std::span<const FrontPoint> ref = decourcy_series(sensor);
  const std::vector<FrontPoint> ref_series(ref.begin(), ref.end());
  ImpactLoadFit f;
  f.y = decourcy_wall_load()[sensor].y;
  f.mean_ref = mean_over(ref, 3.0, 5.0), f.mean_sim = mean_over(sim, 3.0, 5.0);
  const RiseAndPeak r = rise_and_peak(ref), s = rise_and_peak(sim);
  f.rise_T_ref = r.rise_T, f.peak_ref = r.peak, f.peak_T_ref = r.peak_T;
  f.rise_T_sim = s.rise_T, f.peak_sim = s.peak, f.peak_T_sim = s.peak_T, f.lowest_sim = s.lowest;
  double sum = 0;
  int n = 0;
  for (const FrontPoint& p : sim)
    if (p.t_star >= 2.4 && p.t_star <= 5.0) sum += std::pow(p.z_star - interpolate(ref_series, p.t_star), 2), ++n;
  if (n > 0 && !sim.empty() && sim.back().t_star >= 5.0) f.rms = std::sqrt(sum / n);
  return f;
}

WallLoadComparison compare_wall_load(const WallLoadReference& reference, const std::vector<FrontPoint>& sim) {
  WallLoadComparison c{reference.y, NAN, NAN, reference.mean_T3_4, reference.mean_T4_5};
  if (sim.size() < 2 || sim.back().t_star < 5.0) return c;  // the run ended before the windows did
  c.sim_T3_4 = mean_of(sim, 3.0, 4.0, 2000);
  c.sim_T4_5 = mean_of(sim, 4.0, 5.0, 2000);
  return c;
}

}  // namespace dambreak
