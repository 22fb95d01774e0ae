#pragma once
// Which value each colour of a particle picture stands for. Fixed physical ranges by default, so
// that frames of one run, and runs of one case, read alike at a glance; the frame's own robust
// percentiles on request, for a detail the fixed range would saturate.
#include <string>
#include <vector>

namespace dambreak::api {

enum class ScaleMode { Fixed, Percentile };
// "fixed" or "percentile"; throws std::invalid_argument naming both otherwise.
ScaleMode scale_mode(const std::string& name);

// The case's own scales, from its highest water H, gravity, rest density and sound speed.
struct PhysicalScales {
  double rho_g_h = 1;     // hydrostatic pressure at the foot of the highest water [Pa]
  double wave_speed = 1;  // 2 sqrt(g H), the ideal dry-bed front speed (Ritter) [m/s]
  double rho0 = 1000;     // rest density [kg/m^3]
  double rho_at_h = 1;    // density the Tait law gives at depth H [kg/m^3]
};

struct ColourScale {
  double lo = 0, hi = 1;  // values drawn at the blue and the red end; beyond them the ends saturate
  std::string label;      // the field and its unit, e.g. "p [Pa]"
  double position(double value) const { return hi > lo ? (value - lo) / (hi - lo) : 0.5; }  // 0..1, unclamped
};

// Fixed: p in [0, rho g H], speed in [0, 2 sqrt(gH)], vx and vy in [-2 sqrt(gH), 2 sqrt(gH)], rho in
// [rho0, rho at depth H]. Percentile: the 2nd to the 98th percentile of `values`. Throws
// std::invalid_argument for a field other than p, rho, speed, vx, vy.
ColourScale colour_scale(const std::string& field, ScaleMode mode, const PhysicalScales& scales, std::vector<double> values);

}  // namespace dambreak::api
