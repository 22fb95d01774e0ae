#include "engine/physics/modified_boundary.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "engine/parallel/threads.hpp"

namespace dambreak {

namespace {

struct GhostSums {  // the moment matrix, right-hand side and Shepard velocity sums at a ghost node
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double vx = 0, vy = 0;
};

template <class Kernel>
GhostSums sum_at(const Kernel& k, double gx, double gy, const ParticleStore& f, const CellList& cells) {
  GhostSums s;
  const double support2 = k.support * k.support;
  cells.for_each_neighbour_range(gx, gy, [&](IndexRange r) {
    for (std::int32_t j = r.begin; j < r.end; ++j) {
      const double rx = f.x[j] - gx, ry = f.y[j] - gy, r2 = rx * rx + ry * ry;
      if (r2 >= support2) continue;
      const double w = k.w(std::sqrt(r2)), g = -k.grad_factor(r2);  // grad_g W(x_g - x_j) = g (x_j - x_g)
      const double v = f.volume[j], m = f.mass[j], wx = g * rx, wy = g * ry;
      s.a(0, 0) += v * w, s.a(0, 1) += v * rx * w, s.a(0, 2) += v * ry * w;
      s.a(1, 0) += v * wx, s.a(1, 1) += v * rx * wx, s.a(1, 2) += v * ry * wx;
      s.a(2, 0) += v * wy, s.a(2, 1) += v * rx * wy, s.a(2, 2) += v * ry * wy;
      s.b += m * Eigen::Vector3d(w, wx, wy);
      s.vx += v * f.vx[j] * w, s.vy += v * f.vy[j] * w;
    }
  });
  return s;
}

}  // namespace

void ModifiedBoundary::extrapolate(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& fluid_cells,
                                   ParticleStore& walls, const Field& motion_vx, const Field& motion_vy, ThreadTeam* team) const {
  const auto n = static_cast<std::int64_t>(walls.size());
  with_kernel(kernel, h, [&](const auto& k) {
    for_each_dealt(team, n, 64, [&](std::int64_t i) {
      const double ox = walls.nx[i], oy = walls.ny[i], len = std::hypot(ox, oy);
      walls.vx[i] = motion_vx[i], walls.vy[i] = motion_vy[i];
      if (len == 0) {  // no face water can touch
        walls.rho[i] = rho0;
        return;
      }
      const GhostSums s = sum_at(k, walls.x[i] + 2 * ox, walls.y[i] + 2 * oy, fluid, fluid_cells);
      if (!(s.a(0, 0) > 0)) {
        walls.rho[i] = rho0;
        return;
      }
      double rho = s.b(0) / s.a(0, 0);  // Shepard (zeroth order)
      if (std::abs(s.a.determinant()) >= determinant_floor) {
        const Eigen::Vector3d sol = s.a.partialPivLu().solve(s.b);
        rho = sol(0) - 2 * (ox * sol(1) + oy * sol(2));  // x_b - x_g = -2 (ox, oy)
      }
      walls.rho[i] = std::max(rho, rho0);
      // The fluid's velocity at g relative to the wall, mirrored as a ghost particle would be:
      // its normal part reversed (no penetration), its tangential part kept (slip) or reversed
      // (no-slip: v_b = 2 v_wall - v_g).
      const double nx = ox / len, ny = oy / len;
      const double rx = s.vx / s.a(0, 0) - motion_vx[i], ry = s.vy / s.a(0, 0) - motion_vy[i];
      const double vn = rx * nx + ry * ny;
      if (no_slip) walls.vx[i] -= rx, walls.vy[i] -= ry;
      else walls.vx[i] += rx - 2 * vn * nx, walls.vy[i] += ry - 2 * vn * ny;
    });
  });
}

}  // namespace dambreak
