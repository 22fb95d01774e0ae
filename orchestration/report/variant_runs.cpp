#include "orchestration/report/variant_runs.hpp"

#include <cmath>
#include <cstdio>

#include "api/presets/presets.hpp"
#include "engine/text/printf_string.hpp"

namespace dambreak::orchestration {

using nlohmann::json;

const json& VariantRuns::run(const char* preset, const Variant& v, const Settings& set) {
  json body = api::preset(preset);
  api::set_by_dotted_path(body, "schemes.boundary", v.boundary);
  api::set_by_dotted_path(body, "physics.viscosity", v.viscosity);
  api::set_by_dotted_path(body, "schemes.shifting", v.shifting);
  api::set_by_dotted_path(body, "schemes.pressure", v.pressure);
  api::set_by_dotted_path(body, "schemes.diffusion", v.diffusion);
  if (std::string(v.viscosity) == "artificial") api::set_by_dotted_path(body, "physics.alpha", v.alpha);
  if (body.contains("validation") && body["validation"]["reference"] == "buchner") api::set_by_dotted_path(body, "validation.sensor_y", v.sensor_y);
  for (const auto& [k, value] : set) api::set_by_dotted_path(body, k, value);
  const std::string key = body.dump();
  if (const auto it = done_.find(key); it != done_.end()) return it->second;
  if (announce_) {
    std::string line = std::string(preset) + " " + v.label;
    for (const auto& [k, value] : set) line += " " + k + "=" + value.dump();
    announce_(line);
  }
  return done_.emplace(key, run_case_json(body, progress_)).first->second;
}

json VariantRuns::run_case(const std::string& label, const json& body) {
  if (announce_) announce_(label);
  return run_case_json(body, progress_);
}

std::string format_number(const json& v, const char* f) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) return "n/a";
  return printf_string(f, v.get<double>());
}

}  // namespace dambreak::orchestration
