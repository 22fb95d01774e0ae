#include "engine/scene/case_cost.hpp"

#include <cmath>

namespace dambreak {

CaseCost estimate_cost(const CaseConfig& c) {
  CaseCost cost;
  const double dx = c.resolution.dx, h = smoothing_length(c);
  for (const auto& w : c.water) cost.particles += std::round((w.x_max - w.x_min) / dx) * std::round(w.depth / dx);
  const bool dynamic = layered_walls(c.schemes.boundary);
  const double layers = dynamic ? std::ceil(2 * h / dx) : 1.0;
  cost.particles += layers * (c.tank.length + 2 * layers * dx + 2 * c.tank.height) / dx;
  for (const auto& o : c.obstacles)
    cost.particles += dynamic ? o.width * o.height / (dx * dx) : 2 * (o.width + o.height) / dx;
  cost.min_steps = std::ceil(c.time.end / acoustic_time_step(c));
  auto samples = [&](const Schedule& s) { return s.every > 0 ? std::floor(c.time.end / s.every) + 1 : static_cast<double>(s.times.size()); };
  double fluid = 0;
  for (const auto& w : c.water) fluid += std::round((w.x_max - w.x_min) / dx) * std::round(w.depth / dx);
  double numbers = 0;
  if (c.outputs.frames) {
    cost.frames = samples(c.outputs.frames->when);
    numbers += cost.frames * fluid * static_cast<double>(c.outputs.frames->fields.size());
  }
  if (c.outputs.front) numbers += 2 * samples(c.outputs.front->when);
  if (c.outputs.gauges) numbers += samples(c.outputs.gauges->when) * (1 + static_cast<double>(c.outputs.gauges->x.size()));
  if (c.outputs.probes) numbers += samples(c.outputs.probes->when) * (1 + static_cast<double>(c.outputs.probes->points.size()));
  if (c.outputs.energy) numbers += 7 * samples(c.outputs.energy->when);
  if (c.outputs.splash) numbers += 2 * samples(c.outputs.splash->when);
  if (c.outputs.runup) numbers += 2 * samples(c.outputs.runup->when);
  if (c.outputs.cavities) numbers += 8 * samples(c.outputs.cavities->when);
  if (c.outputs.wall_pressure) {
    const auto& w = *c.outputs.wall_pressure;
    numbers += samples(w.when) * (1 + static_cast<double>(w.y.size()) * (w.cutoff_hz > 0 ? 2 : 1));
  }
  if (c.validation) numbers += 3 * static_cast<double>(c.validation->times.size()) * (c.validation->x_max - c.validation->x_min) / dx + 2000;
  cost.stored_bytes = 20 * numbers + 4096;
  // Peak RSS of `dambreak bench` on the paper case at 9k, 133k and 521k particles grew by 300
  // bytes a particle (330 with mDBC and SPS). A served job of 1.5 million result numbers (31
  // frames) grew by about 120 bytes a number: recorded (8), as a JSON snapshot (16 and vector
  // slack), as text while stored (25), and the last snapshot still served while the next is built.
  constexpr double kBytesPerParticle = 400, kBytesPerResultNumber = 150, kPerJob = 16.0 * (1 << 20);
  cost.particle_memory_bytes = kBytesPerParticle * cost.particles;
  cost.memory_bytes = cost.particle_memory_bytes + kBytesPerResultNumber * numbers + kPerJob;
  return cost;
}

}  // namespace dambreak
