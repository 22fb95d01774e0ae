#pragma once
// A point (or vector) of the plane, x along the tank, y up; and of space, z across the tank.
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

struct Point3 {
  double x = 0, y = 0, z = 0;
  Point3() = default;
  Point3(double x_, double y_, double z_ = 0) : x(x_), y(y_), z(z_) {}
  Point3(Point p) : x(p.x), y(p.y) {}  // the plane's point, at z = 0
  Point3 operator+(Point3 o) const { return {x + o.x, y + o.y, z + o.z}; }
  Point3 operator-(Point3 o) const { return {x - o.x, y - o.y, z - o.z}; }
  Point3 operator*(double s) const { return {x * s, y * s, z * s}; }
  bool operator==(const Point3& o) const = default;
};
inline double dot(Point3 a, Point3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace dambreak
