#include "engine/observe/cavities.hpp"

#include <algorithm>
#include <cmath>

namespace dambreak {

namespace {
enum : unsigned char { kAir = 0, kWet = 1, kSolid = 2, kOutside = 3, kCounted = 4 };
}

CavityFinder::CavityFinder(double tank_length, double top, double dx, const std::vector<Box>& solids)
    : dx_(dx), cell_(0.5 * dx), nx_(std::max(1, static_cast<int>(std::ceil(tank_length / cell_)))),
      ny_(std::max(1, static_cast<int>(std::ceil(top / cell_)))) {
  solid_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i) {
      const double x = (i + 0.5) * cell_, y = (j + 0.5) * cell_;
      solid_[static_cast<std::size_t>(j) * nx_ + i] = std::any_of(solids.begin(), solids.end(), [&](const Box& b) { return b.contains(x, y); });
    }
}

CavitySample CavityFinder::measure(const ParticleStore& fluid, double t) {
  state_.resize(solid_.size());
  for (std::size_t k = 0; k < solid_.size(); ++k) state_[k] = solid_[k] ? kSolid : kAir;
  const double reach = 0.75 * dx_;
  const int span = static_cast<int>(std::ceil(reach / cell_));
  for (std::size_t p = 0; p < fluid.size(); ++p) {
    const double px = fluid.x[static_cast<Eigen::Index>(p)], py = fluid.y[static_cast<Eigen::Index>(p)];
    const int ci = static_cast<int>(std::floor(px / cell_)), cj = static_cast<int>(std::floor(py / cell_));
    for (int j = std::max(0, cj - span); j <= std::min(ny_ - 1, cj + span); ++j)
      for (int i = std::max(0, ci - span); i <= std::min(nx_ - 1, ci + span); ++i) {
        const double x = (i + 0.5) * cell_ - px, y = (j + 0.5) * cell_ - py;
        if (x * x + y * y <= reach * reach && state_[static_cast<std::size_t>(j) * nx_ + i] == kAir)
          state_[static_cast<std::size_t>(j) * nx_ + i] = kWet;
      }
  }
  auto fill = [&](int start, unsigned char mark) {  // 4-connected flood fill of air cells; returns the cell count
    int cells = 0;
    stack_.assign(1, start);
    state_[static_cast<std::size_t>(start)] = mark;
    while (!stack_.empty()) {
      const int k = stack_.back();
      stack_.pop_back();
      ++cells;
      const int i = k % nx_, j = k / nx_;
      const int next[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& n : next) {
        if (n[0] < 0 || n[0] >= nx_ || n[1] < 0 || n[1] >= ny_) continue;
        const int m = n[1] * nx_ + n[0];
        if (state_[static_cast<std::size_t>(m)] == kAir) state_[static_cast<std::size_t>(m)] = mark, stack_.push_back(m);
      }
    }
    return cells;
  };
  for (int i = 0; i < nx_; ++i)  // the open top
    if (state_[static_cast<std::size_t>(ny_ - 1) * nx_ + i] == kAir) fill((ny_ - 1) * nx_ + i, kOutside);
  CavitySample s;
  s.t = t;
  const double cell_area = cell_ * cell_;
  for (int k = 0; k < nx_ * ny_; ++k) {
    if (state_[static_cast<std::size_t>(k)] != kAir) continue;
    const double area = fill(k, kCounted) * cell_area;
    s.area += area;
    if (area >= dx_ * dx_) ++s.count, s.largest = std::max(s.largest, area);
  }
  return s;
}

}  // namespace dambreak
