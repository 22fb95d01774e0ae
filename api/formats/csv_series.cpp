#include "api/formats/csv_series.hpp"

#include "engine/observe/output_table.hpp"
#include "engine/text/printf_string.hpp"

#include <charconv>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dambreak::api {

using nlohmann::json;

namespace {

// Shortest text that reads back as the same double, as the JSON writer prints it.
std::string number(const json& v) {
  if (!v.is_number()) return "";  // null: dry
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  return shortest_text(v.get<double>());
}

std::string label(const json& position, const std::string& axis) {  // a gauge's x, a sensor's y, or a probe's (x y)
  if (position.is_object()) return "(x y)=(" + number(position["x"]) + " " + number(position["y"]) + ")";
  return axis + "=" + number(position);
}

// Columns of one table: each reads row k of the part.
struct Column {
  std::string header;
  const json* values;  // an array with one entry per row...
  int index = -1;      // ...or, when >= 0, an array of rows, this entry of each
  json at(std::size_t row) const {  // null where a row is short (a run stopped mid-sample)
    if (row >= values->size()) return nullptr;
    const json& v = (*values)[row];
    if (index < 0) return v;
    return v.is_array() && static_cast<std::size_t>(index) < v.size() ? v[static_cast<std::size_t>(index)] : json();
  }
};

class Table {
 public:
  explicit Table(const json& part) : part_(part) {}
  Table& vector(const std::string& key, const std::string& header) {
    if (part_.contains(key)) columns_.push_back({header, &part_[key]});
    return *this;
  }
  // A [sample][point] matrix: one column per point, named by its position (the array `positions`).
  Table& matrix(const std::string& key, const std::string& name, const std::string& positions, const std::string& unit) {
    if (!part_.contains(key) || !part_.contains(positions)) return *this;
    const json& where = part_[positions];
    for (std::size_t k = 0; k < where.size(); ++k)
      columns_.push_back({name + " at " + label(where[k], positions) + " [" + unit + "]", &part_[key], static_cast<int>(k)});
    return *this;
  }
  std::string csv() const {
    std::ostringstream out;
    for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << columns_[c].header;
    out << "\n";
    const std::size_t rows = columns_.empty() ? 0 : columns_.front().values->size();
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < columns_.size(); ++c) out << (c ? "," : "") << number(columns_[c].at(r));
      out << "\n";
    }
    return out.str();
  }

 private:
  const json& part_;
  std::vector<Column> columns_;
};

// Pairs [[T, P], ...] as two columns.
std::string pairs_csv(const json& pairs, const std::string& first, const std::string& second) {
  std::ostringstream out;
  out << first << "," << second << "\n";
  for (const auto& p : pairs) out << number(p[0]) << "," << number(p[1]) << "\n";
  return out.str();
}

std::string validation_csv(const json& v) {
  if (v.contains("pressure_T_P")) return pairs_csv(v["pressure_T_P"], "T [t sqrt(g/H)]", "P [p/(rho g H)]");
  if (v.contains("front_T_Z")) return pairs_csv(v["front_T_Z"], "T [t sqrt(2g/a)]", "Z [front distance / a]");
  std::ostringstream out;
  if (v.contains("pressure_sensors")) {  // spheric-test2: every gauge's depth and every sensor's pressure, one row per sample
    out << "series,t [s],value_sim,unit\n";
    for (const auto& g : v["gauges"])
      for (const auto& p : g["t_depth"]) out << g["name"].get<std::string>() << "," << number(p[0]) << "," << number(p[1]) << ",m\n";
    for (const auto& s : v["pressure_sensors"]["sensors"])
      for (const auto& p : s["t_p"]) out << s["name"].get<std::string>() << "," << number(p[0]) << "," << number(p[1]) << ",Pa\n";
    return out.str();
  }
  if (v.contains("gauges")) {  // measured gauges (hiver-sill): every gauge's series, one row per sample
    out << "gauge,t [s],depth_sim [m]\n";
    for (const auto& g : v["gauges"])
      for (const auto& p : g["t_depth"]) out << g["name"].get<std::string>() << "," << number(p[0]) << "," << number(p[1]) << "\n";
    return out.str();
  }
  // closed forms: every profile, one row per x
  out << "t [s],x [m],depth_sim [m],depth_exact [m]\n";
  for (const auto& p : v.value("profiles", json::array()))
    for (std::size_t k = 0; k < p["x"].size(); ++k)
      out << number(p["t"]) << "," << number(p["x"][k]) << "," << number(p["depth_sim"][k]) << "," << number(p["depth_exact"][k]) << "\n";
  return out.str();
}

}  // namespace

bool has_csv(const std::string& part) {
  const OutputSpec* o = output_by_route(part);
  return o && o->time_series;
}

std::string series_csv(const std::string& part, const json& s) {
  const OutputSpec* o = output_by_route(part);
  if (!o || !o->time_series) {
    std::string series;
    for (const OutputSpec& x : output_table())
      if (x.time_series) series += (series.empty() ? "" : ", ") + std::string(x.route);
    throw std::invalid_argument("'" + part + "' is not a time series (CSV: " + series + ")");
  }
  if (o->kind == OutputKind::Validation) return validation_csv(s);
  Table t(s);
  t.vector("t", "t [s]");
  switch (o->kind) {  // each series' columns after its time
    case OutputKind::Front: t.vector("x", "front x [m]"); break;
    case OutputKind::Gauges: t.matrix("depth", "depth", "x", "m"); break;
    case OutputKind::Probes: t.matrix("pressure", "p", "points", "Pa"); break;
    case OutputKind::Energy:
      for (const char* k : {"kinetic", "potential", "internal", "total", "wall_work", "outflow", "dissipated"}) t.vector(k, std::string(k) + " [J/m]");
      break;
    case OutputKind::Splash:
    case OutputKind::Runup: t.vector("height", "height [m]"); break;
    case OutputKind::WallPressure: t.matrix("pressure", "p", "y", "Pa").matrix("filtered", "p filtered", "y", "Pa"); break;
    case OutputKind::FacePressure: t.matrix("pressure", "p", "points", "Pa"); break;
    case OutputKind::Cavities: t.vector("area", "area [m^2]").vector("count", "count [-]").vector("largest", "largest [m^2]"); break;
    case OutputKind::Frames:
    case OutputKind::Validation: break;  // not here: frames are no time series, validation's table is above
  }
  return t.csv();
}

}  // namespace dambreak::api
