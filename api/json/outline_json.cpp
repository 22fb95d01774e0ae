#include "api/json/outline_json.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "engine/scene/case_config.hpp"

namespace dambreak::api {

using nlohmann::json;

namespace {

Point position(const json& v, const std::string& at) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw CaseError(at, "must be a point [x, y] of two numbers (metres)");
  return {v[0].get<double>(), v[1].get<double>()};
}

std::vector<Point> positions(const json& v, const std::string& at) {
  if (!v.is_array()) throw CaseError(at, "must be an array of points [x, y]");
  if (v.size() > CountLimits::max_outline_points)
    throw CaseError(at, "has " + std::to_string(v.size()) + " points; at most " + std::to_string(CountLimits::max_outline_points) +
                            " are allowed (max_outline_points)");
  std::vector<Point> out;
  for (std::size_t i = 0; i < v.size(); ++i) out.push_back(position(v[i], at + "/" + std::to_string(i)));
  return out;
}

// A polygon's ring may repeat its first point at the end (GeoJSON must; CSV may).
std::vector<Point> unclosed(std::vector<Point> p) {
  if (p.size() > 1 && p.front() == p.back()) p.pop_back();
  return p;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno == 0 && std::isfinite(out);
}

std::vector<Point> from_geojson(const json& g, const std::string& at, OutlineKind kind) {
  if (!g.is_object() || !g.contains("type") || !g["type"].is_string())
    throw CaseError(at, "must be a GeoJSON object with a \"type\"");
  const std::string type = g["type"].get<std::string>();
  if (type == "Feature") {
    if (!g.contains("geometry")) throw CaseError(at + "/geometry", "a Feature needs a geometry");
    return from_geojson(g["geometry"], at + "/geometry", kind);
  }
  const std::string wanted = kind == OutlineKind::Open ? "LineString" : "Polygon";
  if (type != wanted)
    throw CaseError(at + "/type", "must be " + wanted + (kind == OutlineKind::Open ? " (a bed is an open line)" : " (an obstacle is a closed outline)") +
                                      ", not " + type);
  if (!g.contains("coordinates")) throw CaseError(at + "/coordinates", "is missing");
  const json& c = g["coordinates"];
  if (kind == OutlineKind::Open) return positions(c, at + "/coordinates");
  if (!c.is_array() || c.empty()) throw CaseError(at + "/coordinates", "must hold the polygon's outer ring");
  if (c.size() > 1) throw CaseError(at + "/coordinates/1", "polygons with holes are not supported: give each solid as its own obstacle");
  const std::vector<Point> ring = positions(c[0], at + "/coordinates/0");
  if (ring.size() < 4 || !(ring.front() == ring.back()))
    throw CaseError(at + "/coordinates/0", "a GeoJSON ring must be closed: at least four points, the last equal to the first");
  return unclosed(ring);
}

}  // namespace

std::vector<Point> points_from_csv(const std::string& text, const std::string& at) {
  std::vector<Point> out;
  std::istringstream in(text);
  std::string line;
  bool header_allowed = true;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    for (char& ch : line)
      if (ch == ',' || ch == ';' || ch == '\t' || ch == '\r') ch = ' ';
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.empty()) continue;
    double x = 0, y = 0;
    const bool numeric = f.size() == 2 && parse_number(f[0], x) && parse_number(f[1], y);
    double ignored = 0;
    const bool has_word = std::any_of(f.begin(), f.end(), [&](const std::string& w) { return !parse_number(w, ignored); });
    if (!numeric && has_word && header_allowed && out.empty()) {  // a header such as "x,y", never a row of numbers
      header_allowed = false;
      continue;
    }
    if (!numeric)
      throw CaseError(at, "line " + std::to_string(number) + ": expected two numbers x, y (metres), got '" + line + "'");
    if (out.size() == CountLimits::max_outline_points)
      throw CaseError(at, "holds more than " + std::to_string(CountLimits::max_outline_points) + " points (max_outline_points)");
    out.push_back({x, y});
  }
  if (out.empty()) throw CaseError(at, "holds no points");
  return out;
}

std::vector<Point> read_outline(const json& v, const std::string& at, OutlineKind kind) {
  if (v.is_array()) return kind == OutlineKind::Closed ? unclosed(positions(v, at)) : positions(v, at);
  if (!v.is_object() || v.size() != 1 || !(v.contains("csv") || v.contains("geojson")))
    throw CaseError(at, "must be an array of points [x, y], or {\"csv\": TEXT}, or {\"geojson\": GEOMETRY}");
  if (v.contains("csv")) {
    if (!v["csv"].is_string()) throw CaseError(at + "/csv", "must be a string of CSV text");
    const auto p = points_from_csv(v["csv"].get<std::string>(), at + "/csv");
    return kind == OutlineKind::Closed ? unclosed(p) : p;
  }
  return from_geojson(v["geojson"], at + "/geojson", kind);
}

}  // namespace dambreak::api
