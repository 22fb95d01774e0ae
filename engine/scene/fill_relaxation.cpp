#include "engine/scene/fill_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dambreak {
namespace {

// Points binned in square cells of the kernel's support, over a fixed box.
class Bins {
 public:
  Bins(double x0, double y0, double x1, double y1, double cell)
      : x0_(x0), y0_(y0), cell_(cell), nx_(std::max(1L, std::lround(std::ceil((x1 - x0) / cell)) + 1)),
        ny_(std::max(1L, std::lround(std::ceil((y1 - y0) / cell)) + 1)), start_(nx_ * ny_ + 1) {}
  void fill(const std::vector<Point>& pts) {
    std::fill(start_.begin(), start_.end(), 0);
    for (const Point& p : pts) ++start_[index(p) + 1];
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    order_.assign(pts.size(), 0);
    std::vector<std::size_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < pts.size(); ++i) order_[next[index(pts[i])]++] = i;
  }
  // Calls f(j) for every point in the cells around p.
  template <class F>
  void around(Point p, F&& f) const {
    const long ci = col(p.x), cj = row(p.y);
    for (long i = std::max(0L, ci - 1); i <= std::min(nx_ - 1, ci + 1); ++i)
      for (long j = std::max(0L, cj - 1); j <= std::min(ny_ - 1, cj + 1); ++j) {
        const std::size_t c = static_cast<std::size_t>(i * ny_ + j);
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) f(order_[k]);
      }
  }

 private:
  long col(double x) const { return std::clamp(static_cast<long>(std::floor((x - x0_) / cell_)), 0L, nx_ - 1); }
  long row(double y) const { return std::clamp(static_cast<long>(std::floor((y - y0_) / cell_)), 0L, ny_ - 1); }
  std::size_t index(Point p) const { return static_cast<std::size_t>(col(p.x) * ny_ + row(p.y)); }
  double x0_, y0_, cell_;
  long nx_, ny_;
  std::vector<std::size_t> start_, order_;
};

template <class Kernel>
RelaxationReport relax(std::vector<Point>& pts, const std::vector<Point>& fixed, const RelaxationSettings& s, const Kernel& kernel,
                       const std::function<bool(std::size_t, Point, Point)>& allowed) {
  RelaxationReport report;
  if (pts.empty()) return report;
  // The box the fluid may reach, and the fixed points within a kernel's support of it: the walls
  // of a tall or long tank far from the water are left out of the bins.
  const double support = kernel.support, r2max = support * support, volume = s.dx * s.dx;
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Point& p : pts) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const double grow = support + s.max_travel * s.dx;
  x0 -= grow, y0 -= grow, x1 += grow, y1 += grow;
  std::vector<Point> near;
  for (const Point& p : fixed)
    if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) near.push_back(p);
  Bins still(x0, y0, x1, y1, support), moving(x0, y0, x1, y1, support);
  still.fill(near);
  const std::vector<Point> start = pts;
  std::vector<Point> grad(pts.size());
  // The kernel sum's gradient at each fluid particle, h sum_j V_j grad W_ij (dimensionless), and its root mean square.
  auto gradients = [&]() {
    moving.fill(pts);
    double sum2 = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Point pi = pts[i];
      Point g;
      auto add = [&](Point pj) {
        const Point d = pi - pj;
        const double r2 = dot(d, d);
        if (r2 >= r2max || r2 == 0) return;
        g = g + d * (kernel.grad_factor(r2) * volume);
      };
      moving.around(pi, [&](std::size_t j) { add(pts[j]); });
      still.around(pi, [&](std::size_t j) { add(near[j]); });
      grad[i] = g * s.h;
      sum2 += dot(grad[i], grad[i]);
    }
    return std::sqrt(sum2 / static_cast<double>(pts.size()));
  };
  report.residual_before = gradients();
  const double cap = s.max_step * s.dx, still_below = 1e-9 * s.dx, travel2 = s.max_travel * s.dx * s.max_travel * s.dx;
  for (int it = 0; it < s.iterations; ++it) {
    for (std::size_t i = 0; i < pts.size(); ++i) {
      Point step = grad[i] * (-s.beta * s.h);  // -beta h^2 sum_j V_j grad W_ij
      const double len = norm(step);
      if (len < still_below) continue;  // the lattice's interior: stays to the bit
      if (len > cap) step = step * (cap / len);
      const Point to = pts[i] + step;
      const Point from_start = to - start[i];
      if (dot(from_start, from_start) <= travel2 && allowed(i, pts[i], to)) pts[i] = to;
    }
    report.iterations = it + 1;
    report.residual_after = gradients();
  }
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double moved = norm(pts[i] - start[i]);
    report.largest_move = std::max(report.largest_move, moved);
    report.moved += moved > 1e-6 * s.dx;
  }
  return report;
}

}  // namespace

RelaxationReport relax_fill(std::vector<Point>& points, const std::vector<Point>& fixed, const RelaxationSettings& settings,
                            const std::function<bool(std::size_t, Point, Point)>& allowed) {
  return with_kernel(settings.kernel, settings.h, [&](const auto& kernel) { return relax(points, fixed, settings, kernel, allowed); });
}

}  // namespace dambreak
