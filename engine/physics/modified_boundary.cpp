#include "engine/physics/modified_boundary.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "engine/parallel/threads.hpp"

namespace dambreak {

namespace {

// The moment matrix, right-hand side and Shepard velocity sums at a ghost node, in D dimensions:
// row 0 the kernel, rows 1..D its gradient; column 0 the value, columns 1..D the offsets.
template <int D>
struct GhostSums {
  Eigen::Matrix<double, D + 1, D + 1> a = Eigen::Matrix<double, D + 1, D + 1>::Zero();
  Eigen::Matrix<double, D + 1, 1> b = Eigen::Matrix<double, D + 1, 1>::Zero();
  double v[3] = {0, 0, 0};
};

template <class Kernel>
GhostSums<Kernel::kDimension> sum_at(const Kernel& k, double gx, double gy, double gz, const ParticleStore& f, const CellList& cells) {
  constexpr int D = Kernel::kDimension;
  GhostSums<D> s;
  const double support2 = k.support * k.support;
  for_each_particle_near(f, cells, gx, gy, gz, [&](std::int32_t j, double rx, double ry, double rz, double r2) {
    if (r2 >= support2) return;
    const double d[3] = {-rx, -ry, -rz};  // x_j - x_g
    const double w = k.w(std::sqrt(r2)), g = -k.grad_factor(r2);  // grad_g W(x_g - x_j) = g (x_j - x_g)
    const double vol = f.volume[j], m = f.mass[j];
    double row[D + 1];  // W and its gradient
    row[0] = w;
    for (int c = 0; c < D; ++c) row[c + 1] = g * d[c];
    for (int r = 0; r <= D; ++r) {
      s.a(r, 0) += vol * row[r];
      for (int c = 0; c < D; ++c) s.a(r, c + 1) += vol * d[c] * row[r];
      s.b(r) += m * row[r];
    }
    s.v[0] += vol * f.vx[j] * w, s.v[1] += vol * f.vy[j] * w;
    if constexpr (D == 3) s.v[2] += vol * f.vz[j] * w;
  });
  return s;
}

// Whether any fluid particle lies within the kernel's support of (x, y, z): a wall particle none
// reaches is read by no pair term, and its state need not be taken from the fluid. (The third
// layer of a wall, 2.5 dx behind its face, has its ghost node deep in the water but no fluid
// particle within 2h = 2.8 dx of itself.)
bool fluid_within(double support2, double x, double y, double z, const ParticleStore& f, const CellList& cells) {
  bool any = false;
  for_each_particle_near(f, cells, x, y, z, [&](std::int32_t, double, double, double, double r2) { any = any || r2 < support2; });
  return any;
}

}  // namespace

void ModifiedBoundary::extrapolate(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& fluid_cells,
                                   ParticleStore& walls, const Field& motion_vx, const Field& motion_vy, ThreadTeam* team) const {
  const auto n = static_cast<std::int64_t>(walls.size());
  with_kernel(kernel, walls.three_d() ? 3 : 2, h, [&](const auto& k) {
    constexpr int D = std::decay_t<decltype(k)>::kDimension;
    for_each_dealt(team, n, 64, [&](std::int64_t i) {
      const double o[3] = {walls.nx[i], walls.ny[i], D == 3 ? walls.nz[i] : 0.0};
      const double len = D == 3 ? std::sqrt(o[0] * o[0] + o[1] * o[1] + o[2] * o[2]) : std::hypot(o[0], o[1]);
      // 3D walls rest (a 3D case has no gate): their own vz is 0.
      walls.vx[i] = motion_vx[i], walls.vy[i] = motion_vy[i];
      if constexpr (D == 3) walls.vz[i] = 0;
      if (len == 0 || !fluid_within(k.support * k.support, walls.x[i], walls.y[i], D == 3 ? walls.z[i] : 0.0, fluid, fluid_cells)) {
        // no face water can touch, or no water near
        walls.rho[i] = rho0;
        return;
      }
      const GhostSums<D> s = sum_at(k, walls.x[i] + 2 * o[0], walls.y[i] + 2 * o[1], D == 3 ? walls.z[i] + 2 * o[2] : 0.0, fluid, fluid_cells);
      if (!(s.a(0, 0) > 0)) {
        walls.rho[i] = rho0;
        return;
      }
      double rho = s.b(0) / s.a(0, 0);  // Shepard (zeroth order)
      if (std::abs(s.a.determinant()) >= determinant_floor) {
        const Eigen::Matrix<double, D + 1, 1> sol = s.a.partialPivLu().solve(s.b);
        double slope = o[0] * sol(1) + o[1] * sol(2);  // x_b - x_g = -2 o
        if constexpr (D == 3) slope += o[2] * sol(3);
        rho = sol(0) - 2 * slope;
      }
      walls.rho[i] = std::max(rho, rho0);
      // The fluid's velocity at g relative to the wall, mirrored as a ghost particle would be:
      // its normal part reversed (no penetration), its tangential part kept (slip) or reversed
      // (no-slip: v_b = 2 v_wall - v_g).
      const double own[3] = {motion_vx[i], motion_vy[i], 0.0};
      const double u[3] = {o[0] / len, o[1] / len, o[2] / len};
      double rel[3] = {0, 0, 0};
      for (int c = 0; c < D; ++c) rel[c] = s.v[c] / s.a(0, 0) - own[c];
      double vn = rel[0] * u[0] + rel[1] * u[1];
      if constexpr (D == 3) vn += rel[2] * u[2];
      double* out[3] = {&walls.vx[i], &walls.vy[i], D == 3 ? &walls.vz[i] : nullptr};
      for (int c = 0; c < D; ++c) *out[c] += no_slip ? -rel[c] : rel[c] - 2 * vn * u[c];
    });
  });
}

}  // namespace dambreak
