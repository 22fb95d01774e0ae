#include "engine/cost/case_cost.hpp"

#include <cmath>

#include "engine/observe/output_table.hpp"

namespace dambreak {

CaseCost estimate_cost(const CaseConfig& c) {
  CaseCost cost;
  const double dx = c.resolution.dx, h = smoothing_length(c);
  cost.particles = fluid_particle_count(c);
  const bool dynamic = layered_walls(c.schemes.boundary);
  const double layers = dynamic ? std::ceil(2 * h / dx) : 1.0;
  if (c.dimension == 3) {  // the box's five faces, each `layers` thick, and the obstacles' volumes
    const double t = layers * dx, L = c.tank.length + 2 * t, W = c.tank.width + 2 * t, H = c.tank.height;
    cost.particles += layers * (L * W + 2 * (L + W) * H) / (dx * dx);
    for (const auto& o : c.obstacles) {
      const double width = o.z_min == 0 && o.z_max == 0 ? c.tank.width : o.z_max - o.z_min;
      cost.particles += o.width * o.height * width / (dx * dx * dx);
    }
  } else {
    cost.particles += layers * (c.tank.length + 2 * layers * dx + 2 * c.tank.height) / dx;
    for (const auto& o : c.obstacles)
      cost.particles += dynamic ? o.width * o.height / (dx * dx) : 2 * (o.width + o.height) / dx;
  }
  cost.min_steps = std::ceil(c.time.end / acoustic_time_step(c));
  double numbers = 0;  // the numbers the result keeps, by the output table
  for (const OutputSpec& o : output_table())
    if (o.requested(c)) numbers += o.stored_numbers(c);
  if (c.outputs.frames) cost.frames = samples(c, c.outputs.frames->when);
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
