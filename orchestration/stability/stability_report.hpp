#pragma once
// One row of the stability sweep and its markdown table.
#include <string>
#include <vector>

#include "orchestration/stability/stability_suite.hpp"

namespace dambreak::orchestration {

struct StabilityRow {
  std::string group, name, expected;
  std::size_t particles = 0;
  std::string status, reason;
  double wall_seconds = 0, simulated = 0;
  long steps = 0;
  double max_density_deviation = 0;
  double energy_drift = 0, energy_growth = 0;  // E_end / E0 - 1; max over t of (E(t) - W(t)) / E0 - 1
  double wall_work = 0;                         // W(end) / E0: work done by the wall forces
  std::size_t lost = 0;
  bool as_expected = true;
};

// Runs one case of the sweep: whether it completed or what stopped it, its cost, density, energy.
StabilityRow run_stability_case(const StabilityCase& c);
std::string stability_markdown(const std::vector<StabilityRow>& rows, bool fast);

}  // namespace dambreak::orchestration
