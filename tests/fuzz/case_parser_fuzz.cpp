// libFuzzer target: arbitrary bytes as a POST /jobs body. Whatever comes in, parsing and
// validation either accept a case or throw CaseError naming a field; accepted cases get their
// cost estimated and, when small, their scene built. Nothing may crash, hang or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <string>

#include "api/json/case_json.hpp"
#include "api/json/json_input.hpp"
#include "engine/cost/case_cost.hpp"
#include "engine/scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::json body;
  try {
    body = dambreak::api::parse_json_input(text);  // as the server and the CLI read it
  } catch (const dambreak::api::JsonInputError&) {
    return 0;
  }
  try {
    const dambreak::CaseConfig config = dambreak::api::parse_and_validate_case(body);
    const dambreak::CaseCost cost = dambreak::estimate_cost(config);
    if (cost.particles < 20000) {
      const dambreak::Scene scene = dambreak::build_scene(config);
      if (scene.fluid.size() == 0) __builtin_trap();  // a valid case always has water
    }
    (void)dambreak::api::case_to_json(config);
  } catch (const dambreak::CaseError& e) {
    if (e.field.empty() || e.field[0] != '/') __builtin_trap();  // every error names a JSON pointer
  }
  return 0;
}
