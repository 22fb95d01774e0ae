#pragma once
// Samplers that read the particle state without changing it: kernel-interpolated pressure at
// probe points, the fluid's energy, and particle frames.
#include <optional>
#include <string>
#include <vector>

#include "engine/neighbours/cell_list.hpp"
#include "engine/particles/particle_store.hpp"
#include "engine/physics/tait_eos.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

// Pressure at a point, p = sum_j p_j W_j V_j / sum_j W_j V_j over the fluid (Shepard-normalised
// interpolation). Dry (nullopt) when the water covers less than `min_coverage` of the kernel:
// sum_j W_j V_j < min_coverage (1 inside the water, about 1/2 at a wall or the free surface).
std::optional<double> probe_pressure(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& cells,
                                     Point3 at, double min_coverage = 0.2);  // z read in 3D only

// Pressure on a wall sensor of finite diameter, centred at `at` and lying on its face: the mean of
// point readings spread evenly over it (one point for diameter 0; along the face's line in 2D, over
// a disc in the face's plane in 3D), where a dry point loads the sensor with zero. On the face a
// point reads the fluid's pressure extrapolated to it (extrapolated_boundary.hpp), whatever the
// walls; inside the water, the Shepard mean above. Dry (nullopt) when every point is dry: the
// fluid covers less than `min_coverage` of it.
struct SensorSite {
  SensorPlacement placement = SensorPlacement::Face;
  Point3 at;
  double diameter = 0;
  Point3 along{0, 1};  // a unit direction the sensor's face lies along (a side wall's: up)
  Point3 across{};     // 3D: the face's second unit tangent, which makes the sensor a disc
};
std::optional<double> sensor_pressure(KernelKind kernel, double h, double gravity, const ParticleStore& fluid, const CellList& cells,
                                      const SensorSite& site, double min_coverage = 0.2);

// The water level on the vertical line at (x, z) (z read in 3D only), by the rule of DualSPHysics'
// water-level gauges (JGaugeSwl, DualSPHysics 5.4): walking up from the floor every `step` to
// `top`, the first height where the fluid's kernel coverage sum_j V_j W falls below `level` after
// standing above it, interpolated linearly between the two points; 0 where it never stands above.
// DualSPHysics takes level 0.5 in 3D (0.4 in 2D) and step dp/2. Unlike the column depth of the
// gauges output (free_surface.hpp) it does not read the top particle of a rough surface.
double kernel_water_level(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& cells, double x, double z, double top,
                          double step, double level);

struct EnergySample {
  double t = 0, kinetic = 0, potential = 0, internal = 0;
  double wall_work = 0;  // work done on the fluid by the wall forces since t = 0
  double outflow = 0;    // energy the water that went over the walls took out of the run since t = 0
  double total() const { return kinetic + potential + internal; }
};
// Kinetic sum m v^2/2, potential sum m g y, internal sum m e(rho) (Tait, zero at rho0).
EnergySample fluid_energy(const ParticleStore& fluid, const TaitEos& eos, double gravity, double t);
// Adds particle i's terms of that sum to e.
void add_particle_energy(EnergySample& e, const ParticleStore& fluid, Eigen::Index i, const TaitEos& eos, double gravity);

struct Frame {
  double t = 0;
  std::vector<std::string> fields;
  std::vector<std::vector<double>> values;  // values[f][particle], particles in creation order
};
Frame capture_frame(const ParticleStore& fluid, const std::vector<std::string>& fields, double t);

}  // namespace dambreak
