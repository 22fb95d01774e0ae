#include "api/render/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/reference/buchner.hpp"
#include "engine/reference/martin_moyce.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::api {

using nlohmann::json;

std::string svg_plot(const PlotSpec& spec, const std::vector<Series>& series, int width, int height) {
  const double left = 70, right = 160, top = 40, bottom = 55;
  auto tx = [&](double v) { return spec.log_x ? std::log10(v) : v; };
  auto ty = [&](double v) { return spec.log_y ? std::log10(v) : v; };
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const Series& s : series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(tx(s.x[i])) || !std::isfinite(ty(s.y[i]))) continue;
      x0 = std::min(x0, tx(s.x[i])), x1 = std::max(x1, tx(s.x[i])), y0 = std::min(y0, ty(s.y[i])), y1 = std::max(y1, ty(s.y[i]));
    }
  if (!(x1 > x0)) x0 = 0, x1 = 1;
  if (!(y1 > y0)) y0 -= 0.5, y1 += 0.5;
  const double pad = 0.05 * (y1 - y0);
  y0 -= pad, y1 += pad;
  const double pw = width - left - right, ph = height - top - bottom;
  auto px = [&](double v) { return left + (tx(v) - x0) / (x1 - x0) * pw; };
  auto py = [&](double v) { return top + ph - (ty(v) - y0) / (y1 - y0) * ph; };
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf", "#7f7f7f"};
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << " "
      << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << width / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << spec.title << "</text>\n"
      << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int t = 0; t <= 4; ++t) {  // ticks
    const double vx = x0 + (x1 - x0) * t / 4, vy = y0 + (y1 - y0) * t / 4;
    const double lx = spec.log_x ? std::pow(10, vx) : vx, ly = spec.log_y ? std::pow(10, vy) : vy;
    svg << printf_string("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.3g</text>\n", left + pw * t / 4, top + ph + 18, lx);
    svg << printf_string("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.3g</text>\n", left - 6, top + ph - ph * t / 4 + 4, ly);
  }
  svg << "<text x=\"" << left + pw / 2 << "\" y=\"" << height - 12 << "\" text-anchor=\"middle\">" << spec.x_label << "</text>\n"
      << "<text transform=\"translate(16," << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << spec.y_label << "</text>\n";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const Series& s = series[k];
    const char* colour = colours[k % 8];
    svg << "<g class=\"series\" data-label=\"" << s.label << "\">\n";
    if (s.points) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(tx(s.x[i])) || !std::isfinite(ty(s.y[i]))) continue;
        svg << printf_string("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"none\" stroke=\"%s\"/>\n", px(s.x[i]), py(s.y[i]), colour);
      }
    } else {
      svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(tx(s.x[i])) || !std::isfinite(ty(s.y[i]))) continue;
        svg << printf_string("%.1f,%.1f ", px(s.x[i]), py(s.y[i]));
      }
      svg << "\"/>\n";
    }
    svg << "</g>\n";
    svg << printf_string("<text x=\"%.1f\" y=\"%.1f\" fill=\"%s\">%s</text>\n", left + pw + 10, top + 16.0 + 18.0 * k, colour, s.label.c_str());
  }
  svg << "</svg>\n";
  return svg.str();
}

namespace {
const json& need(const json& r, const char* key) {
  if (!r.contains(key)) throw std::invalid_argument(std::string("the result has no ") + key);
  return r[key];
}
std::vector<double> column(const json& pairs, std::size_t c) {
  std::vector<double> out;
  for (const auto& p : pairs) out.push_back(p[c].get<double>());
  return out;
}
}  // namespace

std::string front_svg(const json& r) {
  const json& v = r.contains("validation") ? r["validation"] : json();
  if (v.is_object() && v["reference"] == "martin-moyce") {
    Series sim{"SPH (clock shifted)", column(v["front_T_Z"], 0), column(v["front_T_Z"], 1)};
    const double shift = v.contains("clock_fit") ? v["clock_fit"]["shift_T"].get<double>() : 0.0;
    for (double& t : sim.x) t += shift;
    Series exp{"Martin & Moyce 1952", {}, {}, true};
    for (const auto& p : martin_moyce_front()) exp.x.push_back(p.t_star), exp.y.push_back(p.z_star);
    return svg_plot({"Surge front", "T = t sqrt(2g/a)", "Z = z/a"}, {sim, exp});
  }
  const json& f = need(r, "front");
  return svg_plot({"Wave front", "t [s]", "front x [m]"}, {{"SPH front", f["t"].get<std::vector<double>>(), f["x"].get<std::vector<double>>()}});
}

std::string energy_svg(const json& r) {
  const json& e = need(r, "energy");
  const auto t = e["t"].get<std::vector<double>>();
  std::vector<Series> s;
  for (const char* k : {"kinetic", "potential", "total", "wall_work", "dissipated"})
    if (e.contains(k)) s.push_back({k, t, e[k].get<std::vector<double>>()});
  return svg_plot({"Energy of the fluid", "t [s]", "energy [J per m of width]"}, s);
}

std::string wall_pressure_svg(const json& r, double at) {
  const json& w = need(r, "wall_pressure");
  const json& t = w.at("t");
  // No sample yet (a queued job, or one that has just started): an empty plot that says so. The
  // request fuzzer found the indexing below reading past an empty series and the server crashing.
  if (t.empty()) return svg_plot({"Pressure up the right wall", "p [kPa]", "y [m]"}, {{"no sample yet", {}, {}}});
  std::size_t best = 0;
  for (std::size_t k = 1; k < t.size(); ++k)
    if (std::abs(t[k].get<double>() - at) < std::abs(t[best].get<double>() - at)) best = k;
  Series s{"t = " + std::to_string(t[best].get<double>()).substr(0, 5) + " s", {}, {}};
  const json& row = w.at("pressure").at(best);
  for (std::size_t m = 0; m < w.at("y").size() && m < row.size(); ++m)
    if (row[m].is_number()) s.x.push_back(row[m].get<double>() / 1000.0), s.y.push_back(w["y"][m].get<double>());
  return svg_plot({"Pressure up the right wall", "p [kPa]", "y [m]"}, {s});
}

std::string pressure_history_svg(const json& r) {
  const json& v = r.contains("validation") ? r["validation"] : json();
  if (v.is_object() && v["reference"] == "buchner") {
    Series exp{"Buchner 2002 P1", {}, {}, true};
    for (const auto& p : buchner_p1()) exp.x.push_back(p.t_star), exp.y.push_back(p.z_star);
    return svg_plot({"Wall pressure at P1", "T = t sqrt(g/H)", "P = p/(rho g H)"},
                    {{"SPH", column(v["pressure_T_P"], 0), column(v["pressure_T_P"], 1)}, exp});
  }
  const json& w = need(r, "wall_pressure");
  std::vector<Series> s;
  const auto t = w["t"].get<std::vector<double>>();
  const json& pressure = w.at("pressure");
  for (std::size_t m = 0; m < w.at("y").size(); ++m) {
    Series one{"y = " + std::to_string(w["y"][m].get<double>()).substr(0, 5) + " m", {}, {}};
    for (std::size_t k = 0; k < t.size() && k < pressure.size(); ++k)
      if (m < pressure[k].size() && pressure[k][m].is_number()) one.x.push_back(t[k]), one.y.push_back(pressure[k][m].get<double>() / 1000.0);
    s.push_back(one);
  }
  return svg_plot({"Pressure on the right wall", "t [s]", "p [kPa]"}, s);
}

}  // namespace dambreak::api
