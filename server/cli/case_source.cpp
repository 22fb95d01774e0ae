#include "server/cli/case_source.hpp"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "api/json/json_input.hpp"
#include "api/presets/presets.hpp"

namespace dambreak::cli {

Overrides take_overrides(std::vector<std::string>& args) {
  Overrides overrides;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != "--set") {
      rest.push_back(args[i]);
      continue;
    }
    if (i + 1 >= args.size()) throw std::invalid_argument("--set needs a value");
    const std::string& kv = args[++i];
    const auto eq = kv.find('=');
    if (eq == std::string::npos) throw std::invalid_argument("--set expects key=value, got '" + kv + "'");
    overrides.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  args = rest;
  return overrides;
}

CaseSource take_case_source(std::vector<std::string>& args) {
  CaseSource s;
  s.overrides = take_overrides(args);
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--preset") {
      if (i + 1 >= args.size()) throw std::invalid_argument(a + " needs a value");
      s.preset = args[++i];
    } else if (!a.empty() && a[0] != '-' && s.file.empty() && s.preset.empty()) {
      s.file = a;
    } else {
      rest.push_back(a);
    }
  }
  args = rest;
  if (s.file.empty() == s.preset.empty()) throw std::invalid_argument("give a case file or --preset NAME (one of them)");
  return s;
}

nlohmann::json load_case_json(const CaseSource& s) {
  nlohmann::json body;
  if (!s.preset.empty()) {
    body = api::preset(s.preset);
  } else {
    std::ifstream in(s.file);
    if (!in) throw std::invalid_argument("cannot read case file '" + s.file + "'");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      body = api::parse_json_input(text);
    } catch (const api::JsonInputError& e) {
      throw std::invalid_argument("case file '" + s.file + "' is not a readable case: " + e.what());
    }
  }
  for (const auto& [k, v] : s.overrides) api::apply_override(body, k, v);
  return body;
}

}  // namespace dambreak::cli
