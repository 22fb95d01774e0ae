#pragma once
// Relaxes the water's lattice against walls that cross it (a slope, a polygon's faces) before a
// run, as SPHinXsys packs particles into a body (Zhu, Zhang & Adams 2021, J. Hydrodyn. 33:195):
// each fluid particle moves down the gradient of the kernel sum, r_i -= beta h^2 sum_j V_j
// grad W_ij, among the other fluid particles and fixed points (the wall particles, and the lattice
// continued past the water's free edges so a free surface holds its place), until the sum is
// uniform. Where a face follows the lattice nothing moves; where it crosses the lattice the water
// closes the gaps a cut lattice leaves by the face, which otherwise the run closes by itself, with
// a pressure transient (docs/geometry.md).
#include <cstddef>
#include <functional>
#include <vector>

#include "engine/geometry/point.hpp"
#include "engine/kernels/kernel_kind.hpp"

namespace dambreak {

struct RelaxationSettings {
  double dx = 0;           // the lattice's spacing; each particle's volume is dx^2
  double h = 0;            // smoothing length
  KernelKind kernel = KernelKind::WendlandC2;
  int iterations = 200;
  double beta = 0.2;            // step as a fraction of h^2 times the gradient (stable below about 1.4)
  double max_step = 0.1;        // largest move of one iteration, in spacings
  double max_travel = 1.0;      // farthest a particle may end from where it started, in spacings
};

struct RelaxationReport {
  int iterations = 0;
  std::size_t moved = 0;             // particles moved more than 1e-6 dx in all
  double largest_move = 0;           // [m], over the whole relaxation
  double residual_before = 0;        // root mean square of h |sum_j V_j grad W_ij| over the fluid, before and after
  double residual_after = 0;
};

// Moves `points` (the fluid) in place. `fixed` do not move. A move of point i from -> to that
// `allowed` refuses is not made (a particle never enters a solid, nor leaves its water, nor comes
// nearer a face than the caller allows), nor one that takes it farther than max_travel from its start:
// the relaxation closes gaps of under a spacing, it does not carry water along.
RelaxationReport relax_fill(std::vector<Point>& points, const std::vector<Point>& fixed, const RelaxationSettings& settings,
                            const std::function<bool(std::size_t i, Point from, Point to)>& allowed);

}  // namespace dambreak
