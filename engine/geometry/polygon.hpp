#pragma once
// Plane geometry on polylines and polygons (a polygon's last vertex joins its first): what the
// scene builder, the case checks, the guard and the observers ask of a bed or an obstacle.
#include <optional>
#include <utility>
#include <vector>

#include "engine/geometry/point.hpp"

namespace dambreak {

using Path = std::vector<Point>;

// Shoelace formula: > 0 for a counter-clockwise polygon.
double signed_area(const Path& polygon);
// Even-odd rule (a point on an edge may fall either way).
bool contains(const Path& polygon, Point p);
// The first pair of edges (i, j), i < j, that cross or touch other than at the vertex two
// neighbouring edges share; none for a simple path. Edge i runs from vertex i to vertex i + 1.
std::optional<std::pair<std::size_t, std::size_t>> first_crossing(const Path& path, bool closed);
Point nearest_on_segment(Point a, Point b, Point p);
// The nearest point of the path's edges to p.
Point nearest_on_path(const Path& path, bool closed, Point p);
// The path moved `distance` to the right of its direction of travel, each vertex where the
// neighbouring moved edges meet (a mitre); the ends of an open path move square to their edge.
// A vertex whose edges run back along each other (a turn of nearly 180 degrees) has no mitre:
// it is moved square to its first edge.
Path offset_to_right(const Path& path, bool closed, double distance);
// A plate `thickness` thick along an open polyline (a baffle, a weir plate): the closed outline of
// the polyline moved thickness/2 to its right, forward, then thickness/2 to its left, back; its
// ends square to their edges. Edges 0 to n-2 are its right side, n-1 its far end, n to 2n-2 its
// left side (backwards) and 2n-1 its near end, for a polyline of n points.
Path plate_outline(const Path& polyline, double thickness);
// Points along each edge in a whole number of equal steps, the nearest to `spacing` (a polygon
// of whole spacings gives the lattice), vertices included once; an open path keeps its last vertex.
Path sample_path(const Path& path, bool closed, double spacing);

}  // namespace dambreak
