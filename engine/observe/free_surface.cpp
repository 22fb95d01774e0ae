#include "engine/observe/free_surface.hpp"

#include <algorithm>
#include <cmath>

namespace dambreak {

void FreeSurface::index(const ParticleStore& fluid) {
  by_x_.resize(fluid.size());
  for (std::size_t i = 0; i < fluid.size(); ++i)
    by_x_[i] = {fluid.x[static_cast<Eigen::Index>(i)], fluid.y[static_cast<Eigen::Index>(i)]};
  if (!fluid.three_d()) {
    std::sort(by_x_.begin(), by_x_.end());
    z_by_x_.clear();
    return;
  }
  // 3D: sorted by (x, y) along with each particle's z.
  order_.resize(fluid.size());
  for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return by_x_[a] < by_x_[b]; });
  sorted_.resize(order_.size());
  z_by_x_.resize(order_.size());
  for (std::size_t k = 0; k < order_.size(); ++k) sorted_[k] = by_x_[order_[k]], z_by_x_[k] = fluid.z[static_cast<Eigen::Index>(order_[k])];
  by_x_.swap(sorted_);
}

double FreeSurface::depth(double x) const {
  column_.clear();
  auto it = std::lower_bound(by_x_.begin(), by_x_.end(), std::pair{x - dx_, -1e300});
  for (; it != by_x_.end() && it->first < x + dx_; ++it) column_.push_back(it->second);
  return column_depth(x);
}

double FreeSurface::depth(double x, double z) const {
  column_.clear();
  auto it = std::lower_bound(by_x_.begin(), by_x_.end(), std::pair{x - dx_, -1e300});
  for (; it != by_x_.end() && it->first < x + dx_; ++it)
    if (std::abs(z_by_x_[static_cast<std::size_t>(it - by_x_.begin())] - z) < dx_) column_.push_back(it->second);
  return column_depth(x);
}

double FreeSurface::column_depth(double x) const {
  if (column_.empty()) return 0.0;
  std::sort(column_.begin(), column_.end());
  const double link = 2.0 * h_, bed = bed_.height(x);
  if (column_.front() - bed > link) return 0.0;  // nothing on the bed here: only spray
  double top = column_.front();
  for (double y : column_) {
    if (y - top > link) break;
    top = std::max(top, y);
  }
  return top + 0.5 * dx_ - bed;
}

double FreeSurface::top(double x) const {
  auto it = std::lower_bound(by_x_.begin(), by_x_.end(), std::pair{x - dx_, -1e300});
  double best = -1e300;
  for (; it != by_x_.end() && it->first < x + dx_; ++it) best = std::max(best, it->second);
  return best > -1e300 ? best + 0.5 * dx_ : 0.0;
}

double FreeSurface::supported_front() const {
  const double reach = 2.0 * dx_, reach2 = reach * reach;
  for (std::size_t k = by_x_.size(); k-- > 0;) {
    int others = 0;
    for (std::size_t j = k; j-- > 0 && by_x_[k].first - by_x_[j].first <= reach;) {
      const double ddx = by_x_[k].first - by_x_[j].first, ddy = by_x_[k].second - by_x_[j].second;
      if (ddx * ddx + ddy * ddy <= reach2 && ++others >= 2) return by_x_[k].first + 0.5 * dx_;
    }
    for (std::size_t j = k + 1; j < by_x_.size() && by_x_[j].first - by_x_[k].first <= reach; ++j) {
      const double ddx = by_x_[j].first - by_x_[k].first, ddy = by_x_[j].second - by_x_[k].second;
      if (ddx * ddx + ddy * ddy <= reach2 && ++others >= 2) return by_x_[k].first + 0.5 * dx_;
    }
  }
  return by_x_.empty() ? 0.0 : by_x_.front().first + 0.5 * dx_;
}

double FreeSurface::front(double x_from) const {
  if (by_x_.empty()) return x_from;
  auto it = std::upper_bound(by_x_.begin(), by_x_.end(), std::pair{x_from, 1e300});
  std::size_t k = it == by_x_.begin() ? 0 : static_cast<std::size_t>(it - by_x_.begin()) - 1;
  const double link = 2.0 * h_;
  while (k + 1 < by_x_.size() && by_x_[k + 1].first - by_x_[k].first <= link) ++k;
  return by_x_[k].first + 0.5 * dx_;
}

}  // namespace dambreak
