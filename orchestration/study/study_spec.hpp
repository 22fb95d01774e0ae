#pragma once
// What a study asks for: one case, a ladder of particle spacings (or a wall-time budget the ladder
// must fit), and optional variants whose every combination climbs the ladder. The same request
// reaches POST /studies as JSON and `dambreak study` as options.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dambreak::orchestration {

// A variant axis: its request key and where it sets the case.
struct VariantAxis {
  const char* key;      // "integrator"
  const char* pointer;  // "/schemes/integrator"
};
const std::vector<VariantAxis>& variant_axes();  // integrator, kernel, boundary, viscosity, shifting, precision

struct StudySpec {
  nlohmann::json base_case;              // the case every rung starts from (preset and overrides applied)
  std::vector<double> dx;                // the ladder, coarse to fine; empty when a budget picks it
  std::optional<double> budget_seconds;  // wall time the whole ladder may take, run one rung after another
  int rungs = 3;                         // rungs a budget's ladder has, each dx half the one before
  std::vector<std::pair<std::string, std::vector<std::string>>> variants;  // axis key -> values
};

// The most rungs one study may run (variant combinations x ladder), and the largest budget.
constexpr std::size_t kMaxStudyRuns = 32;
constexpr double kMaxBudgetSeconds = 86400;

// Reads {"case": CASE} or {"preset": NAME, "set": {...}}, with "dx": [coarse, ..., fine] or
// "budget_seconds": S (and optionally "rungs": 2..6), and optionally "variants": {"integrator":
// [...], ...}. Throws CaseError naming the field at fault; the rung cases themselves are validated
// when the study is planned.
StudySpec parse_study_spec(const nlohmann::json& body);

// Every combination of the variants' values (one empty combination without variants), in the
// order given: each as {"integrator": "beeman", ...}.
std::vector<nlohmann::json> variant_combinations(const StudySpec& spec);

// The base case with a variant applied and dx set.
nlohmann::json rung_case(const StudySpec& spec, const nlohmann::json& variant, double dx);

}  // namespace dambreak::orchestration
