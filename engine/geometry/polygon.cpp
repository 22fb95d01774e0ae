#include "engine/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dambreak {

namespace {
std::size_t edge_count(const Path& p, bool closed) { return p.size() < 2 ? 0 : (closed ? p.size() : p.size() - 1); }
Point vertex(const Path& p, std::size_t i) { return p[i % p.size()]; }

// Whether segments ab and cd share a point (collinear overlaps included).
bool segments_meet(Point a, Point b, Point c, Point d) {
  auto side = [](Point p, Point q, Point r) {
    const double v = cross(q - p, r - p);
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
  };
  auto within = [](Point p, Point q, Point r) {  // r on the line pq: inside its box?
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y && r.y <= std::max(p.y, q.y);
  };
  const int d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && within(c, d, a)) || (d2 == 0 && within(c, d, b)) || (d3 == 0 && within(a, b, c)) ||
         (d4 == 0 && within(a, b, d));
}
}  // namespace

double signed_area(const Path& p) {
  double twice = 0;
  for (std::size_t i = 0; i < p.size(); ++i) twice += cross(p[i], vertex(p, i + 1));
  return 0.5 * twice;
}

bool contains(const Path& p, Point q) {
  bool inside = false;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
    if ((p[i].y > q.y) != (p[j].y > q.y) && q.x < p[j].x + (q.y - p[j].y) * (p[i].x - p[j].x) / (p[i].y - p[j].y))
      inside = !inside;
  }
  return inside;
}

std::optional<std::pair<std::size_t, std::size_t>> first_crossing(const Path& p, bool closed) {
  const std::size_t n = edge_count(p, closed);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point a = vertex(p, i), b = vertex(p, i + 1), c = vertex(p, j), d = vertex(p, j + 1);
      const bool next = j == i + 1, wraps = closed && i == 0 && j == n - 1;
      if (next || wraps) {
        // Neighbours share one vertex; they meet wrongly only if one folds back onto the other.
        const Point shared = next ? b : a, u = (next ? a : b) - shared, v = (next ? d : c) - shared;
        if (std::abs(cross(u, v)) <= 1e-12 * norm(u) * norm(v) && dot(u, v) > 0) return std::pair{i, j};
        continue;
      }
      if (segments_meet(a, b, c, d)) return std::pair{i, j};
    }
  return std::nullopt;
}

Point nearest_on_segment(Point a, Point b, Point p) {
  const Point ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 <= 0) return a;
  const double s = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return a + ab * s;
}

Point nearest_on_path(const Path& p, bool closed, Point q) {
  Point best = p.front();
  double d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < edge_count(p, closed); ++i) {
    const Point c = nearest_on_segment(vertex(p, i), vertex(p, i + 1), q), d = c - q;
    if (dot(d, d) < d2) d2 = dot(d, d), best = c;
  }
  return best;
}

Path offset_to_right(const Path& p, bool closed, double distance) {
  const std::size_t n = p.size();
  auto unit_right = [&](std::size_t i) {  // of edge i
    const Point d = vertex(p, i + 1) - p[i];
    return right_of(d * (1.0 / norm(d)));
  };
  Path out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_before = closed || i > 0, has_after = closed || i + 1 < n;
    if (!has_before || !has_after) {
      out[i] = p[i] + unit_right(has_after ? i : i - 1) * distance;
      continue;
    }
    const Point a = unit_right((i + n - 1) % n), b = unit_right(i);
    const double c = 1.0 + dot(a, b);  // the mitre is (a + b) d / (1 + a.b)
    out[i] = c < 1e-6 ? p[i] + a * distance : p[i] + (a + b) * (distance / c);
  }
  return out;
}

Path plate_outline(const Path& polyline, double thickness) {
  Path out = offset_to_right(polyline, false, 0.5 * thickness);
  const Path left = offset_to_right(polyline, false, -0.5 * thickness);
  out.insert(out.end(), left.rbegin(), left.rend());
  return out;
}

Path sample_path(const Path& p, bool closed, double spacing) {
  Path out;
  const std::size_t n = edge_count(p, closed);
  for (std::size_t i = 0; i < n; ++i) {
    const Point a = vertex(p, i), b = vertex(p, i + 1);
    const int steps = std::max(1, static_cast<int>(std::lround(norm(b - a) / spacing)));
    for (int k = 0; k < steps; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  if (!closed && !p.empty()) out.push_back(p.back());
  return out;
}

}  // namespace dambreak
