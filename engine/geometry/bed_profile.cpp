#include "engine/geometry/bed_profile.hpp"

#include <algorithm>

namespace dambreak {

double BedProfile::height(double x) const {
  if (points_.empty()) return 0.0;
  if (x <= points_.front().x) return points_.front().y;
  if (x >= points_.back().x) return points_.back().y;
  const auto after = std::upper_bound(points_.begin(), points_.end(), x, [](double v, const Point& p) { return v < p.x; });
  const Point b = *after, a = *(after - 1);
  return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

double BedProfile::highest() const {
  double top = 0;
  for (const Point& p : points_) top = std::max(top, p.y);
  return top;
}

}  // namespace dambreak
