#pragma once
// No-penetration of walls that take their state from the fluid (Adami's and mDBC). Their pressure
// comes from the fluid beside them, so a thin film or a spray particle in tension (p < 0) beside
// a wall meets a wall in tension too, which draws it in: on SPHERIC test 2 in 3D a particle of the
// film on a side wall slid through it at 0.1-0.3 m/s over 240 steps, the contact spring behind
// the face (pair_terms.hpp) too weak against the pull, and left the tank at t = 0.835 s.
// After each step, a fluid particle behind a wall's face that moves deeper loses that normal
// component of its velocity relative to the wall:
//   u_n = (v_i - v_k) . n_k < 0:  v_i -= u_n n_k,
// for each first-layer particle k whose face point q_k = x_k + o_k has (x_i - q_k) . n_k < 0 and
// lies within dx of i along the face, at most 1.5 dx behind it (as the spring in 3D); the spring
// then pushes it back out. A fully inelastic form of the wall bounce of AQUAgpusph (Cercos-Pita
// 2015, Comput. Phys. Commun. 192:295, its ElasticBounce boundary) and of the no-penetration
// correction of DualSPHysics' mDBC (v5.4). It acts behind the face only: the fluid's first row
// keeps half a spacing off it. Acting from a quarter spacing in front (dx/4), it ran 10 times as
// often and moved a depth of the 3D slice dam break (three_d_test.cpp) by 0.008 m; behind it, its
// depths equal those without it to 1e-4 m.
#include "engine/neighbours/cell_list.hpp"
#include "engine/particles/particle_store.hpp"

namespace dambreak {

class ThreadTeam;

class NoPenetration {
 public:
  explicit NoPenetration(double dx) : dx_(dx) {}

  struct Outcome {
    std::size_t corrected = 0;  // fluid particles whose velocity changed
    double work = 0;            // their kinetic energy after less before [J]: the walls' work (< 0 on walls at rest)
  };
  // wall_vx / wall_vy: the walls' own velocities (a 3D wall rests), which the walls' store holds
  // again after a rate evaluation. The cell list is the walls' of the last evaluation.
  Outcome apply(ParticleStore& fluid, const ParticleStore& walls, const CellList& wall_cells, const Field& wall_vx, const Field& wall_vy,
                ThreadTeam* team);

 private:
  double dx_;
  Field work_;  // per fluid particle, summed in index order: the same total on any number of threads
};

}  // namespace dambreak
