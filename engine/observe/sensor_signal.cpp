#include "engine/observe/sensor_signal.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace dambreak {

namespace {

struct Biquad {  // y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]
  double b0, b1, b2, a1, a2;
  void run(std::vector<double>& v) const {
    if (v.empty()) return;
    double x1 = v.front(), x2 = v.front(), y1 = v.front(), y2 = v.front();  // start at rest on the first value
    for (double& s : v) {
      const double y = b0 * s + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
      x2 = x1, x1 = s, y2 = y1, y1 = y;
      s = y;
    }
  }
};

Biquad butterworth(double dt, double fc) {
  const double k = std::tan(std::numbers::pi * fc * dt), q = std::numbers::sqrt2;  // pre-warped
  const double norm = 1.0 / (1.0 + q * k + k * k);
  const double b0 = k * k * norm;
  return {b0, 2 * b0, b0, 2 * (k * k - 1) * norm, (1 - q * k + k * k) * norm};
}

std::vector<double> loads(const std::vector<std::optional<double>>& series) {
  std::vector<double> v(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) v[i] = series[i].value_or(0.0);
  return v;
}

}  // namespace

std::vector<std::optional<double>> low_pass(const std::vector<std::optional<double>>& series, double dt, double cutoff_hz) {
  std::vector<double> v = loads(series);
  const Biquad f = butterworth(dt, cutoff_hz);
  f.run(v);
  std::reverse(v.begin(), v.end());
  f.run(v);
  std::reverse(v.begin(), v.end());
  std::vector<std::optional<double>> out(series.size());
  for (std::size_t i = 0; i < series.size(); ++i)
    if (series[i]) out[i] = v[i];
  return out;
}

std::vector<double> running_mean(const std::vector<std::optional<double>>& series, double dt, double window) {
  const std::vector<double> v = loads(series);
  const auto half = static_cast<std::ptrdiff_t>(std::floor(0.5 * window / dt + 1e-9));
  const auto n = static_cast<std::ptrdiff_t>(v.size());
  std::vector<double> prefix(v.size() + 1, 0.0);
  for (std::size_t i = 0; i < v.size(); ++i) prefix[i + 1] = prefix[i] + v[i];
  std::vector<double> out(v.size());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, i - half), hi = std::min(n - 1, i + half);
    out[static_cast<std::size_t>(i)] = (prefix[static_cast<std::size_t>(hi + 1)] - prefix[static_cast<std::size_t>(lo)]) / static_cast<double>(hi - lo + 1);
  }
  return out;
}

SensorFigures sensor_figures(const std::vector<double>& t, const std::vector<std::optional<double>>& series, double impact_level) {
  SensorFigures f;
  std::size_t first = series.size();
  for (std::size_t i = 0; i < series.size(); ++i) {
    const double p = series[i].value_or(0.0);
    f.peak = std::max(f.peak, p);
    if (first == series.size() && p >= impact_level) first = i, f.impact_t = t[i];
  }
  if (first >= series.size() || t.size() < 2) return f;
  // The running mean counts samples: it needs uniform sampling (`every`), not a list of times.
  const double dt = t[1] - t[0];
  for (std::size_t i = 1; i < t.size(); ++i)
    if (!(dt > 0) || std::abs(t[i] - t[i - 1] - dt) > 1e-6 * dt) {
      f.noise_rms = std::numeric_limits<double>::quiet_NaN();
      return f;
    }
  const std::vector<double> mean = running_mean(series, dt, 0.010);
  double sum = 0;
  for (std::size_t i = first; i < series.size(); ++i) {
    const double d = series[i].value_or(0.0) - mean[i];
    sum += d * d;
  }
  f.noise_rms = std::sqrt(sum / static_cast<double>(series.size() - first));
  return f;
}

}  // namespace dambreak
