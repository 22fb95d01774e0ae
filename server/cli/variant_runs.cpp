#include "server/cli/variant_runs.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "api/presets.hpp"
#include "server/cli/commands.hpp"

namespace dambreak::cli {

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
  std::cerr << preset << " " << v.label;
  for (const auto& [k, value] : set) std::cerr << " " << k << "=" << value.dump();
  std::cerr << "\n";
  return done_.emplace(key, run_case_json(body, true)).first->second;
}

std::string format_number(const json& v, const char* f) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v.get<double>());
  return buf;
}

}  // namespace dambreak::cli
