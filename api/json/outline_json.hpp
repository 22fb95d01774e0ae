#pragma once
// A bed or an obstacle outline in the case JSON, in any of three forms:
//   [[x, y], ...]                       points in metres;
//   {"csv": "x,y\n0,0\n..."}            CSV text: one point a line, comma, semicolon, tab or
//                                       space between the two numbers, '#' comments, and one
//                                       header line allowed before the first point;
//   {"geojson": {...}}                  a GeoJSON (RFC 7946) geometry or Feature: a LineString
//                                       for a bed, a Polygon (its outer ring, no holes) for an
//                                       obstacle, in the tank's metres.
// GeoJSON because cross-sections and outlines come out of GIS and CAD tools in it, and its
// subset here is read by nlohmann-json, already a dependency, with no other library.
// Errors are CaseError with the JSON pointer of the point, line or member at fault.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/geometry/point.hpp"

namespace dambreak::api {

enum class OutlineKind { Open, Closed };  // a bed (LineString) or an obstacle (Polygon)

std::vector<Point> read_outline(const nlohmann::json& value, const std::string& at, OutlineKind kind);
std::vector<Point> points_from_csv(const std::string& text, const std::string& at);

}  // namespace dambreak::api
