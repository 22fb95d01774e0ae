// Fickian particle shifting (Lind et al. 2012; Skillen et al. 2013): measured against what it
// must do without reference to any run: on a perfect lattice it moves nothing, on a disordered
// block it evens the concentration out, and it never moves free-surface particles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "engine/physics/particle_shifting.hpp"

namespace dambreak {
namespace {

constexpr double kDx = 0.01, kH = 1.4 * kDx;

// A 30 x 30 block of water particles moving at 1 m/s, each displaced by up to `jitter` dx.
ParticleStore block(double jitter, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-jitter * kDx, jitter * kDx);
  std::vector<NewParticle> ps;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j) ps.push_back({(i + 0.5) * kDx + u(gen), (j + 0.5) * kDx + u(gen), 1000.0, 1000.0 * kDx * kDx, 1.0, 0.0});
  ParticleStore s;
  s.assign(ps);
  s.volume = s.mass / s.rho;
  return s;
}

struct Shifted {
  double interior_rms_grad_c = 0;  // RMS |grad C| over particles 3h clear of the block's edge
  double surface_moved = 0;        // largest move of a particle flagged as free surface
  std::size_t surface = 0;
};

Shifted shift(ParticleStore& s, int times) {
  const CellGrid grid = CellGrid::covering(-0.05, -0.05, 0.35, 0.35, 2 * kH);
  CellList cells(grid), wall_cells(grid);
  ParticleStore walls;
  wall_cells.rebuild(walls);
  ParticleShifting shifting(KernelKind::WendlandC2, kH);
  Shifted out;
  const double dt = 0.1 * kH / 1.0;  // |v| dt = 0.1 h
  for (int k = 0; k < times; ++k) {
    cells.rebuild(s);
    const Field x0 = s.x, y0 = s.y;
    out.surface = shifting.apply(dt, s, cells, walls, wall_cells);
    for (Eigen::Index i = 0; i < s.x.size(); ++i)
      if (shifting.divergence()[i] < ParticleShifting::kSurfaceDivergence)
        out.surface_moved = std::max(out.surface_moved, std::hypot(s.x[i] - x0[i], s.y[i] - y0[i]));
  }
  cells.rebuild(s);
  shifting.apply(0.0, s, cells, walls, wall_cells);  // dt = 0: measures without moving
  double sum = 0;
  int n = 0;
  for (Eigen::Index i = 0; i < s.x.size(); ++i)
    if (std::min({s.x[i], s.y[i], 0.3 - s.x[i], 0.3 - s.y[i]}) > 3 * kH)
      sum += shifting.grad_cx()[i] * shifting.grad_cx()[i] + shifting.grad_cy()[i] * shifting.grad_cy()[i], ++n;
  out.interior_rms_grad_c = std::sqrt(sum / n);
  return out;
}

TEST(ParticleShifting, LeavesAPerfectLatticeInPlace) {
  ParticleStore s = block(0.0, 1);
  CellList(CellGrid::covering(-0.05, -0.05, 0.35, 0.35, 2 * kH)).rebuild(s);  // into cell order, as shift() leaves it
  const Field x0 = s.x, y0 = s.y;
  const Shifted r = shift(s, 1);
  EXPECT_LT(r.interior_rms_grad_c, 1e-9);
  for (Eigen::Index i = 0; i < s.x.size(); ++i)
    if (std::min({x0[i], y0[i], 0.3 - x0[i], 0.3 - y0[i]}) > 3 * kH) EXPECT_LT(std::hypot(s.x[i] - x0[i], s.y[i] - y0[i]), 1e-12);
}

TEST(ParticleShifting, EvensOutADisorderedBlockAndKeepsItsSurface) {
  ParticleStore before = block(0.25, 7), after = before;
  const double disorder = shift(before, 0).interior_rms_grad_c;
  const Shifted r = shift(after, 20);
  std::printf("RMS |grad C| in the block: %.3g 1/m before, %.3g after 20 shifts; %zu surface particles kept\n", disorder,
              r.interior_rms_grad_c, r.surface);
  EXPECT_GT(disorder, 1.0);  // [1/m]: a quarter-spacing jitter
  EXPECT_LT(r.interior_rms_grad_c, 0.2 * disorder) << "before " << disorder << ", after " << r.interior_rms_grad_c;
  // The block's edge is a free surface (div r < 1.5): about 4 x 30 particles, never moved.
  EXPECT_GT(r.surface, 80u);
  EXPECT_LT(r.surface, 300u);
  EXPECT_EQ(r.surface_moved, 0.0);
}

}  // namespace
}  // namespace dambreak
