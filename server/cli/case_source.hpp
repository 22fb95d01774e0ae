#pragma once
// Reads the case a command line names: a JSON file or a preset, with --set overrides.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace dambreak::cli {

using Overrides = std::vector<std::pair<std::string, std::string>>;  // --set key=value, in order

struct CaseSource {
  std::string file, preset;
  Overrides overrides;
};

// Consumes the --set key=value pairs from args; leaves the rest.
Overrides take_overrides(std::vector<std::string>& args);

// Consumes --preset, --set and a positional file from args; leaves the rest.
CaseSource take_case_source(std::vector<std::string>& args);
nlohmann::json load_case_json(const CaseSource& source);

}  // namespace dambreak::cli
