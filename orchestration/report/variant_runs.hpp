#pragma once
// The scheme variants that `dambreak report` runs on its presets, each case run once: the
// sections that compare variants, and the scorecard that weighs them, read the same runs.
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "orchestration/case_run.hpp"

namespace dambreak::orchestration {

struct Variant {
  const char* label;
  const char* boundary;
  const char* viscosity;
  const char* shifting = "none";
  double alpha = 0.1;      // Monaghan's alpha (artificial viscosity only)
  double sensor_y = 0.16;  // Buchner: the height compared with the data [m]
  const char* pressure = "central";     // the paper's pressure term (riemann: Zhang, Hu & Adams 2017)
  const char* diffusion = "fourtakas";  // density diffusion (none with riemann)
};

using Settings = std::vector<std::pair<std::string, nlohmann::json>>;

class VariantRuns {
 public:
  // announce: told each run before it starts ("preset label k=v ..."); progress: of that run.
  explicit VariantRuns(std::function<void(const std::string&)> announce = nullptr, ProgressSink progress = nullptr)
      : announce_(std::move(announce)), progress_(std::move(progress)) {}

  // The result of the preset with the variant's schemes and the settings; a case already run
  // (the same case JSON) is not run again.
  const nlohmann::json& run(const char* preset, const Variant& v, const Settings& set);
  // A case JSON as it is, announced with `label`; run each time it is asked for.
  nlohmann::json run_case(const std::string& label, const nlohmann::json& body);

 private:
  std::function<void(const std::string&)> announce_;
  ProgressSink progress_;
  std::map<std::string, nlohmann::json> done_;  // by case JSON
};

// A number of a result for a table: "n/a" for a missing or non-finite one.
std::string format_number(const nlohmann::json& v, const char* f = "%.3f");

}  // namespace dambreak::orchestration
