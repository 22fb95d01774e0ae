#pragma once
// Pictures from a run's own result JSON: particle snapshots (PNG) coloured by a field, and line
// plots (SVG) of fronts against data, wall pressure, energy, and error against run time.
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::api {

struct TankView {
  double length, height, dx;  // the tank drawn, and the particle spacing (dot size)
  std::vector<std::array<double, 4>> solids;  // obstacle parts (x_min, y_min, x_max, y_max), drawn grey
};
// The view of a case JSON's tank and obstacles (slots cut out).
TankView view_of_case(const nlohmann::json& case_json);
// Frame k of a result, particles as dots over the tank, coloured by `field` (p, rho, vx, vy, or
// speed from vx and vy) from its minimum (blue) to maximum (red). Throws std::invalid_argument if
// the frame lacks x, y or the field.
std::string frame_png(const nlohmann::json& result, std::size_t k, const std::string& field, const TankView& view, int width = 960);

struct Series {
  std::string label;
  std::vector<double> x, y;
  bool points = false;  // markers (data) instead of a line
};
struct PlotSpec {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
};
std::string svg_plot(const PlotSpec& spec, const std::vector<Series>& series, int width = 720, int height = 440);

// The standard plots of one result; throws std::invalid_argument if the result lacks that output.
std::string front_svg(const nlohmann::json& result);    // front against time, with Martin & Moyce data if validated so
std::string energy_svg(const nlohmann::json& result);   // kinetic, potential, total, wall work, dissipated
std::string wall_pressure_svg(const nlohmann::json& result, double at_time);  // profile up the wall at a time
std::string pressure_history_svg(const nlohmann::json& result);  // wall pressure against time (Buchner data if validated so)

}  // namespace dambreak::api
