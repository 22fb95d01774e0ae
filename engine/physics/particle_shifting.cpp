#include "engine/physics/particle_shifting.hpp"

#include <algorithm>
#include <cmath>

#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"

namespace dambreak {

namespace {
struct ShiftSums {
  double gcx = 0, gcy = 0, div = 0;
  double gcz = 0;  // 3D
};
// Branch-free so the compiler vectorises over j: beyond the support the term is masked to zero,
// and the self term (r = 0) adds nothing to either sum. In 3D (the kernel's dimension) with the z
// components; zi is not read in 2D.
template <class Kernel>
[[gnu::always_inline]] inline void add_neighbours(const Kernel& k, double xi, double yi, double zi, const ParticleStore& s, IndexRange r,
                                                  ShiftSums& out) {
  constexpr bool k3D = Kernel::kDimension == 3;
  const double support2 = k.support * k.support;
  const double* __restrict x = s.x.data();
  const double* __restrict y = s.y.data();
  [[maybe_unused]] const double* __restrict z = k3D ? s.z.data() : nullptr;
  const double* __restrict vol = s.volume.data();
  double gcx = 0, gcy = 0, gcz = 0, div = 0;
#pragma omp simd reduction(+ : gcx, gcy, gcz, div)
  for (std::int32_t j = r.begin; j < r.end; ++j) {
    const double dx = xi - x[j], dy = yi - y[j];
    double r2 = dx * dx + dy * dy, dz = 0;
    if constexpr (k3D) dz = zi - z[j], r2 += dz * dz;
    // The kernel's gradient at r = 2h is zero: clamped to the support, no branch is left to keep
    // the loop from vectorising (with one, it ran scalar and took most of Buchner's run at
    // dx 0.01 m: measured, docs/performance.md).
    const double f = k.grad_factor(std::min(r2, support2)) * vol[j];  // V_j grad_i W_ij = f (x_i - x_j)
    gcx += f * dx, gcy += f * dy, div -= f * r2;
    if constexpr (k3D) gcz += f * dz;
  }
  out.gcx += gcx, out.gcy += gcy, out.div += div;
  if constexpr (k3D) out.gcz += gcz;
}
}  // namespace

// Built for each vector ISA where the build dispatches by CPU, as the rates' pair passes: this is
// a full neighbour pass over fluid and walls every step.
template <class Kernel>
DAMBREAK_VECTOR_CLONES void ParticleShifting::sums(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                            const CellList& wall_cells) {
  const auto n = static_cast<Eigen::Index>(fluid.size());
  constexpr bool k3D = Kernel::kDimension == 3;
  if (gcx_.size() != n) gcx_.resize(n), gcy_.resize(n), div_.resize(n);
  if (k3D && gcz_.size() != n) gcz_.resize(n);
  for_each_dealt(team_, n, 64, [&](Eigen::Index i) {
    ShiftSums s;
    const double x = fluid.x[i], y = fluid.y[i];
    if constexpr (k3D) {
      const double z = fluid.z[i];
      fluid_cells.for_each_neighbour_range(x, y, z, [&](IndexRange r) __attribute__((always_inline)) { add_neighbours(k, x, y, z, fluid, r, s); });
      wall_cells.for_each_neighbour_range(x, y, z, [&](IndexRange r) __attribute__((always_inline)) { add_neighbours(k, x, y, z, walls, r, s); });
      gcz_[i] = s.gcz;
    } else {
      fluid_cells.for_each_neighbour_range(x, y, [&](IndexRange r) __attribute__((always_inline)) { add_neighbours(k, x, y, 0.0, fluid, r, s); });
      wall_cells.for_each_neighbour_range(x, y, [&](IndexRange r) __attribute__((always_inline)) { add_neighbours(k, x, y, 0.0, walls, r, s); });
    }
    gcx_[i] = s.gcx, gcy_[i] = s.gcy, div_[i] = s.div;
  });
}

std::size_t ParticleShifting::apply(double dt, ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                                    const CellList& wall_cells) {
  // The cells of the step's last evaluation: positions moved since by a fraction of h, which
  // only shifts which pairs sit at the edge of the support, where the kernel gradient vanishes.
  const bool three_d = fluid.three_d();
  with_kernel(kernel_, three_d ? 3 : 2, h_, [&](const auto& k) { sums(k, fluid, fluid_cells, walls, wall_cells); });
  std::size_t surface = 0;
  const auto n = static_cast<Eigen::Index>(fluid.size());
  const double surface_below = surface_divergence(three_d);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (div_[i] < surface_below) {
      ++surface;
      continue;
    }
    double speed2 = fluid.vx[i] * fluid.vx[i] + fluid.vy[i] * fluid.vy[i];
    if (three_d) speed2 += fluid.vz[i] * fluid.vz[i];
    const double scale = -kCoefficient * h_ * std::sqrt(speed2) * dt;
    fluid.x[i] += scale * gcx_[i];
    fluid.y[i] += scale * gcy_[i];
    if (three_d) fluid.z[i] += scale * gcz_[i];
  }
  return surface;
}

}  // namespace dambreak
