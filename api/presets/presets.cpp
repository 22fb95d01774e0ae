#include "api/presets/presets.hpp"

#include <algorithm>
#include <map>

#include "api/json/json_input.hpp"
#include "api/presets/embedded_cases.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak::api {

using nlohmann::json;

namespace {

// Parsed once; a file whose `name` is not its own is a build's mistake, caught by the tests.
std::map<std::string, json> parse_embedded() {
  std::map<std::string, json> m;
  for (const EmbeddedCase& c : embedded_cases()) m.emplace(std::string(c.name), json::parse(c.json));
  return m;
}

const std::map<std::string, json>& presets() {
  static const std::map<std::string, json> all = parse_embedded();  // immutable after first use
  return all;
}

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& [n, _] : presets()) names.push_back(n);
  return names;
}

json preset(const std::string& name) {
  auto it = presets().find(name);
  if (it == presets().end()) throw CaseError("/preset", "unknown preset '" + name + "'");
  return it->second;
}

void set_by_dotted_path(json& body, const std::string& dotted_key, json value) {
  std::string pointer = "/" + dotted_key;
  for (char& ch : pointer)
    if (ch == '.') ch = '/';
  // Each segment may create a level: a path of 500,000 dots would nest the case that deep.
  if (std::count(pointer.begin(), pointer.end(), '/') > 8) throw CaseError(pointer, "a dotted path has at most 8 segments");
  try {
    body[json::json_pointer(pointer)] = std::move(value);
  } catch (const json::exception& e) {
    throw CaseError(pointer, std::string("cannot set: ") + e.what());
  }
}

void apply_override(json& body, const std::string& dotted_key, const std::string& value) {
  json parsed;
  try {
    parsed = parse_json_input(value);
  } catch (const JsonInputError&) {
    parsed = value;  // not JSON: the text itself, as a string
  }
  set_by_dotted_path(body, dotted_key, std::move(parsed));
}

// The case a POST body describes: a case, or {"preset": NAME, "set": {"dotted.key": value}}.
json case_from_body(const json& body) {
  if (!body.is_object() || !body.contains("preset")) return body;
  for (const auto& [key, _] : body.items())
    if (key != "preset" && key != "set") throw CaseError("/" + key, "unknown field '" + key + "' beside 'preset' (only 'set' may go with it)");
  if (!body["preset"].is_string()) throw CaseError("/preset", "must be the name of a preset");
  json c = preset(body["preset"].get<std::string>());
  if (body.contains("set")) {
    if (!body["set"].is_object()) throw CaseError("/set", "must be an object of \"dotted.path\": value");
    for (const auto& [key, value] : body["set"].items()) {
      try {
        set_by_dotted_path(c, key, value);
      } catch (const CaseError& e) {
        throw CaseError("/set/" + key, e.what());
      }
    }
  }
  return c;
}

}  // namespace dambreak::api
