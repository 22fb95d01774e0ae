#include "engine/physics/no_penetration.hpp"

#include <atomic>
#include <cmath>

#include "engine/parallel/threads.hpp"

namespace dambreak {

namespace {
double speed2(const ParticleStore& f, Eigen::Index i, bool three_d) {
  return f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i] + (three_d ? f.vz[i] * f.vz[i] : 0.0);
}
}  // namespace

NoPenetration::Outcome NoPenetration::apply(ParticleStore& fluid, const ParticleStore& walls, const CellList& wall_cells, const Field& wall_vx,
                                            const Field& wall_vy, ThreadTeam* team) {
  const bool three_d = fluid.three_d();
  const double dx = dx_, first_layer2 = 0.36 * dx * dx;
  const auto n = static_cast<Eigen::Index>(fluid.size());
  if (work_.size() != n) work_.resize(n);
  std::atomic<std::size_t> corrected{0};
  for_each_dealt(team, n, 64, [&](std::int64_t i) {
    work_[i] = 0;
    const double xi = fluid.x[i], yi = fluid.y[i], zi = three_d ? fluid.z[i] : 0.0;
    if (three_d ? !wall_cells.may_reach(xi, yi, zi) : !wall_cells.may_reach(xi, yi)) return;
    const double v2_before = speed2(fluid, i, three_d);
    bool any = false;
    for_each_particle_near(walls, wall_cells, xi, yi, zi, [&](std::int32_t k, double rx, double ry, double rz, double) {
      const double ox = walls.nx[k], oy = walls.ny[k], oz = three_d ? walls.nz[k] : 0.0;
      const double o2 = ox * ox + oy * oy + oz * oz;
      if (!(o2 > 0 && o2 < first_layer2)) return;  // not the first layer, or no wet face
      const double inv = 1.0 / std::sqrt(o2), nx = ox * inv, ny = oy * inv, nz = oz * inv;
      const double dx_ = rx - ox, dy_ = ry - oy, dz_ = rz - oz;  // x_i - q_k
      const double psi = dx_ * nx + dy_ * ny + dz_ * nz;
      if (psi >= 0 || psi < -1.5 * dx) return;  // in front of the face: the flow's own
      const double tx = dx_ - psi * nx, ty = dy_ - psi * ny, tz = dz_ - psi * nz;
      if (tx * tx + ty * ty + tz * tz >= dx * dx) return;  // beyond the face's stretch of this particle
      double un = (fluid.vx[i] - wall_vx[k]) * nx + (fluid.vy[i] - wall_vy[k]) * ny;
      if (three_d) un += fluid.vz[i] * nz;
      if (un >= 0) return;
      fluid.vx[i] -= un * nx, fluid.vy[i] -= un * ny;
      if (three_d) fluid.vz[i] -= un * nz;
      any = true;
    });
    if (!any) return;
    corrected.fetch_add(1, std::memory_order_relaxed);
    work_[i] = 0.5 * fluid.mass[i] * (speed2(fluid, i, three_d) - v2_before);
  });
  return {corrected.load(), work_.sum()};
}

}  // namespace dambreak
