#pragma once
// The figures every run reports: what it cost and how far it got. Light on purpose (no Eigen):
// the service's headers, which include httplib.h, read it.
#include <cstddef>

namespace dambreak {

struct RunStats {
  double dx = 0, h = 0;                  // the particle spacing and smoothing length the run used [m]
  std::size_t fluid_particles = 0, wall_particles = 0;
  long steps = 0, rate_evaluations = 0;
  double simulated_time = 0, wall_seconds = 0;
  int threads = 1;                       // OpenMP threads the run used
  double particle_steps_per_second = 0;  // (fluid + wall particles) x steps / wall time
  double dt_min = 0, dt_max = 0;
  double max_density_deviation = 0;      // max |rho / rho0 - 1| over the fluid and the run
  std::size_t particles_lost = 0;
};

}  // namespace dambreak
