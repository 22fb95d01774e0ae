#include "engine/physics/sps_stress.hpp"

#include <cmath>

#include "engine/parallel/threads.hpp"

namespace dambreak {

namespace {
struct Gradient {
  double uxx = 0, uxy = 0, uyx = 0, uyy = 0;  // d v_a / d x_b
};
template <class Kernel>
void add_gradient(const Kernel& k, double x, double y, double vx, double vy, const ParticleStore& s, IndexRange r, Gradient& g) {
  const double support2 = k.support * k.support;
  for (std::int32_t j = r.begin; j < r.end; ++j) {
    const double dx = x - s.x[j], dy = y - s.y[j], r2 = dx * dx + dy * dy;
    if (r2 >= support2 || r2 == 0) continue;
    const double f = k.grad_factor(r2) * s.volume[j];  // V_j grad_i W_ij = f (x_i - x_j)
    const double du = s.vx[j] - vx, dv = s.vy[j] - vy;
    g.uxx += du * f * dx, g.uxy += du * f * dy, g.uyx += dv * f * dx, g.uyy += dv * f * dy;
  }
}
}  // namespace

template <class Kernel>
void SpsStress::update_with(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                            const CellList& wall_cells, ThreadTeam* team) {
  const auto n = static_cast<Eigen::Index>(fluid.size());
  if (txx.size() != n) txx.resize(n), txy.resize(n), tyy.resize(n);
  const double l2 = (cs * dx) * (cs * dx), iso = 2.0 / 3.0 * ci * dx * dx;
  for_each_dealt(team, n, 64, [&](Eigen::Index i) {
    Gradient g;
    const double x = fluid.x[i], y = fluid.y[i], vx = fluid.vx[i], vy = fluid.vy[i];
    fluid_cells.for_each_neighbour_range(x, y, [&](IndexRange r) { add_gradient(k, x, y, vx, vy, fluid, r, g); });
    wall_cells.for_each_neighbour_range(x, y, [&](IndexRange r) { add_gradient(k, x, y, vx, vy, walls, r, g); });
    const double sxx = g.uxx, syy = g.uyy, sxy = 0.5 * (g.uxy + g.uyx);
    const double s2 = 2.0 * (sxx * sxx + syy * syy + 2.0 * sxy * sxy);  // |S|^2
    const double nu_t = l2 * std::sqrt(s2), trace = sxx + syy;
    const double inv_rho = 1.0 / fluid.rho[i];  // tau / rho^2 = (tau / rho) / rho
    txx[i] = (2 * nu_t * sxx - 2.0 / 3.0 * nu_t * trace - iso * s2) * inv_rho;
    tyy[i] = (2 * nu_t * syy - 2.0 / 3.0 * nu_t * trace - iso * s2) * inv_rho;
    txy[i] = 2 * nu_t * sxy * inv_rho;
  });
}

void SpsStress::update(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                       const CellList& wall_cells, ThreadTeam* team) {
  with_kernel(kernel, h, [&](const auto& k) { update_with(k, fluid, fluid_cells, walls, wall_cells, team); });
}

}  // namespace dambreak
