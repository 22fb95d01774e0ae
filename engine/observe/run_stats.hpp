#pragma once
// The figures every run reports: what it cost and how far it got. Light on purpose (no Eigen):
// the service's headers, which include httplib.h, read it.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace dambreak {

// What the scene builder generated, for the result to say (built in engine/scene/scene_builder.cpp).
struct ScenePart {
  std::string name;  // "water 0", "tank", an obstacle's name or "obstacle k", "gate"
  std::size_t particles = 0;
};
struct SceneSummary {
  bool shaped = false;       // walls laid in rows along polygon outlines; else the rectangles' lattice
  int wall_layers = 0;       // rows of wall particles behind each face
  double wall_spacing = 0;   // [m]
  std::size_t wet_faces = 0; // shaped scenes: the pieces of outline that water can touch
  std::vector<ScenePart> water, walls;
  struct Packing {            // resolution.packing = "relaxed": what the relaxation did
    int iterations = 0;
    std::size_t moved = 0;    // fluid particles moved off the lattice
    double largest_move = 0;  // [m]
    double residual_before = 0, residual_after = 0;  // root mean square of h |sum_j V_j grad W_ij| over the fluid
  };
  std::optional<Packing> packing;
};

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
  // Walls taken from the fluid: fluid particles behind a face stopped from moving deeper
  // (no_penetration.hpp), summed over the steps. 0 on other walls.
  std::size_t no_penetration_corrections = 0;
  // tank.overtopping = "outflow": the water that went over the walls' top and left the run.
  struct Overtopped {
    std::size_t particles = 0;
    double volume = 0;    // its mass over rho0 [m^3] (per metre of width in 2D: m^2)
    double first_t = -1;  // when the first particle left [s]; -1 while none has
  };
  std::optional<Overtopped> overtopped;  // only where the case lets water out
  SceneSummary scene;
};

}  // namespace dambreak
