#include "engine/scene/case_cost.hpp"

#include <cmath>

namespace dambreak {

CaseCost estimate_cost(const CaseConfig& c) {
  CaseCost cost;
  const double dx = c.resolution.dx, h = smoothing_length(c);
  for (const auto& w : c.water) cost.particles += std::round((w.x_max - w.x_min) / dx) * std::round(w.depth / dx);
  const bool dynamic = c.schemes.boundary == BoundaryKind::Dynamic;
  const double layers = dynamic ? std::ceil(2 * h / dx) : 1.0;
  cost.particles += layers * (c.tank.length + 2 * layers * dx + 2 * c.tank.height) / dx;
  for (const auto& o : c.obstacles)
    cost.particles += dynamic ? o.width * o.height / (dx * dx) : 2 * (o.width + o.height) / dx;
  cost.min_steps = std::ceil(c.time.end * sound_speed(c) / (c.time.cfl * h));
  if (c.outputs.frames) {
    const Schedule& s = c.outputs.frames->when;
    cost.frames = s.every > 0 ? std::floor(c.time.end / s.every) + 1 : static_cast<double>(s.times.size());
  }
  return cost;
}

}  // namespace dambreak
