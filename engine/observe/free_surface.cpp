#include "engine/observe/free_surface.hpp"

#include <algorithm>

namespace dambreak {

void FreeSurface::index(const ParticleStore& fluid) {
  by_x_.resize(fluid.size());
  for (std::size_t i = 0; i < fluid.size(); ++i)
    by_x_[i] = {fluid.x[static_cast<Eigen::Index>(i)], fluid.y[static_cast<Eigen::Index>(i)]};
  std::sort(by_x_.begin(), by_x_.end());
}

double FreeSurface::depth(double x) const {
  column_.clear();
  auto it = std::lower_bound(by_x_.begin(), by_x_.end(), std::pair{x - dx_, -1e300});
  for (; it != by_x_.end() && it->first < x + dx_; ++it) column_.push_back(it->second);
  if (column_.empty()) return 0.0;
  std::sort(column_.begin(), column_.end());
  const double link = 2.0 * h_;
  if (column_.front() > link) return 0.0;  // nothing on the bed here: only spray
  double top = column_.front();
  for (double y : column_) {
    if (y - top > link) break;
    top = std::max(top, y);
  }
  return top + 0.5 * dx_;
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
