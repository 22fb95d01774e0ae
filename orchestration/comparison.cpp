#include "orchestration/comparison.hpp"

#include <cmath>

namespace dambreak::orchestration {

using nlohmann::json;

namespace {

// Value of series[key] at the sample nearest to t (within half a sampling interval), or null.
json nearest(const json& series, const char* key, double t) {
  if (!series.is_object() || !series.contains("t") || series["t"].empty()) return nullptr;
  const json& ts = series["t"];
  std::size_t best = 0;
  for (std::size_t k = 1; k < ts.size(); ++k)
    if (std::abs(ts[k].get<double>() - t) < std::abs(ts[best].get<double>() - t)) best = k;
  const double gap = ts.size() > 1 ? std::abs(ts[1].get<double>() - ts[0].get<double>()) : 0.0;
  if (std::abs(ts[best].get<double>() - t) > std::max(0.5 * gap, 1e-9)) return nullptr;
  return series[key][best];
}

json peak_pressure(const json& wp, double t, double window) {
  if (!wp.is_object() || !wp.contains("t")) return nullptr;
  double peak = -INFINITY;
  json at = nullptr;
  for (std::size_t k = 0; k < wp["t"].size(); ++k) {
    const double tk = wp["t"][k].get<double>();
    if (std::abs(tk - t) > window) continue;
    for (std::size_t m = 0; m < wp["pressure"][k].size(); ++m) {
      const json& p = wp["pressure"][k][m];
      if (!p.is_null() && p.get<double>() > peak) peak = p.get<double>(), at = {{"t", tk}, {"y", wp["y"][m]}};
    }
  }
  if (at.is_null()) return nullptr;
  return {{"pressure", peak}, {"t", at["t"]}, {"y", at["y"]}};
}

// Force per metre of width on the wall, integral of p dy over the probes (trapezoids; dry: 0),
// averaged over the samples within the window: steadier than a peak, which one particle makes.
json mean_wall_force(const json& wp, double t, double window) {
  if (!wp.is_object() || !wp.contains("t")) return nullptr;
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < wp["t"].size(); ++k) {
    if (std::abs(wp["t"][k].get<double>() - t) > window) continue;
    double force = 0;
    for (std::size_t m = 1; m < wp["y"].size(); ++m) {
      auto p = [&](std::size_t i) { return wp["pressure"][k][i].is_null() ? 0.0 : wp["pressure"][k][i].get<double>(); };
      force += 0.5 * (p(m) + p(m - 1)) * (wp["y"][m].get<double>() - wp["y"][m - 1].get<double>());
    }
    sum += force, ++n;
  }
  return n > 0 ? json(sum / n) : json(nullptr);
}

json value_or_null(const json& j, const char* key) { return j.is_object() && j.contains(key) ? j[key] : json(nullptr); }

}  // namespace

json observables_at(const json& r, const std::vector<double>& times) {
  json rows = json::array();
  const json splash = value_or_null(r, "splash"), cavities = value_or_null(r, "cavities"), runup = value_or_null(r, "runup");
  const json wp = value_or_null(r, "wall_pressure");
  for (double t : times)
    rows.push_back({{"t", t},
                    {"splash_height", nearest(splash, "height", t)},
                    {"cavity_area", nearest(cavities, "area", t)},
                    {"runup", nearest(runup, "height", t)},
                    {"peak_wall_pressure", peak_pressure(wp, t, 0.05)},
                    {"mean_wall_force", mean_wall_force(wp, t, 0.05)}});
  json out{{"at", rows}};
  const json e = value_or_null(r, "energy");
  if (e.is_object() && e.contains("t") && !e["t"].empty()) {
    const double e0 = e["initial_total"].get<double>();
    out["energy"] = {{"end_time", e["t"].back()},
                     {"initial_total", e0},
                     {"final_total", e["total"].back()},
                     {"wall_work", e["wall_work"].back()},
                     {"dissipated", e["dissipated"].back()},
                     {"dissipated_fraction", e["dissipated"].back().get<double>() / e0},
                     {"fraction_remaining", e["fraction_remaining"]}};
  }
  return out;
}

json compare_results(const std::string& name_a, const json& a, const std::string& name_b, const json& b, const std::vector<double>& times) {
  json sa = observables_at(a, times), sb = observables_at(b, times);
  sa["name"] = name_a, sb["name"] = name_b;
  json diff = json::array();
  auto minus = [](const json& x, const json& y) { return x.is_number() && y.is_number() ? json(y.get<double>() - x.get<double>()) : json(nullptr); };
  for (std::size_t k = 0; k < times.size(); ++k) {
    const json& ra = sa["at"][k];
    const json& rb = sb["at"][k];
    auto peak = [](const json& p) { return p.is_object() ? p["pressure"] : json(nullptr); };
    diff.push_back({{"t", times[k]},
                    {"splash_height", minus(ra["splash_height"], rb["splash_height"])},
                    {"cavity_area", minus(ra["cavity_area"], rb["cavity_area"])},
                    {"runup", minus(ra["runup"], rb["runup"])},
                    {"peak_wall_pressure", minus(peak(ra["peak_wall_pressure"]), peak(rb["peak_wall_pressure"]))},
                    {"mean_wall_force", minus(ra["mean_wall_force"], rb["mean_wall_force"])}});
  }
  json out{{"times", times}, {"a", sa}, {"b", sb}, {"difference_b_minus_a", {{"at", diff}}}};
  if (sa.contains("energy") && sb.contains("energy"))
    out["difference_b_minus_a"]["dissipated_fraction"] = minus(sa["energy"]["dissipated_fraction"], sb["energy"]["dissipated_fraction"]);
  return out;
}

}  // namespace dambreak::orchestration
