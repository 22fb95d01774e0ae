#pragma once
// Line plots (SVG) from a run's own result JSON: fronts against data, wall pressure, energy, and
// error against run time. Particle pictures are in frame_picture.hpp.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::api {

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
