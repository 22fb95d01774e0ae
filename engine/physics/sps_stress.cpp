#include "engine/physics/sps_stress.hpp"

#include <cmath>

#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"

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
// In 3D: d v_a / d x_b, a row a velocity component. Branch-free over j, so that it vectorises:
// beyond the support the gradient is masked to zero, and the self term (dv = 0) adds nothing
// (scalar, with a branch, this pass took 69 % of a 3D laminar + SPS run: measured, docs/three-d.md).
struct Gradient3 {
  double g[3][3] = {};
};
template <class Kernel>
[[gnu::always_inline]] inline void add_gradient(const Kernel& k, const double (&xi)[3], const double (&vi)[3], const ParticleStore& s, IndexRange r,
                                                Gradient3& out) {
  const double support2 = k.support * k.support;
  const double* __restrict x = s.x.data();
  const double* __restrict y = s.y.data();
  const double* __restrict z = s.z.data();
  const double* __restrict vx = s.vx.data();
  const double* __restrict vy = s.vy.data();
  const double* __restrict vz = s.vz.data();
  const double* __restrict vol = s.volume.data();
  double g00 = 0, g01 = 0, g02 = 0, g10 = 0, g11 = 0, g12 = 0, g20 = 0, g21 = 0, g22 = 0;
#pragma omp simd reduction(+ : g00, g01, g02, g10, g11, g12, g20, g21, g22)
  for (std::int32_t j = r.begin; j < r.end; ++j) {
    const double dx = xi[0] - x[j], dy = xi[1] - y[j], dz = xi[2] - z[j], r2 = dx * dx + dy * dy + dz * dz;
    const double f = (r2 < support2 ? 1.0 : 0.0) * k.grad_factor(std::min(r2, support2)) * vol[j];
    const double du = (vx[j] - vi[0]) * f, dv = (vy[j] - vi[1]) * f, dw = (vz[j] - vi[2]) * f;
    g00 += du * dx, g01 += du * dy, g02 += du * dz;
    g10 += dv * dx, g11 += dv * dy, g12 += dv * dz;
    g20 += dw * dx, g21 += dw * dy, g22 += dw * dz;
  }
  const double g[3][3] = {{g00, g01, g02}, {g10, g11, g12}, {g20, g21, g22}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) out.g[a][b] += g[a][b];
}
}  // namespace

// Built for each vector ISA where the build dispatches by CPU, as the rates' pair passes.
template <class Kernel>
DAMBREAK_VECTOR_CLONES void SpsStress::update_with_3d(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                               const CellList& wall_cells, ThreadTeam* team) {
  const auto n = static_cast<Eigen::Index>(fluid.size());
  for (Field* f : {&txx, &txy, &tyy, &txz, &tyz, &tzz})
    if (f->size() != n) f->resize(n);
  const double l2 = (cs * dx) * (cs * dx), iso = 2.0 / 3.0 * ci * dx * dx;
  for_each_dealt(team, n, 64, [&](Eigen::Index i) {
    Gradient3 grad;
    const double xi[3] = {fluid.x[i], fluid.y[i], fluid.z[i]}, vi[3] = {fluid.vx[i], fluid.vy[i], fluid.vz[i]};
    fluid_cells.for_each_neighbour_range(xi[0], xi[1], xi[2], [&](IndexRange r) __attribute__((always_inline)) { add_gradient(k, xi, vi, fluid, r, grad); });
    wall_cells.for_each_neighbour_range(xi[0], xi[1], xi[2], [&](IndexRange r) __attribute__((always_inline)) { add_gradient(k, xi, vi, walls, r, grad); });
    double s[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s[a][b] = 0.5 * (grad.g[a][b] + grad.g[b][a]);
    double s2 = 0;  // |S|^2 = 2 S:S
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s2 += 2.0 * s[a][b] * s[a][b];
    const double nu_t = l2 * std::sqrt(s2), trace = s[0][0] + s[1][1] + s[2][2];
    const double inv_rho = 1.0 / fluid.rho[i], diagonal = -2.0 / 3.0 * nu_t * trace - iso * s2;
    txx[i] = (2 * nu_t * s[0][0] + diagonal) * inv_rho;
    tyy[i] = (2 * nu_t * s[1][1] + diagonal) * inv_rho;
    tzz[i] = (2 * nu_t * s[2][2] + diagonal) * inv_rho;
    txy[i] = 2 * nu_t * s[0][1] * inv_rho, txz[i] = 2 * nu_t * s[0][2] * inv_rho, tyz[i] = 2 * nu_t * s[1][2] * inv_rho;
  });
}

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
  if (fluid.three_d()) with_kernel(kernel, 3, h, [&](const auto& k) { update_with_3d(k, fluid, fluid_cells, walls, wall_cells, team); });
  else with_kernel(kernel, h, [&](const auto& k) { update_with(k, fluid, fluid_cells, walls, wall_cells, team); });
}

}  // namespace dambreak
