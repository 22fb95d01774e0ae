#include "engine/physics/no_penetration.hpp"

#include <atomic>
#include <cmath>

#include "engine/parallel/threads.hpp"
#include "engine/physics/pair_terms.hpp"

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
    // Particle i against first-layer particle k's face: false for no first-layer face.
    struct Facing {
      double nx, ny, nz, psi, along;  // the face's unit normal, i's height over it and distance along it
    };
    // Against first-layer particles' faces, or (corners) the corner particles' diagonals.
    auto facing = [&](std::int32_t k, double rx, double ry, double rz, Facing& f, bool corners = false) {
      const double ox = walls.nx[k], oy = walls.ny[k], oz = three_d ? walls.nz[k] : 0.0;
      const double o2 = ox * ox + oy * oy + oz * oz;
      const bool wanted = corners ? o2 >= first_layer2 && o2 < kCornerReach2 * dx * dx : o2 > 0 && o2 < first_layer2;
      if (!wanted) return false;  // not the first layer (not a corner), or no wet face
      const double inv = 1.0 / std::sqrt(o2);
      f.nx = ox * inv, f.ny = oy * inv, f.nz = oz * inv;
      const double dx_ = rx - ox, dy_ = ry - oy, dz_ = rz - oz;  // x_i - q_k
      f.psi = dx_ * f.nx + dy_ * f.ny + dz_ * f.nz;
      const double tx = dx_ - f.psi * f.nx, ty = dy_ - f.psi * f.ny, tz = dz_ - f.psi * f.nz;
      f.along = std::sqrt(tx * tx + ty * ty + tz * tz);
      return true;
    };
    bool in_water = false;  // squarely in front of a face: in the water, whatever else (pair_terms.hpp)
    bool behind_face = false;  // else behind a face, within its stretch: the faces act, not the corners
    for_each_particle_near(walls, wall_cells, xi, yi, zi, [&](std::int32_t k, double rx, double ry, double rz, double) {
      Facing f;
      if (!facing(k, rx, ry, rz, f)) return;
      in_water = in_water || squarely_in_front(f.psi, f.along, dx);
      behind_face = behind_face || (f.psi < 0 && f.psi >= -1.5 * dx && f.along < dx);
    });
    if (in_water) return;
    bool any = false;
    for_each_particle_near(walls, wall_cells, xi, yi, zi, [&](std::int32_t k, double rx, double ry, double rz, double) {
      Facing f;
      if (!facing(k, rx, ry, rz, f, !behind_face)) return;
      const double psi = f.psi, nx = f.nx, ny = f.ny, nz = f.nz;
      if (psi >= 0 || psi < -1.5 * dx) return;  // in front of the face: the flow's own
      if (f.along >= (behind_face ? 1.0 : kCornerAlong) * dx) return;  // beyond the face's stretch of this particle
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
