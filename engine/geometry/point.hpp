#pragma once
// A point (or vector) of the plane, x along the tank, y up.
#include <cmath>

namespace dambreak {

struct Point {
  double x = 0, y = 0;
  Point operator+(Point o) const { return {x + o.x, y + o.y}; }
  Point operator-(Point o) const { return {x - o.x, y - o.y}; }
  Point operator*(double s) const { return {x * s, y * s}; }
  bool operator==(const Point& o) const = default;
};

inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double norm(Point a) { return std::hypot(a.x, a.y); }
// The direction turned a quarter to the right (clockwise).
inline Point right_of(Point d) { return {d.y, -d.x}; }

}  // namespace dambreak
