#pragma once
// Cases for the tests: presets from the API, with overrides.
#include <string>
#include <utility>
#include <vector>

#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"

namespace dambreak::test {

inline CaseConfig preset_case(const std::string& name, const std::vector<std::pair<std::string, std::string>>& overrides = {}) {
  nlohmann::json body = api::preset(name);
  for (const auto& [k, v] : overrides) api::apply_override(body, k, v);
  return api::parse_and_validate_case(body);
}

}  // namespace dambreak::test
