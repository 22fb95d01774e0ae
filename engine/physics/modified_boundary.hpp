#pragma once
// Modified dynamic boundary conditions (mDBC; English, Dominguez, Vacondio, Crespo, Stansby,
// Lind, Chiapponi & Gomez-Gesteira 2022, Comp. Part. Mech. 9:1-15). Each wall particle b takes
// the state of the fluid at its ghost node g, mirrored across the wall face (in 3D the same with
// z: a 4 x 4 system, and the velocity mirrored with vz; a 3D wall rests):
//   density: first-order kernel-corrected interpolation at g (Liu & Liu 2006),
//     [ sum V W      sum V dx W      sum V dy W    ] [rho_g    ]   [ sum m W    ]
//     [ sum V W,x    sum V dx W,x    sum V dy W,x  ] [rho_g,x  ] = [ sum m W,x  ]   dx = x_j - x_g
//     [ sum V W,y    sum V dx W,y    sum V dy W,y  ] [rho_g,y  ]   [ sum m W,y  ]
//     rho_b = rho_g + (x_b - x_g) . grad rho_g; the Shepard value sum m W / sum V W where the
//     matrix is near singular (|det| < 1e-3, as DualSPHysics), rho0 where no fluid is near g, or none within the support of b (then no pair term reads b);
//     never below rho0 (walls do not pull on the fluid);
//   velocity, for the pair terms only: the wall's own normal motion, and the fluid's tangential
//     velocity at g (slip) or its mirror image (no-slip, the wall's velocity at the face).
// The kinematic velocity the integrator moves walls with is passed in and left untouched.
#include "engine/kernels/kernel_kind.hpp"
#include "engine/neighbours/cell_list.hpp"
#include "engine/particles/particle_store.hpp"

namespace dambreak {

struct ModifiedBoundary {
  bool no_slip = false;
  double rho0 = 1000;
  double determinant_floor = 1e-3;

  // Sets walls.rho and walls.vx, walls.vy (and vz in 3D: the velocity the pair terms see) from the fluid;
  // motion_vx, motion_vy are the walls' own velocities. fluid.volume must be current.
  void extrapolate(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& fluid_cells,
                   ParticleStore& walls, const Field& motion_vx, const Field& motion_vy, ThreadTeam* team = nullptr) const;
};

}  // namespace dambreak
