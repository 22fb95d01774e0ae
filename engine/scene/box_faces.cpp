#include "engine/scene/box_faces.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace dambreak {

namespace {

// A rectangle normal to axis `axis` (0 x, 1 y, 2 z) at `level`, water on the side `side` (+1, -1)
// and spanning [lo, hi] on the other two axes (in axis order).
struct BoxFace {
  int axis;
  double level;
  int side;
  double lo[2], hi[2];
};

double coordinate(Point3 p, int axis) { return axis == 0 ? p.x : axis == 1 ? p.y : p.z; }
Point3 unit(int axis, double sign = 1) { return axis == 0 ? Point3{sign, 0, 0} : axis == 1 ? Point3{0, sign, 0} : Point3{0, 0, sign}; }
int other(int axis, int k) { return k == 0 ? (axis == 0 ? 1 : 0) : (axis == 2 ? 1 : 2); }

struct Solid {
  double lo[3], hi[3];
  bool contains(Point3 p) const {
    for (int a = 0; a < 3; ++a)
      if (!(coordinate(p, a) > lo[a] && coordinate(p, a) < hi[a])) return false;
    return true;
  }
};

std::vector<Solid> obstacle_solids(const CaseConfig& c) {
  std::vector<Solid> out;
  for (const Obstacle& o : c.obstacles) {
    const bool whole = o.z_min == 0 && o.z_max == 0;
    out.push_back({{o.x_min, 0, whole ? 0 : o.z_min}, {o.x_min + o.width, o.height, whole ? c.tank.width : o.z_max}});
  }
  return out;
}

std::vector<BoxFace> faces(const CaseConfig& c, const std::vector<Solid>& solids) {
  const double L = c.tank.length, H = c.tank.height, W = c.tank.width;
  std::vector<BoxFace> f = {{1, 0, +1, {0, 0}, {L, W}},  // floor: x, z
                            {0, 0, +1, {0, 0}, {H, W}},  {0, L, -1, {0, 0}, {H, W}},   // end walls: y, z
                            {2, 0, +1, {0, 0}, {L, H}},  {2, W, -1, {0, 0}, {L, H}}};  // side walls: x, y
  for (const Solid& s : solids)
    for (int axis = 0; axis < 3; ++axis)
      for (int side : {-1, +1}) {
        const int a = other(axis, 0), b = other(axis, 1);
        f.push_back({axis, side < 0 ? s.lo[axis] : s.hi[axis], side, {s.lo[a], s.lo[b]}, {s.hi[a], s.hi[b]}});
      }
  return f;
}

}  // namespace

FaceSite3 locate_box_face_sensor(const CaseConfig& c, Point3 p, const std::string& at) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) throw CaseError(at + "/point", "must be three finite numbers [x, y, z]");
  const std::vector<Solid> solids = obstacle_solids(c);
  const double tolerance = 1e-9 * std::max(1.0, std::abs(p.x) + std::abs(p.y) + std::abs(p.z));
  const BoxFace* best = nullptr;
  double away = std::numeric_limits<double>::infinity();
  const std::vector<BoxFace> all = faces(c, solids);
  for (const BoxFace& f : all) {
    const double u = coordinate(p, other(f.axis, 0)), v = coordinate(p, other(f.axis, 1));
    if (u < f.lo[0] - tolerance || u > f.hi[0] + tolerance || v < f.lo[1] - tolerance || v > f.hi[1] + tolerance) continue;
    const Point3 foot = p + unit(f.axis) * (f.level - coordinate(p, f.axis));
    // Water must lie on the face's side: inside the tank's walls and in no obstacle.
    const Point3 wet = foot + unit(f.axis, f.side) * (1e-6 * std::max(1.0, c.tank.length));
    bool buried = wet.x <= 0 || wet.x >= c.tank.length || wet.y <= 0 || wet.z <= 0 || wet.z >= c.tank.width;
    for (const Solid& s : solids) buried = buried || s.contains(wet);
    if (buried) continue;
    const double d = std::abs(coordinate(p, f.axis) - f.level);
    if (d < away) away = d, best = &f;
  }
  if (!best || !(away <= 0.5 * c.resolution.dx))
    throw CaseError(at + "/point", "lies on no face that water touches (the nearest is " + std::to_string(away) + " m away; at most dx / 2)");
  FaceSite3 site;
  site.at = p + unit(best->axis) * (best->level - coordinate(p, best->axis));
  site.normal = unit(best->axis, best->side);
  site.along = best->axis == 1 ? unit(0) : unit(1);  // up a vertical face, along x on a level one
  site.across = best->axis == 2 ? unit(0) : unit(2);
  return site;
}

}  // namespace dambreak
