#pragma once
// Fickian particle shifting (Lind et al. 2012, JCP 231:1499, in the form of Skillen et al. 2013,
// CMAME 265:163, as DualSPHysics applies it): after each step, particles move down the gradient
// of their concentration C_i = sum_j V_j W_ij,
//   delta r_i = -A h |v_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij,   A = 2,
// which evens out the clumps and voids that a Lagrangian particle set forms where it shears and
// that spoil pressure. Wall particles count in the sums, so the fluid is not drawn into walls.
// At the free surface the concentration falls off by itself, and shifting would spray particles
// outwards: particles whose position divergence div r_i = -sum_j V_j r_ij . grad_i W_ij (2 in a
// full 2D support, 3 in 3D) is below 1.5 (3D: 2.75) are not shifted (DualSPHysics's free-surface
// thresholds, its `shiftingtfs`). In 3D every vector has its z component; a 3D store is shifted in 3D.
// Velocities and densities are not corrected for the move: the shift is a fraction of a
// spacing per step (Skillen et al. show the correction is second order).
#include "engine/kernels/kernel_kind.hpp"
#include "engine/neighbours/cell_list.hpp"
#include "engine/particles/particle_store.hpp"

namespace dambreak {

class ParticleShifting {
 public:
  static constexpr double kCoefficient = 2.0;        // A, Skillen et al. (2013)
  static constexpr double kSurfaceDivergence = 1.5;    // div r below this: free surface, not shifted (2D)
  static constexpr double kSurfaceDivergence3D = 2.75;  // the same in 3D
  static constexpr double surface_divergence(bool three_d) { return three_d ? kSurfaceDivergence3D : kSurfaceDivergence; }

  // Its neighbour sums run on the team's threads (on this one without a team).
  ParticleShifting(KernelKind kernel, double h, ThreadTeam* team = nullptr) : kernel_(kernel), h_(h), team_(team) {}

  // Moves the fluid particles; walls only take part in the sums. The cell lists are those of the
  // last rate evaluation (the store still in their order).
  // Returns how many particles were at the free surface and kept in place.
  std::size_t apply(double dt, ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls, const CellList& wall_cells);

  // grad C and div r of the last apply(), per fluid particle (for tests and diagnostics).
  const Field& grad_cx() const { return gcx_; }
  const Field& grad_cy() const { return gcy_; }
  const Field& grad_cz() const { return gcz_; }  // 3D
  const Field& divergence() const { return div_; }

 private:
  template <class Kernel>
  void sums(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls, const CellList& wall_cells);

  KernelKind kernel_;
  double h_;
  ThreadTeam* team_;
  Field gcx_, gcy_, gcz_, div_;
};

}  // namespace dambreak
