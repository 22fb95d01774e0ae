#pragma once
// The floor of the tank as a function of x: a polyline from x = 0 to the tank's length, linear
// between its points. The flat floor y = 0 is the profile of no points.
#include <vector>

#include "engine/geometry/point.hpp"

namespace dambreak {

class BedProfile {
 public:
  BedProfile() = default;
  explicit BedProfile(std::vector<Point> points) : points_(std::move(points)) {}
  bool flat() const { return points_.empty(); }
  const std::vector<Point>& points() const { return points_; }
  double height(double x) const;  // constant beyond the ends
  double highest() const;

 private:
  std::vector<Point> points_;  // x increasing
};

}  // namespace dambreak
