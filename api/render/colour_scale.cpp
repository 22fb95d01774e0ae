#include "api/render/colour_scale.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dambreak::api {

ScaleMode scale_mode(const std::string& name) {
  if (name == "fixed") return ScaleMode::Fixed;
  if (name == "percentile") return ScaleMode::Percentile;
  throw std::invalid_argument("unknown colour scale '" + name + "' (fixed, percentile)");
}

namespace {
double percentile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(at));
  const double f = at - static_cast<double>(i);
  return i + 1 < sorted.size() ? sorted[i] * (1 - f) + sorted[i + 1] * f : sorted[i];
}
}  // namespace

ColourScale colour_scale(const std::string& field, ScaleMode mode, const PhysicalScales& s, std::vector<double> values) {
  ColourScale c;
  if (field == "p") c = {0, s.rho_g_h, "p [Pa]"};
  else if (field == "speed") c = {0, s.wave_speed, "speed [m/s]"};
  else if (field == "vx" || field == "vy") c = {-s.wave_speed, s.wave_speed, field + " [m/s]"};
  else if (field == "rho") c = {s.rho0, s.rho_at_h, "rho [kg/m^3]"};
  else throw std::invalid_argument("cannot colour by '" + field + "' (p, rho, speed, vx, vy)");
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());  // NaN breaks the sort
  if (mode == ScaleMode::Percentile && !values.empty()) {
    std::sort(values.begin(), values.end());
    c.lo = percentile(values, 0.02), c.hi = percentile(values, 0.98);
    if (!(c.hi > c.lo)) c.hi = c.lo + std::max(1e-12, std::abs(c.lo) * 1e-6);  // a uniform field: one colour, a readable bar
  }
  return c;
}

}  // namespace dambreak::api
