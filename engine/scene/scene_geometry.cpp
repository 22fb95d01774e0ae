#include "engine/scene/scene_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dambreak {

std::vector<Path> obstacle_outlines(const Obstacle& o) {
  if (o.polygon()) {
    Path p = o.outline;
    if (signed_area(p) > 0) std::reverse(p.begin(), p.end());
    return {p};
  }
  std::vector<Path> parts;
  const double x0 = o.x_min, x1 = o.x_min + o.width;
  auto piece = [&](double y0, double y1) {
    if (y1 - y0 > 1e-12) parts.push_back({{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}});  // clockwise
  };
  double y = 0;
  for (const auto& s : o.slots) piece(y, s.y_min), y = s.y_max;
  piece(y, o.height);
  return parts;
}

SceneGeometry::SceneGeometry(const CaseConfig& c) : length_(c.tank.length), bed_(c.tank.bed) {
  const double L = c.tank.length, H = c.tank.height;
  tank_.push_back({0, H});
  if (bed_.flat()) {
    tank_.push_back({0, 0});
    tank_.push_back({L, 0});
  } else {
    for (const Point& p : bed_.points()) tank_.push_back(p);
  }
  tank_.push_back({L, H});
  for (const auto& o : c.obstacles)
    for (Path& part : obstacle_outlines(o)) obstacles_.push_back(std::move(part));
  find_wet_faces();
}

bool SceneGeometry::in_water_region(Point p) const {
  if (!(p.x > 0 && p.x < length_ && p.y > bed_.height(p.x))) return false;
  return std::none_of(obstacles_.begin(), obstacles_.end(), [&](const Path& o) { return contains(o, p); });
}

namespace {
// Where other edges cut segment ab, as fractions along it in (0, 1).
void cuts_of(Point a, Point b, Point c, Point d, std::vector<double>& out) {
  const Point ab = b - a, cd = d - c;
  const double den = cross(ab, cd), scale = dot(ab, ab);
  if (std::abs(den) > 1e-14 * scale) {
    const double t = cross(c - a, cd) / den, u = cross(c - a, ab) / den;
    if (t > 0 && t < 1 && u >= -1e-12 && u <= 1 + 1e-12) out.push_back(t);
  } else if (std::abs(cross(c - a, ab)) <= 1e-12 * scale) {  // collinear: the overlap's ends
    for (Point q : {c, d}) {
      const double t = dot(q - a, ab) / scale;
      if (t > 0 && t < 1) out.push_back(t);
    }
  }
}
}  // namespace

void SceneGeometry::find_wet_faces() {
  struct Edge { Point a, b; };
  std::vector<Edge> edges;
  for (std::size_t i = 0; i + 1 < tank_.size(); ++i) edges.push_back({tank_[i], tank_[i + 1]});
  for (const Path& o : obstacles_)
    for (std::size_t i = 0; i < o.size(); ++i) edges.push_back({o[i], o[(i + 1) % o.size()]});
  for (const Edge& e : edges) {
    std::vector<double> cuts{0.0, 1.0};
    for (const Edge& other : edges)
      if (&other != &e) cuts_of(e.a, e.b, other.a, other.b, cuts);
    std::sort(cuts.begin(), cuts.end());
    const Point along = e.b - e.a, left = right_of(along) * (-1e-7 / std::max(norm(along), 1e-300));
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      if (cuts[k + 1] - cuts[k] < 1e-12) continue;
      const Point a = e.a + along * cuts[k], b = e.a + along * cuts[k + 1];
      const Point mid = (a + b) * 0.5;
      if (in_water_region(mid + left * std::max(1.0, norm(mid)))) faces_.push_back({a, b});
    }
  }
  // The solid lies to the right of each face: turning right into the next one goes round it.
  for (const Face& f : faces_)
    for (const Face& g : faces_) {
      const Point gap = g.a - f.b;
      if (dot(gap, gap) <= 1e-24 * std::max(1.0, dot(f.b, f.b)) && cross(f.b - f.a, g.b - g.a) < 0) convex_corners_.push_back(f.b);
    }
}

FaceSite locate_face_sensor(const CaseConfig& c, const SceneGeometry& g, const FaceSensorSpot& spot, const std::string& at) {
  const double dx = c.resolution.dx;
  Point a, b;
  if (spot.point) {
    const Point p = *spot.point;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw CaseError(at + "/point", "must be two finite numbers [x, y]");
    const Face* best = g.nearest_wet_face(p);
    const double away = best ? norm(nearest_on_segment(best->a, best->b, p) - p) : INFINITY;
    if (!(away <= 0.5 * dx))
      throw CaseError(at + "/point", "lies on no face that water touches (the nearest is " + std::to_string(away) + " m away; at most dx / 2)");
    a = best->a, b = best->b;
    const Point along = (b - a) * (1.0 / norm(b - a));
    return {nearest_on_segment(a, b, p), along, right_of(along) * -1.0};  // faces have water on their left
  }
  int obstacle = spot.obstacle;
  if (!spot.obstacle_name.empty()) {
    const auto named = std::find_if(c.obstacles.begin(), c.obstacles.end(), [&](const Obstacle& o) { return o.name == spot.obstacle_name; });
    if (named == c.obstacles.end()) throw CaseError(at + "/obstacle", "no obstacle is named '" + spot.obstacle_name + "'");
    obstacle = static_cast<int>(named - c.obstacles.begin());
  }
  if (obstacle < 0) {
    const auto& bed = c.tank.bed;
    const std::size_t edges = bed.empty() ? 1 : bed.size() - 1;
    if (spot.edge < 0 || static_cast<std::size_t>(spot.edge) >= edges)
      throw CaseError(at + "/edge", "the bed has edges 0 to " + std::to_string(edges - 1));
    a = bed.empty() ? Point{0, 0} : bed[static_cast<std::size_t>(spot.edge)];
    b = bed.empty() ? Point{c.tank.length, 0} : bed[static_cast<std::size_t>(spot.edge) + 1];
  } else {
    if (static_cast<std::size_t>(obstacle) >= c.obstacles.size() || !c.obstacles[static_cast<std::size_t>(obstacle)].polygon())
      throw CaseError(at + "/obstacle", "must name a polygon obstacle (by its index or its name)");
    const auto& outline = c.obstacles[static_cast<std::size_t>(obstacle)].outline;
    if (spot.edge < 0 || static_cast<std::size_t>(spot.edge) >= outline.size())
      throw CaseError(at + "/edge", "the polygon has edges 0 to " + std::to_string(outline.size() - 1));
    a = outline[static_cast<std::size_t>(spot.edge)], b = outline[(static_cast<std::size_t>(spot.edge) + 1) % outline.size()];
  }
  const double length = norm(b - a);
  if (!(spot.distance >= 0 && spot.distance <= length))
    throw CaseError(at + "/distance", "must lie along the edge, in [0, " + std::to_string(length) + "] m");
  const Point along = (b - a) * (1.0 / length), on = a + along * spot.distance;
  // The normal into the water: the side of the face where the water region lies.
  const Point left = right_of(along) * -1.0, probe = left * (1e-6 * std::max(1.0, norm(on)));
  const bool water_left = g.in_water_region(on + probe), water_right = g.in_water_region(on - probe);
  if (water_left == water_right || g.distance_to_wet_face(on) > 1e-9 * std::max(1.0, norm(on)))
    throw CaseError(at, "lies where no water touches the edge (buried in another solid, or outside the tank)");
  return {on, along, water_left ? left : left * -1.0};
}

const Face* SceneGeometry::nearest_wet_face(Point p) const {
  const Face* best = nullptr;
  double d2 = std::numeric_limits<double>::infinity();
  for (const Face& f : faces_) {
    const Point d = nearest_on_segment(f.a, f.b, p) - p;
    if (dot(d, d) < d2) d2 = dot(d, d), best = &f;
  }
  return best;
}

Point SceneGeometry::nearest_wet_point(Point p) const {
  const Face* f = nearest_wet_face(p);
  return f ? nearest_on_segment(f->a, f->b, p) : p;
}

}  // namespace dambreak
