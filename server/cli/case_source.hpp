#pragma once
// Reads the case a command line names: a JSON file or a preset, with --set overrides.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::cli {

struct CaseSource {
  std::string file, preset;
  std::vector<std::pair<std::string, std::string>> overrides;
};

// Consumes --preset, --set and a positional file from args; leaves the rest.
CaseSource take_case_source(std::vector<std::string>& args);
nlohmann::json load_case_json(const CaseSource& source);

}  // namespace dambreak::cli
