#pragma once
// Sub-particle-scale (SPS) turbulence, Dalrymple & Rogers (2006, Coastal Eng. 53:141), the
// Smagorinsky closure of DualSPHysics' "laminar + SPS" viscosity, added to the laminar term:
//   grad v_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij   (fluid and wall neighbours)
//   S = (grad v + grad v^T) / 2,  |S| = sqrt(2 S:S),  nu_t = (C_s dx)^2 |S|
//   tau / rho = 2 nu_t S - (2/3) nu_t tr(S) I - (2/3) C_I dx^2 |S|^2 I,  C_s = 0.12, C_I = 0.0066
//   a_i += sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij
// Stored per fluid particle as tau / rho^2, in the store's current (cell) order. In 3D (a 3D
// store) the same with the z components: six stresses of a symmetric tensor.
#include "engine/kernels/kernel_kind.hpp"
#include "engine/neighbours/cell_list.hpp"
#include "engine/particles/particle_store.hpp"

namespace dambreak {

struct SpsStress {
  double dx = 0;
  double cs = 0.12, ci = 0.0066;
  Field txx, txy, tyy;  // tau / rho^2 per particle [m^5 / (kg s^2)]
  Field txz, tyz, tzz;  // and its z components (3D)

  // From the current velocities (walls: the velocity the pair terms see).
  void update(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
              const CellList& wall_cells, ThreadTeam* team = nullptr);

 private:
  template <class Kernel>
  void update_with_3d(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                      const CellList& wall_cells, ThreadTeam* team);
  template <class Kernel>
  void update_with(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                   const CellList& wall_cells, ThreadTeam* team);
};

}  // namespace dambreak
