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

// In 3D: a 16 x 16 x 16 cube moving at 1 m/s along (0.6, 0, 0.8), so that vz takes part in the
// speed; the same three checks, the surface by the 3D threshold (div r 2.75 of a full support's 3).
constexpr int kSide = 16;
constexpr double kSpan = kSide * kDx;

ParticleStore cube(double jitter, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-jitter * kDx, jitter * kDx);
  std::vector<NewParticle> ps;
  for (int i = 0; i < kSide; ++i)
    for (int j = 0; j < kSide; ++j)
      for (int k = 0; k < kSide; ++k) {
        NewParticle q{(i + 0.5) * kDx + u(gen), (j + 0.5) * kDx + u(gen), 1000.0, 1000.0 * kDx * kDx * kDx, 0.6, 0.0};
        q.z = (k + 0.5) * kDx + u(gen), q.vz = 0.8;
        ps.push_back(q);
      }
  ParticleStore s(3);
  s.assign(ps);
  s.volume = s.mass / s.rho;
  return s;
}

double clearance_3d(const ParticleStore& s, Eigen::Index i) {
  return std::min({s.x[i], s.y[i], s.z[i], kSpan - s.x[i], kSpan - s.y[i], kSpan - s.z[i]});
}

Shifted shift_3d(ParticleStore& s, int times) {
  const CellGrid grid = CellGrid::covering(-0.05, -0.05, -0.05, kSpan + 0.05, kSpan + 0.05, kSpan + 0.05, 2 * kH);
  CellList cells(grid), wall_cells(grid);
  ParticleStore walls(3);
  wall_cells.rebuild(walls);
  ParticleShifting shifting(KernelKind::WendlandC2, kH);
  Shifted out;
  const double dt = 0.1 * kH / 1.0;  // |v| dt = 0.1 h
  for (int k = 0; k < times; ++k) {
    cells.rebuild(s);
    const Field x0 = s.x, y0 = s.y, z0 = s.z;
    out.surface = shifting.apply(dt, s, cells, walls, wall_cells);
    for (Eigen::Index i = 0; i < s.x.size(); ++i)
      if (shifting.divergence()[i] < ParticleShifting::kSurfaceDivergence3D) {
        const double dx = s.x[i] - x0[i], dy = s.y[i] - y0[i], dz = s.z[i] - z0[i];
        out.surface_moved = std::max(out.surface_moved, std::sqrt(dx * dx + dy * dy + dz * dz));
      }
  }
  cells.rebuild(s);
  shifting.apply(0.0, s, cells, walls, wall_cells);
  double sum = 0;
  int n = 0;
  for (Eigen::Index i = 0; i < s.x.size(); ++i)
    if (clearance_3d(s, i) > 3 * kH) {
      const double gx = shifting.grad_cx()[i], gy = shifting.grad_cy()[i], gz = shifting.grad_cz()[i];
      sum += gx * gx + gy * gy + gz * gz, ++n;
    }
  EXPECT_GT(n, 200);
  out.interior_rms_grad_c = std::sqrt(sum / n);
  return out;
}

TEST(ParticleShifting, LeavesAPerfectCubicLatticeInPlaceIn3D) {
  ParticleStore s = cube(0.0, 1);
  CellList(CellGrid::covering(-0.05, -0.05, -0.05, kSpan + 0.05, kSpan + 0.05, kSpan + 0.05, 2 * kH)).rebuild(s);
  const Field x0 = s.x, y0 = s.y, z0 = s.z;
  const Shifted r = shift_3d(s, 1);
  EXPECT_LT(r.interior_rms_grad_c, 1e-9);
  for (Eigen::Index i = 0; i < s.x.size(); ++i)
    if (std::min({x0[i], y0[i], z0[i], kSpan - x0[i], kSpan - y0[i], kSpan - z0[i]}) > 3 * kH) {
      EXPECT_LT(std::abs(s.x[i] - x0[i]) + std::abs(s.y[i] - y0[i]) + std::abs(s.z[i] - z0[i]), 1e-12);
    }
}

TEST(ParticleShifting, EvensOutADisorderedCubeAndKeepsItsSurfaceIn3D) {
  ParticleStore before = cube(0.25, 7), after = before;
  const double disorder = shift_3d(before, 0).interior_rms_grad_c;
  const Shifted r = shift_3d(after, 20);
  std::printf("3D: RMS |grad C| in the cube: %.3g 1/m before, %.3g after 20 shifts; %zu surface particles kept\n", disorder,
              r.interior_rms_grad_c, r.surface);
  EXPECT_GT(disorder, 1.0);
  EXPECT_LT(r.interior_rms_grad_c, 0.2 * disorder) << "before " << disorder << ", after " << r.interior_rms_grad_c;
  // The cube's faces are a free surface: about its outer layer and a half (16^3 - 13^3 = 1,899).
  EXPECT_GT(r.surface, 1352u);  // 16^3 - 14^3: at least the outer layer
  EXPECT_LT(r.surface, 2368u);  // 16^3 - 12^3: at most two layers
  EXPECT_EQ(r.surface_moved, 0.0);
}

}  // namespace
}  // namespace dambreak
