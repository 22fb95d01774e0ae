#pragma once
// Two runs side by side (from their result JSON, as the CLI prints and the service stores them):
// the paper's observables at its times 0.25, 0.7 and 0.9 s, and the energy dissipated by the end.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace dambreak::orchestration {

// Summary of one result: splash height, cavity area and run-up at each time (nearest sample;
// null where the case did not record it), the peak right-wall pressure within 0.05 s of each
// time, the mean force on the right wall over the probes in that window (integral of p dy,
// averaged in time), and the energy budget at the end.
nlohmann::json observables_at(const nlohmann::json& result, const std::vector<double>& times);
// {"times", "a", "b", "difference": b - a}; names are labels for the two runs.
nlohmann::json compare_results(const std::string& name_a, const nlohmann::json& result_a, const std::string& name_b,
                               const nlohmann::json& result_b, const std::vector<double>& times = {0.25, 0.7, 0.9});

}  // namespace dambreak::orchestration
